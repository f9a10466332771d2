"""High-bandwidth cable control (Numba): PID on platform pitch and cable allocation.

PID (tuned on eq:ptfm for a closed-loop bandwidth above the platform mode):
  M_c = -(k_p phi + k_d D phi) + I,   I[k] = I[k-1] - k_i phi dt,
with D(s) = s / (T_d s + 1) the filtered derivative.  Anti-windup: the
integral is clamped to the moment authority and frozen while the output is
saturated in the direction it would grow.

Allocation: cable i at azimuth a_i produces g_i = c cos(a_i) N m per metre of
length change DeltaL_i (c = cable_moment_per_length).  The least-norm length
changes for M_c are DeltaL_i = M_c g_i / sum_j g_j^2.  Each DeltaL_i is rate
limited, then clamped to [cable_length_min, cable_length_max], and the rate
sent is DeltaLdot_i = (DeltaL_i[k] - DeltaL_i[k-1]) / dt, so the two are always
consistent and both within their limits.  The moment reported is the one the
sent lengths produce, sum_i g_i DeltaL_i.
"""
import math

from ...params.record import P
from ..jit import per_step
from ..signals import O
from ..state import S
from . import filters
from .limits import rate_limit, saturate


@per_step
def initialise(params, state, dt, pitch):
    filters.set_filtered_derivative(state, S.cable_derivative, params[P.cable_derivative_time_constant], dt)
    filters.reset(state, S.cable_derivative, pitch)
    n = int(params[P.cable_count])
    total = 0.0
    for i in range(n):
        g = params[P.cable_moment_per_length] * math.cos(params[P.cable_first_azimuth] + 2.0 * math.pi * i / n)
        state[S.cable_moment_gain + i] = g
        total += g * g
    for i in range(n):
        state[S.cable_allocation + i] = state[S.cable_moment_gain + i] / total if total > 0.0 else 0.0
        state[S.cable_delta_length + i] = 0.0
    state[S.cable_integral] = 0.0


@per_step
def step(params, state, dt, pitch, outputs):
    """Advance the PID and write DeltaL, DeltaLdot per cable into ``outputs``;
    returns the platform moment the commanded lengths produce."""
    derivative = filters.step(state, S.cable_derivative, pitch)
    limit = params[P.cable_moment_max]
    pd = -params[P.cable_kp] * pitch - params[P.cable_kd] * derivative
    integral = state[S.cable_integral] - params[P.cable_ki] * pitch * dt
    integral = saturate(integral, -limit, limit)
    unlimited = pd + integral
    if (unlimited > limit and integral > state[S.cable_integral]) or (
            unlimited < -limit and integral < state[S.cable_integral]):
        integral = state[S.cable_integral]  # conditional integration
        unlimited = pd + integral
    state[S.cable_integral] = integral
    moment_command = saturate(unlimited, -limit, limit)
    n = int(params[P.cable_count])
    lo = params[P.cable_length_min]
    hi = params[P.cable_length_max]
    rate = params[P.cable_length_rate_max]
    produced = 0.0
    for i in range(n):
        previous = state[S.cable_delta_length + i]
        length = saturate(rate_limit(moment_command * state[S.cable_allocation + i], previous, rate, dt), lo, hi)
        state[S.cable_delta_length + i] = length
        outputs[O.cable_delta_length_1 + i] = length
        outputs[O.cable_delta_length_rate_1 + i] = (length - previous) / dt
        produced += state[S.cable_moment_gain + i] * length
    return produced
