"""The law's blocks, each a Numba function on explicit named state."""
