"""Operating points and the fourth-order linear model eq:ss_model."""
from __future__ import annotations

import math

import numpy as np
import pytest

from discon_py.aero.surfaces import RotorAerodynamics, RotorSurfaces
from discon_py.errors import TuningError
from discon_py.tuning.linear_model import (
    GEN_TORQUE,
    OMEGA_G,
    PHI,
    PHI_DOT,
    PTFM_MOMENT,
    THETA,
    build_linear_model,
    drivetrain_inertia,
    is_non_minimum_phase,
    nmpz_margin,
    pitch_to_speed_zeros,
)
from discon_py.tuning.operating_points import find_operating_points, steady_pitch, wind_speed_grid


@pytest.fixture(scope="module")
def usflowt_model(usflowt):
    surfaces = RotorSurfaces(usflowt.rotor_performance())
    points = find_operating_points(usflowt.values, surfaces)
    return usflowt, surfaces, points, build_linear_model(points, usflowt.values)


def nonlinear_rhs(values, aero, x, u):
    """eq:rotor and eq:ptfm written out: d/dt [theta, omega_g, phi, phi_dot] for x, u = [v, beta, tau_g, tau_p]."""
    n_g = values["gearbox_ratio"]
    J_r = values["rotor_inertia"] + n_g ** 2 * values["generator_inertia"]
    J_t, D_t, k_t, h_t = (values[k] for k in ("pitch_inertia", "pitch_damping", "pitch_stiffness", "thrust_lever"))
    _, omega_g, phi, phi_dot = x
    v, beta, tau_g, tau_p = u
    v_r = v - h_t * phi_dot
    omega_r = omega_g / n_g
    tau_a = float(aero.torque(omega_r, v_r, beta))
    F_a = float(aero.thrust(omega_r, v_r, beta))
    return np.array([omega_g, n_g / J_r * (tau_a - n_g * tau_g), phi_dot,
                     (h_t * F_a + tau_p - D_t * phi_dot - k_t * phi) / J_t])


def test_operating_points_balance_rated_torque(usflowt_model):
    ps, surfaces, points, _ = usflowt_model
    aero = RotorAerodynamics(surfaces, ps["rotor_radius"], ps["air_density"])
    torque = aero.torque(ps["rated_rotor_speed"], points.wind_speed, points.pitch)
    np.testing.assert_allclose(torque, ps["gearbox_ratio"] * ps["rated_generator_torque"], rtol=1e-12)
    assert np.all(np.diff(points.pitch) > 0)
    assert np.all(points.pitch >= ps["pitch_min"])
    np.testing.assert_allclose(points.wind_speed, np.linspace(12.0, 25.0, 60))


def test_default_grid_starts_one_step_above_rated(usflowt):
    v = wind_speed_grid({**usflowt.values, "wind_speed_min": None, "wind_speed_max": None, "operating_points": 8})
    np.testing.assert_allclose(v, np.linspace(usflowt["rated_wind_speed"], usflowt["cut_out_wind_speed"], 9)[1:])


def test_drivetrain_inertia_includes_the_generator_on_the_rotor_side(usflowt_model):
    ps, _, _, model = usflowt_model
    assert model.drivetrain_inertia == pytest.approx(1.5635e8 + 50.0 ** 2 * 1500.5, rel=1e-15)
    assert drivetrain_inertia(ps.values) == model.drivetrain_inertia


def test_state_space_matches_the_linearised_nonlinear_model(usflowt_model):
    """Every entry of A and B equals the Jacobian of eq:rotor / eq:ptfm (relative wind
    v - h_t phi_dot included) at the operating point, by central differences."""
    ps, surfaces, points, model = usflowt_model
    aero = RotorAerodynamics(surfaces, ps["rotor_radius"], ps["air_density"])
    for k in (0, 17, 59):
        x0 = np.array([0.0, points.generator_speed, 0.0, 0.0])
        u0 = np.array([points.wind_speed[k], points.pitch[k], ps["rated_generator_torque"], 0.0])
        f0 = nonlinear_rhs(ps.values, aero, x0, u0)
        assert abs(f0[OMEGA_G]) < 1e-9 * points.generator_speed  # a stationary solution
        steps_x = [1.0, 1e-4 * points.generator_speed, 1e-5, 1e-5]
        steps_u = [1e-4 * u0[0], 1e-6, 1e-3 * u0[2], 1e6]
        for j, h in enumerate(steps_x):
            dx = np.zeros(4)
            dx[j] = h
            col = (nonlinear_rhs(ps.values, aero, x0 + dx, u0) - nonlinear_rhs(ps.values, aero, x0 - dx, u0)) / (2 * h)
            np.testing.assert_allclose(model.A[k, :, j], col, rtol=1e-6, atol=1e-12, err_msg=f"A[:, {j}] at {k}")
        for j, h in enumerate(steps_u):
            du = np.zeros(4)
            du[j] = h
            col = (nonlinear_rhs(ps.values, aero, x0, u0 + du) - nonlinear_rhs(ps.values, aero, x0, u0 - du)) / (2 * h)
            np.testing.assert_allclose(model.B[k, :, j], col, rtol=1e-6, atol=1e-15, err_msg=f"B[:, {j}] at {k}")


def test_structure_of_eq_ss_model(usflowt_model):
    ps, _, points, model = usflowt_model
    A, B = model.A, model.B
    assert np.all(A[:, :, THETA] == 0.0)  # first column zero: eigenvalue at 0
    assert np.all(A[:, THETA, OMEGA_G] == 1.0) and np.all(A[:, PHI, PHI_DOT] == 1.0)
    assert np.all(B[:, OMEGA_G, PTFM_MOMENT] == 0.0) and np.all(B[:, PHI_DOT, GEN_TORQUE] == 0.0)
    J_r = model.drivetrain_inertia
    np.testing.assert_allclose(A[:, OMEGA_G, PHI_DOT], -ps["thrust_lever"] * 50.0 / J_r * points.dtorque_dv)
    np.testing.assert_allclose(B[:, OMEGA_G, GEN_TORQUE], -(50.0 ** 2) / J_r)
    np.testing.assert_allclose(B[:, PHI_DOT, PTFM_MOMENT], 1.0 / ps["pitch_inertia"])
    np.testing.assert_allclose(
        A[:, PHI_DOT, PHI_DOT],
        -(ps["pitch_damping"] + ps["thrust_lever"] ** 2 * points.dthrust_dv) / ps["pitch_inertia"])
    # signs the paper states: d/dv > 0, d/dbeta < 0 in region 3
    assert np.all(points.dtorque_dv > 0) and np.all(points.dthrust_dv > 0)
    assert np.all(points.dtorque_dbeta < 0) and np.all(points.dthrust_dbeta < 0)


def test_constant_power_adds_the_torque_slope(usflowt):
    surfaces = RotorSurfaces(usflowt.rotor_performance())
    points = find_operating_points(usflowt.values, surfaces)
    ct = build_linear_model(points, {**usflowt.values, "region3_mode": "constant_torque"})
    cpw = build_linear_model(points, {**usflowt.values, "region3_mode": "constant_power"})
    extra = cpw.A[:, OMEGA_G, OMEGA_G] - ct.A[:, OMEGA_G, OMEGA_G]
    expect = 50.0 ** 2 / ct.drivetrain_inertia * usflowt["rated_generator_torque"] / points.generator_speed
    np.testing.assert_allclose(extra, expect, rtol=1e-12)
    assert cpw.constant_power and not ct.constant_power


def test_nmpz_condition_matches_the_zeros_of_the_model(usflowt_model):
    """eq:nmpz holds exactly where the pitch-to-speed transfer of eq:ss_model has a
    right-half-plane zero (checked with the determinant identity, independently)."""
    _, _, points, model = usflowt_model
    margin = nmpz_margin(points, model.platform)
    zeros = pitch_to_speed_zeros(model.A, model.B)
    for k, z in enumerate(zeros):
        assert len(z) == 2
        if abs(margin[k]) < 1e-6 * model.platform.pitch_damping:
            continue
        assert (np.max(z.real) > 0) == (margin[k] < 0), k
        # sum of the zeros = -(D_t + h_t^2 (dF/dv - dtau/dv dF/dbeta / dtau/dbeta)) / J_t
        assert np.sum(z).real == pytest.approx(-margin[k] / model.platform.pitch_inertia, rel=1e-6)


def test_usflowt_has_nmpz_just_above_rated_and_not_at_high_wind(usflowt_model):
    """The paper: eq:nmpz is satisfied just above rated and not at very high wind speeds.
    With the assumed SpiderFLOAT numbers of params/usflowt.yaml this holds."""
    _, _, points, model = usflowt_model
    nmpz = is_non_minimum_phase(points, model.platform)
    assert nmpz[0] and not nmpz[-1]
    k = np.flatnonzero(~nmpz)[0]
    assert np.all(nmpz[:k]) and not np.any(nmpz[k:])  # one transition
    assert 14.0 < points.wind_speed[k] < 22.0


def test_full_torque_compensation_removes_every_nmpz(usflowt_model):
    """eq:nmpz_comp with m_tau = 1, and the zeros of the torque-compensated model."""
    _, _, points, model = usflowt_model
    assert not np.any(is_non_minimum_phase(points, model.platform, m_tau=1.0))
    gamma_c_torque = model.platform.thrust_lever / model.gearbox_ratio * points.dtorque_dv
    A_c = model.compensated_A(0.0, gamma_c_torque)
    np.testing.assert_allclose(A_c[:, OMEGA_G, PHI_DOT], 0.0, atol=1e-12 * np.abs(model.A[:, OMEGA_G, PHI_DOT]).max())
    for z in pitch_to_speed_zeros(A_c, model.B):
        assert np.all(z.real < 0)


def _table_with(ps, cp):
    from discon_py.aero.performance_table import RotorPerformance
    t = ps.rotor_performance()
    return RotorSurfaces(RotorPerformance(pitch=t.pitch, tsr=t.tsr, cp=cp, ct=t.ct, cq=t.cq, source="<edited>"))


def test_rated_point_outside_the_tsr_range(usflowt):
    surfaces = RotorSurfaces(usflowt.rotor_performance())
    values = {**usflowt.values, "rated_rotor_speed": 3.0}  # TSR 22 at 12 m/s, table ends at 14.75
    with pytest.raises(TuningError, match=r"rated point outside the rotor performance surface .*TSR is 22\.29, the table covers 3 to 14\.75"):
        find_operating_points(values, surfaces)


def test_rated_point_needing_more_pitch_than_the_table(usflowt):
    surfaces = RotorSurfaces(usflowt.rotor_performance())
    with pytest.raises(TuningError, match=r"rated point outside the rotor performance surface.*even pitch 10 deg"):
        find_operating_points({**usflowt.values, "pitch_max": math.radians(10.0)}, surfaces)


def test_below_rated_point_is_named(usflowt):
    surfaces = RotorSurfaces(usflowt.rotor_performance())
    with pytest.raises(TuningError, match=r"wind speed 9 m/s is below rated"):
        find_operating_points({**usflowt.values, "wind_speed_min": 9.0}, surfaces)


def test_non_monotonic_cp_slice_is_rejected(usflowt):
    t = usflowt.rotor_performance()
    cp = t.cp.copy()
    j = int(np.searchsorted(t.pitch, math.radians(8.0)))
    cp[:, j] = cp[:, j - 1] + 0.005  # Cp rises again (below the slice's maximum) on the way to feather
    surfaces = _table_with(usflowt, cp)
    with pytest.raises(TuningError, match=r"non-monotonic Cp slice on <edited>.*not unique"):
        find_operating_points({**usflowt.values, "wind_speed_min": 16.0}, surfaces)


def test_steady_pitch_rejects_a_non_positive_rotor_speed(usflowt):
    surfaces = RotorSurfaces(usflowt.rotor_performance())
    aero = RotorAerodynamics(surfaces, usflowt["rotor_radius"], usflowt["air_density"])
    for omega in (0.0, -1.0):
        with pytest.raises(TuningError, match="rotor speed omega must be finite and > 0"):
            steady_pitch(aero, omega, [15.0], 1e7, 0.0, 1.5)


@pytest.mark.parametrize("includes", [True, False])
def test_the_cable_lines_passive_stiffness_is_in_eq_ss_model(usflowt, includes):
    """A[3,2] = -k_t / J_t with k_t = hydrostatic + the cable lines' stiffness at rest, whichever way the
    file states pitch_stiffness (platform.pitch_stiffness_includes_lines), and it equals the simulator's
    restoring linearised at rest (the plant's d phi''/d phi by central differences, aero off)."""
    from discon_py.plant.layout import N_COMMANDS, Q, X
    from discon_py.plant.model import Plant
    from discon_py.plant.mooring import CableLines

    k_lines = CableLines.from_values(usflowt.values).pitch_stiffness
    ps = usflowt if includes else usflowt.replace(pitch_stiffness_includes_lines=False,
                                                   pitch_stiffness=usflowt["pitch_stiffness"] - k_lines)
    points = find_operating_points(ps.values, RotorSurfaces(ps.rotor_performance()), wind_speeds=[16.0])
    A = build_linear_model(points, ps.values).A[0]
    J_t = ps["pitch_inertia"]
    assert A[PHI_DOT, PHI] == pytest.approx(-2.2e9 / J_t, rel=1e-12)
    assert k_lines > 0.5e9  # the lines are a large share: leaving them out would show
    plant = Plant.from_parameters(ps)
    plant.q[Q.air_density] = 0.0
    h = 1e-6
    up, down = plant.line_state(h), plant.line_state(-h)
    u = np.zeros(N_COMMANDS)
    slope = (plant.derivatives(up, 0.0, u)[X.platform_pitch_rate]
             - plant.derivatives(down, 0.0, u)[X.platform_pitch_rate]) / (2 * h)
    assert slope == pytest.approx(A[PHI_DOT, PHI], rel=1e-6)
