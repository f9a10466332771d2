"""Smooth rotor performance surfaces and the aerodynamic torque and thrust built on them.

The tabulated coefficients Cp, Ct, Cq(TSR, pitch) of a
:class:`~discon_py.aero.performance_table.RotorPerformance` are interpolated by a
tensor-product cubic spline with not-a-knot end conditions (the interpolating
spline that a bicubic ``RectBivariateSpline`` with ``s=0`` builds), written
here with numpy only.  Each table cell holds one bicubic polynomial, so values
and the partial derivatives with respect to TSR and pitch are exact
derivatives of the interpolant, continuous up to second order across cells.

On these surfaces :class:`RotorAerodynamics` evaluates the two nonlinear
functions of the paper's low-order model,

* aerodynamic torque on the low-speed shaft (eq:rotor)
  ``tau_a(omega_r, v, beta) = 0.5 rho pi R^2 v^3 Cp(lambda, beta) / omega_r``,
* rotor thrust (eq:ptfm) ``F_a(omega_r, v, beta) = 0.5 rho pi R^2 v^2 Ct(lambda, beta)``,

with ``lambda = omega_r R / v``, and their partial derivatives with respect
to rotor speed, wind speed and blade pitch (the terms of eq:rotor_lin and
eq:ptfm_lin).  Derivatives with respect to generator speed follow from
``omega_g = N_g omega_r``: ``d/d omega_g = (1 / N_g) d/d omega_r`` (see
:mod:`discon_py.tuning.linear_model`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import TuningError
from .cell_polynomials import evaluate
from .performance_table import RotorPerformance

# Monomial coefficients of a cubic from Hermite data [p0, p1, h d0, h d1]
# on the unit interval: p(t) = a0 + a1 t + a2 t^2 + a3 t^3.
_HERMITE_TO_MONOMIAL = np.array([[1.0, 0.0, 0.0, 0.0],
                                 [0.0, 0.0, 1.0, 0.0],
                                 [-3.0, 3.0, -2.0, -1.0],
                                 [2.0, -2.0, 1.0, 1.0]])


def spline_slope_matrix(x: np.ndarray) -> np.ndarray:
    """Matrix ``D`` such that ``D @ y`` are the node slopes of the not-a-knot
    cubic spline through ``(x, y)``.

    Interior rows impose continuity of the second derivative; the first and
    last rows impose continuity of the third derivative at the second and the
    second-to-last node (not-a-knot).  Needs at least four strictly increasing
    nodes.
    """
    x = np.asarray(x, dtype=float)
    n = x.size
    if n < 4:
        raise TuningError(f"a cubic spline surface needs at least 4 grid points per axis, found {n}")
    h = np.diff(x)
    if np.any(h <= 0):
        raise TuningError("spline nodes must be strictly increasing")
    M = np.zeros((n, n))
    # R maps node values y to the right-hand side of the slope equations.
    R = np.zeros((n, n))
    inv_h = 1.0 / h
    for i in range(1, n - 1):
        M[i, i - 1] = h[i]
        M[i, i] = 2.0 * (h[i - 1] + h[i])
        M[i, i + 1] = h[i - 1]
        # 3 (h_i delta_{i-1} + h_{i-1} delta_i), delta_k = (y_{k+1} - y_k) / h_k
        R[i, i - 1] += -3.0 * h[i] * inv_h[i - 1]
        R[i, i] += 3.0 * h[i] * inv_h[i - 1] - 3.0 * h[i - 1] * inv_h[i]
        R[i, i + 1] += 3.0 * h[i - 1] * inv_h[i]
    # not-a-knot at x_1: h1 m0 + (h0 + h1) m1 = ((h0 + 2 (h0 + h1)) h1 d0 + h0^2 d1) / (h0 + h1)
    d = h[0] + h[1]
    M[0, 0], M[0, 1] = h[1], d
    c0 = (h[0] + 2.0 * d) * h[1] / d
    c1 = h[0] ** 2 / d
    R[0, 0] += -c0 * inv_h[0]
    R[0, 1] += c0 * inv_h[0] - c1 * inv_h[1]
    R[0, 2] += c1 * inv_h[1]
    # not-a-knot at x_{n-2}, mirrored
    d = h[-1] + h[-2]
    M[-1, -1], M[-1, -2] = h[-2], d
    c0 = (h[-1] + 2.0 * d) * h[-2] / d  # weight of delta_{n-2}
    c1 = h[-1] ** 2 / d  # weight of delta_{n-3}
    R[-1, -1] += c0 * inv_h[-1]
    R[-1, -2] += -c0 * inv_h[-1] + c1 * inv_h[-2]
    R[-1, -3] += -c1 * inv_h[-2]
    return np.linalg.solve(M, R)


class BicubicSurface:
    """Tensor-product not-a-knot cubic spline through ``values[i, j]`` at ``(x[i], y[j])``.

    ``surface(x, y)`` evaluates with numpy broadcasting; ``surface.partials(x, y)``
    returns ``(f, df/dx, df/dy)`` from the same cell polynomials, both through the
    compiled evaluator :mod:`discon_py.aero.cell_polynomials` the plant uses too.  Points
    outside the grid are extrapolated with the edge cells' polynomials; callers
    that must stay on the table check :meth:`contains`.
    """

    def __init__(self, x: np.ndarray, y: np.ndarray, values: np.ndarray, name: str = "surface"):
        self.x = np.asarray(x, dtype=float)
        self.y = np.asarray(y, dtype=float)
        self.values = np.asarray(values, dtype=float)
        self.name = name
        if self.values.shape != (self.x.size, self.y.size):
            raise TuningError(f"{name}: values shaped {self.values.shape}, expected {(self.x.size, self.y.size)}")
        if not np.all(np.isfinite(self.values)):
            raise TuningError(f"{name}: the table holds non-finite values")
        Dx = spline_slope_matrix(self.x)
        Dy = spline_slope_matrix(self.y)
        f = self.values
        fx = Dx @ f
        fy = f @ Dy.T
        fxy = Dx @ f @ Dy.T
        hx = np.diff(self.x)[:, None]
        hy = np.diff(self.y)[None, :]
        # Hermite data per cell, G[..., a, b] with a over [p0, p1, hx d0, hx d1] in x, b likewise in y
        G = np.empty((self.x.size - 1, self.y.size - 1, 4, 4))
        for a, (ia, da) in enumerate(((0, 0), (1, 0), (0, 1), (1, 1))):
            for b, (jb, db) in enumerate(((0, 0), (1, 0), (0, 1), (1, 1))):
                src = (f, fy, fx, fxy)[da * 2 + db]
                block = src[ia:src.shape[0] - 1 + ia, jb:src.shape[1] - 1 + jb]
                scale = (hx if da else 1.0) * (hy if db else 1.0)
                G[:, :, a, b] = block * scale
        H = _HERMITE_TO_MONOMIAL
        #: monomial coefficients per cell: f = sum_pq C[i, j, p, q] t^p u^q
        self.coefficients = np.einsum("pa,ijab,qb->ijpq", H, G, H)
        self._flat = np.ascontiguousarray(self.coefficients.reshape(*self.coefficients.shape[:2], 16))

    def contains(self, x, y, tol: float = 1e-12) -> np.ndarray:
        x = np.asarray(x, dtype=float)
        y = np.asarray(y, dtype=float)
        sx = tol * (self.x[-1] - self.x[0])
        sy = tol * (self.y[-1] - self.y[0])
        return ((x >= self.x[0] - sx) & (x <= self.x[-1] + sx) & (y >= self.y[0] - sy) & (y <= self.y[-1] + sy))

    def _evaluate(self, x, y, with_slopes: bool):
        x, y = np.broadcast_arrays(np.asarray(x, dtype=float), np.asarray(y, dtype=float))
        shape = x.shape
        xs = np.ascontiguousarray(x, dtype=np.float64).ravel()
        ys = np.ascontiguousarray(y, dtype=np.float64).ravel()
        f = np.empty(xs.size)
        fx = np.empty(xs.size if with_slopes else 0)
        fy = np.empty(xs.size if with_slopes else 0)
        evaluate(self.x, self.y, self._flat, xs, ys, f, fx, fy, with_slopes)
        if not with_slopes:
            return f.reshape(shape)
        return f.reshape(shape), fx.reshape(shape), fy.reshape(shape)

    def __call__(self, x, y) -> np.ndarray:
        return self._evaluate(x, y, False)

    def partials(self, x, y) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(f, df/dx, df/dy)`` of the interpolant at ``(x, y)``."""
        return self._evaluate(x, y, True)


class RotorSurfaces:
    """Cp, Ct and Cq of one rotor as smooth functions of (TSR, pitch [rad])."""

    def __init__(self, performance: RotorPerformance):
        self.performance = performance
        self.source = performance.source
        self.tsr = performance.tsr
        self.pitch = performance.pitch
        self.cp = BicubicSurface(performance.tsr, performance.pitch, performance.cp, f"{performance.source}: Cp")
        self.ct = BicubicSurface(performance.tsr, performance.pitch, performance.ct, f"{performance.source}: Ct")
        self.cq = BicubicSurface(performance.tsr, performance.pitch, performance.cq, f"{performance.source}: Cq")

    @property
    def tsr_range(self) -> tuple[float, float]:
        return float(self.tsr[0]), float(self.tsr[-1])

    @property
    def pitch_range(self) -> tuple[float, float]:
        return float(self.pitch[0]), float(self.pitch[-1])

    def check_on_surface(self, tsr, pitch, what: str = "operating point") -> None:
        """Raise :class:`TuningError` naming the first point outside the table."""
        tsr = np.atleast_1d(np.asarray(tsr, dtype=float))
        pitch = np.atleast_1d(np.asarray(pitch, dtype=float))
        tsr, pitch = np.broadcast_arrays(tsr, pitch)
        inside = self.cp.contains(tsr, pitch)
        if not np.all(inside):
            k = int(np.flatnonzero(~inside)[0])
            lo_t, hi_t = self.tsr_range
            lo_p, hi_p = self.pitch_range
            raise TuningError(
                f"{what} outside the rotor performance surface {self.source}: TSR {tsr[k]:.4g} "
                f"(table {lo_t:g} to {hi_t:g}), pitch {math.degrees(pitch[k]):.4g} deg "
                f"(table {math.degrees(lo_p):g} to {math.degrees(hi_p):g} deg)")


@dataclass(frozen=True)
class AeroPartials:
    """Aerodynamic torque and thrust and their partial derivatives at given (omega_r, v, beta).

    Derivatives are with respect to ROTOR speed omega_r [rad/s], rotor-averaged
    wind speed v [m/s] and blade pitch beta [rad].  The generator-speed
    derivatives of eq:rotor_lin and eq:ptfm_lin are these divided by N_g.
    """

    torque: np.ndarray  # tau_a [N m], low-speed shaft
    thrust: np.ndarray  # F_a [N]
    dtorque_domega: np.ndarray  # [N m s/rad]
    dtorque_dv: np.ndarray  # [N m s/m]
    dtorque_dbeta: np.ndarray  # [N m/rad]
    dthrust_domega: np.ndarray  # [N s/rad]
    dthrust_dv: np.ndarray  # [N s/m]
    dthrust_dbeta: np.ndarray  # [N/rad]
    tsr: np.ndarray
    cp: np.ndarray
    ct: np.ndarray


def _positive(name: str, value) -> np.ndarray:
    a = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(a)) or np.any(a <= 0.0):
        bad = a[~(np.isfinite(a) & (a > 0.0))] if a.ndim else a
        raise TuningError(f"{name} must be finite and > 0, found {np.atleast_1d(bad)[0]!r}")
    return a


class RotorAerodynamics:
    """Aerodynamic torque (eq:rotor) and thrust (eq:ptfm) of a rotor on its performance surfaces."""

    def __init__(self, surfaces: RotorSurfaces, rotor_radius: float, air_density: float):
        self.surfaces = surfaces
        self.rotor_radius = float(_positive("rotor radius", rotor_radius))
        self.air_density = float(_positive("air density", air_density))
        self.area = math.pi * self.rotor_radius ** 2

    def tip_speed_ratio(self, omega_r, v) -> np.ndarray:
        omega_r = _positive("rotor speed omega", omega_r)
        v = _positive("wind speed v", v)
        return omega_r * self.rotor_radius / v

    def torque(self, omega_r, v, beta) -> np.ndarray:
        """tau_a = 0.5 rho pi R^2 v^3 Cp(lambda, beta) / omega_r on the low-speed shaft (eq:rotor)."""
        lam = self.tip_speed_ratio(omega_r, v)
        q = 0.5 * self.air_density * self.area
        return q * np.asarray(v) ** 3 * self.surfaces.cp(lam, beta) / np.asarray(omega_r)

    def thrust(self, omega_r, v, beta) -> np.ndarray:
        """F_a = 0.5 rho pi R^2 v^2 Ct(lambda, beta) (eq:ptfm)."""
        lam = self.tip_speed_ratio(omega_r, v)
        q = 0.5 * self.air_density * self.area
        return q * np.asarray(v) ** 2 * self.surfaces.ct(lam, beta)

    def partials(self, omega_r, v, beta, check: bool = True) -> AeroPartials:
        """Torque, thrust and their analytic partial derivatives (terms of eq:rotor_lin, eq:ptfm_lin).

        With q = 0.5 rho pi R^2 and lambda = omega R / v (d lambda/d omega = R/v,
        d lambda/d v = -lambda/v):

        * d tau/d omega = q v^3 (Cp_lambda R / v - Cp / omega) / omega
        * d tau/d v     = q v^2 (3 Cp - lambda Cp_lambda) / omega
        * d tau/d beta  = q v^3 Cp_beta / omega
        * d F/d omega   = q v R Ct_lambda
        * d F/d v       = q v (2 Ct - lambda Ct_lambda)
        * d F/d beta    = q v^2 Ct_beta
        """
        omega = _positive("rotor speed omega", omega_r)
        v = _positive("wind speed v", v)
        beta = np.asarray(beta, dtype=float)
        R = self.rotor_radius
        lam = omega * R / v
        if check:
            self.surfaces.check_on_surface(lam, beta)
        cp, cp_l, cp_b = self.surfaces.cp.partials(lam, beta)
        ct, ct_l, ct_b = self.surfaces.ct.partials(lam, beta)
        q = 0.5 * self.air_density * self.area
        v2 = v * v
        v3 = v2 * v
        return AeroPartials(
            torque=q * v3 * cp / omega,
            thrust=q * v2 * ct,
            dtorque_domega=q * v3 * (cp_l * R / v - cp / omega) / omega,
            dtorque_dv=q * v2 * (3.0 * cp - lam * cp_l) / omega,
            dtorque_dbeta=q * v3 * cp_b / omega,
            dthrust_domega=q * v * R * ct_l,
            dthrust_dv=q * v * (2.0 * ct - lam * ct_l),
            dthrust_dbeta=q * v2 * ct_b,
            tsr=lam, cp=cp, ct=ct)

    def partials_finite_difference(self, omega_r, v, beta, relative_step: float = 1e-6) -> AeroPartials:
        """The same partials by central differences of :meth:`torque` and :meth:`thrust`.

        A slower cross-check of :meth:`partials` (and the comparison variant in
        bench/bench_tuning.py).
        """
        omega = _positive("rotor speed omega", omega_r)
        v = _positive("wind speed v", v)
        beta = np.asarray(beta, dtype=float)
        self.surfaces.check_on_surface(omega * self.rotor_radius / v, beta)
        ho = relative_step * omega
        hv = relative_step * v
        hb = relative_step * np.maximum(np.abs(beta), 0.1)

        def central(fun, dw, dv, db, h):
            return (fun(omega + dw, v + dv, beta + db) - fun(omega - dw, v - dv, beta - db)) / (2.0 * h)

        lam = omega * self.rotor_radius / v
        return AeroPartials(
            torque=self.torque(omega, v, beta), thrust=self.thrust(omega, v, beta),
            dtorque_domega=central(self.torque, ho, 0.0, 0.0, ho),
            dtorque_dv=central(self.torque, 0.0, hv, 0.0, hv),
            dtorque_dbeta=central(self.torque, 0.0, 0.0, hb, hb),
            dthrust_domega=central(self.thrust, ho, 0.0, 0.0, ho),
            dthrust_dv=central(self.thrust, 0.0, hv, 0.0, hv),
            dthrust_dbeta=central(self.thrust, 0.0, 0.0, hb, hb),
            tsr=lam, cp=self.surfaces.cp(lam, beta), ct=self.surfaces.ct(lam, beta))
