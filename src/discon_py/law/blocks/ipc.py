"""Individual pitch control (Numba), ROSCO 2.10's ``IPC_ControlMode`` 1 (1P) and 2 (1P + 2P).

The blade root out-of-plane bending moments M_1..M_3 (avrSWAP records 30-32)
carry the rotor's tilt and yaw moments at the harmonics nP of the rotation.
Following Bossanyi (2003) and ROSCO's documentation (Abbas et al. 2022, WES 7,
"ROSCO: individual pitch control"), per step:

1. each moment passes a moving band-pass centred on the filtered rotor speed
   Omega_f (ROSCO's "moving inverted notch", it isolates the 1P content)::

       H(s) = Omega_f s / (zeta s^2 + Omega_f s + zeta Omega_f^2)

   discretised as ROSCO does: the denominator by Tustin, the numerator
   2 Omega_f dt (1 - z^-1); coefficients recomputed every step from this call's
   Omega_f, memory restarted on the first call to the first input (past inputs
   and outputs);
2. the Coleman (multi-blade coordinate) transform of the filtered moments on
   the azimuth psi of blade 1 (record 60), phases phi_k = 2 pi (k - 1) / 3::

       M_d,n = 2/3 sum_k cos(n (psi + phi_k)) M_k      (tilt, "direct")
       M_q,n = 2/3 sum_k sin(n (psi + phi_k)) M_k      (yaw, "quadrature")

   for n = 1 (and n = 2);
3. a PI controller on each axis, u = k_p M + I, I += k_i M dt, integral and
   output clamped to +-L (L = ``integral_limit``; with the soft saturations L
   shrinks to the last mean pitch above the pitch floor, or above the last
   minimum pitch).  The gains ramp in with the estimated wind v (this call's
   estimate) through ROSCO's cubic sigma between v_0 and v_1::

       k(v) = k_full (a3 v^3 + a2 v^2 + a1 v + a0),  0 below v_0, k_full above v_1

   (the cubic with value 0 / 1 and zero slope at v_0 / v_1).  On the first call
   the PI outputs are zero and nothing is integrated (ROSCO's restart);
4. the inverse transform with the azimuth offset psi_n,0::

       theta_k = sum_n cos(n (psi + psi_n,0 + phi_k)) u_d,n + sin(n (psi + psi_n,0 + phi_k)) u_q,n

   optionally low-passed per blade (``actuator_frequency``).

The law adds theta_k to the collective command after the collective's own
saturation and rate limit (:mod:`discon_py.law.step`).  ROSCO 2.10 feeds its 2P
quadrature-axis PI with a variable it never sets (zero); discon_py uses the 2P
q-axis moment, so with ``1p_2p`` the two differ (the 2P d axis and all of 1P agree).
Yaw-by-IPC (ROSCO ``Y_ControlMode`` 2) is not implemented.

State: ``S.ipc_moment_filter`` (3 biquads), ``S.ipc_integral_1p_d`` / ``_q``,
``S.ipc_integral_2p_d`` / ``_q``, ``S.ipc_actuator_lpf`` (3 biquads), ``S.ipc_pitch``
(the three contributions of the last call).
"""
import math

from ...params.record import P, enum_index
from ..jit import per_step, per_step_inline
from ..signals import I
from ..state import BIQUAD_SIZE, S
from . import filters
from .gain_schedule import sigma

NONE = enum_index("ipc_mode", "none")
ONE_P = enum_index("ipc_mode", "1p")
ONE_TWO_P = enum_index("ipc_mode", "1p_2p")
SAT_NONE = enum_index("ipc_saturation", "none")
SAT_MINIMUM_PITCH = enum_index("ipc_saturation", "minimum_pitch")
SAT_SOFT_FLOOR = enum_index("ipc_saturation", "soft_pitch_floor")
SAT_SOFT_MINIMUM = enum_index("ipc_saturation", "soft_minimum_pitch")

_PHASE = 2.0 * math.pi / 3.0
_IN_MOMENT_1 = int(I.blade_root_moment_1)


@per_step_inline
def clamp(x, lower, upper):
    """min(max(x, lower), upper): ROSCO's order, so crossed limits give ``upper``."""
    return min(max(x, lower), upper)


@per_step
def coleman(m1, m2, m3, azimuth, n):
    """(M_d, M_q) of the nP harmonic of three blade quantities (the forward transform)."""
    a1 = n * azimuth
    a2 = n * (azimuth + _PHASE)
    a3 = n * (azimuth + 2.0 * _PHASE)
    d = 2.0 / 3.0 * (math.cos(a1) * m1 + math.cos(a2) * m2 + math.cos(a3) * m3)
    q = 2.0 / 3.0 * (math.sin(a1) * m1 + math.sin(a2) * m2 + math.sin(a3) * m3)
    return d, q


@per_step
def coleman_inverse(d, q, azimuth, n, offset, k):
    """Blade k's (0-based) value of the nP d/q pair: cos(n a) d + sin(n a) q, a = psi + offset + k 2 pi / 3."""
    a = n * (azimuth + offset + k * _PHASE)
    return math.cos(a) * d + math.sin(a) * q


@per_step
def _set_bandpass(state, base, omega, zeta, dt):
    w = omega if omega > 0.0 else 0.0
    den = zeta * dt * dt * w * w + 2.0 * dt * w + 4.0 * zeta
    b = 2.0 * dt * w / den
    filters.set_coefficients(state, base, b, -b, 0.0, (2.0 * zeta * dt * dt * w * w - 8.0 * zeta) / den,
                             (zeta * dt * dt * w * w - 2.0 * dt * w + 4.0 * zeta) / den)


@per_step
def initialise(params, state, dt):
    for k in range(3):
        base = S.ipc_actuator_lpf + k * BIQUAD_SIZE
        filters.set_lowpass1(state, base, params[P.ipc_actuator_frequency], dt)
        state[S.ipc_pitch + k] = 0.0
    _reset_integrals(state)


@per_step_inline
def _reset_integrals(state):
    state[S.ipc_integral_1p_d] = 0.0
    state[S.ipc_integral_1p_q] = 0.0
    state[S.ipc_integral_2p_d] = 0.0
    state[S.ipc_integral_2p_q] = 0.0


@per_step_inline
def _pi(state, slot, error, kp, ki, dt, limit):
    integral = clamp(state[slot] + dt * ki * error, -limit, limit)
    state[slot] = integral
    return clamp(kp * error + integral, -limit, limit)


@per_step
def step(params, state, dt, inputs, rotor_speed, wind, last_pitch, last_min_pitch, first_call):
    """Update ``state[S.ipc_pitch + k]``, the IPC pitch of blade k (rad), for this call.

    ``rotor_speed``: this call's filtered rotor speed (rad/s); ``wind``: this
    call's wind speed estimate (m/s); ``last_pitch``: the mean of the last
    blade commands (rad); ``last_min_pitch``: the last minimum pitch (rad)."""
    zeta = params[P.ipc_moment_filter_damping]
    m0 = 0.0
    m1 = 0.0
    m2 = 0.0
    for k in range(3):
        base = S.ipc_moment_filter + k * BIQUAD_SIZE
        x = inputs[_IN_MOMENT_1 + k]
        _set_bandpass(state, base, rotor_speed, zeta, dt)
        if first_call:
            filters.restart(state, base, x)
        y = filters.step(state, base, x)
        if k == 0:
            m0 = y
        elif k == 1:
            m1 = y
        else:
            m2 = y
    azimuth = inputs[I.azimuth]
    d1, q1 = coleman(m0, m1, m2, azimuth, 1.0)
    d2, q2 = coleman(m0, m1, m2, azimuth, 2.0)

    v0 = params[P.ipc_ramp_start]
    v1 = params[P.ipc_ramp_end]
    kp1 = sigma(wind, v0, v1, 0.0, params[P.ipc_kp_1p])
    ki1 = sigma(wind, v0, v1, 0.0, params[P.ipc_ki_1p])
    kp2 = sigma(wind, v0, v1, 0.0, params[P.ipc_kp_2p])
    ki2 = sigma(wind, v0, v1, 0.0, params[P.ipc_ki_2p])
    limit = params[P.ipc_integral_limit]
    saturation = int(params[P.ipc_saturation])
    if saturation == SAT_SOFT_FLOOR:
        limit = min(limit, last_pitch - params[P.pitch_floor_value])
    elif saturation == SAT_SOFT_MINIMUM:
        limit = min(limit, last_pitch - last_min_pitch)

    u_d1 = 0.0
    u_q1 = 0.0
    u_d2 = 0.0
    u_q2 = 0.0
    if first_call:
        _reset_integrals(state)
    else:
        u_d1 = _pi(state, S.ipc_integral_1p_d, d1, kp1, ki1, dt, limit)
        u_q1 = _pi(state, S.ipc_integral_1p_q, q1, kp1, ki1, dt, limit)
        if int(params[P.ipc_mode]) == ONE_TWO_P:
            u_d2 = _pi(state, S.ipc_integral_2p_d, d2, kp2, ki2, dt, limit)
            u_q2 = _pi(state, S.ipc_integral_2p_q, q2, kp2, ki2, dt, limit)

    offset1 = params[P.ipc_azimuth_offset_1p]
    offset2 = params[P.ipc_azimuth_offset_2p]
    use_lpf = params[P.ipc_actuator_frequency] > 0.0
    for k in range(3):
        theta = (coleman_inverse(u_d1, u_q1, azimuth, 1.0, offset1, k)
                 + coleman_inverse(u_d2, u_q2, azimuth, 2.0, offset2, k))
        if use_lpf:
            base = S.ipc_actuator_lpf + k * BIQUAD_SIZE
            if first_call:
                filters.restart(state, base, theta)
            theta = filters.step(state, base, theta)
        state[S.ipc_pitch + k] = theta
