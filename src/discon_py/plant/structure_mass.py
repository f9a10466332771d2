"""The mass matrix of the built-in plant's structure, from the declared platform parameters.

Generalised coordinates (surge x of the pitch centre, platform pitch phi, tower-top
deflection d of the tower's first fore-aft mode).  The kinetic energy

    T = 1/2 m_s x'^2 + m_sp x' phi' + 1/2 J_t phi'^2 + (p_m x' + S_m phi') d' + 1/2 m_m d'^2

(m_s = surge_mass, m_sp = surge_pitch_mass, J_t = pitch_inertia, m_m = tower_modal_mass,
p_m = tower_participation_mass and S_m = tower_participation_moment, its first moment about the
pitch centre, or p_m h_t with h_t = thrust_lever when that is 0: all of it at the hub) gives the
symmetric matrix below, used by the plant's structure (:mod:`discon_py.plant.rigid_platform`) and by the
parameter-file checks of a file's couplings when it is read (:func:`discon_py.params.parameter_file.load`).
"""
from __future__ import annotations

import numpy as np


def tower_participation(values: dict) -> float:
    """p_m: ``platform.tower_participation_mass``, or the modal mass where that is 0 (kg)."""
    return values["tower_participation_mass"] or values["tower_modal_mass"]


def tower_participation_moment(values: dict) -> float:
    """S_m: ``platform.tower_participation_moment``, or p_m h_t where that is 0 (kg m)."""
    return values["tower_participation_moment"] or tower_participation(values) * values["thrust_lever"]


def structure_mass_matrix(values: dict) -> np.ndarray:
    """The structure's 3 x 3 mass matrix over (surge, pitch, tower-top deflection) (module docstring);
    the rows and columns of a degree of freedom that is not modelled are zero."""
    v = values
    m = np.zeros((3, 3))
    m[1, 1] = v["pitch_inertia"]
    if v["surge_mass"] > 0.0:
        m[0, 0] = v["surge_mass"]
        m[0, 1] = m[1, 0] = v["surge_pitch_mass"]
    m_modal = v["tower_modal_mass"]
    if m_modal > 0.0:
        p_m = tower_participation(v)
        m[2, 2] = m_modal
        m[1, 2] = m[2, 1] = tower_participation_moment(v)
        if m[0, 0] > 0.0:
            m[0, 2] = m[2, 0] = p_m
    return m


def _modelled(values: dict) -> tuple[np.ndarray, list[int]]:
    """(the mass matrix, the indices of the degrees of freedom it models)."""
    m = structure_mass_matrix(values)
    return m, [k for k in range(3) if m[k, k] > 0.0]


def modelled_degrees_of_freedom(values: dict) -> tuple[bool, bool, bool]:
    """Whether (surge, pitch, the tower mode) are modelled: their rows of the mass matrix are not zero."""
    m = structure_mass_matrix(values)
    return tuple(bool(m[k, k] > 0.0) for k in range(3))


def is_positive_definite(values: dict) -> bool:
    """True when the mass matrix over its modelled degrees of freedom is positive definite."""
    m, active = _modelled(values)
    return bool(np.all(np.linalg.eigvalsh(m[np.ix_(active, active)]) > 0.0))


def inverse_mass(values: dict) -> np.ndarray:
    """The inverse of :func:`structure_mass_matrix` over its modelled degrees of freedom (zeros elsewhere).

    Raises ValueError when that mass matrix is not positive definite (a coupling mass too large
    for the diagonal ones)."""
    if not is_positive_definite(values):
        raise ValueError("platform: the mass matrix over surge, pitch and the tower mode is not positive definite "
                         "(surge_pitch_mass, tower_participation_mass or tower_participation_moment too large for surge_mass, "
                         "pitch_inertia "
                         "and tower_modal_mass)")
    m, active = _modelled(values)
    out = np.zeros((3, 3))
    out[np.ix_(active, active)] = np.linalg.inv(m[np.ix_(active, active)])
    return out
