"""The actuators' dynamics: blade pitch, generator torque, ballast water and the cable winches, their
limits, and the law's allocation model of the cables' moment.

Actuators
---------

* blade pitch, second order with rate and position limits:
  ``beta'' = w_a^2 (sat(beta_c) - beta) - 2 zeta_a w_a beta_rate`` and
  ``beta' = sat(beta_rate, +-pitch_rate_max)``; after every step the rate
  state is clamped to the rate limit and the angle to [pitch_min, pitch_max]
  (the rate is zeroed when it pushes into a position limit);
* generator torque, first-order lag: ``tau_g' = (tau_g,c - tau_g) / T_tau``;
* ballast (eq:ballast), the water moved m_b with the ballast lever l_b, ``M_b = g l_b m_b``:
  ``m_b' = sat((sat(M_b,c / (g l_b), +-m_max) - m_b) / T_b, +-pump_rate_max)``
  (m_max = actuators.ballast_water_max, the pump rate actuators.ballast_pump_rate_max;
  the projection keeps |m_b| <= m_max);
* cables, the winches' length changes with a first-order lag, the rate limit and the
  length range: ``DeltaL_i' = sat((sat(DeltaL_c,i, L_min, L_max) - DeltaL_i) / T_c,
  +-cable_length_rate_max)`` (the projection keeps DeltaL_i in [L_min, L_max]); the
  moment is the lines' (:mod:`discon_py.plant.line_loads`), not the law's allocation model ``sum_i g_i DeltaL_i``,
  ``g_i = cable_moment_per_length cos(cable_first_azimuth + 2 pi (i - 1) / n)``
  (:func:`cable_moment`), which the shipped files make agree with the lines at
  rest (tests/test_plant.py).

The rotor does not turn backwards: the projection after each step holds
``omega_r >= 0`` (a parked rotor whose generator torque exceeds the
aerodynamic torque stays parked instead of being motored in reverse).

Ballast (eq:ballast)
--------------------
The law shares its moment M_b between the columns as the least-norm column loads (x_i =
r_b cos a_i, :mod:`discon_py.law.blocks.ballast`): column i gains the water mass
``M_b x_i / (g sum_j x_j^2)``.  The water moved (pumped) is the larger of the mass gained and
the mass lost, ``m_b = |M_b| max(sum x_i^+, sum x_i^-) / (g sum x_j^2)``, so

    M_b = g l_b m_b,    l_b = sum_j x_j^2 / max(sum_j x_j^+, sum_j x_j^-)     (the ballast lever)

(1.5 r_b for three columns: the water leaves one column and is shared by the other two, or
the reverse).  The simulator's ballast state is the signed m_b (kg), moved at most
actuators.ballast_pump_rate_max (kg/s) and never beyond actuators.ballast_water_max (kg).
"""
from __future__ import annotations

import math
from typing import Any, Mapping

import numpy as np
from numba import njit

from .frame import GRAVITY
from .layout import ACTUATOR_CAPACITY, Q, U, X


@njit(cache=True, inline="always", error_model="numpy")
def _sat(x, lo, hi):
    return lo if x < lo else (hi if x > hi else x)


@njit(cache=True, inline="always", error_model="numpy")
def ballast_moment(q, x):
    """M_b = g l_b m_b (eq:ballast) [N m]."""
    return q[Q.ballast_moment_per_mass] * x[X.ballast_mass]


@njit(cache=True, inline="always", error_model="numpy")
def actuator_rates(q, x, u, dx):
    """dm_b/dt and dDeltaL_i/dt of the ballast and cable actuators (module docstring)."""
    water = q[Q.ballast_water_max]
    pump = q[Q.ballast_pump_rate_max]
    target = _sat(u[U.ballast_moment_command] * q[Q.ballast_mass_per_moment], -water, water)
    dx[X.ballast_mass] = _sat((target - x[X.ballast_mass]) * q[Q.ballast_inverse_lag], -pump, pump)
    n = int(q[Q.cable_count])
    lo = q[Q.cable_length_min]
    hi = q[Q.cable_length_max]
    rate = q[Q.cable_length_rate_max]
    inverse_lag = q[Q.cable_inverse_lag]
    for i in range(n):
        target = _sat(u[U.cable_length_command_1 + i], lo, hi)
        dx[X.cable_length_1 + i] = _sat((target - x[X.cable_length_1 + i]) * inverse_lag, -rate, rate)
    for i in range(n, ACTUATOR_CAPACITY):
        dx[X.cable_length_1 + i] = 0.0


@njit(cache=True, inline="always", error_model="numpy")
def command_rates(q, x, u, dx):
    """The actuators' entries of dx/dt under the commands ``u``: blade pitch, generator torque,
    ballast water and cable lengths (module docstring)."""
    # pitch actuator: second order, rate limited
    rate_max = q[Q.pitch_rate_max]
    w = q[Q.pitch_actuator_frequency]
    target = _sat(u[U.pitch_command], q[Q.pitch_min], q[Q.pitch_max])
    beta_rate = x[X.blade_pitch_rate]
    dx[X.blade_pitch] = _sat(beta_rate, -rate_max, rate_max)
    dx[X.blade_pitch_rate] = w * w * (target - x[X.blade_pitch]) - 2.0 * q[Q.pitch_actuator_damping] * w * beta_rate
    # generator torque lag
    dx[X.generator_torque] = (u[U.torque_command] - x[X.generator_torque]) * q[Q.torque_inverse_lag]
    # ballast water and cable lengths: lag, rate limit, authority
    actuator_rates(q, x, u, dx)


@njit(cache=True, error_model="numpy")
def project(q, x):
    """Apply the actuators' position and rate limits (and omega_r >= 0) to a state after a step."""
    rate_max = q[Q.pitch_rate_max]
    r = x[X.blade_pitch_rate]
    if r > rate_max:
        r = rate_max
    elif r < -rate_max:
        r = -rate_max
    b = x[X.blade_pitch]
    if b <= q[Q.pitch_min]:
        b = q[Q.pitch_min]
        if r < 0.0:
            r = 0.0
    elif b >= q[Q.pitch_max]:
        b = q[Q.pitch_max]
        if r > 0.0:
            r = 0.0
    x[X.blade_pitch] = b
    x[X.blade_pitch_rate] = r
    if x[X.rotor_speed] < 0.0:
        x[X.rotor_speed] = 0.0  # the rotor does not turn backwards (see the module docstring)
    water = q[Q.ballast_water_max]
    x[X.ballast_mass] = _sat(x[X.ballast_mass], -water, water)
    lo = q[Q.cable_length_min]
    hi = q[Q.cable_length_max]
    for i in range(int(q[Q.cable_count])):
        x[X.cable_length_1 + i] = _sat(x[X.cable_length_1 + i], lo, hi)


@njit(cache=True, error_model="numpy")
def cable_moment(q, delta_lengths):
    """M_c,c = sum_i g_i DeltaL_i: the moment the law's allocation model (cable_moment_per_length)
    expects of the length changes (the plant's lines give
    :func:`discon_py.plant.line_loads.cable_pitch_moment`)."""
    m = 0.0
    for i in range(int(q[Q.cable_count])):
        m += q[Q.cable_gain + i] * delta_lengths[i]
    return m


# -------------------------------------------------------------------- ballast
def ballast_arms(values: Mapping[str, Any]) -> tuple[float, ...]:
    """x_i = r_b cos a_i: each column's downwind arm [m]."""
    n = int(values["ballast_columns"])
    r = float(values["ballast_column_radius"])
    return tuple(r * math.cos(float(values["ballast_first_azimuth"]) + 2.0 * math.pi * i / n) for i in range(n))


def ballast_lever(values: Mapping[str, Any]) -> float:
    """l_b = sum x_i^2 / max(sum x_i^+, sum x_i^-) [m]: M_b = g l_b m_b (eq:ballast)."""
    x = ballast_arms(values)
    positive = sum(v for v in x if v > 0.0)
    negative = -sum(v for v in x if v < 0.0)
    moved = max(positive, negative)
    return sum(v * v for v in x) / moved if moved > 0.0 else 0.0


def ballast_water_max(values: Mapping[str, Any]) -> float:
    """actuators.ballast_water_max, or (null) ballast_moment_max / (g l_b) [kg]."""
    w = values.get("ballast_water_max")
    if w is not None:
        return float(w)
    lever = ballast_lever(values)
    return float(values["ballast_moment_max"]) / (GRAVITY * lever) if lever > 0.0 else 0.0


def ballast_pump_rate_max(values: Mapping[str, Any]) -> float:
    """actuators.ballast_pump_rate_max, or (null) ballast_moment_rate_max / (g l_b) [kg/s]."""
    w = values.get("ballast_pump_rate_max")
    if w is not None:
        return float(w)
    lever = ballast_lever(values)
    return float(values["ballast_moment_rate_max"]) / (GRAVITY * lever) if lever > 0.0 else 0.0


def pack(q: np.ndarray, values) -> None:
    """The actuators' entries of the parameter vector ``q``: the pitch actuator's limits and dynamics,
    the torque lag, the ballast's lever, water and pump rate, the winches' lag and length range and
    the law's per-cable gains g_i."""
    v = values
    q[Q.pitch_min] = v["pitch_min"]
    q[Q.pitch_max] = v["pitch_max"]
    q[Q.pitch_rate_max] = v["pitch_rate_max"]
    q[Q.pitch_actuator_frequency] = v["pitch_actuator_frequency"]
    q[Q.pitch_actuator_damping] = v["pitch_actuator_damping"]
    q[Q.torque_inverse_lag] = 1.0 / v["torque_time_constant"]
    q[Q.ballast_moment_per_mass] = GRAVITY * ballast_lever(v)
    q[Q.ballast_mass_per_moment] = 1.0 / q[Q.ballast_moment_per_mass] if q[Q.ballast_moment_per_mass] > 0.0 else 0.0
    q[Q.ballast_inverse_lag] = 1.0 / v["ballast_time_constant"]
    q[Q.cable_inverse_lag] = 1.0 / v["cable_time_constant"]
    q[Q.ballast_water_max] = ballast_water_max(v)
    q[Q.ballast_pump_rate_max] = ballast_pump_rate_max(v)
    q[Q.cable_length_min] = v["cable_length_min"]
    q[Q.cable_length_max] = v["cable_length_max"]
    q[Q.cable_length_rate_max] = v["cable_length_rate_max"]
    n = int(v["cable_count"])
    for i in range(n):
        q[Q.cable_gain + i] = v["cable_moment_per_length"] * math.cos(v["cable_first_azimuth"] + 2.0 * math.pi * i / n)
