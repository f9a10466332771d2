"""Controller blocks against analytic results: PI closed loop, anti-windup,
gain-schedule interpolation, limits, torque regions, ballast settling, cable PID."""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from discon_py.law.blocks import ballast, cable, gain_schedule, torque_control
from discon_py.law.blocks.limits import rate_limit, saturate
from discon_py.law.blocks.pi_control import pi_step
from discon_py.law.signals import N_OUTPUTS, O
from discon_py.law.state import S, new_state
from discon_py.params.record import P


# ------------------------------------------------------------------ PI
def test_pi_closed_loop_reaches_designed_omega_and_zeta():
    """First-order plant w' = A w + B beta + d with eq:pi_gains gains gives the
    closed loop s^2 + 2 zeta omega s + omega^2: the response to a disturbance
    step d is d / omega_d exp(-zeta omega t) sin(omega_d t)."""
    a, b, omega, zeta, d = -0.05, -2.0, 0.3, 0.7, 0.1
    kp = (a + 2 * zeta * omega) / b
    ki = omega ** 2 / b
    dt = 0.001
    state = np.zeros(4)
    w = 0.0
    ws = []
    for _ in range(int(40 / dt)):
        beta = pi_step(state, 0, 0.0 - w, kp, ki, dt, -10.0, 10.0)
        w += dt * (a * w + b * beta + d)
        ws.append(w)
    t = (np.arange(len(ws)) + 1) * dt
    wd = omega * math.sqrt(1 - zeta ** 2)
    expected = d / wd * np.exp(-zeta * omega * t) * np.sin(wd * t)
    assert np.max(np.abs(np.array(ws) - expected)) < 0.005 * np.max(np.abs(expected))


def test_anti_windup_recovers_immediately():
    state = np.zeros(1)
    kp, ki, dt = -0.01, -0.002, 0.01
    for _ in range(100_000):      # long below-rated spell: error > 0 drives the output to the lower limit
        u = pi_step(state, 0, 5.0, kp, ki, dt, 0.0, 1.5)
    assert u == 0.0 and state[0] == 0.0          # the integral did not wind up below the limit
    u = pi_step(state, 0, -0.5, kp, ki, dt, 0.0, 1.5)
    assert u > 0.0                               # first step above the reference leaves the limit
    assert u == pytest.approx(kp * -0.5 + ki * -0.5 * dt)


@settings(max_examples=200, deadline=None)
@given(e=st.floats(-1e6, 1e6), i0=st.floats(-2, 2), kp=st.floats(-10, 0), ki=st.floats(-10, 0))
def test_pi_output_and_integral_within_limits(e, i0, kp, ki):
    state = np.array([saturate(i0, 0.0, 1.5)])
    u = pi_step(state, 0, e, kp, ki, 0.01, 0.0, 1.5)
    assert 0.0 <= u <= 1.5 and 0.0 <= state[0] <= 1.5


# ------------------------------------------------------------ schedule
def schedule_record(x, y):
    rec = np.zeros(2 + 2 * 8)
    rec[0] = len(x)
    rec[1:1 + len(x)] = x
    rec[9] = len(y)
    rec[10:10 + len(y)] = y
    return rec


def lookup(rec, x, hint=0):
    k, w = gain_schedule.bracket(rec, 0, x, hint)
    return gain_schedule.value(rec, 9, k, w)


def test_interpolation_at_and_beyond_the_ends():
    rec = schedule_record([0.0, 0.1, 0.3], [-1.0, -2.0, -4.0])
    assert lookup(rec, -1.0) == -1.0
    assert lookup(rec, 0.0) == -1.0
    assert lookup(rec, 0.05) == pytest.approx(-1.5)
    assert lookup(rec, 0.1) == pytest.approx(-2.0)
    assert lookup(rec, 0.2) == pytest.approx(-3.0)
    assert lookup(rec, 0.3) == -4.0
    assert lookup(rec, 7.0) == -4.0
    for hint in (-5, 0, 1, 2, 99):        # a stale hint never changes the answer
        assert lookup(rec, 0.25, hint) == pytest.approx(-3.5)


def test_single_point_schedule_is_constant():
    rec = schedule_record([0.2], [-3.0])
    assert lookup(rec, -1.0) == lookup(rec, 0.2) == lookup(rec, 5.0) == -3.0


@settings(max_examples=200, deadline=None)
@given(xs=st.lists(st.floats(-1, 1), min_size=2, max_size=8, unique=True),
       data=st.data())
def test_interpolation_stays_between_neighbours(xs, data):
    xs = sorted(xs)
    if min(np.diff(xs)) < 1e-9:
        return
    ys = data.draw(st.lists(st.floats(-100, 100), min_size=len(xs), max_size=len(xs)))
    rec = schedule_record(xs, ys)
    x = data.draw(st.floats(-2, 2))
    hint = data.draw(st.integers(-2, 10))
    v = lookup(rec, x, hint)
    np.testing.assert_allclose(v, np.interp(x, xs, ys), rtol=1e-9, atol=1e-9)


# -------------------------------------------------------------- limits
@settings(max_examples=300, deadline=None)
@given(x=st.floats(-1e9, 1e9), lo=st.floats(-10, 0), hi=st.floats(0, 10),
       prev=st.floats(-10, 10), rate=st.floats(0, 100), dt=st.floats(1e-4, 1))
def test_saturation_and_rate_limit(x, lo, hi, prev, rate, dt):
    s = saturate(x, lo, hi)
    assert lo <= s <= hi and (s == x or s in (lo, hi))
    r = rate_limit(x, prev, rate, dt)
    assert abs(r - prev) <= rate * dt * (1 + 1e-12) + 1e-12
    if prev - rate * dt <= x <= prev + rate * dt:   # within the step as the limit computes it (abs(x - prev)
        assert r == x                                # rounds: x = -3e-127 from prev = 1 is a distance of 1)


# ---------------------------------------------------------------- torque
def test_torque_region_hysteresis_does_not_chatter(usflowt):
    rec = usflowt.record()
    threshold = rec[P.pitch_min] + rec[P.region3_pitch_margin]
    region, switches = 0.0, 0
    rng = np.random.default_rng(0)
    for pitch in threshold + rec[P.region3_hysteresis] * 0.45 * np.sin(np.arange(2000) * 0.1) + \
            1e-4 * rng.standard_normal(2000):
        new = torque_control.update_region(rec, region, pitch, rec[P.rated_generator_speed])
        switches += new != region
        region = new
    assert switches <= 1
    rated = rec[P.rated_generator_speed]
    assert torque_control.update_region(rec, 1.0, threshold - 1.01 * rec[P.region3_hysteresis], rated) == 0.0
    assert torque_control.update_region(rec, 0.0, threshold, rated) == 1.0


def test_torque_region_follows_rotor_speed(usflowt):
    """A rotor below region3_min_speed_ratio x rated is in region 2 whatever the (compensated) pitch says."""
    rec = usflowt.record()
    rated = rec[P.rated_generator_speed]
    ratio = rec[P.region3_min_speed_ratio]
    assert 0.0 < ratio < 1.0
    high_pitch = rec[P.pitch_min] + rec[P.region3_pitch_margin] + 0.2
    assert torque_control.update_region(rec, 1.0, high_pitch, 0.99 * ratio * rated) == 0.0
    assert torque_control.update_region(rec, 0.0, high_pitch, 0.99 * ratio * rated) == 0.0
    assert torque_control.update_region(rec, 1.0, high_pitch, 1.01 * ratio * rated) == 1.0


def test_constant_power_does_not_brake_a_slow_rotor(usflowt):
    """Constant power above rated is P / max(omega, omega_rated): never above rated torque on a slow rotor."""
    ps = usflowt.replace(region3_mode="constant_power")
    rec = ps.record()
    rated_speed, rated_torque = rec[P.rated_generator_speed], rec[P.rated_generator_torque]
    at_rated = rec[P.rated_mechanical_power] / rated_speed  # = rated torque up to the file's rounding
    assert at_rated == pytest.approx(rated_torque, rel=1e-3)
    for ratio in (0.05, 0.3, 0.7, 0.95, 1.0):
        assert torque_control.base_torque(rec, 1.0, ratio * rated_speed, 1.0) == pytest.approx(at_rated, rel=1e-12)
    assert torque_control.base_torque(rec, 1.0, 1.1 * rated_speed, 1.0) == pytest.approx(
        rec[P.rated_mechanical_power] / (1.1 * rated_speed))


def test_torque_law_regions(usflowt):
    rec = usflowt.record()
    k = rec[P.k_omega2]
    assert torque_control.base_torque(rec, 0.0, 30.0, 1.0) == pytest.approx(k * 900.0)
    assert torque_control.base_torque(rec, 0.0, 60.0, 1.0) == rec[P.rated_generator_torque]   # k w^2 capped at rated
    assert torque_control.base_torque(rec, 1.0, 40.0, 1.0) == rec[P.rated_generator_torque]
    cp = usflowt.replace(region3_mode="constant_power").record()
    w_r = cp[P.rated_generator_speed]
    assert torque_control.base_torque(cp, 1.0, 1.1 * w_r, 1.0) == pytest.approx(cp[P.rated_mechanical_power] / (1.1 * w_r))
    # below rated speed constant power holds rated torque instead of braking harder (issue 14)
    assert torque_control.base_torque(cp, 1.0, 0.8 * w_r, 1.0) == pytest.approx(cp[P.rated_mechanical_power] / w_r)


# --------------------------------------------------------------- ballast
def test_ballast_integrator_settles_like_its_analytic_loop(usflowt):
    """Quasi-static platform phi = d + M / k_t; heel average 1/(T s + 1);
    integral M' = -k_i phi_avg.  With k_i / k_t = 1 / (4 T) the loop is
    critically damped: phi_avg(t) = d (1 + t / 2T) exp(-t / 2T)."""
    T, k_t, d, dt = 120.0, 2.2e9, 0.05, 0.1
    ki = k_t / (4 * T)
    rec = usflowt.replace(ballast_average_time_constant=T, ballast_integral_gain=ki, ballast_moment_max=1e12,
                          ballast_moment_rate_max=1e12).record()
    state = new_state()
    ballast.initialise(rec, state, dt, d)
    moment, avgs = 0.0, []
    for _ in range(int(3000 / dt)):
        moment, avg = ballast.step(rec, state, dt, d + moment / k_t)
        avgs.append(avg)
    t = (np.arange(len(avgs)) + 1) * dt
    expected = d * (1 + t / (2 * T)) * np.exp(-t / (2 * T))
    assert np.max(np.abs(np.array(avgs) - expected)) < 0.01 * d
    assert abs(avgs[-1]) < 1e-3 * d and moment == pytest.approx(-d * k_t, rel=1e-3)
    # settles (2 %) in minutes: about 11.6 T for a critically damped pair
    settled = t[np.nonzero(np.abs(np.array(avgs)) > 0.02 * d)[0][-1]]
    assert 8 * T < settled < 14 * T


def test_ballast_rate_limit_and_authority(usflowt):
    rec = usflowt.replace(ballast_integral_gain=1e12, ballast_moment_max=1e8, ballast_moment_rate_max=1e5).record()
    state = new_state()
    ballast.initialise(rec, state, 1.0, 0.1)
    moments = [ballast.step(rec, state, 1.0, 0.1)[0] for _ in range(2000)]
    assert np.all(np.abs(np.diff([0.0] + moments)) <= 1e5 * (1 + 1e-12))
    assert min(moments) == -1e8 and max(moments) <= 0.0


def test_ballast_column_forces_produce_the_moment(usflowt):
    rec = usflowt.record()
    state = new_state()
    ballast.initialise(rec, state, 0.1, 0.0)
    n, r = int(rec[P.ballast_columns]), rec[P.ballast_column_radius]
    x = r * np.cos(rec[P.ballast_first_azimuth] + 2 * np.pi * np.arange(n) / n)
    gains = state[S.ballast_force_gain:S.ballast_force_gain + n]
    # moment of upward forces F_i at downwind arms x_i about the pitch axis is -sum x_i F_i
    assert -np.sum(x * gains * 1e7) == pytest.approx(1e7)
    assert np.sum(gains) == pytest.approx(0.0, abs=1e-15)    # no net heave force


# ----------------------------------------------------------------- cable
def platform_closed_loop(J, D, k, kp, ki, kd, Td):
    """Continuous closed loop: J phi'' + D phi' + k phi = M + d, M = -(kp phi + kd s/(Td s + 1) phi + ki/s phi).
    State (phi, phi', integral of phi, derivative filter state)."""
    # derivative filter: y = s/(Td s+1) phi  ->  z' = (phi - z)/Td, y = (phi - z)/Td
    A = np.array([
        [0, 1, 0, 0],
        [-(k + kp + kd / Td) / J, -D / J, -ki / J, kd / Td / J],
        [1, 0, 0, 0],
        [1 / Td, 0, 0, -1 / Td],
    ])
    Bd = np.array([0, 1 / J, 0, 0])
    return A, Bd


def test_cable_pid_realises_its_linear_closed_loop(usflowt):
    """The discrete PID with allocation, limits out of the way, on the
    second-order platform model follows the continuous closed loop, whose
    dominant poles sit at the bandwidth the gains were placed for."""
    J, D, k = usflowt["pitch_inertia"], usflowt["pitch_damping"], usflowt["pitch_stiffness"]
    Td, wb, zeta, p3 = 0.02, 1.0, 0.7, 2.0
    # place J(s + p3)(s^2 + 2 zeta wb s + wb^2) ignoring the (fast) derivative filter
    kd = J * (p3 + 2 * zeta * wb) - D
    kp = J * (wb ** 2 + 2 * zeta * wb * p3) - k
    ki = J * p3 * wb ** 2
    A, Bd = platform_closed_loop(J, D, k, kp, ki, kd, Td)
    poles = np.linalg.eigvals(A)
    dominant = min(poles, key=lambda s: abs(s))
    assert abs(dominant) == pytest.approx(wb, rel=0.1)
    rec = usflowt.replace(cable_kp=kp, cable_ki=ki, cable_kd=kd, cable_derivative_time_constant=Td,
                          cable_moment_max=1e12, cable_length_min=-100.0, cable_length_max=100.0,
                          cable_length_rate_max=1e6).record()
    dt, d = 0.01, 1e8
    state = new_state()
    out = np.zeros(N_OUTPUTS)
    cable.initialise(rec, state, dt, 0.0)
    x = np.zeros(4)
    y = np.zeros(2)  # phi, phi'
    phis, ref = [], []
    moment = 0.0
    for _ in range(int(20 / dt)):
        moment = cable.step(rec, state, dt, y[0], out)
        for _ in range(10):   # plant, Euler sub-steps
            acc = (moment + d - D * y[1] - k * y[0]) / J
            y = y + dt / 10 * np.array([y[1], acc])
            x = x + dt / 10 * (A @ x + Bd * d)
        phis.append(y[0])
        ref.append(x[0])
    phis, ref = np.array(phis), np.array(ref)
    assert np.max(np.abs(phis - ref)) < 0.05 * np.max(np.abs(ref))
    assert abs(phis[-1]) < 0.02 * np.max(np.abs(phis))     # integral action removes the offset


@settings(max_examples=100, deadline=None)
@given(pitches=st.lists(st.floats(-0.3, 0.3), min_size=1, max_size=60))
def test_cable_lengths_and_rates_consistent_and_clamped(usflowt, pitches):
    rec = usflowt.replace(cable_kp=1e10, cable_ki=1e9, cable_kd=1e10, cable_moment_max=1e9).record()
    dt = 0.05
    state = new_state()
    out = np.zeros(N_OUTPUTS)
    cable.initialise(rec, state, dt, pitches[0])
    prev = np.zeros(3)
    for phi in pitches:
        cable.step(rec, state, dt, phi, out)
        length = out[O.cable_delta_length_1:O.cable_delta_length_1 + 3]
        rate = out[O.cable_delta_length_rate_1:O.cable_delta_length_rate_1 + 3]
        assert np.all(length >= rec[P.cable_length_min]) and np.all(length <= rec[P.cable_length_max])
        assert np.all(np.abs(rate) <= rec[P.cable_length_rate_max] * (1 + 1e-9))
        np.testing.assert_allclose(rate, (length - prev) / dt, rtol=1e-12, atol=1e-12)
        prev = length.copy()


# ------------------------------------------------------- tower damping, pitch faults
def _tower_damping_record(usflowt, gain, corner, limit):
    return usflowt.replace(tower_damping_mode="pitch", tower_damping_integral_gain=gain,
                           tower_damping_highpass_frequency=corner, tower_damping_integral_limit=limit).record()


def test_tower_damping_integrates_the_acceleration_to_the_velocity(usflowt):
    """Without high-pass and limit, beta_td = k_i times the integral of the acceleration (forward
    rectangles from the second call): a sine acceleration gives k_i (1 - cos(w t)) / w."""
    from discon_py.law.blocks import tower_damping
    from discon_py.law.signals import I, N_INPUTS
    rec = _tower_damping_record(usflowt, 0.3, 0.0, 1.0)
    state, inputs, dt, w = new_state(), np.zeros(N_INPUTS), 0.001, 2 * math.pi / 28.0
    tower_damping.initialise(rec, state, dt)
    out = []
    for k in range(int(20.0 / dt)):
        inputs[I.time] = k * dt
        inputs[I.tower_top_acceleration] = 0.07 * math.sin(w * k * dt)
        out.append(tower_damping.step(rec, state, dt, inputs, k == 0))
    t = np.arange(len(out)) * dt
    np.testing.assert_allclose(out, 0.3 * 0.07 * (1 - np.cos(w * t)) / w, atol=2e-5)


@settings(max_examples=60, deadline=None)
@given(acc=st.lists(st.floats(-100.0, 100.0), min_size=2, max_size=60), gain=st.floats(-1e4, 1e4),
       corner=st.floats(0.0, 10.0), limit=st.floats(0.0, 1.6))
def test_tower_damping_pitch_stays_within_its_limit(usflowt, acc, gain, corner, limit):
    from discon_py.law.blocks import tower_damping
    from discon_py.law.signals import I, N_INPUTS
    rec = _tower_damping_record(usflowt, gain, corner, limit)
    state, inputs = new_state(), np.zeros(N_INPUTS)
    tower_damping.initialise(rec, state, 0.0125)
    for k, a in enumerate(acc):
        inputs[I.time], inputs[I.tower_top_acceleration] = k * 0.0125, a
        beta = tower_damping.step(rec, state, 0.0125, inputs, k == 0)
        assert math.isfinite(beta) and abs(beta) <= limit
    assert tower_damping.step(rec, state, 0.0125, inputs, True) == 0.0     # a first call integrates nothing


def test_pitch_fault_lists_cover_only_the_blades_they_name(usflowt):
    """Blades past the end of the offsets or stuck times have no fault; a stuck time is passed strictly."""
    from discon_py.law.blocks import pitch_faults
    rec = usflowt.replace(pitch_fault_mode="offsets", pitch_fault_offsets=[0.01, -0.02]).record()
    assert [pitch_faults.offset(rec, k) for k in range(3)] == [0.01, -0.02, 0.0]
    assert not pitch_faults.stuck(rec, 0, 1e9)
    rec = usflowt.replace(pitch_fault_mode="stuck", pitch_fault_stuck_times=[5.0]).record()
    assert [pitch_faults.stuck(rec, k, 5.0) for k in range(3)] == [False] * 3
    assert [pitch_faults.stuck(rec, k, 5.0 + 1e-9) for k in range(3)] == [True, False, False]
    assert pitch_faults.offset(rec, 0) == 0.0
