"""The record map compiled ahead of time and linked into libdiscon_py.so
(discon_py.discon.compiled_step): what the build links, what it refuses, and that the
library starts and steps with it without Numba, identically to the JIT step."""
from __future__ import annotations

import os
import subprocess
from pathlib import Path

import numpy as np
import pytest
from host_runner import run_host
from library_support import (
    full_features,
    input_sequence,
    load_params,
    python_environment,
    step_lines,
    watch_line,
    write_parameters,
)
from numba import cfunc, njit, types

from discon_py.discon import compiled_step
from discon_py.discon.build import OBJECT_NAME, OBJECT_STAMP, build_info, build_library
from discon_py.discon.compiled_step import ENTRY, RUNTIME_PREFIX, CompiledStepError, _renamed_module
from discon_py.discon.entry import STEP_VARIABLE, step_choice
from discon_py.discon.numba_cache import source_hash

DT = 0.02


def _symbols(path: Path, *flags: str) -> list[tuple[str, str]]:
    out = subprocess.run(["nm", *flags, str(path)], capture_output=True, text=True, check=True).stdout
    return [(line.split()[-2], line.split()[-1]) for line in out.splitlines() if len(line.split()) >= 2]


def test_the_library_links_the_step_built_from_the_current_sources(library):
    info = build_info(library)
    assert info["compiled_step_missing"] == ""
    step = info["compiled_step"]
    assert step["sources"] == source_hash()
    assert step["cpu"] in {cpu for cpu, _ in compiled_step.BASELINE_CPU.values()}
    header = (library.parent / "discon_py_tables.h").read_text()
    assert f'#define DISCON_PY_COMPILED_STEP_SOURCES "{source_hash()}"' in header
    assert "#define DISCON_PY_HAS_COMPILED_STEP 1" in header
    # linked, but neither the step nor Numba's runtime names leave the library
    local = dict((name, kind) for kind, name in _symbols(library))
    assert local.get(ENTRY) == "t"  # a local (hidden) text symbol
    dynamic = [name for _, name in _symbols(library, "-D")]
    assert not [n for n in dynamic if n.startswith(RUNTIME_PREFIX) or n == ENTRY]
    assert not [n for n in dynamic if n.startswith(("NRT_", "numba_"))]


def test_the_object_needs_only_the_c_library_and_the_renamed_runtime(library):
    obj = Path(build_info(library)["compiled_step"]["path"])
    assert obj == library.parent / OBJECT_NAME  # the object the library was linked with
    undefined = [name for kind, name in _symbols(obj, "-u") if kind == "U"]
    assert undefined, "nm found no undefined symbol at all: not an object of the step?"
    for name in undefined:
        assert name in compiled_step.C_LIBRARY or (
            name.startswith(RUNTIME_PREFIX) and name[len(RUNTIME_PREFIX):] in
            compiled_step.NUMBA_RUNTIME | compiled_step.NUMBA_RUNTIME_DATA), name
    runtime = (Path(__file__).resolve().parents[1] / "src" / "discon_py" / "discon" / "csrc" / "numba_runtime.c").read_text()
    for name in compiled_step.NUMBA_RUNTIME | compiled_step.NUMBA_RUNTIME_DATA:
        assert RUNTIME_PREFIX + name in runtime, f"csrc/numba_runtime.c does not define {RUNTIME_PREFIX + name}"


_SIG = types.float64(types.float64, types.float64)


def test_a_step_that_can_raise_is_refused():
    def divide(a, b):
        return a / b  # Python's error model: ZeroDivisionError for b = 0

    f = cfunc(_SIG)(divide)
    with pytest.raises(CompiledStepError, match=r"1 raise site\(s\).*error_model='numpy'"):
        _renamed_module(str(f._library._final_module), f.native_name)
    g = cfunc(_SIG, error_model="numpy")(divide)
    module = _renamed_module(str(g._library._final_module), g.native_name)
    assert module.get_function(ENTRY).name == ENTRY


def test_a_step_that_allocates_is_refused():
    @njit(error_model="numpy")
    def scratch(n):
        return np.zeros(int(n)).sum()

    def allocate(a, b):
        return scratch(a) + b

    f = cfunc(_SIG, error_model="numpy")(allocate)
    with pytest.raises(CompiledStepError, match=r"calls 'NRT_MemInfo_alloc\w*'.*allocation"):
        _renamed_module(str(f._library._final_module), f.native_name)


def test_step_choice_follows_the_sources_and_the_override():
    current = source_hash()
    assert step_choice(current, {}) is True
    assert step_choice("0" * 40, {}) is False  # sources edited since the build: the JIT step
    assert step_choice("", {}) is False         # built without a compiled step
    assert step_choice(current, {STEP_VARIABLE: "jit"}) is False
    assert step_choice(current, {STEP_VARIABLE: "compiled"}) is True
    with pytest.raises(ValueError, match=r"DISCON_PY_STEP = 'compiled', but the library was built from other "
                                         r"sources.*discon-py build"):
        step_choice("0" * 40, {STEP_VARIABLE: "compiled"})
    with pytest.raises(ValueError, match=r"was built without a compiled step"):
        step_choice("", {STEP_VARIABLE: "compiled"})
    with pytest.raises(ValueError, match=r"DISCON_PY_STEP = 'fast': expected 'jit', 'compiled' or unset"):
        step_choice(current, {STEP_VARIABLE: "fast"})


def _run(host, library, ps, path, seq, tmp_path, name, env):
    watch, names = watch_line(ps)
    text = "\n".join(["load", f"turbine 0 {path} {tmp_path}/{name}", watch, "check on", *step_lines(seq),
                      "step -1"]) + "\n"
    return run_host(host, library, text, tmp_path, env=env, name=name), names


def test_compiled_and_jit_steps_give_identical_commands(library, host, tmp_path):
    # every feature, with individual pitch control (1P and 2P) and the flaps: the Coleman transform's
    # sin/cos pairs become sincos calls in the compiled object
    ps = full_features(load_params("usflowt"), ipc_mode="1p_2p", ipc_ki_1p=1e-8, ipc_kp_1p=1e-9, ipc_ki_2p=1e-8,
                       ipc_integral_limit=0.1, flap_mode="proportional", flap_kp=1e-8, flap_ki=1e-9,
                       flap_lowpass_frequency=5.0)
    path = write_parameters(ps, tmp_path / "full.yaml")
    seq = input_sequence(ps, 300, DT, seed=5)
    got = {}
    for mode in ("compiled", "jit"):
        run, names = _run(host, library, ps, path, seq, tmp_path, mode, dict(os.environ, **{STEP_VARIABLE: mode}))
        assert run.returncode == 0 and run.violations == [], (run.stderr, run.violations)
        steps = [c for c in run.calls if c.istatus in (0, 1)]
        assert [c.fail for c in steps] == [0] * 300, [c.message for c in steps if c.fail][:3]
        got[mode] = np.array([c.values for c in steps])
    assert np.array_equal(got["compiled"], got["jit"])
    assert np.ptp(got["compiled"][:, 0]) > 0.01  # the pitch command moves


def _environment_without_numba(root: Path) -> Path:
    """A Python environment (as the library finds one) where `import numba` fails."""
    python, site = python_environment(root)
    (site / "numba").mkdir()
    (site / "numba" / "__init__.py").write_text("raise ImportError('numba is blocked by this test')\n")
    return python


def test_the_library_starts_and_steps_without_numba(library, host, tmp_path):
    python = _environment_without_numba(tmp_path / "env")
    check = subprocess.run([str(python), "-c", "import numba"], capture_output=True, text=True)
    assert "numba is blocked by this test" in check.stderr
    ps = load_params("usflowt")
    path = write_parameters(ps, tmp_path / "p.yaml")
    seq = input_sequence(ps, 50, DT)
    env = dict(os.environ, DISCON_PY_PYTHON=str(python), NUMBA_CACHE_DIR=str(tmp_path / "empty_cache"))
    run, _ = _run(host, library, ps, path, seq, tmp_path, "no_numba", env)
    assert run.returncode == 0, run.stderr
    assert [c.fail for c in run.calls] == [0] * 51, [c.message for c in run.calls if c.fail][:2]
    # the JIT step needs Numba: a start-up error naming it, on every later call too
    run, _ = _run(host, library, ps, path, seq, tmp_path, "no_numba_jit", dict(env, **{STEP_VARIABLE: "jit"}))
    assert run.returncode == 0, run.stderr
    assert run.calls[0].fail == -1
    assert "Numba could not compile the record map" in run.calls[0].message
    assert "numba is blocked by this test" in run.calls[0].message
    assert all(c.fail == -1 for c in run.calls[1:])


def test_a_library_built_from_other_sources_falls_back_on_the_jit_step(host, tmp_path):
    """The shim hands the package the source hash its step was built from; a
    stale one (as after an edit of the law) makes the package choose the JIT
    step and say so, or refuse under DISCON_PY_STEP=compiled."""
    from discon_py.discon.build import c_sources
    sources = c_sources()
    marker = "info.compiled_step_sources = DISCON_PY_COMPILED_STEP_SOURCES;"
    assert sum(text.count(marker) for text in sources.values()) == 1
    stale = build_library(target=tmp_path / "stale" / "libdiscon_py.so", force=True,
                          sources={name: text.replace(marker, 'info.compiled_step_sources = "0123456789abcdef";')
                                   for name, text in sources.items()})
    ps = load_params("usflowt")
    path = write_parameters(ps, tmp_path / "p.yaml")
    seq = input_sequence(ps, 20, DT)
    env = {k: v for k, v in os.environ.items() if k != STEP_VARIABLE}
    run, _ = _run(host, stale, ps, path, seq, tmp_path, "stale", env)
    assert run.returncode == 0 and [c.fail for c in run.calls] == [0] * 21, run.stderr
    assert "built from other sources than the installed package's; stepping with the JIT-compiled law" in run.stderr
    run, _ = _run(host, stale, ps, path, seq, tmp_path, "stale_compiled", dict(env, **{STEP_VARIABLE: "compiled"}))
    assert run.calls[0].fail == -1
    assert "DISCON_PY_STEP = 'compiled', but the library was built from other sources" in run.calls[0].message


def test_a_moved_object_is_reused_and_a_damaged_one_emitted_again(library, host, tmp_path):
    """The stamp describes the object next to it (its digest, sources, machine
    and Numba version), not a path: a copied library folder reuses it, a
    damaged object is emitted again and the library still steps."""
    import json
    import shutil
    moved = tmp_path / "moved"
    moved.mkdir()
    for name in (OBJECT_NAME, OBJECT_STAMP):
        shutil.copy2(library.parent / name, moved / name)
    before = (moved / OBJECT_NAME).stat().st_mtime_ns
    lib = build_library(target=moved / "libdiscon_py.so")
    step = build_info(lib)["compiled_step"]
    assert step["path"] == str(moved / OBJECT_NAME)
    assert (moved / OBJECT_NAME).stat().st_mtime_ns == before  # reused, not emitted again

    (moved / OBJECT_NAME).write_bytes(b"not an object file")
    lib = build_library(target=moved / "libdiscon_py.so")
    stamp = json.loads((moved / OBJECT_STAMP).read_text())
    assert (moved / OBJECT_NAME).read_bytes()[:4] == b"\x7fELF"
    assert build_info(lib)["compiled_step"]["object_sha256"] == stamp["object_sha256"]
    ps = load_params("usflowt")
    path = write_parameters(ps, tmp_path / "p.yaml")
    run, _ = _run(host, lib, ps, path, input_sequence(ps, 10, DT), tmp_path, "moved",
                  dict(os.environ, **{STEP_VARIABLE: "compiled"}))
    assert run.returncode == 0 and [c.fail for c in run.calls] == [0] * 11, (run.stderr, run.calls[0].message)


def test_a_stamp_is_current_only_for_its_object_sources_machine_and_numba(library):
    import json

    from discon_py.discon.compiled_step import stamp_is_current
    obj = library.parent / OBJECT_NAME
    stamp = json.loads((library.parent / OBJECT_STAMP).read_text())
    assert stamp_is_current(stamp, obj)
    for key, other in (("sources", "0" * 40), ("machine", "sparc64"), ("numba", "0.1.0"), ("llvmlite", "0.1.0"),
                       ("object_sha256", "0" * 64)):
        assert not stamp_is_current(dict(stamp, **{key: other}), obj), key
    assert not stamp_is_current({}, obj)
    assert not stamp_is_current(stamp, obj.with_name("missing.o"))
