"""The mooring and cable lines' loads on the platform in the plant's compiled equations: the line
model of :mod:`discon_py.plant.mooring` (eq:line) over the parameter vector and the state's cable
lengths, in Numba.

tau_p takes ``sum_i M_i(phi, DeltaL_i) - M_rest`` (:func:`cable_pitch_moment`), ``M_rest`` the lines'
moment at rest (0 for two or more lines).  The lines act in every controller's plant: at DeltaL = 0
their passive stiffness ``k_lines = -d(sum M_i)/dphi`` at rest and the hydrostatic ``k_h`` add up to
the k_t of eq:ptfm and of the tuning (:func:`discon_py.plant.mooring.hydrostatic_pitch_stiffness`).
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from . import mooring
from .layout import Q, X
from .mooring import CableLines

#: eq:line of one cable (discon_py.plant.mooring.line_geometry and line_tension), compiled
line_geometry = njit(cache=True, inline="always", error_model="numpy")(mooring.line_geometry)
line_tension = njit(cache=True, inline="always", error_model="numpy")(mooring.line_tension)
cos_sin = njit(cache=True, inline="always", error_model="numpy")(mooring.cos_sin)


@njit(cache=True, inline="always", error_model="numpy")
def _cable_geometry(q, i, cos_pitch, sin_pitch, surge):
    return line_geometry(q[Q.cable_fairlead_radius], q[Q.cable_fairlead_height], q[Q.cable_anchor_radius],
                         q[Q.cable_anchor_height], q[Q.cable_cos_azimuth_1 + i], q[Q.cable_sin_azimuth_1 + i],
                         cos_pitch, sin_pitch, surge)


@njit(cache=True, inline="always", error_model="numpy")
def cable_line(q, i, cos_pitch, sin_pitch, surge, delta_length):
    """(T_i [N], M_i [N m], f_x,i [N]) of cable ``i`` (0-based) at the pitch (its cosine and sine),
    surge and length change DeltaL_i (as discon_py.plant.mooring.line_load)."""
    length, arm, dx = _cable_geometry(q, i, cos_pitch, sin_pitch, surge)
    tension = line_tension(q[Q.cable_axial_stiffness], q[Q.cable_unstretched_length] + delta_length,
                           q[Q.cable_tension_max], length)
    per_length = tension / length
    return tension, per_length * arm, per_length * dx


@njit(cache=True, inline="always", error_model="numpy")
def cable_pitch_moment(q, x, surge=0.0):
    """sum_i M_i(phi, s, DeltaL_i) - M_rest: the lines' pitch moment on the platform [N m], passive
    stiffness and actuation together (eq:line; M_rest, the lines' moment at rest, is 0 for two or more
    lines and is trimmed out for one)."""
    c, s = cos_sin(x[X.platform_pitch])
    m = -q[Q.cable_rest_moment]
    ea = q[Q.cable_axial_stiffness]
    t_max = q[Q.cable_tension_max]
    for i in range(int(q[Q.cable_count])):
        length, arm, _ = _cable_geometry(q, i, c, s, surge)
        m += line_tension(ea, q[Q.cable_unstretched_length] + x[X.cable_length_1 + i], t_max, length) * arm / length
    return m


@njit(cache=True, error_model="numpy")
def cable_surge_force(q, x, surge=0.0):
    """sum_i f_x,i: the lines' horizontal (surge) force on the platform [N], for a surge state to use
    (eq:line; the pitch-only plant does not)."""
    c, s = cos_sin(x[X.platform_pitch])
    f = 0.0
    for i in range(int(q[Q.cable_count])):
        f += cable_line(q, i, c, s, surge, x[X.cable_length_1 + i])[2]
    return f


@njit(cache=True, error_model="numpy")
def cable_record(q, x, surge=0.0):
    """(active moment [N m], smallest and largest line tension [N]) at state ``x``: the active moment
    sum_i [M_i(DeltaL_i) - M_i(0)] is the part of the lines' moment the length changes make at the
    current pitch (the recorded ``cable_moment``); a tension of 0 is a slack line, cable_tension_max a
    slipping brake."""
    c, s = cos_sin(x[X.platform_pitch])
    m = 0.0
    lo = math.inf
    hi = -math.inf
    ea = q[Q.cable_axial_stiffness]
    t_max = q[Q.cable_tension_max]
    rest = q[Q.cable_unstretched_length]
    for i in range(int(q[Q.cable_count])):
        length, arm, _ = _cable_geometry(q, i, c, s, surge)
        t = line_tension(ea, rest + x[X.cable_length_1 + i], t_max, length)
        lo = min(lo, t)
        hi = max(hi, t)
        m += (t - line_tension(ea, rest, t_max, length)) * arm / length
    return m, lo, hi


@njit(cache=True, error_model="numpy")
def cable_active_moment(q, x, surge=0.0):
    """sum_i [M_i(DeltaL_i) - M_i(0)] at the current pitch [N m] (see :func:`cable_record`)."""
    return cable_record(q, x, surge)[0]


@njit(cache=True, error_model="numpy")
def cable_tension_range(q, x, surge=0.0):
    """(smallest, largest) line tension T_i [N] at state ``x`` (see :func:`cable_record`)."""
    _, lo, hi = cable_record(q, x, surge)
    return lo, hi


def pack(q: np.ndarray, values) -> None:
    """The lines' entries of the parameter vector ``q``: the geometry, axial stiffness, unstretched
    length, tension cap and rest moment of :class:`~discon_py.plant.mooring.CableLines` and each line's
    azimuth."""
    lines = CableLines.from_values(values)
    q[Q.cable_fairlead_radius] = lines.fairlead_radius
    q[Q.cable_fairlead_height] = lines.fairlead_height
    q[Q.cable_anchor_radius] = lines.anchor_radius
    q[Q.cable_anchor_height] = lines.anchor_height
    q[Q.cable_axial_stiffness] = lines.axial_stiffness
    q[Q.cable_unstretched_length] = lines.unstretched_length
    q[Q.cable_tension_max] = lines.tension_max
    q[Q.cable_rest_moment] = lines.rest_moment
    for i, a in enumerate(lines.azimuths):
        q[Q.cable_cos_azimuth_1 + i] = math.cos(a)
        q[Q.cable_sin_azimuth_1 + i] = math.sin(a)
    q[Q.cable_count] = int(values["cable_count"])
