"""Packs (`discon-py pack`): a parameter file compiled ahead, read by the DISCON library without Python.

The C host (tests/c/host.c) loads the built library with dlopen and runs the
same inputs from a YAML file, a ROSCO DISCON.IN and their packs; the commands
must be the Python Controller's, bit for bit, and a pack's turbine must leave
Python uninitialised.  Every damaged or stale pack is refused with aviFAIL = -1
and a message naming the file and the reason.
"""
from __future__ import annotations

import math
import struct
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

from discon_py.discon import pack
from discon_py.params.record import P

DT = 0.02


def script(*lines: str) -> str:
    return "\n".join(lines) + "\n"


@pytest.fixture(scope="module")
def full(tmp_path_factory, library):
    """USFLOWT with every feature on: its YAML file and its pack (written by the command line)."""
    d = tmp_path_factory.mktemp("pack")
    ps = full_features(load_params("usflowt"))
    yaml_path = write_parameters(ps, d / "full.yaml")
    out = subprocess.run([sys.executable, "-m", "discon_py.cli", "pack", str(yaml_path), "-o", str(d / "full.dpk")],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == str(d / "full.dpk")
    return ps, yaml_path, d / "full.dpk"


def commands(run, turbine: int = 0) -> np.ndarray:
    return np.array([c.values for c in run.of(turbine) if c.istatus in (0, 1)], dtype=np.float32)


def test_pack_round_trips_the_validated_record(full):
    ps, yaml_path, dpk = full
    p = pack.read_pack(dpk)
    assert p.version == pack.FORMAT_VERSION
    assert p.record.view(np.uint64).tolist() == ps.record().view(np.uint64).tolist()
    assert p.name == ps["name"] and p.source == str(yaml_path.resolve())
    hashes = pack.library_hashes()
    assert (p.layout_hash, p.build_hash, p.tables_hash) == (hashes["layout_hash"], hashes["build_hash"],
                                                            hashes["tables_hash"])
    assert p.log_decimation == 0  # the file leaves the log off


def test_pack_steps_as_the_yaml_file_and_the_controller_without_starting_python(library, host, full, tmp_path):
    ps, yaml_path, dpk = full
    seq = input_sequence(ps, 200, DT)
    watch, names = watch_line(ps)
    expected, _ = controller_commands(ps, seq, names)
    run = run_host(host, library, script(
        "load", f"turbine 0 {dpk} {tmp_path}/P0", watch, *step_lines(seq), "pyinit", "step -1", "pyinit",
        f"turbine 1 {yaml_path} {tmp_path}/Y1", watch, *step_lines(seq), "pyinit", "step -1"), tmp_path)
    assert run.returncode == 0, run.stderr
    assert all(c.fail == 0 for c in run.calls), [c.message for c in run.calls if c.fail]
    pyinit = [int(line.split()[1]) for line in run.text.splitlines() if line.startswith("P ")]
    assert pyinit == [0, 0, 1], "a pack's turbine must not start Python; the YAML turbine starts it"
    np.testing.assert_array_equal(commands(run, 0), expected)
    np.testing.assert_array_equal(commands(run, 1), expected)


def test_pack_runs_where_no_python_can_start(library, host, full, tmp_path):
    """DISCON_PY_PYTHON names no python: a YAML turbine fails, a pack's turbine in the same process runs."""
    import os
    ps, yaml_path, dpk = full
    seq = input_sequence(ps, 20, DT)
    watch, names = watch_line(ps)
    expected, _ = controller_commands(ps, seq, names)
    env = dict(os.environ, DISCON_PY_PYTHON=str(tmp_path / "no" / "python"), PATH="/nonexistent")
    run = run_host(host, library, script(
        "load", f"turbine 1 {yaml_path} {tmp_path}/Y1", watch, *step_lines(seq, 0, 2),
        f"turbine 0 {dpk} {tmp_path}/P0", watch, *step_lines(seq), "pyinit", "use 1", "step 1"), tmp_path, env=env)
    assert run.returncode == 0, run.stderr
    assert [c.fail for c in run.of(1)] == [-1, -1, -1]
    assert all("DISCON_PY_PYTHON" in c.message for c in run.of(1))
    assert all(c.fail == 0 for c in run.of(0)), [c.message for c in run.of(0) if c.fail]
    np.testing.assert_array_equal(commands(run, 0), expected)
    assert "P 0" in run.text.splitlines()


def test_pack_of_a_rosco_discon_in_steps_as_the_discon_in(library, host, tmp_path):
    from conftest import rosco_root
    from discon_py.rosco import convert
    discon_in_path = rosco_root() / "Examples" / "Test_Cases" / "NREL-5MW" / "DISCON.IN"
    ps = convert.read(discon_in_path)
    dpk = pack.write_pack(discon_in_path, tmp_path / "nrel.dpk")
    seq = input_sequence(ps, 100, DT)
    watch, names = watch_line(ps)
    expected, _ = controller_commands(ps, seq, names)
    run = run_host(host, library, script(
        "load", f"turbine 0 {dpk} {tmp_path}/P0", watch, *step_lines(seq),
        f"turbine 1 {discon_in_path} {tmp_path}/D1", watch, *step_lines(seq)), tmp_path)
    assert run.returncode == 0, run.stderr
    assert all(c.fail == 0 for c in run.calls), [c.message for c in run.calls if c.fail]
    np.testing.assert_array_equal(commands(run, 0), expected)
    np.testing.assert_array_equal(commands(run, 1), expected)


def test_pack_log_and_checkpoint_restart_work_without_python(library, host, tmp_path):
    ps = full_features(load_params("usflowt"), log_enabled=True, log_decimation=1)
    yaml_path = write_parameters(ps, tmp_path / "logged.yaml")
    dpk = pack.write_pack(yaml_path, tmp_path / "logged.dpk")
    seq = input_sequence(ps, 60, DT)
    watch, names = watch_line(ps)
    expected, _ = controller_commands(ps, seq, names)
    run = run_host(host, library, script(
        "load", f"turbine 0 {dpk} {tmp_path}/L0", watch, *step_lines(seq, 0, 30), "step -8",
        *step_lines(seq, 30, 60, start_status=1), "step -9", *step_lines(seq, 30, 60, start_status=1),
        "step -1", "pyinit"), tmp_path)
    assert run.returncode == 0, run.stderr
    assert all(c.fail == 0 for c in run.calls), [c.message for c in run.calls if c.fail]
    steps = np.array([c.values for c in run.calls if c.istatus in (0, 1)], dtype=np.float32)
    np.testing.assert_array_equal(steps[:60], expected)
    np.testing.assert_array_equal(steps[60:], expected[30:])  # restored at call 30: the same commands again
    assert "P 0" in run.text.splitlines()
    lines = (tmp_path / "L0.discon_py.tsv").read_text().splitlines()
    assert lines[0].split("\t")[0] == "time" and len(lines) == 2 + 90


def _rewrite(data: bytes, head: dict | None = None, record: dict | None = None, checksum: bool = True) -> bytes:
    """A pack with header fields or record slots changed, its checksum recomputed (or not)."""
    fields = list(pack.HEAD.unpack_from(data))
    names = ["magic", "version", "n_params", "log_decimation", "n_log_columns", "name_len", "source_len",
             "log_header_len", "reserved", "layout_hash", "build_hash", "tables_hash"]
    for k, v in (head or {}).items():
        fields[names.index(k)] = v
    body = bytearray(pack.HEAD.pack(*fields) + data[pack.HEAD.size:-8])
    if record:
        n_params = fields[2]
        first = len(body) - 8 * n_params
        for slot, value in record.items():
            struct.pack_into("<d", body, first + 8 * slot, value)
    stored = pack.fnv1a(bytes(body)) if checksum else struct.unpack("<Q", data[-8:])[0]
    return bytes(body) + struct.pack("<Q", stored)


BAD_PACKS = {
    "truncated": (lambda d: d[:-100], "make"),
    "empty": (lambda d: b"", "0 bytes"),
    "not a pack, named .dpk": (lambda d: b"turbine:\n  name: x\n" + d[20:], "not a discon_py pack"),
    "format version 2": (lambda d: _rewrite(d, {"version": 2}), "pack format version 2, this library reads version 1"),
    "flipped byte": (lambda d: d[:300] + bytes([d[300] ^ 1]) + d[301:], "checksum mismatch"),
    "stale layout": (lambda d: _rewrite(d, {"layout_hash": b"0123456789abcdef"}), "another parameter and state layout"),
    "stale build": (lambda d: _rewrite(d, {"build_hash": b"feedface"}), "another build of the library"),
    "other tables": (lambda d: _rewrite(d, {"tables_hash": b"00"}), "other fault and signal tables"),
    "NaN gain": (lambda d: _rewrite(d, record={int(P.kp) + 1: math.nan}),
                 "controller.schedule.kp[0] = nan: expected a finite number in [-10000, 10000]"),  # its physical range
    "rated speed out of range": (lambda d: _rewrite(d, record={int(P.rated_rotor_speed): 50.0}),
                                 "turbine.rated_rotor_speed = 50: expected a number in (0, 10]"),
    "bool not 0 or 1": (lambda d: _rewrite(d, record={int(P.pitch_compensation): 0.5}),
                        "expected 0 or 1"),
    "array count past capacity": (lambda d: _rewrite(d, record={int(P.kp): 1e6}), "count 1000000"),
    "infinite derived slot": (lambda d: _rewrite(d, record={int(P.torque_max): math.inf}),
                              "torque_max (derived) = inf: expected a finite number"),
}


@pytest.mark.parametrize("case", sorted(BAD_PACKS))
def test_a_bad_or_stale_pack_is_refused_naming_the_file_and_reason(library, host, full, tmp_path, case):
    _, _, dpk = full
    change, reason = BAD_PACKS[case]
    bad = tmp_path / "bad.dpk"
    bad.write_bytes(change(dpk.read_bytes()))
    run = run_host(host, library, script("load", f"turbine 0 {bad} {tmp_path}/B0", "step 0", "step 1", "pyinit"),
                   tmp_path)
    assert run.returncode == 0, run.stderr
    assert [c.fail for c in run.calls] == [-1, -1]
    assert f"{bad}: refused: " in run.calls[0].message and reason in run.calls[0].message, run.calls[0].message
    assert reason in run.calls[1].message  # remembered until initialised again
    assert "P 0" in run.text.splitlines()  # refused without starting Python


def test_a_pack_with_any_name_is_recognised_by_its_magic(library, host, full, tmp_path):
    ps, _, dpk = full
    other = tmp_path / "DISCON.IN"
    other.write_bytes(dpk.read_bytes())
    seq = input_sequence(ps, 5, DT)
    run = run_host(host, library, script("load", f"turbine 0 {other} {tmp_path}/M0", *step_lines(seq), "pyinit"),
                   tmp_path)
    assert [c.fail for c in run.calls] == [0] * 5 and "P 0" in run.text.splitlines()


def test_pack_command_refuses_a_bad_parameter_file_and_a_stale_library(full, tmp_path, monkeypatch):
    from discon_py import cli
    ps, yaml_path, _ = full
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml_path.read_text().replace("rated_rotor_speed:", "rated_rotor_speed: -1 #", 1))
    assert cli.main(["pack", str(bad), "-o", str(tmp_path / "bad.dpk")]) == 2
    assert not (tmp_path / "bad.dpk").exists()
    monkeypatch.setattr(pack, "library_hashes", lambda library=None: {
        "layout_hash": "x", "build_hash": "y", "tables_hash": "z"})
    with pytest.raises(pack.PackError, match="rebuild it with `discon-py build`, then pack again"):
        pack.write_pack(yaml_path, tmp_path / "stale.dpk")


def test_random_header_fields_and_record_values_never_crash_the_host(library, host, full, tmp_path):
    """300 packs with random header fields, random lengths or a non-finite value in a random record slot,
    each with a correct checksum: every one is refused with aviFAIL = -1, naming the file (but those whose
    change keeps them valid), and the host (60 packs per process) neither crashes nor writes past a buffer."""
    rng = np.random.default_rng(30)
    data = full[2].read_bytes()
    n_params = pack.HEAD.unpack_from(data)[2]
    names = ["n_params", "log_decimation", "n_log_columns", "name_len", "source_len", "log_header_len"]
    lines = []
    valid = set()  # changes that keep the pack valid: a log decimation within range, lengths moved
    for k in range(300):
        if k % 3 == 2:
            slot = int(rng.integers(0, n_params))
            bad = _rewrite(data, record={slot: float(rng.choice([np.nan, np.inf, -np.inf]))})
        else:
            field = names[int(rng.integers(0, len(names)))]
            value = int(rng.choice([0, 1, 2 ** 31, 2 ** 32 - 1, int(rng.integers(0, 100_000))]))
            head = {field: value}
            if k % 3 == 1:  # a length change that keeps the total size: move bytes between two strings
                head = {"name_len": max(0, pack.HEAD.unpack_from(data)[5] - 3),
                        "source_len": pack.HEAD.unpack_from(data)[6] + 3}
            if k % 3 == 1 or (field == "log_decimation" and value <= 2 ** 30):
                valid.add(k)
            bad = _rewrite(data, head)
        path = tmp_path / f"fuzz{k}.dpk"
        path.write_bytes(bad)
        lines.append([f"turbine {k % 60} {path} {tmp_path}/F{k}", "set 3 0.02", "step 0"])
    calls = []
    for first in range(0, 300, 60):  # the host has 64 turbine slots: 60 packs per process
        run = run_host(host, library, script("load", "check on", *sum(lines[first:first + 60], [])), tmp_path,
                       timeout=600, name=f"fuzz{first}")
        assert run.returncode == 0, run.stderr[-2000:]
        assert not run.violations, run.violations[:3]
        calls += run.calls
    assert len(calls) == 300
    for k, c in enumerate(calls):
        if c.fail == 0:
            assert k in valid, (k, "accepted")
            continue
        assert c.fail == -1 and f"fuzz{k}.dpk: refused: " in c.message, (k, c.message)
