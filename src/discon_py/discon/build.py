"""Build the DISCON shared library ``libdiscon_py.so`` with cffi's embedding mode.

The library is the C sources in ``discon/csrc/`` (:func:`c_sources`: the entry point
``DISCON`` and its hot path in ``discon_shim.c``, which cffi compiles as its module
source, and the files ``discon_py_internal.h`` lists beside it) plus three
functions implemented in Python and exported through cffi
(:func:`discon_py.discon.entry.open_turbine` / ``close_turbine`` / ``check_checkpoint``),
which the shim calls once per turbine at start-up, at the final call and on
a restart.  The time step itself never enters Python: the shim calls the Numba-compiled record map
through a function pointer, either the copy linked into the library ahead of
time (:mod:`discon_py.discon.compiled_step`, with ``discon/csrc/numba_runtime.c``) or, when
the package's sources changed since the build, the JIT-compiled
:data:`discon_py.discon.record_map.discon_step`.

The object file of the compiled step is kept next to the library
(``discon_py_step.o`` and its ``.json`` stamp) and emitted again only when
the package's sources or the Numba version change.  When it cannot be
emitted (Numba missing from a build environment, or a check of
:mod:`discon_py.discon.compiled_step` failing) the library is built without it, the
reason is printed and recorded in the build stamp, and every start-up uses
the JIT-compiled step.

At build time this module writes ``discon_py_tables.h``, a C header of the
fault texts (:mod:`discon_py.law.faults`) and input signal records
(:mod:`discon_py.law.signals`), so the C side names records and faults without
repeating control knowledge, and records which Python the library starts:

* ``discon-py build`` and ``make lib`` record ``sys.executable``, the Python
  of the environment they run in;
* ``pip install`` (a non-editable install builds the library in a temporary,
  isolated environment whose Python is not the one that will run it) records
  nothing; the library then finds the Python of the environment it is
  installed in from its own location (``<prefix>/lib/pythonX.Y/site-packages/
  discon_py/lib/`` -> ``<prefix>/bin/pythonX.Y``);
* the environment variable ``DISCON_PY_PYTHON`` overrides both at run time.

The library goes to ``discon_py/lib/libdiscon_py.so`` inside the package
(:func:`library_path`).  A build is skipped when the library is up to date
with its inputs (sources, generated header, compiler flags) unless forced.

Beside it the build makes the **pack-only library** ``libdiscon_py_pack.so``
(:func:`pack_library_path`, :func:`build_pack_library`): the same C sources,
generated header and compiled step, compiled with the C compiler alone (no
cffi) and with ``csrc/python_absent.c`` in place of ``python_start.c``, so it
links no Python (its NEEDED list is libc's and libm's).  It reads packs
(``discon-py pack``) only; a YAML file or a DISCON.IN given to it is refused
at the first call, saying what to do.  It needs the compiled step: a build
without one makes no pack-only library.
"""
from __future__ import annotations

import hashlib
import json
import os
import re
import shutil
import sys
import sysconfig
import tempfile
from pathlib import Path

from .tables import fault_and_input_tables, tables_digest  # noqa: F401  (re-exported: the header's tables)

LIBRARY_NAME = "libdiscon_py.so"
MODULE_NAME = "_discon_py_embedded"
HEADER_NAME = "discon_py_tables.h"
OBJECT_NAME = "discon_py_step.o"
OBJECT_STAMP = OBJECT_NAME + ".json"
SHIM_NAME = "discon_shim.c"
RUNTIME_NAME = "numba_runtime.c"
PYTHON_START_NAME = "python_start.c"
PYTHON_ABSENT_NAME = "python_absent.c"
PACK_LIBRARY_NAME = "libdiscon_py_pack.so"
INTERNAL_HEADER = "discon_py_internal.h"

_PACKAGE = Path(__file__).resolve().parents[1]  # the discon_py package

_STRUCT = re.compile(r"^struct discon_py_turbine \{.*?^\};", re.M | re.S)


def struct_cdef(c_source: str) -> str:
    """The struct the Python side fills for the shim, as cffi's cdef: taken
    from the C source itself (``discon_py_internal.h``), so it is declared once."""
    m = _STRUCT.search(c_source)
    if m is None:
        raise RuntimeError(f"struct discon_py_turbine not found in {INTERNAL_HEADER} or {SHIM_NAME}")
    return m.group(0) + "\n"


#: functions implemented in Python, called by the shim (never on the time step)
EMBEDDING_API = """
int discon_py_open(const char *parameter_file, const char *root, struct discon_py_turbine *turbine,
                   char *message, int message_size);
int discon_py_close(const char *root);
int discon_py_check_checkpoint(const char *root, const char *checkpoint, const double *params, int n_params,
                               const double *state, int n_state, char *message, int message_size);
int discon_py_check_cached_checkpoint(const char *source, const char *checkpoint, const double *record,
                                      int n_record, const double *params, int n_params, const double *state,
                                      int n_state, char *message, int message_size);
"""

#: run once, by cffi, the first time the shim calls into Python; {paths}: where the
#: building environment had discon_py and its dependencies (:func:`search_paths`)
INIT_TEMPLATE = """
import sys as _sys
import traceback as _traceback
from {module} import ffi

#: where the environment that built the library had discon_py and its dependencies
_BUILD_PATHS = {paths!r}


def _import_entry():
    from discon_py.discon import entry
    return entry


try:
    try:
        _entry = _import_entry()
    except ImportError:
        # a Python of another environment (of the same version: the shim checked it): look, after its own
        # paths, where the environment that built the library has discon_py, numpy and Numba
        _added = [p for p in _BUILD_PATHS if p not in _sys.path]
        if not _added:
            raise
        for _name in [m for m in _sys.modules if m == "discon_py" or m.startswith("discon_py.")]:
            del _sys.modules[_name]
        _sys.path.extend(_added)
        _entry = _import_entry()
    _startup_error = None
except BaseException as _e:
    _entry = None
    _startup_error = ("the embedded Python could not import discon_py.discon.entry: "
                      + "".join(_traceback.format_exception_only(type(_e), _e)).strip()
                      + " (sys.executable = " + _sys.executable
                      + ("; also looked in " + ", ".join(_BUILD_PATHS) if _BUILD_PATHS else "")
                      + "): install discon_py into this Python's environment (" + _sys.executable
                      + " -m pip install discon_py, with numpy, numba, cffi and pyyaml), point DISCON_PY_PYTHON "
                      + "at the python of an environment that has it, or convert the parameter file to a pack "
                      + "with `discon-py pack FILE -o FILE.dpk` (the library reads a pack without Python)")


def _write(message, size, text):
    data = text.encode("utf-8", "replace")[:max(size - 1, 0)]
    if size > 0:
        ffi.memmove(message, data + b"\\0", len(data) + 1)


@ffi.def_extern()
def discon_py_open(parameter_file, root, turbine, message, message_size):
    if _entry is None:
        _write(message, message_size, _startup_error)
        return -2
    return _entry.open_turbine(ffi, parameter_file, root, turbine, message, message_size)


@ffi.def_extern()
def discon_py_check_checkpoint(root, checkpoint, params, n_params, state, n_state, message, message_size):
    if _entry is None:
        return -2
    return _entry.check_checkpoint(ffi, root, checkpoint, params, n_params, state, n_state, message, message_size)


@ffi.def_extern()
def discon_py_check_cached_checkpoint(source, checkpoint, record, n_record, params, n_params, state, n_state,
                                      message, message_size):
    if _entry is None:
        _write(message, message_size, _startup_error)
        return -2
    return _entry.check_cached_checkpoint(ffi, source, checkpoint, record, n_record, params, n_params, state,
                                          n_state, message, message_size)


@ffi.def_extern()
def discon_py_close(root):
    if _entry is None:
        return -2
    return _entry.close_turbine(ffi, root)
"""


def search_paths(python: str) -> list[str]:
    """Where the environment running this build has discon_py and its dependencies (the
    folder holding the package, then site-packages): the embedded start-up looks there
    when the host's Python is of another environment.  Only for a build that runs the
    library's own Python (``discon-py build``); a ``pip install`` builds in a temporary
    environment, and records none."""
    if python != sys.executable:
        return []
    paths = [str(_PACKAGE.parent)]
    for key in ("purelib", "platlib"):
        p = sysconfig.get_paths()[key]
        if p not in paths:
            paths.append(p)
    return paths


def init_code(python: str) -> str:
    """The embedded start-up code of a library that starts ``python``."""
    return INIT_TEMPLATE.format(module=MODULE_NAME, paths=search_paths(python))


def library_path() -> Path:
    """Absolute path of the built library (it may not exist yet)."""
    return _PACKAGE / "lib" / LIBRARY_NAME


def pack_library_path() -> Path:
    """Absolute path of the pack-only library, built beside :func:`library_path` (it may not exist yet)."""
    return library_path().with_name(PACK_LIBRARY_NAME)


def c_source_path(name: str = SHIM_NAME) -> Path:
    """``discon/csrc/<name>``: the C sources ship inside the package."""
    candidate = Path(__file__).resolve().parent / "csrc" / name
    if candidate.exists():
        return candidate
    raise FileNotFoundError(f"{name} not found in the discon_py package ({candidate.parent})")


def shim_source_path() -> Path:
    """``discon/csrc/discon_shim.c``: in the source tree, or shipped inside the package."""
    return c_source_path(SHIM_NAME)


def c_sources() -> dict[str, str]:
    """The text of every C source and header of the library, by file name
    (``discon/csrc/*.c`` and ``*.h``; ``numba_runtime.c``, linked only with the
    compiled step, and ``python_absent.c``, the pack-only library's, are not among them)."""
    directory = shim_source_path().parent
    return {path.name: path.read_text() for path in sorted(directory.iterdir())
            if path.suffix in (".c", ".h") and path.name not in (RUNTIME_NAME, PYTHON_ABSENT_NAME)}


def _c_string(text: str) -> str:
    return json.dumps(text)  # a JSON string literal is a valid C string literal for our texts


def law_constants() -> list[str]:
    """The header's defines of what a pack's first call needs besides the pack
    (csrc/pack_reader.c): the layouts' hash, the pack format, the state and io
    vector layout that :func:`discon_py.discon.entry.open_turbine` hands over."""
    from ..law.faults import STEP_COMPLETED
    from ..law.signals import IO_OUTPUTS, IO_SIZE, O
    from ..law.state import STATE_SIZE, S
    from ..params.record import RECORD_SIZE
    from ..law.state import layout_hash
    from .pack_format import FORMAT_VERSION, MAGIC, MAX_BYTES
    from . import pack_cache_format as pack_cache
    return [
        f"#define DISCON_PY_LAYOUT_HASH {_c_string(layout_hash())}",
        f"#define DISCON_PY_PACK_MAGIC {_c_string(MAGIC.rstrip(bytes(1)).decode())}",
        f"#define DISCON_PY_PACK_VERSION {FORMAT_VERSION}",
        f"#define DISCON_PY_PACK_MAX_BYTES {MAX_BYTES}",
        f"#define DISCON_PY_PACK_CACHE_MAGIC {_c_string(pack_cache.MAGIC.rstrip(bytes(1)).decode())}",
        f"#define DISCON_PY_PACK_CACHE_VERSION {pack_cache.VERSION}",
        f"#define DISCON_PY_PACK_CACHE_SUFFIX {_c_string(pack_cache.SUFFIX)}",
        f"#define DISCON_PY_PACK_CACHE_VARIABLE {_c_string(pack_cache.CACHE_VARIABLE)}",
        *[f"#define DISCON_PY_PACK_CACHE_{kind.name} {int(kind)}" for kind in pack_cache.Kind],
        f"#define DISCON_PY_RECORD_SIZE {RECORD_SIZE}",
        f"#define DISCON_PY_STATE_SIZE {STATE_SIZE}",
        f"#define DISCON_PY_STEP_COMPLETED {STEP_COMPLETED}",
        f"#define DISCON_PY_IO_FIRST {int(S.inputs)}",
        f"#define DISCON_PY_IO_SIZE {IO_SIZE}",
        f"#define DISCON_PY_IO_OUTPUTS {IO_OUTPUTS}",
        f"#define DISCON_PY_STATE_FAULT_DETAIL {int(S.fault_detail)}",
        f"#define DISCON_PY_OUTPUT_FAULT_INPUT {int(O.fault_input)}",
    ]


#: kinds of a record slot range in the header's DISCON_PY_SLOTS (csrc/pack_reader.c checks a pack by them)
SLOT_KINDS = {"float": 0, "int": 1, "bool": 2, "enum": 3, "array": 4, "derived": 5, "table": 6}


def _c_double(x: float | None, default: str) -> str:
    return default if x is None else repr(float(x))


def parameter_slots() -> list[str]:
    """The header's table of the record's slot ranges, from the declarations
    (:mod:`discon_py.params.declarations`): offset, slots, kind, range, choices,
    capacity and key, so the shim can check a pack and name the key it refuses."""
    from ..params.record import DERIVED, PACKED, TABLE, P
    rows = []
    for p in PACKED:
        rows.append((int(P[p.name]), p.size, SLOT_KINDS[p.kind], _c_double(p.minimum, "-INFINITY"),
                     _c_double(p.maximum, "INFINITY"), int(p.exclusive_minimum), len(p.choices), p.capacity,
                     int(p.increasing), p.key))
    for name in DERIVED:
        rows.append((int(P[name]), 1, SLOT_KINDS["derived"], "-INFINITY", "INFINITY", 0, 0, 0, 0, f"{name} (derived)"))
    for name, size in TABLE.items():
        rows.append((int(P[name]), size, SLOT_KINDS["table"], "-INFINITY", "INFINITY", 0, 0, 0, 0,
                     f"{name} (turbine.performance_table)"))
    return [
        "struct discon_py_slot { int offset; int size; int kind; double minimum; double maximum; "
        "int exclusive_minimum; int n_choices; int capacity; int increasing; const char *key; };",
        f"#define DISCON_PY_N_SLOTS {len(rows)}",
        "static const struct discon_py_slot DISCON_PY_SLOTS[] = {",
        *[f"    {{{o}, {n}, {k}, {lo}, {hi}, {ex}, {nc}, {cap}, {inc}, {_c_string(key)}}},"
          for o, n, k, lo, hi, ex, nc, cap, inc, key in rows],
        "};",
    ]


def header_text(python: str, compiled_sources: str = "") -> str:
    """The generated C header (``python``: recorded interpreter, "" to derive it;
    ``compiled_sources``: source hash of the linked compiled step, "" if none)."""
    from ..law.faults import Fault
    from ..law.signals import I
    faults, inputs = fault_and_input_tables()
    lines = [
        "/* generated by discon_py.discon.build from discon_py.law.faults and discon_py.law.signals: do not edit */",
        "#ifndef DISCON_PY_TABLES_H",
        "#define DISCON_PY_TABLES_H",
        f"#define DISCON_PY_BUILD_PYTHON {_c_string(python)}",
        f"#define DISCON_PY_TABLES_HASH {_c_string(tables_digest())}",
        f"#define DISCON_PY_HAS_COMPILED_STEP {1 if compiled_sources else 0}",
        f"#define DISCON_PY_COMPILED_STEP_SOURCES {_c_string(compiled_sources)}",
        f"#define PY_VERSION_SHORT {_c_string(f'{sys.version_info[0]}.{sys.version_info[1]}')}",
        f"#define DISCON_PY_SEARCH_PATHS {_c_string(repr(search_paths(python)))}",
        "#define DISCON_PY_MIN_RECORDS 129  /* an array too small to hold record 129 cannot state its size */",
        f"#define DISCON_PY_FAULT_RECORD_UNAVAILABLE ({int(Fault.RECORD_UNAVAILABLE)})",
        f"#define DISCON_PY_INPUT_TIME {int(I.time)}",
        f"#define DISCON_PY_N_FAULTS {len(faults)}",
        f"#define DISCON_PY_N_INPUTS {len(inputs)}",
        *law_constants(),
        *parameter_slots(),
        "struct discon_py_fault_text { int code; const char *name; const char *text; };",
        "struct discon_py_input_text { const char *name; const char *unit; int record; };",
        "static const struct discon_py_fault_text DISCON_PY_FAULTS[] = {",
        *[f"    {{{code}, {_c_string(name)}, {_c_string(text)}}}," for code, name, text in faults],
        "};",
        "static const struct discon_py_input_text DISCON_PY_INPUTS[] = {",
        *[f"    {{{_c_string(name)}, {_c_string(unit)}, {record}}}," for name, unit, record in inputs],
        "};",
        "#endif",
        "",
    ]
    return "\n".join(lines)


def c_compiler() -> list[str]:
    """The C compiler of the pack-only library: ``$CC``, else the one Python was built with, else ``cc``."""
    import shlex
    return shlex.split(os.environ.get("CC") or sysconfig.get_config_var("CC") or "cc")


def _pack_library_command(sources: list[Path], include_dir: Path, step_object: Path, output: Path) -> list[str]:
    """The compiler command of the pack-only library: the shim's sources as plain C (hidden by default, DISCON
    exported), linked with the C runtime only; ``-z defs`` makes a symbol no C library defines (a Python one)
    fail the link instead of the first call."""
    options = _compiler_options()
    return [*c_compiler(), *options["extra_compile_args"], "-fPIC", "-fvisibility=hidden", "-shared",
            f"-I{include_dir}", "-o", str(output), *map(str, sources), str(step_object),
            "-Wl,-z,defs", "-Wl,-z,nodelete", *[f"-l{name}" for name in options["libraries"]]]


def _compiler_options() -> dict:
    libdir = sysconfig.get_config_var("LIBDIR") or ""
    return {
        "extra_compile_args": ["-O2", "-std=gnu11", "-Wall", "-Wno-unused-function", "-Wno-format-truncation"],
        "extra_link_args": [f"-Wl,-rpath,{libdir}", "-Wl,-z,nodelete"],
        "library_dirs": [libdir] if libdir else [],
        "libraries": ["pthread", "dl", "m"],
    }


def _ffi(sources: dict[str, str], include_dir: Path, step_object: Path | None, init: str):
    """cffi's builder: ``sources[SHIM_NAME]`` as the module's source, the other
    ``.c`` files (written to ``include_dir`` with the headers) compiled beside it."""
    import cffi
    ffi = cffi.FFI()
    ffi.cdef(struct_cdef(sources.get(INTERNAL_HEADER, "") + "\n" + sources[SHIM_NAME]))
    ffi.embedding_api(EMBEDDING_API)
    others = [str(include_dir / name) for name in sorted(sources) if name.endswith(".c") and name != SHIM_NAME]
    linked = {"sources": [*others, str(c_source_path(RUNTIME_NAME))], "extra_objects": [str(step_object)]} \
        if step_object is not None else {"sources": others}
    ffi.set_source(MODULE_NAME, sources[SHIM_NAME], include_dirs=[str(include_dir)], **linked,
                   **_compiler_options())
    ffi.embedding_init_code(init)
    return ffi


def compiled_step(directory: Path, verbose: bool = False, force: bool = False) -> tuple[dict | None, str]:
    """The compiled step's object file in ``directory`` and its stamp (with
    ``path`` set to the object), emitted again unless it is current (or
    ``force``); ``(None, reason)`` when it cannot be emitted."""
    from .compiled_step import CompiledStepError, emit_in_subprocess, read_stamp, stamp_is_current
    stamp_path = directory / OBJECT_STAMP
    obj = directory / OBJECT_NAME
    stamp = read_stamp(stamp_path)
    if force or not stamp_is_current(stamp, obj):
        directory.mkdir(parents=True, exist_ok=True)
        try:
            stamp = emit_in_subprocess(obj, stamp_path)
        except CompiledStepError as e:
            return None, str(e)
        except Exception as e:  # noqa: BLE001 - emitting uses Numba internals; a new Numba may break them
            return None, f"emitting the compiled step failed: {type(e).__name__}: {e}"
        if verbose:
            print(f"discon_py: emitted the compiled step {obj} ({stamp['cpu']}, Numba {stamp['numba']})")
    return dict(stamp, path=str(obj)), ""


def build_library(verbose: bool = False, force: bool = False, target: str | os.PathLike | None = None,
                  python: str | None = None, warm_cache: bool | None = None,
                  shim_source: str | None = None, sources: dict[str, str] | None = None,
                  pack_only: bool = True) -> Path:
    """Build (or keep, if up to date) the DISCON library; returns its path.

    ``target``: where to put the library (default :func:`library_path`);
    ``python``: the interpreter the library starts (default ``sys.executable``;
    "" makes the library derive it from where it is installed);
    ``force``: build again even if up to date, and emit the compiled step again;
    ``warm_cache``: also compile the JIT record map (:mod:`discon_py.discon.record_map`)
    into Numba's cache, so that ``DISCON_PY_STEP=jit`` and in-process uses of
    the law start warm (default: when the library will run this Python; an
    edit of the sources clears that cache again, see
    :mod:`discon_py.discon.numba_cache`).  The compiled step linked into the library
    is emitted in any case (:func:`compiled_step`);
    ``sources``: the C sources and headers to build instead of the shipped
    ones (:func:`c_sources`), by file name, ``discon_shim.c`` among them: the
    complete set (benchmarks and tests of variants of the shim);
    ``shim_source``: the text of a modified ``discon_shim.c`` to build instead
    of the shipped one (or of the one in ``sources``);
    ``pack_only``: also build (or keep) the pack-only library beside it, from the
    same sources (:func:`build_pack_library`).
    """
    import cffi
    out = Path(target) if target is not None else library_path()
    out = out.resolve()
    python = sys.executable if python is None else python
    if warm_cache is None:
        warm_cache = python == sys.executable
    if warm_cache:
        from . import record_map as swap  # noqa: F401  (compiles, or loads from Numba's cache)
    step, reason = compiled_step(out.parent, verbose, force)
    if step is None:
        print(f"discon_py: building the library without a compiled step, every start-up will compile "
              f"the law with Numba: {reason}", file=sys.stderr)
    texts = dict(sources) if sources is not None else c_sources()
    if shim_source is not None:
        texts[SHIM_NAME] = shim_source
    built = _build(out, texts, python, verbose, force, cffi, step, reason)
    if pack_only:
        # the full library's own header: the same hashes, so both accept the same packs
        build_pack_library(built.with_name(PACK_LIBRARY_NAME), texts, built.with_name(HEADER_NAME).read_text(), step,
                           verbose, force)
    return built


def build_pack_library(out: Path, texts: dict[str, str], header: str, step: dict | None, verbose: bool = False,
                       force: bool = False) -> Path | None:
    """Build (or keep, if up to date) the pack-only library ``out`` from the full library's C sources
    ``texts`` and generated ``header`` (the same hashes: it accepts the same packs) and the compiled
    ``step``; ``None``, with the reason on stderr and no stale library left, when there is no compiled step
    or no C compiler."""
    import subprocess
    stamp = out.with_name(out.name + ".build.json")
    if step is None:
        for stale in (out, stamp):
            stale.unlink(missing_ok=True)
        print(f"discon_py: no pack-only library ({out.name}): it steps only the compiled step, which this build "
              f"lacks", file=sys.stderr)
        return None
    pack_texts = {name: text for name, text in texts.items() if name != PYTHON_START_NAME}
    pack_texts[PYTHON_ABSENT_NAME] = c_source_path(PYTHON_ABSENT_NAME).read_text()
    runtime_source = c_source_path(RUNTIME_NAME).read_text()
    digest = hashlib.sha256(json.dumps(
        [sorted(pack_texts.items()), runtime_source, header, c_compiler(), _compiler_options(), step]
    ).encode()).hexdigest()
    if not force and _up_to_date(out, stamp, digest):
        return out
    out.parent.mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(prefix="discon_py_pack_build_"))
    try:
        (work / HEADER_NAME).write_text(header)
        for name, text in pack_texts.items():
            (work / name).write_text(text)
        (work / RUNTIME_NAME).write_text(runtime_source)
        sources = [work / name for name in sorted(pack_texts) if name.endswith(".c")] + [work / RUNTIME_NAME]
        staged = out.with_name(f".{out.name}.{os.getpid()}.tmp")
        command = _pack_library_command(sources, work, Path(step["path"]), staged)
        if verbose:
            print(" ".join(command))
        try:
            done = subprocess.run(command, capture_output=True, text=True, timeout=600)
        except OSError as e:
            done = None
            error = f"{command[0]}: {e.strerror}"
        if done is None or done.returncode != 0:
            staged.unlink(missing_ok=True)
            for stale in (out, stamp):
                stale.unlink(missing_ok=True)
            print(f"discon_py: the pack-only library ({out.name}) did not build: "
                  f"{error if done is None else done.stderr.strip()[-2000:]}", file=sys.stderr)
            return None
        os.chmod(staged, 0o755)
        os.replace(staged, out)
        stamp.write_text(json.dumps({"digest": digest, "compiler": c_compiler(), "compiled_step": step}, indent=1))
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return out


def _up_to_date(out: Path, stamp: Path, digest: str) -> bool:
    """Whether ``out`` exists and its build stamp records ``digest`` (an unreadable stamp: no)."""
    if not (out.exists() and stamp.exists()):
        return False
    try:
        return json.loads(stamp.read_text()).get("digest") == digest
    except (OSError, ValueError):
        return False


def build_digest(texts: dict[str, str], python: str, step: dict | None, cffi_version: str) -> str:
    """The digest a full library's build stamp records: SHA-256 of everything :func:`_build` makes it
    from (the C sources ``texts``, the runtime source, the generated header and the embedded start-up
    code for ``python``, the compiler options, cffi's and Python's versions, the compiled ``step``)."""
    header = header_text(python, step["sources"] if step else "")
    return hashlib.sha256(json.dumps(
        [sorted(texts.items()), c_source_path(RUNTIME_NAME).read_text(), header, EMBEDDING_API, init_code(python),
         _compiler_options(), cffi_version, sys.version, step]).encode()).hexdigest()


#: what stands for the building environment's interpreter in :func:`portable_digest`
ANY_ENVIRONMENT = "<the environment that built the library>"


def portable_digest(path: str | os.PathLike | None = None) -> str | None:
    """SHA-256 of what the full library at ``path`` (default :func:`library_path`) is built from,
    without where it was built: :func:`build_digest` of the shipped C sources with the interpreter and
    the search paths of the building environment left out of the generated header and the start-up code,
    and the compiled step by what it is compiled for (machine, CPU, Numba and llvmlite), without its
    object's path, bytes or source hash.  Two checkouts' libraries of
    the same sources differ in their bytes only by those locations (the Python they start and where it
    finds discon_py, whose sources a caller accounts for by their bytes, e.g.
    :func:`discon_py.openfast.result_cache.library_sources_digest`).

    None unless the library's stamp, written after it, records the :func:`build_digest` of the shipped
    sources built by this interpreter (``sys.executable``, or none recorded): a stale library, one
    replaced since its build, one built by another environment or from other sources is told only by
    its bytes."""
    import cffi
    lib = Path(path) if path is not None else library_path()
    stamp_path = lib.with_name(lib.name + ".build.json")
    try:
        stamp = json.loads(stamp_path.read_text())
        if lib.stat().st_mtime_ns > stamp_path.stat().st_mtime_ns:
            return None  # the library was replaced after its build wrote the stamp
    except (OSError, ValueError):
        return None
    python, step = stamp.get("python"), stamp.get("compiled_step")
    if python not in (sys.executable, "") or not (step is None or isinstance(step, dict)):
        return None
    texts = c_sources()
    if stamp.get("digest") != build_digest(texts, python, step, cffi.__version__):
        return None
    # the step by what it is compiled for, not its bytes: its Python sources enter through the caller (the
    # library's, discon_py.discon.library_sources), and Numba's object names a function by a counter of
    # the compilations before it in the emitting process, so the same sources give other bytes after an
    # edit elsewhere in the package cleared Numba's cache
    unplaced = ({**{k: v for k, v in step.items() if k not in ("path", "object_sha256")}, "sources": ""}
                if step is not None else None)
    return build_digest(texts, ANY_ENVIRONMENT, unplaced, cffi.__version__)


def _build(out: Path, texts: dict[str, str], python: str, verbose: bool, force: bool, cffi, step: dict | None,
           reason: str) -> Path:
    digest = build_digest(texts, python, step, cffi.__version__)
    stamp = out.with_name(out.name + ".build.json")
    if not force and _up_to_date(out, stamp, digest):
        return out
    out.parent.mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(prefix="discon_py_build_"))
    try:
        (work / HEADER_NAME).write_text(header_text(python, step["sources"] if step else ""))
        for name, text in texts.items():
            (work / name).write_text(text)
        ffi = _ffi(texts, work, Path(step["path"]) if step else None, init_code(python))
        built = Path(ffi.compile(tmpdir=str(work), target=LIBRARY_NAME, verbose=verbose))
        staged = out.with_name(f".{out.name}.{os.getpid()}.tmp")
        shutil.copyfile(built, staged)
        os.chmod(staged, 0o755)
        os.replace(staged, out)  # atomic: a process that mapped the old file keeps it
        shutil.copyfile(work / HEADER_NAME, out.with_name(HEADER_NAME))
        stamp.write_text(json.dumps({"digest": digest, "python": python, "cffi": cffi.__version__,
                                     "compiled_step": step, "compiled_step_missing": reason}, indent=1))
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return out


def build_info(path: str | os.PathLike | None = None) -> dict:
    """What the library at ``path`` was built with (from its stamp file)."""
    lib = Path(path) if path is not None else library_path()
    stamp = lib.with_name(lib.name + ".build.json")
    return json.loads(stamp.read_text()) if stamp.exists() else {}
