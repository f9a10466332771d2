"""Automated tuning (eq:pi_gains, parallel compensation, eq:m_tau, eq:nmpz_comp, cable PID,
ballast integrator), the tuned parameter file, the shipped schedules, and ROSCO."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import PARAMS, SHIPPED, rosco_root
from hypothesis import given, settings, strategies as st

from discon_py import cli
from discon_py.aero.performance_table import read_performance_table
from discon_py.aero.surfaces import BicubicSurface, RotorAerodynamics, RotorSurfaces
from discon_py.errors import TuningError
from discon_py.harness.controller import Controller
from discon_py.law.blocks import ballast, cable
from discon_py.law.state import new_state
from discon_py.params.parameter_file import load
from discon_py.tuning.actuator_gains import (
    CABLE_FILTER_POLE_RATIO,
    CABLE_MIN_DAMPING,
    ballast_settling_time,
    cable_closed_loop,
    cable_damping_limit,
    cable_filter_pole_limit,
    cable_poles_with_actuator_lag,
    tune_ballast,
    tune_cable_pid,
)
from discon_py.tuning.gains import pi_gains, torque_share, tune_parameters
from discon_py.tuning.linear_model import OMEGA_G, PHI_DOT, PITCH, THETA, PlatformModel, pitch_to_speed_zeros
from discon_py.tuning.operating_points import steady_pitch
from discon_py.tuning.schedule_file import write_schedule_in_place


@pytest.fixture(scope="module")
def tuned(usflowt):
    """USFLOWT tuned in several modes: {(pi_mode, compensation): (ParameterSet, TuningResult)}."""
    combos = [("baseline", "none"), ("detuned", "none"), ("scheduled", "none"), ("baseline", "pitch"),
              ("baseline", "torque"), ("baseline", "dual"), ("scheduled", "dual")]
    return {c: tune_parameters(usflowt, pi_mode=c[0], compensation=c[1]) for c in combos}


def closed_loop_poles(result):
    """Poles of the rotor rows of eq:ss_model (states theta, omega_g) with the law's PI:
    beta = k_p e + k_i integral(e), e = omega_ref - omega_g, so beta~ = -k_i theta~ - k_p omega~."""
    A, B = result.model.A, result.model.B
    poles = []
    for k in range(len(result)):
        A2 = A[k][np.ix_([THETA, OMEGA_G], [THETA, OMEGA_G])]
        b2 = B[k][[THETA, OMEGA_G], PITCH]
        K = np.array([[-result.ki[k], -result.kp[k]]])
        poles.append(np.linalg.eigvals(A2 + b2[:, None] @ K))
    return np.array(poles)


# ------------------------------------------------------------------------- PI poles
@pytest.mark.parametrize("mode", ["baseline", "detuned", "scheduled"])
def test_pi_poles_equal_the_design_at_every_operating_point(shipped, mode):
    """For every operating point the closed-loop poles have omega_pi, zeta_pi to 1e-9 relative.
    (Sum and product of the eigenvalues: well conditioned also for the repeated poles of zeta = 1.)"""
    _, r = tune_parameters(shipped, pi_mode=mode)
    poles = closed_loop_poles(r)
    omega_n = np.sqrt(np.real(poles[:, 0] * poles[:, 1]))
    zeta = -np.real(poles[:, 0] + poles[:, 1]) / (2.0 * omega_n)
    np.testing.assert_allclose(omega_n, r.omega_pi, rtol=1e-9)
    np.testing.assert_allclose(zeta, r.zeta_pi, rtol=1e-9)
    assert np.all(poles.real < 0)


def test_pi_targets_per_mode(tuned, usflowt):
    _, base = tuned[("baseline", "none")]
    _, det = tuned[("detuned", "none")]
    _, sch = tuned[("scheduled", "none")]
    assert np.all(base.omega_pi == 0.3) and np.all(base.zeta_pi == 0.7)
    assert np.all(det.omega_pi == 0.2) and np.all(det.zeta_pi == 1.0)
    v = sch.wind_speed
    np.testing.assert_allclose(sch.omega_pi, 0.2 + (v - v[0]) / (v[-1] - v[0]) * 0.3, rtol=1e-14)
    np.testing.assert_allclose(sch.zeta_pi, 1.0 - (v - v[0]) / (v[-1] - v[0]) * 0.3, rtol=1e-14)
    assert sch.omega_pi[0] == 0.2 and sch.omega_pi[-1] == pytest.approx(0.5, rel=1e-15)
    assert np.all(base.kp[:10] < 0) and np.all(base.ki < 0)  # negative: dtau/dbeta < 0


def test_pi_gains_formula_and_bad_omega():
    kp, ki = pi_gains(-0.1, -2.0, 0.3, 0.7)
    assert kp == pytest.approx((-0.1 + 0.42) / -2.0) and ki == pytest.approx(0.09 / -2.0)
    for omega in (0.0, -0.3, float("nan")):
        with pytest.raises(TuningError, match="omega_pi must be finite and > 0"):
            pi_gains(-0.1, -2.0, omega, 0.7)
    with pytest.raises(TuningError, match="zeta_pi must be finite and > 0"):
        pi_gains(-0.1, -2.0, 0.3, 0.0)
    with pytest.raises(TuningError, match="dtau_a/dbeta must be < 0"):
        pi_gains(-0.1, 2.0, 0.3, 0.7)


def test_omega_not_positive_in_an_override_is_a_tuning_error(usflowt):
    with pytest.raises(TuningError, match=r"bad tuning override: .*tuning\.omega_pi: expected a finite number in "
                                          r"\(0, inf\), found 0\.0"):
        tune_parameters(usflowt, omega_pi=0.0)
    with pytest.raises(TuningError, match="unknown tuning override"):
        tune_parameters(usflowt, omega=0.3)


# ---------------------------------------------------------------- compensation
def test_dual_compensation_zeroes_A24(tuned):
    for key in (("baseline", "dual"), ("scheduled", "dual")):
        _, r = tuned[key]
        A_c = r.model.compensated_A(r.kc_pitch, r.kc_torque)
        a24 = r.model.A[:, OMEGA_G, PHI_DOT]
        assert np.all(np.abs(a24) > 0)
        np.testing.assert_allclose(A_c[:, OMEGA_G, PHI_DOT], 0.0, rtol=0, atol=1e-12 * np.abs(a24).max())
        np.testing.assert_allclose(r.m_beta + r.m_tau, 1.0, rtol=1e-15)


def test_single_actuator_compensation_shares(tuned):
    _, rp = tuned[("baseline", "pitch")]
    _, rt = tuned[("baseline", "torque")]
    a24 = rp.model.A[:, OMEGA_G, PHI_DOT]
    np.testing.assert_allclose(rp.model.compensated_A(rp.kc_pitch, rp.kc_torque)[:, OMEGA_G, PHI_DOT], 0.5 * a24,
                               rtol=1e-12)
    np.testing.assert_allclose(rt.model.compensated_A(rt.kc_pitch, rt.kc_torque)[:, OMEGA_G, PHI_DOT],
                               (1.0 - rt.m_tau) * a24, rtol=1e-12)
    assert np.all(rp.kc_torque == 0) and np.all(rt.kc_pitch == 0)
    assert np.all(rp.gamma_c_pitch > 0) and np.all(rp.gamma_c_torque > 0)  # the paper: gamma_c,beta > 0


def test_features_follow_the_compensation_mode(tuned):
    flags = {c: (ps["pitch_compensation"], ps["torque_compensation"]) for (p, c), (ps, _) in tuned.items()
             if p == "baseline"}
    assert flags == {"none": (False, False), "pitch": (True, False), "torque": (False, True), "dual": (True, True)}
    ps, r = tuned[("baseline", "none")]
    assert ps["kc_pitch"] == [0.0] * len(r) and ps["kc_torque"] == [0.0] * len(r)


def test_full_torque_share_leaves_no_nmpz(tuned):
    _, r = tuned[("baseline", "dual")]
    from discon_py.tuning.linear_model import is_non_minimum_phase
    assert np.any(r.nmpz)  # otherwise the check below proves nothing
    assert not np.any(is_non_minimum_phase(r.points, r.model.platform, m_tau=np.ones(len(r))))
    A_full = r.model.compensated_A(0.0, r.gamma_c_torque)
    for z in pitch_to_speed_zeros(A_full, r.model.B):
        assert np.all(z.real < 0)


def test_nmpz_compensated_uses_the_modes_m_tau(tuned):
    _, none = tuned[("baseline", "none")]
    _, dual = tuned[("baseline", "dual")]
    assert np.array_equal(none.nmpz, none.nmpz_compensated)
    assert np.count_nonzero(dual.nmpz_compensated) < np.count_nonzero(dual.nmpz)
    # the USFLOWT statement of the paper holds for the assumed platform
    assert none.nmpz[0] and not none.nmpz[-1]


# --------------------------------------------------------------- saturation rule
def test_m_tau_rule_puts_the_torque_at_tau_max_for_phi_dot_max(tuned):
    _, r = tuned[("baseline", "torque")]
    free = r.m_tau_rule < 1.0
    assert np.all(free)
    torque = r.torque_rated + r.kc_torque * r.phi_dot_max
    np.testing.assert_allclose(torque, r.torque_max, rtol=1e-14)
    assert np.all((r.m_tau >= 0) & (r.m_tau <= 1))


def test_m_tau_is_clamped_to_one():
    m = torque_share(np.array([1e5, 1e8]), 1e5, 1.2e5, 0.001)
    np.testing.assert_allclose(m, [1.0, 0.2], rtol=1e-15)
    with pytest.raises(TuningError, match="phi_dot_max must be > 0"):
        torque_share(np.array([1e5]), 1e5, 1.2e5, 0.0)


def test_law_torque_command_at_phi_dot_max_is_exactly_tau_max(tuned):
    """Through the per-step law: torque compensation on, rate filters off, region 3 at
    rated speed; at phi_dot = -phi_dot_max (rotor swinging upwind) the torque command is
    tau_g,max, at half that rate halfway between rated and max."""
    ps, r = tuned[("baseline", "torque")]
    ps = ps.replace(platform_rate_hpf_frequency=0.0, platform_rate_lpf_frequency=0.0, torque_rate_max=1e12,
                    speed_filter_frequency=100.0)
    rated_speed = r.points.generator_speed
    for pitch in (r.pitch[0], r.pitch[7], 0.5 * (r.pitch[20] + r.pitch[21]), r.pitch[-1]):
        for share, expect in ((1.0, r.torque_max), (0.5, 0.5 * (r.torque_rated + r.torque_max))):
            c = Controller(ps)
            common = dict(dt=0.01, generator_speed=rated_speed, rotor_speed=rated_speed / ps["gearbox_ratio"],
                          blade_pitch=pitch, generator_torque=r.torque_rated, hub_wind_speed=15.0)
            out = c.step(time=0.0, platform_pitch_rate=0.0, **common)
            for k in range(1, 4):
                out = c.step(time=0.01 * k, platform_pitch_rate=-share * r.phi_dot_max, **common)
            assert out["fault"] == 0
            assert out["pitch_command"] == pytest.approx(pitch, abs=1e-12)
            assert out["torque_command"] == pytest.approx(expect, rel=1e-9), (pitch, share)


# ---------------------------------------------------------------------- cable PID
def _platform(ps):
    return PlatformModel.from_values(ps.values)


@pytest.mark.parametrize("bandwidth,damping", [(1.0, 0.7), (0.5, 0.9), (2.0, 0.6)])
def test_cable_pid_places_the_dominant_pair_at_the_requested_bandwidth(usflowt, bandwidth, damping):
    pf = _platform(usflowt)
    pid = tune_cable_pid(pf, bandwidth, damping)
    _, den = cable_closed_loop(pf, pid.kp, pid.ki, pid.kd, pid.derivative_time_constant)
    poles = np.roots(den)
    assert np.all(poles.real < 0)
    pair = poles[np.abs(poles.imag) > 1e-6 * bandwidth]
    assert len(pair) == 2
    w = math.sqrt((pair[0] * pair[1]).real)
    assert w == pytest.approx(bandwidth, rel=1e-9)
    assert -(pair[0] + pair[1]).real / (2 * w) == pytest.approx(damping, rel=1e-9)
    fast = poles[np.abs(poles.imag) <= 1e-6 * bandwidth]
    assert math.sqrt((fast[0] * fast[1]).real) == pytest.approx(5.0 * bandwidth, rel=1e-9)
    assert pid.kp > 0 and pid.ki > 0 and pid.kd > 0


def test_cable_pid_meets_the_bandwidth_through_the_law(usflowt):
    """The law's cable PID on the simulated platform eq:ptfm with the cable actuator lag
    1/(tau_c s + 1) (RK4, 2 ms steps) and a sinusoidal disturbance moment at the requested
    bandwidth: the commanded cable moment's response equals the tuned loop's -L/(1+L) (L without
    the lag) and the pitch response its s (T_d s + 1)(tau_c s + 1) / char, within 1 %.  So the law
    implements the PID the five poles were placed for (signs, units, derivative filter, lag)."""
    ps, r = tune_parameters(usflowt)
    ps = ps.replace(cable_moment_max=1e13, cable_length_min=-100.0, cable_length_max=100.0,
                    cable_length_rate_max=1e6, cable_moment_per_length=1e10)
    rec = ps.record()
    pf = _platform(ps)
    J, D, k = pf.pitch_inertia, pf.pitch_damping, pf.pitch_stiffness
    w, dt, amp = r.cable.bandwidth, 0.002, 1e7
    tau = ps["cable_time_constant"]
    assert r.cable.actuator_time_constant == tau > 0.0
    state, outputs = new_state(), np.zeros(64)
    cable.initialise(rec, state, dt, 0.0)
    x = np.zeros(3)  # phi, phi_dot, delivered cable moment
    n = int(round((40.0 + 4 * 2 * math.pi / w) / dt))
    t_log, phi_log, m_log = [], [], []
    moment = 0.0
    for i in range(n):
        t = i * dt
        moment = cable.step(rec, state, dt, x[0], outputs)

        def f(tt, y):
            return np.array([y[1], (amp * math.sin(w * tt) + y[2] - D * y[1] - k * y[0]) / J,
                             (moment - y[2]) / tau])

        k1 = f(t, x)
        k2 = f(t + dt / 2, x + dt / 2 * k1)
        k3 = f(t + dt / 2, x + dt / 2 * k2)
        k4 = f(t + dt, x + dt * k3)
        t_log.append(t)
        phi_log.append(x[0])
        m_log.append(moment)
        x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    t_log, phi_log, m_log = map(np.array, (t_log, phi_log, m_log))
    keep = t_log > 40.0
    basis = np.c_[np.sin(w * t_log[keep]), np.cos(w * t_log[keep])]
    c_phi = np.linalg.lstsq(basis, phi_log[keep], rcond=None)[0]
    c_m = np.linalg.lstsq(basis, m_log[keep], rcond=None)[0]
    num, den = r.cable.closed_loop_polynomials(pf)
    s = 1j * w
    T_model = np.polyval(num, s) * (tau * s + 1.0) / np.polyval(den, s)  # d -> commanded moment (before the lag)
    G_model = s * (r.cable.derivative_time_constant * s + 1.0) * (tau * s + 1.0) / np.polyval(den, s)  # d -> phi
    # the phasor of a sin(wt) + b cos(wt) relative to sin(wt) is a + j b; the moment is -T d
    T_sim = -(c_m[0] + 1j * c_m[1]) / amp
    G_sim = (c_phi[0] + 1j * c_phi[1]) / amp
    assert abs(T_sim - T_model) <= 0.01 * abs(T_model)
    assert abs(G_sim - G_model) <= 0.01 * abs(G_model)


@pytest.mark.parametrize("bandwidth,damping,tau", [(1.0, 0.7, 0.5), (0.5, 0.7, 0.5), (1.0, 0.7, 0.05),
                                                   (2.0, 0.6, 0.2), (0.4, 0.9, 1.0)])
def test_cable_pid_with_the_actuator_lag_places_all_five_poles(usflowt, bandwidth, damping, tau):
    """With the lag 1/(tau_c s + 1) the fifth-order loop's characteristic polynomial is exactly
    (s^2 + 2 zeta_c w s + w^2)^2 (s + r): zeta_c = min(requested, the lag's limit), the filter pole
    r within CABLE_FILTER_POLE_RATIO x w, all gains positive, every pole in the left half plane."""
    pf = _platform(usflowt)
    pid = tune_cable_pid(pf, bandwidth, damping, actuator_time_constant=tau)
    limit = cable_damping_limit(pf, bandwidth, tau)
    assert pid.damping == pytest.approx(min(damping, limit), rel=1e-12)
    assert pid.damping >= CABLE_MIN_DAMPING and pid.requested_damping == damping
    assert pid.actuator_time_constant == tau and pid.bandwidth == bandwidth
    _, den = cable_closed_loop(pf, pid.kp, pid.ki, pid.kd, pid.derivative_time_constant, tau)
    assert len(den) == 6
    pair = [1.0, 2.0 * pid.damping * bandwidth, bandwidth ** 2]
    target = np.polymul(np.polymul(pair, pair), [1.0, pid.fast_pole])
    np.testing.assert_allclose(den / den[0], target, rtol=1e-9, atol=1e-12)
    a = 1.0 / tau + pf.pitch_damping / pf.pitch_inertia
    assert a < pid.fast_pole <= max(CABLE_FILTER_POLE_RATIO * bandwidth, 2 * a) * (1 + 1e-9)
    if damping > limit:  # the damping was limited: the filter pole sits at its bound
        assert pid.fast_pole == pytest.approx(cable_filter_pole_limit(pf, bandwidth, tau), rel=1e-9)
    assert np.all(np.roots(den).real < 0.0)
    assert pid.kp > 0 and pid.ki > 0 and pid.kd > 0 and pid.derivative_time_constant > 0
    # the pole-sum budget: 4 zeta_c w < 1/tau + D/J
    assert 4 * pid.damping * bandwidth < 1.0 / tau + pf.pitch_damping / pf.pitch_inertia


def test_cable_lag_limits_the_damping_and_the_lag_free_design_fails_with_it(usflowt):
    """USFLOWT (tau_c = 0.5 s, 1 rad/s): the lag-free placement has a 2.3 rad/s pair at damping ~0.01
    once the lag is in the loop (what oscillated in the simulator); the lagged design keeps the
    requested 0.7 only at lower bandwidths, and a request damped below CABLE_MIN_DAMPING is refused."""
    pf = _platform(usflowt)
    tau = usflowt["cable_time_constant"]
    assert tau == 0.5
    old = tune_cable_pid(pf, 1.0, 0.7)
    poles = cable_poles_with_actuator_lag(pf, old, tau)
    worst = poles[np.argmax(poles.real)]
    assert -worst.real / abs(worst) < 0.02 and abs(worst) == pytest.approx(2.29, abs=0.05)
    new = tune_cable_pid(pf, 1.0, 0.7, actuator_time_constant=tau)
    assert 0.40 < new.damping < 0.45
    lagged = cable_poles_with_actuator_lag(pf, new, tau)
    assert np.all(-lagged.real / np.abs(lagged) > 0.38)
    assert tune_cable_pid(pf, 0.5, 0.7, actuator_time_constant=tau).damping == 0.7
    with pytest.raises(TuningError, match="can only be damped to"):
        tune_cable_pid(pf, 1.0, 0.7, actuator_time_constant=2.0)
    # ... unless the bandwidth may be lowered: then to the largest that keeps CABLE_MIN_DAMPING
    low = tune_cable_pid(pf, 1.0, 0.7, actuator_time_constant=2.0, lower_bandwidth=True)
    assert low.requested_bandwidth == 1.0 and 0.25 < low.bandwidth < 0.5
    assert low.damping == pytest.approx(CABLE_MIN_DAMPING, rel=1e-9)
    assert cable_damping_limit(pf, low.bandwidth * 1.001, 2.0) < CABLE_MIN_DAMPING
    assert np.all(cable_poles_with_actuator_lag(pf, low, 2.0).real < 0.0)
    _, r = tune_parameters(usflowt)
    assert r.cable.actuator_time_constant == tau and r.cable.damping == new.damping
    assert np.all(r.cable_lag_poles.real < 0.0)
    assert any("leaves the cable loop" in w for w in r.warnings)


def test_cable_pid_needs_a_bandwidth_above_the_platform_mode(usflowt):
    pf = _platform(usflowt)
    with pytest.raises(TuningError, match="needs a negative kp"):
        tune_cable_pid(pf, 0.02, 0.7)
    with pytest.raises(TuningError, match="cable_bandwidth must be > 0"):
        tune_cable_pid(pf, 0.0, 0.7)


def test_cable_authority_is_what_the_lines_deliver(usflowt):
    """CableLines.moment_authority: every cable at the end of its range that helps (the length limits,
    here +-2 m, inside the tension range), linearised at rest; the plant's nonlinear lines at that corner
    deliver it to 2 %; a narrower tension range (the slack limit of a small pretension) lowers it."""
    from discon_py.plant.model import Plant
    from discon_py.plant.mooring import CableLines
    lines = CableLines.from_values(usflowt.values)
    c = lines.moment_per_length
    assert lines.length_range() == (-2.0, 2.0)
    assert lines.moment_authority() == pytest.approx(2.0 * abs(c) * 2.0, rel=1e-12)  # sum |cos a_i| = 2, 2 m each
    plant = Plant.from_parameters(usflowt)
    corner = [2.0 if g > 0 else -2.0 for g in (c * math.cos(a) for a in lines.azimuths)]  # each cable helps
    assert plant.line_moment(0.0, corner) == pytest.approx(lines.moment_authority(), rel=0.02)
    assert -plant.line_moment(0.0, [-x for x in corner]) == pytest.approx(lines.moment_authority(), rel=0.02)
    soft = CableLines.from_values(usflowt.replace(cable_pretension=1.0e6).values)
    assert soft.length_range()[1] == pytest.approx(soft.rest_length - soft.unstretched_length, rel=1e-12)
    assert soft.length_range()[1] < 2.0  # a line of 1e6 N pretension goes slack before the winch's end
    assert soft.moment_authority() < 0.8 * lines.moment_authority()


def test_tuning_holds_the_cable_moment_limit_to_the_lines_authority(usflowt):
    """A file asking the cables for more than the lines deliver (the old USFLOWT 1e9 N m) is tuned to the
    authority, with a warning; a smaller limit is kept.  In the simulator the capped limit matters: the
    uncapped integral winds up and the Cable controller's platform pitch STD at 18 m/s is several times
    the capped one's (and, with the lines slack much of the time, above the Baseline's)."""
    import math as m

    from discon_py.sim import simulator
    from discon_py.tuning import variants
    asked = usflowt.replace(cable_moment_max=1.0e9)
    tuned, r = tune_parameters(asked)
    assert tuned["cable_moment_max"] == r.cable_authority == pytest.approx(1.056e8, rel=1e-3)
    assert any("exceeds what the cable lines deliver" in w for w in r.warnings)
    assert any("saturate on the mean heel" in w for w in r.warnings)
    kept, r2 = tune_parameters(usflowt.replace(cable_moment_max=5.0e7))
    assert kept["cable_moment_max"] == 5.0e7 and not any("exceeds what the cable" in w for w in r2.warnings)
    cable_on = variants.resolve(asked, "cable")
    assert cable_on["cable_moment_max"] == r.cable_authority
    std = {}
    for name, params in (("capped", cable_on), ("wound up", cable_on.replace(cable_moment_max=1.0e9)),
                         ("baseline", variants.resolve(usflowt, "baseline"))):
        ts = simulator.simulate_case(params, 18.0, 1, 500.0, 0.01, output_every=10)
        std[name] = float(np.std(ts.window(200.0)["platform_pitch"]))
    assert std["capped"] < 0.2 * std["wound up"], std
    assert std["wound up"] > std["baseline"] > m.radians(1.0)


# ------------------------------------------------------------------------ ballast
def test_ballast_settling_time_met_on_its_model(usflowt):
    """The law's ballast block closed around the quasi-static heel phi = phi_d + M_b / k_t:
    after a thrust step (phi_d), the heel stays within 2 % of the step after the requested time."""
    ps, r = tune_parameters(usflowt)
    requested = usflowt["ballast_settling_time"]
    assert r.ballast.settling_time == pytest.approx(requested, rel=1e-9)
    assert ballast_settling_time(r.ballast.integral_gain / usflowt["pitch_stiffness"],
                                 usflowt["ballast_average_time_constant"]) == pytest.approx(requested, rel=1e-9)
    ps = ps.replace(ballast_moment_max=1e13, ballast_moment_rate_max=1e13)
    rec = ps.record()
    dt, phi_d, k_t = 0.5, 0.05, usflowt["pitch_stiffness"]
    state = new_state()
    ballast.initialise(rec, state, dt, 0.0)
    moment, heel = 0.0, []
    for _ in range(int(3000 / dt)):
        phi = phi_d + moment / k_t
        heel.append(phi)
        moment, _ = ballast.step(rec, state, dt, phi)
    heel = np.array(heel)
    outside = np.flatnonzero(np.abs(heel) > 0.02 * phi_d)
    t_settle = (outside[-1] + 1) * dt
    assert abs(t_settle - requested) <= 3.0  # one-sample delays of the discrete loop
    assert abs(heel[-1]) < 1e-3 * phi_d


def test_ballast_request_faster_than_the_average_allows():
    with pytest.raises(TuningError, match=r"ballast_settling_time 600 s is faster than .*\(fastest 674\.1 s within 2 %\)"):
        tune_ballast(2.2e9, 120.0, 600.0)
    b = tune_ballast(2.2e9, 120.0, 3000.0)
    assert b.damping > 1.0 and b.settling_time == pytest.approx(3000.0, rel=1e-9)


# ------------------------------------------------------------------ output files
def test_tuned_file_is_complete_and_runs_in_the_law(tuned, tmp_path):
    ps, r = tuned[("scheduled", "dual")]
    path = tmp_path / "tuned.yaml"
    ps.write(path, header="test")
    again = load(path)
    for name in ("schedule_pitch", "kp", "ki", "kc_pitch", "kc_torque"):
        assert again[name] == ps[name]
        assert len(again[name]) == len(r) <= 128
    assert again["pitch_compensation"] and again["torque_compensation"]
    assert again["pi_mode"] == "scheduled" and again["compensation"] == "dual"
    c = Controller(again)
    speed = r.points.generator_speed
    for k in range(5):
        out = c.step(time=0.02 * k, dt=0.02, generator_speed=speed * 1.01, rotor_speed=speed / 50 * 1.01,
                     blade_pitch=r.pitch[10], generator_torque=r.torque_rated, hub_wind_speed=16.0,
                     platform_pitch_rate=0.001)
        assert out["fault"] == 0
    assert out["pitch_command"] > r.pitch[10]  # overspeed pitches to feather: the gains' sign is right


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_schedules_equal_what_tuning_produces(name):
    """params/*.yaml schedule blocks are regenerated by `discon-py tune --update-schedule`."""
    ps = load(PARAMS / f"{name}.yaml")
    tuned_ps, _ = tune_parameters(ps)
    for key in ("schedule_pitch", "kp", "ki", "kc_pitch", "kc_torque"):
        np.testing.assert_allclose(ps[key], tuned_ps[key], rtol=1e-9, atol=0, err_msg=f"{name}: {key}")
    if ps["peak_shaving"]:
        for key in ("peak_shaving_wind_speeds", "peak_shaving_pitch_min"):
            np.testing.assert_allclose(ps[key], tuned_ps[key], rtol=1e-9, atol=1e-12, err_msg=f"{name}: {key}")
    if ps["wind_estimator"] == "extended_kalman":
        for key in ("pole_wind_speeds", "poles"):
            np.testing.assert_allclose(ps[key], tuned_ps[key], rtol=1e-9, atol=0, err_msg=f"{name}: {key}")


def test_update_schedule_in_place_keeps_every_other_line(tmp_path):
    src = (PARAMS / "usflowt.yaml").read_text()
    text = src.replace("../src/", str(PARAMS.parent / "src") + "/")
    path = tmp_path / "u.yaml"
    text = text.replace("    kc_pitch: [0.0]", "    kc_pitch:   # a value on the next line\n      [0.0]", 1)
    path.write_text(text)
    ps = load(path)
    tuned_ps, _ = tune_parameters(ps, omega_pi=0.25)
    write_schedule_in_place(path, tuned_ps.values, "test")
    new = path.read_text()
    assert load(path)["kp"] == tuned_ps["kp"]

    def outside_schedule(t):
        lines = t.splitlines()
        i = lines.index("  schedule:")
        j = next(k for k in range(i + 1, len(lines)) if not lines[k].startswith("    "))
        return lines[:i + 1] + [s for s in lines[i + 1:j] if "input_filter_frequency" in s] + lines[j:]

    assert outside_schedule(new) == outside_schedule(text)
    assert "generated by discon-py tune" in new
    write_schedule_in_place(path, tuned_ps.values, "test")
    assert path.read_text() == new  # idempotent


def test_cli_writes_file_report_and_figures(usflowt, tmp_path):
    out = tmp_path / "t" / "tuned.yaml"
    rc = cli.main(["tune", str(PARAMS / "usflowt.yaml"), "-o", str(out), "--plots", str(tmp_path / "fig"),
                   "--pi-mode", "scheduled", "--compensation", "dual"])
    assert rc == 0
    ps = load(out)
    assert ps["pi_mode"] == "scheduled" and ps["torque_compensation"]
    report = (tmp_path / "t" / "tuned.tuning.md").read_text()
    rows = [line for line in report.splitlines() if line.startswith("| 1") or line.startswith("| 2")]
    assert len(rows) == len(ps["kp"])
    assert "NMPZ comp." in report and "m_tau" in report and "![pi_gains]" in report
    for fig in ("pi_gains.png", "dual_compensation.png"):
        data = (tmp_path / "fig" / fig).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20000


def test_cli_needs_an_output(capsys):
    assert cli.main(["tune", str(PARAMS / "usflowt.yaml")]) == 2
    assert "give -o TUNED.yaml" in capsys.readouterr().err


def test_finite_difference_variant_gives_the_same_gains(usflowt):
    _, a = tune_parameters(usflowt)
    _, f = tune_parameters(usflowt, derivative_method="finite_difference")
    np.testing.assert_allclose(f.kp, a.kp, rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(f.ki, a.ki, rtol=1e-6)


# ---------------------------------------------------------------------- ROSCO
def _rosco_examples() -> Path:
    return rosco_root() / "Examples"


def _discon_in(path: Path) -> dict[str, list[str]]:
    out = {}
    for line in path.read_text().splitlines():
        if "!" in line:
            value, comment = line.split("!", 1)
            if comment.split():
                out[comment.split()[0]] = value.split()
    return out


def _elastodyn(path: Path, key: str) -> float:
    for line in path.read_text().splitlines():
        parts = line.split()
        if len(parts) > 1 and parts[1] == key:
            return float(parts[0])
    raise KeyError(key)


@pytest.fixture(scope="module")
def rosco_nrel5mw():
    ex = _rosco_examples()
    d = _discon_in(ex / "Test_Cases/NREL-5MW/DISCON.IN")
    tune = yaml.safe_load((ex / "Tune_Cases/NREL5MW.yaml").read_text())
    ed = ex / "Test_Cases/NREL-5MW/NRELOffshrBsline5MW_Onshore_ElastoDyn.dat"
    perf = read_performance_table(ex / "Test_Cases/NREL-5MW/Cp_Ct_Cq.NREL5MW.txt")
    return d, tune, ed, perf


def _rosco_model(rosco_nrel5mw, gradient: str):
    """ROSCO's simpler model: rotor only, ROSCO's operating points and its wind-speed fit.

    Facts of ROSCO's tuning (rosco 2.10.6 toolbox, NREL 5 MW case): J = rotor inertia +
    N_g^2 generator inertia; PC_GS_n + 1 speeds from v_rated to v_max, rated excluded;
    TSR = omega_rated R / v; Cp_op = Cp(min pitch, TSR_rated) (TSR / TSR_rated)^3 (constant
    aerodynamic power at rated speed); the steady pitch on the feathering side of the slice;
    A = (1/J) dtau/domega_r + P_rated / (J omega_r^2) (VS_ConstPower = 1: constant power with the
    electrical rated power); B = (N_g/J) dtau/dbeta; A and B replaced by their least-squares lines
    in wind speed before eq:pi_gains.
    """
    d, tune, ed, perf = rosco_nrel5mw
    tp, cp_ = tune["turbine_params"], tune["controller_params"]
    n = int(d["PC_GS_n"][0])
    n_g = float(d["WE_GearboxRatio"][0])
    rho = float(d["WE_RhoAir"][0])
    R = _elastodyn(ed, "TipRad")
    J = float(tp["rotor_inertia"]) + n_g ** 2 * _elastodyn(ed, "GenIner")
    w = float(tp["rated_rotor_speed"])
    P = float(tp["rated_power"])
    min_pitch = float(d["PC_MinPit"][0])
    surfaces = RotorSurfaces(perf)
    assert min_pitch == perf.pitch[np.unravel_index(np.argmax(perf.cp), perf.cp.shape)[1]]  # ROSCO: Cp-optimal
    aero = RotorAerodynamics(surfaces, R, rho)
    v = np.linspace(float(tp["v_rated"]), float(tp["v_max"]), n + 1)[1:]
    tsr, tsr_rated = w * R / v, w * R / float(tp["v_rated"])
    cp_op = surfaces.cp(tsr_rated, min_pitch) * (tsr / tsr_rated) ** 3
    q = 0.5 * rho * math.pi * R ** 2
    if gradient == "analytic":  # our steady pitch: the root of the spline slice
        beta = steady_pitch(aero, w, v, cp_op * q * v ** 3 / w, min_pitch, float(d["PC_MaxPit"][0]))
    else:  # ROSCO's: the slice sampled at the table pitches, linear between them, from its maximum on
        beta = np.empty_like(v)
        for i in range(v.size):
            cp_slice = surfaces.cp(tsr[i], perf.pitch)
            j = int(np.argmax(cp_slice))
            beta[i] = max(min_pitch, np.interp(cp_op[i], cp_slice[j:][::-1], perf.pitch[j:][::-1]))
    if gradient == "analytic":
        p = aero.partials(np.full_like(v, w), v, beta)
        dtau_domega, dtau_dbeta = p.dtorque_domega, p.dtorque_dbeta
    else:  # ROSCO's: np.gradient of the table per index / grid step, interpolated by a bicubic spline
        g_tsr, g_pitch = np.gradient(perf.cp)
        cp_l = BicubicSurface(perf.tsr, perf.pitch, g_tsr / np.diff(perf.tsr)[0])(tsr, beta)
        cp_b = BicubicSurface(perf.tsr, perf.pitch, g_pitch / np.diff(perf.pitch)[0])(tsr, beta)
        dtau_domega = q * R * v ** 2 / tsr ** 2 * (cp_l * tsr - cp_op) * R / v
        dtau_dbeta = q * R * v ** 2 / tsr * cp_b
    a = dtau_domega / J + P / (J * w * w)
    b = n_g * dtau_dbeta / J
    a_fit = np.polyval(np.polyfit(v, a, 1), v)
    b_fit = np.polyval(np.polyfit(v, b, 1), v)
    kp, ki = pi_gains(a_fit, b_fit, float(cp_["omega_pc"]), float(cp_["zeta_pc"]))
    return beta, kp, ki


def test_against_rosco_with_rosco_derivatives(rosco_nrel5mw):
    """With ROSCO's derivative method the same model reproduces PC_GS_angles/KP/KI of the shipped
    NREL 5 MW DISCON.IN (omega_pc 0.6, zeta_pc 0.7 from Tune_Cases/NREL5MW.yaml) to the 4
    significant digits the file prints: the operating points, eq:pi_gains and the sign
    convention agree with ROSCO."""
    d = rosco_nrel5mw[0]
    beta, kp, ki = _rosco_model(rosco_nrel5mw, gradient="rosco")
    np.testing.assert_allclose(beta, np.array(d["PC_GS_angles"], float), atol=5e-4)
    np.testing.assert_allclose(kp, np.array(d["PC_GS_KP"], float), rtol=5e-4)
    np.testing.assert_allclose(ki, np.array(d["PC_GS_KI"], float), rtol=5e-4)


def test_against_rosco_with_analytic_derivatives(rosco_nrel5mw):
    """Our analytic derivatives of the interpolant and our steady pitch in ROSCO's model: k_i
    within 0.3 %, k_p within 2 % of the shipped DISCON.IN.  The systematic difference is the derivative method: ROSCO
    differentiates the Cp table with np.gradient (central differences over its 0.5 TSR and 1 deg
    steps, one-sided at the edges) and interpolates that gradient table, we differentiate the
    spline itself.  The TSR derivative enters k_p through (A + 2 zeta omega): A is negative and
    grows with wind speed, so the small relative difference in dCp/dTSR is amplified at high wind
    (measured: 0.05 % at 11.9 m/s growing to 1.6 % at 25 m/s); k_i depends on dCp/dbeta alone
    and stays within 0.16 %.  The steady pitch differs by < 1e-3 rad because ROSCO interpolates
    the slice linearly between table pitches, we solve the spline (with ROSCO's two choices the
    previous test agrees to the printed digits)."""
    d = rosco_nrel5mw[0]
    beta, kp, ki = _rosco_model(rosco_nrel5mw, gradient="analytic")
    KP, KI = np.array(d["PC_GS_KP"], float), np.array(d["PC_GS_KI"], float)
    np.testing.assert_allclose(beta, np.array(d["PC_GS_angles"], float), atol=1e-3)
    np.testing.assert_allclose(ki, KI, rtol=3e-3)
    np.testing.assert_allclose(kp, KP, rtol=2e-2)
    dev = np.abs(kp / KP - 1.0)
    assert dev[-1] > dev[0]  # the explained trend: the deviation grows with wind speed


# ---------------------------------------------------------------- properties, options
_MODEL_CACHE: dict = {}


def _usflowt_model():
    if not _MODEL_CACHE:
        _, r = tune_parameters(load(PARAMS / "usflowt.yaml"))
        _MODEL_CACHE["r"] = r
    return _MODEL_CACHE["r"]


@settings(max_examples=40, deadline=None)
@given(st.floats(0.02, 3.0), st.floats(0.2, 3.0))
def test_pi_gains_place_any_design_pair(omega_pi, zeta_pi):
    """eq:pi_gains for any (omega_pi, zeta_pi): the law-convention closed loop has them, to 1e-9."""
    r = _usflowt_model()
    kp, ki = pi_gains(r.model.rotor_a, r.model.rotor_b_pitch, omega_pi, zeta_pi)
    A, B = r.model.A, r.model.B
    for k in (0, 30, len(r) - 1):
        A2 = A[k][np.ix_([THETA, OMEGA_G], [THETA, OMEGA_G])] + \
            B[k][[THETA, OMEGA_G], PITCH][:, None] @ np.array([[-ki[k], -kp[k]]])
        lam = np.linalg.eigvals(A2)
        w = math.sqrt(np.real(lam[0] * lam[1]))
        assert w == pytest.approx(omega_pi, rel=1e-9)
        assert -np.real(lam[0] + lam[1]) / (2 * w) == pytest.approx(zeta_pi, rel=1e-9)


def test_speed_filter_option(usflowt):
    kept, r = tune_parameters(usflowt, pi_mode="scheduled")
    assert kept["speed_filter_frequency"] == usflowt["speed_filter_frequency"]
    assert r.speed_filter_recommended == pytest.approx(usflowt["speed_filter_frequency_ratio"] * 0.5)
    changed, _ = tune_parameters(usflowt, pi_mode="scheduled", speed_filter=True)
    assert changed["speed_filter_frequency"] == pytest.approx(r.speed_filter_recommended, rel=1e-15)


# ------------------------------------------------------- the platform_damping rule (issue 14)
def test_closed_loop_matrix_without_filters_is_the_papers_model():
    """With no filters, constant torque and no compensation, the closed loop is eq:ss_model with
    beta = -k_p omega - k_i theta: the same eigenvalues as A + B(:,beta) [-k_i, -k_p, 0, 0]."""
    import numpy as np

    from discon_py.params.parameter_file import load
    from discon_py.tuning.gains import tune_parameters
    from discon_py.tuning.linear_model import closed_loop_matrix
    _, r = tune_parameters(load("params/iea15mw_volturnus.yaml").replace(stability_rule="none"))
    for i in (0, 20, 59):
        M = closed_loop_matrix(r.model, i, r.kp[i], r.ki[i], speed_filter=(1, 0.0, 0.7))
        A = r.model.A[i] + np.outer(r.model.B[i][:, 1], [-r.ki[i], -r.kp[i], 0.0, 0.0])
        ev_paper = np.sort_complex(np.linalg.eigvals(A))
        ev = np.linalg.eigvals(M)
        # the extra high-pass / low-pass states are decoupled (zero gains): their poles are at 0
        ev = np.sort_complex(ev[np.abs(ev) > 1e-12])
        assert np.allclose(ev, ev_paper, atol=1e-9)


def test_platform_damping_rule_stabilises_every_study_controller_on_volturnus():
    """On VolturnUS-S the paper's rules give a platform mode with negative damping (the issue-14 failures);
    with tuning.stability_rule = platform_damping every PI mode and compensation reaches the target
    (or omega_pi_floor) and the pitch compensation takes ROSCO's sign (m_beta < 0)."""
    import numpy as np

    from discon_py.params.parameter_file import load
    from discon_py.tuning.gains import tune_parameters
    ps = load("params/iea15mw_volturnus.yaml")
    for pi_mode in ("baseline", "detuned", "scheduled"):
        for comp in ("none", "pitch", "torque", "dual"):
            _, r = tune_parameters(ps, pi_mode=pi_mode, compensation=comp, m_beta=0.5)
            d = r.damping_rule
            assert d.damping_before.min() < 0.0  # the paper's gains: unstable somewhere
            assert d.damping.min() >= r.values["platform_damping_min"] - 1e-9 or np.all(
                r.omega_pi[d.damping < r.values["platform_damping_min"]] <= 1.06 * r.values["omega_pi_floor"])
            if comp in ("pitch", "dual"):
                assert np.all(r.m_beta <= 0.0)
                lp = r.values["rate_lowpass_frequency"]
                assert r.values["platform_rate_lpf_frequency"] == pytest.approx(
                    r.model.platform.natural_frequency if lp is None else lp)
