"""The DISCON library in any host: Python processes of this and other environments and versions (ctypes),
the child of a fork, and 16 threads at once.

Every host runs the same inputs from a YAML parameter file and from its pack
(`discon-py pack`); the commands must be the Python Controller's, bit for bit.
Where a host cannot read a YAML file (a Python of another version), the first
call must answer aviFAIL = -1 with a message saying what to do.  The pack-only
library (libdiscon_py_pack.so, no Python linked) runs the pack in a Python of any
environment or version without importing discon_py or mapping a libpython.  The C host
(tests/c/host.c, through dlopen) is covered by tests/test_library_host.py and
tests/test_library_pack.py, OpenFAST by tests/test_openfast.py
(test_openfast_received_the_library_commands, skipped without $OPENFAST).
"""
from __future__ import annotations

import glob
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import missing, openfast_executable, require_openfast_io
from host_runner import run_host
from library_support import (
    controller_commands,
    full_features,
    input_sequence,
    load_params,
    step_lines,
    watch_line,
    write_parameters,
)

from discon_py.discon import pack
from discon_py.law.signals import INPUTS

DT = 0.02
N_STEPS = 120
CTYPES_HOST = Path(__file__).resolve().parent / "ctypes_host.py"
OUR_VERSION = f"{sys.version_info[0]}.{sys.version_info[1]}"


def script(*lines: str) -> str:
    return "\n".join(lines) + "\n"


@pytest.fixture(scope="module")
def case(tmp_path_factory, library):
    """USFLOWT with every feature on: YAML file, pack, inputs, watched records and expected commands."""
    d = tmp_path_factory.mktemp("anyhost")
    ps = full_features(load_params("usflowt"))
    yaml_path = write_parameters(ps, d / "full.yaml")
    dpk = pack.write_pack(yaml_path, d / "full.dpk")
    seq = input_sequence(ps, N_STEPS, DT)
    watch, names = watch_line(ps)
    expected, _ = controller_commands(ps, seq, names)
    return dict(ps=ps, yaml=yaml_path, pack=dpk, seq=seq, watch=watch, names=names, expected=expected, dir=d)


def python_version(python: str) -> str:
    out = subprocess.run([python, "-c", "import sys; print('%d.%d' % sys.version_info[:2])"],
                         capture_output=True, text=True, timeout=60)
    return out.stdout.strip()


def _at_least_36(version: str) -> bool:
    try:
        return tuple(int(x) for x in version.split(".")) >= (3, 6)
    except ValueError:
        return False


def ctypes_run(python: str, library: Path, case: dict, tmp_path: Path, files: dict[str, Path]) -> dict:
    """Run tests/ctypes_host.py under ``python`` on the case's inputs, one turbine per file."""
    seq = case["seq"]
    steps = [{"status": 0 if j == 0 else 1,
              "records": {str(s.record): float(seq[s.name][j]) for s in INPUTS}} for j in range(N_STEPS)]
    watch = [int(r) for r in case["watch"].split()[1:]]
    job = {"library": str(library), "watch": watch,
           "turbines": [{"infile": str(path), "root": str(tmp_path / name), "steps": steps}
                        for name, path in files.items()]}
    (tmp_path / "job.json").write_text(json.dumps(job))
    env = {k: v for k, v in os.environ.items() if not k.startswith(("PYTHON", "VIRTUAL_ENV", "DISCON_PY"))}
    env["DISCON_PY_PACK_CACHE"] = "off"  # the YAML file through Python, in each host (tests/test_pack_cache.py)
    proc = subprocess.run([python, str(CTYPES_HOST), str(tmp_path / "job.json"), str(tmp_path / "result.json")],
                          capture_output=True, text=True, timeout=300, env=env, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr[-3000:]
    result = json.loads((tmp_path / "result.json").read_text())
    return {"python": result["python"], "discon_py_imported": result["discon_py_imported"],
            "libpython_added": sorted(set(result["libpython_mapped"]) - set(result["libpython_mapped_before"])),
            **{name: calls for name, calls in zip(files, result["turbines"])}}


def assert_matches(calls: list, expected: np.ndarray, what: str) -> None:
    fails = [(f, m) for f, m, _ in calls if f != 0]
    assert not fails, f"{what}: {fails[:2]}"
    got = np.array([v for _, _, v in calls], dtype=np.float32)
    np.testing.assert_array_equal(got, expected, err_msg=what)


def other_pythons() -> list[str]:
    """Interpreters on this machine other than this environment's: the system's and pyenv's."""
    found = sorted(set(glob.glob("/usr/bin/python3.[0-9]*") + glob.glob("/usr/local/bin/python3.[0-9]*")
                       + glob.glob(os.path.expanduser("~/.pyenv/versions/*/bin/python3"))))
    return [p for p in found if not p.endswith("-config") and os.access(p, os.X_OK)
            and os.path.realpath(p) != os.path.realpath(sys.executable)]


def test_a_python_host_of_this_environment_runs_yaml_and_pack(library, case, tmp_path):
    r = ctypes_run(sys.executable, library, case, tmp_path, {"yaml": case["yaml"], "pack": case["pack"]})
    assert r["python"].startswith(OUR_VERSION + ".")
    assert_matches(r["yaml"], case["expected"], "YAML, this environment")
    assert_matches(r["pack"], case["expected"], "pack, this environment")


def test_a_fresh_venv_without_discon_py_runs_yaml_and_pack(library, case, tmp_path):
    """`python -m venv` of this Python's base installation: no discon_py, numpy or cffi in it; the library
    looks where the environment that built it has them (after the venv's own paths)."""
    base = Path(sys.base_prefix) / "bin" / f"python{OUR_VERSION}"
    if not base.exists():
        pytest.skip(f"no base interpreter at {base} to make a venv from")
    venv = tmp_path / "venv"
    subprocess.run([str(base), "-m", "venv", "--without-pip", str(venv)], check=True, timeout=120)
    python = str(venv / "bin" / "python")
    bare = subprocess.run([python, "-c", "import discon_py"], capture_output=True, text=True)
    assert bare.returncode != 0 and "discon_py" in bare.stderr  # the venv really lacks it
    r = ctypes_run(python, library, case, tmp_path, {"yaml": case["yaml"], "pack": case["pack"]})
    assert_matches(r["yaml"], case["expected"], "YAML, a fresh venv")
    assert_matches(r["pack"], case["expected"], "pack, a fresh venv")


@pytest.mark.parametrize("kind", ["same version", "other version"])
def test_a_python_of_another_environment_or_version(library, case, tmp_path, kind):
    """Same version (the system's python3, say): YAML and pack both run.  Another version: the pack runs
    and the YAML file is refused, naming the versions and the pack as the way out (the library never
    loads a numpy or Numba built for another Python into it)."""
    candidates = [p for p in other_pythons()
                  if (python_version(p) == OUR_VERSION) == (kind == "same version") and _at_least_36(python_version(p))]
    if not candidates:
        pytest.skip(f"no Python of {'the same' if kind == 'same version' else 'another'} version than "
                    f"{OUR_VERSION} outside this environment on this machine (looked in /usr/bin, /usr/local/bin, "
                    f"~/.pyenv/versions)")
    python = max(candidates, key=lambda p: tuple(int(x) for x in python_version(p).split(".")))  # the newest
    r = ctypes_run(python, library, case, tmp_path, {"yaml": case["yaml"], "pack": case["pack"]})
    assert_matches(r["pack"], case["expected"], f"pack, {python} ({r['python']})")
    if kind == "same version":
        assert_matches(r["yaml"], case["expected"], f"YAML, {python} ({r['python']})")
    else:
        assert all(f == -1 for f, _, _ in r["yaml"]), r["yaml"][:2]
        message = r["yaml"][0][1]
        assert f"running Python {r['python']}, but the library was built for Python {OUR_VERSION}" in message, message
        assert "discon-py pack FILE -o FILE.dpk" in message
        assert all(m.endswith(message.split(": ", 1)[1]) for _, m, _ in r["yaml"])


def _pythons_of_other_environments() -> list[str]:
    """A fresh venv of this Python's base installation is made by the test; these are the others: every
    interpreter of another environment on this machine, the newest of each version."""
    newest = {}
    for p in other_pythons():
        v = python_version(p)
        if _at_least_36(v):
            newest[v] = p
    return [newest[v] for v in sorted(newest, key=lambda v: tuple(int(x) for x in v.split(".")))]


@pytest.mark.parametrize("kind", ["fresh venv", "other environments"])
def test_the_pack_only_library_in_a_python_of_any_environment_or_version(pack_library, case, tmp_path, kind):
    """The pack-only library (libdiscon_py_pack.so) in Python processes without discon_py: a fresh venv, and
    every other interpreter on this machine (other versions among them): the pack runs with the commands of
    the Controller, bit for bit, no discon_py module is imported and no libpython file is mapped beyond the
    interpreter's own; the YAML file is refused, naming the pack-only library and what to do."""
    if kind == "fresh venv":
        base = Path(sys.base_prefix) / "bin" / f"python{OUR_VERSION}"
        if not base.exists():
            pytest.skip(f"no base interpreter at {base} to make a venv from")
        venv = tmp_path / "venv"
        subprocess.run([str(base), "-m", "venv", "--without-pip", str(venv)], check=True, timeout=120)
        pythons = [str(venv / "bin" / "python")]
    else:
        pythons = _pythons_of_other_environments()
        if not pythons:
            pytest.skip("no Python outside this environment on this machine (looked in /usr/bin, /usr/local/bin, "
                        "~/.pyenv/versions)")
    for k, python in enumerate(pythons):
        work = tmp_path / f"p{k}"
        work.mkdir()
        r = ctypes_run(python, pack_library, case, work, {"yaml": case["yaml"], "pack": case["pack"]})
        what = f"{python} ({r['python']})"
        assert_matches(r["pack"], case["expected"], f"pack-only library, pack, {what}")
        assert not r["discon_py_imported"], what
        assert r["libpython_added"] == [], (what, r["libpython_added"])
        assert all(f == -1 for f, _, _ in r["yaml"]), (what, r["yaml"][:2])
        message = r["yaml"][0][1]
        assert f"{case['yaml']}: not a pack, and this is discon_py's pack-only library ({pack_library})" in message
        assert "`discon-py pack FILE -o FILE.dpk`" in message, message


def _sections(text: str) -> dict[str, list[str]]:
    """R lines between "E <name>" markers."""
    out, name = {}, "start"
    for line in text.splitlines():
        if line.startswith("E "):
            name = line[2:].strip()
        elif line.startswith("R "):
            out.setdefault(name, []).append(line)
    return out


def _values(lines: list[str]) -> tuple[np.ndarray, list[int]]:
    from host_runner import HostCall
    calls = [HostCall(line) for line in lines]
    return np.array([c.values for c in calls], dtype=np.float32), [c.fail for c in calls]


@pytest.mark.parametrize("called", [True, False], ids=["parent-called", "parent-not-called"])
def test_the_child_of_a_fork_starts_and_steps(library, host, case, tmp_path, called):
    """A host process forks: after its own turbine (YAML, logged) started and stepped, or after it only
    loaded the library.  The child steps the inherited turbine past the log's ring (4096 rows: no writer
    thread in the child, so no log), and opens a YAML and a pack turbine of its own; the parent goes on."""
    ps = case["ps"].replace(log_enabled=True, log_decimation=1)
    logged = write_parameters(ps, tmp_path / "logged.yaml")
    seq, watch, expected = case["seq"], case["watch"], case["expected"]
    half = N_STEPS // 2
    parent = [f"turbine 0 {logged} {tmp_path}/A", watch, *step_lines(seq, 0, half)] if called else []
    child = ([*step_lines(seq, half, N_STEPS, start_status=1), "quiet 5000 0.02", "step -1"] if called else [])
    text = script(
        "load", *parent, "echo parent-before",
        "fork", "echo child", *child,
        f"turbine 1 {case['yaml']} {tmp_path}/B", watch, *step_lines(seq), "step -1",
        f"turbine 2 {case['pack']} {tmp_path}/C", watch, *step_lines(seq), "step -1", "echo child-end", "end",
        "echo parent-after", *([f"use 0", *step_lines(seq, half, N_STEPS, start_status=1), "step -1"] if called else
                               [f"turbine 1 {case['yaml']} {tmp_path}/B", watch, *step_lines(seq)]))
    run = run_host(host, library, text, tmp_path, timeout=300)
    assert run.returncode == 0, run.stderr[-2000:]
    assert "W 0" in run.text.splitlines(), run.text[-2000:]
    parts = _sections(run.text)
    child_lines = parts["child"]
    values, fails = _values(child_lines)
    k = 0
    if called:
        inherited = N_STEPS - half
        np.testing.assert_array_equal(values[:inherited], expected[half:], err_msg="inherited turbine in the child")
        assert fails[:inherited] == [0] * inherited
        q = next(line for line in run.text.splitlines() if line.startswith("Q "))
        assert q.split()[1:] == ["0", "5000", "0"], q  # 5000 more steps, none failed, no hang on the full ring
        k = inherited + 2  # the quiet command's last call and the final call
        np.testing.assert_array_equal(_values(parts["start"])[0], expected[:half], err_msg="parent before the fork")
    assert fails[k:] == [0] * (len(fails) - k), [line for line in child_lines if " | " in line][:2]
    np.testing.assert_array_equal(values[k:k + N_STEPS], expected, err_msg="YAML turbine opened in the child")
    np.testing.assert_array_equal(values[k + N_STEPS + 1:k + 2 * N_STEPS + 1], expected,
                                  err_msg="pack turbine opened in the child")
    after, after_fails = _values(parts["parent-after"])
    assert all(f == 0 for f in after_fails)
    np.testing.assert_array_equal(after[:N_STEPS - half if called else N_STEPS],
                                  expected[half:] if called else expected, err_msg="the parent after the fork")
    if called:  # the parent's log has every row of the parent's own calls, none of the child's
        rows = (tmp_path / "A.discon_py.tsv").read_text().splitlines()[2:]
        assert len(rows) == N_STEPS


def test_sixteen_threads_start_and_step_at_once(library, host, case, tmp_path):
    """16 host threads, each with its own turbine, started together: 8 from the YAML file (the first of them
    starts Python while the others wait), 8 from the pack."""
    seq, watch = case["seq"], case["watch"]
    lines = ["load"]
    for k in range(16):
        infile = case["yaml"] if k % 2 == 0 else case["pack"]
        (tmp_path / f"t{k}.txt").write_text(script(f"turbine {k} {infile} {tmp_path}/T{k}", watch,
                                                   *step_lines(seq), "step -1"))
        lines.append(f"thread {tmp_path}/t{k}.txt {tmp_path}/t{k}.out")
    run = run_host(host, library, script(*lines, "join"), tmp_path, timeout=600)
    assert run.returncode == 0, run.stderr[-2000:]
    from host_runner import HostRun
    for k in range(16):
        out = HostRun((tmp_path / f"t{k}.out").read_text(), 0, "", "")
        assert all(c.fail == 0 for c in out.calls), (k, [c.message for c in out.calls if c.fail][:1])
        got = np.array([c.values for c in out.calls[:-1]], dtype=np.float32)
        np.testing.assert_array_equal(got, case["expected"], err_msg=f"thread {k}")


def test_openfast_flies_the_pack_as_the_yaml_file(library, pack_library, tmp_path):
    """OpenFAST (ServoDyn through dlopen) on the IEA 15 MW UMaine semi at a steady 14 m/s for 4 s, once with
    the shipped parameter file, once with its pack as DLL_InFile, and once with the pack through the
    pack-only library (DLL_FileName libdiscon_py_pack.so): the same outputs, bit for bit."""
    import dataclasses
    require_openfast_io()
    from discon_py.openfast import rosco_files
    from discon_py.openfast.case import WindSpec, run_case
    from discon_py.openfast.controllers import discon_py_controller
    openfast = openfast_executable()
    try:
        model = rosco_files.umaine_semi_model()
    except rosco_files.RoscoNotFound as e:
        missing("rosco", f"the ROSCO wheel's IEA-15-240-RWT-UMaineSemi model is not available ({e})")
    params = Path(__file__).resolve().parents[1] / "params" / "iea15mw_volturnus.yaml"
    yaml_setup = discon_py_controller(params, tmp_path / "yaml")
    dpk = pack.write_pack(yaml_setup.input_file, tmp_path / "iea15mw.dpk")
    pack_setup = dataclasses.replace(yaml_setup, input_file=dpk)
    pack_only_setup = dataclasses.replace(pack_setup, library=pack_library)
    wind = WindSpec("steady", 14.0)
    results = [run_case(model, setup, wind, 4.0, tmp_path / name, transient=2.0, progress=False,
                        openfast=openfast, name="discon_py")
               for name, setup in (("yaml", yaml_setup), ("pack", pack_setup), ("pack_only", pack_only_setup))]
    assert results[1].info["controller_input"] == str(dpk)
    assert results[2].info["library"] == str(pack_library)
    for channel in ("BldPitch1", "GenTq", "GenSpeed", "PtfmPitch"):
        a, b, c = (r.output.si(channel) for r in results)
        assert a.size > 50 and np.isfinite(a).all()
        np.testing.assert_array_equal(a, b, err_msg=channel)
        np.testing.assert_array_equal(a, c, err_msg=f"{channel}, pack-only library")


def test_two_copies_of_the_library_start_packs_at_once(library, case, tmp_path):
    """Two copies of the library file in one process (FAST.Farm may load one per turbine), their first
    calls at the same moment from two threads: with packs both run, and give the same commands.  (With
    YAML files the second copy's cffi module clashes with the first's: docs/howto/deployment.md.)"""
    import shutil
    exe = tmp_path / "two_copies"
    source = Path(__file__).resolve().parent / "c" / "two_copies.c"
    subprocess.run([os.environ.get("CC") or shutil.which("cc") or "cc", "-O2", "-Wall", "-o", str(exe), str(source),
                    "-ldl", "-lpthread"], check=True, capture_output=True, text=True)
    copies = [tmp_path / f"copy{k}" / "libdiscon_py.so" for k in range(2)]
    for c in copies:
        c.parent.mkdir()
        shutil.copyfile(library, c)
    for attempt in range(3):
        out = subprocess.run([str(exe), str(copies[0]), str(copies[1]), str(case["pack"]),
                              str(tmp_path / f"R{attempt}_"), "200"], capture_output=True, text=True, timeout=120)
        assert out.returncode == 0, out.stderr
        lines = sorted(line for line in out.stdout.splitlines() if line.startswith("T "))
        assert len(lines) == 2, out.stdout
        fields = [line.split(" | ")[0].split() for line in lines]
        assert [f[2:4] for f in fields] == [["0", "0"], ["0", "0"]], lines  # first call and 200 steps all OK
        assert fields[0][4] == fields[1][4] and float(fields[0][4]) > 0  # the same last pitch command
