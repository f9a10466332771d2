"""The DISCON library's start-up (issue 30: the first call within 50 ms).

A pack's first call needs no Python and meets the target (bench/bench_library.py
--startup-only measures it; here a generous bound in a fresh C host process).  A
YAML file's first call starts CPython and numpy and cannot (BENCHMARKS.md): these
tests hold what was cut from it, so that a regression shows: no heavy module
(Numba with the compiled step linked, SciPy, matplotlib, pandas, Dask, tqdm,
openfast-io, importlib.metadata, the build machinery, the simulator, study,
OpenFAST, tuning, identification and design layers) is imported on the way, the YAML file is parsed by
libyaml, and the interpreter the library starts loads numpy with one BLAS thread,
leaving the host's environment as it was.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from host_runner import run_host
from library_support import full_features, input_sequence, load_params, step_lines, write_parameters

from discon_py.discon import pack
from discon_py.law.signals import INPUTS
from discon_py.params import parameter_file

ROOT = Path(__file__).resolve().parents[1]
CTYPES_HOST = Path(__file__).resolve().parent / "ctypes_host.py"

#: modules the first call of a YAML turbine must not import (top-level names, and importlib.metadata)
HEAVY = {"numba", "llvmlite", "scipy", "matplotlib", "pandas", "dask", "distributed", "tqdm", "openfast_io",
         "rainflow", "mpi4py", "hypothesis", "importlib.metadata", "discon_py.discon.build", "discon_py.sim",
         "discon_py.study", "discon_py.openfast", "discon_py.tuning", "discon_py.design", "discon_py.identify"}


def script(*lines: str) -> str:
    return "\n".join(lines) + "\n"


@pytest.fixture(scope="module")
def files(tmp_path_factory, library):
    d = tmp_path_factory.mktemp("startup")
    ps = full_features(load_params("usflowt"))
    yaml_path = write_parameters(ps, d / "full.yaml")
    return ps, yaml_path, pack.write_pack(yaml_path, d / "full.dpk")


def test_a_pack_starts_within_50_ms(library, pack_library, host, files, tmp_path):
    """dlopen plus the first call, in a fresh C host process, best of three, for both library forms."""
    ps, _, dpk = files
    seq = input_sequence(ps, 1, 0.02)
    for lib in (library, pack_library):
        totals = []
        for k in range(3):
            run = run_host(host, lib, script("load", f"turbine 0 {dpk} {tmp_path}/S{k}", *step_lines(seq)),
                           tmp_path, env={})
            assert run.returncode == 0 and run.calls[0].fail == 0, (run.stderr, run.calls[:1])
            totals.append(run.loads[0] + run.calls[0].seconds)
        assert min(totals) < 0.050, (lib.name, totals)


def test_a_yaml_first_call_imports_no_heavy_module(library, files, tmp_path):
    """A Python host of this environment (ctypes): the library opens the YAML turbine in the host's
    interpreter, so the host's sys.modules afterwards holds everything the first call imported."""
    ps, yaml_path, _ = files
    seq = input_sequence(ps, 2, 0.02)
    steps = [{"status": j and 1, "records": {str(s.record): float(seq[s.name][j]) for s in INPUTS}} for j in range(2)]
    job = {"library": str(library), "watch": [45],
           "turbines": [{"infile": str(yaml_path), "root": str(tmp_path / "Y"), "steps": steps}]}
    (tmp_path / "job.json").write_text(json.dumps(job))
    env = {k: v for k, v in os.environ.items() if not k.startswith(("DISCON_PY_STEP",))}
    proc = subprocess.run([sys.executable, str(CTYPES_HOST), str(tmp_path / "job.json"), str(tmp_path / "r.json")],
                          capture_output=True, text=True, timeout=300, env=env, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr[-3000:]
    result = json.loads((tmp_path / "r.json").read_text())
    assert [f for f, _, _ in result["turbines"][0]] == [0, 0], result["turbines"][0]
    modules = set(result["modules"])
    assert "discon_py.discon.entry" in modules and "yaml" in modules  # the path the test stands for was taken
    imported = sorted(m for m in modules if m in HEAVY or m.split(".")[0] in HEAVY
                      or any(m.startswith(h + ".") for h in HEAVY))
    assert imported == [], imported


def test_parameter_files_are_parsed_by_libyaml_as_by_the_pure_python_parser():
    if not yaml.__with_libyaml__:
        pytest.skip("this PyYAML was built without libyaml: the pure-Python parser is used")
    assert issubclass(parameter_file._Loader, yaml.CSafeLoader)

    class PurePython(yaml.SafeLoader):
        yaml_implicit_resolvers = parameter_file._Loader.yaml_implicit_resolvers
        yaml_constructors = parameter_file._Loader.yaml_constructors

    shipped = sorted((ROOT / "params").rglob("*.yaml"))
    assert len(shipped) >= 5
    for path in shipped:
        text = path.read_text()
        fast, slow = yaml.load(text, Loader=parameter_file._Loader), yaml.load(text, Loader=PurePython)
        assert fast == slow, path
    assert yaml.load("a: 1e8\nb: [1, 2.5e-3]\nc: 12", Loader=parameter_file._Loader) == {"a": 1e8, "b": [1, 2.5e-3],
                                                                                        "c": 12}


@pytest.mark.parametrize("host_setting", [None, "2"], ids=["unset", "host-set-2"])
def test_the_started_interpreter_loads_numpy_with_one_blas_thread(library, host, files, tmp_path, host_setting):
    """The C host's YAML turbine (log off): the process has one thread after the first call (no BLAS pool)
    and OPENBLAS_NUM_THREADS unset again; a host that sets it keeps its own setting and pool (a second
    thread where the machine has two cores: the test can only tell the difference there)."""
    ps, yaml_path, _ = files
    seq = input_sequence(ps, 3, 0.02)
    env = {k: v for k, v in os.environ.items() if k not in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS")}
    if host_setting is not None:
        env["OPENBLAS_NUM_THREADS"] = host_setting
    run = run_host(host, library, script("load", f"turbine 0 {yaml_path} {tmp_path}/B", *step_lines(seq),
                                         "status Threads", "getenv OPENBLAS_NUM_THREADS"), tmp_path, env=env)
    assert run.returncode == 0, run.stderr
    assert all(c.fail == 0 for c in run.calls), [c.message for c in run.calls if c.fail][:1]
    lines = run.text.splitlines()
    if host_setting is None:
        assert "S Threads 1" in lines and "G OPENBLAS_NUM_THREADS" in lines, lines[-2:]
    else:
        pool = min(2, len(os.sched_getaffinity(0)))  # OpenBLAS caps its pool at the cores it may use
        assert f"S Threads {pool}" in lines and "G OPENBLAS_NUM_THREADS 2" in lines, lines[-2:]
    np.testing.assert_array_equal(np.isfinite([c.values for c in run.calls]).all(), True)
