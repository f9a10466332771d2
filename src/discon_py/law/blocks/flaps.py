"""Trailing-edge flap control (Numba), ROSCO 2.10's ``Flp_Mode`` 2.

Each blade's flap counters the fluctuation of its own root out-of-plane
bending moment M_k (records 30-32): ROSCO's documentation ("flap control";
Abbas et al. 2022, WES 7, and the BAR_10 study of Zalkind et al.) describes a
proportional-integral loop on the band-limited moment with a second integral
that returns the flap to zero.  Per step and blade:

1. M_f = H_hp(s) H_lp(s) M_k with the second-order low-pass
   H_lp = omega_l^2 / (s^2 + 2 zeta_l omega_l s + omega_l^2) (``lowpass_frequency``,
   ``lowpass_damping``; ROSCO F_FlpCornerFreq) and the first-order high-pass
   H_hp = s / (s + omega_h) (``highpass_frequency``, ROSCO: 0.1 rad/s), both
   Tustin and restarted on the first call as ROSCO restarts its filters (past
   inputs and outputs equal to the first input); with ``moment_notch`` also the
   generator speed notch (ROSCO 2.10 applies it to the moments: with one
   generator speed notch its libdiscon.so uses that notch, with none it
   indexes past the empty notch list and crashes on BAR_10's own file);
2. with e = -M_f and e_2 = -delta_k,last (the last flap command)::

       I_1 += k_i e dt,   I_2 += k_r e_2 dt,   both clamped to +-delta_max
       delta_k = sat(k_p e + I_1 + I_2, -delta_max, delta_max)

   (k_p = ``kp``, k_i = ``ki``, k_r = ``return_gain``, delta_max = ``max_angle``).
   ROSCO fixes k_r = 0.05 but applies it to the last command in degrees, so
   its value on radians is 0.05 x 180 / pi, the default.  On the first call
   the command is zero and nothing is integrated.

The commands are in radians here; the DISCON record map writes them to
records 120-122 in degrees, as ROSCO does (OpenFAST passes them to AeroDyn as
the airfoil tables' flap-angle coordinate).

State: ``S.flap_moment_lpf``, ``S.flap_moment_hpf``, ``S.flap_moment_notch`` (3 biquads each),
``S.flap_integral``, ``S.flap_return_integral``, ``S.flap_angle`` (per blade).
"""
from ...params.record import P, enum_index
from ..jit import per_step
from ..signals import I
from ..state import BIQUAD_SIZE, S
from . import filters
from .ipc import clamp

NONE = enum_index("flap_mode", "none")
PROPORTIONAL = enum_index("flap_mode", "proportional")

_IN_MOMENT_1 = int(I.blade_root_moment_1)


@per_step
def initialise(params, state, dt):
    for k in range(3):
        filters.set_lowpass2(state, S.flap_moment_lpf + k * BIQUAD_SIZE, params[P.flap_lowpass_frequency],
                             params[P.flap_lowpass_damping], dt)
        filters.set_highpass1(state, S.flap_moment_hpf + k * BIQUAD_SIZE, params[P.flap_highpass_frequency], dt)
        if params[P.flap_moment_notch] != 0.0 and params[P.notch_enabled] != 0.0:
            filters.set_notch(state, S.flap_moment_notch + k * BIQUAD_SIZE, params[P.notch_frequency],
                              params[P.notch_beta_num], params[P.notch_beta_den], dt)
        else:
            filters.set_identity(state, S.flap_moment_notch + k * BIQUAD_SIZE)
        state[S.flap_integral + k] = 0.0
        state[S.flap_return_integral + k] = 0.0
        state[S.flap_angle + k] = 0.0


@per_step
def step(params, state, dt, inputs, first_call):
    """Update ``state[S.flap_angle + k]``, the flap command of blade k (rad), for this call."""
    kp = params[P.flap_kp]
    ki = params[P.flap_ki]
    kr = params[P.flap_return_gain]
    limit = params[P.flap_max_angle]
    for k in range(3):
        lpf = S.flap_moment_lpf + k * BIQUAD_SIZE
        hpf = S.flap_moment_hpf + k * BIQUAD_SIZE
        x = inputs[_IN_MOMENT_1 + k]
        if first_call:
            filters.restart(state, lpf, x)
        y = filters.step(state, lpf, x)
        if first_call:
            filters.restart(state, hpf, y)
        moment = filters.step(state, hpf, y)
        nf = S.flap_moment_notch + k * BIQUAD_SIZE
        if first_call:
            filters.restart(state, nf, moment)
        moment = filters.step(state, nf, moment)
        if first_call:
            state[S.flap_integral + k] = 0.0
            state[S.flap_return_integral + k] = 0.0
            state[S.flap_angle + k] = 0.0
            continue
        error = -moment
        i1 = clamp(state[S.flap_integral + k] + dt * ki * error, -limit, limit)
        i2 = clamp(state[S.flap_return_integral + k] - dt * kr * state[S.flap_angle + k], -limit, limit)
        state[S.flap_integral + k] = i1
        state[S.flap_return_integral + k] = i2
        state[S.flap_angle + k] = clamp(kp * error + i1 + i2, -limit, limit)
