"""Above-rated steady operating points of a turbine on its rotor performance surfaces.

At every mean wind speed ``v`` of a grid above rated, the stationary solution
of eq:rotor has ``omega_g = omega_g,rated``, ``tau_g = tau_g,rated`` and
``d omega_g / dt = 0``, so the steady blade pitch ``beta`` solves

    tau_a(omega_r,rated, v, beta) = N_g tau_g,rated                     (eq:rotor)

Generator efficiency does not enter this balance: ``turbine.rated_generator_torque``
is the (mechanical, air-gap) torque the generator applies to the high-speed
shaft, and ``turbine.generator_efficiency`` converts the resulting mechanical
power ``N_g tau_g omega_r`` into electrical power afterwards.  (For the NREL
5 MW, 43 093.55 N m x 122.9 rad/s x 0.944 = 5.0 MW electrical.)

With the tip-speed ratio fixed by ``lambda = omega_r,rated R / v``, the balance
asks for one power coefficient ``Cp* = N_g tau_g,rated omega_r / (0.5 rho pi R^2 v^3)``;
the pitch is the root of ``Cp(lambda, beta) = Cp*`` on the feathering branch
of the ``lambda`` slice: from the largest Cp at or above ``actuators.pitch_min``
towards larger pitch.  A slice that does not fall monotonically to ``Cp*`` there
has no unique steady pitch and is rejected.

The grid is ``tuning.operating_points`` speeds from ``tuning.wind_speed_min`` to
``tuning.wind_speed_max`` (cut-out when null); when ``wind_speed_min`` is null
the grid starts one step above ``turbine.rated_wind_speed``, i.e.
``linspace(v_rated, v_max, n + 1)[1:]``, the rated point itself excluded.
The grid is normally finer than the study's wind speeds (the paper's dots in
its Fig. 3).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np

from ..aero.surfaces import AeroPartials, RotorAerodynamics, RotorSurfaces
from ..errors import TuningError

DERIVATIVE_METHODS = ("analytic", "finite_difference")


@dataclass(frozen=True)
class OperatingPoints:
    """Steady above-rated operating points and the aerodynamic partials there.

    ``aero`` holds the partial derivatives with respect to ROTOR speed; the
    ``*_domega_g`` properties give them per unit GENERATOR speed, as used in
    eq:rotor_lin, eq:ptfm_lin and eq:ss_model.
    """

    wind_speed: np.ndarray  # v [m/s]
    pitch: np.ndarray  # steady beta [rad]
    rotor_speed: float  # omega_r,rated [rad/s]
    gearbox_ratio: float  # N_g
    generator_torque: float  # tau_g,rated [N m], high-speed shaft
    aero: AeroPartials
    derivative_method: str = "analytic"

    def __len__(self) -> int:
        return int(self.wind_speed.size)

    @property
    def generator_speed(self) -> float:
        return self.rotor_speed * self.gearbox_ratio

    @property
    def tsr(self) -> np.ndarray:
        return self.aero.tsr

    @property
    def dtorque_domega_g(self) -> np.ndarray:
        """d tau_a / d omega_g = (d tau_a / d omega_r) / N_g [N m s/rad]."""
        return self.aero.dtorque_domega / self.gearbox_ratio

    @property
    def dthrust_domega_g(self) -> np.ndarray:
        """d F_a / d omega_g [N s/rad]."""
        return self.aero.dthrust_domega / self.gearbox_ratio

    @property
    def dtorque_dv(self) -> np.ndarray:
        return self.aero.dtorque_dv

    @property
    def dtorque_dbeta(self) -> np.ndarray:
        return self.aero.dtorque_dbeta

    @property
    def dthrust_dv(self) -> np.ndarray:
        return self.aero.dthrust_dv

    @property
    def dthrust_dbeta(self) -> np.ndarray:
        return self.aero.dthrust_dbeta


def wind_speed_grid(values: Mapping[str, Any]) -> np.ndarray:
    """The operating-point wind speeds of a parameter set (see the module docstring)."""
    n = int(values["operating_points"])
    if n < 2:
        raise TuningError(f"tuning.operating_points must be at least 2, found {n}")
    v_max = values["wind_speed_max"]
    v_max = float(values["cut_out_wind_speed"] if v_max is None else v_max)
    v_min = values["wind_speed_min"]
    if v_min is None:
        v_rated = float(values["rated_wind_speed"])
        if not v_max > v_rated:
            raise TuningError(f"tuning.wind_speed_max ({v_max} m/s) must be above the rated wind speed ({v_rated} m/s)")
        return np.linspace(v_rated, v_max, n + 1)[1:]
    v_min = float(v_min)
    if not v_max > v_min:
        raise TuningError(f"tuning.wind_speed_max ({v_max} m/s) must be above tuning.wind_speed_min ({v_min} m/s)")
    return np.linspace(v_min, v_max, n)


def steady_pitch(aero: RotorAerodynamics, rotor_speed: float, wind_speed, torque,
                 pitch_min: float, pitch_max: float, tol: float = 1e-14) -> np.ndarray:
    """Blade pitch at which ``tau_a(rotor_speed, v, beta) = torque`` for every ``v`` (eq:rotor).

    ``torque`` is on the low-speed shaft (``N_g tau_g,rated``; a scalar or one
    value per wind speed).  Vectorised
    over the wind speeds: the Cp slice of each TSR is sampled at the table's
    pitch nodes, the crossing cell is bracketed on the feathering branch, and
    safeguarded Newton steps on the cell's cubic refine the root to ``tol`` rad.
    Raises :class:`TuningError` when the point is below rated, needs more pitch
    than the table or ``pitch_max`` allows, lies off the TSR range, or the
    slice is not monotonic.
    """
    surfaces: RotorSurfaces = aero.surfaces
    v = np.atleast_1d(np.asarray(wind_speed, dtype=float))
    omega = float(rotor_speed)
    if not (math.isfinite(omega) and omega > 0.0):
        raise TuningError(f"rated rotor speed omega must be finite and > 0, found {rotor_speed!r}")
    torque = np.broadcast_to(np.asarray(torque, dtype=float), v.shape)
    if not np.all(np.isfinite(torque) & (torque > 0.0)):
        raise TuningError(f"rated torque must be finite and > 0, found {torque.min()!r}")
    lam = aero.tip_speed_ratio(omega, v)
    lo_t, hi_t = surfaces.tsr_range
    off = (lam < lo_t) | (lam > hi_t)
    if np.any(off):
        k = int(np.flatnonzero(off)[0])
        raise TuningError(
            f"rated point outside the rotor performance surface {surfaces.source}: at {v[k]:g} m/s and rated "
            f"rotor speed {omega:g} rad/s the TSR is {lam[k]:.4g}, the table covers {lo_t:g} to {hi_t:g}")
    lo_p, hi_p = surfaces.pitch_range
    beta_lo = max(float(pitch_min), lo_p)
    beta_hi = min(float(pitch_max), hi_p)
    if not beta_hi > beta_lo:
        raise TuningError(
            f"no pitch range to search: actuators.pitch_min..pitch_max ({pitch_min:g}..{pitch_max:g} rad) and "
            f"the table's pitch range ({lo_p:g}..{hi_p:g} rad) do not overlap")
    inner = surfaces.pitch[(surfaces.pitch > beta_lo) & (surfaces.pitch < beta_hi)]
    nodes = np.concatenate(([beta_lo], inner, [beta_hi]))
    q = 0.5 * aero.air_density * aero.area
    cp_target = torque * omega / (q * v ** 3)
    cp = surfaces.cp(lam[:, None], nodes[None, :])
    start = np.argmax(cp, axis=1)
    rows = np.arange(v.size)
    below = cp[rows, start] < cp_target
    if np.any(below):
        k = int(np.flatnonzero(below)[0])
        raise TuningError(
            f"wind speed {v[k]:g} m/s is below rated on {surfaces.source}: at rated rotor speed {omega:g} rad/s "
            f"(TSR {lam[k]:.4g}) the largest Cp for pitch >= {beta_lo:g} rad is {cp[k, start[k]]:.4g}, rated torque "
            f"needs {cp_target[k]:.4g}; raise tuning.wind_speed_min")
    idx = np.arange(nodes.size)
    crossing = (idx[None, :] > start[:, None]) & (cp <= cp_target[:, None])
    none = ~crossing.any(axis=1)
    if np.any(none):
        k = int(np.flatnonzero(none)[0])
        raise TuningError(
            f"rated point outside the rotor performance surface {surfaces.source}: at {v[k]:g} m/s (TSR "
            f"{lam[k]:.4g}) even pitch {math.degrees(beta_hi):.4g} deg leaves Cp {cp[k, -1]:.4g} above the "
            f"{cp_target[k]:.4g} rated torque needs (the table or actuators.pitch_max ends too early)")
    k_cross = np.argmax(crossing, axis=1)
    rising = np.diff(cp, axis=1) >= 0.0
    j = idx[None, :-1]
    span = (j >= start[:, None]) & (j < k_cross[:, None])
    bad = (rising & span).any(axis=1)
    if np.any(bad):
        k = int(np.flatnonzero(bad)[0])
        jj = int(np.flatnonzero(rising[k] & span[k])[0])
        raise TuningError(
            f"non-monotonic Cp slice on {surfaces.source}: at TSR {lam[k]:.4g} ({v[k]:g} m/s) Cp rises from "
            f"{cp[k, jj]:.4g} to {cp[k, jj + 1]:.4g} between pitch {math.degrees(nodes[jj]):.4g} and "
            f"{math.degrees(nodes[jj + 1]):.4g} deg on the way to the rated Cp {cp_target[k]:.4g}, so the steady "
            f"pitch is not unique")
    lo = nodes[k_cross - 1].copy()
    hi = nodes[k_cross].copy()
    beta = 0.5 * (lo + hi)
    for _ in range(200):
        f, _, fb = surfaces.cp.partials(lam, beta)
        g = f - cp_target
        pos = g > 0.0
        lo = np.where(pos, beta, lo)
        hi = np.where(pos, hi, beta)
        with np.errstate(divide="ignore", invalid="ignore"):
            newton = beta - g / fb
        ok = (fb < 0.0) & (newton > lo) & (newton < hi)
        nxt = np.where(g == 0.0, beta, np.where(ok, newton, 0.5 * (lo + hi)))
        step = np.abs(nxt - beta)
        beta = nxt
        if np.all(step <= tol):
            break
    f, _, fb = surfaces.cp.partials(lam, beta)
    off = np.abs(f - cp_target) > 1e-10 * np.abs(cp_target)
    if np.any(off):
        k = int(np.flatnonzero(off)[0])
        raise TuningError(f"steady pitch at {v[k]:g} m/s did not converge (Cp {f[k]:.12g}, needs {cp_target[k]:.12g})")
    flat = ~(fb < 0.0)
    if np.any(flat):
        k = int(np.flatnonzero(flat)[0])
        raise TuningError(
            f"non-monotonic Cp slice on {surfaces.source}: at TSR {lam[k]:.4g} ({v[k]:g} m/s) dCp/dpitch is "
            f"{fb[k]:.4g} >= 0 at the steady pitch {math.degrees(beta[k]):.4g} deg")
    return beta


def rated_shaft_torque(values: Mapping[str, Any]) -> float:
    """Aerodynamic torque of the stationary above-rated solution: N_g tau_g,rated (eq:rotor)."""
    return float(values["gearbox_ratio"]) * float(values["rated_generator_torque"])


def find_operating_points(values: Mapping[str, Any], surfaces: RotorSurfaces,
                          wind_speeds=None, derivative_method: str = "analytic") -> OperatingPoints:
    """Steady pitch and aerodynamic partials at each wind speed of the grid.

    ``values`` is a :attr:`ParameterSet.values` mapping (or anything with the
    same names).  ``derivative_method`` is ``"analytic"`` (derivatives of the
    bicubic interpolant) or ``"finite_difference"`` (central differences,
    slower; for comparison).
    """
    if derivative_method not in DERIVATIVE_METHODS:
        raise TuningError(f"derivative_method must be one of {DERIVATIVE_METHODS}, found {derivative_method!r}")
    v = wind_speed_grid(values) if wind_speeds is None else np.atleast_1d(np.asarray(wind_speeds, dtype=float))
    if v.size and (not np.all(np.isfinite(v)) or np.any(v <= 0.0)):
        raise TuningError(f"wind speeds must be finite and > 0, found {v[~(np.isfinite(v) & (v > 0))][0]!r}")
    aero = RotorAerodynamics(surfaces, values["rotor_radius"], values["air_density"])
    omega = float(values["rated_rotor_speed"])
    torque = rated_shaft_torque(values)
    beta = steady_pitch(aero, omega, v, torque, values["pitch_min"], values["pitch_max"])
    if np.any(np.diff(beta) <= 0.0):
        k = int(np.flatnonzero(np.diff(beta) <= 0.0)[0])
        raise TuningError(
            f"steady pitch does not increase with wind speed: {beta[k]:.6g} rad at {v[k]:g} m/s, "
            f"{beta[k + 1]:.6g} rad at {v[k + 1]:g} m/s; the schedule needs strictly increasing pitch")
    if derivative_method == "analytic":
        partials = aero.partials(np.full_like(v, omega), v, beta)
    else:
        partials = aero.partials_finite_difference(np.full_like(v, omega), v, beta)
    return OperatingPoints(wind_speed=v, pitch=beta, rotor_speed=omega,
                           gearbox_ratio=float(values["gearbox_ratio"]),
                           generator_torque=float(values["rated_generator_torque"]),
                           aero=partials, derivative_method=derivative_method)
