"""discon_py: a real-time floating offshore wind turbine controller.

The per-step law is compiled with Numba; the same law runs behind a Bladed
``DISCON`` shared library for OpenFAST.  See README.md and docs/.
"""
from importlib.metadata import PackageNotFoundError as _PackageNotFoundError, version as _metadata_version

try:
    #: the installed package's version, from its metadata (pyproject.toml's ``project.version``)
    __version__ = _metadata_version("discon_py")
except _PackageNotFoundError:  # a source tree on sys.path that was never installed
    __version__ = "0+unknown"

from .discon import numba_cache as _numba_cache

_numba_cache.ensure_fresh()  # Numba's cache does not see edits of other modules: see numba_cache
