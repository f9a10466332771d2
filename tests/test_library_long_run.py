"""Long runs in the C host: one turbine stepped for 24 simulated hours at 80 Hz (6.9 million calls).

The commands do not drift from a fresh start at the same state (a second
turbine restored from the first one's checkpoint steps bit-identically beside
it), the resident memory stays flat after the first simulated minute, and the
log stays within its size cap (DISCON_PY_LOG_MAX_BYTES), rotated to
``<log>.1``.  The 24 hours run from the YAML file (the default path: about 20 s
of wall time here), an hour from its pack; bench/bench_long_run.py runs both
forms for 24 hours and reports the wall time per call (BENCHMARKS.md).
tests/long_run.py has the script.
"""
from __future__ import annotations

import os

import numpy as np
import pytest
from host_runner import run_host
from library_support import full_features, load_params, write_parameters

import long_run
from discon_py.discon import pack

RATE = 80.0
HOURS = {"yaml": 24.0, "pack": 1.0}
COMPARE = 9600            # calls of both turbines after the restore: two simulated minutes
LOG_CAP = 300_000         # bytes: an hour's log (3,600 rows of about 600 bytes) rotates several times
RSS_GROWTH_KB = 256       # after the first simulated minute


@pytest.fixture(scope="module")
def logged(tmp_path_factory, library):
    d = tmp_path_factory.mktemp("long")
    ps = full_features(load_params("usflowt"), log_enabled=True, log_decimation=80)  # a row per second
    path = write_parameters(ps, d / "long.yaml")
    return ps, path, pack.write_pack(path, d / "long.dpk")


@pytest.mark.parametrize("form", ["yaml", "pack"])
def test_a_long_run_at_80_hz_does_not_drift_grow_or_fill_the_disk(library, host, logged, tmp_path, form):
    ps, yaml_path, dpk = logged
    infile = yaml_path if form == "yaml" else dpk
    hours = HOURS[form]
    env = dict(os.environ, DISCON_PY_LOG_MAX_BYTES=str(LOG_CAP))
    run = run_host(host, library, long_run.script(ps, infile, tmp_path / "T", hours, RATE, COMPARE), tmp_path,
                   env=env, timeout=600)
    assert run.returncode == 0, run.stderr[-2000:]
    r = long_run.parse(run)
    assert r.calls == int(hours * 3600 * RATE) and r.failed == 0, (r.calls, r.failed)
    assert all(c.fail == 0 for c in run.calls), [c.message for c in run.calls if c.fail][:2]
    # no drift: the restored turbine's commands are the running one's, bit for bit, and they move
    assert r.a.shape == r.b.shape == (COMPARE, 2)
    np.testing.assert_array_equal(r.a, r.b)
    assert np.isfinite(r.a).all() and np.ptp(r.a[:, 0]) > 1e-3 and np.ptp(r.a[:, 1]) > 1e3
    assert ps["pitch_min"] - 1e-6 <= r.a[:, 0].min() and r.a[:, 0].max() <= ps["pitch_max"] + 1e-6
    # resident memory: one reading per simulated minute, flat after the first
    assert len(r.rss_kb) == int(hours * 60)
    growth = max(r.rss_kb) - r.rss_kb[0]
    assert growth < RSS_GROWTH_KB, f"resident memory grew by {growth} kB after the first minute: {r.rss_kb[::10]}"
    # the log: each file within the cap, both with their header, the rows contiguous across the rotation
    log = tmp_path / "TA.discon_py.tsv"
    old = log.with_name(log.name + ".1")
    assert old.exists() and log.exists()
    assert old.stat().st_size <= LOG_CAP and log.stat().st_size <= LOG_CAP
    header = log.read_text().splitlines()[:2]
    times = []
    for path in (old, log):
        lines = path.read_text().splitlines()
        assert lines[:2] == header and header[0].startswith("time\t")
        times.append(np.array([float(line.split("\t", 1)[0]) for line in lines[2:]]))
    both = np.concatenate(times)
    np.testing.assert_allclose(np.diff(both), 1.0, atol=0.01)  # a row per simulated second, none missing
    assert both[-1] == pytest.approx(hours * 3600 + COMPARE / RATE - 1.0, abs=0.02)


def test_a_bad_log_cap_is_refused_naming_the_variable(library, host, logged, tmp_path):
    ps, yaml_path, dpk = logged
    env = dict(os.environ, DISCON_PY_LOG_MAX_BYTES="lots")
    run = run_host(host, library, f"load\nturbine 0 {dpk} {tmp_path}/X\nstep 0\n", tmp_path, env=env)
    assert [c.fail for c in run.calls] == [-1]
    assert "DISCON_PY_LOG_MAX_BYTES = 'lots': expected the largest size of a log file in bytes" in \
        run.calls[0].message
