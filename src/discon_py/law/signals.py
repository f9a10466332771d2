"""Named input and output signals of the per-step law.

The law reads one float64 vector of inputs and writes one float64 vector of
outputs; :data:`I` and :data:`O` name their slots.  Each input names the
avrSWAP record it comes from in a DISCON host (the record map in
:mod:`discon_py.discon.record_map` uses these), so a fault can be reported by signal name
in Python and by record number in the library.
"""
from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

from ..params.declarations import ACTUATOR_CAPACITY
from ..quantities import Quantity


@dataclass(frozen=True)
class Signal(Quantity):
    record: int = 0  # avrSWAP record (1-based), 0 if none


INPUTS: tuple[Signal, ...] = (
    Signal("time", "s", "simulation time", 2),
    Signal("dt", "s", "controller time step", 3),
    Signal("generator_speed", "rad/s", "measured generator speed (high-speed shaft)", 20),
    Signal("rotor_speed", "rad/s", "measured rotor speed", 21),
    Signal("blade_pitch", "rad", "measured blade pitch (blade 1)", 4),
    Signal("generator_torque", "N m", "measured generator torque (previous step)", 23),
    Signal("hub_wind_speed", "m/s", "hub-height horizontal wind speed", 27),
    Signal("platform_pitch", "rad", "platform pitch angle phi, positive tilting downwind", 1005),
    Signal("platform_pitch_rate", "rad/s", "platform pitch rate phi_dot", 1011),
    Signal("nacelle_pitch_acceleration", "rad/s^2", "nacelle nodding angular acceleration", 83),
    Signal("tower_top_acceleration", "m/s^2", "tower-top fore-aft acceleration", 53),
    Signal("generator_power", "W", "measured electrical generator power (read by the setpoint smoother)", 15),
    Signal("blade_root_moment_1", "N m", "blade 1 root out-of-plane bending moment (read by IPC and flap control)", 30),
    Signal("blade_root_moment_2", "N m", "blade 2 root out-of-plane bending moment", 31),
    Signal("blade_root_moment_3", "N m", "blade 3 root out-of-plane bending moment", 32),
    Signal("azimuth", "rad", "rotor azimuth of blade 1 (read by IPC)", 60),
    Signal("nacelle_vane", "rad", "wind direction relative to the nacelle, the yaw error (read by the shutdown "
                                  "procedure's yaw-error trigger and the yaw control)", 24),
    Signal("nacelle_heading", "rad", "nacelle yaw heading (read by the yaw control)", 37),
)

_N = ACTUATOR_CAPACITY


def _outputs() -> tuple[Signal, ...]:
    out = [
        Signal("pitch_command", "rad", "collective blade pitch command: with IPC the mean of the three blade "
                                       "commands (record 45 carries blade 1's, as ROSCO)", 45),
        Signal("torque_command", "N m", "generator torque command", 47),
        Signal("pitch_pi", "rad", "pitch PI contribution (before compensation and limits)"),
        Signal("pitch_compensation", "rad", "blade pitch compensation beta_c"),
        Signal("torque_compensation", "N m", "generator torque compensation tau_g,c"),
        Signal("generator_speed_filtered", "rad/s", "filtered generator speed"),
        Signal("platform_pitch_rate_filtered", "rad/s", "filtered platform pitch rate"),
        Signal("region", "-", "torque region: 2 below rated, 3 above (with the PI transitions also 1.5 "
                              "and 2.5, and 0 while the torque is held)"),
        Signal("kp", "s", "scheduled proportional gain in use"),
        Signal("ki", "-", "scheduled integral gain in use"),
        Signal("ballast_moment", "N m", "ballast restoring moment command"),
        Signal("heel_average", "rad", "moving-average heel angle"),
        Signal("cable_moment", "N m", "platform moment produced by the cable commands"),
        Signal("yaw_rate_command", "rad/s", "nacelle yaw rate command, sent in record 48 with the yaw control on "
                                            "(0 there otherwise)"),
    ]
    out += [Signal(f"blade_pitch_command_{k + 1}", "rad", f"pitch command of blade {k + 1} (the collective one "
                   "plus the IPC contribution)", 42 + k) for k in range(3)]
    out += [Signal(f"flap_command_{k + 1}", "rad", f"trailing-edge flap command of blade {k + 1} (its record "
                   "carries degrees, as ROSCO)", 120 + k) for k in range(3)]
    out += [Signal(f"ballast_force_{i + 1}", "N", f"vertical force command of ballast column {i + 1}")
            for i in range(_N)]
    out += [Signal(f"cable_delta_length_{i + 1}", "m", f"length change DeltaL of cable {i + 1}")
            for i in range(_N)]
    out += [Signal(f"cable_delta_length_rate_{i + 1}", "m/s", f"length change rate of cable {i + 1}")
            for i in range(_N)]
    out += [
        Signal("fault", "-", "fault code (see discon_py.law.faults); 0 is healthy"),
        Signal("fault_input", "-", "index of the input signal that caused the fault, -1 if none"),
    ]
    return tuple(out)


OUTPUTS: tuple[Signal, ...] = _outputs()

I = IntEnum("I", {s.name: k for k, s in enumerate(INPUTS)})
O = IntEnum("O", {s.name: k for k, s in enumerate(OUTPUTS)})
N_INPUTS = len(INPUTS)
N_OUTPUTS = len(OUTPUTS)

#: a call's io vector (the DISCON record map's, and a row of the library's
#: log): the inputs, then the outputs from slot IO_OUTPUTS
IO_SIZE = N_INPUTS + N_OUTPUTS
IO_OUTPUTS = N_INPUTS
