"""One cache for OpenFAST and TurbSim results, keyed on a hash of everything that changes them.

A result (an OpenFAST run's output files, a TurbSim ``.bts``) is stored in an
*entry*: a folder ``<cache>/<key>/`` holding the files and ``manifest.json``
(the key, a summary of the inputs, each file's size).  The key is the SHA-256
of a canonical JSON form of the *key inputs* (:func:`key_of`), in which every
file enters by the SHA-256 of its bytes, never by its path or time stamp, so
a result is found again wherever the case folder is, and never when one byte
of what made it differs.  A stale entry is therefore never looked up: a
changed input is another key.  Entries are written atomically: the result is
made in a temporary folder inside the cache and renamed to ``<key>`` in one
step (:meth:`ResultCache.put`), so a reader sees a whole entry or none, and a
run that fails leaves nothing behind.

What enters the key of an OpenFAST run (:func:`openfast_inputs`):

* the deck as OpenFAST will read it: every setting of the .fst and of every
  module file (openfast-io's ``fst_vt`` after the case's changes: ``TMax``,
  outputs, initial conditions, wind), with every value that names an existing
  file (or a file prefix, such as HydroDyn's WAMIT ``PotFile``) replaced by the
  hash of that file's bytes, and the hash of every such file (blade and tower
  files, airfoil polars, WAMIT tables, the ``.bts`` or uniform wind file); an
  absolute value that names no file (openfast-io makes placeholders such as
  ``unused`` absolute, and folders) enters as its path relative to the
  deck's folder;
* the output root name (OpenFAST names its outputs after it);
* the controller (:func:`controller_inputs`): the library's bytes; for ROSCO,
  its DISCON.IN's bytes and those of every file it names (the Cp/Ct/Cq
  table); for the discon_py library, the hash of the Python sources it runs
  (:mod:`discon_py.discon.library_sources`: the import closure of its entry
  module; an edit of the simulator, the design or the dlc leaves its runs
  valid), what the library
  reads of its parameter file (the packed record and the log settings;
  parameters only the built-in simulator reads, such as the tower's modal
  mass, do not change an OpenFAST run), and, in place of its bytes, which
  hold the building checkout's locations (the Python it starts, where that
  finds discon_py), what it is built from without them
  (:func:`discon_py.discon.build.portable_digest`) with the versions of the
  packages it runs, when its build stamp proves it (else its bytes and its
  build stamp's);
* the executable (:func:`executable_fingerprint`): its version string (what
  ``openfast -v`` prints, e.g. ``OpenFAST-v5.0.0``) and the SHA-256 of its
  binary;
* the versions of openfast-io (which writes the deck) and of this module's
  key format (:data:`KEY_FORMAT`).

A TurbSim field's key (:func:`turbsim_inputs`) is its input file's text and
the TurbSim executable's fingerprint.

The cache folder is ``$DISCON_PY_RESULT_CACHE`` or
``~/.cache/discon_py/results`` (OpenFAST runs under ``openfast/``); the
TurbSim fields go where :func:`discon_py.openfast.turbsim.default_cache_dir`
says.  ``DISCON_PY_RESULT_CACHE=off`` turns the OpenFAST cache off.  Old
entries are never needed for correctness: delete the folder to reclaim
space.

For a new producer (for example ``discon-py identify``)::

    from discon_py.openfast import result_cache
    entry = result_cache.cached_run(
        {"what": "identify step", "deck": result_cache.deck_inputs(deck, "case"), "tmax": 60.0},
        lambda folder: produce_into(folder),          # writes the result's files into ``folder``
        result_cache.default_cache("identify"))
    # ``entry`` is the folder holding the files: reused when the key inputs are the same

and for a whole OpenFAST case, :func:`discon_py.openfast.case.run_case` does
it (its ``cache`` argument).
"""
from __future__ import annotations

import hashlib
import json
import math
import os
import re
import shutil
import subprocess
import tempfile
from pathlib import Path
from typing import Any, Callable, Mapping

#: bump when what enters a key changes meaning
KEY_FORMAT = 1
CACHE_VARIABLE = "DISCON_PY_RESULT_CACHE"
MANIFEST = "manifest.json"
#: files this large are hashed once per process (:func:`_memo_digest`)
MEMO_BYTES = 4 << 20
#: the longest string value that is tried as a file name
_MAX_NAME = 4096


class CacheError(RuntimeError):
    """A cache entry cannot be written (the message names the folder and the reason)."""


# ----------------------------------------------------------------------------- hashing
def file_digest(path: str | os.PathLike) -> str:
    """SHA-256 of a file's bytes (hex)."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


_FILE_MEMO: dict[tuple, str] = {}


def _memo_digest(path: Path) -> str:
    """:func:`file_digest`; a file of :data:`MEMO_BYTES` or more is remembered within a process per (path,
    inode, size, mtime, ctime): large executables and wind files are hashed once; any write changes the
    ctime, which no tool can set back.  Smaller files are hashed every time."""
    st = path.stat()
    if st.st_size < MEMO_BYTES:
        return file_digest(path)
    memo_key = (str(path), st.st_ino, st.st_size, st.st_mtime_ns, st.st_ctime_ns)
    value = _FILE_MEMO.get(memo_key)
    if value is None:
        value = _FILE_MEMO[memo_key] = file_digest(path)
    return value


def canonical(value: Any) -> Any:
    """``value`` as plain JSON data: mappings with string keys sorted by :func:`key_of`, sequences as lists,
    numpy arrays and scalars as lists and numbers, non-finite floats as strings, :class:`~pathlib.Path`
    objects as ``{"sha256": <file bytes>}`` (a missing file as ``{"missing": name}``)."""
    if isinstance(value, Path):
        return {"sha256": _memo_digest(value)} if value.is_file() else {"missing": value.name}
    if isinstance(value, Mapping):
        return {str(k): canonical(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [canonical(v) for v in value]
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return value
    if isinstance(value, int):
        return int(value)
    if isinstance(value, float):
        return repr(value) if not math.isfinite(value) else value
    if hasattr(value, "tolist"):  # numpy arrays and scalars
        return canonical(value.tolist())
    return repr(value)


def key_of(inputs: Mapping[str, Any]) -> str:
    """The cache key of ``inputs``: SHA-256 of their canonical JSON (:func:`canonical`), with
    :data:`KEY_FORMAT`."""
    text = json.dumps({"key_format": KEY_FORMAT, "inputs": canonical(inputs)}, sort_keys=True,
                      separators=(",", ":"), ensure_ascii=True)
    return hashlib.sha256(text.encode()).hexdigest()


# ----------------------------------------------------------------------------- what changes a result
_VERSION = re.compile(r"\b(?:OpenFAST|TurbSim)-v[0-9][^\s]*")
_EXE_MEMO: dict[tuple, dict] = {}


def executable_fingerprint(path: str | os.PathLike) -> dict:
    """``{"version": ..., "sha256": ...}`` of an OpenFAST or TurbSim executable: the version string it
    prints (``openfast -v``; TurbSim prints it when started without an input file, which it then refuses)
    with its compile information, and the SHA-256 of the binary.  Remembered per process."""
    path = Path(path).resolve()
    st = path.stat()
    memo = (str(path), st.st_ino, st.st_size, st.st_mtime_ns, st.st_ctime_ns)
    if memo in _EXE_MEMO:
        return _EXE_MEMO[memo]
    with tempfile.TemporaryDirectory(prefix="discon_py-version-") as tmp:  # TurbSim may write a log here
        try:
            proc = subprocess.run([str(path), "-v"], cwd=tmp, capture_output=True, timeout=60,
                                  stdin=subprocess.DEVNULL)
            text = (proc.stdout + proc.stderr).decode(errors="replace")
        except (OSError, subprocess.SubprocessError) as e:
            text = f"not runnable: {type(e).__name__}"
    found = _VERSION.search(text)
    compile_info = re.findall(r"^\s*- (Compiler|Architecture|Precision|OpenMP|Date|Time): *(.*)$", text, re.M)
    value = {"version": found.group(0) if found else "unknown",
             "compile": [f"{k}: {v.strip()}" for k, v in compile_info[:6]],
             "sha256": _memo_digest(path)}
    _EXE_MEMO[memo] = value
    return value


def library_sources_digest() -> str:
    """:func:`discon_py.discon.library_sources.library_sources_digest`: the Python the discon_py library runs
    (the import closure of its entry module), remembered while no source file of the package changes."""
    from ..discon.library_sources import library_sources_digest as digest
    root = Path(__file__).resolve().parents[1]
    stats = []
    for p in sorted(root.rglob("*.py")):
        st = p.stat()
        stats.append((str(p), st.st_mtime_ns, st.st_size))
    key = tuple(stats)
    if key not in _LIBRARY_SOURCES_MEMO:
        _LIBRARY_SOURCES_MEMO.clear()
        _LIBRARY_SOURCES_MEMO[key] = digest(root)
    return _LIBRARY_SOURCES_MEMO[key]


_LIBRARY_SOURCES_MEMO: dict[tuple, str] = {}


def _named_files(text: str, base: Path) -> dict[str, Path]:
    """The quoted names in a ROSCO DISCON.IN that are existing files (relative to ``base``)."""
    out = {}
    for name in re.findall(r'"([^"\n]{1,4096})"', text):
        p = (base / name) if not os.path.isabs(name) else Path(name)
        try:
            if p.is_file():
                out[name] = p
        except (OSError, ValueError):
            continue
    return out


def _portable_library_digest(library: Path) -> str | None:
    """:func:`discon_py.discon.build.portable_digest` of the discon_py library (None: it enters by its bytes)."""
    from ..discon.build import portable_digest
    try:
        return portable_digest(library)
    except (OSError, ValueError, ImportError):
        return None


def _runtime_versions() -> dict[str, str]:
    """The versions of what the discon_py library's Python runs besides discon_py (its environment is this
    process's: :func:`discon_py.discon.build.portable_digest` checks that the library starts this one)."""
    from importlib.metadata import PackageNotFoundError, version
    out = {}
    for name in ("numpy", "numba", "llvmlite", "cffi", "pyyaml"):
        try:
            out[name] = version(name)
        except PackageNotFoundError:
            out[name] = "absent"
    return out


def controller_inputs(controller) -> dict:
    """What of a :class:`~.controllers.ControllerSetup` changes an OpenFAST run (module docstring)."""
    from .controllers import DISCON_PY, controller_digest
    library = Path(controller.library)
    out: dict[str, Any] = {"kind": controller.kind, "library": library}
    if controller.kind == DISCON_PY and controller.parameters is not None:
        ps = controller.parameters
        out["record_sha256"] = controller_digest(ps)
        out["log"] = [bool(ps["log_enabled"]), int(ps["log_decimation"])]
        out["library_sources"] = library_sources_digest()
        built_from = _portable_library_digest(library)
        if built_from is not None:  # its bytes and stamp hold where it was built: what it is built from instead
            out["library"] = {"built_from": built_from, "runs_with": _runtime_versions()}
        else:
            build = library.with_name(library.name + ".build.json")
            out["build_stamp"] = build if build.is_file() else None
    else:
        path = Path(controller.input_file)
        out["input"] = path
        try:
            text = path.read_text(errors="replace")
        except OSError:
            text = ""
        out["input_references"] = _named_files(text, path.parent)
    return out


def _candidate(value: str, bases: list[Path]) -> list[Path]:
    """Existing files a deck's string value names: the file itself, or files ``<value>.*`` (a prefix)."""
    if not value or len(value) > _MAX_NAME or "\n" in value or "\0" in value:
        return []
    name = value.strip().strip('"').strip("'")
    if not name or name.lower() in ("default", "unused", "none", "true", "false"):
        return []
    try:
        tries = [Path(name)] if os.path.isabs(name) else [b / name for b in bases]
        for p in tries:
            if p.is_file():
                return [p]
            parent = p.parent
            if parent.is_dir() and p.name:
                matches = sorted(q for q in parent.glob(f"{glob_escape(p.name)}.*") if q.is_file())
                if matches:
                    return matches
    except (OSError, ValueError):
        return []
    return []


def glob_escape(name: str) -> str:
    return re.sub(r"([*?\[])", r"[\1]", name)


def _located(value: str, home: Path) -> Any:
    """A deck's string value that names no file, without where the model is.  openfast-io's reader
    makes file settings absolute, placeholders too (ElastoDyn's ``FurlFile`` "unused" becomes
    ``<model folder>/unused``, InflowWind's ``FileName_Uni`` "none" ``<shared folder>/none``): an absolute
    value enters as its path relative to the deck's folder ``home`` (``{"path": "../shared/none"}``), the
    same wherever the model tree is.  Such a value names a file that does not exist (OpenFAST reads
    nothing there, or stops) or a folder: openfast-io's own bookkeeping (``InflowFile_path``), or where
    OpenFAST looks for files the deck names, which enter by their bytes where they are named.  Other
    values are returned as they are."""
    if not value or len(value) > _MAX_NAME or "\n" in value or "\0" in value:
        return value
    name = value.strip().strip('"').strip("'")
    if not name or not os.path.isabs(name):
        return value
    return {"path": os.path.relpath(name, home)}


#: ServoDyn's controller settings: they enter the key through :func:`controller_inputs`
CONTROLLER_SETTINGS = (("ServoDyn", "DLL_FileName"), ("ServoDyn", "DLL_InFile"))


def deck_inputs(deck, name: str) -> dict:
    """The key inputs of a deck written as ``<name>.fst``: every setting (``fst_vt``) with file names
    replaced by their files' hashes, the hashes of those files, and openfast-io's version (module
    docstring).  ServoDyn's library and input file are left to :func:`controller_inputs`."""
    try:
        from importlib.metadata import version
        openfast_io_version = version("openfast-io")
    except Exception:  # noqa: BLE001 - not installed under that name: the key says so
        openfast_io_version = "unknown"
    source = Path(deck.source).resolve()
    bases = [source.parent]
    files: dict[str, str] = {}
    def walk(value, path):
        if isinstance(value, Mapping):
            return {str(k): walk(v, path + (str(k),)) for k, v in value.items()}
        if isinstance(value, (list, tuple)):
            return [walk(v, path) for v in value]
        if isinstance(value, str):
            if len(path) >= 2 and (path[0], path[1]) in CONTROLLER_SETTINGS:
                return "<controller>"
            found = _candidate(value, bases)
            if found:
                digests = [_memo_digest(p) for p in found]
                for p, d in zip(found, digests):
                    files[str(p.resolve())] = d
                    if p.parent not in bases:
                        bases.append(p.parent)  # a module file's own references are relative to it
                return {"files": [[p.name, d] for p, d in zip(found, digests)]}
            return _located(value, bases[0])
        return canonical(value)

    settings = walk(deck.fst_vt, ())
    settings = walk(deck.fst_vt, ())  # again, with the folders of the module files found the first time
    return {"root_name": name, "settings": settings, "openfast_io": openfast_io_version,
            "files": sorted(files.values())}


def openfast_inputs(deck, name: str, controller, executable: str | os.PathLike) -> dict:
    """The key inputs of one OpenFAST run of ``deck`` (configured for the case) as ``<name>.fst`` with
    ``controller`` by ``executable``.  Take them before the deck is written: :meth:`.deck.Deck.write`
    renames the module files to the case's, and the user's model files then no longer enter by their
    bytes (the written files are openfast-io's rendering of the settings, which the key holds anyway)."""
    return {"what": "OpenFAST run", "deck": deck_inputs(deck, name), "controller": controller_inputs(controller),
            "openfast": executable_fingerprint(executable)}


def turbsim_inputs(input_file: str | os.PathLike, executable: str | os.PathLike) -> dict:
    """The key inputs of one TurbSim field: the input file's text and the executable."""
    return {"what": "TurbSim field", "input": Path(input_file).read_text(errors="replace"),
            "turbsim": executable_fingerprint(executable)}


# ----------------------------------------------------------------------------- the store
def default_root() -> Path | None:
    """``$DISCON_PY_RESULT_CACHE`` or ``~/.cache/discon_py/results``; None when the variable is ``off``."""
    value = os.environ.get(CACHE_VARIABLE, "").strip()
    if value.lower() in ("off", "0", "no", "false"):
        return None
    return Path(value).expanduser() if value else Path.home() / ".cache" / "discon_py" / "results"


def default_cache(kind: str = "openfast") -> "ResultCache | None":
    """The default cache for ``kind`` (a subfolder of :func:`default_root`), or None when turned off."""
    root = default_root()
    return ResultCache(root / kind) if root is not None else None


class ResultCache:
    """A folder of entries ``<key>/`` (module docstring)."""

    def __init__(self, root: str | os.PathLike):
        self.root = Path(root)

    def entry(self, key: str) -> Path:
        return self.root / key

    def get(self, key: str) -> Path | None:
        """The entry of ``key`` when it is complete (its manifest names the key, every file it lists is
        there with its size), else None."""
        folder = self.entry(key)
        try:
            manifest = json.loads((folder / MANIFEST).read_text())
        except (OSError, ValueError):
            return None
        if manifest.get("key") != key:
            return None
        for rel, size in manifest.get("files", {}).items():
            p = folder / rel
            try:
                if p.stat().st_size != size:
                    return None
            except OSError:
                return None
        return folder

    def put(self, key: str, produce: Callable[[Path], Any], summary: Mapping | None = None) -> Path:
        """Make the entry of ``key``: ``produce(folder)`` writes the result's files into a temporary
        folder of the cache, which is then renamed to the entry in one step.  If another process made
        the entry meanwhile, its entry is kept and this one discarded.  A ``produce`` that raises leaves
        nothing."""
        try:
            self.root.mkdir(parents=True, exist_ok=True)
            tmp = Path(tempfile.mkdtemp(prefix=f".partial-{key[:12]}-", dir=self.root))
        except OSError as e:
            raise CacheError(f"cannot write the result cache {self.root}: {e.strerror or e}") from None
        try:
            produce(tmp)
            files = {str(p.relative_to(tmp)): p.stat().st_size for p in sorted(tmp.rglob("*")) if p.is_file()}
            doc = {"key": key, "files": files, "inputs": canonical(summary or {})}
            with open(tmp / (MANIFEST + ".tmp"), "w") as f:
                json.dump(doc, f, indent=1, sort_keys=True)
                f.flush()
                os.fsync(f.fileno())
            os.replace(tmp / (MANIFEST + ".tmp"), tmp / MANIFEST)
            target = self.entry(key)
            try:
                os.rename(tmp, target)
            except OSError:
                if self.get(key) is None:  # an incomplete folder in the way (not made by put): replace it
                    shutil.rmtree(target, ignore_errors=True)
                    os.rename(tmp, target)
            return target
        finally:
            if tmp.exists():
                shutil.rmtree(tmp, ignore_errors=True)


def cached_run(key_inputs: Mapping[str, Any], produce: Callable[[Path], Any],
               cache: "ResultCache | str | os.PathLike | None" = None) -> Path:
    """The folder of the result of ``key_inputs``: the cache's entry when there is one, else made by
    ``produce(folder)`` (which writes the result's files into ``folder``) and stored atomically.

    ``key_inputs`` is a mapping of anything :func:`canonical` takes: numbers, strings, lists and mappings
    of them, numpy arrays, and :class:`~pathlib.Path` objects, which enter by their bytes; use
    :func:`deck_inputs`, :func:`controller_inputs`, :func:`executable_fingerprint` for OpenFAST's.  Every
    input that changes the result must be in it: two calls with equal key inputs share one result.
    ``cache`` is a :class:`ResultCache`, a folder, or None for :func:`default_cache` ("openfast"); when the
    cache is turned off (``DISCON_PY_RESULT_CACHE=off``) the result is made in a new temporary folder."""
    if cache is None:
        cache = default_cache("openfast")
        if cache is None:
            folder = Path(tempfile.mkdtemp(prefix="discon_py-result-"))
            produce(folder)
            return folder
    if not isinstance(cache, ResultCache):
        cache = ResultCache(cache)
    key = key_of(key_inputs)
    found = cache.get(key)
    if found is not None:
        return found
    return cache.put(key, produce, summary(key_inputs))


def summary(key_inputs: Mapping[str, Any], limit: int = 2000) -> dict:
    """The key inputs for the manifest, each value whose JSON is longer than ``limit`` characters
    replaced by its SHA-256 (a deck's settings run to megabytes)."""
    out = {}
    for k, v in key_inputs.items():
        text = json.dumps(canonical(v), sort_keys=True)
        out[str(k)] = json.loads(text) if len(text) <= limit else {"sha256_of_json": hashlib.sha256(
            text.encode()).hexdigest()}
    return out
