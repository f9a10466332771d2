"""The record map compiled ahead of time: an object file linked into the DISCON library.

The library's time step is the Numba @cfunc :data:`discon_py.discon.record_map.discon_step`.
Fetching it at start-up means importing Numba (about 0.2 s) and loading the
cfunc from Numba's cache (about 0.2 s) or, with an empty cache, compiling the
whole law (about 10 s).  Instead, ``discon-py build`` asks Numba for the
final LLVM module of the same cfunc and emits it as one position-independent
object file, which the build links into ``libdiscon_py.so``.  A start-up then
imports neither Numba nor its cache, whatever state the cache is in.

The object is Numba's own code for the record map and the law (the module
Numba would otherwise JIT), with three changes made through llvmlite before
code generation, none of which touches an instruction:

* the cfunc is renamed :data:`ENTRY` and hidden (the shim calls it; the
  library does not export it);
* every other definition becomes internal, so the library exports nothing
  new and cannot collide with a Numba loaded in the same process;
* the few Numba runtime functions the cfunc's wrapper declares (its
  exception-reporting path and NRT's release of a reference-counted array)
  are renamed ``discon_py_rt_<name>`` and defined in ``discon/csrc/numba_runtime.c``.

The build verifies what makes those runtime functions unreachable, and
refuses the object (:class:`CompiledStepError`) otherwise:

* no raise site: every per-step function is compiled with
  ``error_model="numpy"`` (:mod:`discon_py.law.jit`), and the module holds no
  pickled exception (Numba stores each raise site's exception as a
  ``.const.picklebuf`` constant);
* no Numba allocation: the law works on the host's and the turbine's arrays
  (``carray`` views without a reference count), so the only external
  functions are the C library's (:data:`C_LIBRARY`) and the runtime
  functions in :data:`NUMBA_RUNTIME`.

Machine code is generated for the baseline of the architecture (x86-64:
SSE2, as any x86-64 compiler emits by default), so the library runs on any
machine of its kind; benchmarks (bench/bench_library.py) measure it against
the JIT-compiled cfunc in the same run.

:mod:`discon_py.discon.entry` uses the linked step when the library was
built from the package's current sources (the source hash of
:mod:`discon_py.discon.numba_cache`, recorded at build time) and falls back on the
JIT-compiled cfunc otherwise, for instance after an edit of the law; the
environment variable ``DISCON_PY_STEP=jit`` forces the fallback.
"""
from __future__ import annotations

import hashlib
import json
import os
import platform
import re
import subprocess
import sys
from pathlib import Path

#: the symbol of the compiled step in the library (hidden)
ENTRY = "discon_py_compiled_step"

#: prefix of the renamed Numba runtime functions (discon/csrc/numba_runtime.c defines them)
RUNTIME_PREFIX = "discon_py_rt_"

#: Numba runtime functions the cfunc's wrapper may declare: the exception
#: path (reached only if a callee raised) and NRT's release of a
#: reference-counted array (reached only for an array Numba allocated)
NUMBA_RUNTIME = frozenset({
    "numba_gil_ensure", "numba_gil_release", "numba_unpickle", "numba_do_raise",
    "numba_runtime_build_excinfo_struct", "PyErr_WriteUnraisable", "PyErr_Clear", "PyErr_SetString",
    "PyErr_SetNone", "PyUnicode_FromString", "PyBytes_FromStringAndSize", "Py_DecRef",
    "NRT_Free", "NRT_MemInfo_call_dtor",
})
#: Python exception types the wrapper's exception path reads (never reached either)
NUMBA_RUNTIME_DATA = frozenset({"PyExc_StopIteration", "PyExc_RuntimeError", "PyExc_SystemError"})

#: C library functions the compiled step may call (libm and the memory functions)
C_LIBRARY = frozenset({
    "memset", "memcpy", "memmove", "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh",
    "tanh", "exp", "expm1", "log", "log1p", "log10", "log2", "pow", "sqrt", "cbrt", "hypot", "fmod",
    "floor", "ceil", "round", "trunc", "rint", "nearbyint", "copysign", "fmin", "fmax", "exp2", "ldexp",
    "sincos",  # LLVM's code generator fuses sin(x) and cos(x) of one angle (the IPC's Coleman transform)
})

#: the code-generation target by architecture: (LLVM cpu name, features)
BASELINE_CPU = {"x86_64": ("x86-64", ""), "AMD64": ("x86-64", ""), "aarch64": ("generic", ""),
                "arm64": ("generic", "")}

_PICKLED_EXCEPTION = ".const.picklebuf"


class CompiledStepError(RuntimeError):
    """The record map cannot be linked ahead of time (the reason is the message)."""


def _renamed_module(ir: str, entry_name: str):
    """Parse the cfunc's final module and apply the renames described above."""
    import llvmlite.binding as llvm

    module = llvm.parse_assembly(ir)
    entry = None
    for fn in module.functions:
        name = fn.name
        if name == entry_name:
            entry = fn
        elif fn.is_declaration:
            if name.startswith("llvm.") or name in C_LIBRARY:
                continue
            if name in NUMBA_RUNTIME:
                fn.name = RUNTIME_PREFIX + name
                continue
            raise CompiledStepError(f"the compiled step calls '{name}', which is neither a C library "
                                    f"function nor a known Numba runtime function (an allocation or a "
                                    f"Python call in the law?)")
        else:
            fn.linkage = llvm.Linkage.internal
    if entry is None:
        raise CompiledStepError(f"the cfunc '{entry_name}' is not in its own module")
    if _PICKLED_EXCEPTION in ir:
        sites = len(re.findall(r"^@\"?" + re.escape(_PICKLED_EXCEPTION) + r"[\w.]*\"? = ", ir, re.M))
        raise CompiledStepError(
            f"the compiled step has {sites} raise site(s): a per-step function can raise an exception; "
            f"compile it with discon_py.law.jit.per_step (error_model='numpy') and remove the raise")
    for gv in module.global_variables:
        if gv.is_declaration:
            if gv.name in NUMBA_RUNTIME_DATA:
                gv.name = RUNTIME_PREFIX + gv.name
                continue
            raise CompiledStepError(f"the compiled step reads the external variable '{gv.name}'")
        gv.linkage = llvm.Linkage.internal
    entry.name = ENTRY
    entry.visibility = llvm.Visibility.hidden
    module.verify()
    return module


def emit(path: str | Path) -> dict:
    """Compile the record map (a fresh, uncached cfunc of the same Python
    function; the law's functions come from Numba's cache when it is warm),
    write its object file to ``path`` and return its stamp.

    Run it in a process that has not imported the law before (as
    :func:`emit_in_subprocess` does): the stamp's source hash must describe
    the code Numba compiled, so it is taken before the law is imported and
    checked again after the object is written."""
    import llvmlite
    import llvmlite.binding as llvm
    import numba
    from numba import cfunc

    from .numba_cache import source_hash
    sources = source_hash()
    from ..law.jit import OPTIONS
    from . import record_map

    machine = platform.machine()
    if machine not in BASELINE_CPU:
        raise CompiledStepError(f"no baseline CPU known for the architecture '{machine}'")
    fresh = cfunc(record_map.SIGNATURE, nopython=True, **{**OPTIONS, "cache": False})(record_map.record_map)
    final = fresh._library._final_module  # the module Numba would JIT: the cfunc and all it calls
    module = _renamed_module(str(final), fresh.native_name)
    cpu, features = BASELINE_CPU[machine]
    target = llvm.Target.from_triple(module.triple)
    tm = target.create_target_machine(cpu=cpu, features=features, opt=3, reloc="pic", codemodel="default")
    data = tm.emit_object(module)
    if source_hash() != sources:
        raise CompiledStepError("the package's sources changed while the step was compiled; build again")
    Path(path).write_bytes(data)
    return {"sources": sources, "object_sha256": hashlib.sha256(data).hexdigest(), "machine": machine,
            "cpu": cpu, "triple": module.triple, "numba": numba.__version__, "llvmlite": llvmlite.__version__}


def _versions() -> dict:
    from importlib.metadata import PackageNotFoundError, version
    out = {}
    for name in ("numba", "llvmlite"):
        try:
            out[name] = version(name)
        except PackageNotFoundError:
            out[name] = None
    return out


def stamp_is_current(stamp: dict, obj: Path) -> bool:
    """Whether the object ``obj`` with ``stamp`` is the step of the package's
    current sources, for this machine and these Numba and llvmlite versions."""
    from .numba_cache import source_hash
    if not stamp or not obj.is_file():
        return False
    versions = _versions()
    try:
        digest = hashlib.sha256(obj.read_bytes()).hexdigest()
    except OSError:
        return False
    return (stamp.get("sources") == source_hash() and stamp.get("object_sha256") == digest
            and stamp.get("machine") == platform.machine() and stamp.get("numba") == versions["numba"]
            and stamp.get("llvmlite") == versions["llvmlite"])


def emit_in_subprocess(obj: Path, stamp_path: Path, timeout: float = 900.0) -> dict:
    """Emit the object and its stamp in a fresh interpreter (see :func:`emit`);
    both files are replaced atomically, the object first, so an interrupted
    build leaves a stamp whose object digest does not match."""
    if _versions()["numba"] is None:
        raise CompiledStepError("Numba is not installed in the build environment")
    staged_obj = obj.with_name(f".{obj.name}.{os.getpid()}.tmp")
    staged_stamp = stamp_path.with_name(f".{stamp_path.name}.{os.getpid()}.tmp")
    # this very package, first on sys.path once site initialisation is over (a
    # PYTHONPATH entry can be dropped again by a build front end's site hooks)
    bootstrap = (f"import sys; sys.path.insert(0, {str(Path(__file__).resolve().parents[2])!r}); "
                 "from discon_py.discon.compiled_step import _main; sys.exit(_main(sys.argv[1:]))")
    try:
        proc = subprocess.run([sys.executable, "-c", bootstrap, str(staged_obj), str(staged_stamp)],
                              capture_output=True, text=True, timeout=timeout)
        if proc.returncode != 0:
            lines = [line for line in proc.stderr.strip().splitlines() if line.strip()]
            last = lines[-1] if lines else f"the emitting interpreter exited with {proc.returncode}"
            raise CompiledStepError(last.removeprefix("CompiledStepError: "))
        stamp = read_stamp(staged_stamp)
        os.replace(staged_obj, obj)
        os.replace(staged_stamp, stamp_path)
    finally:
        staged_obj.unlink(missing_ok=True)
        staged_stamp.unlink(missing_ok=True)
    return stamp


def read_stamp(path: Path) -> dict:
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return {}


def _main(argv: list[str]) -> int:
    obj, stamp_path = Path(argv[0]), Path(argv[1])
    try:
        stamp = emit(obj)
    except CompiledStepError as e:
        print(f"CompiledStepError: {e}", file=sys.stderr)
        return 2
    stamp_path.write_text(json.dumps(stamp, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(_main(sys.argv[1:]))
