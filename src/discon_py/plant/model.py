"""The plant of one turbine (:class:`Plant`): the parameter vector ``q`` packed from the declared values
(:func:`pack`, each concept's entries by its module) and the rotor's Cp/Ct surfaces, with Python
conveniences over the Numba kernels of :mod:`discon_py.plant.dynamics` and the steady states of
:mod:`discon_py.plant.equilibrium`.

``Plant.from_parameters(ps)`` packs a :class:`~discon_py.params.parameter_file.ParameterSet`
into the float64 vector :attr:`Plant.q` (offsets :data:`~discon_py.plant.layout.Q`) and the spline
coefficients; :meth:`Plant.aero`, :meth:`Plant.derivatives`, :meth:`Plant.outputs` and
:meth:`Plant.equilibrium` are Python conveniences over the Numba kernels
:func:`~discon_py.plant.rotor_aerodynamics.aero`, :func:`~discon_py.plant.dynamics.derivatives`,
:func:`~discon_py.plant.integrator.step_rest` (:func:`~discon_py.plant.integrator.rk4_step` for one
RK4 step) and :func:`~discon_py.plant.dynamics.outputs`, which the simulator calls in its compiled loop.
"""
from __future__ import annotations

import math

import numpy as np

from . import (actuators, dynamics, equilibrium, line_loads, rigid_platform, rotor_aerodynamics,
               tower_mode)
from .equilibrium import Steady
from .integrator import ABM4_START, ABM4_STEP_LIMIT
from .layout import ACTUATOR_CAPACITY, INVERSE_MASS, N_OUTPUTS, N_STATES, Q, Q_SIZE, X, Y
from .mooring import CableLines
from .rotor_aerodynamics import fit_surfaces, table_surfaces


def pack(values: dict, tsr_grid=None, pitch_grid=None) -> np.ndarray:
    """The plant parameter vector (offsets :data:`~discon_py.plant.layout.Q`) from ParameterSet values
    and the table grids: each concept's entries by its own module."""
    q = np.zeros(Q_SIZE)
    rotor_aerodynamics.pack(q, values, tsr_grid, pitch_grid)
    dynamics.pack(q, values)
    rigid_platform.pack(q, values)
    actuators.pack(q, values)
    tower_mode.pack(q, values)
    line_loads.pack(q, values)
    return q


class Plant:
    """The plant of one turbine: parameter vector and aerodynamic surfaces (see :mod:`discon_py.plant`)."""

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
            tsr, pitch, coefficients = table_surfaces(str(path), st.st_mtime_ns, st.st_size)
        else:
            tsr, pitch, coefficients = fit_surfaces(performance)
        return cls(pack(ps.values, tsr, pitch), tsr, pitch, coefficients, ps.values)

    def inverse_mass_matrix(self) -> np.ndarray:
        """The structure's inverse mass matrix over (surge, pitch, tower-top deflection), a 3 x 3 view
        of its entries in ``q`` (:data:`~discon_py.plant.layout.INVERSE_MASS`; rows and columns of a
        degree of freedom that is not modelled are zero)."""
        return self.q[INVERSE_MASS].reshape(3, 3)

    def fastest_rate(self) -> float:
        """The fastest rate of the dynamics that ABM4 integrates, the rotor's and the structure's
        [1/s]: the larger of the platform pitch's and the tower mode's undamped natural frequencies
        (what bounds the integrator's stable step, :data:`~discon_py.plant.integrator.ABM4_STEP_LIMIT`; the
        actuators are integrated by RK4, and the rotor's aerodynamic rate is far slower)."""
        q = self.q
        pitch = self.pitch_stiffness_at(0.0) * q[Q.inverse_mass_pitch_pitch]
        tower = q[Q.tower_stiffness] * q[Q.inverse_mass_tower_tower]
        return float(math.sqrt(max(pitch, tower, 0.0)))

    def multistep_from(self, h: float, n_steps: int) -> int:
        """The first step that :func:`~discon_py.plant.integrator.step_rest` integrates by ABM4 at step ``h``:
        :data:`~discon_py.plant.integrator.ABM4_START` where h times :meth:`fastest_rate` is within
        :data:`~discon_py.plant.integrator.ABM4_STEP_LIMIT`, else none (every step RK4)."""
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
        tau, thrust, _ = rotor_aerodynamics.aero(self.q, *self.surfaces, float(rotor_speed),
                                                 float(relative_wind), float(blade_pitch))
        return float(tau), float(thrust)

    def derivatives(self, x, v: float, u) -> np.ndarray:
        dx = np.zeros(N_STATES)
        dynamics.derivatives(self.q, *self.surfaces, np.asarray(x, dtype=float), float(v),
                             np.asarray(u, dtype=float), dx)
        return dx

    def outputs(self, x, v: float, u) -> dict[str, float]:
        y = np.zeros(N_OUTPUTS)
        dynamics.outputs(self.q, *self.surfaces, np.asarray(x, dtype=float), float(v), np.asarray(u, dtype=float),
                         y, np.zeros(N_STATES))
        return {name: float(y[k]) for name, k in Y.__members__.items()}

    def cable_moment(self, delta_lengths) -> float:
        """sum_i g_i DeltaL_i: the law's allocation model of the cables' moment
        (see :func:`~discon_py.plant.actuators.cable_moment`)."""
        d = np.zeros(ACTUATOR_CAPACITY)
        d[:len(delta_lengths)] = delta_lengths
        return float(actuators.cable_moment(self.q, d))

    @property
    def cable_lines(self) -> CableLines:
        """The cable line model of the parameters (eq:line; :mod:`discon_py.plant.mooring`)."""
        return CableLines.from_values(self.values)

    def line_state(self, pitch: float, delta_lengths=(), surge: float = 0.0) -> np.ndarray:
        """A plant state at rest with platform pitch ``pitch`` and the cables at ``delta_lengths``."""
        x = np.zeros(N_STATES)
        x[X.platform_pitch] = pitch
        x[X.cable_length_1:X.cable_length_1 + len(delta_lengths)] = delta_lengths
        return x

    def line_moment(self, pitch: float, delta_lengths=(), surge: float = 0.0) -> float:
        """The plant's cable-line pitch moment [N m] (:func:`~discon_py.plant.line_loads.cable_pitch_moment`)."""
        return float(line_loads.cable_pitch_moment(self.q, self.line_state(pitch, delta_lengths), float(surge)))

    def line_tensions(self, pitch: float, delta_lengths=(), surge: float = 0.0) -> np.ndarray:
        """T_i of every cable [N] (eq:line)."""
        x = self.line_state(pitch, delta_lengths)
        c, s = math.cos(pitch), math.sin(pitch)
        return np.array([line_loads.cable_line(self.q, i, c, s, float(surge), x[X.cable_length_1 + i])[0]
                         for i in range(int(self.q[Q.cable_count]))])

    def pitch_stiffness_at(self, pitch: float = 0.0, step: float = 1e-6) -> float:
        """The plant's total restoring stiffness -d(platform moment)/dphi at ``pitch`` with DeltaL = 0
        [N m/rad]: k_h plus the lines' (central difference)."""
        def restoring(phi):
            return self.q[Q.pitch_stiffness] * phi - self.line_moment(phi)
        return (restoring(pitch + step) - restoring(pitch - step)) / (2.0 * step)

    # -------------------------------------------------------- the rotor's tilt moment
    def tilt_moment_per_shear(self, rotor_speed: float, wind_speed: float, blade_pitch: float) -> float:
        """dM_y/ds_z [N m s] at an operating point
        (:func:`~discon_py.plant.rotor_aerodynamics.tilt_moment_per_shear`)."""
        return rotor_aerodynamics.tilt_moment_per_shear(self, rotor_speed, wind_speed, blade_pitch)

    def tilt_moment(self, rotor_speed: float, wind_speed: float, blade_pitch: float, vertical_shear):
        """M_y = (dM_y/ds_z) s_z + M_0 [N m] at an operating point for the shear ``vertical_shear``
        (:func:`~discon_py.plant.rotor_aerodynamics.tilt_moment`)."""
        return rotor_aerodynamics.tilt_moment(self, rotor_speed, wind_speed, blade_pitch, vertical_shear)

    # -------------------------------------------------------- steady states
    def equilibrium(self, wind_speed: float, vertical_shear: float = 0.0) -> Steady:
        """Steady state at a constant wind under the law's steady commands
        (:func:`~discon_py.plant.equilibrium.steady_state`)."""
        return equilibrium.steady_state(self, wind_speed, vertical_shear)

    def static_offsets(self, thrust: float, ballast_mass: float = 0.0, wind_speed: float = 0.0,
                       tilt_moment: float = 0.0) -> tuple[float, float, float]:
        """(surge, platform pitch, tower deflection) at rest under a steady thrust
        (:func:`~discon_py.plant.equilibrium.static_offsets`)."""
        return equilibrium.static_offsets(self, thrust, ballast_mass, wind_speed, tilt_moment)

    def thrust_pitch_moment(self, thrust: float) -> float:
        """The thrust's pitch moment about the pitch centre [N m]
        (:func:`~discon_py.plant.equilibrium.thrust_pitch_moment`)."""
        return equilibrium.thrust_pitch_moment(self, thrust)

    def platform_pitch_at(self, moment: float, ballast_mass: float = 0.0) -> float:
        """The platform pitch at rest [rad] under a steady thrust of pitch moment ``moment`` [N m]
        (:func:`~discon_py.plant.equilibrium.platform_pitch_at`)."""
        return equilibrium.platform_pitch_at(self, moment, ballast_mass)
