"""Rotor performance surfaces: the bicubic interpolant, its analytic derivatives, and the
aerodynamic torque and thrust partials of eq:rotor_lin / eq:ptfm_lin."""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from discon_py.aero.performance_table import RotorPerformance
from discon_py.aero.surfaces import BicubicSurface, RotorAerodynamics, RotorSurfaces, spline_slope_matrix
from discon_py.errors import TuningError

RHO, RADIUS = 1.225, 80.0


def analytic_cp(lam, beta):
    """A smooth Cp-like surface: a TSR bump that decays and shifts with pitch."""
    return 0.5 * np.exp(-((lam - 8.0 + 10.0 * beta) / 4.5) ** 2) * np.exp(-2.0 * beta) * (1.0 + 0.05 * np.sin(lam))


def analytic_ct(lam, beta):
    return 0.08 * lam * np.exp(-2.5 * beta) + 0.05 * np.cos(0.3 * lam * (1.0 + beta))


def analytic_table(tsr_step=0.25, pitch_step_deg=0.25) -> RotorPerformance:
    tsr = np.arange(2.0, 15.0 + 1e-9, tsr_step)
    pitch = np.radians(np.arange(-2.0, 30.0 + 1e-9, pitch_step_deg))
    L, Bt = np.meshgrid(tsr, pitch, indexing="ij")
    cp, ct = analytic_cp(L, Bt), analytic_ct(L, Bt)
    return RotorPerformance(pitch=pitch, tsr=tsr, cp=cp, ct=ct, cq=cp / L, source="<analytic>")


@pytest.fixture(scope="module")
def aero():
    return RotorAerodynamics(RotorSurfaces(analytic_table()), RADIUS, RHO)


def exact_torque(omega, v, beta):
    return 0.5 * RHO * math.pi * RADIUS ** 2 * v ** 3 * analytic_cp(omega * RADIUS / v, beta) / omega


def exact_thrust(omega, v, beta):
    return 0.5 * RHO * math.pi * RADIUS ** 2 * v ** 2 * analytic_ct(omega * RADIUS / v, beta)


def central(f, x, i, h):
    xp, xm = list(x), list(x)
    xp[i] += h
    xm[i] -= h
    return (f(*xp) - f(*xm)) / (2.0 * h)


def test_spline_slopes_are_exact_for_cubics_on_uneven_nodes():
    x = np.array([0.0, 0.3, 0.45, 1.1, 1.7, 2.0, 2.9])
    y = 2.0 * x ** 3 - x ** 2 + 3.0 * x - 1.0
    slopes = spline_slope_matrix(x) @ y
    np.testing.assert_allclose(slopes, 6.0 * x ** 2 - 2.0 * x + 3.0, rtol=0, atol=1e-12)


def test_bicubic_reproduces_a_bicubic_polynomial_and_its_partials():
    x = np.array([0.0, 0.4, 0.5, 1.2, 2.0, 2.2])
    y = np.array([-1.0, -0.2, 0.1, 0.9, 1.0])

    def f(a, b):
        return a ** 3 * b ** 2 - 2.0 * a * b ** 3 + a ** 2 - b + 0.5 * a ** 3 * b ** 3

    s = BicubicSurface(x, y, f(x[:, None], y[None, :]))
    rng = np.random.default_rng(1)
    a, b = rng.uniform(0.0, 2.2, 200), rng.uniform(-1.0, 1.0, 200)
    val, fa, fb = s.partials(a, b)
    np.testing.assert_allclose(val, f(a, b), atol=1e-12)
    np.testing.assert_allclose(fa, 3 * a ** 2 * b ** 2 - 2 * b ** 3 + 2 * a + 1.5 * a ** 2 * b ** 3, atol=1e-11)
    np.testing.assert_allclose(fb, 2 * a ** 3 * b - 6 * a * b ** 2 - 1 + 1.5 * a ** 3 * b ** 2, atol=1e-11)


@settings(max_examples=60, deadline=None)
@given(st.floats(2.1, 14.9), st.floats(math.radians(-1.9), math.radians(29.9)))
def test_interpolant_partials_equal_its_own_finite_differences(lam, beta):
    """The analytic derivative code of the interpolant (any point, any cell)."""
    s = RotorSurfaces(analytic_table(tsr_step=0.5, pitch_step_deg=1.0)).cp
    _, f_lam, f_beta = s.partials(lam, beta)
    h_l, h_b = 1e-6, 1e-7
    fd_lam = (s(lam + h_l, beta) - s(lam - h_l, beta)) / (2 * h_l)
    fd_beta = (s(lam, beta + h_b) - s(lam, beta - h_b)) / (2 * h_b)
    assert abs(f_lam - fd_lam) <= 1e-6 * (1.0 + abs(f_lam))
    assert abs(f_beta - fd_beta) <= 1e-6 * (1.0 + abs(f_beta))


def test_interpolant_passes_through_the_table():
    table = analytic_table(tsr_step=0.5, pitch_step_deg=1.0)
    s = RotorSurfaces(table)
    L, Bt = np.meshgrid(table.tsr, table.pitch, indexing="ij")
    np.testing.assert_allclose(s.cp(L, Bt), table.cp, rtol=0, atol=1e-14)
    np.testing.assert_allclose(s.ct(L, Bt), table.ct, rtol=0, atol=1e-14)


@pytest.mark.parametrize("omega,v,beta", [(1.0, 12.0, 0.08), (1.0, 18.0, 0.25), (0.9, 24.0, 0.4),
                                          (0.7, 9.0, 0.0)])
def test_aero_partials_match_finite_differences_of_the_analytic_surface(aero, omega, v, beta):
    """Derivative method accuracy: the partials from the 0.25 TSR x 0.25 deg interpolant
    against central differences of the exact analytic torque and thrust."""
    p = aero.partials(omega, v, beta)
    x = (omega, v, beta)
    steps = (1e-6 * omega, 1e-6 * v, 1e-7)
    expect = {
        "dtorque_domega": central(exact_torque, x, 0, steps[0]),
        "dtorque_dv": central(exact_torque, x, 1, steps[1]),
        "dtorque_dbeta": central(exact_torque, x, 2, steps[2]),
        "dthrust_domega": central(exact_thrust, x, 0, steps[0]),
        "dthrust_dv": central(exact_thrust, x, 1, steps[1]),
        "dthrust_dbeta": central(exact_thrust, x, 2, steps[2]),
    }
    # scale each derivative by the size of its own family so that near-zero ones are judged fairly
    scale_tau = max(abs(expect[k]) * s for k, s in (("dtorque_domega", omega), ("dtorque_dv", v),
                                                     ("dtorque_dbeta", 1.0)))
    scale_f = max(abs(expect[k]) * s for k, s in (("dthrust_domega", omega), ("dthrust_dv", v),
                                                   ("dthrust_dbeta", 1.0)))
    for name, unit in (("dtorque_domega", omega), ("dtorque_dv", v), ("dtorque_dbeta", 1.0)):
        assert abs(float(getattr(p, name)) - expect[name]) * unit <= 5e-5 * scale_tau, name
    for name, unit in (("dthrust_domega", omega), ("dthrust_dv", v), ("dthrust_dbeta", 1.0)):
        assert abs(float(getattr(p, name)) - expect[name]) * unit <= 5e-5 * scale_f, name
    assert float(p.torque) == pytest.approx(exact_torque(*x), rel=1e-6)
    assert float(p.thrust) == pytest.approx(exact_thrust(*x), rel=1e-6)


def test_coarser_table_gives_larger_but_bounded_derivative_error():
    """The error shrinks with the grid (cubic convergence of the spline derivative)."""
    x = (1.0, 15.0, 0.2)
    expect = central(exact_torque, x, 2, 1e-7)
    errs = []
    for step in (1.0, 0.5, 0.25):
        a = RotorAerodynamics(RotorSurfaces(analytic_table(tsr_step=step, pitch_step_deg=4 * step)), RADIUS, RHO)
        errs.append(abs(float(a.partials(*x).dtorque_dbeta) - expect) / abs(expect))
    assert errs[0] > errs[1] > errs[2]
    assert errs[2] < 1e-4


def test_analytic_and_finite_difference_partials_agree_on_a_real_table(usflowt):
    surfaces = RotorSurfaces(usflowt.rotor_performance())
    a = RotorAerodynamics(surfaces, usflowt["rotor_radius"], usflowt["air_density"])
    omega = np.full(5, usflowt["rated_rotor_speed"])
    v = np.array([12.0, 14.0, 17.0, 21.0, 25.0])
    beta = np.radians([5.6, 10.0, 15.0, 19.0, 23.0])
    p, q = a.partials(omega, v, beta), a.partials_finite_difference(omega, v, beta)
    for name in ("dtorque_domega", "dtorque_dv", "dtorque_dbeta", "dthrust_dv", "dthrust_dbeta"):
        np.testing.assert_allclose(getattr(p, name), getattr(q, name), rtol=1e-6, err_msg=name)


@pytest.mark.parametrize("omega", [0.0, -1.0, float("nan")])
def test_rotor_speed_not_positive_is_rejected(aero, omega):
    with pytest.raises(TuningError, match="rotor speed omega must be finite and > 0"):
        aero.partials(omega, 12.0, 0.1)
    with pytest.raises(TuningError, match="rotor speed omega"):
        aero.torque(omega, 12.0, 0.1)


def test_wind_speed_not_positive_is_rejected(aero):
    with pytest.raises(TuningError, match="wind speed v must be finite and > 0"):
        aero.partials(1.0, 0.0, 0.1)


def test_point_off_the_surface_is_named(aero):
    with pytest.raises(TuningError, match=r"outside the rotor performance surface <analytic>: TSR 16"):
        aero.partials(1.0, 5.0, 0.1)  # TSR 16 > 15
    with pytest.raises(TuningError, match=r"pitch 40 deg"):
        aero.partials(1.0, 10.0, math.radians(40.0))


def test_too_small_table_is_rejected():
    with pytest.raises(TuningError, match="at least 4 grid points"):
        BicubicSurface(np.array([0.0, 1.0, 2.0]), np.arange(5.0), np.zeros((3, 5)))
