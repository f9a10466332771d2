"""The reduced-order floating plant: dynamics, actuators, aerodynamics, tower-base moment, RK4 accuracy."""
from __future__ import annotations

import math

import numpy as np
import pytest

from discon_py.aero.surfaces import RotorAerodynamics, RotorSurfaces
from discon_py.params.parameter_file import load
from discon_py.plant import dynamics, frame, integrator, line_loads, rotor_aerodynamics, sampling
from discon_py.plant.actuators import ballast_lever
from discon_py.plant.frame import GRAVITY
from discon_py.plant.layout import N_COMMANDS, N_STATES, Q, U, X
from discon_py.plant.model import Plant
from discon_py.plant.mooring import CableLines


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


def _linear_lines(p: Plant) -> Plant:
    """The cable lines replaced by their linear stiffness at rest (EA = 0: the lines carry no tension;
    the hydrostatic term takes the total k_t): eq:ptfm as a linear oscillator."""
    other = p.copy()
    other.q[Q.pitch_stiffness] = p.pitch_stiffness_at(0.0)
    other.q[Q.cable_axial_stiffness] = 0.0
    other.q[Q.cable_rest_moment] = 0.0
    return other


def _line_energy(p: Plant, x) -> float:
    """Elastic energy of the taut lines, sum_i EA (l_i - L_i)^2 / (2 L_i) [J] (no line at its cap)."""
    lines = CableLines.from_values(p.values)
    e = 0.0
    for i in range(lines.count):
        tension = lines.load(i, x[X.platform_pitch], 0.0, x[X.cable_length_1 + i])[0]
        assert tension < lines.tension_max
        length = lines.unstretched_length + x[X.cable_length_1 + i]
        e += 0.5 * length * tension ** 2 / lines.axial_stiffness  # EA (l - L)^2 / (2 L) = L T^2 / (2 EA)
    return e


def _run(p, x, u, h, n, wind_time=None, wind_speed=None, t0=0.0, record=None):
    wt = np.array([0.0, 1e9]) if wind_time is None else wind_time
    wv = np.array([0.0, 0.0]) if wind_speed is None else wind_speed
    inv = sampling.uniform_inverse_step(wt)
    work = integrator.new_work()
    out = [] if record is not None else None
    for k in range(n):
        integrator.rk4_step(p.q, *p.surfaces, x, t0 + k * h, h, wt, wv, inv, u, work)
        if out is not None:
            out.append(np.copy(x[record]))
    return np.array(out) if out is not None else x


# ------------------------------------------------------------ platform decay
def test_free_decay_at_configured_frequency_and_damping(ps, usflowt):
    """Aerodynamics and quadratic damping off: eq:ptfm is a linear oscillator with
    omega_n = sqrt(k_t/J_t), zeta = D_t/(2 sqrt(k_t J_t))."""
    p = _linear_lines(_without_aero(usflowt))
    p.q[Q.pitch_quadratic_damping] = 0.0
    J, D, k = ps["pitch_inertia"], ps["pitch_damping"], ps["pitch_stiffness"]
    assert p.q[Q.pitch_stiffness] == pytest.approx(k, rel=1e-8)  # the file's k_t holds the lines (includes_lines)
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
    p = _linear_lines(_without_aero(usflowt))
    p.q[Q.pitch_damping] = 0.0
    p.q[Q.pitch_quadratic_damping] = 0.0
    J, k = p.q[Q.pitch_inertia], p.q[Q.pitch_stiffness]
    x = np.zeros(N_STATES)
    x[X.platform_pitch] = 0.05
    e0 = 0.5 * k * 0.05 ** 2
    x = _run(p, x, np.zeros(N_COMMANDS), 0.05, 6000)
    e1 = 0.5 * J * x[X.platform_pitch_rate] ** 2 + 0.5 * k * x[X.platform_pitch] ** 2
    assert abs(e1 - e0) / e0 < 1e-6


@pytest.mark.parametrize("delta", [0.0, 0.8])
def test_the_line_moment_is_the_gradient_of_the_lines_elastic_energy(usflowt, delta):
    """Undamped, aero off, the nonlinear lines (cable 1 shortened by ``delta`` or not): kinetic +
    hydrostatic + the lines' elastic energy sum EA (l - L)^2 / (2 L) is conserved over a 0.1 rad swing,
    which holds only if M_i = -T_i dl_i/dphi exactly (eq:line)."""
    p = _without_aero(usflowt)
    p.q[Q.pitch_damping] = 0.0
    p.q[Q.pitch_quadratic_damping] = 0.0
    J, k_h = p.q[Q.pitch_inertia], p.q[Q.pitch_stiffness]
    x = np.zeros(N_STATES)
    x[X.platform_pitch] = 0.1
    x[X.cable_length_1] = -delta
    u = np.zeros(N_COMMANDS)
    u[U.cable_length_command_1] = -delta  # held: no actuator motion
    energy = []
    for _ in range(30):  # 300 s, about 11 periods
        energy.append(0.5 * J * x[X.platform_pitch_rate] ** 2 + 0.5 * k_h * x[X.platform_pitch] ** 2
                      + _line_energy(p, x))
        x = _run(p, x, u, 0.05, 200)
    assert x[X.cable_length_1] == -delta
    swing = 0.5 * p.pitch_stiffness_at(0.0) * 0.1 ** 2
    assert np.ptp(energy) < 1e-7 * swing
    assert np.ptp(energy) > 0.0 or delta == 0.0  # the test sees the energy at all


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
        inside = rotor_aerodynamics.surface_pair(p.q, *p.surfaces, lam, edge - 1e-9)
        outside = rotor_aerodynamics.surface_pair(p.q, *p.surfaces, lam, edge + 1e-9)
        np.testing.assert_allclose(inside, outside, atol=1e-7)
        # slope continuity: one-sided differences agree
        d_in = (np.array(rotor_aerodynamics.surface_pair(p.q, *p.surfaces, lam, edge)) -
                np.array(rotor_aerodynamics.surface_pair(p.q, *p.surfaces, lam, edge - 1e-5))) / 1e-5
        d_out = (np.array(rotor_aerodynamics.surface_pair(p.q, *p.surfaces, lam, edge + 1e-5)) -
                 np.array(rotor_aerodynamics.surface_pair(p.q, *p.surfaces, lam, edge))) / 1e-5
        np.testing.assert_allclose(d_in, d_out, rtol=1e-3, atol=1e-4)
        # held beyond the extension band
        far = rotor_aerodynamics.surface_pair(p.q, *p.surfaces, lam, math.radians(90.0))
        band = rotor_aerodynamics.surface_pair(p.q, *p.surfaces, lam, edge + rotor_aerodynamics.PITCH_EXTENSION)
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


def test_ballast_pump_rate_and_water_limits(ps, usflowt):
    """eq:ballast: the water moved follows the command's mass at the pump rate, stops at the water
    available, and makes M_b = g l_b m_b (l_b = 1.5 r_b for three columns)."""
    lever = ballast_lever(ps.values)
    assert lever == pytest.approx(1.5 * ps["ballast_column_radius"], rel=1e-12)
    x = np.zeros(N_STATES)
    u = np.zeros(N_COMMANDS)
    u[U.ballast_moment_command] = -10 * ps["ballast_moment_max"]
    p = _without_aero(usflowt)
    m = _run(p, x, u, 1.0, 1000, record=X.ballast_mass)
    rate = np.diff(m)
    assert rate.min() == pytest.approx(-ps["ballast_pump_rate_max"], rel=1e-9)
    assert m.min() >= -ps["ballast_water_max"]  # the lag approaches the water available from inside
    assert m.min() == pytest.approx(-ps["ballast_water_max"], rel=1e-5)
    assert x[X.ballast_mass] == m[-1]
    assert p.outputs(x, 0.0, u)["ballast_moment"] == pytest.approx(GRAVITY * lever * m[-1], rel=1e-12)
    # a command within the water: the first-order lag
    x = np.zeros(N_STATES)
    u[U.ballast_moment_command] = 1.0e6  # 1.4 t: far from the pump limit
    T = ps["ballast_time_constant"]
    x = _run(p, x, u, T / 100, 100)
    assert x[X.ballast_mass] == pytest.approx(1.0e6 / (GRAVITY * lever) * (1.0 - math.exp(-1.0)), rel=1e-8)


def test_cable_lengths_follow_the_commands_with_lag_rate_and_range(ps, usflowt):
    c = ps["cable_moment_per_length"]
    n = ps["cable_count"]
    az = ps["cable_first_azimuth"] + 2 * math.pi * np.arange(n) / n
    dl = np.array([0.3, -0.2, 0.1])
    assert usflowt.cable_moment(dl) == pytest.approx(float(np.sum(c * np.cos(az) * dl)), rel=1e-14)
    p = _without_aero(usflowt)
    p.q[Q.pitch_inertia] *= 1e6  # the platform stays where it is
    T = ps["cable_time_constant"]
    x = np.zeros(N_STATES)
    u = np.zeros(N_COMMANDS)
    u[U.cable_length_command_1] = 0.01  # small: the rate limit stays inactive
    x = _run(p, x, u, T / 100, 100)
    assert x[X.cable_length_1] == pytest.approx(0.01 * (1.0 - math.exp(-1.0)), rel=1e-6)
    assert x[X.cable_length_2] == 0.0 and x[X.cable_length_1 + n] == 0.0
    u[U.cable_length_command_1] = 10 * ps["cable_length_max"]  # far beyond the range
    u[U.cable_length_command_2] = 10 * ps["cable_length_min"]
    u[U.cable_length_command_1 + n] = 1.0  # no cable there
    x = np.zeros(N_STATES)
    length = _run(p, x, u, 0.01, 500, record=slice(X.cable_length_1, X.cable_length_1 + n + 1))
    rate = np.diff(length, axis=0) / 0.01
    assert rate[:, 0].max() == pytest.approx(ps["cable_length_rate_max"], rel=1e-9)
    assert rate[:, 1].min() == pytest.approx(-ps["cable_length_rate_max"], rel=1e-9)
    assert length[:, 0].max() <= ps["cable_length_max"] and length[:, 1].min() >= ps["cable_length_min"]
    assert length[-1, 0] == pytest.approx(ps["cable_length_max"], rel=1e-3)
    assert length[-1, 1] == pytest.approx(ps["cable_length_min"], rel=1e-3)
    assert np.all(length[:, n] == 0.0)


def test_cable_tensions_pretension_no_compression_and_the_slipping_cap(ps, usflowt):
    """eq:line: every line carries its pretension at rest; shortening cable 1 adds EA l_0 / L_0^2 per
    metre; lengthening it beyond l_0 - L_0 leaves it slack (T = 0, no push); a tension beyond
    cable_tension_max is held at the cap."""
    lines = usflowt.cable_lines
    np.testing.assert_allclose(usflowt.line_tensions(0.0), ps["cable_pretension"], rtol=1e-12)
    t = usflowt.line_tensions(0.0, [-0.01, 0.0, 0.0])
    assert t[0] - ps["cable_pretension"] == pytest.approx(0.01 * lines.tension_per_length, rel=1e-3)
    slack = lines.rest_length - lines.unstretched_length
    assert slack == pytest.approx(lines.rest_length * ps["cable_pretension"]
                                  / (lines.axial_stiffness + ps["cable_pretension"]), rel=1e-12)
    t = usflowt.line_tensions(0.0, [slack + 1e-6, 0.0, 0.0])
    assert t[0] == 0.0 and t[1] == pytest.approx(ps["cable_pretension"], rel=1e-12)
    # the slack line's moment is gone: the others' is what remains
    m_slack = usflowt.line_moment(0.0, [slack + 0.5, 0.0, 0.0])
    assert m_slack == pytest.approx(-lines.load(0, 0.0)[1], rel=1e-12)
    capped = usflowt.copy()
    capped.q[Q.cable_tension_max] = ps["cable_pretension"] + 1.0e5
    t = capped.line_tensions(0.0, [-1.0, 0.0, 0.0])
    assert t[0] == ps["cable_pretension"] + 1.0e5


@pytest.mark.parametrize("name", ["usflowt", "iea15mw_volturnus", "nrel5mw_oc3"])
def test_the_lines_keep_each_files_linear_pitch_stiffness(name):
    """At rest and DeltaL = 0 the plant's restoring (hydrostatic + the nonlinear lines) has the shipped
    k_t (unchanged by the line model: the files' pitch_stiffness holds the lines), which is the
    tuning's k_t of eq:ss_model."""
    from discon_py.tuning.linear_model import PlatformModel
    before = {"usflowt": 2.2e9, "iea15mw_volturnus": 3.03e9, "nrel5mw_oc3": 1.30e9}[name]
    ps = load(f"params/{name}.yaml")
    p = Plant.from_parameters(ps)
    assert ps["pitch_stiffness_includes_lines"]
    assert p.pitch_stiffness_at(0.0) == pytest.approx(before, rel=1e-8)
    assert PlatformModel.from_values(ps.values).pitch_stiffness == pytest.approx(before, rel=1e-12)
    k_lines = p.cable_lines.pitch_stiffness
    assert 0.0 < k_lines < before and p.q[Q.pitch_stiffness] == pytest.approx(before - k_lines, rel=1e-12)
    # the same lines with pitch_stiffness as the hydrostatic part add theirs
    alone = ps.replace(pitch_stiffness_includes_lines=False, pitch_stiffness=before - k_lines)
    assert Plant.from_parameters(alone).pitch_stiffness_at(0.0) == pytest.approx(before, rel=1e-8)
    assert PlatformModel.from_values(alone.values).pitch_stiffness == pytest.approx(before, rel=1e-12)


#: the law's allocation model g_i = c cos a_i against the lines: exact at rest (the files give the model's
#: value to 3 digits, or derive EA from it) and, at the steady heel between 12 and 24 m/s, the moment the
#: lines deliver per newton metre the law's least-norm allocation commands is in this range (the lines'
#: geometry: VolturnUS-S's upwind line doubles its lever at a 5 deg heel)
ALLOCATION_GAIN_AT_HEEL = {"usflowt": (0.9, 1.0), "iea15mw_volturnus": (1.0, 1.5), "nrel5mw_oc3": (1.0, 1.15)}


@pytest.mark.parametrize("name", ["usflowt", "iea15mw_volturnus", "nrel5mw_oc3"])
def test_declared_cable_moment_per_length_is_the_line_models(name):
    """d(moment)/d(DeltaL_i) of the plant at rest equals cable_moment_per_length cos(a_i) to 0.5 %
    (IEA 15 MW: EA derived from the OpenFAST-measured value, so to 1e-6); at the steady heel between
    12 and 24 m/s the allocation's gain is within ALLOCATION_GAIN_AT_HEEL; for VolturnUS-S at the heel
    of the OpenFAST perturbation (2.6 deg, a quasi-static MoorDyn perturbation of the held platform) the per-line moments
    per metre are near MoorDyn's (+9.84e5, -2.91e5, -2.91e5 N m/m; the plant has no surge, OpenFAST had
    15 m)."""
    ps = load(f"params/{name}.yaml")
    p = Plant.from_parameters(ps)
    c = ps["cable_moment_per_length"]
    n = ps["cable_count"]
    az = ps["cable_first_azimuth"] + 2 * math.pi * np.arange(n) / n
    g = c * np.cos(az)
    allocation = g / np.sum(g ** 2)

    def slopes(phi, step=1e-3):
        out = []
        for i in range(n):
            d = np.zeros(n)
            d[i] = step
            out.append((p.line_moment(phi, d) - p.line_moment(phi, -d)) / (2 * step))
        return np.array(out)

    rest = slopes(0.0)
    tol = 1e-6 if p.cable_lines.axial_stiffness_derived else 5e-3
    np.testing.assert_allclose(rest, g, rtol=tol, atol=tol * abs(c))
    assert p.cable_lines.moment_per_length == pytest.approx(c, rel=tol)
    lo, hi = ALLOCATION_GAIN_AT_HEEL[name]
    for v in (12.0, 18.0, 24.0):
        heel = p.equilibrium(v).platform_pitch
        assert lo <= float(slopes(heel) @ allocation) <= hi, v
    if name == "iea15mw_volturnus":
        at = slopes(math.radians(2.6))
        assert at[0] == pytest.approx(9.84e5, rel=0.3)
        np.testing.assert_allclose(at[1:], -2.91e5, rtol=0.1)


# ------------------------------------------------------------ tower-base moment
def test_tower_base_moment_formula(ps, usflowt):
    """Static thrust + gravity, and the d'Alembert inertia summed over tower stations here."""
    z_h, z_b = ps["hub_height"], ps["tower_base_height"]
    L = z_h - z_b
    z_rc = z_h - ps["thrust_lever"]
    g = frame.GRAVITY
    x = usflowt.equilibrium(16.0).state()
    u = np.zeros(N_COMMANDS)
    y = usflowt.outputs(x, 16.0, u)
    phi = x[X.platform_pitch]
    static = y["thrust"] * L + g * phi * (ps["rna_mass"] * L + ps["tower_mass"] * L / 2)
    assert y["platform_pitch_acceleration"] == pytest.approx(0.0, abs=1e-12)
    assert y["tower_base_moment"] == pytest.approx(static, rel=1e-12)
    # out of equilibrium: inertia of the RNA and of the tower stations accelerating about z_rc
    restoring = usflowt.q[Q.pitch_stiffness] * 0.02 - (usflowt.line_moment(phi + 0.02) - usflowt.line_moment(phi))
    x[X.platform_pitch] += 0.02
    y = usflowt.outputs(x, 16.0, u)
    a = y["platform_pitch_acceleration"]
    assert a == pytest.approx(-restoring / ps["pitch_inertia"], rel=1e-9)
    assert a == pytest.approx(-ps["pitch_stiffness"] * 0.02 / ps["pitch_inertia"], rel=0.1)  # the lines soften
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
def _perturbed(usflowt):
    """A perturbed 16 m/s equilibrium with commands away from it: (plant, state, commands).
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
    u[U.cable_length_command_1] = -0.3
    u[U.cable_length_command_2] = 0.2
    return usflowt, x, u


def _smooth_wind(t_end):
    """A smooth wind sampled every 0.2 s (piecewise linear between the samples)."""
    wt = np.arange(0.0, t_end + 1.0, 0.2)
    return wt, 16.0 + 1.5 * np.sin(2 * math.pi * 0.05 * wt) + 0.5 * np.sin(2 * math.pi * 0.31 * wt)


def _open_loop_final(usflowt, h, t_end=40.0):
    """RK4 in open loop from :func:`_perturbed`, in :func:`_smooth_wind`."""
    usflowt, x, u = _perturbed(usflowt)
    wt, wv = _smooth_wind(t_end)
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


def _abm4_open_loop_error(usflowt, h, wind_sampled=True, t_end=40.0):
    """As :func:`_open_loop_final` (or at a constant 16 m/s), integrated by step_rest: three RK4 steps,
    then ABM4; its error against the RK4 reference of the same inputs."""
    usflowt, x, u = _perturbed(usflowt)
    wt, wv = _smooth_wind(t_end) if wind_sampled else (np.array([0.0, 1e9]), np.full(2, 16.0))
    reference = _run(usflowt, x.copy(), u, 0.2 / 64, int(round(t_end / (0.2 / 64))), wt, wv)
    inv = sampling.uniform_inverse_step(wt)
    work = integrator.new_work()
    for k in range(int(round(t_end / h))):
        dynamics.derivatives(usflowt.q, *usflowt.surfaces, x, sampling.wind_at(wt, wv, inv, k * h), u, work[0])
        integrator.step_rest(usflowt.q, *usflowt.surfaces, x, k * h, k, h, integrator.ABM4_START, wt, wv, inv, u, work)
    return (abs(x[X.rotor_speed] - reference[X.rotor_speed]) / reference[X.rotor_speed]
            + abs(x[X.platform_pitch] - reference[X.platform_pitch]))


def test_abm4_step_halving_is_fourth_order_with_smooth_inputs(usflowt):
    """The simulator's integrator (ABM4 after three RK4 steps) converges at fourth order to RK4's
    solution when the inputs are smooth (constant wind, held commands)."""
    errors = [_abm4_open_loop_error(usflowt, h, wind_sampled=False) for h in (0.025, 0.0125, 0.00625)]
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all((orders > 3.5) & (orders < 4.6)), (errors, orders)
    assert errors[-1] < 1e-10


def test_abm4_error_across_wind_sample_kinks_is_second_order_and_small(usflowt):
    """A sampled wind is piecewise linear: its kinks fall inside ABM4's four-step history, so the
    order drops to two (RK4 steps that end on the samples do not see them); the error stays far below
    anything the validation resolves."""
    errors = [_abm4_open_loop_error(usflowt, h) for h in (0.05, 0.025, 0.0125)]
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all((orders > 1.8) & (orders < 2.4)), (errors, orders)
    assert errors[-1] < 1e-6


def test_abm4_steps_the_actuators_through_a_command_change_as_rk4_does(usflowt):
    """A step of the commands between two plant steps: the actuators are integrated by RK4 under the
    held commands, so after the step they are RK4's to rounding (a multistep history would carry the
    old commands' rates across the jump); the body's multistep state moves with them."""
    p = _without_aero(usflowt)
    x = np.zeros(N_STATES)
    u = np.zeros(N_COMMANDS)
    wt, wv = np.array([0.0, 1e9]), np.zeros(2)
    work = integrator.new_work()
    h = 0.01
    for k in range(6):
        dynamics.derivatives(p.q, *p.surfaces, x, 0.0, u, work[0])
        integrator.step_rest(p.q, *p.surfaces, x, k * h, k, h, integrator.ABM4_START, wt, wv, 0.0, u, work)
    u[U.torque_command] = 1.0e6
    u[U.pitch_command] = 0.05
    u[U.cable_length_command_1] = -0.2
    x_rk4 = x.copy()
    integrator.rk4_step(p.q, *p.surfaces, x_rk4, 6 * h, h, wt, wv, 0.0, u, integrator.new_work())
    dynamics.derivatives(p.q, *p.surfaces, x, 0.0, u, work[0])
    integrator.step_rest(p.q, *p.surfaces, x, 6 * h, 6, h, integrator.ABM4_START, wt, wv, 0.0, u, work)
    for i in integrator.ACTUATOR_STATES:
        assert x[i] == pytest.approx(x_rk4[i], rel=1e-12, abs=1e-300), X(i).name
    assert x[X.generator_torque] == pytest.approx(1.0e6 * (1.0 - math.exp(-h / 0.05)), rel=1e-4)
    assert x[X.cable_length_1] < 0.0 and x[X.platform_pitch_rate] != 0.0  # the lines moved the platform


def test_platform_actuator_moments_enter_eq_ptfm_as_tau_p(ps, usflowt):
    """Aero off, a constant ballast command and cable 1 shortened: the platform settles where the
    hydrostatic restoring balances the ballast moment g l_b m_b and the lines' moment (eq:line, solved
    here in Python from discon_py.plant.mooring), about phi = (M_b + M_c) / k_t."""
    p = _without_aero(usflowt)
    x = np.zeros(N_STATES)
    u = np.zeros(N_COMMANDS)
    u[U.ballast_moment_command] = 4.0e7
    u[U.cable_length_command_1] = -0.5
    x = _run(p, x, u, 0.5, 8000)  # 4000 s: ballast lag and platform decay long settled
    assert x[X.cable_length_1] == -0.5 and x[X.ballast_mass] == pytest.approx(4.0e7 / (GRAVITY * 75.0), rel=1e-9)
    lines = CableLines.from_values(ps.values)
    k_h = ps["pitch_stiffness"] - lines.pitch_stiffness

    def residual(phi):
        return 4.0e7 + lines.pitch_moment(phi, [-0.5, 0.0, 0.0]) - lines.rest_moment - k_h * phi

    lo, hi = -0.2, 0.2
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if residual(mid) > 0.0 else (lo, mid)
    assert x[X.platform_pitch] == pytest.approx(0.5 * (lo + hi), rel=1e-6)
    m_c = -0.5 * lines.moment_per_length  # shortening cable 1 (azimuth 0) by 0.5 m
    assert x[X.platform_pitch] == pytest.approx((4.0e7 + m_c) / ps["pitch_stiffness"], rel=0.05)
    assert p.outputs(x, 0.0, u)["cable_moment"] == pytest.approx(m_c, rel=0.1)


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
    Jt, Dt, ht = ps["pitch_inertia"], ps["pitch_damping"], ps["thrust_lever"]
    # k_t at the operating point's heel: eq:ss_model's (at rest) changed by the lines' geometry
    from discon_py.tuning.linear_model import PlatformModel
    kt = usflowt.pitch_stiffness_at(s.platform_pitch)
    assert kt == pytest.approx(PlatformModel.from_values(ps.values).pitch_stiffness, rel=0.1)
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


def test_line_loads_take_a_surge_displacement_for_a_surge_state(usflowt):
    """eq:line with surge s: each line's surge force f_x is -dU/ds and its pitch moment -dU/dphi of its
    elastic energy U = L T^2 / (2 EA); surging downwind slackens the downwind line and loads the others,
    and the compiled plant function takes the same surge argument."""
    lines = usflowt.cable_lines

    def energy(i, phi, s):
        t = lines.load(i, phi, s)[0]
        return 0.5 * lines.unstretched_length * t * t / lines.axial_stiffness

    h = 1e-4
    for i in range(lines.count):
        for phi, s in ((0.0, 0.0), (0.05, 3.0), (-0.03, -5.0)):
            _, m, fx = lines.load(i, phi, s)
            assert fx == pytest.approx(-(energy(i, phi, s + h) - energy(i, phi, s - h)) / (2 * h), rel=1e-6)
            assert m == pytest.approx(-(energy(i, phi + h, s) - energy(i, phi - h, s)) / (2 * h), rel=1e-6)
    t0 = [lines.load(i, 0.0, 0.0)[0] for i in range(3)]
    t5 = [lines.load(i, 0.0, 5.0)[0] for i in range(3)]
    assert t5[0] < t0[0] and t5[1] > t0[1] and t5[2] > t0[2]  # cable 1 is downwind
    x = usflowt.line_state(0.02)
    assert float(line_loads.cable_pitch_moment(usflowt.q, x, 5.0)) == pytest.approx(
        sum(lines.load(i, 0.02, 5.0)[1] for i in range(3)) - lines.rest_moment, rel=1e-12)
    assert float(line_loads.cable_pitch_moment(usflowt.q, x)) == pytest.approx(usflowt.line_moment(0.02), rel=1e-15)
    force = float(line_loads.cable_surge_force(usflowt.q, x, 5.0))
    assert force == pytest.approx(sum(lines.load(i, 0.02, 5.0)[2] for i in range(3)), rel=1e-12)
    assert force < 0.0 < float(line_loads.cable_surge_force(usflowt.q, x, -5.0))  # the lines pull the platform back


def test_the_plants_cos_sin_is_the_library_ones_to_rounding():
    """The line geometry's (cos, sin) of the pitch (Taylor series for |phi| <= 0.5 rad, math beyond)."""
    for phi in np.concatenate([np.linspace(-0.7, 0.7, 2801), [0.5, -0.5, 0.5 + 1e-12]]):
        c, s = line_loads.cos_sin(float(phi))
        assert abs(c - math.cos(phi)) <= 2.3e-16 and abs(s - math.sin(phi)) <= 2.3e-16, phi
