"""discon_py: a real-time floating offshore wind turbine controller.

The per-step law is compiled with Numba; the same law runs behind a Bladed
``DISCON`` shared library for OpenFAST.  See README.md and docs/.
"""
from .discon import numba_cache as _numba_cache

_numba_cache.ensure_fresh()  # Numba's cache does not see edits of other modules: see numba_cache


def __getattr__(name: str):
    """``__version__``: the installed package's version, from its metadata (pyproject.toml's
    ``project.version``), looked up on first use: importlib.metadata scans every installed
    distribution, which the DISCON library's start-up (``import discon_py``) need not pay."""
    if name != "__version__":
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    from importlib.metadata import PackageNotFoundError, version
    try:
        value = version("discon_py")
    except PackageNotFoundError:  # a source tree on sys.path that was never installed
        value = "0+unknown"
    globals()["__version__"] = value
    return value
