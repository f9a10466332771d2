"""The pack-only library (libdiscon_py_pack.so): the DISCON library in a form that links no Python.

`discon-py build` makes it beside libdiscon_py.so from the same C sources,
generated header and compiled step, with csrc/python_absent.c in place of the
Python start-up and cffi's embedding.  Its ELF dependencies must be the C
runtime's only; a C host (tests/c/host.c) run with an empty environment must
step a pack with the commands of the full library, bit for bit, on the same
records, and map no libpython; a YAML file or a DISCON.IN given to it must be
refused at the first call, naming the file and what to do, while a pack's
turbine beside it runs.  Python hosts of other environments and versions are
in tests/test_library_any_host.py.
"""
from __future__ import annotations

import re
import shutil
import subprocess
import sys

import numpy as np
import pytest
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

from discon_py import cli
from discon_py.discon import pack
from discon_py.discon.build import PACK_LIBRARY_NAME, pack_library_path

DT = 0.02
N_STEPS = 150
OUR_VERSION = f"{sys.version_info[0]}.{sys.version_info[1]}"


def script(*lines: str) -> str:
    return "\n".join(lines) + "\n"


@pytest.fixture(scope="module")
def case(tmp_path_factory, library):
    """USFLOWT with every feature on and its log: YAML file, pack, inputs and the Controller's commands."""
    d = tmp_path_factory.mktemp("packonly")
    ps = full_features(load_params("usflowt"), log_enabled=True, log_decimation=1)
    yaml_path = write_parameters(ps, d / "full.yaml")
    dpk = pack.write_pack(yaml_path, d / "full.dpk")
    seq = input_sequence(ps, N_STEPS, DT)
    watch, names = watch_line(ps)
    expected, _ = controller_commands(ps, seq, names)
    return dict(ps=ps, yaml=yaml_path, pack=dpk, seq=seq, watch=watch, expected=expected)


def elf_dynamic(path, what: str) -> list[str]:
    """``readelf -d`` entries of one kind (NEEDED, RPATH, RUNPATH) of a shared object."""
    readelf = shutil.which("readelf")
    if readelf is None:
        pytest.skip("readelf (binutils) is not installed: cannot list the library's ELF dependencies")
    out = subprocess.run([readelf, "-d", str(path)], capture_output=True, text=True, check=True).stdout
    return re.findall(rf"\({what}\)\s+\S.*?\[(.*?)\]", out)


def test_the_pack_only_library_needs_the_c_runtime_only(library, pack_library):
    assert pack_library == library.with_name(PACK_LIBRARY_NAME)
    needed = elf_dynamic(pack_library, "NEEDED")
    assert needed and all(re.fullmatch(r"lib(c|m|dl|pthread)\.so\.\d+", n) for n in needed), needed
    assert not elf_dynamic(pack_library, "RUNPATH") and not elf_dynamic(pack_library, "RPATH")
    assert any(n.startswith("libpython") for n in elf_dynamic(library, "NEEDED"))  # what the full form links
    nm = shutil.which("nm")
    if nm is not None:  # only DISCON is exported: no Python, cffi or internal symbol
        exported = subprocess.run([nm, "-D", "--defined-only", str(pack_library)], capture_output=True, text=True,
                                  check=True).stdout.split()
        assert [s for s in exported if not re.fullmatch(r"[0-9a-f]+|[A-Za-z]", s)] == ["DISCON"], exported


def test_the_cli_builds_and_names_both_libraries(library, pack_library, capsys):
    assert cli.main(["libpath", "--pack-only"]) == 0
    assert capsys.readouterr().out.strip() == str(pack_library)
    assert cli.main(["build"]) == 0  # up to date: kept, both paths printed
    assert capsys.readouterr().out.split() == [str(library), str(pack_library)]
    assert pack_library_path() == pack_library


def test_a_c_host_with_an_empty_environment_steps_a_pack_as_the_full_library(library, pack_library, host, case,
                                                                              tmp_path):
    """The same script (pack, log, checkpoint and restart) through both libraries; the pack-only one with
    no environment at all (no PATH, PYTHONHOME, PYTHONPATH, LD_LIBRARY_PATH, DISCON_PY_*)."""
    seq, watch, half = case["seq"], case["watch"], N_STEPS // 2
    runs = {}
    for name, lib, env in (("full", library, None), ("pack_only", pack_library, {})):
        work = tmp_path / name
        work.mkdir()
        runs[name] = run_host(host, lib, script(
            "load", f"turbine 0 {case['pack']} {work}/P", watch, *step_lines(seq, 0, half), "step -8",
            *step_lines(seq, half, N_STEPS, start_status=1), "step -9",
            *step_lines(seq, half, N_STEPS, start_status=1), "step -1", "pyinit", "mapped libpython"), work, env=env)
        run = runs[name]
        assert run.returncode == 0, run.stderr
        assert all(c.fail == 0 for c in run.calls), [c.message for c in run.calls if c.fail][:2]
    steps = {name: np.array([c.values for c in run.calls if c.istatus in (0, 1)], dtype=np.float32)
             for name, run in runs.items()}
    assert steps["pack_only"].shape == (N_STEPS + N_STEPS - half, len(case["expected"][0]))
    np.testing.assert_array_equal(steps["pack_only"].view(np.uint32), steps["full"].view(np.uint32))
    np.testing.assert_array_equal(steps["pack_only"][:N_STEPS], case["expected"])
    np.testing.assert_array_equal(steps["pack_only"][N_STEPS:], case["expected"][half:])  # after the restart
    lines = {name: run.text.splitlines() for name, run in runs.items()}
    assert "P -1" in lines["pack_only"] and "K 0" in lines["pack_only"]  # no libpython in the process at all
    assert "P 0" in lines["full"] and "K 0" not in lines["full"]  # the full form maps libpython, never starts it
    logs = [(tmp_path / name / "P.discon_py.tsv").read_text() for name in runs]
    assert logs[0] == logs[1] and len(logs[0].splitlines()) == 2 + N_STEPS + N_STEPS - half


def test_a_yaml_file_or_a_discon_in_is_refused_saying_what_to_do(pack_library, host, case, tmp_path):
    """Each file that is not a pack answers aviFAIL -1 on every call, naming itself, the library and the two
    ways out; the refusal is the turbine's own, not a permanent failure: a pack's turbine opened after it
    runs, and a second YAML turbine is refused under its own name."""
    from conftest import rosco_root
    discon_in = rosco_root() / "Examples" / "Test_Cases" / "NREL-5MW" / "DISCON.IN"
    seq, watch = case["seq"], case["watch"]
    run = run_host(host, pack_library, script(
        "load", f"turbine 0 {case['yaml']} {tmp_path}/Y", watch, *step_lines(seq, 0, 3), "step -1",
        f"turbine 1 {case['pack']} {tmp_path}/P", watch, *step_lines(seq, 0, 20),
        f"turbine 2 {discon_in} {tmp_path}/D", watch, *step_lines(seq, 0, 2),
        "use 1", *step_lines(seq, 20, 40, start_status=1), "step -1"), tmp_path, env={})
    assert run.returncode == 0, run.stderr
    for turbine, path, calls in ((0, case["yaml"], 4), (2, discon_in, 2)):
        got = run.of(turbine)
        assert [c.fail for c in got] == [-1] * calls, got
        message = got[0].message
        assert message.startswith(f"discon_py [{tmp_path}/{'YD'[turbine // 2]}]: {path}: not a pack, and this is "
                                  f"discon_py's pack-only library ({pack_library})"), message
        assert "`discon-py pack FILE -o FILE.dpk`" in message and "`discon-py libpath`" in message
        assert f"Python {OUR_VERSION} with discon_py installed" in message
        assert all(c.message == message for c in got[1:]), got  # remembered until initialised again
    pack_calls = run.of(1)
    assert all(c.fail == 0 for c in pack_calls), [c.message for c in pack_calls if c.fail][:2]
    got = np.array([c.values for c in pack_calls if c.istatus in (0, 1)], dtype=np.float32)
    np.testing.assert_array_equal(got, case["expected"][:40])


def test_the_pack_only_library_refuses_what_the_full_library_refuses(library, pack_library, host, case, tmp_path):
    """A damaged pack: the same message from both forms (the same reader and header)."""
    bad = tmp_path / "bad.dpk"
    data = bytearray(case["pack"].read_bytes())
    data[-20] ^= 0xFF  # a record byte: the checksum no longer matches
    bad.write_bytes(bytes(data))
    messages = []
    for lib in (library, pack_library):
        run = run_host(host, lib, script("load", f"turbine 0 {bad} {tmp_path}/B", "step 0"), tmp_path, env={})
        assert run.returncode == 0, run.stderr
        assert [c.fail for c in run.calls] == [-1]
        messages.append(run.calls[0].message)
    assert messages[0] == messages[1] and f"{bad}: refused: " in messages[0] and "checksum" in messages[0], messages
