"""Low-bandwidth ballast control (Numba): slow integral action on the heel angle.

The heel angle phi is averaged by an exponential moving average (first-order
low-pass, time constant T_avg) and an integrator drives the average towards
the target:  M_b = -k_i,b integral(phi_avg - phi_target) dt, the restoring
moment tau_p of eq:ptfm.  The integrator state *is* the moment command; it is
rate limited and clamped to the ballast authority, so it never winds up
beyond what the actuator delivered.  The moment is shared between the
columns as vertical forces F_i = -M_b x_i / sum_j x_j^2 (x_i = r cos a_i,
the column's downwind arm; an upward force downwind pitches the platform
upwind), the least-norm forces producing M_b.
"""
import math

from ...params.record import P
from ..jit import per_step
from ..state import S
from . import filters
from .limits import rate_limit, saturate


@per_step
def initialise(params, state, dt, heel):
    filters.set_lowpass1(state, S.heel_average, 1.0 / params[P.ballast_average_time_constant], dt)
    filters.reset(state, S.heel_average, heel)
    n = int(params[P.ballast_columns])
    r = params[P.ballast_column_radius]
    total = 0.0
    for i in range(n):
        x = r * math.cos(params[P.ballast_first_azimuth] + 2.0 * math.pi * i / n)
        state[S.ballast_force_gain + i] = x
        total += x * x
    for i in range(n):
        state[S.ballast_force_gain + i] = -state[S.ballast_force_gain + i] / total if total > 0.0 else 0.0
    state[S.ballast_integral] = 0.0
    state[S.ballast_moment] = 0.0


@per_step
def step(params, state, dt, heel):
    """Advance the ballast loop; returns (moment command, averaged heel)."""
    average = filters.step(state, S.heel_average, heel)
    error = average - params[P.ballast_target_pitch]
    target = state[S.ballast_integral] - params[P.ballast_integral_gain] * error * dt
    limit = params[P.ballast_moment_max]
    moment = saturate(rate_limit(target, state[S.ballast_moment], params[P.ballast_moment_rate_max], dt),
                      -limit, limit)
    state[S.ballast_integral] = moment
    state[S.ballast_moment] = moment
    return moment, average
