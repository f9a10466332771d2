"""The pack cache: a parameter file the DISCON library loaded before starts from its pack, without Python.

A YAML parameter file's first call starts CPython, imports numpy and discon_py and
parses the file (~150 ms, BENCHMARKS.md); a pack (:mod:`discon_py.discon.pack`)
starts in about a millisecond.  After a successful first call through Python,
:func:`discon_py.discon.entry.open_turbine` calls :func:`store`, which writes the
file's pack into a cache entry with everything the load depended on; a later
first call of the same file, in this process or another, finds the entry in C
(``csrc/pack_cache.c``, with ``csrc/sha256.c``) and opens the turbine from the
pack inside it, with no Python.  A changed file never reuses a stale entry.

**Folder.** ``$DISCON_PY_PACK_CACHE`` (a folder; ``~`` is the home folder), or
``~/.cache/discon_py/packs``, as the project's other caches
(``$DISCON_PY_RESULT_CACHE``, ``$DISCON_PY_TURBSIM_CACHE``) are found.  The
value ``off`` (or ``0``, ``no``, ``false``) turns the cache off: nothing is
looked up or written.

**Key.** The entry of a parameter file is ``<content>-<location>.dpkc``:
``<content>`` the SHA-256 of the file's bytes (a cryptographic hash, so that an
edited file never meets an old entry by accident), ``<location>`` the first 16
hex digits of the SHA-256 of its absolute spelling (:func:`location`: accINFILE
if absolute, else the working folder, ``/`` and accINFILE, not normalised):
the same bytes in another folder name other files by their relative paths (the
rotor performance table), so they have their own entry.

**What an entry records, and the C side checks before using it** (any mismatch,
and any unreadable, truncated or corrupt entry, is a miss: the Python path runs
as without a cache, and writes the entry again):

* the cache format :data:`VERSION` and the pack :data:`~discon_py.discon.pack_format.FORMAT_VERSION`;
* the parameter file's absolute spelling and the SHA-256 of its bytes;
* ``$DISCON_PY_PYTHON`` as it was (the Python the library starts, whose
  discon_py the Python path would run);
* every file the load depends on (:func:`dependencies`), found from the loader:
  each file it read (:func:`discon_py.errors.recorded_reads`: the parameter file,
  the rotor performance table, a DISCON.IN's companion file) by path and the
  SHA-256 of its bytes; the companion file a DISCON.IN may have
  (:func:`discon_py.rosco.convert.default_companion_path`), when absent, as a
  path that must still be absent; the wave excitation file, which the loader
  only checks to be a regular file (it does not read it), as a path that must
  still be one;
* discon_py's own sources (every ``*.py`` file of the package and its folders,
  ``__pycache__`` left out), by their stat identity (device, inode, size,
  modification and change times in ns, mode): the Python path steps the
  compiled step linked into the library only while the package's sources are
  those it was built from (:func:`discon_py.discon.entry.step_choice`), and an
  entry is written only then; stat identities, not hashes, since hashing the
  package's 1.2 MB would cost the start-up a few milliseconds more;
* the pack itself, with the layout, build (the sources of the linked compiled
  step) and table hashes the pack reader checks against the library's own
  (``csrc/pack_reader.c``), and every record slot against its declaration;
* a SHA-256 of all the bytes before it.

``$DISCON_PY_STEP`` set to anything but ``compiled`` is a miss (the Python
path honours it).  A turbine opened by a restart (iStatus -9) is opened
through Python; a cached turbine's restart is checked by Python with the
YAML path's own checks (:func:`discon_py.discon.entry.check_cached_checkpoint`).

**Writing.** Only after a successful load that chose the linked compiled step
(the step a pack runs); the file's bytes are hashed now and kept only if the
file's stat identity is the one it had when the load read it (a file edited
during the load is not cached).  The entry is written to a temporary file in
the cache folder and renamed over the entry (atomic: a reader sees the old
entry or the new one).  A failure to write (read-only home, full disk) is
silent to the host: one line on stderr per process, the start-up's result
unchanged.  Entries are small (~60 kB) and never pruned: remove the folder to
empty the cache.

Format (little-endian): :data:`HEAD` (magic, version, pack version, number of
dependencies, lengths of the location, source, ``$DISCON_PY_PYTHON`` and pack,
reserved, the content's SHA-256), the location, the source (the parameter file
as its load named it, for restart messages), the ``$DISCON_PY_PYTHON`` text,
the dependencies (each :data:`DEPENDENCY`: kind, path length, 48 bytes of
SHA-256 or stat identity; then the path), the pack, a SHA-256 of everything
before it.
"""
from __future__ import annotations

import hashlib
import os
import struct
import sys
from pathlib import Path

from .pack_cache_format import (  # noqa: F401  (re-exported)
    CACHE_VARIABLE,
    DEPENDENCY,
    HEAD,
    MAGIC,
    OFF,
    SUFFIX,
    VERSION,
    Kind,
)
from .pack_format import FORMAT_VERSION

def cache_folder(environ=os.environ) -> Path | None:
    """The cache's folder (module docstring), or None when ``$DISCON_PY_PACK_CACHE`` turns it off."""
    value = environ.get(CACHE_VARIABLE, "").strip()
    if value.lower() in OFF:
        return None
    home = environ.get("HOME") or os.path.expanduser("~")
    if value == "~" or value.startswith("~/"):
        return Path(home + value[1:])
    return Path(value) if value else Path(home) / ".cache" / "discon_py" / "packs"


def location(parameter_file: str) -> bytes:
    """The absolute spelling of accINFILE the entry is keyed on (not normalised, as the C side spells it)."""
    raw = os.fsencode(parameter_file)
    return raw if raw.startswith(b"/") else os.fsencode(os.getcwd()) + b"/" + raw


def entry_name(content: bytes, where: bytes) -> str:
    """``<content>-<location>.dpkc`` for the file's bytes ``content`` and its :func:`location` ``where``."""
    return f"{hashlib.sha256(content).hexdigest()}-{hashlib.sha256(where).hexdigest()[:16]}{SUFFIX}"


def _identity(st: os.stat_result) -> tuple:
    return (st.st_dev, st.st_ino, st.st_size, st.st_mtime_ns, st.st_ctime_ns, st.st_mode)


def _stat_identity(path: str) -> tuple | None:
    try:
        return _identity(os.stat(path))
    except (OSError, ValueError):
        return None


def package_sources(package: Path | None = None) -> list[str]:
    """The package's folders (``__pycache__`` left out) and ``*.py`` files, absolute: the files
    :func:`discon_py.discon.numba_cache.source_hash` hashes and the folders that would hold a new one."""
    from .numba_cache import _PACKAGE, _python_files
    package = package or _PACKAGE
    folders = [str(package)] + sorted(str(Path(folder)) for folder, _, _ in os.walk(package)
                                      if Path(folder) != package and "__pycache__" not in Path(folder).parts)
    return folders + [str(package / rel) for rel in _python_files(package)]


class Unchanged(Exception):
    """A file changed while it was being recorded: no entry is written."""


def dependencies(looked_at, wave_file: str | None, linked_sources: str) -> list:
    """(kind, path, 48-byte payload) of every dependency of a load (module docstring).  ``looked_at``: what
    :func:`discon_py.discon.entry.load_parameters` records of a load, (absolute path, identity) of each file
    it read (:func:`discon_py.errors.recorded_reads`) and of the companion file it looked for (identity None:
    absent); ``wave_file``: the wave excitation file the load checked (or None); ``linked_sources``: the
    source hash of the linked compiled step.  Raises :class:`Unchanged` when a file is no longer as the load
    saw it or the package's sources are not ``linked_sources``."""
    from .numba_cache import _PACKAGE, source_hash
    deps, seen = [], set()
    for path, identity in looked_at:
        if path in seen:
            continue
        seen.add(path)
        if identity is None:
            if _stat_identity(path) is not None:
                raise Unchanged(path)
            deps.append((Kind.ABSENT, path, bytes(48)))
            continue
        data = Path(path).read_bytes()
        if _stat_identity(path) != tuple(identity[:6]) or len(data) != identity[2]:
            raise Unchanged(path)
        deps.append((Kind.CONTENT, path, hashlib.sha256(data).digest().ljust(48, b"\0")))
    if wave_file is not None:
        deps.append((Kind.REGULAR, wave_file, bytes(48)))
    sources = package_sources()
    before = [_stat_identity(p) for p in sources]
    if source_hash(_PACKAGE) != linked_sources:
        raise Unchanged(str(_PACKAGE))
    after = [_stat_identity(p) for p in sources]
    if before != after or None in after:
        raise Unchanged(str(_PACKAGE))
    deps += [(Kind.IDENTITY, p, struct.pack("<QQqqqq", *identity)) for p, identity in zip(sources, after)]
    return deps


def entry_bytes(where: bytes, content: bytes, source: str, deps: list, pack: bytes, environ=os.environ) -> bytes:
    """The bytes of an entry (format in the module docstring)."""
    source_b = source.encode("utf-8", "surrogateescape")
    python = os.fsencode(environ.get("DISCON_PY_PYTHON", ""))
    head = HEAD.pack(MAGIC, VERSION, FORMAT_VERSION, len(deps), len(where), len(source_b), len(python), len(pack),
                     0, hashlib.sha256(content).digest())
    parts = [head, where, source_b, python]
    for kind, path, payload in deps:
        raw = os.fsencode(path)
        parts += [DEPENDENCY.pack(int(kind), len(raw), payload), raw]
    parts.append(pack)
    body = b"".join(parts)
    return body + hashlib.sha256(body).digest()


def write_entry(folder: Path, name: str, data: bytes) -> Path:
    """Write ``data`` as ``folder/name`` atomically (a temporary file in the folder, renamed over it)."""
    folder.mkdir(parents=True, exist_ok=True)
    out = folder / name
    staged = folder / f".{name}.{os.getpid()}.{os.urandom(4).hex()}.tmp"
    try:
        staged.write_bytes(data)
        os.replace(staged, out)
    finally:
        staged.unlink(missing_ok=True)
    return out


#: a failure to write was said on stderr (once per process)
_said = []


def store(parameter_file: str, ps, record, looked_at, hashes: dict[str, str], environ=os.environ) -> Path | None:
    """Write the entry of ``parameter_file`` (accINFILE as given) after its successful load into ``ps``
    (``record``: its packed record; ``looked_at``: as :func:`dependencies` takes it; ``hashes``:
    the library's, as a pack carries them).  Returns the entry's path, or None when the cache is off, a file
    changed during the load, or the entry could not be written (one line on stderr per process): never an
    error, and never a change to the turbine."""
    from .pack import pack_of
    folder = cache_folder(environ)
    if folder is None:
        return None
    try:
        where = location(parameter_file)
        content = Path(parameter_file).read_bytes()
        waves = ps.path_of("wave_excitation_file")
        deps = dependencies(looked_at, None if waves is None else os.path.abspath(waves), hashes["build_hash"])
        if hashlib.sha256(content).digest() != next(
                payload[:32] for kind, path, payload in deps
                if kind == Kind.CONTENT and path == os.path.abspath(parameter_file)):
            raise Unchanged(parameter_file)
        pack = pack_of(ps, Path(parameter_file).resolve(), hashes, record)
        data = entry_bytes(where, content, ps.source, deps, pack, environ)
        return write_entry(folder, entry_name(content, where), data)
    except (Unchanged, StopIteration):
        return None
    except Exception as e:  # noqa: BLE001 - a cache that cannot be written never fails the start-up
        if not _said:
            _said.append(True)
            print(f"discon_py: the pack cache entry of {parameter_file} was not written ({folder}: "
                  f"{type(e).__name__}: {e}); the start-up is not affected", file=sys.stderr)
        return None


def read_entry(path: str | os.PathLike) -> dict:
    """An entry's fields (its checksum and lengths checked; ValueError otherwise): for tests and inspection.
    ``dependencies`` is a list of (:class:`Kind`, path, payload): a SHA-256 for CONTENT, the stat identity
    (a 6-tuple) for IDENTITY, None otherwise."""
    data = Path(path).read_bytes()
    if len(data) < HEAD.size + 32 or hashlib.sha256(data[:-32]).digest() != data[-32:]:
        raise ValueError(f"{path}: not a pack cache entry, or its checksum does not match")
    magic, version, pack_version, n_deps, n_where, n_source, n_python, n_pack, _, content = HEAD.unpack_from(data)
    p = HEAD.size
    where, source, python = (data[p:p + n_where], data[p + n_where:p + n_where + n_source],
                             data[p + n_where + n_source:p + n_where + n_source + n_python])
    p += n_where + n_source + n_python
    deps = []
    for _ in range(n_deps):
        kind, n_path, payload = DEPENDENCY.unpack_from(data, p)
        p += DEPENDENCY.size
        dep_path = os.fsdecode(data[p:p + n_path])
        p += n_path
        kind = Kind(kind)
        value = payload[:32] if kind == Kind.CONTENT else struct.unpack("<QQqqqq", payload) \
            if kind == Kind.IDENTITY else None
        deps.append((kind, dep_path, value))
    if p + n_pack + 32 != len(data):
        raise ValueError(f"{path}: its lengths do not add up")
    return {"magic": magic, "version": version, "pack_version": pack_version, "content": content,
            "location": os.fsdecode(where), "source": source.decode("utf-8", "surrogateescape"),
            "python": os.fsdecode(python), "dependencies": deps, "pack": data[p:p + n_pack], "offset_of_pack": p}
