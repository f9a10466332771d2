"""The start-up procedure: a parked rotor released, freewheeling, then loaded in stages (Numba; ROSCO
SU_Mode 1).

Stages (``controller.startup``): before ``start_time`` the pitch PI is held at the pitch the controller
read back (the turbine waits), with no generator torque; then the rotor freewheels (no torque, the pitch
loop regulating the generator to ``rotor_speed_threshold`` x gearbox ratio) until its low-passed speed (record
21, first-order low-pass at ``rotor_speed_filter_frequency``) has stayed at or above 0.95 x
``rotor_speed_threshold`` for ``freewheel_min_duration``; then load stage k ramps the torque rating from
the previous stage's load to ``load_stages[k]`` over ``ramp_durations[k]`` (ROSCO's cubic sigma ramp) and
holds it for ``hold_durations[k]``; the first load stage also ramps the speed rating from the freewheel
value to 1.  After the last stage the procedure is over and the ratings are the power reference's again.
The ratings act through :mod:`discon_py.law.blocks.power_reference`'s setpoints (the freewheel speed
rating is the threshold's generator speed over rated).
"""
from ...params.record import P
from ..jit import per_step
from ..record_arrays import array_item, array_length
from ..signals import I
from ..state import S
from . import filters
from .gain_schedule import sigma

WAITING = -1.0
FREEWHEELING = 1.0
DONE = 0.0


@per_step
def initialise(params, state, dt):
    filters.set_lowpass1(state, S.startup_rotor_lpf, params[P.startup_rotor_speed_filter_frequency], dt)
    state[S.startup_stage] = WAITING
    state[S.startup_stage_start] = 0.0


@per_step
def update(params, state, inputs, first_call, speed_rating, torque_rating):
    """Advance the stages; returns this call's (speed rating, torque rating, waiting)."""
    time = inputs[I.time]
    rotor = inputs[I.rotor_speed]
    if first_call:
        filters.restart(state, S.startup_rotor_lpf, rotor)
        state[S.startup_stage] = WAITING
    rotor_f = filters.step(state, S.startup_rotor_lpf, rotor)
    n = array_length(params, P.startup_load_stages)
    stage = int(state[S.startup_stage])
    if stage == -1 and time > params[P.startup_start_time]:
        stage = 1
    if stage == 1 and rotor_f < 0.95 * params[P.startup_rotor_speed_threshold]:
        state[S.startup_stage_start] = time
    if stage == 1 and time >= params[P.startup_freewheel_min_duration] + state[S.startup_stage_start]:
        state[S.startup_stage_start] = time
        stage = 2
    start = state[S.startup_stage_start]
    if 2 <= stage <= n + 1 and time >= start + array_item(params, P.startup_ramp_durations, stage - 2) + \
            array_item(params, P.startup_hold_durations, stage - 2):
        stage += 1
        state[S.startup_stage_start] = time
        start = time
    previous_load = 0.0
    freewheel = params[P.startup_rotor_speed_threshold] * params[P.gearbox_ratio] / params[P.rated_generator_speed]
    if stage == 1:
        speed_rating = freewheel
    elif stage == 2:
        speed_rating = sigma(time, start, start + array_item(params, P.startup_ramp_durations, 0), freewheel, 1.0)
    elif 2 <= stage <= n + 1:
        previous_load = array_item(params, P.startup_load_stages, stage - 3)
    elif stage == n + 2:
        stage = 0
    if stage == 1 or stage == -1:
        torque_rating = 0.0
    elif 2 <= stage <= n + 1:
        load = array_item(params, P.startup_load_stages, stage - 2)
        ramp = array_item(params, P.startup_ramp_durations, stage - 2)
        torque_rating = sigma(time, start, start + ramp, previous_load, load) if time < start + ramp else load
    state[S.startup_stage] = stage
    return speed_rating, torque_rating, stage == -1
