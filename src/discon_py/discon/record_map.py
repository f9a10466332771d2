"""The avrSWAP record map: DISCON records in, law, DISCON records out (Numba @cfunc).

:data:`discon_step` is the compiled function the shared library's C shim
(``discon/csrc/discon_shim.c``) calls on every time step, through a function pointer
fetched once at start-up::

    int32 discon_step(float32 *swap, int32 n_records, float64 *params, float64 *state,
                      float64 *io, float64 *last_io)

``swap`` is the host's avrSWAP array (record k is ``swap[k - 1]``),
``n_records`` its size from record 129 (checked by the shim), ``params`` the
packed parameter record (:mod:`discon_py.params.record`) and ``state`` the turbine's
state vector (:mod:`discon_py.law.state`).  ``io`` is the call's vector of
:data:`~discon_py.law.signals.IO_SIZE` slots, the inputs then the outputs, and
``last_io`` the previous call's: the shim passes the state's own ``S.inputs``
and ``S.outputs`` slots (the same vector for both), or, on a call it logs, a
row of the turbine's log ring, so the step writes the log row itself and
logging copies nothing.  It

1. copies the input records named in :data:`discon_py.law.signals.INPUTS` into
   the inputs of ``io`` (float32 -> float64).  Records past
   ``n_records`` (platform motion, 1005 and 1011) are never touched: their
   inputs become NaN, so the law reports them only if an enabled feature reads
   them, and the fault is then re-labelled :attr:`Fault.RECORD_UNAVAILABLE`
   with the record number in ``state[S.fault_detail]``;
2. checks that the cable-control (2601-2800) and structural-control
   (2801-3000) records the enabled features write lie within ``n_records``;
3. calls :func:`discon_py.law.step.advance` with the inputs and outputs of ``io``
   and the outputs of ``last_io`` (the law itself is the paper's Fig. 2: PI pitch
   with eq:pi_gains gains, parallel compensation eq:beta_c / eq:m_tau,
   ballast and cable loops on eq:ptfm);
4. writes only the records the controller owns, and only values a float32
   record holds as finite numbers (else :attr:`Fault.NONFINITE_COMMAND`): 42-44 (the blade pitch
   commands: the collective one, plus each blade's IPC pitch when individual
   pitch control is on), 45 (blade 1's command, as ROSCO), 47 (generator torque),
   120-122 (the flap commands, in degrees as ROSCO writes them, only with flap
   control on), the fixed
   flags 35 = 1 (contactor on), 36 = 0 (brake off), 41 = 0, 46 = 0, 48 = 0 (the
   yaw rate command instead, with yaw control on),
   55 = 0, 56 = 0 (no overrides), 65 = 0 (no logging channels), 79 = 4
   (power-torque request mode); cable k's DeltaL and DeltaLdot to records
   2601 + 2(c - 1) and 2602 + 2(c - 1) with c = cable_first_channel + k - 1;
   column k's vertical ballast force to the z force slot J + 18 of
   structural-control group g = ballast_first_stc_group + k - 1,
   J = 2800 + N (g - 1), N = stc_group_size.

It returns ``fault + STEP_COMPLETED``.  A Numba cfunc that raises prints the
exception and returns 0, so 0 can only mean "the compiled step raised".

The library normally steps with a copy of this cfunc compiled ahead of time
and linked into it (:mod:`discon_py.discon.compiled_step`, from :func:`record_map`);
:data:`discon_step` itself is the fallback when the package's sources
changed since the build, and what in-process harnesses compare against.
The cfunc is cached on disk (``cache=True``), so a fallback start-up with a
warm cache loads it in a fraction of a second.  Numba keys a cache entry on this file
only, not on the law's modules it links in; importing :mod:`discon_py` runs
:func:`discon_py.discon.numba_cache.ensure_fresh`, which clears the package's caches
when any source changed, so a stale law is never linked.
"""
from __future__ import annotations

import math

import numpy as np
from numba import carray, cfunc, types

from ..law import step as law
from ..law.faults import STEP_COMPLETED, Fault
from ..law.jit import OPTIONS, per_step
from ..law.signals import INPUTS, IO_OUTPUTS, IO_SIZE, N_INPUTS, N_OUTPUTS, OUTPUTS, O
from ..law.state import STATE_SIZE, S
from ..params.record import RECORD_SIZE, P

#: records the controller writes with a fixed value: (record, value)
FIXED_RECORDS = ((35, 1.0), (36, 0.0), (41, 0.0), (46, 0.0), (48, 0.0), (55, 0.0), (56, 0.0),
                 (65, 0.0), (79, 4.0))
#: individual pitch command records (blade 1, 2, 3); record 45 carries blade 1's
INDIVIDUAL_PITCH_RECORDS = (42, 43, 44)
#: flap command records (blade 1, 2, 3), in degrees.  Like every record the
#: controller writes they lie below record 129, which the shim requires of any
#: host (DISCON_PY_MIN_RECORDS), so they need no availability check
FLAP_RECORDS = (120, 121, 122)
_RAD_TO_DEG = 180.0 / math.pi
#: first record of the cable-control block and its last record
CABLE_BLOCK_FIRST, CABLE_BLOCK_LAST = 2601, 2800
#: the structural-control block: groups start at J = STC_BLOCK_BASE + N (g - 1)
STC_BLOCK_BASE, STC_BLOCK_LAST = 2800, 3000
#: offset of the vertical (z) force slot in a structural-control group
STC_FORCE_Z_OFFSET = 18

SIGNATURE = types.int32(types.CPointer(types.float32), types.int32, types.CPointer(types.float64),
                        types.CPointer(types.float64), types.CPointer(types.float64), types.CPointer(types.float64))

_INPUT_RECORDS = np.array([s.record for s in INPUTS], dtype=np.int64)
_PITCH_RECORD = OUTPUTS[O.pitch_command].record
_TORQUE_RECORD = OUTPUTS[O.torque_command].record
_FIXED_REC = np.array([r for r, _ in FIXED_RECORDS], dtype=np.int64)
_FIXED_VAL = np.array([v for _, v in FIXED_RECORDS], dtype=np.float32)
_IPC_REC = np.array(INDIVIDUAL_PITCH_RECORDS, dtype=np.int64)

_S_FAULT_DETAIL = int(S.fault_detail)
_O_PITCH = int(O.pitch_command)
_O_BLADE_PITCH_1 = int(O.blade_pitch_command_1)
_O_FLAP_1 = int(O.flap_command_1)
_P_FLAP_MODE = int(P.flap_mode)
_P_YAW_MODE = int(P.yaw_mode)
_O_YAW_RATE = int(O.yaw_rate_command)
#: the yaw rate command's record (written with yaw control on; 0 among the fixed records otherwise)
YAW_RATE_RECORD = 48
_FLAP_REC = np.array(FLAP_RECORDS, dtype=np.int64)
_O_TORQUE = int(O.torque_command)
_O_FAULT_INPUT = int(O.fault_input)
_O_BALLAST_1 = int(O.ballast_force_1)
_O_CABLE_1 = int(O.cable_delta_length_1)
_O_CABLE_RATE_1 = int(O.cable_delta_length_rate_1)
_P_CABLE_CONTROL = int(P.cable_control)
_P_CABLE_COUNT = int(P.cable_count)
_P_CABLE_FIRST = int(P.cable_first_channel)
_P_BALLAST_CONTROL = int(P.ballast_control)
_P_BALLAST_COLUMNS = int(P.ballast_columns)
_P_STC_FIRST = int(P.ballast_first_stc_group)
_P_STC_SIZE = int(P.stc_group_size)
_NONFINITE = int(Fault.NONFINITE_INPUT)
_UNAVAILABLE = int(Fault.RECORD_UNAVAILABLE)
_NONFINITE_COMMAND = int(Fault.NONFINITE_COMMAND)
#: the largest finite float32: a command beyond it (or NaN) is never written (NaN fails the comparison)
_F32_MAX = float(np.finfo(np.float32).max)


def cable_records(first_channel: int, k: int) -> tuple[int, int]:
    """(DeltaL, DeltaLdot) records of cable k (0-based) whose first channel is ``first_channel``."""
    c = first_channel + k
    return CABLE_BLOCK_FIRST + 2 * (c - 1), CABLE_BLOCK_FIRST + 2 * (c - 1) + 1


def ballast_force_record(first_group: int, group_size: int, k: int) -> int:
    """Vertical force record of ballast column k (0-based)."""
    g = first_group + k
    return STC_BLOCK_BASE + group_size * (g - 1) + STC_FORCE_Z_OFFSET


@per_step
def _unavailable(state, outputs, last_outputs, record):
    """A call that cannot step because an actuator record lies past record 129:
    the law does not run, and the call's outputs repeat the last call's (its
    log row, and a later held call, show the last commands)."""
    state[_S_FAULT_DETAIL] = record
    for k in range(N_OUTPUTS):
        outputs[k] = last_outputs[k]
    return np.int32(_UNAVAILABLE + STEP_COMPLETED)


def record_map(swap_ptr, n_records, params_ptr, state_ptr, io_ptr, last_io_ptr):
    """The record map's Python source, compiled as :data:`discon_step`
    (and ahead of time by :mod:`discon_py.discon.compiled_step`)."""
    swap = carray(swap_ptr, (n_records,))
    params = carray(params_ptr, (RECORD_SIZE,))
    state = carray(state_ptr, (STATE_SIZE,))
    io = carray(io_ptr, (IO_SIZE,))
    inputs = io[:IO_OUTPUTS]
    outputs = io[IO_OUTPUTS:]
    last_outputs = carray(last_io_ptr, (IO_SIZE,))[IO_OUTPUTS:]

    # 1. inputs
    for k in range(N_INPUTS):
        rec = _INPUT_RECORDS[k]
        if rec <= 0:
            inputs[k] = 0.0
        elif rec <= n_records:
            inputs[k] = swap[rec - 1]
        else:
            inputs[k] = math.nan

    # 2. the platform actuator records must exist
    use_cable = params[_P_CABLE_CONTROL] != 0.0
    use_ballast = params[_P_BALLAST_CONTROL] != 0.0
    n_cables = int(params[_P_CABLE_COUNT])
    n_columns = int(params[_P_BALLAST_COLUMNS])
    first_channel = int(params[_P_CABLE_FIRST])
    first_group = int(params[_P_STC_FIRST])
    group_size = int(params[_P_STC_SIZE])
    if use_cable:
        cable_limit = n_records if n_records < CABLE_BLOCK_LAST else CABLE_BLOCK_LAST
        for k in range(n_cables):
            rec = CABLE_BLOCK_FIRST + 2 * (first_channel + k - 1)
            if rec + 1 > cable_limit:
                return _unavailable(state, outputs, last_outputs, rec if rec > cable_limit else rec + 1)
    if use_ballast:
        stc_limit = n_records if n_records < STC_BLOCK_LAST else STC_BLOCK_LAST
        for k in range(n_columns):
            rec = STC_BLOCK_BASE + group_size * (first_group + k - 1) + STC_FORCE_Z_OFFSET
            if rec > stc_limit:
                return _unavailable(state, outputs, last_outputs, rec)

    # 3. the law
    fault = law.advance(params, state, inputs, outputs, last_outputs)
    if fault == _NONFINITE:
        which = int(outputs[_O_FAULT_INPUT])
        if 0 <= which < N_INPUTS and _INPUT_RECORDS[which] > n_records:
            state[_S_FAULT_DETAIL] = _INPUT_RECORDS[which]
            return np.int32(_UNAVAILABLE + STEP_COMPLETED)

    # 4. outputs: only records the controller owns, never a value a float32 record cannot hold
    #    (the law checks finiteness in float64, where 1e300 passes; stored as float32 it is inf)
    pitch = outputs[_O_PITCH]
    torque = outputs[_O_TORQUE]
    finite = abs(pitch) <= _F32_MAX and abs(torque) <= _F32_MAX
    use_flaps = params[_P_FLAP_MODE] != 0.0
    use_yaw = params[_P_YAW_MODE] != 0.0
    finite = finite and abs(outputs[_O_YAW_RATE]) <= _F32_MAX
    for j in range(_IPC_REC.size):
        finite = finite and abs(outputs[_O_BLADE_PITCH_1 + j]) <= _F32_MAX
        if use_flaps:
            finite = finite and abs(outputs[_O_FLAP_1 + j]) * _RAD_TO_DEG <= _F32_MAX  # written in degrees
    if use_cable:
        for k in range(n_cables):
            finite = finite and abs(outputs[_O_CABLE_1 + k]) <= _F32_MAX and \
                abs(outputs[_O_CABLE_RATE_1 + k]) <= _F32_MAX
    if use_ballast:
        for k in range(n_columns):
            finite = finite and abs(outputs[_O_BALLAST_1 + k]) <= _F32_MAX
    if not finite:
        return np.int32(_NONFINITE_COMMAND + STEP_COMPLETED)
    swap[_PITCH_RECORD - 1] = outputs[_O_BLADE_PITCH_1]
    for j in range(_IPC_REC.size):
        swap[_IPC_REC[j] - 1] = outputs[_O_BLADE_PITCH_1 + j]
    if use_flaps:
        for j in range(_FLAP_REC.size):
            swap[_FLAP_REC[j] - 1] = outputs[_O_FLAP_1 + j] * _RAD_TO_DEG
    swap[_TORQUE_RECORD - 1] = torque
    for j in range(_FIXED_REC.size):
        swap[_FIXED_REC[j] - 1] = _FIXED_VAL[j]
    if use_yaw:
        swap[YAW_RATE_RECORD - 1] = outputs[_O_YAW_RATE]
    if use_cable:
        for k in range(n_cables):
            rec = CABLE_BLOCK_FIRST + 2 * (first_channel + k - 1)
            swap[rec - 1] = outputs[_O_CABLE_1 + k]
            swap[rec] = outputs[_O_CABLE_RATE_1 + k]
    if use_ballast:
        for k in range(n_columns):
            rec = STC_BLOCK_BASE + group_size * (first_group + k - 1) + STC_FORCE_Z_OFFSET
            swap[rec - 1] = outputs[_O_BALLAST_1 + k]
    return np.int32(fault + STEP_COMPLETED)


#: the compiled record map (compiled, or loaded from Numba's cache, on import);
#: ``discon_step.address`` is what the C shim calls when the library has no
#: up-to-date ahead-of-time step
discon_step = cfunc(SIGNATURE, nopython=True, **OPTIONS)(record_map)
