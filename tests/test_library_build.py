"""Building libdiscon_py.so: what it exports and links, the generated header,
the recorded Python, and how the library finds its environment."""
from __future__ import annotations

import importlib.util
import os
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

import pytest
from host_runner import compile_host, run_host
from library_support import input_sequence, load_params, python_environment, step_lines, write_parameters

from discon_py import cli
from discon_py.discon.build import HEADER_NAME, build_info, build_library, header_text, library_path
from discon_py.law.faults import DESCRIPTIONS, Fault
from discon_py.law.signals import INPUTS


def test_library_exports_discon_and_links_as_required(library):
    assert library == library_path() and library.is_absolute() and library.exists()
    symbols = subprocess.run(["nm", "-D", "--defined-only", str(library)], capture_output=True, text=True,
                             check=True).stdout
    assert any(line.split()[-1] == "DISCON" and " T " in line for line in symbols.splitlines())
    dynamic = subprocess.run(["readelf", "-d", str(library)], capture_output=True, text=True, check=True).stdout
    assert "NODELETE" in dynamic  # -Wl,-z,nodelete: survives the host's dlclose
    libdir = sysconfig.get_config_var("LIBDIR")
    assert any(("RUNPATH" in line or "RPATH" in line) and libdir in line for line in dynamic.splitlines())
    assert f"libpython{sys.version_info[0]}.{sys.version_info[1]}" in dynamic


def test_generated_header_carries_the_fault_and_record_tables(library):
    header = (library.parent / HEADER_NAME).read_text()
    for fault in Fault:
        assert f"{{{int(fault)}, \"{fault.name}\"," in header
        assert DESCRIPTIONS[fault].split(";")[0] in header
    for s in INPUTS:
        assert f'{{"{s.name}", "{s.unit}", {s.record}}}' in header
    assert f'#define DISCON_PY_BUILD_PYTHON "{sys.executable}"' in header
    assert build_info()["python"] == sys.executable
    assert '#define DISCON_PY_BUILD_PYTHON ""' in header_text("")


def test_build_is_skipped_when_up_to_date_and_cli_reports_the_path(library, capsys):
    before = library.stat().st_mtime_ns
    assert build_library() == library
    assert library.stat().st_mtime_ns == before
    assert cli.main(["libpath"]) == 0
    assert capsys.readouterr().out.strip() == str(library)


def test_library_finds_its_environment_from_where_it_is_installed(tmp_path):
    """A library built without a recorded Python (as `pip install` builds it) and
    installed in <prefix>/lib/pythonX.Y/site-packages/discon_py/lib/ starts the
    <prefix>/bin/pythonX.Y of that environment, whatever PATH says."""
    version = f"{sys.version_info[0]}.{sys.version_info[1]}"
    _, site = python_environment(tmp_path / "env")
    lib = build_library(target=site / "discon_py" / "lib" / "libdiscon_py.so", python="")
    assert build_info(lib)["python"] == ""
    host = compile_host(tmp_path)
    ps = load_params("usflowt")
    path = write_parameters(ps, tmp_path / "p.yaml")
    seq = input_sequence(ps, 3, 0.02)
    text = "\n".join(["load", f"turbine 0 {path} {tmp_path}/E1", "watch 45 47", *step_lines(seq), "step -1"]) + "\n"
    env = {"PATH": "/nonexistent", "HOME": str(tmp_path)}
    run = run_host(host, lib, text, tmp_path, env=env)
    assert run.returncode == 0, run.stderr
    assert [c.fail for c in run.calls] == [0, 0, 0, 0], [c.message for c in run.calls]
    # the same library with the override pointing at a Python that cannot import discon_py
    env["DISCON_PY_PYTHON"] = str(Path(sys.base_prefix) / "bin" / f"python{version}")
    run = run_host(host, lib, text, tmp_path, env=env, name="override")
    assert run.calls[0].fail == -1 and "could not import discon_py" in run.calls[0].message


def test_pip_wheel_builds_the_library_with_the_linked_step(host, tmp_path):
    """`pip wheel .` (offline, with this environment's build requirements) builds
    libdiscon_py.so into the wheel with the compiled step linked, for the
    sources the wheel carries; the library from the wheel steps with it."""
    import json
    import zipfile

    from discon_py.discon.entry import STEP_VARIABLE
    from discon_py.discon.numba_cache import source_hash
    root = Path(__file__).resolve().parents[1]
    out = tmp_path / "wheel"
    # offline: the build requirements come from this environment (the test extra installs setuptools and
    # wheel), not from an isolated environment pip would download
    missing = [m for m in ("setuptools", "wheel", "cffi", "numba") if importlib.util.find_spec(m) is None]
    if missing:
        pytest.skip(f"the offline wheel build needs {', '.join(missing)} in this environment (pip install -e '.[test]')")
    # from a copy of the sources: an in-tree build reuses build/, which may hold modules since removed
    source = tmp_path / "source"
    shutil.copytree(root, source, ignore=shutil.ignore_patterns(".venv", ".git", "build", "reports", "*.egg-info",
                                                                "__pycache__", "lib", ".hypothesis", ".pytest_cache"))
    proc = subprocess.run([sys.executable, "-m", "pip", "wheel", str(source), "--no-deps", "--no-build-isolation",
                           "--no-index", "-q", "-w", str(out)], capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stderr[-3000:]
    wheel, = out.glob("discon_py-*.whl")
    unpacked = tmp_path / "unpacked"
    zipfile.ZipFile(wheel).extractall(unpacked)
    info = json.loads((unpacked / "discon_py" / "lib" / "libdiscon_py.so.build.json").read_text())
    assert info["compiled_step_missing"] == "" and info["python"] == ""
    assert info["compiled_step"]["sources"] == source_hash(unpacked / "discon_py") == source_hash()
    lib = unpacked / "discon_py" / "lib" / "libdiscon_py.so"
    ps = load_params("usflowt")
    path = write_parameters(ps, tmp_path / "p.yaml")
    text = "\n".join(["load", f"turbine 0 {path} {tmp_path}/W", "watch 45 47",
                      *step_lines(input_sequence(ps, 3, 0.02)), "step -1"]) + "\n"
    env = dict(os.environ, DISCON_PY_PYTHON=sys.executable, **{STEP_VARIABLE: "compiled"})
    run = run_host(host, lib, text, tmp_path, env=env, name="wheel")
    assert run.returncode == 0 and [c.fail for c in run.calls] == [0, 0, 0, 0], [c.message for c in run.calls]
