"""Per-turbine state of the per-step law: one float64 vector with named slots.

Every block of the law owns named slots here (``S.<name>``), so a filter's
memory is found by its name, never by its position in the call order.  The
vector is the whole truth about a turbine between calls: copying it (and the
parameter record) is a checkpoint, and two turbines never share anything.

Filters use a biquad block of :data:`BIQUAD_SIZE` slots laid out as in
:mod:`discon_py.filters`.
"""
from __future__ import annotations

from enum import IntEnum

import numpy as np

from .declarations import ACTUATOR_CAPACITY
from .signals import IO_OUTPUTS, N_INPUTS, N_OUTPUTS

BIQUAD_SIZE = 9  # b0 b1 b2 a1 a2 | x1 x2 y1 y2

#: (name, slots, description) in layout order
BLOCKS: tuple[tuple[str, int, str], ...] = (
    ("initialised", 1, "1 once the first call has initialised the filters"),
    ("dt", 1, "time step fixed by the first call (s)"),
    ("steps", 1, "number of calls since initialisation"),
    ("fault_latched", 1, "latched fault code (overspeed, rotor stalled)"),
    ("fault_detail", 1, "extra information for the last fault (e.g. a record number)"),
    ("speed_lpf", BIQUAD_SIZE, "generator speed low-pass"),
    ("speed_notch", BIQUAD_SIZE, "generator speed notch"),
    ("rate_integrator", 1, "integral of the acceleration signal when phi_dot is derived"),
    ("rate_acc_prev", 1, "previous acceleration sample (trapezoidal integration)"),
    ("rate_hpf", BIQUAD_SIZE, "platform pitch rate high-pass"),
    ("rate_lpf", BIQUAD_SIZE, "platform pitch rate low-pass"),
    ("schedule_lpf", BIQUAD_SIZE, "low-pass of the pitch command that indexes the schedule"),
    ("schedule_index", 1, "last bracket found in the gain schedule (search hint)"),
    ("pi_integral", 1, "pitch PI integral term (rad)"),
    ("pitch_command", 1, "last pitch command sent (rad)"),
    ("pitch_unlimited", 1, "last pitch command before the rate limit (rad)"),
    ("torque_command", 1, "last torque command sent (N m)"),
    ("region3", 1, "1 while the torque law is in region 3"),
    ("heel_average", BIQUAD_SIZE, "ballast: moving average of the heel angle"),
    ("ballast_integral", 1, "ballast integrator (N m)"),
    ("ballast_moment", 1, "last ballast moment command (N m)"),
    ("cable_integral", 1, "cable PID integral term (N m)"),
    ("cable_derivative", BIQUAD_SIZE, "cable PID filtered derivative of platform pitch"),
    ("cable_delta_length", ACTUATOR_CAPACITY, "last cable length changes sent (m)"),
    ("ballast_force_gain", ACTUATOR_CAPACITY, "column vertical force per N m of ballast moment (1/m)"),
    ("cable_moment_gain", ACTUATOR_CAPACITY, "platform moment per metre of DeltaL of each cable (N m/m)"),
    ("cable_allocation", ACTUATOR_CAPACITY, "DeltaL of each cable per N m of cable moment (m/(N m))"),
    ("inputs", N_INPUTS, "inputs of the last call (the io vector's home; a logged library call writes its log row)"),
    ("outputs", N_OUTPUTS, "outputs of the last call (after the inputs: one io vector)"),
    ("torque_pi_above", 1, "region 2.5 torque PI integral term (N m)"),
    ("torque_pi_below", 1, "region 1.5 torque PI integral term (N m)"),
    ("torque_pi_above_output", 1, "region 2.5 torque PI output of the last call (N m)"),
    ("torque_pi_below_output", 1, "region 1.5 torque PI output of the last call (N m)"),
    ("torque_region", 1, "torque region of the last call: 1.5, 2, 2.5, 3, or 0 while holding"),
    ("smoother_lpf", BIQUAD_SIZE, "setpoint smoother: low-pass of the reference shift"),
    ("smoother_shift", 1, "setpoint smoother: filtered reference shift of the last call (rad/s)"),
    ("smoother_last_power", 1, "setpoint smoother: generator power of the last call (W)"),
    ("rotor_running", 1, "1 once the filtered generator speed has exceeded twice the stall threshold"),
    ("stalled", 1, "1 while the rotor is stalled (filtered speed below the stall threshold, until it recovers)"),
)


def _layout() -> tuple[dict[str, int], int]:
    off, k = {}, 0
    for name, n, _ in BLOCKS:
        off[name] = k
        k += n
    return off, k


_OFF, STATE_SIZE = _layout()
S = IntEnum("S", _OFF)
assert S.outputs == S.inputs + IO_OUTPUTS, "the state's inputs and outputs must form one io vector"


def new_state() -> np.ndarray:
    """A fresh, uninitialised state vector: the law initialises it on its first call."""
    return np.zeros(STATE_SIZE, dtype=np.float64)
