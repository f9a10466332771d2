"""Tower fore-aft damping through collective blade pitch (Numba; ROSCO TD_Mode 1).

The tower-top fore-aft acceleration a (avrSWAP record 53, m/s^2) passes a first-order high-pass
``s / (s + omega_hp)`` (Tustin; ``controller.tower_damping.highpass_frequency``, off at 0), and its
integral is the pitch added to every blade::

    v[k] = saturate(v[k-1] + dt k_i a_hp[k], -v_max, v_max),     beta_td = v[k]

with k_i = ``controller.tower_damping.integral_gain`` [rad s/m] (an integral of acceleration is a
velocity: the pitch follows the tower top's fore-aft velocity) and v_max =
``controller.tower_damping.integral_limit`` [rad].  beta_td enters each blade's command after the
collective rate limit and before the blade's saturation at the minimum pitch (the per-blade chain of
:mod:`discon_py.law.step`), where ROSCO adds its ``FA_PitCom``.

First call (ROSCO's restart): the filter's past inputs and outputs are set to the first sample, which
is taken as 0 when the time is 0 (ROSCO zeroes the acceleration then), and beta_td = 0 with nothing
integrated.  ROSCO rotates records 53/54 by the nacelle heading (record 37); this block reads record
53 alone, the fore-aft acceleration of a nacelle at heading 0.
"""
from ...params.record import P
from ..jit import per_step
from .limits import saturate
from ..signals import I
from ..state import S
from . import filters


@per_step
def initialise(params, state, dt):
    filters.set_highpass1(state, S.tower_damping_hpf, params[P.tower_damping_highpass_frequency], dt)
    state[S.tower_damping_integral] = 0.0


@per_step
def step(params, state, dt, inputs, first_call):
    """beta_td [rad] of this call (the filter is stepped on every call, as ROSCO's)."""
    acceleration = inputs[I.tower_top_acceleration]
    if first_call:
        if inputs[I.time] == 0.0:
            acceleration = 0.0
        filters.restart(state, S.tower_damping_hpf, acceleration)
    filtered = filters.step(state, S.tower_damping_hpf, acceleration)
    if first_call:
        state[S.tower_damping_integral] = 0.0
        return 0.0
    limit = params[P.tower_damping_integral_limit]
    integral = saturate(state[S.tower_damping_integral] + dt * params[P.tower_damping_integral_gain] * filtered,
                        -limit, limit)
    state[S.tower_damping_integral] = integral
    return integral
