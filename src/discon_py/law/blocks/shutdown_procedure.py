"""The shutdown procedure: triggers, stages, and the rates it moves the commands at (Numba; ROSCO SD_Mode 1).

Triggers (``controller.shutdown``), checked from ``activation_time`` on, each on a first-order low-pass
(Tustin, restarted on the first call to its input) and latched once one fires:

* ``pitch_trigger``: the mean blade pitch the controller read back last call above ``max_pitch``;
* ``yaw_error_trigger``: the yaw error psi (record 24, the nacelle vane) above ``max_yaw_error`` either
  way, filtered as ``atan2(LPF(sin psi), LPF(cos psi))`` so that it wraps;
* ``generator_speed_trigger``: the measured (unfiltered) generator speed above ``max_generator_speed``;
* ``time_trigger``: the time past ``time``.

Stages (``method``): the call that fires enters stage 1 and still moves nothing (rates 0); ``timed``:
stage s lasts ``stage_times[s]``; ``pitch``: the stage is one past the last of ``stage_pitches`` the mean
pitch has reached.  Stage s moves at ``pitch_rates[s]`` and ``torque_rates[s]``; past the last stage at the
actuators' rate limits.

Commands (:mod:`discon_py.law.step`): until the trigger each blade's command after its first rate limit,
and the torque before its saturation, are remembered (``S.shutdown_pitch``, ``S.shutdown_torque``); from
then on they move from there, the pitch up by ``rate dt`` a call and the torque down (within
[torque_min, torque_max]), and replace the law's commands before the final limits.
"""
import math

from ...params.record import P, enum_index
from ..jit import per_step
from ..record_arrays import array_item, array_length
from ..signals import I
from ..state import S
from . import filters

TIMED = enum_index("shutdown_method", "timed")
PITCH_TRIGGER, YAW_ERROR_TRIGGER, SPEED_TRIGGER, TIME_TRIGGER = 1.0, 2.0, 3.0, 4.0


@per_step
def initialise(params, state, dt, pitch):
    filters.set_lowpass1(state, S.shutdown_pitch_lpf, params[P.shutdown_pitch_filter_frequency], dt)
    filters.set_lowpass1(state, S.shutdown_speed_lpf, params[P.shutdown_generator_speed_filter_frequency], dt)
    filters.set_lowpass1(state, S.shutdown_vane_cos_lpf, params[P.shutdown_yaw_error_filter_frequency], dt)
    filters.set_lowpass1(state, S.shutdown_vane_sin_lpf, params[P.shutdown_yaw_error_filter_frequency], dt)
    state[S.shutdown_trigger] = 0.0
    state[S.shutdown_stage] = 0.0
    state[S.shutdown_stage_start] = 0.0
    state[S.shutdown_pitch_rate] = 0.0
    state[S.shutdown_torque_rate] = 0.0
    for blade in range(3):
        state[S.shutdown_pitch + blade] = pitch


@per_step
def _filtered(state, base, x, first_call):
    if first_call:
        filters.restart(state, base, x)
    return filters.step(state, base, x)


@per_step
def update(params, state, inputs, mean_pitch, first_call):
    """Filter the trigger signals, latch a trigger, advance the stage and set this call's rates; returns
    True once a trigger has fired."""
    time = inputs[I.time]
    pitch = _filtered(state, S.shutdown_pitch_lpf, mean_pitch, first_call)
    speed = _filtered(state, S.shutdown_speed_lpf, inputs[I.generator_speed], first_call)
    vane = inputs[I.nacelle_vane]
    cos_f = _filtered(state, S.shutdown_vane_cos_lpf, math.cos(vane), first_call)
    sin_f = _filtered(state, S.shutdown_vane_sin_lpf, math.sin(vane), first_call)
    if state[S.shutdown_trigger] == 0.0 and time >= params[P.shutdown_activation_time]:
        if params[P.shutdown_pitch_trigger] != 0.0 and pitch > params[P.shutdown_max_pitch]:
            state[S.shutdown_trigger] = PITCH_TRIGGER
        if params[P.shutdown_yaw_error_trigger] != 0.0 and abs(math.atan2(sin_f, cos_f)) > \
                params[P.shutdown_max_yaw_error]:
            state[S.shutdown_trigger] = YAW_ERROR_TRIGGER
        if params[P.shutdown_generator_speed_trigger] != 0.0 and speed > params[P.shutdown_max_generator_speed]:
            state[S.shutdown_trigger] = SPEED_TRIGGER
        if params[P.shutdown_time_trigger] != 0.0 and time > params[P.shutdown_time]:
            state[S.shutdown_trigger] = TIME_TRIGGER
    n = array_length(params, P.shutdown_pitch_rates)
    stage = int(state[S.shutdown_stage])
    if stage == 0:
        if state[S.shutdown_trigger] > 0.0:
            state[S.shutdown_stage] = 1.0
            state[S.shutdown_stage_start] = time
        state[S.shutdown_pitch_rate] = 0.0
        state[S.shutdown_torque_rate] = 0.0
    elif int(params[P.shutdown_method]) == TIMED:
        if stage <= n:
            state[S.shutdown_pitch_rate] = array_item(params, P.shutdown_pitch_rates, stage - 1)
            state[S.shutdown_torque_rate] = array_item(params, P.shutdown_torque_rates, stage - 1)
            if time >= state[S.shutdown_stage_start] + array_item(params, P.shutdown_stage_times, stage - 1):
                state[S.shutdown_stage] = stage + 1.0
                state[S.shutdown_stage_start] = time
        else:
            state[S.shutdown_pitch_rate] = params[P.pitch_rate_max]
            state[S.shutdown_torque_rate] = params[P.torque_rate_max]
    else:
        for i in range(n):
            if mean_pitch >= array_item(params, P.shutdown_stage_pitches, i):
                stage = i + 2
        state[S.shutdown_stage] = stage
        if stage > n:
            state[S.shutdown_pitch_rate] = params[P.pitch_rate_max]
            state[S.shutdown_torque_rate] = params[P.torque_rate_max]
        else:
            state[S.shutdown_pitch_rate] = array_item(params, P.shutdown_pitch_rates, stage - 1)
            state[S.shutdown_torque_rate] = array_item(params, P.shutdown_torque_rates, stage - 1)
    return state[S.shutdown_trigger] > 0.0


@per_step
def pitch(state, blade, command, triggered, dt):
    """Blade ``blade``'s command: ``command`` until the trigger, then the held command moving towards
    feather at this stage's rate."""
    if not triggered:
        state[S.shutdown_pitch + blade] = command
        return command
    held = state[S.shutdown_pitch + blade] + state[S.shutdown_pitch_rate] * dt
    state[S.shutdown_pitch + blade] = held
    return held


@per_step
def torque(params, state, target, triggered, dt):
    """The torque target: ``target`` until the trigger, then the held torque falling at this stage's rate."""
    if not triggered:
        state[S.shutdown_torque] = target
        return target
    held = state[S.shutdown_torque] - state[S.shutdown_torque_rate] * dt
    if held < params[P.torque_min]:
        held = params[P.torque_min]
    if held > params[P.torque_max]:
        held = params[P.torque_max]
    state[S.shutdown_torque] = held
    return held
