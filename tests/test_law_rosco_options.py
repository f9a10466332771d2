"""The law options that reproduce ROSCO (off by default): first-call hold, k omega^2 torque with
region 1.5 / 2.5 PI transitions, no torque control, the setpoint smoother, the second-order
schedule input filter and the backward-Euler platform-rate integrator."""
from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import PARAMS
from hypothesis import HealthCheck, given, settings, strategies as st

from discon_py.harness.controller import Controller
from discon_py.law import step as law
from discon_py.law.blocks import filters, setpoint_smoother
from discon_py.law.blocks.torque_transitions import ENTRY_MARGIN
from discon_py.law.faults import Fault
from discon_py.law.signals import N_INPUTS, N_OUTPUTS, I, O
from discon_py.law.state import S, new_state
from discon_py.params.parameter_file import load
from discon_py.params.record import P

DT = 0.0125


@pytest.fixture(scope="module")
def nrel():
    """The shipped NREL 5 MW file with a fixed two-point schedule (the shipped schedule is re-tuned)."""
    return load(PARAMS / "nrel5mw_oc3.yaml").replace(
        schedule_pitch=[0.0, 0.3], kp=[-0.02, -0.005], ki=[-0.008, -0.002], kc_pitch=[0.0, 0.0],
        kc_torque=[0.0, 0.0], overspeed_protection=False)


@pytest.fixture(scope="module")
def transitions(nrel):
    return nrel.replace(torque_law="k_omega2_pi_transitions", torque_transition_kp=-697.771,
                        torque_transition_ki=-104.507, region3_mode="constant_torque", region3_hysteresis=0.0,
                        first_call="hold")


def rated(ps):
    return ps["rated_rotor_speed"] * ps["gearbox_ratio"]


def run(ps, speeds, pitch0=0.0, power=None, **extra):
    c = Controller(ps)
    outs = []
    for k, w in enumerate(speeds):
        signals = dict(time=k * DT, dt=DT, generator_speed=w, rotor_speed=w / ps["gearbox_ratio"],
                       blade_pitch=pitch0, generator_power=ps["rated_power"] if power is None else power)
        signals.update(extra)
        outs.append(c.step(**signals))
    return outs, c


def test_defaults_keep_discon_py_behaviour(usflowt):
    v = usflowt.values
    assert (v["torque_law"], v["first_call"], v["setpoint_smoother"], v["schedule_filter_order"],
            v["platform_rate_integration"]) == ("k_omega2", "step", False, 1, "trapezoidal")


def test_first_call_hold_returns_measured_pitch_and_does_not_integrate(nrel):
    w = 1.2 * rated(nrel)                       # a large speed error that a PI step would act on
    held, c = run(nrel.replace(first_call="hold"), [w], pitch0=0.1)
    assert held[0]["pitch_command"] == 0.1 and c.state[S.pi_integral] == 0.1
    stepped, c2 = run(nrel, [w], pitch0=0.1)
    assert stepped[0]["pitch_command"] > 0.1 and c2.state[S.pi_integral] != 0.1
    # the second held-mode call is an ordinary step from the held pitch
    two, _ = run(nrel.replace(first_call="hold"), [w, w], pitch0=0.1)
    assert 0.1 < two[1]["pitch_command"] <= 0.1 + nrel["pitch_rate_max"] * DT + 1e-15


def test_transitions_visit_every_region_with_rosco_limits(transitions):
    ps = transitions
    k, wr = ps["k_omega2"], rated(ps)
    w_min = ps["min_rotor_speed"] * ps["gearbox_ratio"]
    speeds = np.concatenate([np.full(800, 0.5 * w_min), np.full(800, 0.8 * wr), np.full(400, 1.02 * wr),
                             np.full(1600, 1.1 * wr), np.full(1600, 0.8 * wr)])
    outs, _ = run(ps, speeds)
    region = np.array([o["region"] for o in outs])
    torque = np.array([o["torque_command"] for o in outs])
    pitch = np.array([o["pitch_command"] for o in outs])
    assert {1.5, 2.0, 2.5, 3.0} <= set(region)
    # region 1.5: the PI pulls torque below k omega_min^2 (speed is below the minimum)
    assert torque[799] < k * w_min ** 2 and region[799] == 1.5
    # region 2: k omega_f^2 on the filtered speed, which has settled at 0.8 rated
    assert region[1599] == 2.0 and torque[1599] == pytest.approx(k * (0.8 * wr) ** 2, rel=1e-6)
    # region 2.5 while the pitch is below the region-3 threshold, torque between the PI limits
    r25 = region == 2.5
    assert np.all(torque[r25] >= ENTRY_MARGIN * k * wr ** 2 - ps["torque_rate_max"] * DT)
    assert np.all(torque[r25] <= ps["rated_generator_torque"] * ps["transition_torque_max_ratio"])
    # region 3 exactly when the previous pitch command reached the threshold
    threshold = ps["pitch_min"] + ps["region3_pitch_margin"]
    assert np.array_equal(region[1:] == 3.0, pitch[:-1] >= threshold)
    assert np.all(torque[region == 3.0] <= ps["rated_generator_torque"])


def test_held_state_repeats_the_previous_torque(transitions):
    """Just above rated speed, before the transition PI has risen 1 %, ROSCO holds the torque."""
    ps = transitions
    speeds = np.concatenate([np.full(400, 0.95 * rated(ps)), np.full(40, 1.002 * rated(ps))])
    outs, _ = run(ps.replace(speed_filter_frequency=50.0), speeds)
    held = [k for k, o in enumerate(outs) if o["region"] == 0.0]
    assert held, "no held state"
    for k in held:
        assert outs[k]["torque_command"] == outs[k - 1]["torque_command"]


finite_speed = st.floats(0.0, 1.6)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(ratios=st.lists(finite_speed, min_size=2, max_size=200), constant_power=st.booleans())
def test_transition_torque_stays_within_rosco_limits(transitions, ratios, constant_power):
    ps = transitions.replace(region3_mode="constant_power" if constant_power else "constant_torque")
    speeds = np.repeat(np.array(ratios) * rated(ps), 10)
    outs, _ = run(ps, speeds)
    torque = np.array([o["torque_command"] for o in outs])
    region = {o["region"] for o in outs}
    assert region <= {0.0, 1.5, 2.0, 2.5, 3.0}
    assert np.all(torque >= ps["torque_min"])
    upper = ps["torque_max_ratio"] * ps["rated_generator_torque"] if constant_power else ps["rated_generator_torque"]
    assert np.all(torque <= upper * (1 + 1e-12))
    assert np.all(np.abs(np.diff(torque)) <= ps["torque_rate_max"] * DT * (1 + 1e-9))


def test_no_torque_control_gives_minimum_torque(nrel):
    ps = nrel.replace(torque_law="none", torque_min=100.0, first_call="hold")
    outs, _ = run(ps, np.linspace(0.5, 1.2, 300) * rated(ps))
    assert all(o["torque_command"] == 100.0 for o in outs)


def test_setpoint_smoother_shift_and_references(nrel):
    ps = nrel.replace(setpoint_smoother=True, setpoint_smoother_torque_gain=1.0, setpoint_smoother_pitch_gain=0.05,
                      setpoint_smoother_frequency=0.6283)
    rec = ps.record()
    state = new_state()
    setpoint_smoother.initialise(rec, state, DT, 0.8 * ps["rated_power"])
    beta, power = 0.2, 0.8 * ps["rated_power"]
    for k in range(4000):                                # 50 s, many time constants
        setpoint_smoother.update(rec, state, beta, rec[P.pitch_min], power, k == 0, 0.0, 1.0)
    expected = rated(ps) * (beta / 0.524 * 1.0 - 0.2 * 0.05)
    assert state[S.smoother_shift] == pytest.approx(expected, rel=1e-9)
    reference = rec[P.torque_reference_speed_value]
    assert setpoint_smoother.torque_reference(state, reference) == pytest.approx(rated(ps) - expected)
    assert setpoint_smoother.pitch_reference(state, rec[P.rated_generator_speed]) == rated(ps)
    state[S.smoother_shift] = -3.0
    assert setpoint_smoother.pitch_reference(state, rec[P.rated_generator_speed]) == rated(ps) + 3.0
    assert setpoint_smoother.torque_reference(state, rec[P.torque_reference_speed_value]) == rated(ps)


def test_setpoint_smoother_first_call_power(nrel):
    ps = nrel.replace(setpoint_smoother=True, setpoint_smoother_pitch_gain=0.05)
    for mode, shift in (("measured", 0.0), ("rosco", -0.05 * rated(ps))):
        rec = ps.replace(setpoint_smoother_first_call_power=mode).record()
        state = new_state()
        setpoint_smoother.initialise(rec, state, DT, ps["rated_power"])
        setpoint_smoother.update(rec, state, 0.0, rec[P.pitch_min], ps["rated_power"], True, 1234.0, 1.0)
        assert state[S.smoother_shift] == pytest.approx(shift, abs=1e-12)
        assert state[S.smoother_last_power] == (1234.0 if mode == "rosco" else ps["rated_power"])


def test_smoother_raises_the_pitch_reference_below_rated_power(nrel):
    """Below rated power the smoother raises the pitch PI's reference, so the pitch stays lower."""
    ps = nrel.replace(setpoint_smoother=True, setpoint_smoother_pitch_gain=0.05, setpoint_smoother_torque_gain=0.0)
    speeds = np.full(400, 1.02 * rated(ps))
    plain, _ = run(ps.replace(setpoint_smoother=False), speeds, power=0.5 * ps["rated_power"])
    smoothed, c = run(ps, speeds, power=0.5 * ps["rated_power"])
    assert smoothed[-1]["pitch_command"] < plain[-1]["pitch_command"]
    assert c.state[S.smoother_shift] == pytest.approx(-0.025 * rated(ps), rel=1e-3)


def test_generator_power_is_checked_only_when_the_smoother_reads_it(nrel):
    speeds = [rated(nrel)] * 3
    outs, _ = run(nrel.replace(setpoint_smoother=True), speeds, power=math.nan)
    assert outs[-1]["fault"] == Fault.NONFINITE_INPUT and outs[-1]["fault_input"] == "generator_power"
    outs, _ = run(nrel, speeds, power=math.nan)
    assert outs[-1]["fault"] == Fault.OK


def test_second_order_schedule_filter(nrel):
    ps = nrel.replace(schedule_filter_frequency=0.4, schedule_filter_order=2, schedule_filter_damping=0.7)
    _, c = run(ps, [rated(ps)])
    ref = new_state()
    filters.set_lowpass2(ref, 0, 0.4, 0.7, DT)
    np.testing.assert_array_equal(c.state[S.schedule_lpf + filters.B0:S.schedule_lpf + filters.A2 + 1],  # coefficients
                                  ref[filters.B0:filters.A2 + 1])
    _, c1 = run(nrel.replace(schedule_filter_frequency=0.4), [rated(ps)])
    assert c1.state[S.schedule_lpf + filters.A2] == 0.0


@pytest.mark.parametrize("integration", ["backward_euler", "trapezoidal"])
def test_platform_rate_integration(nrel, integration):
    """Constant nacelle acceleration, filters off: backward Euler skips the first sample."""
    ps = nrel.replace(pitch_compensation=True, platform_rate_source="nacelle_acceleration",
                      platform_rate_integration=integration, platform_rate_hpf_frequency=0.0,
                      platform_rate_lpf_frequency=0.0)
    a = 0.01
    outs, _ = run(ps, [rated(ps)] * 5, nacelle_pitch_acceleration=a)
    rate = [o["platform_pitch_rate_filtered"] for o in outs]
    expected = [a * DT * k for k in range(5)] if integration == "backward_euler" else [a * DT * (k + 1)
                                                                                       for k in range(5)]
    np.testing.assert_allclose(rate, expected, rtol=1e-12, atol=1e-15)


def test_rosco_options_together_are_deterministic_and_rate_limited(transitions):
    ps = transitions.replace(setpoint_smoother=True, schedule_filter_order=2, schedule_filter_frequency=0.4,
                             pitch_compensation=True, platform_rate_source="nacelle_acceleration",
                             platform_rate_integration="backward_euler", platform_rate_lpf_frequency=0.2,
                             platform_rate_hpf_frequency=0.01, kc_pitch=[-9.0, -9.0])
    rec = ps.record()
    rng = np.random.default_rng(0)
    seq = np.zeros((3000, N_INPUTS))
    seq[:, I.time] = np.arange(3000) * DT
    seq[:, I.dt] = DT
    seq[:, I.generator_speed] = rated(ps) * (1 + 0.1 * np.sin(np.arange(3000) * DT * 0.3)
                                             + 0.01 * rng.standard_normal(3000))
    seq[:, I.generator_power] = ps["rated_power"] * 0.9
    seq[:, I.nacelle_pitch_acceleration] = 0.002 * np.sin(np.arange(3000) * DT * 0.22)

    def once():
        state, out, res = new_state(), np.zeros(N_OUTPUTS), []
        for row in seq:
            assert law.step(rec, state, row, out) == 0
            res.append(out.copy())
        return np.array(res)

    a, b = once(), once()
    assert np.array_equal(a, b)
    assert np.all(np.abs(np.diff(a[:, O.pitch_command])) <= ps["pitch_rate_max"] * DT * (1 + 1e-9))
