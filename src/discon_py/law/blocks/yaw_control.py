"""Yaw rate control: yaw the nacelle at a fixed rate once the filtered yaw error leaves a deadband (Numba;
ROSCO Y_ControlMode 1).

The wind direction is the nacelle heading plus the vane angle (records 37 and 24), plus the misalignment
setpoint ``controller.yaw.misalignment`` (ROSCO Y_MErrSet), each wrapped once into (-pi, pi].  Its cosine
and sine pass first-order low-passes (``filter_frequency``, ROSCO F_YawErr; restarted on the first call), and
the heading error is ``atan2(LPF sin, LPF cos) - heading``, wrapped.  A three-state machine: stopped, it
starts yawing on the next call when the error passes the deadband (``deadband_low`` while the filtered wind
estimate is at most ``switch_wind_speed``, else ``deadband_high``; ROSCO Y_ErrThresh, Y_uSwitch); yawing, it
stops on the call the error changes sign.  The command is +-``rate`` (ROSCO Y_Rate) or 0, sent in record 48.
"""
import math

from ...params.record import P
from ..jit import per_step
from ..signals import I
from ..state import S
from . import filters

_TWO_PI = 2.0 * math.pi


@per_step
def wrap(angle):
    """ROSCO's single wrap of an angle into (-pi, pi] (rad)."""
    if angle <= -math.pi:
        return angle + _TWO_PI
    if angle > math.pi:
        return angle - _TWO_PI
    return angle


@per_step
def initialise(params, state, dt):
    filters.set_lowpass1(state, S.yaw_cos_lpf, params[P.yaw_filter_frequency], dt)
    filters.set_lowpass1(state, S.yaw_sin_lpf, params[P.yaw_filter_frequency], dt)
    state[S.yaw_state] = 0.0


@per_step
def step(params, state, inputs, wind_filtered, first_call):
    """This call's yaw rate command (rad/s)."""
    heading = inputs[I.nacelle_heading]
    direction = wrap(wrap(heading + inputs[I.nacelle_vane]) + params[P.yaw_misalignment])
    c, s = math.cos(direction), math.sin(direction)
    if first_call:
        filters.restart(state, S.yaw_cos_lpf, c)
        filters.restart(state, S.yaw_sin_lpf, s)
    target = math.atan2(filters.step(state, S.yaw_sin_lpf, s), filters.step(state, S.yaw_cos_lpf, c))
    error = wrap(target - heading)
    deadband = params[P.yaw_deadband_low] if wind_filtered <= params[P.yaw_switch_wind_speed] \
        else params[P.yaw_deadband_high]
    mode = state[S.yaw_state]
    rate = 0.0
    if mode == 1.0:
        if error <= 0.0:
            state[S.yaw_state] = 0.0
        else:
            rate = params[P.yaw_rate]
    elif mode == -1.0:
        if error >= 0.0:
            state[S.yaw_state] = 0.0
        else:
            rate = -params[P.yaw_rate]
    else:
        if error > deadband:
            state[S.yaw_state] = 1.0
        if error < -deadband:
            state[S.yaw_state] = -1.0
    return rate
