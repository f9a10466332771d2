"""The DISCON library driven by a C host that behaves like OpenFAST's ServoDyn.

Each test writes a script for tests/c/host.c, runs it in a subprocess on the
built libdiscon_py.so and checks the records, aviFAIL and avcMSG it reports.
"""
from __future__ import annotations

import csv
import os
import sys
from pathlib import Path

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

DT = 0.02


@pytest.fixture(scope="module")
def usflowt_full(tmp_path_factory):
    """USFLOWT, every feature on, cables from channel 3, ballast from StC group 2 of an OpenFAST v4 (N = 20) layout."""
    d = tmp_path_factory.mktemp("params")
    ps = full_features(load_params("usflowt"), cable_first_channel=3, ballast_first_stc_group=2, stc_group_size=20)
    return ps, write_parameters(ps, d / "usflowt_full.yaml")


def script(*lines: str) -> str:
    return "\n".join(lines) + "\n"


def test_commands_match_the_python_controller_bit_for_bit(library, host, usflowt_full, tmp_path):
    ps, path = usflowt_full
    seq = input_sequence(ps, 400, DT)
    watch, names = watch_line(ps)
    run = run_host(host, library, script(
        "load", f"turbine 0 {path} {tmp_path}/T1", watch + " 42 43 44 35 36 41 46 48 55 56 65 79", "check on",
        *step_lines(seq), "step -1", "unload"), tmp_path)
    assert run.returncode == 0, run.stderr
    assert run.violations == []
    steps = [c for c in run.calls if c.istatus in (0, 1)]
    assert len(steps) == 400
    expected, faults = controller_commands(ps, seq, names)
    got = np.array([c.values[:len(names)] for c in steps])
    assert np.array_equal(got, expected)
    assert faults == [0] * 400 and [c.fail for c in steps] == [0] * 400
    extra = np.array([c.values[len(names):] for c in steps])
    pitch = got[:, 0:1]
    assert np.array_equal(extra[:, 0:3], np.repeat(pitch, 3, axis=1))  # 42-44 carry the collective command
    assert np.all(extra[:, 3:] == np.float32([1, 0, 0, 0, 0, 0, 0, 0, 4]))  # 35 36 41 46 48 55 56 65 79
    assert run.calls[-1].istatus == -1 and run.calls[-1].fail == 0
    # the commands actually move: cables and ballast are driven, pitch regulates
    assert np.ptp(got[:, names.index("cable_delta_length_1")]) > 0.1
    assert np.ptp(got[:, names.index("ballast_force_1")]) > 0.0
    assert np.ptp(got[:, 0]) > 0.01


@pytest.mark.parametrize("name", ["nrel5mw_oc3", "iea15mw_volturnus"])
def test_shipped_parameter_files_match_the_controller(library, host, tmp_path, name):
    ps = load_params(name)
    seq = input_sequence(ps, 150, DT, seed=3)
    watch, names = watch_line(ps)
    run = run_host(host, library, script(
        "load", f"turbine 0 {ps.source} {tmp_path}/{name}", watch, "check on", *step_lines(seq), "step -1"),
        tmp_path)
    assert run.returncode == 0 and run.violations == [], (run.stderr, run.violations)
    expected, faults = controller_commands(ps, seq, names)
    got = np.array([c.values for c in run.calls[:-1]])
    assert np.array_equal(got, expected)
    assert faults == [0] * len(faults) and [c.fail for c in run.calls] == [0] * len(run.calls)


def test_lifecycle_errors_name_the_record_and_reason(library, host, usflowt_full, tmp_path):
    ps, path = usflowt_full
    seq = input_sequence(ps, 5, DT)
    good = step_lines(seq)
    run = run_host(host, library, script(
        "load", f"turbine 0 {path} {tmp_path}/L1", "watch 45 47",
        "step 1 2=0 3=0.02",                           # 0: a step before initialisation
        "step 7",                                      # 1: not an iStatus
        "step 0 2=0 3=0 20=50 4=0.1",                  # 2: dt = 0 on the first call
        good[0], good[1],                              # 3, 4: a good restart of the sequence
        "step 1 2=0.04 3=0.02 20=nan",                 # 5: NaN generator speed
        "step 1 2=0.06 3=0.02 20=50.1",                # 6: healthy again
        "step 1 2=0.08 3=0.025 20=50.1",               # 7: dt changed
        "step 1 2=0.10 3=0.02 4=7",                    # 8: implausible blade pitch
        "step -1",                                     # 9: close
        "step -1",                                     # 10: close again
        "step 1 2=0.12 3=0.02",                        # 11: step after close
        good[0],                                       # 12: a new simulation
        "step -1"), tmp_path)
    assert run.returncode == 0, run.stderr
    c = run.calls
    assert c[0].fail == -1 and "record 1 (iStatus) = 1 before the turbine" in c[0].message
    assert c[1].fail == -1 and "record 1 (iStatus) = 7" in c[1].message
    assert c[2].fail == -1 and "record 3 (dt, s) = 0" in c[2].message and "> 0" in c[2].message
    assert c[3].fail == 0 and c[4].fail == 0
    assert c[5].fail == -1 and "record 20 (generator_speed, rad/s) = nan" in c[5].message
    assert np.array_equal(c[5].values, c[4].values)  # last valid commands held
    assert c[6].fail == 0
    assert c[7].fail == -1 and "record 3 (dt, s) = 0.025" in c[7].message and "differs" in c[7].message
    assert c[8].fail == -1 and "record 4 (blade_pitch, rad) = 7" in c[8].message
    assert c[9].fail == 0
    assert c[10].fail == -1 and "not running" in c[10].message
    assert c[11].fail == -1 and "before the turbine" in c[11].message
    assert c[12].fail == 0 and c[13].fail == 0
    assert all(str(tmp_path / "L1") in x.message for x in c if x.fail and "iStatus) = 7" not in x.message)


def test_parameter_file_errors_keep_answering_until_reinitialised(library, host, usflowt_full, tmp_path):
    ps, path = usflowt_full
    bad = tmp_path / "bad.yaml"
    bad.write_text(path.read_text().replace("pitch_rate_max: 0.1745", "pitch_rate_max: fast"))
    assert "fast" in bad.read_text()
    missing = tmp_path / "missing.yaml"
    seq = input_sequence(ps, 3, DT)
    run = run_host(host, library, script(
        "load",
        f"turbine 0 {missing} {tmp_path}/P0", seq_step(seq, 0, 0), seq_step(seq, 1, 1), "step -1",
        f"turbine 1 {bad} {tmp_path}/P1", seq_step(seq, 0, 0), seq_step(seq, 1, 1), seq_step(seq, 2, 1), "step -1",
        f"turbine 2 {path} {tmp_path}/P2", seq_step(seq, 0, 0), seq_step(seq, 1, 1), "step -1"), tmp_path)
    assert run.returncode == 0, run.stderr
    p0, p1, p2 = run.of(0), run.of(1), run.of(2)
    assert all(x.fail == -1 for x in p0)
    assert str(missing) in p0[0].message and "No such file or directory" in p0[0].message
    assert p0[1].message == p0[0].message  # the failure keeps being answered
    assert all(x.fail == -1 for x in p1)
    assert str(bad) in p1[0].message and "actuators.pitch_rate_max" in p1[0].message and "'fast'" in p1[0].message
    assert p1[2].message == p1[0].message
    assert [x.fail for x in p2] == [0, 0, 0]  # other turbines are unaffected


def seq_step(seq, j, status):
    return step_lines(seq, j, j + 1, start_status=status)[0]


def test_array_size_is_checked_before_records_past_1000(library, host, tmp_path):
    base = load_params("usflowt")
    plain = write_parameters(base, tmp_path / "plain.yaml")
    ballast = write_parameters(base.replace(ballast_control=True, ballast_integral_gain=1e5), tmp_path / "ballast.yaml")
    cable = write_parameters(base.replace(cable_control=True, cable_kp=1e9, cable_first_channel=40),
                             tmp_path / "cable.yaml")
    comp = write_parameters(base.replace(pitch_compensation=True, kc_pitch=[1.0]), tmp_path / "comp.yaml")
    seq = input_sequence(base, 2, DT)
    run = run_host(host, library, script(
        "load", "check on",
        f"turbine 0 {plain} {tmp_path}/A0 3300", "set 129 100", seq_step(seq, 0, 0),
        f"turbine 1 {plain} {tmp_path}/A1 3300", "set 129 1000", seq_step(seq, 0, 0), seq_step(seq, 1, 1),
        f"turbine 2 {ballast} {tmp_path}/A2 3300", "set 129 1000", seq_step(seq, 0, 0),
        f"turbine 3 {comp} {tmp_path}/A3 3300", "set 129 1010", seq_step(seq, 0, 0),
        f"turbine 4 {cable} {tmp_path}/A4 3300", "set 129 2670", seq_step(seq, 0, 0),
        f"turbine 5 {ballast} {tmp_path}/A5 3300", "set 129 2815", seq_step(seq, 0, 0),
        f"turbine 6 {ballast} {tmp_path}/A6 2830", seq_step(seq, 0, 0), seq_step(seq, 1, 1)), tmp_path)
    assert run.returncode == 0, run.stderr
    assert run.violations == []  # nothing written past record 129, only owned records
    a = {k: run.of(k) for k in range(7)}
    assert a[0][0].fail == -1 and "record 129 (size of avrSWAP) = 100" in a[0][0].message
    assert [x.fail for x in a[1]] == [0, 0]  # platform motion not needed: a 1000-record array is fine
    # ballast needs platform pitch (1005) and writes column 1's force to 2818: the output is checked first
    assert a[2][0].fail == -1 and "record 2818" in a[2][0].message and "record 129 = 1000" in a[2][0].message
    assert a[3][0].fail == -1 and "record 1011 (platform_pitch_rate)" in a[3][0].message
    # cable 1 on channel 40: DeltaL in 2679, beyond 2670
    assert a[4][0].fail == -1 and "record 2679" in a[4][0].message
    # ballast column 1 in StC group 1 (J = 2800): force z at 2818 > 2815
    assert a[5][0].fail == -1 and "record 2818" in a[5][0].message
    # a 2830-record array holds column 1 (2818) but not column 2 (2843)
    assert a[6][0].fail == -1 and "record 2843" in a[6][0].message


def test_message_length_follows_record_49(library, host, tmp_path):
    plain = write_parameters(load_params("usflowt"), tmp_path / "plain.yaml")
    run = run_host(host, library, script(
        "load", f"turbine 0 {plain} {tmp_path}/M0", "set 49 24", "step 7",
        "set 49 1", "step 7", "set 49 nan", "step 7", "set 49 0", "step 7"), tmp_path)
    # the host exits with status 3 if a byte past record 49 was written
    assert run.returncode == 0, (run.text, run.stderr)
    c = run.calls
    assert [x.fail for x in c] == [-1, -1, -1, -1]
    assert c[0].message == "discon_py: record 1 (iS"  # 23 characters and the NUL
    assert c[1].message == ""


def test_eight_turbines_in_one_process_are_independent(library, host, tmp_path):
    """Eight turbines, eight parameter files, one library path, interleaved calls:
    each turbine's commands are those of its own isolated run."""
    base = {"usflowt": load_params("usflowt"), "nrel5mw_oc3": load_params("nrel5mw_oc3"),
            "iea15mw_volturnus": load_params("iea15mw_volturnus")}
    variants = [
        full_features(base["usflowt"]),
        full_features(base["usflowt"], cable_first_channel=4, ballast_first_stc_group=3,
                      platform_rate_source="nacelle_acceleration"),
        base["usflowt"],
        full_features(base["nrel5mw_oc3"], kc_pitch=[0.5, 0.25, 0.1], platform_rate_source="tower_top_acceleration"),
        base["nrel5mw_oc3"],
        full_features(base["iea15mw_volturnus"], cable_count=4, ballast_columns=4, cable_first_channel=10),
        base["iea15mw_volturnus"].replace(pitch_compensation=True, kc_pitch=[0.8]),
        full_features(base["usflowt"], kp=[-0.03, -0.015, -0.008], stc_group_size=20),
    ]
    files = [write_parameters(ps, tmp_path / f"turbine{k}.yaml") for k, ps in enumerate(variants)]
    n = 120
    seqs = [input_sequence(ps, n, DT, seed=k) for k, ps in enumerate(variants)]
    watches = [watch_line(ps) for ps in variants]
    setup = ["load"]
    for k in range(8):
        setup += [f"turbine {k} {files[k]} {tmp_path}/farm/T{k}", watches[k][0]]
    (tmp_path / "farm").mkdir()
    interleaved = list(setup)
    lines = [step_lines(s) for s in seqs]
    for j in range(n):
        for k in range(8):
            interleaved += [f"use {k}", lines[k][j]]
    interleaved += [x for k in range(8) for x in (f"use {k}", "step -1")]
    sequential = list(setup)
    for k in range(8):
        sequential += [f"use {k}", *lines[k], "step -1"]
    run_i = run_host(host, library, script(*interleaved), tmp_path, name="interleaved")
    run_s = run_host(host, library, script(*sequential), tmp_path, name="sequential")
    assert run_i.returncode == 0 and run_s.returncode == 0, (run_i.stderr, run_s.stderr)
    for k in range(8):
        got_i = np.array([c.values for c in run_i.of(k)[:n]])
        got_s = np.array([c.values for c in run_s.of(k)[:n]])
        expected, _ = controller_commands(variants[k], seqs[k], watches[k][1])
        assert np.array_equal(got_i, got_s), f"turbine {k}: interleaved differs from sequential"
        assert np.array_equal(got_i, expected), f"turbine {k}: differs from the Python controller"
        assert all(c.fail == 0 for c in run_i.of(k)), [c.message for c in run_i.of(k) if c.fail]
    # the turbines really are different
    assert len({got.tobytes() for got in (np.array([c.values[:2] for c in run_i.of(k)[:n]]) for k in range(8))}) == 8


def test_eight_turbines_on_two_host_threads(library, host, tmp_path):
    """Eight turbines, four per host thread, calls interleaved within each thread
    and concurrent between them: each is bit-identical to the Python controller."""
    variants = [full_features(load_params("usflowt"), kp=[-0.02 * (1 + 0.1 * k), -0.01, -0.005],
                              cable_first_channel=1 + 3 * k % 12) for k in range(8)]
    files = [write_parameters(ps, tmp_path / f"t{k}.yaml") for k, ps in enumerate(variants)]
    n = 150
    seqs = [input_sequence(ps, n, DT, seed=10 + k) for k, ps in enumerate(variants)]
    watches = [watch_line(ps) for ps in variants]
    mine = {0: range(0, 4), 1: range(4, 8)}
    for th, ks in mine.items():
        lines = []
        for k in ks:
            lines += [f"turbine {k} {files[k]} {tmp_path}/th{th}_T{k}", watches[k][0]]
        steps = {k: step_lines(seqs[k]) for k in ks}
        for j in range(n):
            for k in ks:
                lines += [f"use {k}", steps[k][j]]
        lines += [x for k in ks for x in (f"use {k}", "step -1")]
        (tmp_path / f"thread{th}.txt").write_text(script(*lines))
    run = run_host(host, library, script(
        "load", f"thread {tmp_path}/thread0.txt {tmp_path}/thread0.out",
        f"thread {tmp_path}/thread1.txt {tmp_path}/thread1.out", "join"), tmp_path)
    assert run.returncode == 0, run.stderr
    from host_runner import HostRun
    for th, ks in mine.items():
        out = HostRun((tmp_path / f"thread{th}.out").read_text(), 0, "", "")
        for k in ks:
            got = np.array([c.values for c in out.of(k)[:n]])
            expected, _ = controller_commands(variants[k], seqs[k], watches[k][1])
            assert np.array_equal(got, expected), f"thread {th}, turbine {k}"
            assert all(c.fail == 0 for c in out.of(k)), [c.message for c in out.of(k) if c.fail]


def test_checkpoint_and_restart_continue_bit_identically(library, host, usflowt_full, tmp_path):
    ps, path = usflowt_full
    n, k = 300, 137
    seq = input_sequence(ps, n, DT, seed=5)
    watch, names = watch_line(ps)
    lines = step_lines(seq)
    root = tmp_path / "R1"
    reference = run_host(host, library, script("load", f"turbine 0 {path} {root}", watch, *lines, "step -1"),
                         tmp_path, name="reference")
    # first process: run to step k, checkpoint, run on (the state moves past the checkpoint), stop
    first = run_host(host, library, script(
        "load", f"turbine 0 {path} {root}", watch, *lines[:k], "step -8", *lines[k:k + 50], "step -1"),
        tmp_path, name="first")
    assert (tmp_path / "R1.discon_py.chkp").exists()
    # a new process restarts from the checkpoint (iStatus -9 is its first call)
    second = run_host(host, library, script(
        "load", f"turbine 0 {path} {root}", watch, "step -9", *step_lines(seq, k, n, start_status=1), "step -1"),
        tmp_path, name="second")
    # the same process restores in place after running ahead
    in_place = run_host(host, library, script(
        "load", f"turbine 0 {path} {root}", watch, *lines[:k], "step -8", *lines[k:k + 30], "step -9",
        *step_lines(seq, k, n, start_status=1), "step -1"), tmp_path, name="in_place")
    for r in (reference, first, second, in_place):
        assert r.returncode == 0, r.stderr
        assert all(c.fail == 0 for c in r.calls), [c.message for c in r.calls if c.fail]
    ref = np.array([c.values for c in reference.calls[k:n]])
    restarted = [c for c in second.calls if c.istatus == 1]
    assert second.calls[0].istatus == -9
    assert np.array_equal(np.array([c.values for c in restarted]), ref)
    again = [c for c in in_place.calls if c.istatus == 1][k - 1 + 30:]
    assert np.array_equal(np.array([c.values for c in again]), ref)


def test_openfast_style_checkpoint_names_and_bad_checkpoints(library, host, usflowt_full, tmp_path):
    """OpenFAST passes "<CheckpointRoot>.dll.chkp" in accINFILE for -8 and -9 (the
    parameter file is not named on a restart: the checkpoint remembers it)."""
    ps, path = usflowt_full
    n, k = 120, 60
    seq = input_sequence(ps, n, DT, seed=6)
    watch, _ = watch_line(ps)
    lines = step_lines(seq)
    ck = tmp_path / "sim.3000.dll.chkp"
    root = tmp_path / "OF"
    reference = run_host(host, library, script("load", f"turbine 0 {path} {root}", watch, *lines), tmp_path,
                         name="reference")
    write = run_host(host, library, script(
        "load", f"turbine 0 {path} {root}", watch, *lines[:k], f"infile {ck}", "step -8", f"infile {path}",
        *lines[k:k + 10]), tmp_path, name="write")
    assert write.calls[k].istatus == -8 and write.calls[k].fail == 0, write.calls[k].message
    assert ck.exists() and not (tmp_path / "OF.discon_py.chkp").exists()
    restored = run_host(host, library, script(
        "load", f"turbine 0 {ck} {root}", watch, "step -9", f"infile {path}",
        *step_lines(seq, k, n, start_status=1)), tmp_path, name="restored")
    assert restored.returncode == 0, restored.stderr
    assert restored.calls[0].fail == 0, restored.calls[0].message
    assert np.array_equal(np.array([c.values for c in restored.calls[1:]]),
                          np.array([c.values for c in reference.calls[k:n]]))
    # a corrupt checkpoint and a missing one are refused with the file named
    data = bytearray(ck.read_bytes())
    data[100] ^= 0xFF
    bad = tmp_path / "bad.dll.chkp"
    bad.write_bytes(bytes(data))
    refused = run_host(host, library, script(
        "load", f"turbine 0 {bad} {tmp_path}/B1", "step -9", f"turbine 1 {tmp_path}/none.dll.chkp {tmp_path}/B2",
        "step -9", "step 1"), tmp_path, name="refused")
    assert refused.calls[0].fail == -1 and str(bad) in refused.calls[0].message \
        and "corrupt" in refused.calls[0].message
    assert refused.calls[1].fail == -1 and "none.dll.chkp" in refused.calls[1].message \
        and "No such file" in refused.calls[1].message
    assert refused.calls[2].fail == -1 and "before the turbine" in refused.calls[2].message


def _fnv1a(data: bytes) -> int:
    h = 14695981039346656037
    for b in data:
        h = ((h ^ b) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


def test_a_restart_cannot_take_over_a_running_turbine_or_run_from_a_foreign_checkpoint(
        library, host, usflowt_full, tmp_path):
    """-9 from a second avrSWAP array with the running turbine's root is refused
    like a second iStatus 0 (the owner may still be stepping it), and the owner
    steps on as if nothing happened. A checkpoint of another state layout is
    refused, and a turbine that this -9 opened stays failed instead of running
    from a cold state."""
    ps, path = usflowt_full
    n, k = 80, 40
    seq = input_sequence(ps, n, DT, seed=8)
    watch, _ = watch_line(ps)
    lines = step_lines(seq)
    root = tmp_path / "TK"
    run = run_host(host, library, script(
        "load", f"turbine 0 {path} {root}", watch, *lines[:k], "step -8",
        f"turbine 1 {path} {root}", watch, "step -9", "use 0", *lines[k:], "step -1"), tmp_path, name="takeover")
    reference = run_host(host, library, script("load", f"turbine 0 {path} {root}2", watch, *lines, "step -1"),
                         tmp_path, name="reference")
    assert run.returncode == 0 and reference.returncode == 0, run.stderr + reference.stderr
    (refused,) = run.of(1)
    assert refused.fail == -1 and "already running with another avrSWAP array" in refused.message, refused.message
    owner = [c for c in run.of(0) if c.istatus == 1]
    assert all(c.fail == 0 for c in run.of(0)), [c.message for c in run.of(0) if c.fail]
    assert np.array_equal(np.array([c.values for c in owner]),
                          np.array([c.values for c in reference.calls if c.istatus == 1]))
    # a checkpoint whose layout hash is another (a valid file: the checksum recomputed)
    data = bytearray((tmp_path / "TK.discon_py.chkp").read_bytes())
    hash_len = int.from_bytes(data[16:20], "little")
    assert hash_len > 0 and chr(data[40]) in "0123456789abcdef"
    data[40] = ord("g")
    data[-8:] = _fnv1a(bytes(data[:-8])).to_bytes(8, "little")
    foreign = tmp_path / "foreign.dll.chkp"
    foreign.write_bytes(bytes(data))
    restart = run_host(host, library, script(
        "load", f"turbine 0 {foreign} {tmp_path}/FG", watch, "step -9", f"infile {path}", lines[k], lines[k + 1]),
        tmp_path, name="foreign")
    assert restart.returncode == 0, restart.stderr
    assert [c.fail for c in restart.calls] == [-1, -1, -1]
    assert all("another state or parameter layout" in c.message and str(foreign) in c.message
               for c in restart.calls), [c.message for c in restart.calls]


def test_log_file_has_named_columns_units_and_decimation(library, host, tmp_path):
    ps = full_features(load_params("usflowt"), log_enabled=True, log_decimation=3)
    path = write_parameters(ps, tmp_path / "log.yaml")
    n = 100
    seq = input_sequence(ps, n, DT, seed=7)
    watch, names = watch_line(ps)
    run = run_host(host, library, script("load", f"turbine 0 {path} {tmp_path}/W1", watch, *step_lines(seq),
                                         "step -1"), tmp_path)
    assert run.returncode == 0 and all(c.fail == 0 for c in run.calls)
    log = tmp_path / "W1.discon_py.tsv"
    rows = list(csv.reader(log.open(), delimiter="\t"))
    header, units, data = rows[0], rows[1], rows[2:]
    assert header[:3] == ["time", "dt", "generator_speed"] and units[:3] == ["s", "s", "rad/s"]
    assert "pitch_command" in header and "cable_delta_length_3" in header and "ballast_force_3" in header
    assert "cable_delta_length_4" not in header  # only the 3 cables configured
    assert len(data) == len(range(0, n, 3)) and all(len(r) == len(header) for r in data)
    values = np.array(data, dtype=float)
    commands = np.array([c.values[0] for c in run.calls[:n]])[::3]
    assert np.allclose(values[:, header.index("pitch_command")], commands, rtol=1e-6, atol=1e-9)
    # every column carries the law's value to 9 significant digits
    from library_support import INPUT_NAMES

    from discon_py.harness.controller import Controller
    from discon_py.law.signals import O
    c = Controller(ps)
    outs = []
    for j in range(n):
        c.step(**{k: float(seq[k][j]) for k in INPUT_NAMES})
        outs.append(c.outputs.copy())
    outs = np.array(outs[::3])
    for col, name in enumerate(header):
        want = seq[name][::3].astype(float) if name in seq else outs[:, O[name]]
        assert np.allclose(values[:, col], want, rtol=2e-8, atol=1e-300), name
    # a reader that knows only "two header lines, then tab-separated numbers" gets the same table
    table = np.loadtxt(log, delimiter="\t", skiprows=2, ndmin=2)
    assert table.shape == (len(data), len(header))
    assert np.array_equal(table, values)


def test_one_hundred_load_unload_cycles_do_not_grow_memory(library, host, tmp_path):
    ps = full_features(load_params("usflowt"), log_enabled=True)
    path = write_parameters(ps, tmp_path / "cycle.yaml")
    seq = input_sequence(ps, 10, DT)
    block = ["load", f"turbine 0 {path} {tmp_path}/C1", *step_lines(seq), "step -1", "unload"]
    run = run_host(host, library, script(
        *block, "repeat 20", *block, "end", "rss", "repeat 80", *block, "end", "rss"), tmp_path)
    assert run.returncode == 0, run.stderr
    assert len(run.calls) == 101 * 11 and all(c.fail == 0 for c in run.calls)
    after_20, after_100 = run.rss_kb
    assert after_100 - after_20 < 2048, f"RSS grew by {after_100 - after_20} kB over 80 cycles"


def test_start_up_failure_is_reported_on_every_call(library, host, tmp_path):
    plain = write_parameters(load_params("usflowt"), tmp_path / "plain.yaml")
    seq = input_sequence(load_params("usflowt"), 2, DT)
    text = script("load", f"turbine 0 {plain} {tmp_path}/S1", seq_step(seq, 0, 0), seq_step(seq, 1, 1),
                  "step -1", seq_step(seq, 0, 0))
    env = dict(os.environ, DISCON_PY_PYTHON=str(tmp_path / "no" / "python"))
    run = run_host(host, library, text, tmp_path, env=env, name="nopython")
    assert run.returncode == 0, run.stderr
    assert [c.fail for c in run.calls] == [-1] * 4
    assert all("DISCON_PY_PYTHON" in c.message and str(tmp_path / "no" / "python") in c.message for c in run.calls)
    # a Python without numpy / discon_py: the library looks where the environment that built it has them
    base_python = Path(sys.base_prefix) / "bin" / f"python{sys.version_info[0]}.{sys.version_info[1]}"
    env = dict(os.environ, DISCON_PY_PYTHON=str(base_python))
    run = run_host(host, library, text, tmp_path, env=env, name="barepython")
    assert run.returncode == 0, run.stderr
    assert [c.fail for c in run.calls] == [0, 0, 0, 0], [c.message for c in run.calls]
    # an environment whose discon_py cannot be imported: start-up fails once and keeps failing, saying what
    # to install or to use a pack
    from library_support import python_environment
    python, site = python_environment(tmp_path / "broken")
    (site / "deps.pth").unlink()
    (site / "discon_py").mkdir()
    (site / "discon_py" / "__init__.py").write_text("raise ImportError('a broken discon_py')\n")
    env = dict(os.environ, DISCON_PY_PYTHON=str(python))
    run = run_host(host, library, text, tmp_path, env=env, name="brokenpython")
    assert run.returncode == 0, run.stderr
    assert [c.fail for c in run.calls] == [-1] * 4
    message = run.calls[0].message
    assert "could not import discon_py.discon.entry: ImportError: a broken discon_py" in message, message
    assert f"{python} -m pip install discon_py" in message and "discon-py pack FILE -o FILE.dpk" in message
    assert all(c.message.endswith(message.split(": ", 1)[1]) for c in run.calls)


def test_two_turbines_with_one_root_conflict_clearly(library, host, usflowt_full, tmp_path):
    ps, path = usflowt_full
    seq = input_sequence(ps, 4, DT)
    watch, names = watch_line(ps)
    run = run_host(host, library, script(
        "load", f"turbine 0 {path} {tmp_path}/same", watch, seq_step(seq, 0, 0),
        f"turbine 1 {path} {tmp_path}/same", watch, seq_step(seq, 0, 0), seq_step(seq, 1, 1),
        "use 0", seq_step(seq, 1, 1), seq_step(seq, 2, 1)), tmp_path)
    c0, c1 = run.of(0), run.of(1)
    assert [x.fail for x in c1] == [-1, -1]
    assert "already running with another avrSWAP array" in c1[0].message and "same" in c1[0].message
    assert [x.fail for x in c0] == [0, 0, 0]
    expected, _ = controller_commands(ps, seq, names, last=3)
    assert np.array_equal(np.array([x.values for x in c0]), expected)


def test_a_warning_is_reported_once_when_it_appears(library, host, tmp_path):
    ps = load_params("usflowt")
    path = write_parameters(ps, tmp_path / "w.yaml")
    rated = ps["rated_rotor_speed"] * ps["gearbox_ratio"]
    lines = ["load", "check on", f"turbine 0 {path} {tmp_path}/O1", "watch 45 47",
             f"step 0 2=0 3=0.02 4=0.1 20={rated}"]
    lines += [f"step 1 2={0.02 * j} 3=0.02 4=0.1 20={rated * min(1 + 0.05 * j, 1.8)}" for j in range(1, 150)]
    run = run_host(host, library, script(*lines), tmp_path)
    fails = [c.fail for c in run.calls]
    assert 1 in fails and -1 not in fails
    first = fails.index(1)
    assert "overspeed" in run.calls[first].message
    assert fails[first + 1:] == [0] * (len(fails) - first - 1)
    assert not run.violations, run.violations  # among them: avcMSG emptied by the calls after the warning
    pitch = np.array([c.values[0] for c in run.calls[first:]])
    assert np.all(np.diff(pitch) > 0)  # feathering at the rate limit


def test_log_keeps_every_row_when_the_host_outruns_the_writer(library, host, tmp_path):
    """Two 10,000-call loops without pause fill the log's 4096-row ring several
    times over: the step then waits for the writer thread, and no row is lost or
    repeated. The rows reach the file while the turbine is still open (the
    writer flushes at least once a second)."""
    ps = full_features(load_params("usflowt"), log_enabled=True, log_decimation=1)
    path = write_parameters(ps, tmp_path / "fast.yaml")
    log = tmp_path / "F1.discon_py.tsv"
    run = run_host(host, library, script(
        "load", f"turbine 0 {path} {tmp_path}/F1", "signal 20 50.25 2.5 0.3", "signal 21 1.005 0.05 0.3",
        "signal 27 15 1 0.1", "step 0 2=0 3=0.0125 4=0.1 20=50.25 21=1.005 27=15", "time 10000 0.0125",
        "sleep 1500", f"lines {log}", "step -1"), tmp_path)
    assert run.returncode == 0, run.stderr
    assert [c.fail for c in run.calls] == [0, 0] and int(run.timings[0][6]) == 0
    rows = list(csv.reader(log.open(), delimiter="\t"))
    header, data = rows[0], np.array(rows[2:], dtype=float)
    assert data.shape == (1 + 2 * 10000, len(header))
    time = data[:, header.index("time")]
    assert time[0] == 0.0 and np.allclose(np.diff(time), 0.0125, atol=1e-4), "a row lost or repeated"
    assert run.line_counts == [2 + data.shape[0]], "rows not on disk while the turbine is open"


def _log_rows(path: Path) -> tuple[list[str], np.ndarray]:
    """A log's header names and its rows, each checked to be whole (as many fields as names)."""
    rows = list(csv.reader(path.open(), delimiter="\t"))
    header = rows[0]
    assert all(len(r) == len(header) for r in rows[1:]), "a torn or short row"
    return header, np.array(rows[2:], dtype=float)


def test_a_host_that_exits_without_the_final_call_gets_every_row(library, host, tmp_path):
    """A host that exits without iStatus -1 or dlclose: the library's exit
    handler stops the writer after the last published row, so the log on
    disk holds every step."""
    ps = full_features(load_params("usflowt"), log_enabled=True, log_decimation=1)
    path = write_parameters(ps, tmp_path / "exit.yaml")
    run = run_host(host, library, script(
        "load", f"turbine 0 {path} {tmp_path}/X1", "signal 20 50.25 2.5 0.3", "signal 21 1.005 0.05 0.3",
        "step 0 2=0 3=0.0125 4=0.1 20=50.25 21=1.005 27=15", "time 3000 0.0125", "exit 5"), tmp_path)
    assert run.returncode == 5, run.stderr
    header, data = _log_rows(tmp_path / "X1.discon_py.tsv")
    assert data.shape == (1 + 2 * 3000, len(header))
    assert np.allclose(np.diff(data[:, header.index("time")]), 0.0125, atol=1e-4), "a row lost or repeated"


def test_a_host_that_exits_while_another_thread_steps_does_not_crash(library, host, tmp_path):
    """The host's main thread exits while a second thread is still stepping a
    logged turbine (a paced loop of seconds, each call logging). The exit handler
    stops the logs without freeing them, so the stepping thread's rows go to
    memory that is still there: the process ends with the host's exit code,
    and each log holds whole, consecutive rows up to where it was stopped."""
    ps = full_features(load_params("usflowt"), log_enabled=True, log_decimation=1)
    path = write_parameters(ps, tmp_path / "exit.yaml")
    (tmp_path / "stepper.txt").write_text(script(
        f"turbine 1 {path} {tmp_path}/S2", "signal 20 50.25 2.5 0.3", "signal 21 1.005 0.05 0.3",
        "step 0 2=0 3=0.0125 4=0.1 20=50.25 21=1.005 27=15", "time 1000000 0.0125 5000"))
    for attempt in range(3):
        run = run_host(host, library, script(
            "load", f"turbine 0 {path} {tmp_path}/S1", "step 0 2=0 3=0.0125 4=0.1 20=50.25 21=1.005 27=15",
            f"thread {tmp_path}/stepper.txt {tmp_path}/stepper.out", "sleep 1000", "exit 5"), tmp_path,
            name=f"exit{attempt}")
        assert run.returncode == 5, f"attempt {attempt}: exit status {run.returncode}: {run.stderr[-2000:]}"
        header, main_rows = _log_rows(tmp_path / "S1.discon_py.tsv")
        assert main_rows.shape == (1, len(header))
        header, rows = _log_rows(tmp_path / "S2.discon_py.tsv")
        assert rows.shape[0] > 1000, "the stepping thread had not run long when the host exited"
        expected = (np.arange(rows.shape[0]) * 0.0125).astype(np.float32)  # record 2 is float32
        assert np.array_equal(rows[:, header.index("time")].astype(np.float32), expected), "a row lost or repeated"


def test_the_hosts_work_between_calls_leaves_the_steps_unchanged(library, host, tmp_path):
    """The host's `work KB` (bench_library.py's solver-like runs) stores to its
    own buffer between timed calls: the logged steps are the same, line for
    line, as without it."""
    ps = full_features(load_params("usflowt"), log_enabled=True, log_decimation=1)
    path = write_parameters(ps, tmp_path / "work.yaml")
    logs = []
    for name, work in (("plain", []), ("work", ["work 256"])):
        run = run_host(host, library, script(
            "load", f"turbine 0 {path} {tmp_path}/{name}", "signal 20 50.25 2.5 0.3", "signal 21 1.005 0.05 0.3",
            "step 0 2=0 3=0.0125 4=0.1 20=50.25 21=1.005 27=15", *work, "time 300 0.0125 1000", "step -1"),
            tmp_path, name=name)
        assert run.returncode == 0 and int(run.timings[0][6]) == 0, run.stderr
        logs.append((tmp_path / f"{name}.discon_py.tsv").read_text().splitlines())
    assert len(logs[0]) == 2 + 1 + 2 * 300 and logs[1] == logs[0]


#: calls with a NaN generator speed: runs of held calls, on logged and unlogged calls of a log every third call
HELD_CALLS = (40, 41, 42, 45, 46, 50, 51, 52, 53, 70)


def _with_bad_speed(seq: dict[str, np.ndarray], calls) -> dict[str, np.ndarray]:
    bad = {k: v.copy() for k, v in seq.items()}
    bad["generator_speed"][list(calls)] = np.nan
    return bad


#: (name, decimation) of the turbines beside each other in the logging tests: no log, every call, every third
LOG_VARIANTS = (("off", None), ("every", 1), ("third", 3))


def _run_beside_unlogged(library, host, tmp_path, base, seq, watch, around=lambda j: ((), ())):
    """The turbines of LOG_VARIANTS, one parameter file and root each, called
    round robin on the same inputs (``around(j)``: host commands before and
    after call j); checks that the logged ones answer every call with the
    unlogged turbine's commands, aviFAIL and message, and returns its calls."""
    n = len(seq["time"])
    lines = step_lines(seq)
    commands = ["load"]
    for k, (name, decimation) in enumerate(LOG_VARIANTS):
        ps = base if decimation is None else base.replace(log_enabled=True, log_decimation=decimation)
        commands += [f"turbine {k} {write_parameters(ps, tmp_path / f'{name}.yaml')} {tmp_path}/{name}", watch]
    for j in range(n):
        before, after = around(j)
        for k in range(len(LOG_VARIANTS)):
            commands += [f"use {k}", *before, lines[j], *after]
    commands += [x for k in range(len(LOG_VARIANTS)) for x in (f"use {k}", "step -1")]
    run = run_host(host, library, script(*commands), tmp_path)
    assert run.returncode == 0, run.stderr
    plain = run.of(0)[:n]
    for k, (name, _) in enumerate(LOG_VARIANTS):
        calls = run.of(k)[:n]
        assert np.array_equal(np.array([c.values for c in calls]), np.array([c.values for c in plain])), name
        assert [(c.fail, c.message.replace(f"/{name}]", "/off]")) for c in calls] == \
            [(c.fail, c.message) for c in plain], name
    return plain


def test_logged_turbines_hold_and_report_as_an_unlogged_one(library, host, tmp_path):
    """A logged call's step writes its inputs and outputs straight into its
    log row, and the next call finds the last commands there: with runs of bad
    inputs on logged and unlogged calls, turbines logging every call, every
    third call and none give the Python controller's commands and faults and
    the same messages, and the log rows hold the commands the calls returned."""
    base = full_features(load_params("usflowt"))
    n = 90
    seq = _with_bad_speed(input_sequence(base, n, DT, seed=4), HELD_CALLS)
    watch, names = watch_line(base)
    expected, faults = controller_commands(base, seq, names)
    assert [j for j in range(n) if faults[j] != 0] == list(HELD_CALLS)
    plain = _run_beside_unlogged(library, host, tmp_path, base, seq, watch)
    assert np.array_equal(np.array([c.values for c in plain]), expected)
    assert [j for j in range(n) if plain[j].fail == -1] == list(HELD_CALLS)
    assert all("record 20 (generator_speed" in plain[j].message for j in HELD_CALLS), plain[HELD_CALLS[0]].message
    for name, decimation in LOG_VARIANTS[1:]:
        header, rows = _log_rows(tmp_path / f"{name}.discon_py.tsv")
        logged = list(range(0, n, decimation))
        assert rows.shape == (len(logged), len(header))
        for col in ("pitch_command", "torque_command", "cable_delta_length_1", "ballast_force_1"):
            # the log's float64 (9 significant digits) against the host's float32 records
            np.testing.assert_allclose(rows[:, header.index(col)], expected[logged, names.index(col)],
                                       rtol=1e-7, atol=1e-12, err_msg=f"{name}: {col}")
            if decimation == 1:  # a held call's row repeats the command of the call before
                held = rows[list(HELD_CALLS), header.index(col)]
                assert np.array_equal(held, rows[[j - 1 for j in HELD_CALLS], header.index(col)]), (name, col)
        assert np.isnan(rows[[logged.index(j) for j in HELD_CALLS if j in logged], header.index("generator_speed")]).all()


def test_a_call_with_an_unavailable_record_repeats_the_last_commands_on_logged_turbines(library, host, tmp_path):
    """A call whose ballast record lies past record 129 does not step: its
    log row and the held calls after it repeat the last commands, on turbines
    logging every call, every third call and none alike."""
    base = full_features(load_params("usflowt"))
    n, short, held = 40, (30, 31), (32, 33)  # call 30 is logged with either decimation
    seq = _with_bad_speed(input_sequence(base, n, DT, seed=5), held)
    watch, names = watch_line(base)
    plain = _run_beside_unlogged(library, host, tmp_path, base, seq, watch, around=lambda j: (
        (["set 129 2700"], ["set 129 3300"]) if j in short else ((), ())))
    assert [j for j in range(n) if plain[j].fail == -1] == [*short, *held]
    assert all("record 2818" in plain[j].message for j in short), plain[short[0]].message
    pitch, torque = names.index("pitch_command"), names.index("torque_command")
    last = plain[short[0] - 1].values
    for j in (*short, *held):
        assert (plain[j].values[pitch], plain[j].values[torque]) == (last[pitch], last[torque]), j
    assert last[pitch] != 0.0 and last[torque] != 0.0
    header, rows = _log_rows(tmp_path / "every.discon_py.tsv")
    for j in (*short, *held):
        assert rows[j, header.index("pitch_command")] == rows[short[0] - 1, header.index("pitch_command")], j
        assert rows[j, header.index("torque_command")] == rows[short[0] - 1, header.index("torque_command")], j


@pytest.mark.parametrize("decimation", [1, 3])
def test_a_restart_holds_the_commands_of_the_checkpointed_call(library, host, tmp_path, decimation):
    """A checkpoint keeps the last call's commands, which a logged turbine's
    step wrote into its log row: a run restarted in a new process whose
    first calls have bad inputs holds the commands the uninterrupted run holds."""
    ps = full_features(load_params("usflowt"), log_enabled=True, log_decimation=decimation)
    path = write_parameters(ps, tmp_path / "held.yaml")
    n, k = 80, 46  # call 45, the last before the checkpoint, is logged with either decimation
    seq = _with_bad_speed(input_sequence(ps, n, DT, seed=6), (k, k + 1, k + 2))
    watch, names = watch_line(ps)
    lines = step_lines(seq)
    runs = [run_host(host, library, script("load", f"turbine 0 {path} {tmp_path}/R0", watch, *lines, "step -1"),
                     tmp_path, name="reference"),
            run_host(host, library, script("load", f"turbine 0 {path} {tmp_path}/R1", watch, *lines[:k], "step -8",
                                           "step -1"), tmp_path, name="first"),
            run_host(host, library, script("load", f"turbine 0 {path} {tmp_path}/R1", watch, "step -9",
                                           *step_lines(seq, k, n, start_status=1), "step -1"), tmp_path, name="second")]
    for r in runs:
        assert r.returncode == 0, r.stderr
    reference = [c for c in runs[0].calls if c.istatus in (0, 1)]
    second = [c for c in runs[2].calls if c.istatus == 1]
    assert len(reference) == n and len(second) == n - k
    assert [c.fail for c in second[:4]] == [-1, -1, -1, 0]
    assert np.array_equal(np.array([c.values for c in second]), np.array([c.values for c in reference[k:]]))
    assert [c.message.replace("/R1]", "/R0]") for c in second] == [c.message for c in reference[k:]]
    expected, _ = controller_commands(ps, seq, names)
    assert np.array_equal(np.array([c.values for c in second]), expected[k:])
    assert second[0].values[names.index("pitch_command")] == reference[k - 1].values[names.index("pitch_command")]


@pytest.mark.parametrize("decimation", [1, 3])
def test_the_log_continues_across_checkpoint_and_restart(library, host, tmp_path, decimation):
    """A log row per logged call, in call order, whether the run restores a
    checkpoint in place or restarts in a new process (which appends to the
    log): the rows are the uninterrupted run's, line for line."""
    ps = full_features(load_params("usflowt"), log_enabled=True, log_decimation=decimation)
    path = write_parameters(ps, tmp_path / "logged.yaml")
    n, k = 120, 47
    seq = input_sequence(ps, n, DT, seed=9)
    lines = step_lines(seq)

    def log_rows(root):
        return (tmp_path / f"{root}.discon_py.tsv").read_text().splitlines()

    runs = [run_host(host, library, script("load", f"turbine 0 {path} {tmp_path}/L0", *lines, "step -1"),
                     tmp_path, name="reference"),
            run_host(host, library, script(
                "load", f"turbine 0 {path} {tmp_path}/L1", *lines[:k], "step -8", *lines[k:k + 30], "step -9",
                *step_lines(seq, k, n, start_status=1), "step -1"), tmp_path, name="in_place"),
            run_host(host, library, script(
                "load", f"turbine 0 {path} {tmp_path}/L2", *lines[:k], "step -8", *lines[k:k + 20], "step -1"),
                tmp_path, name="first"),
            run_host(host, library, script(
                "load", f"turbine 0 {path} {tmp_path}/L2", "step -9", *step_lines(seq, k, n, start_status=1),
                "step -1"), tmp_path, name="second")]
    for r in runs:
        assert r.returncode == 0, r.stderr
        assert all(c.fail == 0 for c in r.calls), [c.message for c in r.calls if c.fail]
    reference = log_rows("L0")
    header, body = reference[:2], reference[2:]
    assert len(body) == len(range(0, n, decimation))

    def rows_of(calls):  # the reference's rows of these call indices (a row on every call j % decimation == 0)
        return [body[j // decimation] for j in calls if j % decimation == 0]

    assert log_rows("L1") == header + rows_of([*range(k + 30), *range(k, n)])
    assert log_rows("L2") == header + rows_of([*range(k + 20), *range(k, n)])
