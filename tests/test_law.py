"""The whole per-step law: limits hold for any finite input, bad inputs give
the documented fallback and fault, results are deterministic."""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st
from library_support import full_features

from discon_py.harness.controller import Controller
from discon_py.law import step as law
from discon_py.law.faults import Fault
from discon_py.law.signals import INPUTS, N_INPUTS, N_OUTPUTS, I, O
from discon_py.law.state import S, new_state
from discon_py.params.declarations import ACTUATOR_CAPACITY
from discon_py.params.record import P

DT = 0.02


@pytest.fixture(scope="module")
def full(usflowt):
    """USFLOWT with every feature on and strong gains, so limits are exercised."""
    return full_features(usflowt)


def run(record, seq):
    state, out = new_state(), np.zeros(N_OUTPUTS)
    outs, faults = [], []
    for row in seq:
        faults.append(law.step(record, state, row, out))
        outs.append(out.copy())
    return np.array(outs), np.array(faults), state


def sequence(n, rated, seed=0, dt=DT):
    rng = np.random.default_rng(seed)
    seq = np.zeros((n, N_INPUTS))
    t = np.arange(n) * dt
    seq[:, I.time] = t
    seq[:, I.dt] = dt
    seq[:, I.generator_speed] = rated * (1 + 0.1 * np.sin(0.2 * t) + 0.02 * rng.standard_normal(n))
    seq[:, I.blade_pitch] = 0.1 + 0.05 * np.sin(0.2 * t)
    seq[:, I.platform_pitch] = 0.05 * np.sin(0.23 * t)
    seq[:, I.platform_pitch_rate] = 0.0115 * np.cos(0.23 * t)
    return seq


def assert_within_limits(rec, outs, dt):
    assert np.all(np.isfinite(outs))
    pitch, torque = outs[:, O.pitch_command], outs[:, O.torque_command]
    assert np.all(pitch >= rec[P.pitch_min]) and np.all(pitch <= rec[P.pitch_max])
    assert np.all(np.abs(np.diff(pitch)) <= rec[P.pitch_rate_max] * dt * (1 + 1e-9))
    assert np.all(torque >= rec[P.torque_min]) and np.all(torque <= rec[P.torque_max] * (1 + 1e-12))
    assert np.all(np.abs(np.diff(torque)) <= rec[P.torque_rate_max] * dt * (1 + 1e-9))
    assert np.all(np.abs(outs[:, O.ballast_moment]) <= rec[P.ballast_moment_max])
    lengths = outs[:, O.cable_delta_length_1:O.cable_delta_length_1 + ACTUATOR_CAPACITY]
    rates = outs[:, O.cable_delta_length_rate_1:O.cable_delta_length_rate_1 + ACTUATOR_CAPACITY]
    assert np.all(lengths >= rec[P.cable_length_min]) and np.all(lengths <= rec[P.cable_length_max])
    assert np.all(np.abs(rates) <= rec[P.cable_length_rate_max] * (1 + 1e-9))
    np.testing.assert_allclose(rates[1:], np.diff(lengths, axis=0) / dt, rtol=1e-9, atol=1e-12)


def test_nominal_run_within_limits_and_deterministic(full):
    rec = full.record()
    seq = sequence(5000, rec[P.rated_generator_speed])
    a, fa, sa = run(rec, seq)
    b, fb, sb = run(rec, seq)
    assert np.array_equal(a, b) and np.array_equal(sa, sb)        # bit-identical
    assert set(fa) == {0}
    assert_within_limits(rec, a, DT)
    assert np.any(a[:, O.pitch_compensation] != 0) and np.any(a[:, O.torque_compensation] != 0)
    assert np.any(a[:, O.cable_moment] != 0) and np.any(a[:, O.ballast_moment] != 0)


finite_row = st.fixed_dictionaries({
    "generator_speed": st.floats(-200.0, 250.0),
    "blade_pitch": st.floats(-3.0, 3.0),
    "platform_pitch": st.floats(-0.9, 0.9),
    "platform_pitch_rate": st.floats(-1.9, 1.9),
})


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(rows=st.lists(finite_row, min_size=1, max_size=80), dt=st.sampled_from([0.005, 0.01, 0.0125, 0.05]))
def test_any_finite_inputs_give_limited_commands(full, rows, dt):
    rec = full.record()
    seq = np.zeros((len(rows), N_INPUTS))
    for k, r in enumerate(rows):
        seq[k, I.time] = k * dt
        seq[k, I.dt] = dt
        for name, v in r.items():
            seq[k, I[name]] = v
    outs, faults, _ = run(rec, seq)
    assert set(faults) <= {0, int(Fault.OVERSPEED)}
    assert_within_limits(rec, outs, dt)


BAD_VALUES = [(math.nan, Fault.NONFINITE_INPUT), (math.inf, Fault.NONFINITE_INPUT),
              (-math.inf, Fault.NONFINITE_INPUT), (1e30, Fault.IMPLAUSIBLE_INPUT)]


@pytest.mark.parametrize("signal", ["generator_speed", "blade_pitch", "platform_pitch", "platform_pitch_rate",
                                    "dt", "time"])
@pytest.mark.parametrize("bad,fault", BAD_VALUES)
def test_bad_input_holds_last_commands_and_names_the_signal(full, signal, bad, fault):
    rec = full.record()
    seq = sequence(300, rec[P.rated_generator_speed])
    outs, _, state = run(rec, seq)
    out = np.zeros(N_OUTPUTS)
    row = seq[-1].copy()
    row[I.time] += DT
    row[I[signal]] = bad
    before = state.copy()
    f = law.step(rec, state, row, out)
    assert f == fault
    assert out[O.fault] == fault and out[O.fault_input] == I[signal]
    assert np.all(np.isfinite(out))
    assert out[O.pitch_command] == outs[-1, O.pitch_command]
    assert out[O.torque_command] == outs[-1, O.torque_command]
    np.testing.assert_array_equal(out[O.cable_delta_length_rate_1:O.cable_delta_length_rate_1 + ACTUATOR_CAPACITY], 0.0)
    changed = np.nonzero(before != state)[0]
    assert set(changed) <= {S.fault_detail}          # no filter or integrator was touched
    # recovery: the next healthy sample continues from the held state
    row[I[signal]] = seq[-1][I[signal]]
    row[I.time] += DT
    assert law.step(rec, state, row, out) == 0


def test_bad_first_call_gives_safe_outputs(full):
    rec = full.record()
    out = np.zeros(N_OUTPUTS)
    state = new_state()
    row = np.zeros(N_INPUTS)
    row[I.dt] = DT
    row[I.generator_speed] = math.nan
    row[I.blade_pitch] = 0.2
    assert law.step(rec, state, row, out) == Fault.NONFINITE_INPUT
    assert out[O.pitch_command] == 0.2 and out[O.torque_command] == 0.0 and state[S.initialised] == 0
    row[I.blade_pitch] = math.nan
    assert law.step(rec, state, row, out) == Fault.NONFINITE_INPUT
    assert out[O.pitch_command] == rec[P.pitch_max]                    # nothing known: feather


def test_time_step_errors(full):
    c = Controller(full)
    assert c.step(dt=0.0, generator_speed=50.0)["fault"] == Fault.BAD_TIME_STEP
    assert c.step(dt=-0.01, generator_speed=50.0)["fault"] == Fault.BAD_TIME_STEP
    assert c.step(dt=0.01, generator_speed=50.0)["fault"] == Fault.OK
    out = c.step(dt=0.02)
    assert out["fault"] == Fault.TIME_STEP_CHANGED and out["fault_input"] == "dt"
    assert c.step(dt=0.01)["fault"] == Fault.OK


def test_time_going_back_is_refused_and_the_commands_held(full):
    """Record 2 decreasing mid-run (issue 30, docs/explanation/reliability.md): fault TIME_WENT_BACK naming the time,
    the last commands held; the same time again and later times are stepped."""
    c = Controller(full)
    for t in (0.0, 0.01, 0.02):
        assert c.step(time=t, dt=0.01, generator_speed=50.0)["fault"] == Fault.OK
    held = c.step(time=0.02, dt=0.01, generator_speed=50.0)  # the same time again: stepped
    assert held["fault"] == Fault.OK
    back = c.step(time=0.005, dt=0.01, generator_speed=80.0)
    assert back["fault"] == Fault.TIME_WENT_BACK and back["fault_input"] == "time"
    assert back["pitch_command"] == held["pitch_command"] and back["torque_command"] == held["torque_command"]
    assert c.step(time=0.03, dt=0.01, generator_speed=50.0)["fault"] == Fault.OK


def test_overspeed_latches_a_feathering_shutdown(full):
    rec = full.record()
    c = Controller(full)
    rated = rec[P.rated_generator_speed]
    c.step(dt=DT, generator_speed=rated, blade_pitch=0.1)
    pitches = []
    for k in range(400):
        out = c.step(time=k * DT, generator_speed=1.8 * rated if k < 150 else 0.9 * rated)
        pitches.append(out["pitch_command"])
    assert out["fault"] == Fault.OVERSPEED            # latched, even after the speed fell
    steps = np.diff(pitches[150:])
    assert np.all(steps >= 0)                          # heading for feather ...
    assert max(steps) == pytest.approx(rec[P.pitch_rate_max] * DT)   # ... at the rate limit
    assert out["torque_command"] == pytest.approx(rec[P.rated_generator_torque])


def test_overspeed_protection_can_be_switched_off(full):
    c = Controller(full.replace(overspeed_protection=False))
    rated = c.record[P.rated_generator_speed]
    for k in range(200):
        out = c.step(time=k * DT, dt=DT, generator_speed=1.6 * rated, blade_pitch=0.1)
    assert out["fault"] == Fault.OK


def test_region3_holds_rated_torque_and_pitch_regulates(usflowt):
    """Above rated: torque at rated, the PI raises pitch when the speed is high."""
    c = Controller(usflowt.replace(schedule_pitch=[0.0, 0.3], kp=[-0.02, -0.01], ki=[-0.002, -0.001],
                                   kc_pitch=[0.0], kc_torque=[0.0]))
    rated = c.record[P.rated_generator_speed]
    out = c.step(dt=DT, generator_speed=rated, blade_pitch=0.2)
    assert out["region"] == 3 and out["torque_command"] == pytest.approx(usflowt["rated_generator_torque"])
    p0 = out["pitch_command"]
    for k in range(100):
        out = c.step(time=k * DT, generator_speed=1.05 * rated)
    assert out["pitch_command"] > p0 + 0.01
    assert out["kp"] == pytest.approx(np.interp(out["pitch_command"], [0.0, 0.3], [-0.02, -0.01]), rel=0.05)


def test_platform_rate_sources_agree_on_a_rigid_motion(usflowt):
    """phi = A sin(w t): the three sources give the same filtered rate once the
    high-pass transient has died away."""
    base = usflowt.replace(pitch_compensation=True, kc_pitch=[1.0], platform_rate_hpf_frequency=0.005,
                           platform_rate_lpf_frequency=0.0)
    A, w, h = 0.02, 0.25, usflowt["thrust_lever"]
    rates = {}
    for source in ("platform_motion", "nacelle_acceleration", "tower_top_acceleration"):
        c = Controller(base.replace(platform_rate_source=source))
        r = []
        for k in range(int(2000 / DT)):
            t = k * DT
            out = c.step(time=t, dt=DT, generator_speed=50.25, blade_pitch=0.1,
                         platform_pitch_rate=A * w * math.cos(w * t),
                         nacelle_pitch_acceleration=-A * w * w * math.sin(w * t),
                         tower_top_acceleration=-h * A * w * w * math.sin(w * t))
            r.append(out["platform_pitch_rate_filtered"])
        rates[source] = np.array(r[-int(100 / DT):])
    ref = rates["platform_motion"]
    for source in ("nacelle_acceleration", "tower_top_acceleration"):
        # integrated sources start from zero velocity: a DC offset A w decays with the high-pass
        assert np.max(np.abs(rates[source] - ref)) < 0.01 * A * w * 5


def test_controller_api_names(usflowt):
    c = Controller(usflowt)
    out = c.step(dt=DT, generator_speed=40.0, blade_pitch=0.0)
    assert {s.name for s in INPUTS} >= {"generator_speed", "platform_pitch_rate"}
    assert out["fault"] is Fault.OK and out["fault_input"] is None
    assert out["region"] == 2 and out["torque_command"] == pytest.approx(usflowt["k_omega2"] * 1600, rel=1e-6)
    with pytest.raises(TypeError, match="unknown input signal 'gen_speed'"):
        c.step(gen_speed=1.0)
    c.reset()
    assert c.state[S.initialised] == 0


# ------------------------------------------------------------ rotor stall (issue 14)
def _stall_run(ps, speeds, pitch=0.2):
    from discon_py.harness.controller import Controller
    c = Controller(ps)
    outs = []
    for k, w in enumerate(speeds):
        outs.append(c.step(time=k * 0.01, dt=0.01, generator_speed=float(w), blade_pitch=pitch,
                           platform_pitch=0.0, platform_pitch_rate=0.0))
    return outs


def test_stalled_or_reversing_rotor_raises_a_fault_and_releases_the_torque(usflowt):
    """A rotor that stops or turns backwards (issue 14) latches ROTOR_STALLED and the torque goes to its
    minimum instead of braking it (or, in OpenFAST, driving it backwards) at up to 1.2 x rated."""
    from discon_py.law.faults import Fault
    ps = usflowt.replace(region3_mode="constant_power", overspeed_protection=False)
    rated = ps.values["rated_rotor_speed"] * ps.values["gearbox_ratio"]
    speeds = np.concatenate([np.full(500, rated), np.linspace(rated, -0.05 * rated, 3000),
                             np.full(3000, -0.05 * rated)])
    outs = _stall_run(ps, speeds)
    assert all(o["fault"] == Fault.OK for o in outs[:500])
    assert outs[-1]["fault"] == Fault.ROTOR_STALLED
    assert outs[-1]["torque_command"] == pytest.approx(ps.values["torque_min"])
    first = next(k for k, o in enumerate(outs) if o["fault"] == Fault.ROTOR_STALLED)
    assert speeds[first] < ps.values["stall_speed_ratio"] * rated + 0.02 * rated  # the filter lags a little
    # the torque never rises as the rotor slows below rated (no constant-power brake)
    torques = np.array([o["torque_command"] for o in outs])
    at_rated = ps.values["rated_power"] / ps.values["generator_efficiency"] / rated
    assert torques[500:].max() <= max(ps.values["rated_generator_torque"], at_rated) * 1.0001


def test_a_parked_start_is_not_a_stall(usflowt):
    """Starting at standstill is not a stall: the rotor must have run first."""
    from discon_py.law.faults import Fault
    outs = _stall_run(usflowt, np.zeros(300))
    assert all(o["fault"] == Fault.OK for o in outs)


def test_stall_detection_can_be_switched_off(usflowt):
    from discon_py.law.faults import Fault
    ps = usflowt.replace(stall_speed_ratio=0.0, overspeed_protection=False)
    rated = ps.values["rated_rotor_speed"] * ps.values["gearbox_ratio"]
    outs = _stall_run(ps, np.concatenate([np.full(300, rated), np.zeros(2000)]))
    assert all(o["fault"] == Fault.OK for o in outs)


def test_both_compensations_read_the_gain_schedule_at_the_same_operating_point(usflowt):
    """k_c,tau and k_c,beta are interpolated at the schedule's current bracket (eq:ptfm_comp): with
    k_c,tau = 1e6 k_c,beta at every breakpoint their ratio is 1e6 at every step.  (The blade-command loops
    once reused the bracket's index, so k_c,tau was read past the schedule's end.)"""
    ps = full_features(usflowt, kc_pitch=[2.0, 1.0, 0.5], kc_torque=[2e6, 1e6, 0.5e6], cable_control=False,
                       ballast_control=False)
    rec = ps.record()
    outs, faults, _ = run(rec, sequence(3000, rec[P.rated_generator_speed]))
    beta_c, tau_c = outs[:, O.pitch_compensation], outs[:, O.torque_compensation]
    active = np.abs(beta_c) > 1e-6
    assert active.sum() > 1000
    np.testing.assert_allclose(tau_c[active] / beta_c[active], 1e6, rtol=1e-9)


#: the inputs the ROSCO features added read, each with a file that reads it
FEATURE_INPUTS = {
    "nacelle_heading": {"yaw_mode": "rate"},
    "nacelle_vane": {"shutdown_enabled": True, "shutdown_yaw_error_trigger": True},
    "tower_top_acceleration": {"tower_damping_mode": "pitch", "tower_damping_integral_gain": 0.05,
                               "tower_damping_integral_limit": 0.05},
    "rotor_speed": {"startup_enabled": True},
    "azimuth": {"wake_control_mode": "complex", "wake_control_modes": [1.0], "wake_control_frequencies": [0.05],
                "wake_control_amplitudes": [0.02], "wake_control_clock_angles": [0.0]},
}


@pytest.mark.parametrize("signal", list(FEATURE_INPUTS))
@pytest.mark.parametrize("bad,fault", BAD_VALUES)
def test_a_feature_input_faults_only_when_its_feature_reads_it(usflowt, signal, bad, fault):
    """The yaw control's heading, the shutdown's yaw error, the tower damper's acceleration and the wake
    control's azimuth: a bad value is the named fault with the feature on, and is ignored with it off."""
    rec_off = usflowt.record()
    rec_on = usflowt.replace(**FEATURE_INPUTS[signal]).record()
    seq = sequence(50, rec_off[P.rated_generator_speed])
    for rec, expected in ((rec_on, fault), (rec_off, 0)):
        _, _, state = run(rec, seq)
        row = seq[-1].copy()
        row[I.time] += DT
        row[I[signal]] = bad
        out = np.zeros(N_OUTPUTS)
        assert law.step(rec, state, row, out) == expected
        if expected:
            assert out[O.fault_input] == I[signal]


def test_a_held_call_stops_the_yaw(usflowt):
    """With the yaw control yawing, a bad heading holds the pitch and torque but sends a yaw rate of 0."""
    rec = usflowt.replace(yaw_mode="rate", yaw_deadband_low=0.02, yaw_deadband_high=0.02).record()
    seq = sequence(400, rec[P.rated_generator_speed])
    seq[:, I.nacelle_vane] = 0.3                     # a steady 17 deg yaw error
    outs, faults, state = run(rec, seq)
    assert set(faults) == {0} and outs[-1, O.yaw_rate_command] == rec[P.yaw_rate]
    row = seq[-1].copy()
    row[I.time] += DT
    row[I.nacelle_heading] = math.nan
    out = np.zeros(N_OUTPUTS)
    assert law.step(rec, state, row, out) == Fault.NONFINITE_INPUT
    assert out[O.yaw_rate_command] == 0.0 and out[O.pitch_command] == outs[-1, O.pitch_command]


def test_the_laws_overspeed_shutdown_overrides_the_shutdown_procedure(usflowt):
    """Once the law's own overspeed protection has latched, the blades feather at the pitch rate limit and the
    torque goes to rated, even after ROSCO's slower shutdown procedure has fired."""
    rec = usflowt.replace(shutdown_enabled=True, shutdown_time_trigger=True, shutdown_time=0.5,
                          shutdown_pitch_rates=[0.001], shutdown_torque_rates=[10.0], overspeed_protection=True,
                          overspeed_ratio=1.2).record()
    seq = sequence(400, rec[P.rated_generator_speed])
    seq[200:, I.generator_speed] = 1.5 * rec[P.rated_generator_speed]
    outs, faults, _ = run(rec, seq)
    assert faults[-1] == Fault.OVERSPEED
    pitch = outs[:, O.pitch_command]
    latched = int(np.argmax(np.array(faults) == Fault.OVERSPEED))
    rate = np.diff(pitch[latched + 5:latched + 50]) / DT
    np.testing.assert_allclose(rate, rec[P.pitch_rate_max], rtol=1e-9)     # not the procedure's 0.001 rad/s
