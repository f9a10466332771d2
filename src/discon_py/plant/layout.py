"""The plant's layout: its states (:data:`X`), held inputs (:data:`U`), outputs (:data:`Y`) and the
offsets of its packed parameter vector (:data:`Q`), all SI with radians.

States: ``rotor_speed`` omega_r, ``platform_pitch`` phi, ``platform_pitch_rate`` phi_dot,
``blade_pitch`` beta and ``blade_pitch_rate`` beta_dot, ``generator_torque`` tau_g (high-speed
shaft), ``ballast_mass`` m_b (water moved, kg), ``cable_length_1 .. cable_length_8`` DeltaL_i (each
cable's change of unstretched length, m; those beyond ``cable_count`` stay 0), ``platform_surge``
and its rate, ``tower_deflection`` (tower-top deflection of the first fore-aft mode) and its rate.

The parameter vector ``q`` is filled by :func:`discon_py.plant.model.pack`, each concept's entries by
its own module; the Numba kernels read it by these offsets.
"""
from __future__ import annotations

from enum import IntEnum

#: capacity of per-actuator arrays (ballast columns, cables): the plant's cable states and the
#: record's per-actuator arrays (re-exported by :mod:`discon_py.params.declarations`)
ACTUATOR_CAPACITY = 8

#: one DeltaL_i per cable, as many as the actuator capacity (``X.cable_length_1 + i`` is cable i + 1)
_CABLE_LENGTHS = tuple(f"cable_length_{i + 1}" for i in range(ACTUATOR_CAPACITY))
X = IntEnum("X", {name: k for k, name in enumerate((
    "rotor_speed", "platform_pitch", "platform_pitch_rate", "blade_pitch", "blade_pitch_rate",
    "generator_torque", "ballast_mass") + _CABLE_LENGTHS
    + ("platform_surge", "platform_surge_rate", "tower_deflection", "tower_deflection_rate"))})
N_STATES = len(X)

#: inputs held over a plant step: the controller's commands (``U.cable_length_command_1 + i`` is the
#: law's DeltaL of cable i + 1), the wave excitation (surge force [N], pitch moment about the pitch
#: centre [N m]; :mod:`discon_py.plant.waves`) and the rotor's tilt moment M_y [N m]
#: (:mod:`discon_py.plant.rotor_aerodynamics`), the loads at the time of the rates being evaluated
U = IntEnum("U", {name: k for k, name in enumerate((
    "pitch_command", "torque_command", "ballast_moment_command")
    + tuple(f"cable_length_command_{i + 1}" for i in range(ACTUATOR_CAPACITY))
    + ("wave_surge_force", "wave_pitch_moment", "rotor_tilt_moment"))})
N_COMMANDS = len(U)

#: algebraic outputs of :func:`discon_py.plant.dynamics.outputs`
Y = IntEnum("Y", {name: k for k, name in enumerate((
    "aero_torque", "thrust", "relative_wind", "tip_speed_ratio", "generator_speed", "electrical_power",
    "platform_pitch_acceleration", "tower_top_acceleration", "tower_base_moment",
    "ballast_moment", "cable_moment", "cable_tension_min", "cable_tension_max"))})
N_OUTPUTS = len(Y)

#: the structure's degrees of freedom in the order of its mass matrix (surge, platform pitch, tower-top
#: deflection: :mod:`discon_py.plant.structure_mass`)
STRUCTURE_DOFS = ("surge", "pitch", "tower")
#: the entries of the structure's inverse mass matrix, row-major: ``inverse_mass_<row>_<column>``
_INVERSE_MASS = tuple(f"inverse_mass_{row}_{column}" for row in STRUCTURE_DOFS for column in STRUCTURE_DOFS)

#: the parameter vector's entries, in order
_Q_NAMES = (
    "rotor_radius", "air_density", "gearbox_ratio", "drivetrain_inertia", "generator_efficiency",
    "pitch_inertia", "pitch_damping", "pitch_quadratic_damping", "pitch_stiffness", "thrust_lever",
    "pitch_min", "pitch_max", "pitch_rate_max", "pitch_actuator_frequency", "pitch_actuator_damping",
    "torque_inverse_lag", "inverse_drivetrain_inertia",
    "tower_thrust_arm", "tower_gravity_moment", "tower_inertia_moment", "thrust_horizontal", "thrust_pitch_arm",
    "tsr_inverse_step", "pitch_inverse_step",
    "ballast_moment_per_mass", "ballast_mass_per_moment", "ballast_water_max", "ballast_pump_rate_max",
    "ballast_inverse_lag", "cable_inverse_lag",
    "cable_fairlead_radius", "cable_fairlead_height", "cable_anchor_radius",
    "cable_anchor_height", "cable_axial_stiffness", "cable_unstretched_length", "cable_tension_max",
    "cable_length_min", "cable_length_max", "cable_length_rate_max", "cable_rest_moment",
    *(f"cable_cos_azimuth_{i + 1}" for i in range(ACTUATOR_CAPACITY)),
    *(f"cable_sin_azimuth_{i + 1}" for i in range(ACTUATOR_CAPACITY)),
    "surge_stiffness", "surge_cubic_stiffness", "surge_pitch_stiffness", "surge_damping", "surge_quadratic_damping",
    "rna_weight_moment", "pitch_moment_offset", "tower_stiffness", "tower_damping", "tower_participation",
    "tower_surge_inertia",
    "tower_modal_arm", "tower_drag", "tower_drag_pitch_arm", "tower_drag_base_arm",
    *_INVERSE_MASS, "cable_count", "cable_gain")
#: entries of a block parameter: one g_i per cable (``Q.cable_gain + i`` is cable i + 1's)
_Q_BLOCKS = {"cable_gain": ACTUATOR_CAPACITY}


def _offsets(names, blocks):
    out, k = {}, 0
    for name in names:
        out[name] = k
        k += blocks.get(name, 1)
    return out, k


_Q_OFFSETS, Q_SIZE = _offsets(_Q_NAMES, _Q_BLOCKS)
Q = IntEnum("Q", _Q_OFFSETS)
#: the inverse mass matrix's entries in ``q``: ``q[INVERSE_MASS].reshape(3, 3)`` is the matrix
INVERSE_MASS = slice(Q.inverse_mass_surge_surge, Q.inverse_mass_tower_tower + 1)
