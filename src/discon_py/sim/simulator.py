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
Fixed step ``dt_plant`` (:func:`discon_py.plant.integrator.step_rest`): the rotor and structure by the
fourth-order Adams-Bashforth-Moulton predictor-corrector (two aerodynamic evaluations a step), the
actuators by RK4, after three RK4 steps of everything, or RK4 throughout where ``dt_plant`` is too
coarse for ABM4; the controller runs every ``n = dt_controller / dt_plant`` plant steps (``n``
must be a positive integer) at ``t_k = k dt_controller``, sees the plant's
state at ``t_k`` (:func:`measure`) and its commands are held over the next
``n`` plant steps (zero-order hold, no extra delay).  Row ``j`` of the output
is the state at ``t = j output_every dt_plant`` with the commands in force
from that instant (so row 0 holds the controller's first commands).

Two controller paths
--------------------
* **fast path** (``step_fn=None``): the whole loop is one Numba function
  that calls :func:`discon_py.law.step.step` on the packed record and a fresh state
  vector; no Python runs per step.
* **callback path** (``step_fn`` given): a Python loop calls
  ``step_fn(inputs) -> outputs`` once per controller step and advances the
  plant ``n`` steps in a compiled block between calls.  ``inputs`` is a
  float64 vector named by :data:`discon_py.law.signals.I` (the simulator reuses
  one buffer: copy it if you keep it), ``outputs`` anything indexable by
  :data:`discon_py.law.signals.O` (at least ``pitch_command``,
  ``torque_command``, ``ballast_moment``, ``cable_delta_length_1..n`` and
  ``fault``).  This is how the DISCON library is put in the loop
  (:func:`library_step_fn` over a ``discon_py.harness.library.LibraryTurbine``,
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
``cable_delta_length_i`` (the length commands of the plant's cable winches; the
``cable_moment_command`` column is the law's model of their moment, ``sum_i g_i DeltaL_i``,
:func:`discon_py.plant.actuators.cable_moment`, and ``cable_moment`` what the lines deliver).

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
NTM wind (:func:`discon_py.sim.wind.for_turbine`) and runs one case.  To run
many cases of one controller, build the plant once
(``Plant.from_parameters(params)``, about 15 ms) and the record once
(``params.record()``) and pass ``plant=`` and ``record=``; ``output_every``
thins the stored rows (an 800 s case at 0.01 s is 80 001 rows x 27 columns,
15 MB).  Results depend only on (parameters, wind, time steps, initial
state): they are bit-identical across processes on one machine (Numba
compiles for the host CPU, so another CPU model may round differently).
"""
from __future__ import annotations

import math
from typing import Callable

import numpy as np
from numba import njit

from ..law import step as law
from ..law.signals import N_INPUTS, N_OUTPUTS, I, O
from ..law.state import new_state
from ..params.declarations import ACTUATOR_CAPACITY
from ..params.parameter_file import ParameterSet
from ..plant import (actuators, dynamics, equilibrium, integrator, line_loads, rigid_platform, rotor_aerodynamics,
                     sampling, tower_mode, waves as wave_model)
from ..plant.layout import N_COMMANDS, N_STATES, Q, U, X
from ..plant.model import Plant
from ..plant.waves import WaveSeries
from .timeseries import COLUMNS, N_COLUMNS, C, TimeSeries
from .wind import WindSeries

SCHEMES = ("rotor and structure by fourth-order Adams-Bashforth-Moulton (PECE), actuators by classical RK4 "
           "(everything by RK4 for the first 3 steps), fixed step, controller commands held (zero-order hold)",
           "classical RK4, fixed step, controller commands held (zero-order hold)")


# ---------------------------------------------------------- shared kernels
@njit(cache=True, error_model="numpy")
def _measure(q, x, t, dt_controller, v, surge_ddot, phi_ddot, d_ddot, inputs):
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
    inputs[I.tower_top_acceleration] = surge_ddot + q[Q.thrust_lever] * phi_ddot + d_ddot
    inputs[I.generator_power] = q[Q.generator_efficiency] * x[X.generator_torque] * q[Q.gearbox_ratio] * x[X.rotor_speed]


@njit(cache=True, error_model="numpy")
def _aero_now(q, tsr, pit, coef, x, v):
    return rotor_aerodynamics.aero(q, tsr, pit, coef, x[X.rotor_speed], rotor_aerodynamics.relative_wind(q, x, v),
                                   x[X.blade_pitch])


@njit(cache=True, error_model="numpy")
def measure(q, tsr, pit, coef, x, u, t, dt_controller, wt, wv, inv_dt, inputs):
    """Write the controller inputs (:data:`I`) for the plant state at time ``t`` (the external loads
    of the step from ``t`` already in ``u``)."""
    v = sampling.wind_at(wt, wv, inv_dt, t)
    _, thrust, _ = _aero_now(q, tsr, pit, coef, x, v)
    surge_ddot, phi_ddot, d_ddot = rigid_platform.structure_accelerations(q, x, thrust, u[U.wave_surge_force],
                                                                          u[U.wave_pitch_moment], v,
                                                                          u[U.rotor_tilt_moment])
    _measure(q, x, t, dt_controller, v, surge_ddot, phi_ddot, d_ddot, inputs)


@njit(cache=True, error_model="numpy")
def apply(q, outputs, u, reported):
    """Take the commands from the controller outputs (:data:`O`) into ``u``.

    ``reported`` receives (pitch_compensation, torque_compensation, fault)."""
    u[U.pitch_command] = outputs[O.pitch_command]
    u[U.torque_command] = outputs[O.torque_command]
    u[U.ballast_moment_command] = outputs[O.ballast_moment]
    n = int(q[Q.cable_count])
    for i in range(ACTUATOR_CAPACITY):
        u[U.cable_length_command_1 + i] = outputs[O.cable_delta_length_1 + i] if i < n else 0.0
    reported[0] = outputs[O.pitch_compensation]
    reported[1] = outputs[O.torque_compensation]
    reported[2] = outputs[O.fault]


@njit(cache=True, error_model="numpy")
def _record(q, x, u, t, v, tau_a, thrust, lam, dx, reported, r):
    omega_g = q[Q.gearbox_ratio] * x[X.rotor_speed]
    r[C.time] = t
    r[C.wind] = v
    r[C.relative_wind] = rotor_aerodynamics.relative_wind(q, x, v)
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
    r[C.platform_pitch_acceleration] = dx[X.platform_pitch_rate]
    r[C.platform_surge] = x[X.platform_surge]
    r[C.tower_deflection] = x[X.tower_deflection]
    r[C.tower_base_moment] = tower_mode.tower_base_moment(q, x, thrust, dx, v, u[U.rotor_tilt_moment])
    r[C.wave_surge_force] = u[U.wave_surge_force]
    r[C.wave_pitch_moment] = u[U.wave_pitch_moment]
    r[C.rotor_tilt_moment] = u[U.rotor_tilt_moment]
    r[C.ballast_moment] = actuators.ballast_moment(q, x)
    r[C.ballast_moment_command] = u[U.ballast_moment_command]
    r[C.cable_moment], r[C.cable_tension_min], r[C.cable_tension_max] = line_loads.cable_record(q, x)
    m = 0.0
    for i in range(int(q[Q.cable_count])):
        m += q[Q.cable_gain + i] * u[U.cable_length_command_1 + i]
    r[C.cable_moment_command] = m
    r[C.pitch_compensation] = reported[0]
    r[C.torque_compensation] = reported[1]
    r[C.fault] = reported[2]
    r[C.ballast_mass] = x[X.ballast_mass]


@njit(cache=True, inline="always", error_model="numpy")
def external_loads(load_time, loads, load_inv_dt, k, h, u):
    """Put the external loads at t = k h in ``u``: the wave excitation and the rotor's tilt moment, the
    columns of ``loads`` (:func:`load_series`; none: a one-sample series, left at 0)."""
    if load_time.size < 2:
        return
    u[U.wave_surge_force] = sampling.wind_at(load_time, loads[:, 0], load_inv_dt, k * h)
    u[U.wave_pitch_moment] = sampling.wind_at(load_time, loads[:, 1], load_inv_dt, k * h)
    u[U.rotor_tilt_moment] = sampling.wind_at(load_time, loads[:, 2], load_inv_dt, k * h)


@njit(cache=True, error_model="numpy")
def _finite(x):
    """Every state finite: their sum is (a NaN or an infinity anywhere makes it non-finite; finite states
    of the plant are far below the 1e308 at which the sum itself could overflow)."""
    total = 0.0
    for i in range(x.size):
        total += x[i]
    return math.isfinite(total)


@njit(cache=True, error_model="numpy")
def _plant_step(q, tsr, pit, coef, wt, wv, inv_dt, load_t, load_f, load_inv_dt, x, u, reported, k, h,
                multistep_from, output_every, out, work, v, tau_a, thrust, lam):
    """Record row (if due) and advance one plant step (:func:`~discon_py.plant.integrator.step_rest`),
    given the aerodynamics at the current state and the rotor's and structure's rates
    (:func:`~discon_py.plant.dynamics.body_rates`) in ``work[0]``; leaves the loads of t + h in ``u``."""
    t = k * h
    actuators.command_rates(q, x, u, work[0])  # the derivative at x, under the commands now in force
    if k % output_every == 0:
        _record(q, x, u, t, v, tau_a, thrust, lam, work[0], reported, out[k // output_every])
    external_loads(load_t, load_f, load_inv_dt, k + 1, h, u)
    integrator.step_rest(q, tsr, pit, coef, x, t, k, h, multistep_from, wt, wv, inv_dt, u, work)


@njit(cache=True, error_model="numpy")
def advance(q, tsr, pit, coef, wt, wv, inv_dt, load_t, load_f, load_inv_dt, x, u, reported, k0, k1, h,
            multistep_from, output_every, out, work):
    """Plant steps k0 .. k1-1 (t = k h) with commands held, recording rows at k % output_every == 0
    (``u`` holds the loads of t = k0 h; ``work`` the integrator's history of the steps before k0).

    Returns the number of the step at which the state became non-finite, or -1."""
    for k in range(k0, k1):
        v = sampling.wind_at(wt, wv, inv_dt, k * h)
        tau_a, thrust, lam = _aero_now(q, tsr, pit, coef, x, v)
        dynamics.body_rates(q, x, u, v, tau_a, thrust, work[0])
        _plant_step(q, tsr, pit, coef, wt, wv, inv_dt, load_t, load_f, load_inv_dt, x, u, reported, k, h,
                    multistep_from, output_every, out, work, v, tau_a, thrust, lam)
        if not _finite(x):
            return k + 1
    return -1


@njit(cache=True, error_model="numpy")
def record_final(q, tsr, pit, coef, wt, wv, inv_dt, load_t, load_f, load_inv_dt, x, u, reported, k, h,
                 output_every, out, work):
    """Record the row of the last instant (no step follows)."""
    if k % output_every == 0:
        t = k * h
        v = sampling.wind_at(wt, wv, inv_dt, t)
        tau_a, thrust, lam = _aero_now(q, tsr, pit, coef, x, v)
        dynamics.rates(q, x, u, v, tau_a, thrust, work[0])
        _record(q, x, u, t, v, tau_a, thrust, lam, work[0], reported, out[k // output_every])


@njit(cache=True, error_model="numpy")
def _run_law(record, cstate, q, tsr, pit, coef, wt, wv, inv_dt, load_t, load_f, load_inv_dt, x, u, n_steps,
             n_sub, h, multistep_from, output_every, out, inputs, outputs, reported, work):
    """Fast path: the whole closed loop with discon_py.law.step.step (see the module docstring).

    The rotor's and structure's rates at the current state do not depend on the commands: computed
    once, they give the controller its accelerations and the step its derivative at the start."""
    dt_c = n_sub * h
    k1 = work[0]
    external_loads(load_t, load_f, load_inv_dt, 0, h, u)  # each step leaves the next one's
    for k in range(n_steps):
        t = k * h
        v = sampling.wind_at(wt, wv, inv_dt, t)
        tau_a, thrust, lam = _aero_now(q, tsr, pit, coef, x, v)
        dynamics.body_rates(q, x, u, v, tau_a, thrust, k1)
        if k % n_sub == 0:
            _measure(q, x, t, dt_c, v, k1[X.platform_surge_rate], k1[X.platform_pitch_rate],
                     k1[X.tower_deflection_rate], inputs)
            law.step(record, cstate, inputs, outputs)
            apply(q, outputs, u, reported)
        _plant_step(q, tsr, pit, coef, wt, wv, inv_dt, load_t, load_f, load_inv_dt, x, u, reported, k, h,
                    multistep_from, output_every, out, work, v, tau_a, thrust, lam)
        if not _finite(x):
            return k + 1
    if n_steps % n_sub == 0:
        measure(q, tsr, pit, coef, x, u, n_steps * h, dt_c, wt, wv, inv_dt, inputs)
        law.step(record, cstate, inputs, outputs)
        apply(q, outputs, u, reported)
    record_final(q, tsr, pit, coef, wt, wv, inv_dt, load_t, load_f, load_inv_dt, x, u, reported, n_steps, h,
                 output_every, out, work)
    return -1


# -------------------------------------------------------------- simulate
def rotor_tilt_moment(plant: Plant, wind: WindSeries, initial: np.ndarray | None = None) -> np.ndarray | None:
    """The rotor's tilt moment M_y = (dM_y/ds_z) s_z(t) + M_0 [N m] at the wind's times
    (:mod:`discon_py.plant.rotor_aerodynamics`, "The rotor's tilt moment"), dM_y/ds_z at the wind's mean
    speed and the rotor speed and blade pitch of the state ``initial`` (:meth:`Plant.tilt_moment`; None:
    of the steady state at the mean speed); None when the parameters model no tilt moment."""
    v = plant.values
    m_0 = float(v.get("rotor_tilt_moment", 0.0))
    shear = np.asarray(wind.vertical_shear, dtype=np.float64)
    if v.get("shear_moment_radius", 0.0) == 0.0 or not np.any(shear):
        return None if m_0 == 0.0 else np.full(wind.time.shape, m_0)
    if initial is None:
        steady = plant.equilibrium(float(wind.mean_speed))
        omega, beta = steady.rotor_speed, steady.blade_pitch
    else:
        omega, beta = float(initial[X.rotor_speed]), float(initial[X.blade_pitch])
    return plant.tilt_moment(omega, float(wind.mean_speed), beta, shear)


def load_series(waves: WaveSeries | None, tilt_time: np.ndarray, tilt: np.ndarray | None) -> tuple:
    """(times, loads shaped (n, 3), inverse step) of :func:`external_loads`: the wave excitation (surge
    force, pitch moment) and the rotor's tilt moment given at ``tilt_time``, each piecewise linear on its
    own times, so both are kept exactly on the union of the two time axes (the waves' alone when the
    tilt moment is constant, ``tilt_time`` in still water: then uniform, and the lookup O(1)); one sample
    of zeros when there is neither."""
    if waves is None and tilt is None:
        return np.zeros(1), np.zeros((1, 3)), 0.0
    if waves is None:
        t = np.ascontiguousarray(tilt_time, dtype=np.float64)
    elif tilt is None or np.ptp(tilt) == 0.0:
        t = np.ascontiguousarray(waves.time, dtype=np.float64)
    else:
        t = np.union1d(waves.time, tilt_time)
    loads = np.zeros((t.size, 3))
    if waves is not None:
        loads[:, 0] = np.interp(t, waves.time, waves.loads[:, 0])
        loads[:, 1] = np.interp(t, waves.time, waves.loads[:, 1])
    if tilt is not None:
        loads[:, 2] = np.interp(t, tilt_time, tilt)
    return t, loads, sampling.uniform_inverse_step(t) if t.size > 1 else 0.0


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
    """Initial plant state: ``None`` = the steady state at the wind's mean speed and mean vertical shear
    (:meth:`Plant.equilibrium`), a :class:`~discon_py.plant.equilibrium.Steady`, or a state vector."""
    if initial is None:
        return plant.equilibrium(float(wind.mean_speed), float(np.mean(wind.vertical_shear))).state()
    if isinstance(initial, equilibrium.Steady):
        return initial.state()
    x0 = np.array(initial, dtype=np.float64)
    if x0.shape != (N_STATES,):
        raise ValueError(f"initial state must have {N_STATES} values ({', '.join(X.__members__)})")
    return x0


def simulate(params: ParameterSet, wind: WindSeries, duration: float, dt_plant: float = 0.01,
             dt_controller: float | None = None, *, step_fn: Callable | None = None, initial=None,
             output_every: int = 1, plant: Plant | None = None, controller_name: str = "",
             record: np.ndarray | None = None, waves: WaveSeries | None | str = "parameters") -> TimeSeries:
    """Run one closed-loop case and return its :class:`TimeSeries`.

    ``params``: the (already resolved) controller and turbine parameters;
    ``wind``: rotor-effective wind (:mod:`discon_py.sim.wind`); ``dt_controller``
    defaults to ``dt_plant``; ``step_fn=None`` runs the Numba law in the
    compiled loop, otherwise ``step_fn(inputs) -> outputs`` is called from
    Python every controller step; ``initial``: see :func:`initial_state`;
    ``output_every``: record every n-th plant step; ``plant``: a prebuilt
    :class:`~discon_py.plant.model.Plant` (saves rebuilding the spline surfaces in
    studies); ``record``: a packed parameter record to use instead of
    ``params.record()`` (fast path only); ``waves``: the wave excitation
    (:class:`~discon_py.plant.waves.WaveSeries`), ``None`` for still water, or ``"parameters"``
    (the default): the parameters' sea state for the wind's seed
    (:func:`discon_py.plant.waves.for_turbine`, still water when platform.wave_height is 0).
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
    work = integrator.new_work()
    h = float(dt_plant)
    multistep_from = plant.multistep_from(h, n_steps)
    surf = plant.surfaces
    wt, wv = wind.time, wind.speed
    inv_dt = sampling.uniform_inverse_step(wt)
    if isinstance(waves, str):
        if waves != "parameters":
            raise ValueError(f"waves must be a WaveSeries, None or 'parameters', found {waves!r}")
        waves = wave_model.for_turbine(params, 0 if wind.seed is None else int(wind.seed), float(duration))
    load_args = load_series(waves, wt, rotor_tilt_moment(plant, wind, x))
    if step_fn is None:
        rec = params.record() if record is None else np.ascontiguousarray(record, dtype=np.float64)
        outputs = np.zeros(N_OUTPUTS)
        bad = _run_law(rec, new_state(), plant.q, *surf, wt, wv, inv_dt, *load_args, x, u, n_steps, n_sub, h,
                       multistep_from, output_every, out, inputs, outputs, reported, work)
        path = "numba law (compiled loop)"
    else:
        bad = -1
        dt_c = n_sub * h
        external_loads(*load_args, 0, h, u)  # each step leaves the next one's
        for k in range(0, n_steps, n_sub):
            measure(plant.q, *surf, x, u, k * h, dt_c, wt, wv, inv_dt, inputs)
            apply(plant.q, np.asarray(step_fn(inputs), dtype=np.float64), u, reported)
            bad = advance(plant.q, *surf, wt, wv, inv_dt, *load_args, x, u, reported, k, min(k + n_sub, n_steps), h,
                          multistep_from, output_every, out, work)
            if bad >= 0:
                break
        if bad < 0:
            if n_steps % n_sub == 0:
                measure(plant.q, *surf, x, u, n_steps * h, dt_c, wt, wv, inv_dt, inputs)
                apply(plant.q, np.asarray(step_fn(inputs), dtype=np.float64), u, reported)
            record_final(plant.q, *surf, wt, wv, inv_dt, *load_args, x, u, reported, n_steps, h, output_every, out,
                         work)
        path = "callback step_fn (Python loop)"
    status = "ok" if bad < 0 else f"diverged: non-finite plant state at t = {bad * h:.6g} s"
    meta = {
        "parameters": params.source if isinstance(params, ParameterSet) else "",
        "controller": controller_name,
        "controller_path": path,
        "wind": wind.description,
        "waves": "still water" if waves is None else waves.description,
        "wind_mean_speed": float(wind.mean_speed),
        "wind_seed": wind.seed,
        "duration": float(duration),
        "dt_plant": h,
        "dt_controller": dt_controller,
        "output_every": output_every,
        "scheme": SCHEMES[0] if multistep_from <= n_steps else SCHEMES[1],
        "status": status,
    }
    return TimeSeries(out, COLUMNS, meta)


def simulate_case(params: ParameterSet, mean_speed: float, seed: int, duration: float = 800.0,
                  dt_plant: float = 0.01, dt_controller: float | None = None, turbulence_class: str = "B",
                  wind_dt: float = 0.05, **kw) -> TimeSeries:
    """One turbulent case: :func:`discon_py.sim.wind.for_turbine` wind, then :func:`simulate`."""
    from .wind import for_turbine
    w = for_turbine(params, mean_speed, seed, duration, dt=wind_dt, turbulence_class=turbulence_class)
    ts = simulate(params, w, duration, dt_plant, dt_controller, **kw)
    ts.meta["turbulence_class"] = turbulence_class
    return ts
