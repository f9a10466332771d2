"""The rigid platform: its pitch (eq:ptfm) and surge equations, coupled to the tower's mode through
the structure's mass matrix.

Platform pitch (eq:ptfm, plus the simulator's quadratic damping)::

    J_t phi'' + D_t phi' + B_q phi'|phi'| + k_h phi = h_t F_a(omega_r, v_r, beta) + tau_p,
    (h_t F_a with the shaft level; :mod:`discon_py.plant.rotor_aerodynamics` when it is tilted)
    tau_p = M_b + sum_i M_i(phi, DeltaL_i) - M_rest

with the hydrostatic restoring ``k_h`` and the cable lines' moments ``M_i`` of eq:line
(:mod:`discon_py.plant.mooring`: straight elastic lines from the fairleads to the
anchors, tension ``max(0, EA (l_i - L_i)/L_i)`` capped at cable_tension_max, moment exact
in the pitch geometry; ``M_rest`` their moment at rest, 0 for two or more lines).  The
lines act in every controller's plant: at DeltaL = 0 their passive stiffness
``k_lines = -d(sum M_i)/dphi`` at rest and ``k_h`` add up to the k_t of eq:ptfm and of the
tuning, ``k_h = pitch_stiffness - k_lines`` when platform.pitch_stiffness_includes_lines
(the shipped files) and ``k_h = pitch_stiffness`` otherwise.

Surge x (platform.surge_mass > 0) feels the thrust's horizontal part, the tower's drag and the
waves, the mooring's restoring ``k_s x + k_s3 x^3`` (surge_stiffness, surge_cubic_stiffness; it
takes the lines' surge force), the surge-pitch coupling k_sp and linear and quadratic damping.
The structure's equations are ``M r'' = f`` over (surge, pitch, tower-top deflection) with M of
:mod:`discon_py.plant.structure_mass`; a degree of freedom that is not modelled stays at rest.  With
platform.wave_height > 0 the first-order wave excitation of :mod:`discon_py.plant.waves` drives
surge and pitch (in ``u``, at the time of each evaluation).  Surge, the tower's mode and waves default
to "not modelled": the single pitch degree of freedom of eq:ptfm in still water (the paper found waves
unimportant for USFLOWT).  Heave, second-order wave loads and frequency-dependent radiation are not
modelled.

Linearised at an operating point with the actuators held, the rotor and platform rows are those of
eq:ss_model (k_t = k_h + the lines' stiffness at the operating point's heel), with the aerodynamic
damping ``-(D_t + h_t^2 dF_a/dv) / J_t`` (the relative wind acts through the moment arm h_t, hence
h_t^2; the paper prints h_t there, see :mod:`discon_py.tuning.linear_model`); tests/test_plant.py
checks the nonlinear plant against that linearisation.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from .actuators import ballast_moment
from .frame import GRAVITY
from .layout import INVERSE_MASS, Q, X
from .line_loads import cable_pitch_moment
from .mooring import hydrostatic_pitch_stiffness
from .structure_mass import inverse_mass
from .tower_mode import tower_drag


@njit(cache=True, inline="always", error_model="numpy")
def structure_accelerations(q, x, thrust, wave_force=0.0, wave_moment=0.0, wind=0.0, tilt_moment=0.0):
    """(x'', phi'', d'') of surge, platform pitch and tower-top deflection: M r'' = f (module docstring).

    tau_p is the ballast's moment plus the cable lines' (whose passive stiffness acts whatever the
    controller); the lines' surge force is taken as part of ``surge_stiffness`` (the mooring's).
    ``wave_force`` and ``wave_moment`` are the first-order wave excitation of surge and pitch
    (:mod:`discon_py.plant.waves`), on the platform only; ``wind`` the free wind that drags on the
    tower (:func:`~discon_py.plant.tower_mode.tower_drag`); ``tilt_moment`` the rotor's tilt moment M_y
    (:mod:`discon_py.plant.rotor_aerodynamics`), on the platform through the tower.

    ``M`` enters as its inverse over the modelled degrees of freedom
    (:func:`~discon_py.plant.structure_mass.inverse_mass`; rows and columns of a degree of freedom that
    is not modelled are zero, so it stays at rest)."""
    g = GRAVITY
    x_s = x[X.platform_surge]
    v_s = x[X.platform_surge_rate]
    phi = x[X.platform_pitch]
    phi_dot = x[X.platform_pitch_rate]
    d = x[X.tower_deflection]
    p_m = q[Q.tower_participation]
    k_sp = q[Q.surge_pitch_stiffness]
    drag = tower_drag(q, x, wind)
    f_h = q[Q.thrust_horizontal] * thrust
    f_s = (f_h + drag + wave_force
           - q[Q.surge_stiffness] * x_s - q[Q.surge_cubic_stiffness] * x_s * x_s * x_s - k_sp * phi
           - q[Q.surge_damping] * v_s - q[Q.surge_quadratic_damping] * v_s * abs(v_s))
    f_p = (q[Q.thrust_pitch_arm] * thrust + q[Q.tower_drag_pitch_arm] * drag + wave_moment + tilt_moment
           + ballast_moment(q, x) + cable_pitch_moment(q, x) + q[Q.rna_weight_moment] + q[Q.pitch_moment_offset]
           - q[Q.pitch_damping] * phi_dot - q[Q.pitch_quadratic_damping] * phi_dot * abs(phi_dot)
           - q[Q.pitch_stiffness] * phi - k_sp * x_s + g * p_m * d)
    f_d = f_h - q[Q.tower_stiffness] * d - q[Q.tower_damping] * x[X.tower_deflection_rate] + g * p_m * phi
    return (q[Q.inverse_mass_surge_surge] * f_s + q[Q.inverse_mass_surge_pitch] * f_p
            + q[Q.inverse_mass_surge_tower] * f_d,
            q[Q.inverse_mass_pitch_surge] * f_s + q[Q.inverse_mass_pitch_pitch] * f_p
            + q[Q.inverse_mass_pitch_tower] * f_d,
            q[Q.inverse_mass_tower_surge] * f_s + q[Q.inverse_mass_tower_pitch] * f_p
            + q[Q.inverse_mass_tower_tower] * f_d)


def pack(q: np.ndarray, values) -> None:
    """The platform's entries of the parameter vector ``q``: pitch inertia, damping and hydrostatic
    restoring k_h (k_t without the lines), the thrust lever h_t, the constant moments, surge's
    restoring and damping, and the structure's inverse mass matrix."""
    v = values
    q[Q.pitch_inertia] = v["pitch_inertia"]
    q[Q.pitch_damping] = v["pitch_damping"]
    q[Q.pitch_quadratic_damping] = v["pitch_quadratic_damping"]
    q[Q.pitch_stiffness] = hydrostatic_pitch_stiffness(v)  # k_t without the lines
    q[Q.thrust_lever] = v["thrust_lever"]
    q[Q.rna_weight_moment] = v["rna_weight_moment"]
    q[Q.pitch_moment_offset] = v["pitch_moment_offset"]
    q[Q.surge_stiffness] = v["surge_stiffness"]
    q[Q.surge_cubic_stiffness] = v["surge_cubic_stiffness"]
    q[Q.surge_pitch_stiffness] = v["surge_pitch_stiffness"]
    q[Q.surge_damping] = v["surge_damping"]
    q[Q.surge_quadratic_damping] = v["surge_quadratic_damping"]
    q[INVERSE_MASS] = inverse_mass(v).ravel()
