"""The IEA 22 MW on its semi-submersible, as a v5 OpenFAST model (the second floating platform).

The model is the IEA Wind TCP's reference turbine repository
(IEAWindSystems/IEA-22-280-RWT, Apache-2.0): ``OpenFAST/IEA-22-280-RWT-Semi``
(its .fst, module files, WAMIT data and ROSCO ``DISCON.IN``) reading shared
files from ``OpenFAST/IEA-22-280-RWT`` (blades, airfoils, InflowWind, the
``Cp_Ct_Cq`` rotor table).  discon_py does not download it: point
``$DISCON_PY_IEA22_REPO`` at a checkout or an extracted folder holding
``OpenFAST/IEA-22-280-RWT-Semi`` (the repository's tests carry the files the
model names under ``tests/data/iea22``).  The deck is in OpenFAST v4 format;
:func:`iea22_semi_model` upgrades it (:func:`.upgrade.upgrade_deck`) into a
cache folder keyed by the source files, the member division and the upgrade
code, and returns the v5 .fst.
"""
from __future__ import annotations

import hashlib
import os
from pathlib import Path

#: the environment variable naming the repository (or extracted) folder
REPO_ENV = "DISCON_PY_IEA22_REPO"
#: the floating model inside the repository
SEMI = Path("OpenFAST") / "IEA-22-280-RWT-Semi" / "IEA-22-280-RWT-Semi.fst"
#: HydroDyn member division (m) of the upgraded model: the shipped 0.5 m costs about 15 times the run
#: time for outputs that agree to 4 digits (docs/howto/iea22.md)
DEFAULT_MEMBER_DIVISION = 5.0


class IEA22NotFound(FileNotFoundError):
    """The IEA 22 MW repository folder is not given or does not hold the floating model."""


def source_model(repo: str | os.PathLike | None = None) -> Path:
    """The v4 .fst of the floating model in ``repo`` (default ``$DISCON_PY_IEA22_REPO``)."""
    if repo is None:
        repo = os.environ.get(REPO_ENV)
        if not repo:
            raise IEA22NotFound(f"${REPO_ENV} is not set: point it at a checkout of IEAWindSystems/IEA-22-280-RWT "
                                f"(or a folder holding {SEMI.parent})")
    path = Path(repo).expanduser().resolve() / SEMI
    if not path.is_file():
        raise IEA22NotFound(f"the IEA 22 MW floating model is not at {path} "
                            f"({REPO_ENV} or the folder given must hold {SEMI})")
    return path


def _cache_key(source: Path, member_division: float | None) -> str:
    from . import upgrade
    h = hashlib.sha256()
    refs = upgrade.references(source)
    root = Path(os.path.commonpath([p.parent for p in refs]))
    for path in sorted(refs):
        h.update(str(path.relative_to(root)).encode())
        h.update(path.read_bytes())
    h.update(repr(member_division).encode())
    h.update(Path(upgrade.__file__).read_bytes())
    return h.hexdigest()[:16]


def iea22_semi_model(cache_dir: str | os.PathLike, member_division: float | None = DEFAULT_MEMBER_DIVISION,
                     repo: str | os.PathLike | None = None) -> Path:
    """The upgraded v5 .fst of the IEA 22 MW semi-submersible, made once under ``cache_dir`` (per
    source files, ``member_division`` in metres or None for the model's own, and upgrade code)."""
    from .upgrade import upgrade_deck
    source = source_model(repo)
    dest = Path(cache_dir).expanduser().resolve() / f"IEA-22-280-RWT-Semi-v5-{_cache_key(source, member_division)}"
    fst = dest / SEMI.parent.name / SEMI.name
    if fst.is_file():
        return fst
    try:
        return upgrade_deck(source, dest, member_division)
    except (OSError, ValueError):
        if fst.is_file():  # another process made the same model meanwhile
            return fst
        raise
