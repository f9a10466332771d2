"""Python harnesses that step the law (Controller) and the built shared library."""
