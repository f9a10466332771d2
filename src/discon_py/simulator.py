"""The built-in closed-loop simulator: plant (:mod:`discon_py.plant`) + controller + wind.

Usage
-----
>>> from discon_py import parameter_file, wind, simulator
>>> ps = parameter_file.load("params/usflowt.yaml")
>>> w = wind.for_turbine(ps, mean_speed=16.0, seed=1, duration=800.0)
>>> ts = simulator.simulate(ps, w, duration=800.0, dt_plant=0.01)
>>> ts["generator_speed"].std(), ts.window(200.0)["tower_base_moment"].max()
>>> ts.write_csv("out.csv")

Scheme
------
Fixed-step classical RK4 at ``dt_plant`` (:func:`discon_py.plant.rk4_step`);
the controller runs every ``n = dt_controller / dt_plant`` plant steps (``n``
must be a positive integer) at ``t_k = k dt_controller``, sees the plant's
state at ``t_k`` (:func:`measure`) and its commands are held over the next
``n`` plant steps (zero-order hold, no extra delay).  Row ``j`` of the output
is the state at ``t = j output_every dt_plant`` with the commands in force
from that instant (so row 0 holds the controller's first commands).

Two controller paths
--------------------
* **fast path** (``step_fn=None``): the whole loop is one Numba function
  that calls :func:`discon_py.law.step` on the packed record and a fresh state
  vector; no Python runs per step.
* **callback path** (``step_fn`` given): a Python loop calls
  ``step_fn(inputs) -> outputs`` once per controller step and advances the
  plant ``n`` steps in a compiled block between calls.  ``inputs`` is a
  float64 vector named by :data:`discon_py.signals.I` (the simulator reuses
  one buffer: copy it if you keep it), ``outputs`` anything indexable by
  :data:`discon_py.signals.O` (at least ``pitch_command``,
  ``torque_command``, ``ballast_moment``, ``cable_delta_length_1..n`` and
  ``fault``).  This is how the DISCON library is put in the loop
  (:func:`library_step_fn` over a ``discon_py.library_harness.LibraryTurbine``,
  opened by :func:`open_library_turbine`); :func:`law_step_fn` and
  :func:`controller_step_fn` build callbacks over the Numba law for
  comparison.  Both paths share the measurement, command and recording code,
  so the same controller gives bit-identical series through either.

Controller inputs written at each call: time, dt, generator and rotor speed,
measured blade pitch (the actuator's angle), measured generator torque (the
lagged torque) and electrical power, the rotor-effective wind as hub wind
speed, platform pitch and rate, nacelle pitch acceleration phi'' and
tower-top fore-aft acceleration h_t phi'' (rigid tower; phi'' from eq:ptfm at
the current state, which does not depend on the commands being replaced).  Commands taken: ``pitch_command``,
``torque_command``, ``ballast_moment`` (tau_p share, N m) and the per-cable
``cable_delta_length_i``, turned into the commanded cable moment
``sum_i g_i DeltaL_i`` (:func:`discon_py.plant.cable_moment`).

Output: :class:`TimeSeries`
---------------------------
Columns :data:`COLUMNS` (name, unit, description), named by :data:`C`;
``ts[name]`` is a column, ``ts.time``, ``ts.names``, ``ts.units``,
``ts.window(t0, t1)``, ``ts.write_csv(path)`` (first row the header
``name [unit]``), ``ts.write_meta(path)`` (JSON: metadata and column table)
and ``TimeSeries.read_csv(path)``; ``ts.meta`` records the case (parameter
source, controller name, wind, time steps, scheme, status).  A plant that
diverges (non-finite state) stops the run: the remaining rows are NaN and
``ts.meta["status"]`` says when (``ts.ok`` is False).

For studies
-----------
``simulate_case(params, mean_speed, seed, duration, ...)`` generates the
NTM wind (:func:`discon_py.wind.for_turbine`) and runs one case.  To run
many cases of one controller, build the plant once
(``Plant.from_parameters(params)``, about 15 ms) and the record once
(``params.record()``) and pass ``plant=`` and ``record=``; ``output_every``
thins the stored rows (an 800 s case at 0.01 s is 80 001 rows x 24 columns,
15 MB).  Results depend only on (parameters, wind, time steps, initial
state): they are bit-identical across processes on one machine (Numba
compiles for the host CPU, so another CPU model may round differently).
"""
from __future__ import annotations

import argparse
import math
import os
import sys
from dataclasses import dataclass, field
from enum import IntEnum
from pathlib import Path
from typing import Callable

import numpy as np
from numba import njit

from . import law, plant as plant_model
from .parameter_file import ParameterSet
from .plant import N_COMMANDS, N_STATES, Q, U, X, Plant
from .quantities import Quantity
from .signals import INPUTS, N_INPUTS, N_OUTPUTS, OUTPUTS, I, O
from .state import new_state
from .wind import WindSeries

SCHEME = "classical RK4, fixed step, controller commands held (zero-order hold)"


#: a recorded time-series column
Column = Quantity


COLUMNS: tuple[Column, ...] = (
    Column("time", "s", "simulation time"),
    Column("wind", "m/s", "rotor-effective wind speed v"),
    Column("relative_wind", "m/s", "relative wind v_r = v - h_t phi_dot"),
    Column("generator_speed", "rad/s", "generator speed omega_g = N_g omega_r"),
    Column("rotor_speed", "rad/s", "rotor speed omega_r"),
    Column("blade_pitch", "rad", "blade pitch beta (actuator output)"),
    Column("pitch_command", "rad", "collective blade pitch command"),
    Column("generator_torque", "N m", "generator torque tau_g (actuator output, high-speed shaft)"),
    Column("torque_command", "N m", "generator torque command"),
    Column("electrical_power", "W", "electrical power eta tau_g omega_g"),
    Column("aero_torque", "N m", "aerodynamic torque tau_a (low-speed shaft)"),
    Column("thrust", "N", "rotor thrust F_a"),
    Column("tip_speed_ratio", "-", "tip-speed ratio omega_r R / v_r"),
    Column("platform_pitch", "rad", "platform pitch phi, positive downwind"),
    Column("platform_pitch_rate", "rad/s", "platform pitch rate phi_dot"),
    Column("platform_pitch_acceleration", "rad/s^2", "platform pitch acceleration phi_ddot"),
    Column("tower_base_moment", "N m", "tower-base fore-aft bending moment M_yt (rigid tower, see plant)"),
    Column("ballast_moment", "N m", "ballast platform moment M_b (actuator output)"),
    Column("ballast_moment_command", "N m", "ballast moment command"),
    Column("cable_moment", "N m", "cable platform moment M_c (actuator output)"),
    Column("cable_moment_command", "N m", "cable moment commanded, sum_i g_i DeltaL_i"),
    Column("pitch_compensation", "rad", "blade pitch compensation beta_c reported by the controller"),
    Column("torque_compensation", "N m", "generator torque compensation tau_g,c reported by the controller"),
    Column("fault", "-", "controller fault code (0 healthy, see discon_py.faults)"),
)
C = IntEnum("C", {c.name: k for k, c in enumerate(COLUMNS)})
N_COLUMNS = len(COLUMNS)
_BY_NAME = {c.name: k for k, c in enumerate(COLUMNS)}


# --------------------------------------------------------------- time series
@dataclass
class TimeSeries:
    """Simulated time series: ``data[row, column]`` with :data:`COLUMNS` (see the module docstring)."""

    data: np.ndarray
    columns: tuple[Column, ...] = COLUMNS
    meta: dict = field(default_factory=dict)

    def __post_init__(self):
        self.data = np.asarray(self.data, dtype=np.float64)
        if self.data.ndim != 2 or self.data.shape[1] != len(self.columns):
            raise ValueError(f"data shaped {self.data.shape} does not match {len(self.columns)} columns")
        self._index = {c.name: k for k, c in enumerate(self.columns)}

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.data[:, self._index[name]]
        except KeyError:
            raise KeyError(f"no column {name!r}; columns: {', '.join(self.names)}") from None

    def __contains__(self, name: str) -> bool:
        return name in self._index

    def __len__(self) -> int:
        return self.data.shape[0]

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(c.name for c in self.columns)

    @property
    def units(self) -> dict[str, str]:
        return {c.name: c.unit for c in self.columns}

    @property
    def time(self) -> np.ndarray:
        return self["time"]

    @property
    def ok(self) -> bool:
        return self.meta.get("status", "ok") == "ok"

    def window(self, start: float, stop: float | None = None) -> "TimeSeries":
        """Rows with start <= time <= stop (the study discards the first 200 s this way)."""
        t = self.time
        keep = (t >= start - 1e-9) & (t <= (np.inf if stop is None else stop + 1e-9))
        return TimeSeries(self.data[keep], self.columns, dict(self.meta, window=(start, stop)))

    def header(self) -> list[str]:
        return [f"{c.name} [{c.unit}]" for c in self.columns]

    def write_csv(self, path: str | os.PathLike, comments: bool = False) -> Path:
        """CSV whose first row is the header ``name [unit]``, then one row per sample.

        ``comments=True`` puts the metadata first as ``# key: value`` lines
        (:meth:`read_csv` reads both forms); :meth:`write_meta` writes it to
        a JSON file instead."""
        path = Path(path)
        lines = []
        if comments:
            for k, v in self.meta.items():
                text = str(v).replace("\n", " ")
                lines.append(f"# {k}: {text}")
        lines.append(",".join(self.header()))
        with path.open("w") as fh:
            fh.write("\n".join(lines) + "\n")
            np.savetxt(fh, self.data, delimiter=",", fmt="%.10g")
        return path

    def write_meta(self, path: str | os.PathLike) -> Path:
        """The metadata and the column table (name, unit, description) as JSON."""
        import json
        path = Path(path)
        doc = {"meta": {k: (v if isinstance(v, (int, float, str, bool, type(None))) else str(v))
                        for k, v in self.meta.items()},
               "columns": [{"name": c.name, "unit": c.unit, "description": c.description} for c in self.columns]}
        path.write_text(json.dumps(doc, indent=1) + "\n")
        return path

    @classmethod
    def read_csv(cls, path: str | os.PathLike) -> "TimeSeries":
        """Read a file written by :meth:`write_csv` (any column set with ``name [unit]`` headers)."""
        path = Path(path)
        meta, header, skip = {}, None, 0
        with path.open() as fh:
            for line in fh:
                skip += 1
                if line.startswith("#"):
                    k, _, v = line[1:].strip().partition(": ")
                    meta[k] = v
                    continue
                header = line.strip()
                break
        if header is None:
            raise ValueError(f"{path}: no header row")
        columns = []
        for cell in header.split(","):
            cell = cell.strip()
            name, _, rest = cell.partition(" [")
            unit = rest[:-1] if rest.endswith("]") else ""
            known = COLUMNS[_BY_NAME[name]].description if name in _BY_NAME else ""
            columns.append(Column(name, unit, known))
        data = np.loadtxt(path, delimiter=",", comments=None, skiprows=skip, ndmin=2)
        return cls(data.reshape(-1, len(columns)), tuple(columns), meta)


# ---------------------------------------------------------- shared kernels
@njit(cache=True)
def _measure(q, x, t, dt_controller, v, phi_ddot, inputs):
    inputs[I.time] = t
    inputs[I.dt] = dt_controller
    inputs[I.generator_speed] = q[Q.gearbox_ratio] * x[X.rotor_speed]
    inputs[I.rotor_speed] = x[X.rotor_speed]
    inputs[I.blade_pitch] = x[X.blade_pitch]
    inputs[I.generator_torque] = x[X.generator_torque]
    inputs[I.hub_wind_speed] = v
    inputs[I.platform_pitch] = x[X.platform_pitch]
    inputs[I.platform_pitch_rate] = x[X.platform_pitch_rate]
    inputs[I.nacelle_pitch_acceleration] = phi_ddot
    inputs[I.tower_top_acceleration] = q[Q.thrust_lever] * phi_ddot
    inputs[I.generator_power] = q[Q.generator_efficiency] * x[X.generator_torque] * q[Q.gearbox_ratio] * x[X.rotor_speed]


@njit(cache=True)
def _aero_now(q, tsr, pit, coef, x, v):
    return plant_model.aero(q, tsr, pit, coef, x[X.rotor_speed], v - q[Q.thrust_lever] * x[X.platform_pitch_rate],
                            x[X.blade_pitch])


@njit(cache=True)
def measure(q, tsr, pit, coef, x, t, dt_controller, wt, wv, inv_dt, inputs):
    """Write the controller inputs (:data:`I`) for the plant state at time ``t``."""
    v = plant_model.wind_at(wt, wv, inv_dt, t)
    _, thrust, _ = _aero_now(q, tsr, pit, coef, x, v)
    _measure(q, x, t, dt_controller, v, plant_model.platform_acceleration(q, x, thrust), inputs)


@njit(cache=True)
def apply(q, outputs, u, reported):
    """Take the commands from the controller outputs (:data:`O`) into ``u``.

    ``reported`` receives (pitch_compensation, torque_compensation, fault)."""
    u[U.pitch_command] = outputs[O.pitch_command]
    u[U.torque_command] = outputs[O.torque_command]
    u[U.ballast_moment_command] = outputs[O.ballast_moment]
    m = 0.0
    for i in range(int(q[Q.cable_count])):
        m += q[Q.cable_gain + i] * outputs[O.cable_delta_length_1 + i]
    u[U.cable_moment_command] = m
    reported[0] = outputs[O.pitch_compensation]
    reported[1] = outputs[O.torque_compensation]
    reported[2] = outputs[O.fault]


@njit(cache=True)
def _record(q, x, u, t, v, tau_a, thrust, lam, phi_ddot, reported, r):
    omega_g = q[Q.gearbox_ratio] * x[X.rotor_speed]
    r[C.time] = t
    r[C.wind] = v
    r[C.relative_wind] = v - q[Q.thrust_lever] * x[X.platform_pitch_rate]
    r[C.generator_speed] = omega_g
    r[C.rotor_speed] = x[X.rotor_speed]
    r[C.blade_pitch] = x[X.blade_pitch]
    r[C.pitch_command] = u[U.pitch_command]
    r[C.generator_torque] = x[X.generator_torque]
    r[C.torque_command] = u[U.torque_command]
    r[C.electrical_power] = q[Q.generator_efficiency] * x[X.generator_torque] * omega_g
    r[C.aero_torque] = tau_a
    r[C.thrust] = thrust
    r[C.tip_speed_ratio] = lam
    r[C.platform_pitch] = x[X.platform_pitch]
    r[C.platform_pitch_rate] = x[X.platform_pitch_rate]
    r[C.platform_pitch_acceleration] = phi_ddot
    r[C.tower_base_moment] = plant_model.tower_base_moment(q, x, thrust, phi_ddot)
    r[C.ballast_moment] = x[X.ballast_moment]
    r[C.ballast_moment_command] = u[U.ballast_moment_command]
    r[C.cable_moment] = x[X.cable_moment]
    r[C.cable_moment_command] = u[U.cable_moment_command]
    r[C.pitch_compensation] = reported[0]
    r[C.torque_compensation] = reported[1]
    r[C.fault] = reported[2]


@njit(cache=True)
def _finite(x):
    for i in range(x.size):
        if not math.isfinite(x[i]):
            return False
    return True


@njit(cache=True)
def _plant_step(q, tsr, pit, coef, wt, wv, inv_dt, x, u, reported, k, h, output_every, out, work,
                v, tau_a, thrust, lam):
    """Record row (if due) and advance one RK4 step, given the aerodynamics at the current state."""
    t = k * h
    phi_ddot = plant_model.rates(q, x, u, tau_a, thrust, work[0])  # RK4 stage 1
    if k % output_every == 0:
        _record(q, x, u, t, v, tau_a, thrust, lam, phi_ddot, reported, out[k // output_every])
    plant_model.rk4_rest(q, tsr, pit, coef, x, t, h, wt, wv, inv_dt, u, work)


@njit(cache=True)
def advance(q, tsr, pit, coef, wt, wv, inv_dt, x, u, reported, k0, k1, h, output_every, out, work):
    """Plant steps k0 .. k1-1 (t = k h) with commands held, recording rows at k % output_every == 0.

    Returns the number of the step at which the state became non-finite, or -1."""
    for k in range(k0, k1):
        v = plant_model.wind_at(wt, wv, inv_dt, k * h)
        tau_a, thrust, lam = _aero_now(q, tsr, pit, coef, x, v)
        _plant_step(q, tsr, pit, coef, wt, wv, inv_dt, x, u, reported, k, h, output_every, out, work,
                    v, tau_a, thrust, lam)
        if not _finite(x):
            return k + 1
    return -1


@njit(cache=True)
def record_final(q, tsr, pit, coef, wt, wv, inv_dt, x, u, reported, k, h, output_every, out, work):
    """Record the row of the last instant (no step follows)."""
    if k % output_every == 0:
        t = k * h
        v = plant_model.wind_at(wt, wv, inv_dt, t)
        tau_a, thrust, lam = _aero_now(q, tsr, pit, coef, x, v)
        phi_ddot = plant_model.rates(q, x, u, tau_a, thrust, work[0])
        _record(q, x, u, t, v, tau_a, thrust, lam, phi_ddot, reported, out[k // output_every])


@njit(cache=True)
def _run_law(record, cstate, q, tsr, pit, coef, wt, wv, inv_dt, x, u, n_steps, n_sub, h, output_every,
             out, inputs, outputs, reported, work):
    """Fast path: the whole closed loop with discon_py.law.step (see the module docstring)."""
    dt_c = n_sub * h
    for k in range(n_steps):
        t = k * h
        v = plant_model.wind_at(wt, wv, inv_dt, t)
        tau_a, thrust, lam = _aero_now(q, tsr, pit, coef, x, v)
        if k % n_sub == 0:
            _measure(q, x, t, dt_c, v, plant_model.platform_acceleration(q, x, thrust), inputs)
            law.step(record, cstate, inputs, outputs)
            apply(q, outputs, u, reported)
        _plant_step(q, tsr, pit, coef, wt, wv, inv_dt, x, u, reported, k, h, output_every, out, work,
                    v, tau_a, thrust, lam)
        if not _finite(x):
            return k + 1
    if n_steps % n_sub == 0:
        measure(q, tsr, pit, coef, x, n_steps * h, dt_c, wt, wv, inv_dt, inputs)
        law.step(record, cstate, inputs, outputs)
        apply(q, outputs, u, reported)
    record_final(q, tsr, pit, coef, wt, wv, inv_dt, x, u, reported, n_steps, h, output_every, out, work)
    return -1


# ------------------------------------------------------------- callbacks
def law_step_fn(params: ParameterSet | np.ndarray) -> Callable[[np.ndarray], np.ndarray]:
    """A ``step_fn`` calling the compiled law from Python once per step (fresh state)."""
    record = params.record() if isinstance(params, ParameterSet) else np.asarray(params, dtype=np.float64)
    state = new_state()
    outputs = np.zeros(N_OUTPUTS)

    def step_fn(inputs):
        law.step(record, state, inputs, outputs)
        return outputs

    step_fn.state = state
    return step_fn


def controller_step_fn(controller) -> Callable[[np.ndarray], np.ndarray]:
    """A ``step_fn`` over :meth:`discon_py.controller.Controller.step` (named signals, dict out).

    The slow, pure-Python-per-step reference path (one dict in, one dict out)."""
    names = [s.name for s in INPUTS]
    out_names = [s.name for s in OUTPUTS]
    outputs = np.zeros(N_OUTPUTS)

    def step_fn(inputs):
        result = controller.step(**{n: float(inputs[k]) for k, n in enumerate(names)})
        for k, n in enumerate(out_names):
            value = result[n]
            outputs[k] = float(value) if value is not None else -1.0
        outputs[O.fault] = int(result["fault"])
        return outputs

    return step_fn


def library_step_fn(turbine, params: ParameterSet) -> Callable[[np.ndarray], np.ndarray]:
    """A ``step_fn`` over a :class:`discon_py.library_harness.LibraryTurbine` (the built DISCON library).

    The named inputs go to their avrSWAP records (float32); the commands come
    back from the records the library writes: pitch, torque, the per-cable
    DeltaL and the ballast column forces F_i, turned back into the ballast
    moment ``M_b = -sum_i F_i x_i`` (x_i = r cos a_i the column's downwind arm,
    the inverse of :mod:`discon_py.ballast`'s least-norm allocation).  The
    fault column receives aviFAIL.  The library reports no compensation terms
    (those columns stay 0)."""
    names = [s.name for s in INPUTS]
    v = params.values
    n_cables = int(v["cable_count"])
    n_columns = int(v["ballast_columns"])
    arms = [v["ballast_column_radius"] * math.cos(v["ballast_first_azimuth"] + 2.0 * math.pi * i / n_columns)
            for i in range(n_columns)]
    outputs = np.zeros(N_OUTPUTS)

    def step_fn(inputs):
        out = turbine.step(**{n: float(inputs[k]) for k, n in enumerate(names)})
        outputs[O.pitch_command] = out["pitch_command"]
        outputs[O.torque_command] = out["torque_command"]
        for i in range(n_cables):
            outputs[O.cable_delta_length_1 + i] = out.get(f"cable_delta_length_{i + 1}", 0.0)
        outputs[O.ballast_moment] = -sum(out.get(f"ballast_force_{i + 1}", 0.0) * arms[i] for i in range(n_columns))
        outputs[O.fault] = out["fail"]
        return outputs

    return step_fn


def open_library_turbine(params: ParameterSet, workdir: str | os.PathLike, library=None):
    """Write ``params`` to ``workdir/params.yaml`` and open a LibraryTurbine on the built library for it."""
    from .library_harness import Library, LibraryTurbine
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    path = workdir / "params.yaml"
    params.write(path, header="written by discon_py.simulator for the DISCON library in the loop")
    return LibraryTurbine(library if library is not None else Library(), path, workdir / "sim")


# -------------------------------------------------------------- simulate
def _steps(duration: float, dt_plant: float, dt_controller: float) -> tuple[int, int]:
    if not (dt_plant > 0.0 and math.isfinite(dt_plant)):
        raise ValueError(f"dt_plant must be positive, found {dt_plant!r}")
    if not (duration > 0.0 and math.isfinite(duration)):
        raise ValueError(f"duration must be positive, found {duration!r}")
    n_sub = int(round(dt_controller / dt_plant))
    if n_sub < 1 or abs(n_sub * dt_plant - dt_controller) > 1e-9 * dt_controller:
        raise ValueError(f"dt_controller ({dt_controller!r} s) must be a positive integer multiple of "
                         f"dt_plant ({dt_plant!r} s)")
    n_steps = int(round(duration / dt_plant))
    if abs(n_steps * dt_plant - duration) > 1e-6 * dt_plant:
        raise ValueError(f"duration ({duration!r} s) must be a multiple of dt_plant ({dt_plant!r} s)")
    return n_steps, n_sub


def initial_state(plant: Plant, wind: WindSeries, initial=None) -> np.ndarray:
    """Initial plant state: ``None`` = the steady state at the wind's mean speed
    (:meth:`Plant.equilibrium`), a :class:`~discon_py.plant.Steady`, or a state vector."""
    if initial is None:
        return plant.equilibrium(float(wind.mean_speed)).state()
    if isinstance(initial, plant_model.Steady):
        return initial.state()
    x0 = np.array(initial, dtype=np.float64)
    if x0.shape != (N_STATES,):
        raise ValueError(f"initial state must have {N_STATES} values ({', '.join(X.__members__)})")
    return x0


def simulate(params: ParameterSet, wind: WindSeries, duration: float, dt_plant: float = 0.01,
             dt_controller: float | None = None, *, step_fn: Callable | None = None, initial=None,
             output_every: int = 1, plant: Plant | None = None, controller_name: str = "",
             record: np.ndarray | None = None) -> TimeSeries:
    """Run one closed-loop case and return its :class:`TimeSeries`.

    ``params``: the (already resolved) controller and turbine parameters;
    ``wind``: rotor-effective wind (:mod:`discon_py.wind`); ``dt_controller``
    defaults to ``dt_plant``; ``step_fn=None`` runs the Numba law in the
    compiled loop, otherwise ``step_fn(inputs) -> outputs`` is called from
    Python every controller step; ``initial``: see :func:`initial_state`;
    ``output_every``: record every n-th plant step; ``plant``: a prebuilt
    :class:`~discon_py.plant.Plant` (saves rebuilding the spline surfaces in
    studies); ``record``: a packed parameter record to use instead of
    ``params.record()`` (fast path only).
    """
    dt_controller = dt_plant if dt_controller is None else float(dt_controller)
    n_steps, n_sub = _steps(float(duration), float(dt_plant), dt_controller)
    output_every = int(output_every)
    if output_every < 1:
        raise ValueError("output_every must be >= 1")
    plant = plant if plant is not None else Plant.from_parameters(params)
    x = initial_state(plant, wind, initial)
    u = np.zeros(N_COMMANDS)
    u[U.pitch_command] = x[X.blade_pitch]
    u[U.torque_command] = x[X.generator_torque]
    n_rows = n_steps // output_every + 1
    out = np.full((n_rows, N_COLUMNS), np.nan)
    inputs = np.zeros(N_INPUTS)
    reported = np.zeros(3)
    work = np.zeros((5, N_STATES))
    h = float(dt_plant)
    surf = plant.surfaces
    wt, wv = wind.time, wind.speed
    inv_dt = plant_model.uniform_inverse_step(wt)
    if step_fn is None:
        rec = params.record() if record is None else np.ascontiguousarray(record, dtype=np.float64)
        outputs = np.zeros(N_OUTPUTS)
        bad = _run_law(rec, new_state(), plant.q, *surf, wt, wv, inv_dt, x, u, n_steps, n_sub, h, output_every,
                       out, inputs, outputs, reported, work)
        path = "numba law (compiled loop)"
    else:
        bad = -1
        dt_c = n_sub * h
        for k in range(0, n_steps, n_sub):
            measure(plant.q, *surf, x, k * h, dt_c, wt, wv, inv_dt, inputs)
            apply(plant.q, np.asarray(step_fn(inputs), dtype=np.float64), u, reported)
            bad = advance(plant.q, *surf, wt, wv, inv_dt, x, u, reported, k, min(k + n_sub, n_steps), h,
                          output_every, out, work)
            if bad >= 0:
                break
        if bad < 0:
            if n_steps % n_sub == 0:
                measure(plant.q, *surf, x, n_steps * h, dt_c, wt, wv, inv_dt, inputs)
                apply(plant.q, np.asarray(step_fn(inputs), dtype=np.float64), u, reported)
            record_final(plant.q, *surf, wt, wv, inv_dt, x, u, reported, n_steps, h, output_every, out, work)
        path = "callback step_fn (Python loop)"
    status = "ok" if bad < 0 else f"diverged: non-finite plant state at t = {bad * h:.6g} s"
    meta = {
        "parameters": params.source if isinstance(params, ParameterSet) else "",
        "controller": controller_name,
        "controller_path": path,
        "wind": wind.description,
        "wind_mean_speed": float(wind.mean_speed),
        "wind_seed": wind.seed,
        "duration": float(duration),
        "dt_plant": h,
        "dt_controller": dt_controller,
        "output_every": output_every,
        "scheme": SCHEME,
        "status": status,
    }
    return TimeSeries(out, COLUMNS, meta)


def simulate_case(params: ParameterSet, mean_speed: float, seed: int, duration: float = 800.0,
                  dt_plant: float = 0.01, dt_controller: float | None = None, turbulence_class: str = "B",
                  wind_dt: float = 0.05, **kw) -> TimeSeries:
    """One turbulent case: :func:`discon_py.wind.for_turbine` wind, then :func:`simulate`."""
    from .wind import for_turbine
    w = for_turbine(params, mean_speed, seed, duration, dt=wind_dt, turbulence_class=turbulence_class)
    ts = simulate(params, w, duration, dt_plant, dt_controller, **kw)
    ts.meta["turbulence_class"] = turbulence_class
    return ts


# -------------------------------------------------------------------- CLI
def summary(ts: TimeSeries, params: ParameterSet) -> str:
    """A few lines describing a run (printed by ``discon-py sim``)."""
    rated = params["rated_rotor_speed"] * params["gearbox_ratio"]
    g = ts["generator_speed"]
    lines = [
        f"status              {ts.meta.get('status')}",
        f"rows                {len(ts)} ({ts.time[0]:g} to {ts.time[-1]:g} s)",
        f"wind                mean {np.nanmean(ts['wind']):.3f} m/s, std {np.nanstd(ts['wind']):.3f} m/s",
        f"generator speed     mean {np.nanmean(g) / rated:.4f}, std {np.nanstd(g) / rated:.4f}, "
        f"max {np.nanmax(g) / rated:.4f} x rated",
        f"electrical power    mean {np.nanmean(ts['electrical_power']) / 1e6:.3f} MW",
        f"blade pitch         mean {math.degrees(np.nanmean(ts['blade_pitch'])):.3f} deg",
        f"platform pitch      mean {math.degrees(np.nanmean(ts['platform_pitch'])):.3f} deg, "
        f"std {math.degrees(np.nanstd(ts['platform_pitch'])):.3f} deg",
        f"tower-base moment   mean {np.nanmean(ts['tower_base_moment']) / 1e6:.1f} MN m, "
        f"max {np.nanmax(ts['tower_base_moment']) / 1e6:.1f} MN m",
        f"faults              {int(np.count_nonzero(np.nan_to_num(ts['fault'])))} controller steps with a fault code",
    ]
    return "\n".join(lines)


def cli_sim(args: argparse.Namespace) -> int:
    """``discon-py sim PARAMS.yaml --wind 16 --seed 1 --duration 800 --controller NAME -o OUT.csv``."""
    from . import controller_variants, parameter_file, wind as wind_module

    ps = parameter_file.load(args.params)
    name = getattr(args, "controller", "as-is") or "as-is"
    try:
        controller_variants.lookup(name)
    except ValueError as e:
        print(f"discon-py: error: {e}", file=sys.stderr)
        return 2
    resolved = controller_variants.resolve(ps, name)
    duration = float(args.duration)
    dt_plant = float(getattr(args, "dt", None) or 0.01)
    dt_controller = getattr(args, "dt_controller", None)
    turbulence_class = getattr(args, "turbulence_class", "B") or "B"
    wind_file = getattr(args, "wind_file", None)
    if wind_file:
        w = wind_module.read_wind_file(wind_file)
    elif getattr(args, "steady", False):
        w = wind_module.steady(float(args.wind), duration)
    else:
        w = wind_module.for_turbine(resolved, float(args.wind), int(args.seed), duration,
                                    turbulence_class=turbulence_class)
    step_fn = None
    turbine = None
    scratch = None
    if getattr(args, "library", False):
        import tempfile
        scratch = tempfile.TemporaryDirectory(prefix="discon_py_sim_")
        turbine = open_library_turbine(resolved, scratch.name)
        step_fn = library_step_fn(turbine, resolved)
    try:
        ts = simulate(resolved, w, duration, dt_plant, dt_controller, step_fn=step_fn,
                      output_every=int(getattr(args, "output_every", 1) or 1), controller_name=name)
    finally:
        if turbine is not None:
            turbine.close()
            scratch.cleanup()
    if turbine is not None:
        ts.meta["controller_path"] = f"DISCON library {turbine.library.path} (Python loop)"
    if not wind_file:
        ts.meta["turbulence_class"] = turbulence_class
    path = ts.write_csv(args.output)
    meta = ts.write_meta(Path(args.output).with_suffix(".json"))
    print(f"wrote {path} ({len(ts)} rows x {len(ts.columns)} columns) and {meta}")
    print(summary(ts, resolved))
    return 0 if ts.ok else 1
