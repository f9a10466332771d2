"""Parameters: the single declaration of every parameter, the YAML file, the packed record, the generated reference."""
