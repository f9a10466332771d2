"""The tower: its first fore-aft mode's stiffness, damping and coupling, the wind's drag on it and
the tower-base fore-aft bending moment.

The tower's first fore-aft mode
-------------------------------
With platform.tower_modal_mass m_m > 0 the tower-top deflection d of the first fore-aft mode is a
degree of freedom of the structure (:mod:`discon_py.plant.structure_mass`: its mass matrix couples
it to surge and pitch through p_m and S_m): modal stiffness ``k_m = m_m omega_t^2``
(platform.tower_frequency omega_t), damping ``2 zeta_t sqrt(k_m m_m)`` (tower_damping_ratio),
driven by the thrust's horizontal part and the gravity of the tilted tower, ``g p_m phi``
(:func:`discon_py.plant.rigid_platform.structure_accelerations`).  0 (the default): a rigid tower.

Tower-base fore-aft bending moment (rigid tower)
------------------------------------------------
Tower from its base at ``z_b`` (tower_base_height) to the hub at ``z_h``
(hub_height), length ``L = z_h - z_b``, uniform mass ``m_t / L`` per metre,
RNA mass ``m_RNA`` lumped at the hub; the platform rotates about the pitch
centre ``z_rc = z_h - h_t``.  Moments about the tower base, positive downwind,
small angles::

    M_tb = F_a (L cos tau - o sin tau)              (thrust along the shaft, rotor_aerodynamics)
         + M_y                                      (the rotor's tilt moment, rotor_aerodynamics)
         + F_t (z_c - z_b)                          (the tower's drag, tower_drag, at its centre z_c)
         + g phi (m_RNA L + S_b)                    (gravity of the tilted RNA and tower)
         - phi'' [m_RNA (z_h - z_rc) L + I_b + (z_b - z_rc) S_b]   (d'Alembert inertia of the
                                                     RNA and tower accelerating about z_rc)

with S_b and I_b the tower's first and second moments of mass about its base (the
integral of mu (z - z_rc)(z - z_b) phi'' dz is the last term): platform.tower_centre_height
and tower_second_moment, else those of a uniform tower of mass m_t from z_b to the hub
(S_b = m_t L / 2, I_b = m_t L^2 / 3).  RNA rotary inertia and the distribution of the tower's drag over
its mode shape are neglected (the drag F_t also pushes the platform: surge and, through
z_c - z_rc, pitch); the cable lines pull on the
platform, not on the tower.  :func:`tower_base_moment` adds the inertia of surge and the tower mode
where they are modelled.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from .frame import GRAVITY
from .layout import Q, X
from .structure_mass import tower_participation, tower_participation_moment


@njit(cache=True, inline="always", error_model="numpy")
def tower_drag(q, x, v):
    """The wind's drag on the tower [N]: 0.5 rho A_t w |w| with the drag area A_t
    (platform.tower_drag_area) and w = v - (x_dot + (z_c - z_rc) phi_dot) the wind relative to the
    tower's centre of pressure z_c (platform.tower_drag_height); 0 when A_t is 0."""
    w = v - (x[X.platform_surge_rate] + q[Q.tower_drag_pitch_arm] * x[X.platform_pitch_rate])
    return q[Q.tower_drag] * w * abs(w)


@njit(cache=True, error_model="numpy")
def tower_base_moment(q, x, thrust, dx, wind=0.0, tilt_moment=0.0):
    """M_tb by force summation over the tower and RNA (module docstring), N m, positive downwind, with
    the rotor's tilt moment ``tilt_moment``.

    ``dx`` is dx/dt at ``x`` (:func:`discon_py.plant.dynamics.rates`), whose rate entries hold the
    structure's accelerations: they are read, not computed again."""
    return (thrust * q[Q.tower_thrust_arm] + q[Q.tower_drag_base_arm] * tower_drag(q, x, wind)
            + q[Q.tower_gravity_moment] * x[X.platform_pitch]
            + GRAVITY * q[Q.tower_participation] * x[X.tower_deflection] + q[Q.rna_weight_moment] + tilt_moment
            - q[Q.tower_inertia_moment] * dx[X.platform_pitch_rate]
            - q[Q.tower_surge_inertia] * dx[X.platform_surge_rate]
            - q[Q.tower_modal_arm] * dx[X.tower_deflection_rate])


def pack(q: np.ndarray, values) -> None:
    """The tower's entries of the parameter vector ``q``: the gravity and inertia moments of the tilted
    RNA and tower about the tower base, the drag and its arms, and the first fore-aft mode's."""
    v = values
    z_h = v["hub_height"]
    z_b = v["tower_base_height"]
    z_rc = z_h - v["thrust_lever"]
    L = z_h - z_b
    m_rna = v["rna_mass"]
    m_t = v["tower_mass"]
    # the tower's first and second moments of mass about its base: the file's, else a uniform tower to the hub
    z_t = v["tower_centre_height"]
    first = m_t * (0.5 * L if z_t is None else z_t - z_b)
    second = m_t * L * L / 3.0 if v["tower_second_moment"] is None else v["tower_second_moment"]
    q[Q.tower_gravity_moment] = GRAVITY * (m_rna * L + first)
    q[Q.tower_inertia_moment] = m_rna * (z_h - z_rc) * L + second + (z_b - z_rc) * first
    q[Q.tower_surge_inertia] = q[Q.tower_gravity_moment] / GRAVITY
    q[Q.tower_drag] = 0.5 * v["air_density"] * v["tower_drag_area"]
    q[Q.tower_drag_pitch_arm] = v["tower_drag_height"] - z_rc
    q[Q.tower_drag_base_arm] = v["tower_drag_height"] - z_b
    m_modal = v["tower_modal_mass"]
    if m_modal > 0.0:
        p_m = tower_participation(v)
        k_modal = m_modal * v["tower_frequency"] ** 2
        q[Q.tower_participation] = p_m
        q[Q.tower_stiffness] = k_modal
        q[Q.tower_damping] = 2.0 * v["tower_damping_ratio"] * math.sqrt(k_modal * m_modal)
        # the modal inertia's moment about the tower base: S_m about z_rc, moved to z_b
        q[Q.tower_modal_arm] = tower_participation_moment(v) - (z_b - z_rc) * p_m
