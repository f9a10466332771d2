"""The reduced-order floating plant: dynamics, actuators, aerodynamics, tower-base moment, RK4 accuracy."""
from __future__ import annotations

import math

import numpy as np
import pytest

from discon_py.aero.surfaces import RotorAerodynamics, RotorSurfaces
from discon_py.params.parameter_file import load
from discon_py.sim import plant as pm
from discon_py.sim.plant import N_COMMANDS, N_STATES, Plant, Q, U, X


@pytest.fixture(scope="module")
def ps():
    return load("params/usflowt.yaml")


@pytest.fixture(scope="module")
def usflowt(ps):
    return Plant.from_parameters(ps)


def _without_aero(p: Plant) -> Plant:
    """Thrust and torque off (air density 0): the rotor is parked aerodynamically."""
    other = p.copy()
    other.q[Q.air_density] = 0.0
    return other


def _run(p, x, u, h, n, wind_time=None, wind_speed=None, t0=0.0, record=None):
    wt = np.array([0.0, 1e9]) if wind_time is None else wind_time
    wv = np.array([0.0, 0.0]) if wind_speed is None else wind_speed
    inv = pm.uniform_inverse_step(wt)
    work = np.zeros((5, N_STATES))
    out = [] if record is not None else None
    for k in range(n):
        pm.rk4_step(p.q, *p.surfaces, x, t0 + k * h, h, wt, wv, inv, u, work)
        if out is not None:
            out.append(np.copy(x[record]))
    return np.array(out) if out is not None else x


# ------------------------------------------------------------ platform decay
def test_free_decay_at_configured_frequency_and_damping(ps, usflowt):
    """Aerodynamics and quadratic damping off: eq:ptfm is a linear oscillator with
    omega_n = sqrt(k_t/J_t), zeta = D_t/(2 sqrt(k_t J_t))."""
    p = _without_aero(usflowt)
    p.q[Q.pitch_quadratic_damping] = 0.0
    J, D, k = ps["pitch_inertia"], ps["pitch_damping"], ps["pitch_stiffness"]
    omega_n = math.sqrt(k / J)
    zeta = D / (2.0 * math.sqrt(k * J))
    assert 2 * math.pi / omega_n == pytest.approx(27.0, rel=0.01) and zeta == pytest.approx(0.03, rel=0.01)
    x = np.zeros(N_STATES)
    x[X.platform_pitch] = 0.05
    h = 0.05
    phi = _run(p, x, np.zeros(N_COMMANDS), h, 6000, record=X.platform_pitch)  # 300 s
    t = h * np.arange(1, phi.size + 1)
    # period from upward zero crossings (linear interpolation)
    s = np.flatnonzero((phi[:-1] < 0.0) & (phi[1:] >= 0.0))
    crossings = t[s] - phi[s] * h / (phi[s + 1] - phi[s])
    period = np.mean(np.diff(crossings))
    omega_d = omega_n * math.sqrt(1.0 - zeta ** 2)
    assert period == pytest.approx(2.0 * math.pi / omega_d, rel=1e-4)
    # damping from the logarithmic decrement of successive maxima
    m = np.flatnonzero((phi[1:-1] > phi[:-2]) & (phi[1:-1] > phi[2:])) + 1
    delta = np.mean(np.log(phi[m[:-1]] / phi[m[1:]]))
    zeta_measured = delta / math.sqrt(4.0 * math.pi ** 2 + delta ** 2)
    assert zeta_measured == pytest.approx(zeta, rel=1e-3)


def test_undamped_oscillator_conserves_energy(usflowt):
    p = _without_aero(usflowt)
    p.q[Q.pitch_damping] = 0.0
    p.q[Q.pitch_quadratic_damping] = 0.0
    J, k = p.q[Q.pitch_inertia], p.q[Q.pitch_stiffness]
    x = np.zeros(N_STATES)
    x[X.platform_pitch] = 0.05
    e0 = 0.5 * k * 0.05 ** 2
    x = _run(p, x, np.zeros(N_COMMANDS), 0.05, 6000)
    e1 = 0.5 * J * x[X.platform_pitch_rate] ** 2 + 0.5 * k * x[X.platform_pitch] ** 2
    assert abs(e1 - e0) / e0 < 1e-6


def test_quadratic_damping_dissipates_more_at_large_amplitude(usflowt):
    base = _without_aero(usflowt)
    base.q[Q.pitch_quadratic_damping] = 0.0
    quad = _without_aero(usflowt)
    quad.q[Q.pitch_quadratic_damping] = 3.7e10
    peaks = []
    for p in (base, quad):
        x = np.zeros(N_STATES)
        x[X.platform_pitch] = 0.1
        phi = _run(p, x, np.zeros(N_COMMANDS), 0.05, 600, record=X.platform_pitch)  # ~1 period
        peaks.append(phi[200:].max())
    assert peaks[1] < peaks[0] < 0.1


def test_rotor_decelerates_by_generator_torque_alone(ps, usflowt):
    """Aero off, constant generator torque: J omega' = -N_g tau_g with J = J_r + N_g^2 J_g (eq:rotor)."""
    p = _without_aero(usflowt)
    x = np.zeros(N_STATES)
    x[X.rotor_speed] = 1.0
    x[X.generator_torque] = 1.0e5
    u = np.zeros(N_COMMANDS)
    u[U.torque_command] = 1.0e5
    x = _run(p, x, u, 0.01, 1000)
    J = ps["rotor_inertia"] + ps["gearbox_ratio"] ** 2 * ps["generator_inertia"]
    assert x[X.rotor_speed] == pytest.approx(1.0 - ps["gearbox_ratio"] * 1.0e5 * 10.0 / J, rel=1e-12)
    # and it stops at zero instead of turning backwards
    x = _run(p, x, u, 0.01, 30000)
    assert x[X.rotor_speed] == 0.0


# ------------------------------------------------------------ aerodynamics
def test_aero_matches_the_tuning_surfaces_inside_the_table(ps, usflowt):
    aero = RotorAerodynamics(RotorSurfaces(ps.rotor_performance()), ps["rotor_radius"], ps["air_density"])
    rng = np.random.default_rng(3)
    for _ in range(50):
        v = rng.uniform(8.0, 25.0)
        omega = rng.uniform(0.5, 1.2)
        if not 3.0 < omega * ps["rotor_radius"] / v < 14.7:
            continue
        beta = rng.uniform(math.radians(-0.9), math.radians(24.7))
        tau, thrust = usflowt.aero(omega, v, beta)
        assert tau == pytest.approx(float(aero.torque(omega, v, beta)), rel=1e-11, abs=1e-3)
        assert thrust == pytest.approx(float(aero.thrust(omega, v, beta)), rel=1e-11, abs=1e-3)


def test_surfaces_extend_continuously_and_are_bounded_outside_the_table(usflowt):
    p = usflowt
    edge = p.pitch[-1]
    for lam in (4.0, 8.0, 12.0):
        inside = pm.surface_pair(p.q, *p.surfaces, lam, edge - 1e-9)
        outside = pm.surface_pair(p.q, *p.surfaces, lam, edge + 1e-9)
        np.testing.assert_allclose(inside, outside, atol=1e-7)
        # slope continuity: one-sided differences agree
        d_in = (np.array(pm.surface_pair(p.q, *p.surfaces, lam, edge)) -
                np.array(pm.surface_pair(p.q, *p.surfaces, lam, edge - 1e-5))) / 1e-5
        d_out = (np.array(pm.surface_pair(p.q, *p.surfaces, lam, edge + 1e-5)) -
                 np.array(pm.surface_pair(p.q, *p.surfaces, lam, edge))) / 1e-5
        np.testing.assert_allclose(d_in, d_out, rtol=1e-3, atol=1e-4)
        # held beyond the extension band
        far = pm.surface_pair(p.q, *p.surfaces, lam, math.radians(90.0))
        band = pm.surface_pair(p.q, *p.surfaces, lam, edge + pm.PITCH_EXTENSION)
        assert far == band
        assert far[0] < inside[0]  # Cp keeps falling with pitch past the table


# ------------------------------------------------------------ actuators
def test_pitch_actuator_small_step_is_second_order(ps, usflowt):
    x = np.zeros(N_STATES)
    u = np.zeros(N_COMMANDS)
    u[U.pitch_command] = 0.005  # small: the rate limit stays inactive
    beta = _run(_without_aero(usflowt), x, u, 0.001, 3000, record=X.blade_pitch)
    zeta = ps["pitch_actuator_damping"]
    overshoot = beta.max() / 0.005 - 1.0
    assert overshoot == pytest.approx(math.exp(-zeta * math.pi / math.sqrt(1 - zeta ** 2)), rel=1e-3)
    t_peak = (np.argmax(beta) + 1) * 0.001
    omega = ps["pitch_actuator_frequency"]
    assert t_peak == pytest.approx(math.pi / (omega * math.sqrt(1 - zeta ** 2)), abs=2e-3)


def test_pitch_actuator_rate_and_position_limits(ps, usflowt):
    x = np.zeros(N_STATES)
    u = np.zeros(N_COMMANDS)
    u[U.pitch_command] = 3.0  # far beyond pitch_max
    beta = _run(_without_aero(usflowt), x, u, 0.01, 2000, record=X.blade_pitch)
    rate = np.diff(beta) / 0.01
    assert rate.max() <= ps["pitch_rate_max"] * (1 + 1e-12)
    assert rate.max() == pytest.approx(ps["pitch_rate_max"], rel=1e-9)
    assert beta.max() == ps["pitch_max"]
    assert x[X.blade_pitch_rate] == 0.0  # no wind-up against the stop


def test_torque_lag_time_constant(ps, usflowt):
    x = np.zeros(N_STATES)
    u = np.zeros(N_COMMANDS)
    u[U.torque_command] = 1.0
    T = ps["torque_time_constant"]
    x = _run(_without_aero(usflowt), x, u, T / 100, 100)
    assert x[X.generator_torque] == pytest.approx(1.0 - math.exp(-1.0), rel=1e-8)


def test_ballast_rate_limit_and_authority(ps, usflowt):
    x = np.zeros(N_STATES)
    u = np.zeros(N_COMMANDS)
    u[U.ballast_moment_command] = -10 * ps["ballast_moment_max"]
    m = _run(_without_aero(usflowt), x, u, 1.0, 1000, record=X.ballast_moment)
    rate = np.diff(m)
    assert rate.min() == pytest.approx(-ps["ballast_moment_rate_max"], rel=1e-9)
    assert m.min() >= -ps["ballast_moment_max"]  # the lag approaches the authority from inside
    assert m.min() == pytest.approx(-ps["ballast_moment_max"], rel=1e-5)


def test_cable_moment_of_length_changes_and_lag(ps, usflowt):
    c = ps["cable_moment_per_length"]
    n = ps["cable_count"]
    az = ps["cable_first_azimuth"] + 2 * math.pi * np.arange(n) / n
    dl = np.array([0.3, -0.2, 0.1])
    assert usflowt.cable_moment(dl) == pytest.approx(float(np.sum(c * np.cos(az) * dl)), rel=1e-14)
    x = np.zeros(N_STATES)
    u = np.zeros(N_COMMANDS)
    u[U.cable_moment_command] = 1.0e7
    T = ps["cable_time_constant"]
    x = _run(_without_aero(usflowt), x, u, T / 100, 100)
    assert x[X.cable_moment] == pytest.approx(1.0e7 * (1.0 - math.exp(-1.0)), rel=1e-8)


# ------------------------------------------------------------ tower-base moment
def test_tower_base_moment_formula(ps, usflowt):
    """Static thrust + gravity, and the d'Alembert inertia summed over tower stations here."""
    z_h, z_b = ps["hub_height"], ps["tower_base_height"]
    L = z_h - z_b
    z_rc = z_h - ps["thrust_lever"]
    g = pm.GRAVITY
    x = usflowt.equilibrium(16.0).state()
    u = np.zeros(N_COMMANDS)
    y = usflowt.outputs(x, 16.0, u)
    phi = x[X.platform_pitch]
    static = y["thrust"] * L + g * phi * (ps["rna_mass"] * L + ps["tower_mass"] * L / 2)
    assert y["platform_pitch_acceleration"] == pytest.approx(0.0, abs=1e-12)
    assert y["tower_base_moment"] == pytest.approx(static, rel=1e-12)
    # out of equilibrium: inertia of the RNA and of the tower stations accelerating about z_rc
    x[X.platform_pitch] += 0.02
    y = usflowt.outputs(x, 16.0, u)
    a = y["platform_pitch_acceleration"]
    assert a == pytest.approx(-ps["pitch_stiffness"] * 0.02 / ps["pitch_inertia"], rel=1e-9)
    z = np.linspace(z_b, z_h, 20001)
    per_m = ps["tower_mass"] / L
    inertia = ps["rna_mass"] * (z_h - z_rc) * a * L + np.trapezoid(per_m * (z - z_rc) * a * (z - z_b), z)
    gravity = g * x[X.platform_pitch] * (ps["rna_mass"] * L + np.trapezoid(per_m * (z - z_b), z))
    assert y["tower_base_moment"] == pytest.approx(y["thrust"] * L + gravity - inertia, rel=1e-9)


# ------------------------------------------------------------ steady states
@pytest.mark.parametrize("v", [6.0, 9.0, 12.0, 18.0, 24.0])
def test_equilibrium_is_a_fixed_point(ps, usflowt, v):
    s = usflowt.equilibrium(v)
    dx = usflowt.derivatives(s.state(), v, s.commands())
    assert abs(dx[X.rotor_speed]) < 1e-10 * s.rotor_speed
    assert abs(dx[X.platform_pitch_rate]) < 1e-12
    if v > ps["rated_wind_speed"]:
        assert s.region == 3 and s.rotor_speed == ps["rated_rotor_speed"]
    else:
        assert s.region == 2 and s.blade_pitch == ps["pitch_min"]
        assert ps["gearbox_ratio"] * s.generator_torque == pytest.approx(s.aero_torque, rel=1e-9)


def test_equilibrium_pitch_matches_operating_points(ps, usflowt):
    from discon_py.tuning.operating_points import find_operating_points
    pts = find_operating_points(ps.values, RotorSurfaces(ps.rotor_performance()), wind_speeds=[12.0, 16.0, 20.0, 24.0])
    for v, beta in zip(pts.wind_speed, pts.pitch):
        assert usflowt.equilibrium(v).blade_pitch == pytest.approx(beta, abs=1e-9)


# ------------------------------------------------------------ RK4 accuracy
def _open_loop_final(usflowt, h, t_end=40.0):
    """Open loop from a perturbed 16 m/s equilibrium, smooth wind sampled every 0.2 s.
    The quadratic damping phi'|phi'| is switched off: its kink at phi' = 0 is not smooth enough
    for a clean fourth-order error ratio."""
    usflowt = usflowt.copy()
    usflowt.q[Q.pitch_quadratic_damping] = 0.0
    s = usflowt.equilibrium(16.0)
    x = s.state()
    x[X.rotor_speed] *= 1.05
    x[X.platform_pitch] += 0.02
    u = s.commands()
    u[U.pitch_command] += 0.01
    u[U.ballast_moment_command] = -2.0e7
    u[U.cable_moment_command] = 1.0e7
    wt = np.arange(0.0, t_end + 1.0, 0.2)
    wv = 16.0 + 1.5 * np.sin(2 * math.pi * 0.05 * wt) + 0.5 * np.sin(2 * math.pi * 0.31 * wt)
    return _run(usflowt, x, u, h, int(round(t_end / h)), wt, wv)


def test_rk4_step_halving_is_fourth_order(usflowt):
    ref = _open_loop_final(usflowt, 0.2 / 64)
    errors = []
    for h in (0.05, 0.025, 0.0125):
        x = _open_loop_final(usflowt, h)
        errors.append(abs(x[X.rotor_speed] - ref[X.rotor_speed]) / ref[X.rotor_speed]
                      + abs(x[X.platform_pitch] - ref[X.platform_pitch]))
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all((orders > 3.6) & (orders < 4.4)), orders
    assert errors[-1] < 1e-7


def test_platform_actuator_moments_enter_eq_ptfm_as_tau_p(ps, usflowt):
    """Aero off, constant ballast and cable moments: the platform settles at phi = (M_b + M_c) / k_t."""
    p = _without_aero(usflowt)
    x = np.zeros(N_STATES)
    u = np.zeros(N_COMMANDS)
    u[U.ballast_moment_command] = 4.0e7
    u[U.cable_moment_command] = -1.0e7
    x = _run(p, x, u, 0.5, 8000)  # 4000 s: ballast lag and platform decay long settled
    assert x[X.platform_pitch] == pytest.approx(3.0e7 / ps["pitch_stiffness"], rel=1e-6)


def test_small_motion_follows_the_linear_model_of_eq_ss_model(ps, usflowt):
    """Open loop (pitch and torque held) from a 16 m/s equilibrium with a small platform offset: the
    nonlinear plant follows the linearisation in (omega_r, phi, phi_dot) built here from the analytic
    partials of the tuning surfaces, with the relative wind v - h_t phi_dot (aerodynamic damping
    h_t^2 dF/dv, coupling -h_t dtau/dv)."""
    v = 16.0
    s = usflowt.equilibrium(v)
    aero = RotorAerodynamics(RotorSurfaces(ps.rotor_performance()), ps["rotor_radius"], ps["air_density"])
    d = aero.partials(s.rotor_speed, v, s.blade_pitch)
    J = ps["rotor_inertia"] + ps["gearbox_ratio"] ** 2 * ps["generator_inertia"]
    Jt, Dt, kt, ht = ps["pitch_inertia"], ps["pitch_damping"], ps["pitch_stiffness"], ps["thrust_lever"]
    A = np.array([
        [float(d.dtorque_domega) / J, 0.0, -ht * float(d.dtorque_dv) / J],
        [0.0, 0.0, 1.0],
        [ht * float(d.dthrust_domega) / Jt, -kt / Jt, -(Dt + ht ** 2 * float(d.dthrust_dv)) / Jt],
    ])
    x0 = np.array([0.0, 0.002, 0.0])
    lam, V = np.linalg.eig(A)
    c = np.linalg.solve(V, x0)
    h = 0.05
    t = h * np.arange(1, 2001)
    linear = np.real((V[None, :, :] * (c * np.exp(lam[None, :] * t[:, None]))[:, None, :]).sum(axis=2))
    x = s.state()
    x[X.platform_pitch] += 0.002
    out = _run(usflowt, x, s.commands(), h, t.size, np.array([0.0, 1e9]), np.array([v, v]),
               record=slice(0, 3))
    phi = out[:, X.platform_pitch] - s.platform_pitch
    assert np.max(np.abs(phi - linear[:, 1])) < 0.01 * 0.002
    omega = out[:, X.rotor_speed] - s.rotor_speed
    assert np.max(np.abs(omega - linear[:, 0])) < 0.02 * np.max(np.abs(linear[:, 0]))
    # the aerodynamic damping at held pitch is positive and larger than the structural one
    zeta_total = -np.real(lam[np.argmax(np.abs(np.imag(lam)))]) / np.abs(lam[np.argmax(np.abs(np.imag(lam)))])
    assert zeta_total > 2 * Dt / (2 * math.sqrt(kt * Jt))
