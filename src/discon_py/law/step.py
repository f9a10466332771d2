"""The per-step floating-turbine control law (Numba, nopython).

``step(params, state, inputs, outputs) -> fault`` is the whole controller for
one turbine and one time step.  ``params`` is the packed record
(:mod:`discon_py.params.record`), ``state`` the turbine's state vector
(:mod:`discon_py.law.state`), ``inputs``/``outputs`` float64 vectors named by
:data:`discon_py.law.signals.I` / :data:`~discon_py.law.signals.O`.  It allocates
nothing, reads no globals but compile-time constants, and the same inputs
give bit-identical outputs.

Per step (the paper's Fig. 2 block diagram):

1. validate the inputs it will read (:mod:`discon_py.law.input_checks`); on a bad
   input or time step, hold the last valid commands and return the fault;
2. on the first call, initialise every filter to steady state on the current
   measurements and the PI integral to the measured pitch (bumpless start);
3. filter generator speed (low-pass, optional notch) and platform pitch rate
   (:mod:`discon_py.law.blocks.platform_rate`);
4. look up k_p, k_i, k_c,beta, k_c,tau on the (optionally filtered) previous
   pitch command (:mod:`discon_py.law.blocks.gain_schedule`);
5. blade pitch: PI on e = omega_ref - omega_f (eq:pi_gains gains), plus
   beta_c = -k_c,beta phi_dot (eq:beta_c) before the pitch saturation, then
   the pitch rate limit;
6. generator torque: k omega^2 / rated torque (:mod:`discon_py.law.blocks.torque_control`)
   plus tau_g,c = -k_c,tau phi_dot inside the saturation at tau_g,max, then the
   torque rate limit;
7. ballast integrator and cable PID for the platform actuators;
8. overspeed protection: above ``overspeed_ratio`` x rated generator speed a
   shutdown latches: pitch runs to pitch_max at the rate limit, torque holds
   rated torque (through its rate limit), compensation stops; the law returns
   ``Fault.OVERSPEED`` (a warning) on every later call;
9. rotor stall: once the rotor has run above twice ``stall_speed_ratio`` x
   rated speed, a filtered speed below that threshold (a stopped or reversing
   rotor) releases the generator torque to torque_min until the speed is back
   above twice the threshold, and latches ``Fault.ROTOR_STALLED`` (a warning,
   returned on every later call unless an overspeed latched first).

Options that reproduce NREL ROSCO 2.10 (set by :mod:`discon_py.rosco.discon_in`;
all off by default): the setpoint smoother shifts the pitch and torque speed
references (:mod:`discon_py.law.blocks.setpoint_smoother`); ``torque_law`` selects
k omega^2 with region 1.5 / 2.5 PI transitions, decided before the pitch
update from the previous pitch command (:mod:`discon_py.law.blocks.torque_transitions`)
or no torque control; ``first_call = hold`` returns the measured pitch and
the region's torque on the first call without advancing integrators or rate
limits; the schedule's input filter may be second order and the platform
rate integrator backward Euler (:mod:`discon_py.law.blocks.platform_rate`).
Individual pitch control (:mod:`discon_py.law.blocks.ipc`) adds each blade's
pitch to the saturated, rate-limited collective command; each blade is then
limited (minimum pitch with the hard IPC saturation, rate limit, pitch floor,
rate limit again, as ROSCO), and the mean of the three blade commands is the
"last pitch command" the next call reads.  The tower fore-aft damping
(:mod:`discon_py.law.blocks.tower_damping`) adds its pitch to every blade
before that chain, and pitch actuator faults
(:mod:`discon_py.law.blocks.pitch_faults`) act on what it sends.
Trailing-edge flaps (:mod:`discon_py.law.blocks.flaps`) run after the pitch.
"""
from __future__ import annotations

from ..params.declarations import ACTUATOR_CAPACITY
from ..params.record import P, enum_index
from .blocks import (
    ballast,
    cable,
    filters,
    flaps,
    ipc,
    peak_shaving,
    pitch_actuator,
    pitch_faults,
    power_reference,
    platform_rate,
    resonance_avoidance,
    setpoint_smoother,
    shutdown_procedure,
    startup,
    torque_transitions,
    tower_damping,
    tsr_tracking,
    wake_control,
    wind_estimator,
    yaw_control,
)
from .blocks.gain_schedule import bracket, value
from .blocks.limits import rate_limit, saturate
from .blocks.parallel_compensation import pitch_compensation, ramp as compensation_ramp, torque_compensation, uses_ramp
from .blocks.pi_control import pi_step
from .blocks.torque_control import base_torque, update_region
from .faults import Fault
from .input_checks import (
    check_azimuth,
    check_blade_inputs,
    check_estimator_inputs,
    check_generator_power,
    check_inputs,
    check_nacelle_vane,
    check_rotor_speed,
    check_tower_acceleration,
    check_yaw_inputs,
)
from .jit import per_step, per_step_inline
from .record_arrays import array_item, array_length
from .signals import N_OUTPUTS, I, O
from .state import BIQUAD_SIZE, S

_OVERSPEED = int(Fault.OVERSPEED)
_STALLED = int(Fault.ROTOR_STALLED)
_DT_CHANGED = int(Fault.TIME_STEP_CHANGED)
_N_ACT = ACTUATOR_CAPACITY
_IN_DT = int(I.dt)
_IN_TIME = int(I.time)
_TIME_BACK = int(Fault.TIME_WENT_BACK)
_TORQUE_K_OMEGA2 = enum_index("torque_law", "k_omega2")
_TORQUE_TRANSITIONS = enum_index("torque_law", "k_omega2_pi_transitions")
_TORQUE_TSR = enum_index("torque_law", "tsr_tracking")
_TSR_FROM_WIND = enum_index("tsr_reference", "wind_estimate")
_TSR_FROM_POWER = enum_index("tsr_reference", "power")
_NO_ACTUATOR_MODEL = enum_index("pitch_actuator_model", "none")
_FIRST_CALL_HOLD = enum_index("first_call", "hold")
_IPC_OFF = enum_index("ipc_mode", "none")
_FLAPS_OFF = enum_index("flap_mode", "none")
_TOWER_DAMPING_OFF = enum_index("tower_damping_mode", "none")
_YAW_OFF = enum_index("yaw_mode", "none")
_WAKE_CONTROL_OFF = enum_index("wake_control_mode", "none")
_IPC_HARD_MINIMUM = enum_index("ipc_saturation", "minimum_pitch")
_Y1 = filters.Y1


@per_step
def _features(params):
    pitch_comp = params[P.pitch_compensation] != 0.0
    torque_comp = params[P.torque_compensation] != 0.0
    use_ballast = params[P.ballast_control] != 0.0
    use_cable = params[P.cable_control] != 0.0
    return pitch_comp, torque_comp, use_ballast, use_cable


@per_step
def _rosco_features(params):
    """(wind speed estimator, peak shaving, pitch actuator model, measured power read)."""
    tsr = int(params[P.torque_law]) == _TORQUE_TSR
    reference = int(params[P.tsr_reference])
    use_peak_shaving = params[P.peak_shaving] != 0.0
    compensated = params[P.pitch_compensation] != 0.0
    use_estimator = use_peak_shaving or (tsr and reference == _TSR_FROM_WIND) or \
        int(params[P.ipc_mode]) != _IPC_OFF or \
        (compensated and uses_ramp(params)) or \
        int(params[P.yaw_mode]) != _YAW_OFF or \
        int(params[P.power_reference_mode]) == power_reference.SPEED_TABLE  # they read the estimate
    use_actuator = int(params[P.pitch_actuator_model]) != _NO_ACTUATOR_MODEL
    reads_power = params[P.setpoint_smoother] != 0.0 or (tsr and reference == _TSR_FROM_POWER)
    return use_estimator, use_peak_shaving, use_actuator, reads_power


@per_step
def _blade_features(params):
    """(individual pitch control, trailing-edge flap control, tower damping, shutdown procedure, per-blade
    pitch chain): IPC, the tower damping, the shutdown procedure and the pitch faults each need the blades'
    own limits and memories."""
    use_ipc = int(params[P.ipc_mode]) != _IPC_OFF
    use_tower_damping = int(params[P.tower_damping_mode]) != _TOWER_DAMPING_OFF
    use_shutdown = params[P.shutdown_enabled] != 0.0
    collective_actuator = int(params[P.pitch_actuator_model]) != _NO_ACTUATOR_MODEL  # the shutdown acts before it
    per_blade = use_ipc or use_tower_damping or (use_shutdown and not collective_actuator) or \
        int(params[P.pitch_fault_mode]) != pitch_faults.NONE or int(params[P.wake_control_mode]) != _WAKE_CONTROL_OFF
    return use_ipc, int(params[P.flap_mode]) != _FLAPS_OFF, use_tower_damping, use_shutdown, per_blade


@per_step
def initialise(params, state, inputs):
    """Initialise every block from the first call's measurements."""
    dt = inputs[I.dt]
    state[S.dt] = dt
    if int(params[P.speed_filter_order]) == 1:
        filters.set_lowpass1(state, S.speed_lpf, params[P.speed_filter_frequency], dt)
    else:
        filters.set_lowpass2(state, S.speed_lpf, params[P.speed_filter_frequency],
                             params[P.speed_filter_damping], dt)
    if params[P.notch_enabled] != 0.0:
        filters.set_notch(state, S.speed_notch, params[P.notch_frequency], params[P.notch_beta_num],
                          params[P.notch_beta_den], dt)
    else:
        filters.set_identity(state, S.speed_notch)
    speed = filters.reset(state, S.speed_notch, filters.reset(state, S.speed_lpf, inputs[I.generator_speed]))
    for n in range(array_length(params, P.speed_notch_frequency)):
        base = S.speed_notches + n * BIQUAD_SIZE
        filters.set_notch(state, base, array_item(params, P.speed_notch_frequency, n),
                          array_item(params, P.speed_notch_beta_num, n), array_item(params, P.speed_notch_beta_den, n),
                          dt)
        speed = filters.reset(state, base, speed)
    platform_rate.initialise(params, state, dt, inputs)
    pitch = saturate(inputs[I.blade_pitch], params[P.pitch_min], params[P.pitch_max])
    if int(params[P.schedule_filter_order]) == 2:
        filters.set_lowpass2(state, S.schedule_lpf, params[P.schedule_filter_frequency],
                             params[P.schedule_filter_damping], dt)
    else:
        filters.set_lowpass1(state, S.schedule_lpf, params[P.schedule_filter_frequency], dt)
    filters.reset(state, S.schedule_lpf, pitch)
    state[S.schedule_index] = 0.0
    state[S.pi_integral] = pitch
    state[S.pitch_command] = pitch
    state[S.pitch_unlimited] = pitch
    region = update_region(params, 0.0, pitch, speed)
    state[S.region3] = region
    torque_rating = power_reference.ratings(params)[1]
    state[S.torque_command] = saturate(base_torque(params, region, speed, torque_rating), params[P.torque_min],
                                       params[P.torque_max])
    state[S.min_pitch] = params[P.pitch_min]
    if int(params[P.torque_law]) == _TORQUE_TSR:
        # ROSCO starts the TSR loop (and the estimator's torque filter) from this torque
        initial = setpoint_smoother.rosco_initial_torque(params, inputs[I.generator_speed])
        state[S.torque_command] = initial
        tsr_tracking.initialise(params, state, dt, initial)
    use_estimator, _, _, _ = _rosco_features(params)
    if use_estimator:
        wind_estimator.initialise(params, state, dt, inputs)
    pitch_actuator.initialise(params, state, dt, pitch)
    state[S.pitch_collective] = pitch
    for k in range(3):
        state[S.blade_pitch_limited + k] = pitch
        state[S.blade_pitch_sent + k] = pitch
    ipc.initialise(params, state, dt)
    flaps.initialise(params, state, dt)
    tower_damping.initialise(params, state, dt)
    shutdown_procedure.initialise(params, state, dt, pitch)
    yaw_control.initialise(params, state, dt)
    power_reference.initialise(params, state, dt)
    startup.initialise(params, state, dt)
    torque_transitions.initialise(params, state)
    state[S.shutdown_torque] = state[S.torque_command]
    if params[P.setpoint_smoother] != 0.0:
        setpoint_smoother.initialise(params, state, dt, inputs[I.generator_power])
    _, _, use_ballast, use_cable = _features(params)
    heel = inputs[I.platform_pitch] if (use_ballast or use_cable) else 0.0
    ballast.initialise(params, state, dt, heel)
    cable.initialise(params, state, dt, heel)
    state[S.steps] = 0.0
    state[S.fault_latched] = 0.0
    state[S.fault_detail] = -1.0
    state[S.rotor_running] = 0.0
    state[S.stalled] = 0.0
    state[S.initialised] = 1.0


@per_step
def _hold(params, state, inputs, outputs, last_outputs, fault, which):
    """Fallback on a bad input: repeat the last call's commands (cables and yaw still).

    ``last_outputs`` holds the last call's outputs (it may be ``outputs``
    itself, and the copy is then a no-op); after a fallback they are the held
    ones, so a run of bad inputs keeps the last valid commands.  The state
    itself is not written."""
    if state[S.initialised] != 0.0:
        for k in range(N_OUTPUTS):
            outputs[k] = last_outputs[k]
        for i in range(_N_ACT):
            outputs[O.cable_delta_length_rate_1 + i] = 0.0
        outputs[O.yaw_rate_command] = 0.0  # a held call never keeps the nacelle yawing
    else:
        for k in range(N_OUTPUTS):
            outputs[k] = 0.0
        measured = inputs[I.blade_pitch]
        pitch = measured if (measured == measured and abs(measured) <= 3.2) else params[P.pitch_max]
        outputs[O.pitch_command] = saturate(pitch, params[P.pitch_min], params[P.pitch_max])
        for k in range(3):
            outputs[O.blade_pitch_command_1 + k] = outputs[O.pitch_command]
    outputs[O.fault] = fault
    outputs[O.fault_input] = which
    state[S.fault_detail] = which


@per_step
def step(params, state, inputs, outputs):
    """Run one control step; see the module docstring. Returns a Fault code.

    The last outputs live in ``state[S.outputs]``: pass that very slice as
    ``outputs`` (as :class:`discon_py.harness.controller.Controller` does), or any
    vector, which is then copied there after a completed step."""
    kept = state[S.outputs:S.outputs + N_OUTPUTS]
    result = advance(params, state, inputs, outputs, kept)
    if result < 0:
        return result  # a held call (every error; warnings step): the state is not written
    if kept.ctypes.data != outputs.ctypes.data:
        for j in range(N_OUTPUTS):
            kept[j] = outputs[j]
    return result


@per_step
def advance(params, state, inputs, outputs, last_outputs):
    """One control step with the last call's outputs passed in (:func:`step`
    keeps them in the state).  The DISCON record map
    (:mod:`discon_py.discon.record_map`) steps in place in the library's log ring: the
    inputs and outputs of a logged call are written straight into its log
    row, and ``last_outputs`` is the previous call's row.  Returns a Fault
    code.

    The blocks below run in the order of the module docstring, each one a
    function inlined here (``per_step_inline``: one compiled function, as
    fast as a single body); what one block hands the next is named."""
    pitch_comp, torque_comp, use_ballast, use_cable = _features(params)
    use_estimator, use_peak_shaving, use_actuator, reads_power = _rosco_features(params)
    use_ipc, use_flaps, use_tower_damping, use_shutdown, per_blade = _blade_features(params)
    use_yaw = int(params[P.yaw_mode]) != _YAW_OFF
    use_wake_control = int(params[P.wake_control_mode]) != _WAKE_CONTROL_OFF
    rate_source = int(params[P.platform_rate_source]) if (pitch_comp or torque_comp) else -1
    fault, which = _input_fault(params, state, inputs, rate_source, use_ballast or use_cable, reads_power,
                                use_estimator, use_ipc or use_flaps, use_ipc, use_tower_damping,
                                (use_shutdown and params[P.shutdown_yaw_error_trigger] != 0.0) or
                                (use_estimator and params[P.wind_estimator_vane_projection] != 0.0), use_yaw,
                                use_wake_control, params[P.startup_enabled] != 0.0)
    if fault != 0:
        _hold(params, state, inputs, outputs, last_outputs, fault, which)
        return fault
    first_call = state[S.initialised] == 0.0
    if first_call:
        initialise(params, state, inputs)
    dt = state[S.dt]
    state[S.previous_time] = inputs[I.time]
    torque_law = int(params[P.torque_law])
    use_smoother = params[P.setpoint_smoother] != 0.0

    speed, rate, wind_filtered = _measurements(params, state, inputs, dt, rate_source, use_estimator, first_call)
    beta_td = tower_damping.step(params, state, dt, inputs, first_call) if use_tower_damping else 0.0
    shutting_down = shutdown_procedure.update(params, state, inputs, state[S.pitch_command], first_call) \
        if use_shutdown else False
    outputs[O.yaw_rate_command] = yaw_control.step(params, state, inputs, wind_filtered, first_call) \
        if use_yaw else 0.0
    k, w, kp, ki = _scheduled_gains(params, state)
    pitch_min = state[S.min_pitch]  # the last call's (raised by peak shaving), as ROSCO's PI limits
    pitch_max = params[P.pitch_max]
    shutdown, stalled = _protection(params, state, speed)
    hold = first_call and int(params[P.first_call]) == _FIRST_CALL_HOLD and not shutdown
    speed_rating, torque_rating, pitch_rating = power_reference.ratings(params)
    waiting = False
    if params[P.startup_enabled] != 0.0:
        speed_rating, torque_rating, waiting = startup.update(params, state, inputs, first_call, speed_rating,
                                                              torque_rating)
    pitch_reference, transition_torque, transition_region, tsr_reference, tsr_region3 = _speed_references(
        params, state, inputs, dt, speed, pitch_min, torque_law, use_smoother, first_call, speed_rating,
        torque_rating, speed_rating * torque_rating * pitch_rating)

    beta_c = _pitch_compensation(params, k, w, rate, wind_filtered, pitch_comp and not shutdown and not hold)
    pitch_pi, pitch, lower = _collective_pitch(params, state, dt, speed, pitch_reference, kp, ki, beta_c,
                                               wind_filtered, pitch_min, pitch_max, use_peak_shaving,
                                               use_actuator, per_blade, shutdown, hold,
                                               power_reference.min_pitch(params, pitch_rating), waiting,
                                               use_shutdown, shutting_down)
    pitch = _blade_pitch(params, state, dt, inputs, outputs, last_outputs, pitch, lower, pitch_min, pitch_max,
                         use_ipc, per_blade, beta_td, use_shutdown, shutting_down, shutdown, hold, first_call,
                         use_wake_control)
    state[S.pitch_command] = pitch
    _flap_commands(params, state, dt, inputs, outputs, use_flaps, first_call)

    region, region_code, torque_base = _torque_region(params, state, dt, speed, pitch, torque_law,
                                                      transition_torque, transition_region, tsr_reference,
                                                      tsr_region3, first_call, torque_rating)
    state[S.region3] = region
    tau_c = _torque_compensation(params, k, w, rate, torque_comp and not stalled and not shutdown)
    torque = _torque_command(params, state, dt, torque_base + tau_c, stalled, shutdown, hold, use_shutdown,
                             shutting_down, torque_law, speed, torque_rating)

    moment_b, heel_avg, moment_c = _platform_actuators(params, state, dt, inputs, outputs, use_ballast, use_cable)
    return _write_outputs(state, outputs, pitch, torque, pitch_pi, beta_c, tau_c, speed, rate, region_code, kp, ki,
                          moment_b, heel_avg, moment_c)


# ---------------------------------------------------------------------------
# The blocks of one step, in the order advance() runs them.  Each is inlined
# into advance() at Numba's IR level (per_step_inline), so the step compiles
# to one function: the flags and signals passed here cost nothing per call.


@per_step_inline
def _input_fault(params, state, inputs, rate_source, reads_platform, reads_power, use_estimator, reads_blades,
                 use_ipc, reads_tower, reads_vane, reads_yaw, reads_azimuth, reads_rotor_speed):
    """(fault, input) of the first input the step would read that is bad
    (:mod:`discon_py.law.input_checks`), or a time step that changed or a time
    that went back since the last call; (0, -1) when every input is valid."""
    fault, which = check_inputs(params, inputs, reads_platform, rate_source)
    if fault == 0 and reads_power:
        fault, which = check_generator_power(params, inputs)
    if fault == 0 and use_estimator:
        fault, which = check_estimator_inputs(params, inputs)
    if fault == 0 and reads_blades:
        fault, which = check_blade_inputs(params, inputs, use_ipc)
    if fault == 0 and reads_tower:
        fault, which = check_tower_acceleration(inputs)
    if fault == 0 and reads_vane:
        fault, which = check_nacelle_vane(inputs)
    if fault == 0 and reads_yaw:
        fault, which = check_yaw_inputs(inputs)
    if fault == 0 and reads_azimuth:
        fault, which = check_azimuth(inputs)
    if fault == 0 and reads_rotor_speed:
        fault, which = check_rotor_speed(params, inputs)
    if fault == 0 and state[S.initialised] != 0.0 and abs(inputs[I.dt] - state[S.dt]) > 1e-6 * state[S.dt]:
        fault, which = _DT_CHANGED, _IN_DT
    if fault == 0 and state[S.initialised] != 0.0 and inputs[I.time] < state[S.previous_time]:
        fault, which = _TIME_BACK, _IN_TIME
    return fault, which


@per_step_inline
def _measurements(params, state, inputs, dt, rate_source, use_estimator, first_call):
    """(omega_f, phi_dot, filtered wind estimate): the generator speed through
    its low-pass and notches, the platform pitch rate
    (:mod:`discon_py.law.blocks.platform_rate`; 0 when no compensation reads
    it) and the wind speed estimator (0 when off)."""
    speed = filters.step(state, S.speed_notch, filters.step(state, S.speed_lpf, inputs[I.generator_speed]))
    for n in range(array_length(params, P.speed_notch_frequency)):
        speed = filters.step(state, S.speed_notches + n * BIQUAD_SIZE, speed)
    rate = platform_rate.step(params, state, dt, inputs) if rate_source >= 0 else 0.0
    wind_filtered = 0.0
    if use_estimator:
        wind_filtered = wind_estimator.step(params, state, dt, inputs, state[S.torque_command],
                                            state[S.pitch_command], first_call)
    return speed, rate, wind_filtered


@per_step_inline
def _scheduled_gains(params, state):
    """(k, w, k_p, k_i): the gain schedule's bracket on the (filtered) previous
    pitch command and the PI gains of eq:pi_gains there."""
    schedule_input = filters.step(state, S.schedule_lpf, state[S.pitch_command])
    k, w = bracket(params, P.schedule_pitch, schedule_input, int(state[S.schedule_index]))
    state[S.schedule_index] = k
    return k, w, value(params, P.kp, k, w), value(params, P.ki, k, w)


@per_step_inline
def _protection(params, state, speed):
    """(shutdown, stalled): latch the overspeed shutdown above
    ``overspeed_ratio`` x rated speed, and the rotor stall: once the rotor has
    run, a filtered speed below the threshold latches the warning and releases
    the torque until it recovers."""
    rated_speed = params[P.rated_generator_speed]
    if params[P.overspeed_protection] != 0.0 and speed > params[P.overspeed_ratio] * rated_speed:
        state[S.fault_latched] = _OVERSPEED
    shutdown = state[S.fault_latched] == _OVERSPEED
    stall_speed = params[P.stall_speed_ratio] * rated_speed
    if stall_speed > 0.0:
        if speed > 2.0 * stall_speed:
            state[S.rotor_running] = 1.0
            state[S.stalled] = 0.0
        elif speed < stall_speed and state[S.rotor_running] != 0.0:
            state[S.stalled] = 1.0
            if state[S.fault_latched] == 0.0:
                state[S.fault_latched] = _STALLED
    return shutdown, state[S.stalled] != 0.0


@per_step_inline
def _speed_references(params, state, inputs, dt, speed, pitch_min, torque_law, use_smoother, first_call,
                      speed_rating, torque_rating, power_rating):
    """(omega_ref of the pitch PI, transition torque, transition region, TSR
    speed reference, TSR region 3): the setpoint smoother's references and the
    ROSCO torque laws' inputs, which read the previous pitch command (ROSCO's
    order of operations); then the smoother's update."""
    use_table = int(params[P.power_reference_mode]) == power_reference.SPEED_TABLE
    table_speed = power_reference.table_speed(params, state, state[S.wind_estimate], first_call) \
        if use_table else 0.0
    pitch_reference = table_speed if use_table else params[P.rated_generator_speed] * speed_rating
    if use_smoother:
        pitch_reference = setpoint_smoother.pitch_reference(state, pitch_reference)
    transition_torque = 0.0
    transition_region = 0.0
    if torque_law == _TORQUE_TRANSITIONS:
        base = params[P.torque_reference_speed_value]
        if params[P.resonance_avoidance] != 0.0:
            base = resonance_avoidance.step(params, state, dt, base, first_call)
        reference = table_speed if use_table else setpoint_smoother.rated_torque_reference(params, speed_rating, base)
        if use_smoother:
            reference = setpoint_smoother.torque_reference(state, reference)
        transition_torque, transition_region = torque_transitions.step(
            params, state, dt, speed, reference, state[S.pitch_command], state[S.torque_command], pitch_min,
            first_call, torque_rating)
    tsr_reference = 0.0
    tsr_region3 = False
    if torque_law == _TORQUE_TSR:
        shift = state[S.smoother_shift] if use_smoother else 0.0
        power = inputs[I.generator_power]
        if first_call:
            power = setpoint_smoother.rosco_initial_power(params, inputs[I.generator_speed])
        tsr_reference = tsr_tracking.reference(params, state, dt, state[S.wind_estimate], power,
                                               state[S.torque_command], shift, first_call, speed_rating,
                                               table_speed, use_table)
        tsr_region3 = state[S.pitch_command] >= pitch_min + params[P.region3_pitch_margin]
    if use_smoother:
        initial_power = setpoint_smoother.rosco_initial_power(params, inputs[I.generator_speed]) \
            if first_call else 0.0  # read by update() on the first call only
        setpoint_smoother.update(params, state, state[S.pitch_command], pitch_min, inputs[I.generator_power],
                                 first_call, initial_power, power_rating)
    return pitch_reference, transition_torque, transition_region, tsr_reference, tsr_region3


@per_step_inline
def _pitch_compensation(params, k, w, rate, wind_filtered, active):
    """beta_c = -k_c,beta phi_dot (eq:beta_c) with k_c,beta at the schedule's
    bracket times the wind ramp (:func:`~.blocks.parallel_compensation.ramp`), or 0
    when ``active`` is false (off, shut down or holding)."""
    if not active:
        return 0.0
    return pitch_compensation(value(params, P.kc_pitch, k, w) * compensation_ramp(params, wind_filtered), rate)


@per_step_inline
def _collective_pitch(params, state, dt, speed, pitch_reference, kp, ki, beta_c, wind_filtered, pitch_min,
                      pitch_max, use_peak_shaving, use_actuator, per_blade, shutdown, hold, rating_min_pitch,
                      waiting, use_shutdown, shutting_down):
    """(PI output, collective pitch command, lower pitch limit): the PI on
    e = omega_ref - omega_f within [pitch_min, pitch_max], plus beta_c before
    the saturation at the lower limit (pitch_min, raised by peak shaving) and
    pitch_max (pitch_max alone after a shutdown), then the rate limit (through
    the actuator model when there is one).  A first call that holds returns
    the measured pitch unchanged."""
    if hold:
        pitch_pi = state[S.pitch_command]
        state[S.pitch_unlimited] = pitch_pi
        lower = peak_shaving.update(params, state, wind_filtered, rating_min_pitch) if use_peak_shaving \
            else params[P.pitch_min]
        return pitch_pi, pitch_pi, lower
    if waiting:  # the start-up procedure before its release holds the PI at the pitch read back
        pitch_pi = pi_step(state, S.pi_integral, pitch_reference - speed, kp, ki, dt, state[S.pitch_command],
                           state[S.pitch_command])
    else:
        pitch_pi = pi_step(state, S.pi_integral, pitch_reference - speed, kp, ki, dt, pitch_min, pitch_max)
    lower = peak_shaving.update(params, state, wind_filtered, rating_min_pitch) if use_peak_shaving \
        else params[P.pitch_min]
    target = pitch_max if shutdown else saturate(pitch_pi + beta_c, lower, pitch_max)
    state[S.pitch_unlimited] = target
    if use_actuator:  # one actuator model on the collective command: the shutdown procedure acts before it
        limited = rate_limit(target, state[S.pitch_pre_actuator], params[P.pitch_rate_max], dt)
        command = shutdown_procedure.pitch(state, 0, limited, shutting_down, dt) if use_shutdown and not shutdown \
            else limited
        pitch = pitch_actuator.step(params, state, dt, command, state[S.pitch_command], limited)
    elif per_blade:
        pitch = rate_limit(target, state[S.pitch_collective], params[P.pitch_rate_max], dt)
    else:
        pitch = rate_limit(target, state[S.pitch_command], params[P.pitch_rate_max], dt)
    return pitch_pi, pitch, lower


@per_step_inline
def _blade_pitch(params, state, dt, inputs, outputs, last_outputs, pitch, lower, pitch_min, pitch_max, use_ipc,
                 per_blade, beta_td, use_shutdown, shutting_down, shutdown, hold, first_call, use_wake_control):
    """Each blade's command, written to the outputs; returns the pitch command
    the next call reads.  Without a per-blade feature every blade takes the
    collective command.  With IPC (:mod:`discon_py.law.blocks.ipc`), the tower
    damping (:mod:`discon_py.law.blocks.tower_damping`) or pitch faults
    (:mod:`discon_py.law.blocks.pitch_faults`) each blade is the collective
    command plus the tower damping's pitch, saturated, plus its IPC pitch,
    limited per blade (minimum pitch with the hard IPC saturation, rate limit,
    the shutdown procedure's command once it has fired
    (:mod:`discon_py.law.blocks.shutdown_procedure`), pitch floor, rate limit
    again, as ROSCO), then faulted; the mean of the
    three as the controller reads them back (without the fault offsets, with
    a stuck blade's angle) is returned."""
    if not per_blade:
        for blade_number in range(3):
            outputs[O.blade_pitch_command_1 + blade_number] = pitch
        return pitch
    if use_ipc:
        ipc.step(params, state, dt, inputs, state[S.rotor_speed_lpf + _Y1], state[S.wind_estimate],
                 state[S.pitch_command], pitch_min, first_call)
    state[S.pitch_collective] = pitch
    total = 0.0
    for blade_number in range(3):
        if hold:
            blade = pitch
            state[S.blade_pitch_limited + blade_number] = blade
            if use_shutdown:
                blade = shutdown_procedure.pitch(state, blade_number, blade, shutting_down, dt)
        else:
            blade = saturate(pitch if shutdown else pitch + beta_td, lower, pitch_max)
            if use_ipc and not shutdown:
                blade += state[S.ipc_pitch + blade_number]
            if int(params[P.ipc_saturation]) == _IPC_HARD_MINIMUM:
                blade = saturate(blade, lower, pitch_max)
            blade = rate_limit(blade, state[S.blade_pitch_limited + blade_number], params[P.pitch_rate_max], dt)
            state[S.blade_pitch_limited + blade_number] = blade
            if use_wake_control:
                blade += wake_control.pitch(params, inputs, blade_number)
            if use_shutdown and not shutdown:  # the law's own overspeed shutdown feathers at the rate limit
                blade = shutdown_procedure.pitch(state, blade_number, blade, shutting_down, dt)
            blade = saturate(blade, params[P.pitch_floor_value], pitch_max)
            blade = rate_limit(blade, state[S.blade_pitch_sent + blade_number], params[P.pitch_rate_max], dt)
        state[S.blade_pitch_sent + blade_number] = blade
        read_back = blade
        if pitch_faults.stuck(params, blade_number, inputs[I.time]):
            read_back = saturate(inputs[I.blade_pitch], params[P.pitch_min], pitch_max) if first_call \
                else last_outputs[O.blade_pitch_command_1 + blade_number]  # records 33/34 unread: blade 1's
        outputs[O.blade_pitch_command_1 + blade_number] = read_back + pitch_faults.offset(params, blade_number)
        total += read_back
    return total / 3.0  # the mean: what the schedule, the estimator and the regions read next call


@per_step_inline
def _flap_commands(params, state, dt, inputs, outputs, use_flaps, first_call):
    """The trailing-edge flap commands (:mod:`discon_py.law.blocks.flaps`; 0 when off)."""
    if use_flaps:
        flaps.step(params, state, dt, inputs, first_call)
    for blade_number in range(3):
        outputs[O.flap_command_1 + blade_number] = state[S.flap_angle + blade_number] if use_flaps else 0.0


@per_step_inline
def _torque_region(params, state, dt, speed, pitch, torque_law, transition_torque, transition_region,
                   tsr_reference, tsr_region3, first_call, torque_rating):
    """(region 3 flag, region code for the outputs, torque before compensation):
    k omega^2 / rated torque on the region logic
    (:mod:`discon_py.law.blocks.torque_control`), ROSCO's region 1.5 / 2.5 PI
    transitions decided before the pitch update, TSR tracking, or no torque
    control (torque_min)."""
    if torque_law == _TORQUE_TRANSITIONS:
        region = 1.0 if transition_region == torque_transitions.REGION_3 else 0.0
        return region, transition_region, transition_torque
    if torque_law == _TORQUE_TSR:
        region = 1.0 if tsr_region3 else 0.0
        region_code = 3.0 if tsr_region3 else 2.0
        return region, region_code, tsr_tracking.step(params, state, dt, speed, tsr_reference, first_call, torque_rating)
    region = update_region(params, state[S.region3], pitch, speed)
    region_code = 3.0 if region > 0.5 else 2.0
    torque_base = base_torque(params, region, speed, torque_rating) if torque_law == _TORQUE_K_OMEGA2 else params[P.torque_min]
    return region, region_code, torque_base


@per_step_inline
def _torque_compensation(params, k, w, rate, active):
    """tau_g,c = -k_c,tau phi_dot (the equation after eq:beta_c) with k_c,tau at
    the schedule's bracket, or 0 when ``active`` is false (off, stalled or shut down)."""
    return torque_compensation(value(params, P.kc_torque, k, w), rate) if active else 0.0


@per_step_inline
def _torque_command(params, state, dt, torque_target, stalled, shutdown, hold, use_shutdown, shutting_down,
                    torque_law, speed, torque_rating):
    """The generator torque command: ``torque_target`` (the region's torque plus
    tau_g,c), torque_min while stalled (never brake or drive backwards a
    stopped rotor), rated torque after an overspeed shutdown, the shutdown
    procedure's falling torque once it has fired (held under the ROSCO torque
    laws' limit of the call, as ROSCO); saturated at [torque_min, tau_g,max],
    then rate limited unless the first call holds."""
    if stalled:
        torque_target = params[P.torque_min]
    elif shutdown:
        torque_target = params[P.rated_generator_torque]
    if use_shutdown and not stalled and not shutdown:  # the law's own stall and overspeed protection first
        torque_target = shutdown_procedure.torque(params, state, torque_target, shutting_down, dt)
        if shutting_down and torque_law != _TORQUE_K_OMEGA2:
            upper = torque_transitions.upper_limit(params, speed, torque_rating)
            torque_target = upper if torque_target > upper else torque_target
    torque_target = saturate(torque_target, params[P.torque_min], params[P.torque_max])
    if hold:
        torque = torque_target
    else:
        torque = rate_limit(torque_target, state[S.torque_command], params[P.torque_rate_max], dt)
    state[S.torque_command] = torque
    return torque


@per_step_inline
def _platform_actuators(params, state, dt, inputs, outputs, use_ballast, use_cable):
    """(ballast moment, mean heel, cable moment): the ballast integrator
    (:mod:`discon_py.law.blocks.ballast`) and cable PID
    (:mod:`discon_py.law.blocks.cable`), their per-actuator commands written to
    the outputs (zero when off)."""
    moment_b = 0.0
    heel_avg = 0.0
    if use_ballast:
        moment_b, heel_avg = ballast.step(params, state, dt, inputs[I.platform_pitch])
    for i in range(_N_ACT):
        outputs[O.ballast_force_1 + i] = moment_b * state[S.ballast_force_gain + i]
    moment_c = 0.0
    if use_cable:
        moment_c = cable.step(params, state, dt, inputs[I.platform_pitch], outputs)
    else:
        for i in range(_N_ACT):
            outputs[O.cable_delta_length_1 + i] = 0.0
            outputs[O.cable_delta_length_rate_1 + i] = 0.0
    return moment_b, heel_avg, moment_c


@per_step_inline
def _write_outputs(state, outputs, pitch, torque, pitch_pi, beta_c, tau_c, speed, rate, region_code, kp, ki,
                   moment_b, heel_avg, moment_c):
    """The step's commands and signals in the outputs; counts the step and
    returns the latched fault (0, or a warning)."""
    result = int(state[S.fault_latched])
    outputs[O.pitch_command] = pitch
    outputs[O.torque_command] = torque
    outputs[O.pitch_pi] = pitch_pi
    outputs[O.pitch_compensation] = beta_c
    outputs[O.torque_compensation] = tau_c
    outputs[O.generator_speed_filtered] = speed
    outputs[O.platform_pitch_rate_filtered] = rate
    outputs[O.region] = region_code
    outputs[O.kp] = kp
    outputs[O.ki] = ki
    outputs[O.ballast_moment] = moment_b
    outputs[O.heel_average] = heel_avg
    outputs[O.cable_moment] = moment_c
    outputs[O.fault] = result
    outputs[O.fault_input] = -1.0
    state[S.fault_detail] = -1.0
    state[S.steps] += 1.0
    return result
