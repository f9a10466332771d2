"""Keep Numba's on-disk cache of discon_py consistent with the sources.

Numba's ``cache=True`` keys a cached function on the modification stamp of the
file that defines it only.  A compiled function embeds what it calls from
other modules (``simulator._run_law`` inlines ``law.step``) and freezes
module-level constants (the record offsets ``P.*`` derived from
:mod:`discon_py.params.declarations`), so after an edit of ``law.py`` or of the
declarations, a cached caller silently runs the old code with the old
offsets (Numba documents this as a caching limitation: "cache invalidation
fails to recognize changes in symbols defined in a different file").

:func:`ensure_fresh` hashes every ``*.py`` file of the package and, when the
hash differs from the one recorded at the last check, deletes the package's
Numba cache files (``__pycache__/*.nbi``, ``*.nbc``) so every function is
compiled again from the current sources, then records the new hash.  It is
cheap (one pass over ~50 small files) and safe to call from several
processes: Numba tolerates missing cache files and rewrites them atomically.
"""
from __future__ import annotations

import functools
import hashlib
import os
from pathlib import Path

_PACKAGE = Path(__file__).resolve().parents[1]  # the discon_py package
_STAMP_NAME = "discon_py.sources.sha1"


def _python_files(package: Path) -> list[str]:
    """The package's ``*.py`` files, relative and in posix form, in the order of their paths' parts (as
    ``sorted(package.rglob("*.py"))`` orders them; os.walk is a few times faster, which the DISCON library's
    start-up pays once)."""
    found = []
    for folder, dirs, files in os.walk(package):
        rel = os.path.relpath(folder, package)
        prefix = "" if rel == "." else rel.replace(os.sep, "/") + "/"
        found += [prefix + name for name in files if name.endswith(".py")]
    return sorted(found, key=lambda name: name.split("/"))


def source_hash(package: Path = _PACKAGE) -> str:
    h = hashlib.sha1()
    for rel in _python_files(package):
        h.update(rel.encode())
        h.update((package / rel).read_bytes())
    return h.hexdigest()


def _cache_dirs(package: Path) -> list[Path]:
    dirs = sorted(package.rglob("__pycache__"))
    cache_dir = os.environ.get("NUMBA_CACHE_DIR", "")  # read without importing numba
    if cache_dir:
        root = Path(cache_dir)
        if root.is_dir():
            dirs += [p for p in root.rglob("*") if p.is_dir() and "discon_py" in str(p)]
    return dirs


@functools.cache
def imported_source_hash() -> str:
    """:func:`source_hash` of this package as the process first imported it
    (computed once, by :func:`ensure_fresh` on ``import discon_py``)."""
    return source_hash(_PACKAGE)


def ensure_fresh(package: Path = _PACKAGE) -> bool:
    """Clear stale Numba caches of the package; returns True if it cleared anything."""
    current = imported_source_hash() if package == _PACKAGE else source_hash(package)
    stamp = package / "__pycache__" / _STAMP_NAME
    try:
        if stamp.read_text().strip() == current:
            return False
    except OSError:
        pass
    cleared = False
    for d in _cache_dirs(package):
        if not d.is_dir():
            continue
        for f in list(d.glob("*.nbi")) + list(d.glob("*.nbc")):
            try:
                f.unlink()
                cleared = True
            except OSError:
                pass
    try:
        stamp.parent.mkdir(exist_ok=True)
        tmp = stamp.with_suffix(f".{id(stamp)}.tmp")
        tmp.write_text(current + "\n")
        tmp.replace(stamp)
    except OSError:
        pass
    return cleared
