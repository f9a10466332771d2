"""ROSCO's files from the installed ``rosco`` package (``pip install --no-deps rosco==2.10.6``).

The ROSCO wheel installs its package ``rosco/`` (with ``rosco/lib/libdiscon.so``,
which loads its bundled libraries from ``rosco.libs/`` beside it) and, as a
sibling in the same ``site-packages``, an ``Examples/`` folder with OpenFAST
models in v5 format under ``Examples/Test_Cases/``.  An unzipped wheel has the
same layout.  Nothing here imports ROSCO's Python code (its toolbox needs
packages discon_py does not install): the package is located with
:func:`importlib.util.find_spec`.
"""
from __future__ import annotations

import importlib.util
from pathlib import Path

#: the floating IEA 15 MW model inside ``Examples/Test_Cases`` (v5 format)
UMAINE_SEMI = Path("IEA-15-240-RWT") / "IEA-15-240-RWT-UMaineSemi" / "IEA-15-240-RWT-UMaineSemi.fst"


class RoscoNotFound(FileNotFoundError):
    """ROSCO's library or example models are not where the installed package puts them."""


def package_dir() -> Path:
    """The installed ``rosco`` package folder (without importing it)."""
    spec = importlib.util.find_spec("rosco")
    if spec is None or not spec.submodule_search_locations:
        raise RoscoNotFound("ROSCO is not installed: pip install --no-deps rosco==2.10.6")
    return Path(next(iter(spec.submodule_search_locations))).resolve()


def library(root: Path | None = None) -> Path:
    """ROSCO's ``libdiscon.so``: under ``root`` (an unzipped wheel) or the installed package."""
    path = (Path(root) / "rosco" if root is not None else package_dir()) / "lib" / "libdiscon.so"
    if not path.is_file():
        raise RoscoNotFound(f"ROSCO's library is not at {path}")
    return path


def test_cases(root: Path | None = None) -> Path:
    """``Examples/Test_Cases`` of an unzipped wheel at ``root`` or beside the installed package."""
    base = Path(root) if root is not None else package_dir().parent
    path = base / "Examples" / "Test_Cases"
    if not path.is_dir():
        raise RoscoNotFound(f"ROSCO's example models are not at {path}")
    return path


def umaine_semi_model(root: Path | None = None) -> Path:
    """The IEA 15 MW VolturnUS-S model's .fst from ROSCO's examples."""
    path = test_cases(root) / UMAINE_SEMI
    if not path.is_file():
        raise RoscoNotFound(f"the IEA-15-240-RWT-UMaineSemi model is not at {path}")
    return path
