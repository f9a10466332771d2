"""The blocks added for ROSCO's own DISCON.IN files: the wind speed estimators, TSR tracking, peak
shaving, the pitch actuator model and the platform-rate notches (unit level; the agreement with
ROSCO's library is in test_rosco_agreement.py)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from discon_py.harness.controller import Controller
from discon_py.law.blocks import filters, wind_estimator
from discon_py.law.signals import N_INPUTS, I
from discon_py.law.state import S, new_state
from discon_py.params.record import P
from discon_py.rosco import convert

from conftest import require_rosco  # noqa: E402

rosco = require_rosco()
from rosco_reference import rosco_paths  # noqa: E402

EXAMPLES = rosco_paths()[1]
NREL = EXAMPLES / "NREL-5MW" / "DISCON.IN"
DT = 0.0125


@pytest.fixture(scope="module")
def nrel():
    return convert.read(NREL)


def _steady_point(ps, rec, wind, tsr):
    """Rotor speed, pitch and the generator torque that balances the aerodynamic torque at ``wind``."""
    omega = tsr * wind / ps["rotor_radius"]
    pitch = 0.0
    tau = wind_estimator.aerodynamic_torque(rec, omega, pitch, wind)
    return omega, pitch, tau / ps["gearbox_ratio"]


@pytest.mark.parametrize("mode", ["extended_kalman", "immersion_invariance"])
@pytest.mark.parametrize("wind", [6.0, 9.0])
def test_estimators_converge_to_the_wind_of_a_steady_operating_point(nrel, mode, wind):
    ps = nrel.replace(wind_estimator=mode, wind_estimator_gamma=20.0)
    rec = ps.record()
    omega, pitch, torque = _steady_point(ps, rec, wind, 7.5)
    state, inputs = new_state(), np.zeros(N_INPUTS)
    inputs[I.dt], inputs[I.rotor_speed], inputs[I.hub_wind_speed] = DT, omega, wind + 2.0  # a biased anemometer
    wind_estimator.initialise(rec, state, DT, inputs)
    for k in range(int(200 / DT)):
        wind_estimator.step(rec, state, DT, inputs, torque, pitch, k == 0)
    assert state[S.estimator_operating] == 1.0
    assert state[S.wind_estimate] == pytest.approx(wind, rel=1e-2)


def test_estimator_falls_back_on_the_hub_wind_outside_its_range(nrel):
    rec = nrel.record()
    state, inputs = new_state(), np.zeros(N_INPUTS)
    inputs[I.dt], inputs[I.rotor_speed], inputs[I.hub_wind_speed] = DT, 0.0, 8.0   # a parked rotor
    wind_estimator.initialise(rec, state, DT, inputs)
    for k in range(4000):
        wind_estimator.step(rec, state, DT, inputs, 0.0, 0.0, k == 0)
    assert state[S.estimator_operating] == 0.0
    assert state[S.wind_estimate] == pytest.approx(8.0, rel=1e-6)


def test_power_coefficient_is_the_table_at_its_nodes_and_bilinear_between(nrel):
    rec, table = nrel.record(), nrel.rotor_performance()
    i, j = 7, 11
    assert wind_estimator.power_coefficient(rec, table.pitch[i], table.tsr[j]) == pytest.approx(table.cp[j, i])
    mid = wind_estimator.power_coefficient(rec, 0.5 * (table.pitch[i] + table.pitch[i + 1]),
                                           0.5 * (table.tsr[j] + table.tsr[j + 1]))
    assert mid == pytest.approx(table.cp[j:j + 2, i:i + 2].mean())
    assert wind_estimator.power_coefficient(rec, -1.0, 100.0) == table.cp[-1, 0]     # ends held


def _run(ps, seconds, speed_ratio, wind, **extra):
    c = Controller(ps)
    rated = ps["rated_rotor_speed"] * ps["gearbox_ratio"]
    outs = []
    for k in range(int(seconds / DT)):
        signals = dict(time=k * DT, dt=DT, generator_speed=speed_ratio * rated, rotor_speed=speed_ratio * rated
                       / ps["gearbox_ratio"], blade_pitch=0.0, generator_power=ps["rated_power"],
                       hub_wind_speed=wind)
        signals.update(extra)
        outs.append(c.step(**signals))
    return outs, c


def test_tsr_reference_is_lambda_v_over_r_within_limits(nrel):
    ps = nrel.replace(wind_estimator="hub_wind", peak_shaving=False, setpoint_smoother=False)
    for wind in (4.0, 7.0, 20.0):
        _, c = _run(ps, 120.0, 0.8, wind)
        expected = ps["tsr_optimal"] * wind / ps["rotor_radius"] * ps["gearbox_ratio"]
        w_min = ps["min_rotor_speed"] * ps["gearbox_ratio"]
        rated = ps["rated_rotor_speed"] * ps["gearbox_ratio"]
        assert c.state[S.tsr_reference] == pytest.approx(min(max(expected, w_min), rated), rel=1e-6)


def test_peak_shaving_raises_the_minimum_pitch_with_the_wind(nrel):
    ps = nrel.replace(wind_estimator="hub_wind", setpoint_smoother=False)
    for wind in (5.0, 12.0, 18.0):
        outs, c = _run(ps, 200.0, 0.7, wind)     # below rated speed: the pitch rests on its minimum
        table = np.interp(wind, ps["peak_shaving_wind_speeds"], ps["peak_shaving_pitch_min"])
        floor = max(table, ps["pitch_min"])
        assert c.state[S.min_pitch] == pytest.approx(floor, rel=1e-6, abs=1e-12)
        assert outs[-1]["pitch_command"] == pytest.approx(floor, rel=1e-6, abs=1e-12)


def test_pitch_actuator_model_lags_the_command(nrel):
    ps = nrel.replace(wind_estimator="hub_wind", peak_shaving=False, setpoint_smoother=False)
    fast = 1.3   # above rated speed: the pitch loop ramps the command at its rate limit
    plain, _ = _run(ps, 3.0, fast, 12.0)
    lagged, c = _run(ps.replace(pitch_actuator_model="second_order", pitch_actuator_model_frequency=1.0,
                                pitch_actuator_model_damping=0.7), 3.0, fast, 12.0)
    p_plain = np.array([o["pitch_command"] for o in plain])
    p_lag = np.array([o["pitch_command"] for o in lagged])
    assert np.all(p_lag[1:] < p_plain[1:]) and p_lag[-1] > 0.0
    assert c.state[S.pitch_pre_actuator] > p_lag[-1]
    assert np.all(np.abs(np.diff(p_lag)) <= ps["pitch_rate_max"] * DT * (1 + 1e-12))


def test_platform_rate_notch_removes_its_frequency():
    from conftest import PARAMS

    from discon_py.params.parameter_file import load
    w_n = 2.0
    ps = load(PARAMS / "nrel5mw_oc3.yaml").replace(
        pitch_compensation=True, platform_rate_source="platform_motion", platform_rate_hpf_frequency=0.0,
        platform_rate_lpf_frequency=0.0, rate_notch_frequency=[w_n], rate_notch_beta_num=[0.0],
        rate_notch_beta_den=[0.5], overspeed_protection=False)
    rated = ps["rated_rotor_speed"] * ps["gearbox_ratio"]
    c = Controller(ps)
    rates = []
    for k in range(int(60 / DT)):
        out = c.step(time=k * DT, dt=DT, generator_speed=rated, blade_pitch=0.1,
                     platform_pitch_rate=0.01 * math.sin(w_n * k * DT))
        rates.append(out["platform_pitch_rate_filtered"])
    assert np.max(np.abs(rates[-1600:])) < 0.01 * 0.02
    ref = new_state()
    filters.set_notch(ref, 0, w_n, 0.0, 0.5, DT)
    np.testing.assert_array_equal(c.state[S.rate_notches + filters.B0:S.rate_notches + filters.A2 + 1],  # coefficients
                                  ref[filters.B0:filters.A2 + 1])


def test_estimator_inputs_are_checked_when_read(nrel):
    from discon_py.law.faults import Fault
    outs, _ = _run(nrel, 0.05, 0.8, math.nan)
    assert outs[-1]["fault"] == Fault.NONFINITE_INPUT and outs[-1]["fault_input"] == "hub_wind_speed"
    outs, _ = _run(nrel.replace(torque_law="k_omega2_pi_transitions", peak_shaving=False), 0.05, 0.8, math.nan)
    assert outs[-1]["fault"] == Fault.OK


def test_record_carries_the_rotor_table_only_for_the_surface_estimators(nrel):
    assert nrel.record()[P.cp_pitch] == 36
    assert nrel.replace(wind_estimator="hub_wind").record()[P.cp_pitch] == 0
