"""Rotor aerodynamics: the aerodynamic torque and thrust from the Cp/Ct surfaces, the thrust along
the tilted shaft and the rotor's tilt moment.

Aerodynamics
------------
Aerodynamics at the relative wind ``v_r = v - h_t phi'`` (v the rotor-effective
wind) and tip-speed ratio ``lambda = omega_r R / v_r``::

    tau_a = 0.5 rho pi R^3 v_r^2 Cp(lambda, beta) / lambda,   F_a = 0.5 rho pi R^2 v_r^2 Ct(lambda, beta)

Cp and Ct are the tensor-product not-a-knot bicubic splines of the tabulated
surfaces built by :class:`discon_py.aero.surfaces.BicubicSurface` (the same
interpolant the tuning linearises, so the plant's steady states are the
tuning's operating points), evaluated here in Numba from the per-cell
polynomial coefficients.  Outside the table the surfaces are extended
linearly from the nearest edge point with the edge slopes (continuous value
and slope) for up to :data:`PITCH_EXTENSION` (10 deg) in pitch and
:data:`TSR_EXTENSION` (2) in tip-speed ratio, and held constant beyond, so
high-wind gusts that need more pitch than the table holds still see a
decreasing Cp while a feathered rotor (pitch far beyond the table) does not
get an unbounded negative thrust.  ``lambda`` is floored at 0.5 and ``v_r`` at
0.1 m/s (guards against division by zero only).

The relative wind ``v_r = v - (x_dot + h_t phi_dot + d_dot)`` is the wind relative to the moving rotor
(surge, platform pitch about the pitch centre and the tower mode; :func:`relative_wind`).

The rotor's tilt moment
-----------------------
The rotor's moment about its lateral axis, M_y (OpenFAST's non-rotating shaft-tip moment
``LSSTipMys``), reaches the platform through the tower and adds to the platform's pitch moment and
the tower-base moment (:func:`discon_py.plant.rigid_platform.structure_accelerations`,
:func:`discon_py.plant.tower_mode.tower_base_moment`).  A vertical shear
``s_z = du/dz`` across the disc loads the upper blades more than the lower; a blade element at
height z sees the wind ``v + s_z z`` and, with its thrust sensitivity spread over the disc as
g(r) per unit area, the moment is ``int z g(r) s_z z dA``, linear in s_z::

    M_y = (dF_a/dv) r_s^2 s_z + M_0,    r_s^2 = (1/2) int g r^3 dr / int g r dr

with dF_a/dv the thrust's slope in the wind, rotor speed and pitch held (the rotor table), r_s
(platform.shear_moment_radius) R / 2 for g even over the disc (more if g grows towards the tips,
less if it falls), and M_0 (platform.rotor_tilt_moment) the moment without shear: the rotor's
weight about the shaft tip (precone and prebend put the blades' centre of mass upwind of it) and
the tilted rotor's skewed inflow.  s_z(t) is the wind's (:mod:`discon_py.sim.wind`, "Vertical
shear"); dF_a/dv is taken at the steady state of the wind's mean speed and held over the case
(:func:`tilt_moment`, :func:`discon_py.sim.simulator.rotor_tilt_moment`), and M_y
enters ``u`` (:data:`~discon_py.plant.layout.U`) beside the wave loads.  r_s and M_0 of the shipped IEA 15 MW file are
OpenFAST's in steady sheared wind (`discon-py identify`, with the model's own ROSCO).  Not modelled: the tilt moment's
dependence on the instantaneous operating point, its yaw counterpart (no yaw degree of freedom) and
its load on the tower's mode (the mode is driven by the thrust).

The thrust along the shaft
--------------------------
The rotor's thrust F_a acts along its shaft, tilted by tau (turbine.shaft_tilt, positive raising
the rotor) at the rotor apex, o (turbine.rotor_overhang) upwind of the tower axis: F_a cos tau
downwind and F_a sin tau down.  About a point Delta z below the apex on the tower axis its moment
is ``F_a (Delta z cos tau - o sin tau)``: the platform's pitch moment takes Delta z = h_t, the
tower base Delta z = L (next section), and surge and the tower's mode take F_a cos tau.  For the
IEA 15 MW (tau 6 deg, o 12.0 m) that is the thrust 2.0 m lower on the tower base than level at the
hub.  Both default to 0, the thrust level at the hub, as eq:ptfm and the tuning take it; the
relative wind stays the hub's horizontal wind (the table's Ct is that of the tilted rotor).
"""
from __future__ import annotations

import functools
import math

import numpy as np
from numba import njit

from ..aero.cell_polynomials import cell_slopes, cell_value, locate
from ..aero.surfaces import BicubicSurface
from .layout import Q, X
from .sampling import uniform_inverse_step

_TSR_FLOOR = 0.5
_WIND_FLOOR = 0.1
#: the surfaces are extended linearly this far beyond the table, then held
TSR_EXTENSION = 2.0
PITCH_EXTENSION = math.radians(10.0)


# ------------------------------------------------------------ surfaces
@njit(cache=True, inline="always", error_model="numpy")
def surface_pair(q, tsr_grid, pitch_grid, coef, tsr, pitch):
    """(Cp, Ct) at (tsr, pitch) from the bicubic cells; bounded linear extension outside the table.

    ``coef`` is the flat vector of :func:`pack_coefficients`: cell (i, j) from offset
    32 (i (ny - 1) + j), its Cp polynomial's coefficients first (index 4 p + q of t^p u^q),
    then the Ct ones (indexed in place: no per-call array view)."""
    tsr = min(max(tsr, tsr_grid[0] - TSR_EXTENSION), tsr_grid[-1] + TSR_EXTENSION)
    pitch = min(max(pitch, pitch_grid[0] - PITCH_EXTENSION), pitch_grid[-1] + PITCH_EXTENSION)
    xc = min(max(tsr, tsr_grid[0]), tsr_grid[-1])
    yc = min(max(pitch, pitch_grid[0]), pitch_grid[-1])
    i, t = locate(tsr_grid, q[Q.tsr_inverse_step], xc)
    j, u = locate(pitch_grid, q[Q.pitch_inverse_step], yc)
    o = 32 * (i * (pitch_grid.size - 1) + j)
    cp = cell_value(coef, o, t, u)
    ct = cell_value(coef, o + 16, t, u)
    if xc != tsr or yc != pitch:
        hx = tsr_grid[i + 1] - tsr_grid[i]
        hy = pitch_grid[j + 1] - pitch_grid[j]
        pt, pu = cell_slopes(coef, o, t, u)
        tt, tu = cell_slopes(coef, o + 16, t, u)
        cp += pt / hx * (tsr - xc) + pu / hy * (pitch - yc)
        ct += tt / hx * (tsr - xc) + tu / hy * (pitch - yc)
    return cp, ct


def pack_coefficients(cp_coefficients: np.ndarray, ct_coefficients: np.ndarray) -> np.ndarray:
    """Cp and Ct cell polynomials (each shaped (nx-1, ny-1, 4, 4), from BicubicSurface) as one
    flat vector of (nx-1) (ny-1) 32 values, cell by cell (pitch fastest), both surfaces of a cell
    in adjacent memory (:func:`surface_pair`)."""
    a = np.asarray(cp_coefficients, dtype=np.float64)
    b = np.asarray(ct_coefficients, dtype=np.float64)
    cells = np.concatenate([a.reshape(*a.shape[:2], 16), b.reshape(*b.shape[:2], 16)], axis=2)
    return np.ascontiguousarray(cells.ravel())


@njit(cache=True, inline="always", error_model="numpy")
def aero(q, tsr_grid, pitch_grid, coef, omega_r, v_r, beta):
    """(tau_a [N m, low-speed shaft], F_a [N], lambda) at rotor speed, relative wind and pitch."""
    R = q[Q.rotor_radius]
    v = v_r if v_r > _WIND_FLOOR else _WIND_FLOOR
    lam = omega_r * R / v
    if lam < _TSR_FLOOR:
        lam = _TSR_FLOOR
    cp, ct = surface_pair(q, tsr_grid, pitch_grid, coef, lam, beta)
    qa = 0.5 * q[Q.air_density] * math.pi * R * R * v * v
    return qa * R * cp / lam, qa * ct, lam


@njit(cache=True, inline="always", error_model="numpy")
def relative_wind(q, x, v):
    """v_r = v - (x_dot + h_t phi_dot + d_dot): the wind relative to the moving rotor (module docstring)."""
    return v - (x[X.platform_surge_rate] + q[Q.thrust_lever] * x[X.platform_pitch_rate]
                + x[X.tower_deflection_rate])


def fit_surfaces(table) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(tsr grid, pitch grid, packed Cp/Ct coefficients, :func:`pack_coefficients`) of a rotor table."""
    cp = BicubicSurface(table.tsr, table.pitch, table.cp, "Cp").coefficients
    ct = BicubicSurface(table.tsr, table.pitch, table.ct, "Ct").coefficients
    return np.ascontiguousarray(table.tsr), np.ascontiguousarray(table.pitch), pack_coefficients(cp, ct)


@functools.lru_cache(maxsize=16)
def table_surfaces(path: str, mtime_ns: int, size: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`fit_surfaces` of the table file ``path``, cached per (path, modification time, size)."""
    from ..aero.performance_table import read_performance_table
    return fit_surfaces(read_performance_table(path))


def tilt_moment_per_shear(plant, rotor_speed: float, wind_speed: float, blade_pitch: float) -> float:
    """dM_y/ds_z = (dF_a/dv) r_s^2 [N m s] at an operating point (module docstring, "The rotor's tilt
    moment"): dF_a/dv with the rotor speed and the pitch held, by a central difference (+-0.05 m/s)
    on the rotor table, r_s = platform.shear_moment_radius (0: none)."""
    r_s = float(plant.values.get("shear_moment_radius", 0.0))
    if r_s == 0.0:
        return 0.0
    h = 0.05
    slope = (plant.aero(rotor_speed, wind_speed + h, blade_pitch)[1]
             - plant.aero(rotor_speed, wind_speed - h, blade_pitch)[1]) / (2.0 * h)
    return slope * r_s * r_s


def tilt_moment(plant, rotor_speed: float, wind_speed: float, blade_pitch: float, vertical_shear):
    """M_y = (dM_y/ds_z) s_z + M_0 [N m] at an operating point (module docstring, "The rotor's tilt
    moment") for the shear ``vertical_shear`` s_z [1/s], a number or an array of them."""
    return (tilt_moment_per_shear(plant, rotor_speed, wind_speed, blade_pitch) * vertical_shear
            + float(plant.values.get("rotor_tilt_moment", 0.0)))


def pack(q: np.ndarray, values, tsr_grid=None, pitch_grid=None) -> None:
    """The rotor's entries of the parameter vector ``q`` (:data:`~discon_py.plant.layout.Q`): the table
    grids' inverse steps, radius and air density, and the thrust's arms along the tilted shaft."""
    v = values
    q[Q.tsr_inverse_step] = uniform_inverse_step(tsr_grid) if tsr_grid is not None else 0.0
    q[Q.pitch_inverse_step] = uniform_inverse_step(pitch_grid) if pitch_grid is not None else 0.0
    q[Q.rotor_radius] = v["rotor_radius"]
    q[Q.air_density] = v["air_density"]
    L = v["hub_height"] - v["tower_base_height"]
    # the thrust along the tilted shaft (module docstring, "The thrust along the shaft")
    cos_tilt = math.cos(v["shaft_tilt"])
    overhang_drop = v["rotor_overhang"] * math.sin(v["shaft_tilt"])
    q[Q.thrust_horizontal] = cos_tilt
    q[Q.thrust_pitch_arm] = v["thrust_lever"] * cos_tilt - overhang_drop
    q[Q.tower_thrust_arm] = L * cos_tilt - overhang_drop
