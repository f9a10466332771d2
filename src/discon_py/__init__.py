"""discon_py: a real-time floating offshore wind turbine controller.

The per-step law is compiled with Numba; the same law runs behind a Bladed
``DISCON`` shared library for OpenFAST.  See README.md.
"""
__version__ = "0.1.0"

from .discon import numba_cache as _numba_cache

_numba_cache.ensure_fresh()  # Numba's cache does not see edits of other modules: see numba_cache
