"""Peak shaving and the wind speed estimator's poles, from the steady operating curve.

The steady curve (:func:`steady_curve`) is the turbine's stationary solution of eq:rotor
over a wind speed grid: below rated, fine pitch (``actuators.pitch_min``) and the rotor
speed where the k-omega^2 torque balances the aerodynamic torque,
``tau_a(omega_r, v, beta_min) = N_g k (N_g omega_r)^2`` (held within
[``turbine.min_rotor_speed``, ``turbine.rated_rotor_speed``]); above rated, rated speed and
the steady pitch of :func:`~discon_py.tuning.operating_points.steady_pitch`.

**Peak shaving** (:func:`peak_shaving_table`, the rule of ROSCO's toolbox, Abbas et al. 2022,
WES 7, sect. 2.5): the thrust limit is ``F_lim = r max_v F_a(v)`` over the steady curve,
``r = tuning.peak_shaving_thrust_ratio`` (ROSCO's ``ps_percent``, 0.8); at each wind speed
the minimum pitch is the pitch at which the thrust at the steady rotor speed equals F_lim,
``F_a(omega_r(v), v, beta_min(v)) = F_lim`` (eq:ptfm's F_a), or ``actuators.pitch_min``
where even fine pitch stays below the limit.  Near rated wind that lifts the minimum above
the steady pitch (the thrust peak is shaved in steady wind); elsewhere it sits below the
steady pitch and only stops the pitch loop from reaching fine pitch in a lull, where thrust
would overshoot the limit.  The law reads the table on the low-passed wind estimate
(:mod:`discon_py.law.blocks.peak_shaving`).

**Estimator poles** (:func:`estimator_poles`): the extended Kalman filter's first-order rotor
model uses ``A(v) = (d tau_a / d omega_r) / J`` at the steady point (1/s, the rotor-speed
row of eq:rotor_lin without the torque law's slope, as ROSCO's ``WE_FOPoles``).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np

from ..aero.surfaces import RotorAerodynamics, RotorSurfaces
from ..errors import TuningError
from .linear_model import drivetrain_inertia
from .operating_points import rated_shaft_torque, steady_pitch


@dataclass(frozen=True)
class SteadyCurve:
    """Steady rotor speed, pitch and thrust per wind speed (region 2 and above rated)."""

    wind_speed: np.ndarray  # m/s
    rotor_speed: np.ndarray  # rad/s
    pitch: np.ndarray  # rad
    thrust: np.ndarray  # N
    above_rated: np.ndarray  # bool


def _bisect(fun, lo: float, hi: float, iterations: int = 100) -> float:
    f_lo = fun(lo)
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        f_mid = fun(mid)
        if (f_mid > 0.0) == (f_lo > 0.0):
            lo, f_lo = mid, f_mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def steady_curve(values: Mapping[str, Any], surfaces: RotorSurfaces, wind_speeds) -> SteadyCurve:
    """The stationary solution of eq:rotor at each wind speed (module docstring)."""
    v = np.atleast_1d(np.asarray(wind_speeds, dtype=float))
    aero = RotorAerodynamics(surfaces, values["rotor_radius"], values["air_density"])
    n_g = float(values["gearbox_ratio"])
    k = float(values["k_omega2"])
    omega_rated = float(values["rated_rotor_speed"])
    omega_min = float(values["min_rotor_speed"])
    beta_min = float(values["pitch_min"])
    torque_rated = rated_shaft_torque(values)
    speed = np.empty_like(v)
    pitch = np.empty_like(v)
    above = np.zeros(v.shape, dtype=bool)
    for i, w in enumerate(v):
        def surplus(om, w=w):
            return float(aero.torque(om, w, beta_min)) - min(n_g * k * (n_g * om) ** 2, torque_rated)

        # fine pitch would accelerate a rated rotor: above rated (a rated rotor beyond the table's largest
        # tip-speed ratio is in light wind, below rated, whatever the extrapolated surface says)
        within = omega_rated * float(values["rotor_radius"]) / w <= float(surfaces.tsr[-1])
        if within and surplus(omega_rated) >= 0.0:
            above[i] = True
            speed[i] = omega_rated
            pitch[i] = float(steady_pitch(aero, omega_rated, w, torque_rated, beta_min, values["pitch_max"])[0])
            continue
        lo = max(omega_min, float(surfaces.tsr[0]) * w / float(values["rotor_radius"]))
        speed[i] = lo if surplus(lo) <= 0.0 else _bisect(surplus, lo, omega_rated)
        pitch[i] = beta_min
    thrust = np.asarray(aero.thrust(speed, v, pitch), dtype=float)
    return SteadyCurve(v, speed, pitch, thrust, above)


def peak_shaving_wind_speeds(values: Mapping[str, Any], count: int) -> np.ndarray:
    """The tables' grid: ``count`` speeds from cut-in to cut-out."""
    return np.linspace(float(values["cut_in_wind_speed"]), float(values["cut_out_wind_speed"]), int(count))


def peak_shaving_table(values: Mapping[str, Any], surfaces: RotorSurfaces, thrust_ratio: float,
                       wind_speeds) -> tuple[np.ndarray, np.ndarray, float]:
    """(wind speeds, minimum pitch per speed [rad], thrust limit F_lim [N]) (module docstring)."""
    if not (math.isfinite(thrust_ratio) and 0.0 < thrust_ratio <= 1.0):
        raise TuningError(f"tuning.peak_shaving_thrust_ratio must be in (0, 1], found {thrust_ratio!r}")
    curve = steady_curve(values, surfaces, wind_speeds)
    # the peak of the whole operating range, whatever the table's grid
    dense = steady_curve(values, surfaces, np.linspace(float(values["cut_in_wind_speed"]),
                                                       float(values["cut_out_wind_speed"]), 400))
    limit = float(thrust_ratio) * float(max(dense.thrust.max(), curve.thrust.max()))
    aero = RotorAerodynamics(surfaces, values["rotor_radius"], values["air_density"])
    floor = float(values["pitch_min"])
    top = min(float(values["pitch_max"]), float(surfaces.pitch[-1]))
    out = np.full(curve.wind_speed.shape, floor)
    for i, (w, om) in enumerate(zip(curve.wind_speed, curve.rotor_speed)):
        def excess(beta, w=w, om=om):
            return float(aero.thrust(om, w, beta)) - limit

        if excess(floor) <= 0.0:
            continue
        if excess(top) > 0.0:
            raise TuningError(f"peak shaving: even {math.degrees(top):.1f} deg of pitch keeps the thrust above "
                              f"{limit:.4g} N at {w:g} m/s")
        out[i] = _bisect(excess, floor, top)
    return curve.wind_speed, out, limit


def estimator_poles(values: Mapping[str, Any], surfaces: RotorSurfaces, wind_speeds) -> tuple[np.ndarray, np.ndarray]:
    """(wind speeds, A(v) = (d tau_a / d omega_r) / J [1/s]) at the steady curve (module docstring)."""
    curve = steady_curve(values, surfaces, wind_speeds)
    aero = RotorAerodynamics(surfaces, values["rotor_radius"], values["air_density"])
    partials = aero.partials(curve.rotor_speed, curve.wind_speed, curve.pitch, check=False)
    return curve.wind_speed, np.asarray(partials.dtorque_domega, dtype=float) / drivetrain_inertia(values)
