"""Pitch actuator faults injected into the blade commands (Numba; ROSCO PF_Mode 1, 2).

A test of how the turbine and its controller behave when a blade's actuator misbehaves:

* ``offsets`` (PF_Mode 1): blade k's command is sent with the constant error
  ``controller.pitch_faults.offsets[k]`` [rad] added, after every limit (the fault is in the
  hardware, so the sent angle may pass the pitch limits).  The controller does not see it: the
  pitch it reads back next call (the mean that indexes the schedule, drives the estimator and
  decides the torque region) is the command without the offset;
* ``stuck`` (PF_Mode 2): once the time passes ``controller.pitch_faults.stuck_times[k]`` [s],
  blade k's command stays where it was on the last call (on the first call: the measured pitch).
  The controller reads the stuck angle back, while the blade's own rate limit keeps following
  the command it would have sent.

Blades past the end of either list have no fault (offset 0, never stuck).
"""
from ...params.record import P, enum_index
from ..jit import per_step_inline
from ..record_arrays import array_item, array_length

NONE = enum_index("pitch_fault_mode", "none")
OFFSETS = enum_index("pitch_fault_mode", "offsets")
STUCK = enum_index("pitch_fault_mode", "stuck")


@per_step_inline
def offset(params, blade):
    """Blade ``blade``'s (from 0) pitch offset [rad]: 0 unless the mode is ``offsets``."""
    if int(params[P.pitch_fault_mode]) != OFFSETS or blade >= array_length(params, P.pitch_fault_offsets):
        return 0.0
    return array_item(params, P.pitch_fault_offsets, blade)


@per_step_inline
def stuck(params, blade, time):
    """True when blade ``blade``'s (from 0) actuator is stuck at ``time``."""
    if int(params[P.pitch_fault_mode]) != STUCK or blade >= array_length(params, P.pitch_fault_stuck_times):
        return False
    return time > array_item(params, P.pitch_fault_stuck_times, blade)
