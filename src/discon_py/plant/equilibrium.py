"""Steady states of the plant: the operating point at a constant wind under the law's steady commands
and the structure at rest under a steady thrust (:class:`Steady`, :func:`steady_state`,
:func:`static_offsets`), for initial conditions and the tuning's operating points."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .layout import N_COMMANDS, N_STATES, Q, U, X
from .rigid_platform import structure_accelerations


@dataclass
class Steady:
    """A steady operating point of the plant (see :func:`steady_state`)."""

    wind_speed: float
    rotor_speed: float
    blade_pitch: float
    generator_torque: float
    platform_pitch: float
    aero_torque: float
    thrust: float
    region: int  # 2 or 3
    platform_surge: float = 0.0
    tower_deflection: float = 0.0
    tilt_moment: float = 0.0  # the rotor's M_y [N m] the structure is at rest under

    def state(self) -> np.ndarray:
        x = np.zeros(N_STATES)
        x[X.rotor_speed] = self.rotor_speed
        x[X.platform_pitch] = self.platform_pitch
        x[X.platform_surge] = self.platform_surge
        x[X.tower_deflection] = self.tower_deflection
        x[X.blade_pitch] = self.blade_pitch
        x[X.generator_torque] = self.generator_torque
        return x

    def commands(self) -> np.ndarray:
        u = np.zeros(N_COMMANDS)
        u[U.pitch_command] = self.blade_pitch
        u[U.torque_command] = self.generator_torque
        u[U.rotor_tilt_moment] = self.tilt_moment
        return u


def bisect(fun, lo: float, hi: float, tol: float = 1e-12, iterations: int = 200) -> float:
    """A root of ``fun`` between ``lo`` and ``hi`` (where it changes sign) by bisection to ``tol``."""
    f_lo = fun(lo)
    f_hi = fun(hi)
    if f_lo == 0.0:
        return lo
    if f_hi == 0.0:
        return hi
    if (f_lo > 0.0) == (f_hi > 0.0):
        raise ValueError("no sign change")
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        f_mid = fun(mid)
        if (f_mid > 0.0) == (f_lo > 0.0):
            lo, f_lo = mid, f_mid
        else:
            hi = mid
        if hi - lo < tol:
            break
    return 0.5 * (lo + hi)


def steady_state(plant, wind_speed: float, vertical_shear: float = 0.0) -> Steady:
    """Steady state of ``plant`` (:class:`~discon_py.plant.model.Plant`) at a constant wind under the law's
    steady commands.

    Region 3 (above rated): omega_g = rated generator speed, tau_g =
    rated torque (constant torque; constant power gives the same at
    rated speed) and the blade pitch that balances eq:rotor, found by
    bisection on [pitch at maximum torque, pitch_max + 30 deg].
    Region 2 (when even fine pitch cannot absorb rated torque):
    beta = pitch_min and the rotor speed at which tau_a = N_g k omega_g^2,
    by bisection from the table's lowest tip-speed ratio.  The structure at rest with the
    ballast empty and the cables at DeltaL = 0 (:func:`static_offsets`): phi = (h_t F_a + M_rna) / k_t
    to first order without surge and tower mode, the lines' geometry beyond; under the rotor's tilt
    moment M_y = (dF_a/dv) r_s^2 s_z + M_0 at the wind's ``vertical_shear`` s_z [1/s]
    (:mod:`discon_py.plant.rotor_aerodynamics`).
    """
    v = plant.values
    n_g = v["gearbox_ratio"]
    omega_rated = v["rated_rotor_speed"]
    tau_rated = v["rated_generator_torque"]
    p_min = v["pitch_min"]
    W = float(wind_speed)

    def torque_gap(beta):
        return plant.aero(omega_rated, W, beta)[0] - n_g * tau_rated

    region = 3
    if torque_gap(p_min) > 0.0:
        # aero torque decreases with pitch above the pitch of maximum torque
        grid = np.linspace(p_min, v["pitch_max"], 400)
        gaps = np.array([torque_gap(b) for b in grid])
        k = int(np.argmax(gaps))
        lo = grid[k]
        hi = v["pitch_max"] + math.radians(30.0)
        beta = bisect(torque_gap, lo, hi)
        omega = omega_rated
        tau_g = tau_rated
    else:
        region = 2
        beta = p_min
        k_omega2 = v["k_omega2"]

        def gap2(om):
            return plant.aero(om, W, beta)[0] - n_g * min(k_omega2 * (n_g * om) ** 2, tau_rated)

        lo = min(max(plant.tsr[0] * W / v["rotor_radius"], 1e-3), omega_rated)
        omega = bisect(gap2, lo, omega_rated)
        tau_g = min(k_omega2 * (n_g * omega) ** 2, tau_rated)
    tau_a, thrust = plant.aero(omega, W, beta)
    tilt = plant.tilt_moment(omega, W, beta, float(vertical_shear))
    surge, phi, deflection = static_offsets(plant, thrust, wind_speed=W, tilt_moment=tilt)
    return Steady(W, omega, beta, tau_g, phi, tau_a, thrust, region, surge, deflection, tilt)


def static_offsets(plant, thrust: float, ballast_mass: float = 0.0, wind_speed: float = 0.0,
                   tilt_moment: float = 0.0) -> tuple[float, float, float]:
    """(surge, platform pitch, tower deflection) at rest under a steady thrust and the rotor's tilt
    moment ``tilt_moment``, with the ballast water ``ballast_mass`` [kg] moved and the cables at
    DeltaL = 0.

    The root of :func:`structure_accelerations` = 0 over the modelled degrees of freedom (the
    plant's own equations, so the plant stays where it is put), by Newton's method with a
    finite-difference Jacobian from the linear estimate ``phi = (h_t F_a + M_rna) / k_h``."""
    q = plant.q
    minv = plant.inverse_mass_matrix()
    active = [k for k in range(3) if minv[k, k] != 0.0]
    positions = (X.platform_surge, X.platform_pitch, X.tower_deflection)
    x = np.zeros(N_STATES)
    x[X.ballast_mass] = ballast_mass

    def residual(r):
        for k, idx in enumerate(positions):
            x[idx] = r[k]
        return np.array(structure_accelerations(q, x, float(thrust), 0.0, 0.0, float(wind_speed),
                                                float(tilt_moment)))[active]

    r = np.zeros(3)
    r[1] = (q[Q.thrust_pitch_arm] * thrust + q[Q.rna_weight_moment] + q[Q.pitch_moment_offset]
            + tilt_moment) / q[Q.pitch_stiffness]
    steps = np.array([1e-4, 1e-7, 1e-5])
    f = residual(r)
    for _ in range(60):
        jac = np.empty((len(active), len(active)))
        for j, k in enumerate(active):
            rp = r.copy()
            rp[k] += steps[k]
            jac[:, j] = (residual(rp) - f) / steps[k]
        step = np.linalg.solve(jac, -f)
        r[active] += step
        f = residual(r)
        if np.all(np.abs(step) <= 1e-13 * (1.0 + np.abs(r[active]))):
            break
    residual(r)
    return float(r[0]), float(r[1]), float(r[2])


def thrust_pitch_moment(plant, thrust: float) -> float:
    """The thrust's pitch moment about the pitch centre [N m]: F_a (h_t cos tau - o sin tau), h_t F_a
    with the shaft level (:mod:`discon_py.plant.rotor_aerodynamics`, "The thrust
    along the shaft")."""
    return float(plant.q[Q.thrust_pitch_arm]) * float(thrust)


def platform_pitch_at(plant, moment: float, ballast_mass: float = 0.0) -> float:
    """The platform pitch at rest [rad] under a steady thrust of pitch moment ``moment`` [N m]
    (:func:`thrust_pitch_moment`; the thrust also acts on surge and the tower) with the ballast water
    ``ballast_mass`` [kg] moved and the cables at DeltaL = 0 (:func:`static_offsets`)."""
    return static_offsets(plant, float(moment) / plant.q[Q.thrust_pitch_arm], ballast_mass)[1]
