"""The plant's state equations: the rotor's (eq:rotor) and the structure's rates, the actuators'
under the held commands, dx/dt in all and the algebraic outputs (:data:`~discon_py.plant.layout.Y`).

Rotor (eq:rotor, on the low-speed shaft, rigid drivetrain, omega_g = N_g omega_r)::

    J omega_r' = tau_a(omega_r, v_r, beta) - N_g tau_g,     J = J_rotor + N_g^2 J_generator

(the aerodynamic torque of :mod:`discon_py.plant.rotor_aerodynamics`; the structure's rates of
:mod:`discon_py.plant.rigid_platform`, the actuators' of :mod:`discon_py.plant.actuators`).
"""
from __future__ import annotations

import numpy as np
from numba import njit

from .actuators import ballast_moment, command_rates
from .layout import Q, U, X, Y
from .line_loads import cable_record
from .rigid_platform import structure_accelerations
from .rotor_aerodynamics import aero, relative_wind
from .tower_mode import tower_base_moment


@njit(cache=True, inline="always", error_model="numpy")
def body_rates(q, x, u, v, tau_a, thrust, dx):
    """The rotor's and the structure's entries of dx/dt given the aerodynamic torque and thrust at
    ``x``, the wind ``v`` and the wave excitation in ``u`` (they do not depend on the commands);
    returns phi''."""
    # eq:rotor (low-speed shaft)
    dx[X.rotor_speed] = (tau_a - q[Q.gearbox_ratio] * x[X.generator_torque]) * q[Q.inverse_drivetrain_inertia]
    # eq:ptfm with the simulator's quadratic damping, coupled to surge and the tower mode
    surge_ddot, phi_ddot, d_ddot = structure_accelerations(q, x, thrust, u[U.wave_surge_force],
                                                           u[U.wave_pitch_moment], v, u[U.rotor_tilt_moment])
    dx[X.platform_pitch] = x[X.platform_pitch_rate]
    dx[X.platform_pitch_rate] = phi_ddot
    dx[X.platform_surge] = x[X.platform_surge_rate]
    dx[X.platform_surge_rate] = surge_ddot
    dx[X.tower_deflection] = x[X.tower_deflection_rate]
    dx[X.tower_deflection_rate] = d_ddot
    return phi_ddot


@njit(cache=True, error_model="numpy")
def rates(q, x, u, v, tau_a, thrust, dx):
    """dx/dt given the aerodynamic torque and thrust at ``x`` (:func:`body_rates` and
    :func:`command_rates`); returns phi''."""
    phi_ddot = body_rates(q, x, u, v, tau_a, thrust, dx)
    command_rates(q, x, u, dx)
    return phi_ddot


@njit(cache=True, inline="always", error_model="numpy")
def derivatives(q, tsr_grid, pitch_grid, coef, x, v, u, dx):
    """dx/dt of the plant (:mod:`discon_py.plant`) at state ``x``, wind ``v`` and commands ``u``; returns phi''."""
    tau_a, thrust, _ = aero(q, tsr_grid, pitch_grid, coef, x[X.rotor_speed], relative_wind(q, x, v),
                            x[X.blade_pitch])
    return rates(q, x, u, v, tau_a, thrust, dx)


@njit(cache=True, error_model="numpy")
def outputs(q, tsr_grid, pitch_grid, coef, x, v, u, y, scratch):
    """Fill ``y`` (offsets :data:`Y`) at state ``x``, wind ``v``, commands ``u``.

    ``scratch`` is an N_STATES work vector (receives dx/dt)."""
    h_t = q[Q.thrust_lever]
    v_r = relative_wind(q, x, v)
    tau_a, thrust, lam = aero(q, tsr_grid, pitch_grid, coef, x[X.rotor_speed], v_r,
                              x[X.blade_pitch])
    phi_ddot = rates(q, x, u, v, tau_a, thrust, scratch)
    omega_g = q[Q.gearbox_ratio] * x[X.rotor_speed]
    y[Y.aero_torque] = tau_a
    y[Y.thrust] = thrust
    y[Y.relative_wind] = v_r
    y[Y.tip_speed_ratio] = lam
    y[Y.generator_speed] = omega_g
    y[Y.electrical_power] = q[Q.generator_efficiency] * x[X.generator_torque] * omega_g
    y[Y.platform_pitch_acceleration] = phi_ddot
    y[Y.tower_top_acceleration] = scratch[X.platform_surge_rate] + h_t * phi_ddot + scratch[X.tower_deflection_rate]
    y[Y.tower_base_moment] = tower_base_moment(q, x, thrust, scratch, v, u[U.rotor_tilt_moment])
    y[Y.ballast_moment] = ballast_moment(q, x)
    y[Y.cable_moment], y[Y.cable_tension_min], y[Y.cable_tension_max] = cable_record(q, x)


def pack(q: np.ndarray, values) -> None:
    """The drivetrain's entries of the parameter vector ``q``: gearbox ratio, J = J_rotor + N_g^2
    J_generator and its inverse, generator efficiency."""
    v = values
    q[Q.gearbox_ratio] = v["gearbox_ratio"]
    q[Q.drivetrain_inertia] = v["rotor_inertia"] + v["gearbox_ratio"] ** 2 * v["generator_inertia"]
    q[Q.inverse_drivetrain_inertia] = 1.0 / q[Q.drivetrain_inertia]
    q[Q.generator_efficiency] = v["generator_efficiency"]
