"""Nonlinear reduced-order floating wind turbine (Numba): the built-in simulator's plant.

States (:data:`X`), all SI with radians
---------------------------------------
``rotor_speed`` omega_r, ``platform_pitch`` phi, ``platform_pitch_rate``
phi_dot, ``blade_pitch`` beta and ``blade_pitch_rate`` beta_dot,
``generator_torque`` tau_g (high-speed shaft), ``ballast_mass`` m_b (water
moved, kg) and ``cable_length_1 .. cable_length_8`` DeltaL_i (each cable's
change of unstretched length, m; those beyond ``cable_count`` stay 0).

Equations
---------
Rotor (eq:rotor, on the low-speed shaft, rigid drivetrain, omega_g = N_g omega_r)::

    J omega_r' = tau_a(omega_r, v_r, beta) - N_g tau_g,     J = J_rotor + N_g^2 J_generator

Platform pitch (eq:ptfm, plus the simulator's quadratic damping)::

    J_t phi'' + D_t phi' + B_q phi'|phi'| + k_h phi = h_t F_a(omega_r, v_r, beta) + tau_p,
    (h_t F_a with the shaft level; "The thrust along the shaft" below when it is tilted)
    tau_p = M_b + sum_i M_i(phi, DeltaL_i) - M_rest

with the hydrostatic restoring ``k_h`` and the cable lines' moments ``M_i`` of eq:line
(:mod:`discon_py.params.actuator_geometry`: straight elastic lines from the fairleads to the
anchors, tension ``max(0, EA (l_i - L_i)/L_i)`` capped at cable_tension_max, moment exact
in the pitch geometry; ``M_rest`` their moment at rest, 0 for two or more lines).  The
lines act in every controller's plant: at DeltaL = 0 their passive stiffness
``k_lines = -d(sum M_i)/dphi`` at rest and ``k_h`` add up to the k_t of eq:ptfm and of the
tuning, ``k_h = pitch_stiffness - k_lines`` when platform.pitch_stiffness_includes_lines
(the shipped files) and ``k_h = pitch_stiffness`` otherwise.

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

Actuators:

* blade pitch, second order with rate and position limits:
  ``beta'' = w_a^2 (sat(beta_c) - beta) - 2 zeta_a w_a beta_rate`` and
  ``beta' = sat(beta_rate, +-pitch_rate_max)``; after every step the rate
  state is clamped to the rate limit and the angle to [pitch_min, pitch_max]
  (the rate is zeroed when it pushes into a position limit);
* generator torque, first-order lag: ``tau_g' = (tau_g,c - tau_g) / T_tau``;
* ballast (eq:ballast), the water moved m_b with the ballast lever l_b, ``M_b = g l_b m_b``:
  ``m_b' = sat((sat(M_b,c / (g l_b), +-m_max) - m_b) / T_b, +-pump_rate_max)``
  (m_max = actuators.ballast_water_max, the pump rate actuators.ballast_pump_rate_max;
  the projection keeps |m_b| <= m_max);
* cables, the winches' length changes with a first-order lag, the rate limit and the
  length range: ``DeltaL_i' = sat((sat(DeltaL_c,i, L_min, L_max) - DeltaL_i) / T_c,
  +-cable_length_rate_max)`` (the projection keeps DeltaL_i in [L_min, L_max]); the
  moment is the lines' (above), not the law's allocation model ``sum_i g_i DeltaL_i``,
  ``g_i = cable_moment_per_length cos(cable_first_azimuth + 2 pi (i - 1) / n)``
  (:meth:`Plant.cable_moment`), which the shipped files make agree with the lines at
  rest (tests/test_plant.py).

The rotor does not turn backwards: the projection after each step holds
``omega_r >= 0`` (a parked rotor whose generator torque exceeds the
aerodynamic torque stays parked instead of being motored in reverse).

Linearised at an operating point with the actuators held, these are the
rotor and platform rows of eq:ss_model (k_t = k_h + the lines' stiffness at the
operating point's heel), with the aerodynamic damping
``-(D_t + h_t^2 dF_a/dv) / J_t`` (the relative wind acts through the moment arm
h_t, hence h_t^2; the paper prints h_t there, see :mod:`discon_py.tuning.linear_model`);
tests/test_plant.py checks the nonlinear plant against that linearisation.

Sign convention: phi > 0 tilts downwind; tau_p > 0 tilts downwind (the law's
ballast and cable moments are restoring, i.e. negative for a downwind heel).

The rotor's tilt moment
-----------------------
The rotor's moment about its lateral axis, M_y (OpenFAST's non-rotating shaft-tip moment
``LSSTipMys``), reaches the platform through the tower and adds to the platform's pitch moment and
the tower-base moment (:func:`structure_accelerations`, :func:`tower_base_moment`).  A vertical shear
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
(:meth:`Plant.tilt_moment`, :func:`discon_py.sim.simulator.rotor_tilt_moment`), and M_y
enters ``u`` (:data:`U`) beside the wave loads.  r_s and M_0 of the shipped IEA 15 MW file are
OpenFAST's in steady sheared wind (bench/openfast_rotor_tilt.py).  Not modelled: the tilt moment's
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

Tower-base fore-aft bending moment (rigid tower)
------------------------------------------------
Tower from its base at ``z_b`` (tower_base_height) to the hub at ``z_h``
(hub_height), length ``L = z_h - z_b``, uniform mass ``m_t / L`` per metre,
RNA mass ``m_RNA`` lumped at the hub; the platform rotates about the pitch
centre ``z_rc = z_h - h_t``.  Moments about the tower base, positive downwind,
small angles::

    M_tb = F_a (L cos tau - o sin tau)              (thrust along the shaft, above)
         + M_y                                      (the rotor's tilt moment, above)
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
platform, not on the tower.  With platform.surge_mass and platform.tower_modal_mass the
structure adds surge and the tower's first fore-aft mode to eq:ptfm
(:func:`structure_accelerations`, :func:`tower_base_moment` adds their inertia); with
platform.wave_height > 0 the first-order wave excitation of :mod:`discon_py.sim.waves` drives
surge and pitch (in ``u``, at the time of each evaluation).  Both default to "not modelled": the
single pitch degree of freedom of eq:ptfm in still water (the paper found waves unimportant for
USFLOWT).  Heave, second-order wave loads and frequency-dependent radiation are not modelled.

Integration (:func:`step_rest`)
-------------------------------
Fixed step ``h`` with the commands held over each step (zero-order hold), the wind
interpolated linearly and the wave loads sampled at the evaluation times, each step
followed by the limit projection above.  The rotor and the structure
(:data:`BODY_STATES`) by the fourth-order Adams-Bashforth-Moulton predictor-corrector
(PECE, the integrator of OpenFAST's ElastoDyn): two aerodynamic evaluations a step, one
at the predicted state and one at the new state, which serves the next step and the
controller's measurement.  The actuators (:data:`ACTUATOR_STATES`, whose rates depend on
themselves and the commands only) by classical RK4 under the held commands, so a command
change between steps is integrated exactly as RK4 would.  Every state by RK4 for the first
:data:`ABM4_START` steps, and for every step where ``h`` is too coarse for ABM4's stability
region (:meth:`Plant.multistep_from`).  With smooth inputs the global error is O(h^4)
(tests/test_plant.py checks the step-halving ratios); limits and the kinks of a sampled
wind lower the order locally (to two for ABM4, whose four-step history spans a kink).

API
---
``Plant.from_parameters(ps)`` packs a :class:`~discon_py.params.parameter_file.ParameterSet`
into the float64 vector :attr:`Plant.q` (offsets :data:`Q`) and the spline
coefficients; :meth:`Plant.aero`, :meth:`Plant.derivatives`,
:meth:`Plant.outputs` and :meth:`Plant.equilibrium` are Python conveniences
over the Numba kernels :func:`aero`, :func:`derivatives`, :func:`step_rest`
(:func:`rk4_step` for one RK4 step) and :func:`outputs`, which the simulator calls in its compiled loop.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from enum import IntEnum

import numpy as np
from numba import njit

from ..aero.cell_polynomials import cell_slopes, cell_value, locate
from ..aero.surfaces import BicubicSurface
from ..params import actuator_geometry
from ..params.actuator_geometry import GRAVITY, CableLines
from ..params.declarations import ACTUATOR_CAPACITY
from ..params.platform_mass import inverse_mass, tower_participation, tower_participation_moment

#: one DeltaL_i per cable, as many as the actuator capacity (``X.cable_length_1 + i`` is cable i + 1)
_CABLE_LENGTHS = tuple(f"cable_length_{i + 1}" for i in range(ACTUATOR_CAPACITY))
X = IntEnum("X", {name: k for k, name in enumerate((
    "rotor_speed", "platform_pitch", "platform_pitch_rate", "blade_pitch", "blade_pitch_rate",
    "generator_torque", "ballast_mass") + _CABLE_LENGTHS
    + ("platform_surge", "platform_surge_rate", "tower_deflection", "tower_deflection_rate"))})
N_STATES = len(X)

#: inputs held over a plant step: the controller's commands (``U.cable_length_command_1 + i`` is the
#: law's DeltaL of cable i + 1), the wave excitation (surge force [N], pitch moment about the pitch
#: centre [N m]; :mod:`discon_py.sim.waves`) and the rotor's tilt moment M_y [N m] (module docstring),
#: the loads at the time of the rates being evaluated
U = IntEnum("U", {name: k for k, name in enumerate((
    "pitch_command", "torque_command", "ballast_moment_command")
    + tuple(f"cable_length_command_{i + 1}" for i in range(ACTUATOR_CAPACITY))
    + ("wave_surge_force", "wave_pitch_moment", "rotor_tilt_moment"))})
N_COMMANDS = len(U)

#: algebraic outputs of :func:`outputs`
Y = IntEnum("Y", {name: k for k, name in enumerate((
    "aero_torque", "thrust", "relative_wind", "tip_speed_ratio", "generator_speed", "electrical_power",
    "platform_pitch_acceleration", "tower_top_acceleration", "tower_base_moment",
    "ballast_moment", "cable_moment", "cable_tension_min", "cable_tension_max"))})
N_OUTPUTS = len(Y)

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
    "inverse_mass", "cable_count", "cable_gain")
#: entries of a block parameter: the structure's inverse mass matrix (3 x 3, row-major over
#: surge, pitch, tower deflection) and one g_i per cable
_Q_BLOCKS = {"inverse_mass": 9, "cable_gain": ACTUATOR_CAPACITY}


def _offsets(names, blocks):
    out, k = {}, 0
    for name in names:
        out[name] = k
        k += blocks.get(name, 1)
    return out, k


_Q_OFFSETS, Q_SIZE = _offsets(_Q_NAMES, _Q_BLOCKS)
Q = IntEnum("Q", _Q_OFFSETS)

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


# ------------------------------------------------------------ dynamics
@njit(cache=True, inline="always", error_model="numpy")
def _sat(x, lo, hi):
    return lo if x < lo else (hi if x > hi else x)


# ------------------------------------------------------------ platform actuators
#: eq:line of one cable (discon_py.params.actuator_geometry.line_geometry and line_tension), compiled
line_geometry = njit(cache=True, inline="always", error_model="numpy")(actuator_geometry.line_geometry)
line_tension = njit(cache=True, inline="always", error_model="numpy")(actuator_geometry.line_tension)
cos_sin = njit(cache=True, inline="always", error_model="numpy")(actuator_geometry.cos_sin)


@njit(cache=True, inline="always", error_model="numpy")
def _cable_geometry(q, i, cos_pitch, sin_pitch, surge):
    return line_geometry(q[Q.cable_fairlead_radius], q[Q.cable_fairlead_height], q[Q.cable_anchor_radius],
                         q[Q.cable_anchor_height], q[Q.cable_cos_azimuth_1 + i], q[Q.cable_sin_azimuth_1 + i],
                         cos_pitch, sin_pitch, surge)


@njit(cache=True, inline="always", error_model="numpy")
def cable_line(q, i, cos_pitch, sin_pitch, surge, delta_length):
    """(T_i [N], M_i [N m], f_x,i [N]) of cable ``i`` (0-based) at the pitch (its cosine and sine),
    surge and length change DeltaL_i (as discon_py.params.actuator_geometry.line_load)."""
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


@njit(cache=True, inline="always", error_model="numpy")
def ballast_moment(q, x):
    """M_b = g l_b m_b (eq:ballast) [N m]."""
    return q[Q.ballast_moment_per_mass] * x[X.ballast_mass]


@njit(cache=True, inline="always", error_model="numpy")
def actuator_rates(q, x, u, dx):
    """dm_b/dt and dDeltaL_i/dt of the ballast and cable actuators (module docstring)."""
    water = q[Q.ballast_water_max]
    pump = q[Q.ballast_pump_rate_max]
    target = _sat(u[U.ballast_moment_command] * q[Q.ballast_mass_per_moment], -water, water)
    dx[X.ballast_mass] = _sat((target - x[X.ballast_mass]) * q[Q.ballast_inverse_lag], -pump, pump)
    n = int(q[Q.cable_count])
    lo = q[Q.cable_length_min]
    hi = q[Q.cable_length_max]
    rate = q[Q.cable_length_rate_max]
    inverse_lag = q[Q.cable_inverse_lag]
    for i in range(n):
        target = _sat(u[U.cable_length_command_1 + i], lo, hi)
        dx[X.cable_length_1 + i] = _sat((target - x[X.cable_length_1 + i]) * inverse_lag, -rate, rate)
    for i in range(n, ACTUATOR_CAPACITY):
        dx[X.cable_length_1 + i] = 0.0


@njit(cache=True, inline="always", error_model="numpy")
def tower_drag(q, x, v):
    """The wind's drag on the tower [N]: 0.5 rho A_t w |w| with the drag area A_t
    (platform.tower_drag_area) and w = v - (x_dot + (z_c - z_rc) phi_dot) the wind relative to the
    tower's centre of pressure z_c (platform.tower_drag_height); 0 when A_t is 0."""
    w = v - (x[X.platform_surge_rate] + q[Q.tower_drag_pitch_arm] * x[X.platform_pitch_rate])
    return q[Q.tower_drag] * w * abs(w)


@njit(cache=True, inline="always", error_model="numpy")
def relative_wind(q, x, v):
    """v_r = v - (x_dot + h_t phi_dot + d_dot): the wind relative to the moving rotor (module docstring)."""
    return v - (x[X.platform_surge_rate] + q[Q.thrust_lever] * x[X.platform_pitch_rate]
                + x[X.tower_deflection_rate])


@njit(cache=True, inline="always", error_model="numpy")
def structure_accelerations(q, x, thrust, wave_force=0.0, wave_moment=0.0, wind=0.0, tilt_moment=0.0):
    """(x'', phi'', d'') of surge, platform pitch and tower-top deflection: M r'' = f (module docstring).

    tau_p is the ballast's moment plus the cable lines' (whose passive stiffness acts whatever the
    controller); the lines' surge force is taken as part of ``surge_stiffness`` (the mooring's).
    ``wave_force`` and ``wave_moment`` are the first-order wave excitation of surge and pitch
    (:mod:`discon_py.sim.waves`), on the platform only; ``wind`` the free wind that drags on the
    tower (:func:`tower_drag`); ``tilt_moment`` the rotor's tilt moment M_y (module docstring), on the
    platform through the tower.

    ``M`` enters as its inverse over the modelled degrees of freedom (:func:`inverse_mass`; rows
    and columns of a degree of freedom that is not modelled are zero, so it stays at rest)."""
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
    m = Q.inverse_mass
    return (q[m] * f_s + q[m + 1] * f_p + q[m + 2] * f_d,
            q[m + 3] * f_s + q[m + 4] * f_p + q[m + 5] * f_d,
            q[m + 6] * f_s + q[m + 7] * f_p + q[m + 8] * f_d)


@njit(cache=True, inline="always", error_model="numpy")
def body_rates(q, x, u, v, tau_a, thrust, dx):
    """The rotor's and the structure's entries of dx/dt given the aerodynamic torque and thrust at
    ``x``, the wind ``v`` and the wave excitation in ``u`` (they do not depend on the commands);
    returns phi''."""
    # eq:rotor (low-speed shaft)
    dx[X.rotor_speed] = (tau_a - q[Q.gearbox_ratio] * x[X.generator_torque]) * q[Q.inverse_drivetrain_inertia]
    # eq:ptfm with the simulator's quadratic damping, coupled to surge and the tower mode
    surge_ddot, phi_ddot, d_ddot = structure_accelerations(q, x, thrust, u[U.wave_surge_force],
                                                           u[U.wave_pitch_moment], v, u[U.rotor_tilt_moment])
    dx[X.platform_pitch] = x[X.platform_pitch_rate]
    dx[X.platform_pitch_rate] = phi_ddot
    dx[X.platform_surge] = x[X.platform_surge_rate]
    dx[X.platform_surge_rate] = surge_ddot
    dx[X.tower_deflection] = x[X.tower_deflection_rate]
    dx[X.tower_deflection_rate] = d_ddot
    return phi_ddot


@njit(cache=True, inline="always", error_model="numpy")
def command_rates(q, x, u, dx):
    """The actuators' entries of dx/dt under the commands ``u``: blade pitch, generator torque,
    ballast water and cable lengths (module docstring)."""
    # pitch actuator: second order, rate limited
    rate_max = q[Q.pitch_rate_max]
    w = q[Q.pitch_actuator_frequency]
    target = _sat(u[U.pitch_command], q[Q.pitch_min], q[Q.pitch_max])
    beta_rate = x[X.blade_pitch_rate]
    dx[X.blade_pitch] = _sat(beta_rate, -rate_max, rate_max)
    dx[X.blade_pitch_rate] = w * w * (target - x[X.blade_pitch]) - 2.0 * q[Q.pitch_actuator_damping] * w * beta_rate
    # generator torque lag
    dx[X.generator_torque] = (u[U.torque_command] - x[X.generator_torque]) * q[Q.torque_inverse_lag]
    # ballast water and cable lengths: lag, rate limit, authority
    actuator_rates(q, x, u, dx)


@njit(cache=True, error_model="numpy")
def rates(q, x, u, v, tau_a, thrust, dx):
    """dx/dt given the aerodynamic torque and thrust at ``x`` (:func:`body_rates` and
    :func:`command_rates`); returns phi''."""
    phi_ddot = body_rates(q, x, u, v, tau_a, thrust, dx)
    command_rates(q, x, u, dx)
    return phi_ddot


@njit(cache=True, inline="always", error_model="numpy")
def derivatives(q, tsr_grid, pitch_grid, coef, x, v, u, dx):
    """dx/dt of the plant (module docstring) at state ``x``, wind ``v`` and commands ``u``; returns phi''."""
    tau_a, thrust, _ = aero(q, tsr_grid, pitch_grid, coef, x[X.rotor_speed], relative_wind(q, x, v),
                            x[X.blade_pitch])
    return rates(q, x, u, v, tau_a, thrust, dx)


@njit(cache=True, error_model="numpy")
def project(q, x):
    """Apply the actuators' position and rate limits (and omega_r >= 0) to a state after a step."""
    rate_max = q[Q.pitch_rate_max]
    r = x[X.blade_pitch_rate]
    if r > rate_max:
        r = rate_max
    elif r < -rate_max:
        r = -rate_max
    b = x[X.blade_pitch]
    if b <= q[Q.pitch_min]:
        b = q[Q.pitch_min]
        if r < 0.0:
            r = 0.0
    elif b >= q[Q.pitch_max]:
        b = q[Q.pitch_max]
        if r > 0.0:
            r = 0.0
    x[X.blade_pitch] = b
    x[X.blade_pitch_rate] = r
    if x[X.rotor_speed] < 0.0:
        x[X.rotor_speed] = 0.0  # the rotor does not turn backwards (see the module docstring)
    water = q[Q.ballast_water_max]
    x[X.ballast_mass] = _sat(x[X.ballast_mass], -water, water)
    lo = q[Q.cable_length_min]
    hi = q[Q.cable_length_max]
    for i in range(int(q[Q.cable_count])):
        x[X.cable_length_1 + i] = _sat(x[X.cable_length_1 + i], lo, hi)


@njit(cache=True, inline="always", error_model="numpy")
def wind_at(wind_time, wind_speed, inv_dt, t):
    """Linear interpolation of the wind series (ends held); O(1) when ``inv_dt`` > 0 (uniform samples)."""
    n = wind_time.size
    if t <= wind_time[0]:
        return wind_speed[0]
    if t >= wind_time[n - 1]:
        return wind_speed[n - 1]
    if inv_dt > 0.0:
        k = int((t - wind_time[0]) * inv_dt)
        if k > n - 2:
            k = n - 2
    else:
        k = np.searchsorted(wind_time, t, side="right") - 1
    w = (t - wind_time[k]) / (wind_time[k + 1] - wind_time[k])
    return wind_speed[k] + w * (wind_speed[k + 1] - wind_speed[k])


def uniform_inverse_step(grid: np.ndarray) -> float:
    """1 / spacing if ``grid`` is uniformly spaced (to 1e-9 relative), else 0."""
    grid = np.asarray(grid, dtype=float)
    d = np.diff(grid)
    if d.size and np.all(np.abs(d - d.mean()) <= 1e-9 * abs(d.mean())):
        return float(1.0 / d.mean())
    return 0.0


#: the states whose rates depend on the commands (the actuators, :func:`command_rates`, which read
#: only these) and the rotor's and the structure's (:func:`body_rates`)
ACTUATOR_STATES = tuple(int(i) for i in (X.blade_pitch, X.blade_pitch_rate, X.generator_torque, X.ballast_mass)
                        + tuple(X.cable_length_1 + i for i in range(ACTUATOR_CAPACITY)))
BODY_STATES = tuple(int(i) for i in (X.rotor_speed, X.platform_pitch, X.platform_pitch_rate, X.platform_surge,
                                     X.platform_surge_rate, X.tower_deflection, X.tower_deflection_rate))
assert sorted(ACTUATOR_STATES + BODY_STATES) == list(range(N_STATES))
#: rows of the integrator's scratch array (:func:`new_work`): the derivative at the current state, the
#: derivatives of RK4's stages 2-4, the trial state, ABM4's predicted derivative, and the ring of the
#: last four derivatives at the step starts (step k's in row WORK_HISTORY + k % 4)
WORK_TRIAL = 4
WORK_PREDICTED = 5
WORK_HISTORY = 6
WORK_ROWS = WORK_HISTORY + 4
#: the first steps, before ABM4 has the derivatives of three earlier steps, are classical RK4
ABM4_START = 3
#: ABM4 is used where h times the plant's fastest body rate (:meth:`Plant.fastest_rate`) is at most
#: this (its stability region holds a real eigenvalue to h |lambda| 1.3 and a damping-0.7 pair to about
#: 0.9); beyond it every step is RK4 (stable to 2.8)
ABM4_STEP_LIMIT = 0.75


def new_work() -> np.ndarray:
    """The integrator's scratch array (:data:`WORK_ROWS` x N_STATES), allocated once per run."""
    return np.zeros((WORK_ROWS, N_STATES))


@njit(cache=True, error_model="numpy")
def step_rest(q, tsr_grid, pitch_grid, coef, x, t, k, h, multistep_from, wind_time, wind_speed, inv_dt, u, work):
    """Finish plant step ``k`` of a run (from time t to t + h, commands held) whose derivative at the
    current state is already in ``work[0]``, then :func:`project`.

    The actuators' states (:data:`ACTUATOR_STATES`, whose rates depend on the commands and on
    themselves only) by classical RK4 under the held commands, exact for a zero-order hold whose
    changes fall between steps.  The rotor and the structure (:data:`BODY_STATES`, whose rates hold the
    aerodynamics) from step ``multistep_from`` on (at least :data:`ABM4_START`) by the fourth-order
    Adams-Bashforth-Moulton predictor-corrector, as OpenFAST's ElastoDyn integrates, with their rates
    f_k .. f_k-3 at the step starts::

        x_p     = x_k + h/24 (55 f_k - 59 f_k-1 + 37 f_k-2 - 9 f_k-3)
        x_k+1   = x_k + h/24 (9 f(t + h, x_p) + 19 f_k - 5 f_k-1 + f_k-2)

    (one aerodynamic evaluation here, at x_p with the actuators' RK4 state at t + h; the caller's at
    x_k+1 is the next step's f_k+1); before it, classical RK4 for every state (three more evaluations,
    the wind at t + h/2 and t + h, the waves at t + h).  The wave loads in ``u`` are those of t + h
    (the caller's).
    ``work``: :func:`new_work` (no allocation per step); the history ring must hold steps
    k-3 .. k-1 of this run."""
    n = x.size
    f0 = work[0]
    ring = work[WORK_HISTORY + k % 4]
    for i in range(n):
        ring[i] = f0[i]
    xt = work[WORK_TRIAL]
    fp = work[WORK_PREDICTED]
    multistep = k >= multistep_from and k >= ABM4_START
    f1 = work[WORK_HISTORY + (k + 3) % 4]
    f2 = work[WORK_HISTORY + (k + 2) % 4]
    f3 = work[WORK_HISTORY + (k + 1) % 4]
    v1 = wind_at(wind_time, wind_speed, inv_dt, t + h)
    vm = v1 if multistep else wind_at(wind_time, wind_speed, inv_dt, t + 0.5 * h)
    k2 = work[1]
    k3 = work[2]
    k4 = work[3]
    sixth = h / 6.0
    c = h / 24.0
    for stage in range(1, 5):  # one (inlined) call site of each of the rates
        if stage < 4:  # RK4 stage `stage + 1`: the actuators always, the body unless multistep
            previous = work[stage - 1]
            fraction = 0.5 * h if stage < 3 else h
            for i in ACTUATOR_STATES:
                xt[i] = x[i] + fraction * previous[i]
            command_rates(q, xt, u, work[stage])
            if multistep:
                continue
            for i in BODY_STATES:
                xt[i] = x[i] + fraction * previous[i]
            target = work[stage]
            v = vm if stage < 3 else v1
        else:  # ABM4's prediction at t + h: the actuators' RK4 state and the body's AB4 one
            if not multistep:
                break
            for i in ACTUATOR_STATES:
                xt[i] = x[i] + sixth * (f0[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
            for i in BODY_STATES:
                xt[i] = x[i] + c * (55.0 * f0[i] - 59.0 * f1[i] + 37.0 * f2[i] - 9.0 * f3[i])
            target = fp
            v = v1
        tau_a, thrust, _ = aero(q, tsr_grid, pitch_grid, coef, xt[X.rotor_speed], relative_wind(q, xt, v),
                                xt[X.blade_pitch])
        body_rates(q, xt, u, v, tau_a, thrust, target)
    if multistep:
        for i in ACTUATOR_STATES:
            x[i] = xt[i]
        for i in BODY_STATES:
            x[i] += c * (9.0 * fp[i] + 19.0 * f0[i] - 5.0 * f1[i] + f2[i])
    else:
        for i in range(n):
            x[i] += sixth * (f0[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
    project(q, x)


@njit(cache=True, error_model="numpy")
def rk4_step(q, tsr_grid, pitch_grid, coef, x, t, h, wind_time, wind_speed, inv_dt, u, work):
    """Advance ``x`` in place from t to t + h by one classical RK4 step (commands held, then
    :func:`project`); ``work``: :func:`new_work`."""
    derivatives(q, tsr_grid, pitch_grid, coef, x, wind_at(wind_time, wind_speed, inv_dt, t), u,
                work[0])
    step_rest(q, tsr_grid, pitch_grid, coef, x, t, 0, h, ABM4_START, wind_time, wind_speed, inv_dt, u, work)


@njit(cache=True, error_model="numpy")
def tower_base_moment(q, x, thrust, dx, wind=0.0, tilt_moment=0.0):
    """M_tb by force summation over the tower and RNA (module docstring), N m, positive downwind, with
    the rotor's tilt moment ``tilt_moment``.

    ``dx`` is dx/dt at ``x`` (:func:`rates`), whose rate entries hold the structure's accelerations:
    they are read, not computed again."""
    return (thrust * q[Q.tower_thrust_arm] + q[Q.tower_drag_base_arm] * tower_drag(q, x, wind)
            + q[Q.tower_gravity_moment] * x[X.platform_pitch]
            + GRAVITY * q[Q.tower_participation] * x[X.tower_deflection] + q[Q.rna_weight_moment] + tilt_moment
            - q[Q.tower_inertia_moment] * dx[X.platform_pitch_rate]
            - q[Q.tower_surge_inertia] * dx[X.platform_surge_rate]
            - q[Q.tower_modal_arm] * dx[X.tower_deflection_rate])


@njit(cache=True, error_model="numpy")
def outputs(q, tsr_grid, pitch_grid, coef, x, v, u, y, scratch):
    """Fill ``y`` (offsets :data:`Y`) at state ``x``, wind ``v``, commands ``u``.

    ``scratch`` is an N_STATES work vector (receives dx/dt)."""
    h_t = q[Q.thrust_lever]
    v_r = relative_wind(q, x, v)
    tau_a, thrust, lam = aero(q, tsr_grid, pitch_grid, coef, x[X.rotor_speed], v_r,
                              x[X.blade_pitch])
    phi_ddot = rates(q, x, u, v, tau_a, thrust, scratch)
    omega_g = q[Q.gearbox_ratio] * x[X.rotor_speed]
    y[Y.aero_torque] = tau_a
    y[Y.thrust] = thrust
    y[Y.relative_wind] = v_r
    y[Y.tip_speed_ratio] = lam
    y[Y.generator_speed] = omega_g
    y[Y.electrical_power] = q[Q.generator_efficiency] * x[X.generator_torque] * omega_g
    y[Y.platform_pitch_acceleration] = phi_ddot
    y[Y.tower_top_acceleration] = scratch[X.platform_surge_rate] + h_t * phi_ddot + scratch[X.tower_deflection_rate]
    y[Y.tower_base_moment] = tower_base_moment(q, x, thrust, scratch, v, u[U.rotor_tilt_moment])
    y[Y.ballast_moment] = ballast_moment(q, x)
    y[Y.cable_moment], y[Y.cable_tension_min], y[Y.cable_tension_max] = cable_record(q, x)


@njit(cache=True, error_model="numpy")
def cable_moment(q, delta_lengths):
    """M_c,c = sum_i g_i DeltaL_i: the moment the law's allocation model (cable_moment_per_length)
    expects of the length changes (the plant's lines give :func:`cable_pitch_moment`)."""
    m = 0.0
    for i in range(int(q[Q.cable_count])):
        m += q[Q.cable_gain + i] * delta_lengths[i]
    return m


# ------------------------------------------------------------ Python side
def pack(values: dict, tsr_grid=None, pitch_grid=None) -> np.ndarray:
    """The plant parameter vector (offsets :data:`Q`) from ParameterSet values and the table grids."""
    v = values
    q = np.zeros(Q_SIZE)
    q[Q.tsr_inverse_step] = uniform_inverse_step(tsr_grid) if tsr_grid is not None else 0.0
    q[Q.pitch_inverse_step] = uniform_inverse_step(pitch_grid) if pitch_grid is not None else 0.0
    q[Q.rotor_radius] = v["rotor_radius"]
    q[Q.air_density] = v["air_density"]
    q[Q.gearbox_ratio] = v["gearbox_ratio"]
    q[Q.drivetrain_inertia] = v["rotor_inertia"] + v["gearbox_ratio"] ** 2 * v["generator_inertia"]
    q[Q.inverse_drivetrain_inertia] = 1.0 / q[Q.drivetrain_inertia]
    q[Q.generator_efficiency] = v["generator_efficiency"]
    q[Q.pitch_inertia] = v["pitch_inertia"]
    q[Q.pitch_damping] = v["pitch_damping"]
    q[Q.pitch_quadratic_damping] = v["pitch_quadratic_damping"]
    q[Q.pitch_stiffness] = actuator_geometry.hydrostatic_pitch_stiffness(v)  # k_t without the lines
    q[Q.thrust_lever] = v["thrust_lever"]
    q[Q.pitch_min] = v["pitch_min"]
    q[Q.pitch_max] = v["pitch_max"]
    q[Q.pitch_rate_max] = v["pitch_rate_max"]
    q[Q.pitch_actuator_frequency] = v["pitch_actuator_frequency"]
    q[Q.pitch_actuator_damping] = v["pitch_actuator_damping"]
    q[Q.torque_inverse_lag] = 1.0 / v["torque_time_constant"]
    q[Q.ballast_moment_per_mass] = GRAVITY * actuator_geometry.ballast_lever(v)
    q[Q.ballast_mass_per_moment] = 1.0 / q[Q.ballast_moment_per_mass] if q[Q.ballast_moment_per_mass] > 0.0 else 0.0
    q[Q.ballast_inverse_lag] = 1.0 / v["ballast_time_constant"]
    q[Q.cable_inverse_lag] = 1.0 / v["cable_time_constant"]
    q[Q.ballast_water_max] = actuator_geometry.ballast_water_max(v)
    q[Q.ballast_pump_rate_max] = actuator_geometry.ballast_pump_rate_max(v)
    z_h = v["hub_height"]
    z_b = v["tower_base_height"]
    z_rc = z_h - v["thrust_lever"]
    L = z_h - z_b
    m_rna = v["rna_mass"]
    m_t = v["tower_mass"]
    # the thrust along the tilted shaft (module docstring, "The thrust along the shaft")
    cos_tilt = math.cos(v["shaft_tilt"])
    overhang_drop = v["rotor_overhang"] * math.sin(v["shaft_tilt"])
    q[Q.thrust_horizontal] = cos_tilt
    q[Q.thrust_pitch_arm] = v["thrust_lever"] * cos_tilt - overhang_drop
    q[Q.tower_thrust_arm] = L * cos_tilt - overhang_drop
    # the tower's first and second moments of mass about its base: the file's, else a uniform tower to the hub
    z_t = v["tower_centre_height"]
    first = m_t * (0.5 * L if z_t is None else z_t - z_b)
    second = m_t * L * L / 3.0 if v["tower_second_moment"] is None else v["tower_second_moment"]
    q[Q.tower_gravity_moment] = GRAVITY * (m_rna * L + first)
    q[Q.tower_inertia_moment] = m_rna * (z_h - z_rc) * L + second + (z_b - z_rc) * first
    lines = CableLines.from_values(v)
    q[Q.cable_fairlead_radius] = lines.fairlead_radius
    q[Q.cable_fairlead_height] = lines.fairlead_height
    q[Q.cable_anchor_radius] = lines.anchor_radius
    q[Q.cable_anchor_height] = lines.anchor_height
    q[Q.cable_axial_stiffness] = lines.axial_stiffness
    q[Q.cable_unstretched_length] = lines.unstretched_length
    q[Q.cable_tension_max] = lines.tension_max
    q[Q.cable_length_min] = v["cable_length_min"]
    q[Q.cable_length_max] = v["cable_length_max"]
    q[Q.cable_length_rate_max] = v["cable_length_rate_max"]
    q[Q.cable_rest_moment] = lines.rest_moment
    for i, a in enumerate(lines.azimuths):
        q[Q.cable_cos_azimuth_1 + i] = math.cos(a)
        q[Q.cable_sin_azimuth_1 + i] = math.sin(a)
    q[Q.tower_surge_inertia] = q[Q.tower_gravity_moment] / GRAVITY
    q[Q.tower_drag] = 0.5 * v["air_density"] * v["tower_drag_area"]
    q[Q.tower_drag_pitch_arm] = v["tower_drag_height"] - z_rc
    q[Q.tower_drag_base_arm] = v["tower_drag_height"] - z_b
    q[Q.rna_weight_moment] = v["rna_weight_moment"]
    q[Q.pitch_moment_offset] = v["pitch_moment_offset"]
    q[Q.surge_stiffness] = v["surge_stiffness"]
    q[Q.surge_cubic_stiffness] = v["surge_cubic_stiffness"]
    q[Q.surge_pitch_stiffness] = v["surge_pitch_stiffness"]
    q[Q.surge_damping] = v["surge_damping"]
    q[Q.surge_quadratic_damping] = v["surge_quadratic_damping"]
    m_modal = v["tower_modal_mass"]
    if m_modal > 0.0:
        p_m = tower_participation(v)
        k_modal = m_modal * v["tower_frequency"] ** 2
        q[Q.tower_participation] = p_m
        q[Q.tower_stiffness] = k_modal
        q[Q.tower_damping] = 2.0 * v["tower_damping_ratio"] * math.sqrt(k_modal * m_modal)
        # the modal inertia's moment about the tower base: S_m about z_rc, moved to z_b
        q[Q.tower_modal_arm] = tower_participation_moment(v) - (z_b - z_rc) * p_m
    q[Q.inverse_mass:Q.inverse_mass + 9] = inverse_mass(v).ravel()
    n = int(v["cable_count"])
    q[Q.cable_count] = n
    for i in range(n):
        q[Q.cable_gain + i] = v["cable_moment_per_length"] * math.cos(v["cable_first_azimuth"] + 2.0 * math.pi * i / n)
    return q


@dataclass
class Steady:
    """A steady operating point of the plant (see :meth:`Plant.equilibrium`)."""

    wind_speed: float
    rotor_speed: float
    blade_pitch: float
    generator_torque: float
    platform_pitch: float
    aero_torque: float
    thrust: float
    region: int  # 2 or 3
    platform_surge: float = 0.0
    tower_deflection: float = 0.0
    tilt_moment: float = 0.0  # the rotor's M_y [N m] the structure is at rest under

    def state(self) -> np.ndarray:
        x = np.zeros(N_STATES)
        x[X.rotor_speed] = self.rotor_speed
        x[X.platform_pitch] = self.platform_pitch
        x[X.platform_surge] = self.platform_surge
        x[X.tower_deflection] = self.tower_deflection
        x[X.blade_pitch] = self.blade_pitch
        x[X.generator_torque] = self.generator_torque
        return x

    def commands(self) -> np.ndarray:
        u = np.zeros(N_COMMANDS)
        u[U.pitch_command] = self.blade_pitch
        u[U.torque_command] = self.generator_torque
        u[U.rotor_tilt_moment] = self.tilt_moment
        return u


def _pitched(x: np.ndarray, phi: float) -> np.ndarray:
    y = x.copy()
    y[X.platform_pitch] = phi
    return y


def _fit_surfaces(table) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    cp = BicubicSurface(table.tsr, table.pitch, table.cp, "Cp").coefficients
    ct = BicubicSurface(table.tsr, table.pitch, table.ct, "Ct").coefficients
    return np.ascontiguousarray(table.tsr), np.ascontiguousarray(table.pitch), pack_coefficients(cp, ct)


@functools.lru_cache(maxsize=16)
def _table_surfaces(path: str, mtime_ns: int, size: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    from ..aero.performance_table import read_performance_table
    return _fit_surfaces(read_performance_table(path))


class Plant:
    """The plant of one turbine: parameter vector and aerodynamic surfaces (see the module docstring)."""

    def __init__(self, q: np.ndarray, tsr: np.ndarray, pitch: np.ndarray, coefficients: np.ndarray,
                 values: dict | None = None):
        self.q = np.ascontiguousarray(q, dtype=np.float64)
        self.tsr = np.ascontiguousarray(tsr, dtype=np.float64)
        self.pitch = np.ascontiguousarray(pitch, dtype=np.float64)
        self.coefficients = np.ascontiguousarray(coefficients, dtype=np.float64)
        self.values = dict(values or {})

    @classmethod
    def from_parameters(cls, ps, performance=None) -> "Plant":
        """Build from a ParameterSet (and optionally an already-read RotorPerformance).

        The spline coefficients of a table file are cached per (path, modification
        time, size), so a study building many plants on one turbine reads and
        fits the table once per process (the grids and coefficients are shared
        between those plants: treat them as read-only)."""
        if performance is None:
            path = ps.performance_table_path.resolve()
            st = path.stat()
            tsr, pitch, coefficients = _table_surfaces(str(path), st.st_mtime_ns, st.st_size)
        else:
            tsr, pitch, coefficients = _fit_surfaces(performance)
        return cls(pack(ps.values, tsr, pitch), tsr, pitch, coefficients, ps.values)

    def fastest_rate(self) -> float:
        """The fastest rate of the dynamics that ABM4 integrates, the rotor's and the structure's
        [1/s]: the larger of the platform pitch's and the tower mode's undamped natural frequencies
        (what bounds the integrator's stable step, :data:`ABM4_STEP_LIMIT`; the actuators are
        integrated by RK4, and the rotor's aerodynamic rate is far slower)."""
        q = self.q
        pitch = self.pitch_stiffness_at(0.0) * q[Q.inverse_mass + 4]
        tower = q[Q.tower_stiffness] * q[Q.inverse_mass + 8]
        return float(math.sqrt(max(pitch, tower, 0.0)))

    def multistep_from(self, h: float, n_steps: int) -> int:
        """The first step that :func:`step_rest` integrates by ABM4 at step ``h``: :data:`ABM4_START`
        where h times :meth:`fastest_rate` is within :data:`ABM4_STEP_LIMIT`, else none (every step RK4)."""
        return ABM4_START if h * self.fastest_rate() <= ABM4_STEP_LIMIT else int(n_steps) + 1

    def copy(self) -> "Plant":
        """An independent copy (its parameter vector can be changed without touching this one)."""
        return Plant(self.q.copy(), self.tsr, self.pitch, self.coefficients, self.values)

    @property
    def surfaces(self) -> tuple:
        """(tsr grid, pitch grid, packed Cp/Ct coefficients) for the Numba kernels."""
        return self.tsr, self.pitch, self.coefficients

    def aero(self, rotor_speed: float, relative_wind: float, blade_pitch: float) -> tuple[float, float]:
        """(aerodynamic torque [N m, low-speed shaft], thrust [N])."""
        tau, thrust, _ = aero(self.q, *self.surfaces, float(rotor_speed), float(relative_wind),
                              float(blade_pitch))
        return float(tau), float(thrust)

    def derivatives(self, x, v: float, u) -> np.ndarray:
        dx = np.zeros(N_STATES)
        derivatives(self.q, *self.surfaces, np.asarray(x, dtype=float), float(v), np.asarray(u, dtype=float), dx)
        return dx

    def outputs(self, x, v: float, u) -> dict[str, float]:
        y = np.zeros(N_OUTPUTS)
        outputs(self.q, *self.surfaces, np.asarray(x, dtype=float), float(v), np.asarray(u, dtype=float), y,
                np.zeros(N_STATES))
        return {name: float(y[k]) for name, k in Y.__members__.items()}

    def cable_moment(self, delta_lengths) -> float:
        """sum_i g_i DeltaL_i: the law's allocation model of the cables' moment (see :func:`cable_moment`)."""
        d = np.zeros(ACTUATOR_CAPACITY)
        d[:len(delta_lengths)] = delta_lengths
        return float(cable_moment(self.q, d))

    @property
    def cable_lines(self) -> CableLines:
        """The cable line model of the parameters (eq:line; :mod:`discon_py.params.actuator_geometry`)."""
        return CableLines.from_values(self.values)

    def line_state(self, pitch: float, delta_lengths=(), surge: float = 0.0) -> np.ndarray:
        """A plant state at rest with platform pitch ``pitch`` and the cables at ``delta_lengths``."""
        x = np.zeros(N_STATES)
        x[X.platform_pitch] = pitch
        x[X.cable_length_1:X.cable_length_1 + len(delta_lengths)] = delta_lengths
        return x

    def line_moment(self, pitch: float, delta_lengths=(), surge: float = 0.0) -> float:
        """The plant's cable-line pitch moment :func:`cable_pitch_moment` [N m]."""
        return float(cable_pitch_moment(self.q, self.line_state(pitch, delta_lengths), float(surge)))

    def line_tensions(self, pitch: float, delta_lengths=(), surge: float = 0.0) -> np.ndarray:
        """T_i of every cable [N] (eq:line)."""
        x = self.line_state(pitch, delta_lengths)
        c, s = math.cos(pitch), math.sin(pitch)
        return np.array([cable_line(self.q, i, c, s, float(surge), x[X.cable_length_1 + i])[0]
                         for i in range(int(self.q[Q.cable_count]))])

    def pitch_stiffness_at(self, pitch: float = 0.0, step: float = 1e-6) -> float:
        """The plant's total restoring stiffness -d(platform moment)/dphi at ``pitch`` with DeltaL = 0
        [N m/rad]: k_h plus the lines' (central difference)."""
        def restoring(phi):
            return self.q[Q.pitch_stiffness] * phi - self.line_moment(phi)
        return (restoring(pitch + step) - restoring(pitch - step)) / (2.0 * step)

    # -------------------------------------------------------- steady states
    def _bisect(self, fun, lo: float, hi: float, tol: float = 1e-12, iterations: int = 200) -> float:
        f_lo = fun(lo)
        f_hi = fun(hi)
        if f_lo == 0.0:
            return lo
        if f_hi == 0.0:
            return hi
        if (f_lo > 0.0) == (f_hi > 0.0):
            raise ValueError("no sign change")
        for _ in range(iterations):
            mid = 0.5 * (lo + hi)
            f_mid = fun(mid)
            if (f_mid > 0.0) == (f_lo > 0.0):
                lo, f_lo = mid, f_mid
            else:
                hi = mid
            if hi - lo < tol:
                break
        return 0.5 * (lo + hi)

    def tilt_moment_per_shear(self, rotor_speed: float, wind_speed: float, blade_pitch: float) -> float:
        """dM_y/ds_z = (dF_a/dv) r_s^2 [N m s] at an operating point (module docstring, "The rotor's tilt
        moment"): dF_a/dv with the rotor speed and the pitch held, by a central difference (+-0.05 m/s)
        on the rotor table, r_s = platform.shear_moment_radius (0: none)."""
        r_s = float(self.values.get("shear_moment_radius", 0.0))
        if r_s == 0.0:
            return 0.0
        h = 0.05
        slope = (self.aero(rotor_speed, wind_speed + h, blade_pitch)[1]
                 - self.aero(rotor_speed, wind_speed - h, blade_pitch)[1]) / (2.0 * h)
        return slope * r_s * r_s

    def tilt_moment(self, rotor_speed: float, wind_speed: float, blade_pitch: float, vertical_shear):
        """M_y = (dM_y/ds_z) s_z + M_0 [N m] at an operating point (module docstring, "The rotor's tilt
        moment") for the shear ``vertical_shear`` s_z [1/s], a number or an array of them."""
        return (self.tilt_moment_per_shear(rotor_speed, wind_speed, blade_pitch) * vertical_shear
                + float(self.values.get("rotor_tilt_moment", 0.0)))

    def equilibrium(self, wind_speed: float, vertical_shear: float = 0.0) -> Steady:
        """Steady state at a constant wind under the law's steady commands.

        Region 3 (above rated): omega_g = rated generator speed, tau_g =
        rated torque (constant torque; constant power gives the same at
        rated speed) and the blade pitch that balances eq:rotor, found by
        bisection on [pitch at maximum torque, pitch_max + 30 deg].
        Region 2 (when even fine pitch cannot absorb rated torque):
        beta = pitch_min and the rotor speed at which tau_a = N_g k omega_g^2,
        by bisection from the table's lowest tip-speed ratio.  The structure at rest with the
        ballast empty and the cables at DeltaL = 0 (:meth:`static_offsets`): phi = (h_t F_a + M_rna) / k_t
        to first order without surge and tower mode, the lines' geometry beyond; under the rotor's tilt
        moment M_y = (dF_a/dv) r_s^2 s_z + M_0 at the wind's ``vertical_shear`` s_z [1/s] (module
        docstring).
        """
        v = self.values
        n_g = v["gearbox_ratio"]
        omega_rated = v["rated_rotor_speed"]
        tau_rated = v["rated_generator_torque"]
        p_min = v["pitch_min"]
        W = float(wind_speed)

        def torque_gap(beta):
            return self.aero(omega_rated, W, beta)[0] - n_g * tau_rated

        region = 3
        if torque_gap(p_min) > 0.0:
            # aero torque decreases with pitch above the pitch of maximum torque
            grid = np.linspace(p_min, v["pitch_max"], 400)
            gaps = np.array([torque_gap(b) for b in grid])
            k = int(np.argmax(gaps))
            lo = grid[k]
            hi = v["pitch_max"] + math.radians(30.0)
            beta = self._bisect(torque_gap, lo, hi)
            omega = omega_rated
            tau_g = tau_rated
        else:
            region = 2
            beta = p_min
            k_omega2 = v["k_omega2"]

            def gap2(om):
                return self.aero(om, W, beta)[0] - n_g * min(k_omega2 * (n_g * om) ** 2, tau_rated)

            lo = min(max(self.tsr[0] * W / v["rotor_radius"], 1e-3), omega_rated)
            omega = self._bisect(gap2, lo, omega_rated)
            tau_g = min(k_omega2 * (n_g * omega) ** 2, tau_rated)
        tau_a, thrust = self.aero(omega, W, beta)
        tilt = self.tilt_moment(omega, W, beta, float(vertical_shear))
        surge, phi, deflection = self.static_offsets(thrust, wind_speed=W, tilt_moment=tilt)
        return Steady(W, omega, beta, tau_g, phi, tau_a, thrust, region, surge, deflection, tilt)

    def static_offsets(self, thrust: float, ballast_mass: float = 0.0, wind_speed: float = 0.0,
                       tilt_moment: float = 0.0) -> tuple[float, float, float]:
        """(surge, platform pitch, tower deflection) at rest under a steady thrust and the rotor's tilt
        moment ``tilt_moment``, with the ballast water ``ballast_mass`` [kg] moved and the cables at
        DeltaL = 0.

        The root of :func:`structure_accelerations` = 0 over the modelled degrees of freedom (the
        plant's own equations, so the plant stays where it is put), by Newton's method with a
        finite-difference Jacobian from the linear estimate ``phi = (h_t F_a + M_rna) / k_h``."""
        q = self.q
        minv = q[Q.inverse_mass:Q.inverse_mass + 9].reshape(3, 3)
        active = [k for k in range(3) if minv[k, k] != 0.0]
        positions = (X.platform_surge, X.platform_pitch, X.tower_deflection)
        x = np.zeros(N_STATES)
        x[X.ballast_mass] = ballast_mass

        def residual(r):
            for k, idx in enumerate(positions):
                x[idx] = r[k]
            return np.array(structure_accelerations(q, x, float(thrust), 0.0, 0.0, float(wind_speed),
                                                    float(tilt_moment)))[active]

        r = np.zeros(3)
        r[1] = (q[Q.thrust_pitch_arm] * thrust + q[Q.rna_weight_moment] + q[Q.pitch_moment_offset]
                + tilt_moment) / q[Q.pitch_stiffness]
        steps = np.array([1e-4, 1e-7, 1e-5])
        f = residual(r)
        for _ in range(60):
            jac = np.empty((len(active), len(active)))
            for j, k in enumerate(active):
                rp = r.copy()
                rp[k] += steps[k]
                jac[:, j] = (residual(rp) - f) / steps[k]
            step = np.linalg.solve(jac, -f)
            r[active] += step
            f = residual(r)
            if np.all(np.abs(step) <= 1e-13 * (1.0 + np.abs(r[active]))):
                break
        residual(r)
        return float(r[0]), float(r[1]), float(r[2])

    def thrust_pitch_moment(self, thrust: float) -> float:
        """The thrust's pitch moment about the pitch centre [N m]: F_a (h_t cos tau - o sin tau), h_t F_a
        with the shaft level (module docstring, "The thrust along the shaft")."""
        return float(self.q[Q.thrust_pitch_arm]) * float(thrust)

    def platform_pitch_at(self, moment: float, ballast_mass: float = 0.0) -> float:
        """The platform pitch at rest [rad] under a steady thrust of pitch moment ``moment`` [N m]
        (:meth:`thrust_pitch_moment`; the thrust also acts on surge and the tower) with the ballast water
        ``ballast_mass`` [kg] moved and the cables at DeltaL = 0 (:meth:`static_offsets`)."""
        return self.static_offsets(float(moment) / self.q[Q.thrust_pitch_arm], ballast_mass)[1]
