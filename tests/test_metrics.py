"""Study metrics on synthetic series with known answers (discon_py.sim.metrics)."""
from __future__ import annotations

import math

import numpy as np
import pytest
import rainflow
from hypothesis import given, settings, strategies as st

from discon_py.sim import metrics
from discon_py.sim.metrics import (
    DELChoices,
    absolute_max,
    case_metrics,
    combined_del,
    damage_equivalent_load,
    normalise_tower,
    rainflow_cycles,
    standard_deviation,
    tower_normaliser,
    travel,
    turning_points,
)
from discon_py.sim.timeseries import COLUMNS, N_COLUMNS, C, TimeSeries

RATED = 50.0 * 1.005  # USFLOWT rated generator speed [rad/s]


def _series(duration=800.0, dt=0.05, **columns) -> TimeSeries:
    t = np.arange(0.0, duration + 0.5 * dt, dt)
    data = np.zeros((t.size, len(COLUMNS)))
    names = [c.name for c in COLUMNS]
    data[:, names.index("time")] = t
    data[:, names.index("generator_speed")] = RATED
    for name, f in columns.items():
        data[:, names.index(name)] = f(t) if callable(f) else f
    return TimeSeries(data, COLUMNS, {"status": "ok"})


# ------------------------------------------------------------- primitives
def test_std_and_max_of_a_sine():
    a, n = 3.0, 40
    t = np.arange(0, n * 200) / 200.0  # whole periods, period 1 s, 200 samples each
    x = 5.0 + a * np.sin(2 * np.pi * t + 0.3)
    assert standard_deviation(x) == pytest.approx(a / math.sqrt(2), rel=1e-12)
    y = a * np.cos(2 * np.pi * t)  # the peaks are samples
    assert absolute_max(y) == pytest.approx(a, rel=1e-15)
    assert absolute_max(5.0 + y, reference=5.0) == pytest.approx(a, rel=1e-12)
    assert absolute_max(-y - 1.0) == pytest.approx(a + 1.0, rel=1e-12)


def test_pitch_travel_of_a_triangle_wave():
    amplitude, periods, per = 0.1, 7, 400
    ramp = np.linspace(0.0, 1.0, per // 2, endpoint=False)
    one = np.concatenate((ramp, 1.0 - ramp))  # up then down, peak-to-peak 1
    x = 0.2 + amplitude * np.concatenate([one] * periods + [[0.0]])
    assert travel(x) == pytest.approx(2 * amplitude * periods, rel=1e-12)  # up and down by a per period
    assert travel([1.0]) == 0.0 and travel([2.0, -1.0, 3.0]) == 7.0


def test_del_of_a_constant_amplitude_sine_matches_the_closed_form():
    a, cycles, seconds = 2.5e7, 60, 600.0
    t = np.linspace(0.0, seconds, 60 * 1000 + 1)
    x = 1.0e8 + a * np.cos(2 * np.pi * cycles * t / seconds)  # starts and ends on a peak
    expect = 2 * a * (cycles / seconds) ** (1 / 4)
    assert damage_equivalent_load(x, seconds) == pytest.approx(expect, rel=1e-9)
    # the choices: m and N_eq enter as stated
    for m in (3.0, 4.0, 10.0):
        got = damage_equivalent_load(x, seconds, DELChoices(woehler_exponent=m))
        assert got == pytest.approx(2 * a * (cycles / seconds) ** (1 / m), rel=1e-9)
    got = damage_equivalent_load(x, seconds, DELChoices(equivalent_rate=10.0))
    assert got == pytest.approx(2 * a * (cycles / (10 * seconds)) ** (1 / 4), rel=1e-9)
    # half cycles weighted 0.5: a sine's counted as 2 x cycles half cycles of range 2a
    ranges, counts = rainflow_cycles(x)
    assert np.all(counts == 0.5) and counts.size == 2 * cycles
    np.testing.assert_allclose(ranges, 2 * a, rtol=1e-9)
    assert DELChoices().describe().count("m = 4") == 1 and "half cycles counted as 0.5" in DELChoices().describe()


def test_del_of_two_amplitudes_and_of_a_constant():
    seconds = 100.0
    t = np.linspace(0.0, seconds, 20001)
    x = np.where(t < 50.0, 1.0, 3.0) * np.cos(2 * np.pi * t)  # 50 cycles of range 2, 50 of range 6
    expect = ((50 * 2.0 ** 4 + 50 * 6.0 ** 4) / seconds) ** 0.25
    assert damage_equivalent_load(x, seconds) == pytest.approx(expect, rel=2e-3)
    assert damage_equivalent_load(np.full(100, 7.0), seconds) == 0.0
    assert math.isnan(damage_equivalent_load([1.0, np.nan, 2.0], seconds))
    with pytest.raises(ValueError, match="kept_seconds must be positive"):
        damage_equivalent_load(x, 0.0)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.integers(-5, 5), min_size=0, max_size=120))
def test_turning_points_give_the_same_rainflow_cycles(values):
    """Counting the NumPy-extracted reversals equals rainflow's own counting of the whole series
    (plateaus and repeated values included)."""
    x = np.asarray(values, dtype=float)
    # rainflow on the raw series; with 2 reversals it reports nothing, so pad the end (a plateau)
    padded = np.append(x, x[-1]) if x.size else x
    full = sorted((r, c) for r, _m, c, _i, _j in rainflow.extract_cycles(padded) if r > 0)
    ranges, counts = rainflow_cycles(x)
    mine = sorted((r, c) for r, c in zip(ranges, counts) if r > 0)
    assert mine == full
    tp = turning_points(x)
    if x.size:
        assert tp[0] == x[0] and tp[-1] == x[-1] or x.size < 3


@settings(max_examples=40, deadline=None)
@given(st.lists(st.integers(-8000, 8000), min_size=3, max_size=80),
       st.floats(0.01, 100.0), st.integers(-10_000, 10_000))
def test_del_scales_with_the_load_and_ignores_its_mean(values, scale, offset):
    x = np.asarray(values) / 8.0  # exact binary fractions: the offset below is exact
    d = damage_equivalent_load(x, 10.0)
    assert damage_equivalent_load(scale * x, 10.0) == pytest.approx(scale * d, rel=1e-9, abs=1e-12)
    assert damage_equivalent_load(x + offset, 10.0) == pytest.approx(d, rel=1e-6, abs=1e-6 * (1 + abs(offset)))


def test_combined_del_of_cases():
    assert combined_del([5.0, 5.0, 5.0]) == pytest.approx(5.0)
    assert combined_del([1.0, 3.0]) == pytest.approx(((1 + 81) / 2) ** 0.25)
    assert combined_del([2.0, float("nan")]) == pytest.approx(2.0)
    assert math.isnan(combined_del([]))


# ---------------------------------------------------------------- per case
def test_case_metrics_of_synthetic_series_over_the_kept_window():
    amp, f = 0.05, 0.1  # 5 % speed oscillation at 0.1 Hz: 60 periods in the 600 s kept window
    pitch_amp = math.radians(2.0)
    ts = _series(
        generator_speed=lambda t: RATED * (1 + amp * np.cos(2 * np.pi * f * t)) + np.where(t < 100, 40.0, 0.0),
        tower_base_moment=lambda t: 1.2e8 + 3.0e7 * np.cos(2 * np.pi * f * t) + np.where(t < 100, 1e10, 0.0),
        electrical_power=lambda t: 1.0e7 - 1e5 * np.cos(2 * np.pi * f * t),
        blade_pitch=lambda t: 0.2 + pitch_amp * np.cos(2 * np.pi * f * t),
        generator_torque=2.0e5, cable_moment=lambda t: -4e7 * np.ones_like(t),
        ballast_moment=lambda t: -1e6 * (t - 200.0), platform_pitch=0.01, wind=16.0,
        ballast_mass=lambda t: 500.0 * np.sin(2 * np.pi * f * t) + np.where(t < 100, 1e6, 0.0),
        cable_tension_min=lambda t: 2.0e6 + 1.0e6 * np.cos(2 * np.pi * f * t) + np.where(t < 100, -2e6, 0.0),
        cable_tension_max=lambda t: 4.0e6 + 2.0e6 * np.sin(2 * np.pi * f * t) + np.where(t < 100, 1e8, 0.0))
    m = case_metrics(ts, RATED, discard=200.0)
    assert set(m) == set(metrics.METRIC_NAMES)
    assert m["kept_seconds"] == pytest.approx(600.0)
    # the transient before 200 s (speed +40 rad/s, moment 1e10) is discarded
    assert m["speed_std"] == pytest.approx(amp / math.sqrt(2), rel=1e-3)
    assert m["speed_max"] == pytest.approx(amp, rel=1e-9)
    assert m["overspeed"] == pytest.approx(amp, rel=1e-9)
    assert m["speed_mean"] == pytest.approx(1.0, abs=1e-4)
    assert m["tower_mean_moment"] == pytest.approx(1.2e8, rel=1e-4)
    assert m["tower_std_moment"] == pytest.approx(3.0e7 / math.sqrt(2), rel=1e-3)
    assert m["tower_max_moment"] == pytest.approx(1.5e8, rel=1e-9)
    assert m["tower_del"] == pytest.approx(2 * 3.0e7 * (60 / 600.0) ** 0.25, rel=1e-6)
    assert m["power_mean"] == pytest.approx(1.0e7, rel=1e-5)
    assert m["pitch_travel"] == pytest.approx(4 * pitch_amp * 60, rel=1e-6)
    assert m["torque_travel"] == 0.0
    assert m["cable_effort"] == pytest.approx(4e7) and m["cable_max"] == pytest.approx(4e7)
    assert m["cable_travel"] == 0.0
    assert m["ballast_travel"] == pytest.approx(1e6 * 600.0, rel=1e-9)
    assert m["ballast_max"] == pytest.approx(6e8, rel=1e-9)
    assert m["ballast_mass_moved"] == pytest.approx(4 * 500.0 * 60, rel=1e-6)  # 60 periods of +-500 kg
    assert m["cable_tension_min"] == pytest.approx(1.0e6, rel=1e-9)  # over the kept window only
    assert m["cable_tension_max"] == pytest.approx(6.0e6, rel=1e-9)
    assert m["platform_pitch_mean"] == pytest.approx(0.01) and m["platform_pitch_std"] == pytest.approx(0.0, abs=1e-15)
    assert m["wind_mean"] == pytest.approx(16.0) and m["fault_steps"] == 0.0
    assert math.isnan(m["tower_std"]) and math.isnan(m["tower_max"])  # until normalised by the study


def test_diverged_case_gives_nan_metrics():
    ts = _series(generator_speed=lambda t: np.where(t > 500, np.nan, RATED))
    ts.meta["status"] = "diverged: non-finite plant state at t = 500 s"
    m = case_metrics(ts, RATED)
    assert math.isnan(m["speed_std"]) and math.isnan(m["tower_del"]) and math.isnan(m["power_mean"])
    with pytest.raises(ValueError, match="too short"):
        case_metrics(_series(duration=100.0), RATED, discard=200.0)
    with pytest.raises(ValueError, match="rated generator speed must be positive"):
        case_metrics(_series(), 0.0)


def test_tower_normalisation_by_the_baseline_mean_at_12():
    rows = [
        {"controller": "baseline", "wind_speed": 12.0, "tower_mean_moment": 1.0e8, "tower_std_moment": 2e7,
         "tower_max_moment": 3e8},
        {"controller": "baseline", "wind_speed": 12.0, "tower_mean_moment": 3.0e8, "tower_std_moment": 1e7,
         "tower_max_moment": 5e8},
        {"controller": "baseline", "wind_speed": 13.0, "tower_mean_moment": 9.0e9, "tower_std_moment": 4e7,
         "tower_max_moment": 1e9},
        {"controller": "cable", "wind_speed": 12.0, "tower_mean_moment": 7.0e9, "tower_std_moment": 6e6,
         "tower_max_moment": 2e8},
    ]
    n = tower_normaliser(rows)
    assert n == pytest.approx(2.0e8)
    normalise_tower(rows, n)
    assert [r["tower_std"] for r in rows] == pytest.approx([0.1, 0.05, 0.2, 0.03])
    assert [r["tower_max"] for r in rows] == pytest.approx([1.5, 2.5, 5.0, 1.0])
    with pytest.raises(ValueError, match="no healthy 'baseline' case at 12 m/s"):
        tower_normaliser(rows[2:])


def test_window_is_a_view_of_increasing_rows_and_a_copy_of_a_diverged_run():
    data = np.zeros((101, N_COLUMNS))
    data[:, C.time] = np.arange(101) * 0.5
    data[:, C.generator_speed] = np.arange(101.0)
    ts = TimeSeries(data, COLUMNS, {})
    kept = ts.window(10.0, 20.0)
    assert kept["time"][0] == 10.0 and kept["time"][-1] == 20.0 and len(kept) == 21
    assert np.shares_memory(kept.data, ts.data)
    assert len(ts.window(10.2)) == 80 and ts.window(10.2)["time"][0] == 10.5
    assert len(ts.window(60.0)) == 0
    diverged = data.copy()
    diverged[60:] = np.nan  # the rows after a divergence
    bad = TimeSeries(diverged, COLUMNS, {"status": "diverged"})
    kept = bad.window(10.0)
    assert len(kept) == 40 and kept["time"][-1] == 29.5 and not np.shares_memory(kept.data, bad.data)
