"""The paper's controller study on the built-in simulator: the main job.

``discon-py study PARAMS.yaml -o DIR`` runs every controller of the paper's
controller table (shared/reference/study.md, :data:`STUDY_CONTROLLERS`) on
design load case 1.1: the turbine's own mean wind speeds (every integer speed
between its rated and cut-out wind speed, :mod:`discon_py.study.grid`: the
paper's 12, 13, ..., 24 m/s for the DTU 10 MW), 6 turbulence seeds each (IEC
61400-1 NTM, class B, rotor-effective wind, :mod:`discon_py.sim.wind`), cases
of 800 s, the first 200 s discarded (78 cases per controller on the paper's
turbine).  ``discon-py study A.yaml B.yaml ... -o DIR`` runs the same study on
several turbines (:func:`run_studies`, one executor for all their cases),
each on its own grid.  Each case is one closed-loop simulation
(:func:`discon_py.sim.simulator.simulate`, ABM4/RK4 plant and the Numba law at
``dt`` = 0.01 s) reduced to the metrics of :mod:`discon_py.study.metrics`; the
report (:mod:`discon_py.study.report`) compares the controllers and checks the
paper's five findings.

Controllers
-----------
Each controller is the turbine's parameter set transformed by its variant of
:mod:`discon_py.tuning.variants` (automated tuning with the variant's PI mode
and compensation, platform actuators on or off), tuned once per (PI mode,
compensation) in the calling process and shipped to the workers.  A
controller the file cannot support (no such platform actuator, or a tuning
that refuses, :mod:`discon_py.study.support`) is skipped with its reason
(:attr:`StudyResult.skipped`), which the report lists.

Ballast modes (``--ballast-mode``)
----------------------------------
* ``closed_loop`` (default): the law's slow ballast integrator drives the
  simulator's ballast actuator (first-order lag, rate limit, authority) from
  the unballasted equilibrium at the case's mean wind; with the USFLOWT
  tuning (2 % settling in 720 s, rate limit 5e5 N m/s) the 800 s case sees
  most of the ballast moving in, and the kept window sees the rest of it.
* ``a_priori``: what the paper did in OpenFAST ("changing fixed model
  parameters a-priori for each simulation"): the ballast moment is fixed for
  the whole case at the value that levels the platform at the case's mean
  wind, ``M_b = -h_t F_a(V)`` clamped to the ballast authority (F_a the steady
  thrust, :meth:`discon_py.plant.model.Plant.equilibrium`), the platform starts
  at the levelled heel, the law's ballast integrator is off and the plant's
  ballast actuator is frozen (its rate limit set to 0).

Cases and engines
-----------------
The grid is split into one task per (wind speed, seed): the task generates
the wind once and runs every controller on it, so the controllers are
compared on identical turbulence.  A case is a pure function of (parameters,
controller, wind speed, seed, duration, time step); tasks run on the
executor of :mod:`discon_py.study.executors` (process pool by default, serial, Dask,
MPI) and results are put back in case order, so every engine gives the same
bits.  The paper's tower-moment normaliser needs the Baseline controller at
the turbine's reference speed (12 m/s on the paper's turbine,
:func:`discon_py.study.grid.turbine_grid`): if the grid lacks it, those cases
are run as reference cases (used for the normaliser only).

Python use::

    from discon_py.params import parameter_file

    from discon_py.study import runner as study, report
    ps = parameter_file.load("params/usflowt.yaml")
    spec = study.StudySpec(speeds=(12.0, 18.0), seeds=(1,), duration=300.0,
                           controllers=("baseline", "detune_comp"))
    result = study.run_study(ps, spec, engine="serial")
    report.write_report(result, "reports/quick")

    from discon_py.study import cross_turbine
    files = ("params/usflowt.yaml", "params/iea15mw_volturnus.yaml")
    results = study.run_studies([(parameter_file.load(f), StudySpec(seeds=(1,), speed_step=6)) for f in files])
    cross_turbine.write_report(results, "reports/two")
"""
from __future__ import annotations

import concurrent.futures as cf
import math
import platform as _platform
import sys
import time
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Sequence

from ..errors import ParameterError, TuningError
from ..params.parameter_file import ParameterSet
from ..sim import metrics as metrics_module
from ..tuning import variants
from . import support
from .grid import Bands, TurbineGrid, turbine_grid

#: the paper's grid (its turbine's own, :func:`discon_py.study.grid.turbine_grid`); a study without
#: ``speeds`` runs each turbine's own grid
SPEEDS: tuple[float, ...] = tuple(float(v) for v in range(12, 25))
SEEDS: tuple[int, ...] = (1, 2, 3, 4, 5, 6)
DURATION = 800.0
DISCARD = metrics_module.DISCARD
DT = 0.01
WIND_DT = 0.05
REFERENCE_CONTROLLER = "baseline"
REFERENCE_SPEED = 12.0  # the paper's; a study uses its turbine's (StudySpec.reference_speed)
BALLAST_MODES = ("closed_loop", "a_priori")

#: where a study's cases run: the built-in simulator or OpenFAST (:mod:`discon_py.study.openfast_cases`)
SIMULATORS = ("builtin", "openfast")

#: the paper's controller table (study.md), in the paper's order: variant names of
#: :mod:`discon_py.tuning.variants` (labels from there)
STUDY_CONTROLLERS: tuple[str, ...] = ("baseline", "detuned", "scheduled_detuned", "pitch_comp", "torque_comp",
                                      "dual_comp", "detune_comp", "ballast", "cable", "detune_comp_ptfm")


@dataclass(frozen=True)
class StudySpec:
    """The grid and settings of a study (defaults: the paper's, on the turbine's own wind speeds).

    ``speeds``, ``reference_speed`` and ``bands`` left None are the turbine's
    (:meth:`on_turbine`, :func:`discon_py.study.grid.turbine_grid`);
    ``speed_step`` keeps every ``speed_step``-th m/s of the turbine's own grid
    from its first speed (a quick look on every turbine's own range)."""

    speeds: tuple[float, ...] | None = None
    seeds: tuple[int, ...] = SEEDS
    duration: float = DURATION
    discard: float = DISCARD
    controllers: tuple[str, ...] = STUDY_CONTROLLERS
    dt_plant: float = DT
    dt_controller: float | None = None
    turbulence_class: str = "B"
    ballast_mode: str = "closed_loop"
    wind_dt: float = WIND_DT
    simulator: str = "builtin"  # builtin | openfast
    model: str | None = None  # the OpenFAST model (.fst) of an OpenFAST study
    workdir: str | None = None  # where an OpenFAST study's case folders go
    reference_speed: float | None = None  # m/s: the tower normaliser's Baseline speed (None: the turbine's)
    bands: Bands | None = None  # the findings' wind-speed bands (None: the turbine's)
    speed_step: int = 1  # with speeds None: every speed_step-th m/s of the turbine's grid

    def __post_init__(self):
        if self.speeds is not None and not self.speeds:
            raise ValueError("a study needs at least one wind speed")
        if self.speeds is not None and self.speed_step != 1:
            raise ValueError("give either wind speeds or a speed step of the turbine's own grid, not both")
        if not (isinstance(self.speed_step, int) and self.speed_step >= 1):
            raise ValueError(f"the speed step must be a whole number of m/s >= 1, found {self.speed_step!r}")
        if self.reference_speed is not None and not (math.isfinite(self.reference_speed)
                                                     and self.reference_speed > 0.0):
            raise ValueError(f"the reference speed must be positive, found {self.reference_speed!r}")
        if not self.seeds:
            raise ValueError("a study needs at least one seed")
        if not self.controllers:
            raise ValueError("a study needs at least one controller")
        for v in self.speeds or ():
            if not (math.isfinite(v) and v > 0.0):
                raise ValueError(f"wind speeds must be positive, found {v!r}")
        if not (self.duration > self.discard >= 0.0):
            raise ValueError(f"the duration ({self.duration:g} s) must exceed the discarded transient "
                             f"({self.discard:g} s)")
        if self.simulator not in SIMULATORS:
            raise ValueError(f"simulator must be one of {', '.join(SIMULATORS)}, found {self.simulator!r}")
        if self.simulator == "openfast":
            if not self.model:
                raise ValueError("--simulator openfast needs --model MODEL.fst")
            if not Path(self.model).is_file():
                raise ValueError(f"the OpenFAST model {self.model} does not exist")
            if self.ballast_mode == "a_priori":
                raise ValueError("--simulator openfast has no a-priori ballast: use --ballast-mode closed-loop")
        if self.ballast_mode not in BALLAST_MODES:
            raise ValueError(f"ballast mode must be one of {', '.join(BALLAST_MODES)}, found {self.ballast_mode!r}")
        known = set(variants.VARIANTS)
        for c in self.controllers:
            if c not in known:
                raise ValueError(f"unknown controller {c!r}; known: {', '.join(STUDY_CONTROLLERS)}")

    def on_turbine(self, grid: TurbineGrid) -> "StudySpec":
        """This spec with the turbine's grid, reference speed and bands where it leaves them None."""
        speeds = self.speeds
        if speeds is None:
            first = grid.speeds[0]
            speeds = tuple(v for v in grid.speeds if round(v - first) % self.speed_step == 0)
        return replace(self, speeds=speeds, speed_step=1,
                       reference_speed=grid.reference_speed if self.reference_speed is None else self.reference_speed,
                       bands=grid.bands if self.bands is None else self.bands)

    @property
    def n_cases(self) -> int:
        if self.speeds is None:
            raise ValueError("the wind speeds are the turbine's: count the cases of spec.on_turbine(grid)")
        return len(self.speeds) * len(self.seeds) * len(self.controllers)

    def _speeds_text(self) -> str:
        if self.speeds is None:
            step = "" if self.speed_step == 1 else f" (every {self.speed_step} m/s)"
            return f"the turbine's own wind speeds{step}"
        return f"{len(self.speeds)} wind speeds"

    def describe(self) -> str:
        n = "," if self.speeds is None else f" = {self.n_cases}"
        if self.simulator == "openfast":
            return (f"{len(self.controllers)} controllers x {self._speeds_text()} x {len(self.seeds)} seeds"
                    f"{n} OpenFAST cases of {self.duration:g} s (first {self.discard:g} s discarded) "
                    f"on {Path(self.model).name}, TurbSim NTM class {self.turbulence_class}")
        return (f"{len(self.controllers)} controllers x {self._speeds_text()} x {len(self.seeds)} seeds"
                f"{n} cases of {self.duration:g} s (first {self.discard:g} s discarded), "
                f"NTM class {self.turbulence_class}, plant dt {self.dt_plant:g} s, controller dt "
                f"{self.dt_controller or self.dt_plant:g} s, ballast {self.ballast_mode.replace('_', ' ')}")


@dataclass(frozen=True)
class CaseTask:
    """One (wind speed, seed) with the controllers to run on its wind; ``roles`` says per
    controller whether it is a study case or a reference case (the normaliser only), and
    ``a_priori`` whether its ballast is fixed a priori (its parameters then have the ballast
    integrator off already)."""

    wind_speed: float
    seed: int
    controllers: tuple[tuple[str, ParameterSet], ...]
    roles: tuple[str, ...]
    a_priori: tuple[bool, ...]
    duration: float
    discard: float
    dt_plant: float
    dt_controller: float | None
    turbulence_class: str
    ballast_mode: str
    wind_dt: float
    base: ParameterSet  # the turbine (wind geometry, rated speed)
    simulator: str = "builtin"
    model: str | None = None
    workdir: str | None = None

    @property
    def n_cases(self) -> int:
        return len(self.controllers)


@dataclass
class StudyResult:
    """Rows of per-case metrics (``rows``: study cases in (controller, speed, seed) order;
    ``reference_rows``: extra Baseline cases run only for the normaliser) and the run's facts."""

    spec: StudySpec
    rows: list[dict]
    reference_rows: list[dict]
    tower_normaliser: float
    params_source: str
    engine: str
    wall_seconds: float
    case_seconds: float  # sum over cases of the time a worker spent on the case
    tuning_seconds: float
    tuning_notes: dict = field(default_factory=dict)  # controller -> warnings of its tuning
    del_choices: metrics_module.DELChoices = field(default_factory=metrics_module.DELChoices)
    machine: str = ""
    plant_facts: dict = field(default_factory=dict)  # platform mode of the simulated turbine (for the report)
    turbine: TurbineGrid | None = None  # the turbine's own grid, reference speed and bands
    skipped: dict = field(default_factory=dict)  # controller -> why the file cannot support it
    normaliser_note: str = ""  # why the tower normaliser is NaN, if it is
    turbines_in_run: int = 1  # the run's wall clock is shared by this many turbines (run_studies)

    @property
    def bands(self) -> Bands:
        return self.spec.bands

    @property
    def reference_speed(self) -> float:
        return self.spec.reference_speed


# ---------------------------------------------------------------- one task
def _a_priori_ballast(plant, params: ParameterSet, wind_speed: float, vertical_shear: float = 0.0):
    """(plant with the ballast frozen, initial state with the levelling ballast water: the thrust's pitch
    moment, limited by the ballast's; the state at rest with it, the rotor's tilt moment in the wind's
    mean vertical shear included)."""
    from ..plant.layout import Q, X
    steady = plant.equilibrium(float(wind_speed), float(vertical_shear))
    v = params.values
    limit = float(v["ballast_moment_max"])
    heel = plant.thrust_pitch_moment(steady.thrust)
    moment = min(max(-heel, -limit), limit)
    per_mass = plant.q[Q.ballast_moment_per_mass]
    water = plant.q[Q.ballast_water_max]
    mass = min(max(moment / per_mass, -water), water) if per_mass > 0.0 else 0.0
    x0 = steady.state()
    x0[X.ballast_mass] = mass
    surge, pitch, deflection = plant.static_offsets(steady.thrust, mass, steady.wind_speed, steady.tilt_moment)
    x0[X.platform_surge], x0[X.platform_pitch], x0[X.tower_deflection] = surge, pitch, deflection
    frozen = plant.copy()
    frozen.q[Q.ballast_pump_rate_max] = 0.0
    return frozen, x0


def run_task(task: CaseTask) -> tuple[list[dict], float]:
    """Run the controllers of one (wind speed, seed); returns (rows, seconds spent)."""
    if task.simulator == "openfast":
        from .openfast_cases import run_openfast_task
        return run_openfast_task(task)
    from ..plant import waves
    from ..plant.model import Plant
    from ..sim import simulator, wind

    start = time.perf_counter()
    w = wind.for_turbine(task.base, task.wind_speed, task.seed, task.duration, dt=task.wind_dt,
                         turbulence_class=task.turbulence_class)
    sea = waves.for_turbine(task.base, task.seed, task.duration)  # every controller flies the same sea
    rated = float(task.base["rated_rotor_speed"]) * float(task.base["gearbox_ratio"])
    rows = []
    for (name, params), role, a_priori in zip(task.controllers, task.roles, task.a_priori):
        plant = Plant.from_parameters(params)
        initial = None
        mode = "a_priori" if a_priori else ("closed_loop" if params["ballast_control"] else "none")
        if a_priori:
            plant, initial = _a_priori_ballast(plant, params, task.wind_speed, float(w.vertical_shear.mean()))
        ts = simulator.simulate(params, w, task.duration, task.dt_plant, task.dt_controller, initial=initial,
                                plant=plant, controller_name=name, waves=sea)
        row = {"controller": name, "label": variants.label(name), "wind_speed": float(task.wind_speed),
               "seed": int(task.seed), "role": role, "ballast_mode": mode, "status": ts.meta["status"]}
        row.update(metrics_module.case_metrics(ts, rated, task.discard))
        rows.append(row)
    return rows, time.perf_counter() - start


# ------------------------------------------------------------------ a study
def warm_up(params: ParameterSet, spec: StudySpec) -> None:
    """Compile (or load from Numba's cache) the simulator and law here, before workers start,
    so that after a source change the workers load the fresh cache instead of each compiling."""
    from ..sim import simulator, wind
    simulator.simulate(params, wind.steady(float(spec.speeds[0]), 1.0), 10 * spec.dt_plant, spec.dt_plant,
                       spec.dt_controller)


@dataclass
class Controllers:
    """The tuned controllers of one turbine: ``resolved`` {name: parameter set}, ``notes``
    {name: the tuning's warnings}, ``skipped`` {name: why the file cannot support it}."""

    resolved: dict[str, ParameterSet]
    notes: dict[str, list[str]]
    skipped: dict[str, str]


def tune_controllers(ps: ParameterSet, names: Sequence[str]) -> Controllers:
    """Tune every supported controller of ``names`` once per (PI mode, compensation) (variants
    sharing a tuning differ only in their feature switches); a controller the file cannot
    support (:mod:`discon_py.study.support`) is skipped with its reason."""
    from ..tuning.gains import tune_parameters

    gaps = support.actuator_gaps(ps)
    tunings: dict[tuple[str, str], tuple] = {}
    out = Controllers({}, {}, {})
    for name in names:
        v = variants.VARIANTS[name]
        reason = support.unsupported(ps, name, gaps)
        if reason is not None:
            out.skipped[name] = reason
            continue
        key = (v.pi_mode, v.compensation)
        if key not in tunings:
            try:
                tunings[key] = tune_parameters(ps, pi_mode=v.pi_mode, compensation=v.compensation)
            except (TuningError, ParameterError) as e:
                tunings[key] = e
        tuned = tunings[key]
        if isinstance(tuned, Exception):
            out.skipped[name] = (f"{ps.source}: the tuning refuses {v.label} (pi_mode {v.pi_mode}, compensation "
                                 f"{v.compensation}): {tuned}")
            continue
        params, result = tuned
        out.resolved[name] = v.switch_features(params)
        out.notes[name] = list(result.warnings)
    return out


def resolve_controllers(ps: ParameterSet, names: Sequence[str]) -> tuple[dict[str, ParameterSet], dict]:
    """Tune every controller once: ({name: parameter set}, {name: tuning warnings}); a
    :class:`~discon_py.errors.StudyError` names the controllers the file cannot support."""
    from ..errors import StudyError

    c = tune_controllers(ps, names)
    if c.skipped:
        raise StudyError("; ".join(f"{variants.label(n)}: {why}" for n, why in c.skipped.items()))
    return c.resolved, c.notes


def plan_tasks(ps: ParameterSet, spec: StudySpec, resolved: dict[str, ParameterSet]) -> list[CaseTask]:
    """One task per (speed, seed) over the controllers of ``spec`` that are in ``resolved``, plus
    the reference Baseline at the reference speed if the grid lacks it (and the Baseline runs)."""
    if spec.speeds is None or spec.reference_speed is None:
        spec = spec.on_turbine(turbine_grid(ps))
    controllers = [c for c in spec.controllers if c in resolved]
    reference_speed = float(spec.reference_speed)
    need_reference = REFERENCE_CONTROLLER in resolved and (REFERENCE_CONTROLLER not in controllers
                                                           or reference_speed not in spec.speeds)
    speeds = list(spec.speeds)
    if need_reference and reference_speed not in speeds:
        speeds.append(reference_speed)
    a_priori = {c: spec.ballast_mode == "a_priori" and bool(p["ballast_control"]) for c, p in resolved.items()}
    shipped = {c: (p.replace(ballast_control=False) if a_priori[c] else p) for c, p in resolved.items()}
    tasks = []
    for v in speeds:
        for s in spec.seeds:
            pairs, roles = [], []
            if v in spec.speeds:
                for c in controllers:
                    pairs.append((c, shipped[c]))
                    roles.append("study")
            if need_reference and v == reference_speed:
                pairs.append((REFERENCE_CONTROLLER, shipped[REFERENCE_CONTROLLER]))
                roles.append("reference")
            if not pairs:
                continue
            tasks.append(CaseTask(float(v), int(s), tuple(pairs), tuple(roles), tuple(a_priori[c] for c, _ in pairs),
                                  spec.duration, spec.discard,
                                  spec.dt_plant, spec.dt_controller, spec.turbulence_class, spec.ballast_mode,
                                  spec.wind_dt, ps, spec.simulator, spec.model, spec.workdir))
    return tasks


def plant_facts(ps: ParameterSet) -> dict:
    """The platform pitch mode of eq:ptfm as simulated: natural frequency, linear damping ratio,
    quadratic damping coefficient, the slowest and fastest omega_pi of the study's PI modes, and whether
    surge, the tower mode and waves are simulated."""
    v = ps.values
    from ..plant.mooring import total_pitch_stiffness
    from ..plant.structure_mass import modelled_degrees_of_freedom
    J, D, k = float(v["pitch_inertia"]), float(v["pitch_damping"]), total_pitch_stiffness(v)
    surge, _, tower = modelled_degrees_of_freedom(v)
    return {"platform_natural_frequency": math.sqrt(k / J), "platform_damping_ratio": D / (2.0 * math.sqrt(k * J)),
            "platform_quadratic_damping": float(v["pitch_quadratic_damping"]),
            "omega_pi_baseline": float(v["omega_pi"]), "omega_pi_detuned": float(v["omega_pi_detuned"]),
            "surge_modelled": surge, "tower_mode_modelled": tower, "waves": float(v["wave_height"]) > 0.0}


def _machine() -> str:
    name = _platform.processor() or _platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                name = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    from .executors import default_workers
    return f"{name}, {default_workers()} cores, Python {_platform.python_version()}"


@dataclass
class _Prepared:
    """One turbine's study between tuning and collecting: its resolved spec, controllers and tasks."""

    ps: ParameterSet
    spec: StudySpec
    grid: TurbineGrid
    controllers: Controllers
    tasks: list[CaseTask]
    tuning_seconds: float


def _prepare(ps: ParameterSet, spec: StudySpec) -> _Prepared:
    t0 = time.perf_counter()
    grid = turbine_grid(ps)
    spec = spec.on_turbine(grid)
    names = list(spec.controllers)
    if REFERENCE_CONTROLLER not in names:
        names.append(REFERENCE_CONTROLLER)
    controllers = tune_controllers(ps, names)
    if not any(c in controllers.resolved for c in spec.controllers):
        from ..errors import StudyError
        raise StudyError(f"{ps.source}: none of the requested controllers can run on this turbine: "
                         + "; ".join(f"{variants.label(c)}: {controllers.skipped[c]}" for c in spec.controllers))
    if spec.simulator == "openfast":
        from .openfast_cases import check_controllers
        check_controllers(controllers.resolved)
    tasks = plan_tasks(ps, spec, controllers.resolved)
    return _Prepared(ps, spec, grid, controllers, tasks, time.perf_counter() - t0)


def _collect(p: _Prepared, results: list[list[dict]], case_seconds: float, engine: str, wall: float,
             n_turbines: int) -> StudyResult:
    all_rows = [r for rows in results for r in rows]
    spec = replace(p.spec, controllers=tuple(c for c in p.spec.controllers if c in p.controllers.resolved))
    study_rows = [r for r in all_rows if r["role"] == "study"]
    order = {c: i for i, c in enumerate(spec.controllers)}
    study_rows.sort(key=lambda r: (order[r["controller"]], r["wind_speed"], r["seed"]))
    reference_rows = [r for r in all_rows if r["role"] == "reference"]
    reference_rows.sort(key=lambda r: (r["wind_speed"], r["seed"]))
    note = ""
    if REFERENCE_CONTROLLER in p.controllers.skipped:
        normaliser, note = float("nan"), (f"no tower normaliser: the {variants.label(REFERENCE_CONTROLLER)} is "
                                          f"skipped ({p.controllers.skipped[REFERENCE_CONTROLLER]})")
    else:
        try:
            normaliser = metrics_module.tower_normaliser(study_rows + reference_rows, REFERENCE_CONTROLLER,
                                                         spec.reference_speed)
        except ValueError as e:
            normaliser, note = float("nan"), f"no tower normaliser: {e}"
    metrics_module.normalise_tower(study_rows, normaliser)
    metrics_module.normalise_tower(reference_rows, normaliser)
    notes = {c: w for c, w in p.controllers.notes.items()}
    return StudyResult(spec=spec, rows=study_rows, reference_rows=reference_rows, tower_normaliser=normaliser,
                       params_source=str(p.ps.source), engine=engine, wall_seconds=wall, case_seconds=case_seconds,
                       tuning_seconds=p.tuning_seconds, tuning_notes=notes, machine=_machine(),
                       plant_facts=plant_facts(p.ps), turbine=p.grid,
                       skipped={c: p.controllers.skipped[c] for c in p.spec.controllers if c in p.controllers.skipped},
                       normaliser_note=note, turbines_in_run=n_turbines)


def run_studies(studies: Sequence[tuple[ParameterSet, StudySpec]], engine: str = "process",
                workers: int | None = None, scheduler: str | None = None,
                progress: bool = True) -> list[StudyResult]:
    """The study on several turbines, each (parameter set, spec) on its own grid
    (:meth:`StudySpec.on_turbine`): every turbine is tuned here, then all their cases run on one
    executor (so the workers stay busy across turbines) and are collected per turbine.  Results
    are those of :func:`run_study` on each turbine alone, bit for bit; ``wall_seconds`` is the
    whole run's."""
    from tqdm import tqdm

    from . import executors

    t0 = time.perf_counter()
    prepared = [_prepare(ps, spec) for ps, spec in studies]
    jobs = [(i, k, t) for i, p in enumerate(prepared) for k, t in enumerate(p.tasks)]
    total = sum(t.n_cases for _, _, t in jobs)
    first = next((p for p in prepared if p.tasks), None)
    if engine != "serial" and first is not None and first.spec.simulator == "builtin":
        warm_up(first.tasks[0].controllers[0][1], first.spec)
    results: list[list] = [[None] * len(p.tasks) for p in prepared]
    case_seconds = [0.0] * len(prepared)
    if jobs:
        with executors.open_executor(engine, workers, scheduler) as ex:
            futures = {ex.submit(run_task, t): (i, k) for i, k, t in jobs}
            with tqdm(total=total, unit="case", desc="study", disable=not progress, file=sys.stderr,
                      dynamic_ncols=True) as bar:
                for f in cf.as_completed(futures):
                    i, k = futures[f]
                    rows, seconds = f.result()
                    results[i][k] = rows
                    case_seconds[i] += seconds
                    bar.update(prepared[i].tasks[k].n_cases)
    wall = time.perf_counter() - t0
    described = executors.describe(engine, workers, scheduler)
    return [_collect(p, results[i], case_seconds[i], described, wall, len(prepared)) for i, p in enumerate(prepared)]


def run_study(ps: ParameterSet, spec: StudySpec = StudySpec(), engine: str = "process", workers: int | None = None,
              scheduler: str | None = None, progress: bool = True) -> StudyResult:
    """Tune the controllers, run every case on ``engine`` and collect the metrics (one turbine)."""
    return run_studies([(ps, spec)], engine, workers, scheduler, progress)[0]
