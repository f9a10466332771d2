"""Hostile avrSWAP contents and call sequences through the real DISCON library.

Hypothesis draws turbines (parameter file, array size) and call sequences
(any iStatus, NaN / Inf / huge / negative values in the records the
controller reads, lying string sizes and array sizes) and runs them through
the C host in a subprocess.  Whatever the input: the host does not crash,
the library writes no byte past record 49 in avcMSG, no record past record
129 and no record it does not own; every answer is aviFAIL = -1 with a
message, or the commands are finite and within their limits.  And a
turbine that logs answers hostile calls exactly as one that does not (a
logged call's step writes into its log row, not the turbine's own slots).
"""
from __future__ import annotations

import math
import uuid

import numpy as np
import pytest
from conftest import CI_PROFILE
from host_runner import compile_host, run_host
from hypothesis import HealthCheck, Phase, given, settings, strategies as st
from library_support import full_features, input_sequence, load_params, step_lines, write_parameters

from discon_py.discon.build import build_library
from discon_py.harness.library import command_records

HOSTILE = [math.nan, math.inf, -math.inf, 3.0e38, -3.0e38, 1e9, -1e9, 0.0, -0.0, -0.02, 1e-30, 7.0]
INPUT_RECORDS = [2, 3, 4, 15, 20, 21, 23, 27, 53, 83, 1005, 1011]
N_RECORDS = [3300, 3300, 3300, 1010, 2700, 200]
#: examples of the two property tests, and campaigns per example of the first: a few here, several hundred
#: campaigns under the CI profile (tests/conftest.py: CI=true, derandomized, so every CI run is the same)
HOSTILE_EXAMPLES, CAMPAIGNS = (30, 8) if CI_PROFILE else (6, 4)
LOGGED_EXAMPLES = 80 if CI_PROFILE else 20


@pytest.fixture(scope="module")
def setup(tmp_path_factory):
    d = tmp_path_factory.mktemp("hostile")
    base = load_params("usflowt")
    full = full_features(base)
    files = {
        "plain": (base, write_parameters(base, d / "plain.yaml")),
        "full": (full, write_parameters(full, d / "full.yaml")),
        "logged": (full.replace(log_enabled=True, log_decimation=2), None),
    }
    files["logged"] = (files["logged"][0], write_parameters(files["logged"][0], d / "logged.yaml"))
    bad = d / "bad.yaml"
    bad.write_text("turbine: [this is not a mapping\n")
    files["bad"] = (None, bad)
    files["missing"] = (None, d / "missing.yaml")
    return build_library(), compile_host(d), files, d


def value_strategy(record):
    plausible = {2: st.floats(0, 1e4), 3: st.sampled_from([0.02, 0.02, 0.02, 0.01]),
                 4: st.floats(-0.1, 1.6), 20: st.floats(0, 150), 21: st.floats(0, 3)}
    nice = plausible.get(record, st.floats(-10, 10))
    return st.one_of(nice, nice, st.sampled_from(HOSTILE), st.floats(allow_nan=True, allow_infinity=True, width=32))


call_strategy = st.tuples(
    st.sampled_from([0, 1, 1, 1, 1, 1, 1, -1, -8, -9, 7, 2]),
    st.lists(st.sampled_from(INPUT_RECORDS), unique=True, max_size=6).flatmap(
        lambda keys: st.fixed_dictionaries({r: value_strategy(r) for r in keys})),
    st.sampled_from([None] * 12 + ["49", "50", "51", "129"]),
    st.sampled_from([math.nan, 0.0, 1.0, 3.0, -4.0, 2.5, 150.0, 1000.0]),
)

turbine_strategy = st.tuples(
    st.sampled_from(["plain", "full", "full", "logged", "bad", "missing"]),
    st.sampled_from(N_RECORDS),
    st.integers(0, 3),  # root: turbines may share one (a conflict)
    st.lists(call_strategy, min_size=1, max_size=25),
)


def fmt(x: float) -> str:
    return repr(float(x))


# each example is one host process running CAMPAIGNS independent campaigns (turbines of their own, in
# turn): no shrinking, the failing script is printed whole
@settings(max_examples=HOSTILE_EXAMPLES, deadline=None, phases=[Phase.explicit, Phase.reuse, Phase.generate],
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow,
                                 HealthCheck.data_too_large])
@given(campaigns=st.lists(st.lists(turbine_strategy, min_size=1, max_size=6), min_size=CAMPAIGNS,
                          max_size=CAMPAIGNS))
def test_hostile_inputs_never_crash_and_always_answer(setup, campaigns):
    library, host, files, d = setup
    lines = ["load", "check on"]
    expected = []  # per call: (turbine, params or None, record 49 valid?)
    for c, turbines in enumerate(campaigns):
        for j, (kind, n_records, root, calls) in enumerate(turbines):
            k = 6 * c + j
            ps, path = files[kind]
            lines.append(f"turbine {k} {path} {d}/c{c}root{root} {n_records}")
            watch = [r for _, r in command_records(ps.values) if r <= n_records] if ps is not None else [45, 47]
            lines.append("watch " + " ".join(map(str, watch)))
            msg_ok = True
            for istatus, records, size_record, size_value in calls:
                if size_record == "129" and not (size_value == size_value and 0 < size_value <= n_records):
                    size_value = math.nan  # never claim more records than the array has
                if size_record == "49" and size_value == size_value and size_value > 8197:
                    size_value = 8197.0
                if size_record is not None:
                    lines.append(f"set {size_record} {fmt(size_value)}")
                    if size_record == "49":
                        msg_ok = size_value == size_value and size_value >= 2 and float(size_value).is_integer()
                kv = " ".join(f"{r}={fmt(v)}" for r, v in records.items() if r <= n_records)
                lines.append(f"step {istatus} {kv}")
                expected.append((k, ps, watch, msg_ok))
    run = run_host(host, library, "\n".join(lines) + "\n", d, timeout=600)
    assert run.returncode == 0, (run.returncode, run.stderr[-2000:], run.text[-2000:], "\n".join(lines))
    assert run.violations == []
    assert len(run.calls) == len(expected)
    for call, (k, ps, watch, msg_ok) in zip(run.calls, expected):
        assert call.turbine == k
        if call.fail < 0:
            if msg_ok:  # record 49 >= 2: a message, truncated to record 49 - 1 characters
                assert call.message and (call.message.startswith("discon_py") or "discon_py".startswith(call.message)), call
            continue
        if call.istatus not in (0, 1) or ps is None:
            continue
        v = ps.values
        got = dict(zip(watch, call.values))
        assert all(np.isfinite(call.values)), call
        pitch, torque = float(got[45]), float(got[47])
        assert np.float32(v["pitch_min"]) <= pitch <= np.float32(v["pitch_max"]), call
        assert np.float32(v["torque_min"]) <= torque <= np.float32(v["torque_max_ratio"] * v["rated_generator_torque"]) \
            * (1 + 1e-6), call
        for name, rec in command_records(v):
            if name.startswith("cable_delta_length_") and "rate" not in name and rec in got:
                assert np.float32(v["cable_length_min"]) <= got[rec] <= np.float32(v["cable_length_max"]), call


def _size_line(size_record, size_value, n_records) -> str | None:
    """The host's ``set`` of a string or array size, kept within what the host's arrays hold."""
    if size_record is None:
        return None
    if size_record == "129" and not (size_value == size_value and 0 < size_value <= n_records):
        size_value = math.nan
    if size_record == "49" and size_value == size_value and size_value > 8197:
        size_value = 8197.0
    return f"set {size_record} {fmt(size_value)}"


# each example is one short host process (a quarter of a second)
@settings(max_examples=LOGGED_EXAMPLES, deadline=None, phases=[Phase.explicit, Phase.reuse, Phase.generate],
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow,
                                 HealthCheck.data_too_large])
@given(n_records=st.sampled_from(N_RECORDS), decimation=st.integers(1, 3),
       calls=st.lists(call_strategy, min_size=1, max_size=30))
def test_a_logged_turbine_answers_hostile_calls_as_an_unlogged_one(setup, n_records, decimation, calls):
    """A logged call's step writes straight into its log row and the next call
    reads the last commands from there: under the same hostile calls, a turbine
    logging every call, or every second or third, answers each call with the
    unlogged turbine's aviFAIL, message and commands."""
    library, host, files, d = setup
    full = files["full"][0]
    # the two turbines' file names and roots differ only in the letter after d/ (p or l): a message
    # cut short by record 49 is cut alike, and mapping d/l to d/p maps every name in it
    plain_path = write_parameters(full, d / f"p{decimation}.yaml")
    logged_path = write_parameters(full.replace(log_enabled=True, log_decimation=decimation), d / f"l{decimation}.yaml")
    tag = uuid.uuid4().hex[:8]  # roots of this example only: no checkpoint of another example is restored
    roots = [f"{d}/p_{tag}", f"{d}/l_{tag}"]
    watch = "watch " + " ".join(str(r) for _, r in command_records(full.values) if r <= n_records)
    lines = ["load", f"turbine 0 {plain_path} {roots[0]} {n_records}", watch,
             f"turbine 1 {logged_path} {roots[1]} {n_records}", watch]
    # a running turbine first (the records the array holds), then the hostile calls
    good = [" ".join(w for w in line.split() if "=" not in w or int(w.split("=")[0]) <= n_records)
            for line in step_lines(input_sequence(full, 6, 0.02, seed=1))]
    steps = [*good, *(f"step {c[0]} " + " ".join(f"{r}={fmt(v)}" for r, v in c[1].items() if r <= n_records)
                      for c in calls)]
    # record 50 and 51 sizes are left out: a root or file name cut short would make the two turbines one
    sizes = [None] * len(good) + [_size_line(c[2] if c[2] in ("49", "129") else None, c[3], n_records)
                                  for c in calls]
    for size, step in zip(sizes, steps):
        for k in (0, 1):
            lines += [f"use {k}", *([size] if size else []), step]
    run = run_host(host, library, "\n".join(lines) + "\n", d, timeout=600)
    assert run.returncode == 0, (run.returncode, run.stderr[-2000:], "\n".join(lines))
    plain, logged = run.of(0), run.of(1)
    assert len(plain) == len(logged) == len(steps)
    for j, (a, b) in enumerate(zip(plain, logged)):
        assert (b.istatus, b.fail, b.message.replace(f"{d}/l", f"{d}/p")) == (a.istatus, a.fail, a.message), \
            (j, "\n".join(lines))
        assert np.array_equal(np.asarray(b.values), np.asarray(a.values), equal_nan=True), (j, "\n".join(lines))


TIME_EXAMPLES = 25 if CI_PROFILE else 5


@settings(max_examples=TIME_EXAMPLES, deadline=None, phases=[Phase.explicit, Phase.generate],
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(steps=st.lists(st.one_of(st.floats(0.0, 0.05), st.floats(-0.2, -1e-3), st.just(0.0)), min_size=2,
                      max_size=20))
def test_time_going_back_is_refused_exactly_when_it_goes_back(setup, steps):
    """Any sequence of record 2 values (issue 30): a call whose time is earlier than the last accepted
    call's answers aviFAIL -1 naming record 2, every other call is stepped, and a refused call does not
    move the time the next is compared with."""
    library, host, files, d = setup
    full = files["full"][0]
    seq = input_sequence(full, len(steps) + 1, 0.02, seed=3)
    times = [0.0]
    for s in steps:
        times.append(max(0.0, times[-1] + s))
    times = np.float32(times).astype(float)
    seq["time"] = times
    tag = uuid.uuid4().hex[:8]
    run = run_host(host, library, "\n".join(["load", f"turbine 0 {files['full'][1]} {d}/time_{tag}",
                                             *step_lines(seq)]) + "\n", d, timeout=300)
    assert run.returncode == 0, run.stderr[-2000:]
    accepted = times[0]
    for j, call in enumerate(run.calls):
        back = times[j] < accepted
        assert (call.fail == -1) == back, (j, times[: j + 1], call.fail, call.message)
        if back:
            assert "record 2" in call.message and "time went back" in call.message, call.message
        else:
            assert call.fail == 0, (j, call.message)
            accepted = times[j]
