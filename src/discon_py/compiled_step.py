"""The record map compiled ahead of time: an object file linked into the DISCON library.

The library's time step is the Numba @cfunc :data:`discon_py.swap.discon_step`.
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
  are renamed ``discon_py_rt_<name>`` and defined in ``csrc/numba_runtime.c``.

The build verifies what makes those runtime functions unreachable, and
refuses the object (:class:`CompiledStepError`) otherwise:

* no raise site: every per-step function is compiled with
  ``error_model="numpy"`` (:mod:`discon_py.jit`), and the module holds no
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

:mod:`discon_py.library_entry` uses the linked step when the library was
built from the package's current sources (the source hash of
:mod:`discon_py.numba_cache`, recorded at build time) and falls back on the
JIT-compiled cfunc otherwise, for instance after an edit of the law; the
environment variable ``DISCON_PY_STEP=jit`` forces the fallback.
"""
from __future__ import annotations

import json
import platform
import re
from dataclasses import asdict, dataclass
from pathlib import Path

#: the symbol of the compiled step in the library (hidden)
ENTRY = "discon_py_compiled_step"

#: prefix of the renamed Numba runtime functions (csrc/numba_runtime.c defines them)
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
})

#: the code-generation target by architecture: (LLVM cpu name, features)
BASELINE_CPU = {"x86_64": ("x86-64", ""), "AMD64": ("x86-64", ""), "aarch64": ("generic", ""),
                "arm64": ("generic", "")}

_PICKLED_EXCEPTION = ".const.picklebuf"


class CompiledStepError(RuntimeError):
    """The record map cannot be linked ahead of time (the reason is the message)."""


@dataclass(frozen=True)
class CompiledStep:
    """An emitted object file and what it was built from."""

    path: Path
    sources: str          #: :func:`discon_py.numba_cache.source_hash` of the package
    numba: str
    llvmlite: str
    cpu: str
    triple: str

    def stamp(self) -> dict:
        d = asdict(self)
        d["path"] = str(self.path)
        return d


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
            f"compile it with discon_py.jit.per_step (error_model='numpy') and remove the raise")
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


def emit(path: str | Path) -> CompiledStep:
    """Compile the record map (a fresh, uncached cfunc of the same Python
    function; the law's functions come from Numba's cache when it is warm)
    and write its object file to ``path``."""
    import llvmlite
    import llvmlite.binding as llvm
    import numba
    from numba import cfunc

    from . import swap
    from .jit import OPTIONS
    from .numba_cache import source_hash

    machine = platform.machine()
    if machine not in BASELINE_CPU:
        raise CompiledStepError(f"no baseline CPU known for the architecture '{machine}'")
    fresh = cfunc(swap.SIGNATURE, nopython=True, **{**OPTIONS, "cache": False})(swap.record_map)
    final = fresh._library._final_module  # the module Numba would JIT: the cfunc and all it calls
    module = _renamed_module(str(final), fresh.native_name)
    cpu, features = BASELINE_CPU[machine]
    target = llvm.Target.from_triple(module.triple)
    tm = target.create_target_machine(cpu=cpu, features=features, opt=3, reloc="pic", codemodel="default")
    path = Path(path)
    path.write_bytes(tm.emit_object(module))
    return CompiledStep(path=path, sources=source_hash(), numba=numba.__version__,
                        llvmlite=llvmlite.__version__, cpu=cpu, triple=module.triple)


def read_stamp(path: Path) -> dict:
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return {}
