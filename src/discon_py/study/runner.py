"""The paper's controller study on the built-in simulator: the main job.

``discon-py study PARAMS.yaml -o DIR`` runs every controller of the paper's
controller table (shared/reference/study.md, :data:`STUDY_CONTROLLERS`) on
design load case 1.1: mean wind speeds 12, 13, ..., 24 m/s, 6 turbulence
seeds each (IEC 61400-1 NTM, class B, rotor-effective wind,
:mod:`discon_py.sim.wind`), 78 cases of 800 s per controller, the first 200 s
discarded.  Each case is one closed-loop simulation
(:func:`discon_py.sim.simulator.simulate`, RK4 plant and the Numba law at
``dt`` = 0.01 s) reduced to the metrics of :mod:`discon_py.study.metrics`; the
report (:mod:`discon_py.study.report`) compares the controllers and checks the
paper's five findings.

Controllers
-----------
Each controller is the turbine's parameter set transformed by
:func:`discon_py.tuning.variants.resolve` (automated tuning with the
variant's PI mode and compensation, platform actuators on or off), tuned
once in the calling process and shipped to the workers.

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
  thrust, :meth:`discon_py.sim.plant.Plant.equilibrium`), the platform starts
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
12 m/s: if the cut grid lacks it, those cases are run as reference cases
(used for the normaliser only).

Python use::

    from discon_py.params import parameter_file

    from discon_py.study import runner as study, report
    ps = parameter_file.load("params/usflowt.yaml")
    spec = study.StudySpec(speeds=(12.0, 18.0), seeds=(1,), duration=300.0,
                           controllers=("baseline", "detune_comp"))
    result = study.run_study(ps, spec, engine="serial")
    report.write_report(result, "reports/quick")
"""
from __future__ import annotations

import concurrent.futures as cf
import math
import platform as _platform
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence

from ..params.parameter_file import ParameterSet
from ..sim import metrics as metrics_module
from ..tuning import variants

SPEEDS: tuple[float, ...] = tuple(float(v) for v in range(12, 25))
SEEDS: tuple[int, ...] = (1, 2, 3, 4, 5, 6)
DURATION = 800.0
DISCARD = metrics_module.DISCARD
DT = 0.01
WIND_DT = 0.05
REFERENCE_CONTROLLER = "baseline"
REFERENCE_SPEED = 12.0
BALLAST_MODES = ("closed_loop", "a_priori")

#: where a study's cases run: the built-in simulator or OpenFAST (:mod:`discon_py.study.openfast_cases`)
SIMULATORS = ("builtin", "openfast")

#: the paper's controller table (study.md), in the paper's order: variant names of
#: :mod:`discon_py.tuning.variants` (labels from there)
STUDY_CONTROLLERS: tuple[str, ...] = ("baseline", "detuned", "scheduled_detuned", "pitch_comp", "torque_comp",
                                      "dual_comp", "detune_comp", "ballast", "cable", "detune_comp_ptfm")


@dataclass(frozen=True)
class StudySpec:
    """The grid and settings of a study (defaults: the paper's)."""

    speeds: tuple[float, ...] = SPEEDS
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

    def __post_init__(self):
        if not self.speeds:
            raise ValueError("a study needs at least one wind speed")
        if not self.seeds:
            raise ValueError("a study needs at least one seed")
        if not self.controllers:
            raise ValueError("a study needs at least one controller")
        for v in self.speeds:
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

    @property
    def n_cases(self) -> int:
        return len(self.speeds) * len(self.seeds) * len(self.controllers)

    def describe(self) -> str:
        if self.simulator == "openfast":
            return (f"{len(self.controllers)} controllers x {len(self.speeds)} wind speeds x {len(self.seeds)} seeds "
                    f"= {self.n_cases} OpenFAST cases of {self.duration:g} s (first {self.discard:g} s discarded) "
                    f"on {Path(self.model).name}, TurbSim NTM class {self.turbulence_class}")
        return (f"{len(self.controllers)} controllers x {len(self.speeds)} wind speeds x {len(self.seeds)} seeds "
                f"= {self.n_cases} cases of {self.duration:g} s (first {self.discard:g} s discarded), "
                f"NTM class {self.turbulence_class}, plant RK4 dt {self.dt_plant:g} s, controller dt "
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


# ---------------------------------------------------------------- one task
def _a_priori_ballast(plant, params: ParameterSet, wind_speed: float):
    """(plant with the ballast frozen, initial state with the levelling ballast water)."""
    from ..sim.plant import Q, X
    steady = plant.equilibrium(float(wind_speed))
    v = params.values
    limit = float(v["ballast_moment_max"])
    moment = min(max(-v["thrust_lever"] * steady.thrust, -limit), limit)
    per_mass = plant.q[Q.ballast_moment_per_mass]
    water = plant.q[Q.ballast_water_max]
    mass = min(max(moment / per_mass, -water), water) if per_mass > 0.0 else 0.0
    x0 = steady.state()
    x0[X.ballast_mass] = mass
    x0[X.platform_pitch] = plant.platform_pitch_at(v["thrust_lever"] * steady.thrust, mass)
    frozen = plant.copy()
    frozen.q[Q.ballast_pump_rate_max] = 0.0
    return frozen, x0


def run_task(task: CaseTask) -> tuple[list[dict], float]:
    """Run the controllers of one (wind speed, seed); returns (rows, seconds spent)."""
    if task.simulator == "openfast":
        from .openfast_cases import run_openfast_task
        return run_openfast_task(task)
    from ..sim import simulator, wind
    from ..sim.plant import Plant

    start = time.perf_counter()
    w = wind.for_turbine(task.base, task.wind_speed, task.seed, task.duration, dt=task.wind_dt,
                         turbulence_class=task.turbulence_class)
    rated = float(task.base["rated_rotor_speed"]) * float(task.base["gearbox_ratio"])
    rows = []
    for (name, params), role, a_priori in zip(task.controllers, task.roles, task.a_priori):
        plant = Plant.from_parameters(params)
        initial = None
        mode = "a_priori" if a_priori else ("closed_loop" if params["ballast_control"] else "none")
        if a_priori:
            plant, initial = _a_priori_ballast(plant, params, task.wind_speed)
        ts = simulator.simulate(params, w, task.duration, task.dt_plant, task.dt_controller, initial=initial,
                                plant=plant, controller_name=name)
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


def resolve_controllers(ps: ParameterSet, names: Sequence[str]) -> tuple[dict[str, ParameterSet], dict]:
    """Tune every controller once: ({name: parameter set}, {name: tuning warnings})."""
    from ..tuning.gains import tune_parameters

    resolved, notes = {}, {}
    for name in names:
        resolved[name] = variants.resolve(ps, name)
        v = variants.VARIANTS[name]
        _, r = tune_parameters(ps, pi_mode=v.pi_mode, compensation=v.compensation)
        notes[name] = list(r.warnings)
    return resolved, notes


def plan_tasks(ps: ParameterSet, spec: StudySpec, resolved: dict[str, ParameterSet]) -> list[CaseTask]:
    """One task per (speed, seed), plus the reference Baseline at 12 m/s if the grid lacks it."""
    need_reference = REFERENCE_CONTROLLER not in spec.controllers or REFERENCE_SPEED not in spec.speeds
    speeds = list(spec.speeds)
    if need_reference and REFERENCE_SPEED not in speeds:
        speeds.append(REFERENCE_SPEED)
    a_priori = {c: spec.ballast_mode == "a_priori" and bool(p["ballast_control"]) for c, p in resolved.items()}
    shipped = {c: (p.replace(ballast_control=False) if a_priori[c] else p) for c, p in resolved.items()}
    tasks = []
    for v in speeds:
        for s in spec.seeds:
            pairs, roles = [], []
            if v in spec.speeds:
                for c in spec.controllers:
                    pairs.append((c, shipped[c]))
                    roles.append("study")
            if need_reference and v == REFERENCE_SPEED:
                pairs.append((REFERENCE_CONTROLLER, shipped[REFERENCE_CONTROLLER]))
                roles.append("reference")
            tasks.append(CaseTask(float(v), int(s), tuple(pairs), tuple(roles), tuple(a_priori[c] for c, _ in pairs),
                                  spec.duration, spec.discard,
                                  spec.dt_plant, spec.dt_controller, spec.turbulence_class, spec.ballast_mode,
                                  spec.wind_dt, ps, spec.simulator, spec.model, spec.workdir))
    return tasks


def plant_facts(ps: ParameterSet) -> dict:
    """The platform pitch mode of eq:ptfm as simulated: natural frequency, linear damping ratio,
    quadratic damping coefficient, and the slowest and fastest omega_pi of the study's PI modes."""
    v = ps.values
    from ..params.actuator_geometry import total_pitch_stiffness
    J, D, k = float(v["pitch_inertia"]), float(v["pitch_damping"]), total_pitch_stiffness(v)
    return {"platform_natural_frequency": math.sqrt(k / J), "platform_damping_ratio": D / (2.0 * math.sqrt(k * J)),
            "platform_quadratic_damping": float(v["pitch_quadratic_damping"]),
            "omega_pi_baseline": float(v["omega_pi"]), "omega_pi_detuned": float(v["omega_pi_detuned"])}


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


def run_study(ps: ParameterSet, spec: StudySpec = StudySpec(), engine: str = "process", workers: int | None = None,
              scheduler: str | None = None, progress: bool = True) -> StudyResult:
    """Tune the controllers, run every case on ``engine`` and collect the metrics."""
    from tqdm import tqdm

    from . import executors

    t0 = time.perf_counter()
    names = list(spec.controllers)
    if REFERENCE_CONTROLLER not in names:
        names.append(REFERENCE_CONTROLLER)
    resolved, notes = resolve_controllers(ps, names)
    tuning_seconds = time.perf_counter() - t0
    if spec.simulator == "openfast":
        from .openfast_cases import check_controllers
        check_controllers(resolved)
    tasks = plan_tasks(ps, spec, resolved)
    total = sum(t.n_cases for t in tasks)
    if engine != "serial" and spec.simulator == "builtin":
        warm_up(resolved[spec.controllers[0]], spec)
    results: list[list[dict] | None] = [None] * len(tasks)
    case_seconds = 0.0
    with executors.open_executor(engine, workers, scheduler) as ex:
        futures = {ex.submit(run_task, t): k for k, t in enumerate(tasks)}
        with tqdm(total=total, unit="case", desc="study", disable=not progress, file=sys.stderr,
                  dynamic_ncols=True) as bar:
            for f in cf.as_completed(futures):
                k = futures[f]
                rows, seconds = f.result()
                results[k] = rows
                case_seconds += seconds
                bar.update(tasks[k].n_cases)
    all_rows = [r for rows in results for r in rows]
    study_rows = [r for r in all_rows if r["role"] == "study"]
    order = {c: i for i, c in enumerate(spec.controllers)}
    study_rows.sort(key=lambda r: (order[r["controller"]], r["wind_speed"], r["seed"]))
    reference_rows = [r for r in all_rows if r["role"] == "reference"]
    reference_rows.sort(key=lambda r: (r["wind_speed"], r["seed"]))
    pool = study_rows + reference_rows
    normaliser = metrics_module.tower_normaliser(pool, REFERENCE_CONTROLLER, REFERENCE_SPEED)
    metrics_module.normalise_tower(study_rows, normaliser)
    metrics_module.normalise_tower(reference_rows, normaliser)
    return StudyResult(spec=spec, rows=study_rows, reference_rows=reference_rows, tower_normaliser=normaliser,
                       params_source=str(ps.source), engine=executors.describe(engine, workers, scheduler),
                       wall_seconds=time.perf_counter() - t0, case_seconds=case_seconds,
                       tuning_seconds=tuning_seconds, tuning_notes=notes, machine=_machine(),
                       plant_facts=plant_facts(ps))


