"""Fault codes returned by the per-step law.

Positive codes are warnings (the law still produces valid commands), negative
codes are errors (the law holds its last valid commands).  The DISCON library
maps them onto aviFAIL and a message naming the record; the Python
``Controller`` names the input signal.
"""
from enum import IntEnum

#: added by the DISCON record map (:data:`discon_py.discon.record_map.discon_step`) to the
#: fault code it returns, so that 0 can only mean "the compiled step raised"
STEP_COMPLETED = 1 << 20


class Fault(IntEnum):
    OK = 0
    #: filtered generator speed above overspeed_ratio x rated: pitch ramps to
    #: pitch_max at the rate limit, torque holds rated torque; latched
    OVERSPEED = 1
    #: filtered generator speed fell below stall_speed_ratio x rated after the
    #: rotor had been running (a stopped or reversing rotor): generator torque
    #: goes to torque_min until the rotor recovers; latched (reported on every
    #: later call, like the overspeed); an overspeed shutdown keeps its code
    ROTOR_STALLED = 2
    #: an input is NaN or infinite: last valid commands held
    NONFINITE_INPUT = -1
    #: an input is outside its physically plausible range: last valid commands held
    IMPLAUSIBLE_INPUT = -2
    #: dt <= 0
    BAD_TIME_STEP = -3
    #: dt differs from the first call's dt
    TIME_STEP_CHANGED = -4
    #: the time (record 2) is earlier than the last stepped call's without a restart in between (a host's
    #: time never goes back; OpenFAST's restart restores the checkpoint's time with the state): last valid
    #: commands held (ROSCO ignores it; docs/explanation/reliability.md)
    TIME_WENT_BACK = -5
    #: (DISCON record map) a record the enabled features read or write lies
    #: beyond the array size in avrSWAP record 129; nothing stepped or written
    RECORD_UNAVAILABLE = -10
    #: (DISCON record map) the law produced a non-finite command, or one beyond
    #: float32 range; the records keep their previous values
    NONFINITE_COMMAND = -11


DESCRIPTIONS = {
    Fault.OK: "healthy",
    Fault.OVERSPEED: "generator overspeed: safe shutdown latched (pitch to feather at the rate limit)",
    Fault.ROTOR_STALLED: "rotor stalled or reversing: generator torque released to its minimum",
    Fault.NONFINITE_INPUT: "input is NaN or infinite; last valid commands held",
    Fault.IMPLAUSIBLE_INPUT: "input outside its plausible range; last valid commands held",
    Fault.BAD_TIME_STEP: "time step must be > 0",
    Fault.TIME_STEP_CHANGED: "time step differs from the first call's",
    Fault.TIME_WENT_BACK: "time went back (earlier than the last call's, without a restart); last valid commands held",
    Fault.RECORD_UNAVAILABLE: "the record lies beyond the avrSWAP size given in record 129, "
                              "but the enabled features need it",
    Fault.NONFINITE_COMMAND: "the law produced a non-finite command (or one beyond float32 range); previous commands kept",
}
