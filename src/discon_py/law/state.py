"""Per-turbine state of the per-step law: one float64 vector with named slots.

Every block of the law owns named slots here (``S.<name>``), so a filter's
memory is found by its name, never by its position in the call order.  The
vector is the whole truth about a turbine between calls: copying it (and the
parameter record) is a checkpoint, and two turbines never share anything.

Filters use a biquad block of :data:`BIQUAD_SIZE` slots laid out as in
:mod:`discon_py.law.blocks.filters`.
"""
from __future__ import annotations

import math
from enum import IntEnum

import numpy as np

from ..params.declarations import ACTUATOR_CAPACITY, NOTCH_CAPACITY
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
    ("min_pitch", 1, "minimum blade pitch of the last call: pitch_min, raised by peak shaving (rad)"),
    ("rate_notches", NOTCH_CAPACITY * BIQUAD_SIZE, "platform-rate notch filters, one biquad each"),
    ("speed_notches", (NOTCH_CAPACITY - 1) * BIQUAD_SIZE, "further generator speed notches, one biquad each"),
    ("rotor_speed_lpf", BIQUAD_SIZE, "wind speed estimator: rotor speed low-pass (as the generator speed's)"),
    ("estimator_torque_lpf", BIQUAD_SIZE, "wind speed estimator: low-pass of the last torque command"),
    ("hub_wind_lpf", BIQUAD_SIZE, "wind speed estimator: hub-height wind low-pass"),
    ("wind_estimate_lpf", BIQUAD_SIZE, "low-pass of the wind speed estimate (peak shaving, floating gain)"),
    ("wind_estimate", 1, "wind speed estimate of the last call (m/s)"),
    ("wind_estimate_filtered", 1, "low-passed wind speed estimate of this call (m/s)"),
    ("estimator_operating", 1, "1 while the estimator's inputs lie within its operating range"),
    ("ii_integral", 1, "immersion and invariance estimator: integral state (m/s)"),
    ("ekf_x_rotor_speed", 1, "Kalman filter state estimate x_0: rotor speed (rad/s)"),
    ("ekf_x_turbulent_wind", 1, "Kalman filter state estimate x_1: turbulent wind v_t (m/s)"),
    ("ekf_x_mean_wind", 1, "Kalman filter state estimate x_2: mean wind v_m (m/s)"),
    ("ekf_rotor_speed", 1, "Kalman filter: estimated rotor speed of the last update (rad/s)"),
    ("ekf_turbulent_wind", 1, "Kalman filter: turbulent wind v_t of the last update (m/s)"),
    ("ekf_mean_wind", 1, "Kalman filter: mean wind v_m of the last update (m/s)"),
    ("ekf_wind", 1, "Kalman filter: rotor-effective wind v_m + v_t of the last update (m/s)"),
    *((f"ekf_covariance_{i}{j}", 1, f"Kalman filter: state covariance P[{i}, {j}] (indices of ekf_x_*)")
      for i in range(3) for j in range(3)),
    ("ekf_gain_rotor_speed", 1, "Kalman filter: gain K_0 (on x_0) of the last update"),
    ("ekf_gain_turbulent_wind", 1, "Kalman filter: gain K_1 (on x_1) of the last update"),
    ("ekf_gain_mean_wind", 1, "Kalman filter: gain K_2 (on x_2) of the last update"),
    ("tsr_reference_lpf", BIQUAD_SIZE, "TSR tracking: low-pass of the generator speed reference"),
    ("tsr_pi", 1, "TSR tracking: torque PI integral term (N m)"),
    ("tsr_reference", 1, "TSR tracking: generator speed reference of the last call (rad/s)"),
    ("pitch_actuator_lpf", BIQUAD_SIZE, "pitch actuator model filter"),
    ("pitch_pre_actuator", 1, "last pitch command before the actuator model (rad)"),
    ("pitch_collective", 1, "IPC: last collective pitch command after its rate limit, before the blades' (rad)"),
    ("blade_pitch_limited", 3, "IPC: last command of each blade after the first rate limit (rad)"),
    ("blade_pitch_sent", 3, "IPC: last command sent to each blade, after the floor and the second rate limit (rad)"),
    ("ipc_moment_filter", 3 * BIQUAD_SIZE, "IPC: moving band-pass on each blade root moment, one biquad each"),
    ("ipc_integral_1p_d", 1, "IPC: integral term on the 1P tilt (d) axis (rad)"),
    ("ipc_integral_1p_q", 1, "IPC: integral term on the 1P yaw (q) axis (rad)"),
    ("ipc_integral_2p_d", 1, "IPC: integral term on the 2P d axis (rad)"),
    ("ipc_integral_2p_q", 1, "IPC: integral term on the 2P q axis (rad)"),
    ("ipc_actuator_lpf", 3 * BIQUAD_SIZE, "IPC: first-order low-pass on each blade's IPC contribution"),
    ("ipc_pitch", 3, "IPC: pitch contribution of each blade of the last call (rad)"),
    ("flap_moment_lpf", 3 * BIQUAD_SIZE, "flap control: second-order low-pass on each blade root moment"),
    ("flap_moment_hpf", 3 * BIQUAD_SIZE, "flap control: first-order high-pass on each blade root moment"),
    ("flap_moment_notch", 3 * BIQUAD_SIZE, "flap control: notch on each blade root moment after the high-pass"),
    ("flap_integral", 3, "flap control: integral of the (negated) filtered moment, per blade (rad)"),
    ("flap_return_integral", 3, "flap control: integral driving each flap back to zero (rad)"),
    ("flap_angle", 3, "flap control: flap command of the last call, per blade (rad)"),
    ("tower_damping_hpf", BIQUAD_SIZE, "tower damping: high-pass on the tower-top fore-aft acceleration"),
    ("tower_damping_integral", 1, "tower damping: integral of the high-passed acceleration, its pitch (rad)"),
    ("shutdown_pitch_lpf", BIQUAD_SIZE, "shutdown procedure: low-pass of the mean blade pitch"),
    ("shutdown_speed_lpf", BIQUAD_SIZE, "shutdown procedure: low-pass of the measured generator speed"),
    ("shutdown_vane_cos_lpf", BIQUAD_SIZE, "shutdown procedure: low-pass of the cosine of the yaw error"),
    ("shutdown_vane_sin_lpf", BIQUAD_SIZE, "shutdown procedure: low-pass of the sine of the yaw error"),
    ("shutdown_trigger", 1, "shutdown procedure: 0, or the trigger that fired (1 pitch, 2 yaw error, 3 speed, 4 time)"),
    ("shutdown_stage", 1, "shutdown procedure: 0 before the trigger, then the stage (past the last: its count + 1)"),
    ("shutdown_stage_start", 1, "shutdown procedure: time the current stage began, method timed (s)"),
    ("shutdown_pitch_rate", 1, "shutdown procedure: pitch rate of this call's stage (rad/s)"),
    ("shutdown_torque_rate", 1, "shutdown procedure: torque rate of this call's stage (N m/s)"),
    ("shutdown_pitch", 3, "shutdown procedure: each blade's command as the procedure holds or moves it (rad)"),
    ("shutdown_torque", 1, "shutdown procedure: the torque as the procedure holds or lowers it (N m)"),
    ("resonance_last_reference", 1, "resonance avoidance: the held low-speed shaft reference of the last call (rad/s)"),
    ("resonance_rate_limited", 1, "resonance avoidance: the rate-limited low-speed shaft reference of the last call"),
    ("yaw_cos_lpf", BIQUAD_SIZE, "yaw control: low-pass of the cosine of the wind direction"),
    ("yaw_sin_lpf", BIQUAD_SIZE, "yaw control: low-pass of the sine of the wind direction"),
    ("yaw_state", 1, "yaw control: -1 yawing left, 1 yawing right, 0 stopped"),
    ("power_reference_wind_lpf", BIQUAD_SIZE, "power reference: low-pass of the wind estimate its speed table reads"),
    ("startup_rotor_lpf", BIQUAD_SIZE, "start-up: low-pass of the measured rotor speed"),
    ("startup_stage", 1, "start-up: -1 waiting, 1 freewheeling, 2.. the load stages (from 2), 0 done"),
    ("startup_stage_start", 1, "start-up: time the current stage began (s)"),
    ("estimator_vane_cos_lpf", BIQUAD_SIZE, "wind speed estimator: low-pass of the cosine of the nacelle vane"),
    ("estimator_vane_sin_lpf", BIQUAD_SIZE, "wind speed estimator: low-pass of the sine of the nacelle vane"),
    ("previous_time", 1, "time (record 2) of the last call stepped: a later call's may not be earlier (s)"),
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


def layout_hash() -> str:
    """Version of the parameter-record and state layouts (stored in checkpoints and packs)."""
    import hashlib
    from ..params.record import LAYOUT_HASH
    state = ";".join(f"{name}:{n}" for name, n, _ in BLOCKS)
    return LAYOUT_HASH + hashlib.sha1(state.encode()).hexdigest()[:16]


def new_state() -> np.ndarray:
    """A fresh, uninitialised state vector: the law initialises it on its first call."""
    return np.zeros(STATE_SIZE, dtype=np.float64)


#: the largest finite float32: every state slot of a restored checkpoint must lie within it
FLOAT32_MAX = float(np.finfo(np.float32).max)


def slot_name(k: int) -> str:
    """The name of state slot ``k``: ``block`` or ``block[i]``."""
    for name, n, _ in BLOCKS:
        first = _OFF[name]
        if first <= k < first + n:
            return name if n == 1 else f"{name}[{k - first}]"
    return f"slot {k}"


def state_bounds(record: np.ndarray) -> list[tuple[int, float, float, str]]:
    """(slot, lowest, highest, why) of the state slots the law keeps within bounds,
    given the turbine's packed parameter record: flags and counters always, the
    last commands (which the rate limits start from and a held call repeats)
    once the law has initialised them (``initialised`` = 1)."""
    from ..params.declarations import SCHEDULE_CAPACITY
    from ..params.record import P
    from .signals import O
    pitch = (float(record[P.pitch_min]), float(record[P.pitch_max]), "actuators.pitch_min .. pitch_max")
    torque = (float(record[P.torque_min]), float(record[P.torque_max]),
              "actuators.torque_min .. torque_max_ratio x rated torque")
    out = [(int(S.initialised), 0.0, 1.0, "0 or 1"), (int(S.dt), 0.0, math.inf, "a time step >= 0"),
           (int(S.steps), 0.0, math.inf, "a count >= 0"), (int(S.region3), 0.0, 1.0, "0 or 1"),
           (int(S.schedule_index), 0.0, float(SCHEDULE_CAPACITY), "an index into the gain schedule"),
           (int(S.torque_region), 0.0, 3.0, "a torque region 0 .. 3")]
    out += [(int(S.pitch_command), *pitch), (int(S.torque_command), *torque),
                (int(S.outputs) + int(O.pitch_command), *pitch),
                (int(S.outputs) + int(O.torque_command), *torque)]
    return out


def check_state(state: np.ndarray, record: np.ndarray) -> str | None:
    """Why ``state`` (say from a checkpoint) cannot be the state of a turbine
    with the parameter record ``record``, naming the slot; None if it can.
    Every slot must be finite and within float32 range (the commands are
    stored as float32), and the slots of :func:`state_bounds` within theirs."""
    if state.shape != (STATE_SIZE,):
        return f"{state.size} state slots, expected {STATE_SIZE}"
    bad = np.flatnonzero(~(np.abs(state) <= FLOAT32_MAX))  # NaN fails the comparison
    if bad.size:
        k = int(bad[0])
        return f"state slot {slot_name(k)} = {float(state[k])!r}: expected a finite number within float32 range"
    initialised = state[S.initialised] == 1.0
    bounds = state_bounds(record)
    for k, lo, hi, why in bounds[:6] + (bounds[6:] if initialised else []):
        if not lo <= state[k] <= hi:
            return f"state slot {slot_name(k)} = {float(state[k])!r}: expected {why} ([{lo!r}, {hi!r}])"
    return None
