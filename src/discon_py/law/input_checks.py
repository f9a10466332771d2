"""Validation of the law's inputs before any state is touched (Numba).

Each input the law reads must be finite and within a plausible range;
otherwise the law returns a fault naming the input and holds its last valid
commands (see :mod:`discon_py.law.step`).  The ranges are deliberately wide: they
catch garbage (uninitialised records, unit mix-ups), not unusual operation.
"""
import math

from ..params.record import P
from .blocks.platform_rate import NACELLE_ACCELERATION, PLATFORM_MOTION, TOWER_TOP_ACCELERATION
from .faults import Fault
from .jit import per_step, per_step_inline
from .signals import I

#: plausible magnitude of each input; generator speed is checked against a
#: multiple of rated speed instead
SPEED_LIMIT_RATIO = 5.0
#: generator power (read by the setpoint smoother only) is checked against this multiple of rated power
POWER_LIMIT_RATIO = 5.0
LIMITS = {
    "time": 1e9, "dt": 10.0, "blade_pitch": 3.2, "platform_pitch": 1.0, "platform_pitch_rate": 2.0,
    "nacelle_pitch_acceleration": 100.0, "tower_top_acceleration": 100.0, "hub_wind_speed": 100.0,
    "blade_root_moment": 1e10, "azimuth": 1e4, "nacelle_vane": 10.0,
    "nacelle_heading": 100.0,
}
_T, _DT, _PITCH = LIMITS["time"], LIMITS["dt"], LIMITS["blade_pitch"]
_PHI, _PHI_DOT = LIMITS["platform_pitch"], LIMITS["platform_pitch_rate"]
_ALPHA, _ACC = LIMITS["nacelle_pitch_acceleration"], LIMITS["tower_top_acceleration"]


_NONFINITE = int(Fault.NONFINITE_INPUT)
_IMPLAUSIBLE = int(Fault.IMPLAUSIBLE_INPUT)
_BAD_DT = int(Fault.BAD_TIME_STEP)
_IN_BLADE_PITCH = int(I.blade_pitch)
_IN_DT = int(I.dt)
_IN_GENERATOR_SPEED = int(I.generator_speed)
_IN_GENERATOR_POWER = int(I.generator_power)
_IN_NACELLE_PITCH_ACCELERATION = int(I.nacelle_pitch_acceleration)
_IN_PLATFORM_PITCH = int(I.platform_pitch)
_IN_PLATFORM_PITCH_RATE = int(I.platform_pitch_rate)
_IN_TIME = int(I.time)
_IN_TOWER_TOP_ACCELERATION = int(I.tower_top_acceleration)
_IN_ROTOR_SPEED = int(I.rotor_speed)
_IN_HUB_WIND_SPEED = int(I.hub_wind_speed)
_WIND = LIMITS["hub_wind_speed"]
_VANE = LIMITS["nacelle_vane"]
_IN_NACELLE_VANE = int(I.nacelle_vane)
_HEADING = LIMITS["nacelle_heading"]
_IN_NACELLE_HEADING = int(I.nacelle_heading)


@per_step_inline
def _bad(x, limit):
    """0 ok, NONFINITE_INPUT, or IMPLAUSIBLE_INPUT."""
    if not math.isfinite(x):
        return _NONFINITE
    if abs(x) > limit:
        return _IMPLAUSIBLE
    return 0


@per_step
def check_inputs(params, inputs, needs_pitch, rate_source):
    """Return (fault, input index) for the first bad input the law will read.

    ``needs_pitch``: platform pitch is read (ballast or cable on);
    ``rate_source``: -1 if no pitch rate is needed, else the source index.
    """
    f = _bad(inputs[I.time], _T)
    if f != 0:
        return f, _IN_TIME
    f = _bad(inputs[I.dt], _DT)
    if f != 0:
        return f, _IN_DT
    if inputs[I.dt] <= 0.0:
        return _BAD_DT, _IN_DT
    f = _bad(inputs[I.generator_speed], SPEED_LIMIT_RATIO * params[P.rated_generator_speed])
    if f != 0:
        return f, _IN_GENERATOR_SPEED
    f = _bad(inputs[I.blade_pitch], _PITCH)
    if f != 0:
        return f, _IN_BLADE_PITCH
    if needs_pitch:
        f = _bad(inputs[I.platform_pitch], _PHI)
        if f != 0:
            return f, _IN_PLATFORM_PITCH
    if rate_source == PLATFORM_MOTION:
        f = _bad(inputs[I.platform_pitch_rate], _PHI_DOT)
        if f != 0:
            return f, _IN_PLATFORM_PITCH_RATE
    elif rate_source == NACELLE_ACCELERATION:
        f = _bad(inputs[I.nacelle_pitch_acceleration], _ALPHA)
        if f != 0:
            return f, _IN_NACELLE_PITCH_ACCELERATION
    elif rate_source == TOWER_TOP_ACCELERATION:
        f = _bad(inputs[I.tower_top_acceleration], _ACC)
        if f != 0:
            return f, _IN_TOWER_TOP_ACCELERATION
    return 0, -1


@per_step
def check_tower_acceleration(inputs):
    """(fault, input index) for the tower-top fore-aft acceleration, read by the tower damping."""
    f = _bad(inputs[I.tower_top_acceleration], _ACC)
    if f != 0:
        return f, _IN_TOWER_TOP_ACCELERATION
    return 0, -1


@per_step
def check_nacelle_vane(inputs):
    """(fault, input index) for the yaw error (nacelle vane), read by the shutdown procedure's trigger."""
    f = _bad(inputs[I.nacelle_vane], _VANE)
    if f != 0:
        return f, _IN_NACELLE_VANE
    return 0, -1


@per_step
def check_yaw_inputs(inputs):
    """(fault, input index) for the nacelle vane and heading, read by the yaw control."""
    f = _bad(inputs[I.nacelle_vane], _VANE)
    if f != 0:
        return f, _IN_NACELLE_VANE
    f = _bad(inputs[I.nacelle_heading], _HEADING)
    if f != 0:
        return f, _IN_NACELLE_HEADING
    return 0, -1


@per_step
def check_generator_power(params, inputs):
    """(fault, input index) for the measured generator power, read only by the setpoint smoother."""
    f = _bad(inputs[I.generator_power], POWER_LIMIT_RATIO * params[P.rated_power])
    if f != 0:
        return f, _IN_GENERATOR_POWER
    return 0, -1


@per_step
def check_estimator_inputs(params, inputs):
    """(fault, input index) for the rotor speed and hub-height wind, read by the wind speed estimator."""
    f = _bad(inputs[I.rotor_speed], SPEED_LIMIT_RATIO * params[P.rated_rotor_speed])
    if f != 0:
        return f, _IN_ROTOR_SPEED
    f = _bad(inputs[I.hub_wind_speed], _WIND)
    if f != 0:
        return f, _IN_HUB_WIND_SPEED
    return 0, -1


_MOMENT = LIMITS["blade_root_moment"]
_AZIMUTH = LIMITS["azimuth"]
_IN_MOMENT_1 = int(I.blade_root_moment_1)
_IN_AZIMUTH = int(I.azimuth)


@per_step
def check_rotor_speed(params, inputs):
    """(fault, input index) for the measured rotor speed alone (the start-up procedure)."""
    f = _bad(inputs[I.rotor_speed], SPEED_LIMIT_RATIO * params[P.rated_rotor_speed])
    if f != 0:
        return f, _IN_ROTOR_SPEED
    return 0, -1


@per_step
def check_azimuth(inputs):
    """(fault, input index) for the azimuth alone (the wake control)."""
    f = _bad(inputs[_IN_AZIMUTH], _AZIMUTH)
    if f != 0:
        return f, _IN_AZIMUTH
    return 0, -1


@per_step
def check_blade_inputs(params, inputs, needs_azimuth):
    """(fault, input index) for the blade root moments (IPC, flap control) and the azimuth (IPC)."""
    for k in range(3):
        f = _bad(inputs[_IN_MOMENT_1 + k], _MOMENT)
        if f != 0:
            return f, _IN_MOMENT_1 + k
    if needs_azimuth:
        f = _bad(inputs[_IN_AZIMUTH], _AZIMUTH)
        if f != 0:
            return f, _IN_AZIMUTH
    return 0, -1
