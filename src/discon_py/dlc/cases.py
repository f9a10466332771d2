"""The DLC grid: its controllers, its (controller, wind speed, seed) cases and their OpenFAST runs.

A controller (:class:`Controller`) is a discon_py YAML parameter file, flown by the discon_py library, or a
ROSCO ``DISCON.IN``, flown by ROSCO's own ``libdiscon.so`` (the ``rosco`` package's); ``--rosco`` adds the
DISCON.IN the model's ServoDyn names.  The reference of the ratios and the verdict is ROSCO when present
(the model's own first), else the first controller (:func:`reference`).

The cases, like IEC 61400-1 DLC 1.1 (power production in normal turbulence):

1. one TurbSim field per (wind speed, seed): IEC Kaimal NTM of the turbulence class, on the model's hub
   height and rotor (:class:`discon_py.openfast.turbsim.TurbulenceSpec`), cached by its inputs, so every
   controller flies the same wind, today and in a later report;
2. one OpenFAST run per (controller, wind speed, seed) in ``DIR/cases/<speed>ms_seed<seed>/<controller>/``
   (:func:`discon_py.openfast.case.run_case`: the model copied with the controller, the wind, ``TMax`` and the
   initial conditions, its output read), then its statistics (:func:`.statistics.case_statistics`) into
   ``dlc_case.json`` there.  Every run goes through the result cache
   (:mod:`discon_py.openfast.result_cache`: keyed on the deck, every file it names, the wind, the controller
   as its library reads it and the executable), so a report run again, or with one more controller, runs
   OpenFAST only for what is new.

The initial conditions of a (speed, seed) case are the same for every controller: the blade pitch and
rotor speed of one discon_py parameter file's operating point at the mean wind, the platform's from the
model's measured table, carried beyond the table's speeds by that file's plant
(:func:`discon_py.openfast.initial_conditions.for_range_case`); the file is
``--initial-conditions`` or the first discon_py YAML among the controllers (without either, the model
table's or the model's own).  Pin it to keep the other controllers' runs when one is put before them.

Both phases run on the study's executors (:func:`discon_py.study.executors.open_executor`: a local process
pool, a Dask cluster or MPI); a worker needs OpenFAST and TurbSim ($OPENFAST, $TURBSIM or PATH) and sees the
same file system (the case folders, the caches).  A case is ``training`` for a controller when its file's
``provenance.training_cases`` or ``--training`` lists it, else ``held-out``.
"""
from __future__ import annotations

import json
import math
import os
import re
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence

DISCON_PY, ROSCO = "discon_py", "rosco"
CASE_RECORD = "dlc_case.json"


@dataclass(frozen=True)
class Controller:
    """A controller of the DLC: its label in the report, which library flies it, its input file."""

    label: str
    kind: str  # DISCON_PY or ROSCO
    path: str  # absolute
    model_own: bool = False  # the model's own DISCON.IN (--rosco)
    training_cases: tuple[tuple[float, int], ...] = ()  # the file's provenance.training_cases (turbulent)

    @property
    def folder_name(self) -> str:
        return re.sub(r"[^A-Za-z0-9_.-]+", "_", self.label)


def controllers_from(paths: Sequence[str], model_discon_in: str | os.PathLike | None, rosco: bool) -> list[Controller]:
    """The controllers of the command line: each path a discon_py YAML or a ROSCO DISCON.IN (judged by
    content, as the library does), then with ``rosco`` the model's own DISCON.IN.  A ValueError names a
    missing file, a file given twice or two controllers with one label."""
    from ..discon.controller_input import is_rosco_input
    from ..params.parameter_file import load

    out: list[Controller] = []
    for text in paths:
        path = Path(text).resolve()
        if not path.is_file():
            raise ValueError(f"CONTROLLER {text}: no such file (a discon_py YAML or a ROSCO DISCON.IN)")
        if is_rosco_input(path):
            out.append(Controller(f"ROSCO {path.stem}", ROSCO, str(path)))
        else:
            ps = load(path)  # a YAML error names the file and key now, before any run
            cases = tuple((c.wind_speed, c.seed) for c in ps.provenance.training_cases if c.seed is not None)
            out.append(Controller(path.stem, DISCON_PY, str(path), training_cases=cases))
    if rosco:
        if model_discon_in is None:
            raise ValueError("--rosco: the model's ServoDyn names no DISCON.IN")
        path = Path(model_discon_in).resolve()
        if not path.is_file():
            raise ValueError(f"--rosco: the model's DISCON.IN {path} does not exist")
        out.append(Controller("ROSCO", ROSCO, str(path), model_own=True))
    if not out:
        raise ValueError("no controller: give one or more CONTROLLER files, or --rosco")
    out = _distinct_labels(out)
    seen_paths: dict[str, str] = {}
    seen_labels: dict[str, str] = {}
    for c in out:
        if c.path in seen_paths:
            raise ValueError(f"controller {c.path} is given twice" + (" (--rosco adds the model's own DISCON.IN)"
                                                                       if c.model_own else ""))
        if c.folder_name in seen_labels:
            raise ValueError(f"two controllers would be named {c.label!r} ({seen_labels[c.folder_name]} and "
                             f"{c.path}): give files of different names")
        seen_paths[c.path] = c.label
        seen_labels[c.folder_name] = c.path
    return out


def _distinct_labels(controllers: list[Controller]) -> list[Controller]:
    """Files of one name in different folders (``params/x.yaml``, ``params/designed/x.yaml``) are labelled
    ``<folder>/<name>``; the labels are checked distinct by :func:`controllers_from`."""
    from dataclasses import replace
    count: dict[str, int] = {}
    for c in controllers:
        count[c.label] = count.get(c.label, 0) + 1
    return [replace(c, label=f"{Path(c.path).parent.name}/{c.label}") if count[c.label] > 1 and not c.model_own
            else c for c in controllers]


def reference(controllers: Sequence[Controller]) -> Controller:
    """ROSCO with the model's own DISCON.IN, else the first ROSCO, else the first controller."""
    for test in (lambda c: c.model_own, lambda c: c.kind == ROSCO, lambda c: True):
        for c in controllers:
            if test(c):
                return c
    raise ValueError("no controller")


def is_training(controller: Controller, speed: float, seed: int, training: Sequence[tuple[float, int]]) -> bool:
    """Whether (speed, seed) is a training case of ``controller`` (its file's provenance or ``training``)."""
    listed = tuple(controller.training_cases) + tuple(training)
    return any(math.isclose(float(speed), float(v), abs_tol=1e-9) and int(seed) == int(s) for v, s in listed)


@dataclass(frozen=True)
class WindTask:
    """One TurbSim field to make (or find in its cache)."""

    speed: float
    seed: int
    turbulence_class: str
    hub_height: float
    rotor_diameter: float
    tmax: float
    turbsim_cache: str | None = None


def make_wind(task: WindTask) -> str:
    """The ``.bts`` of ``task`` (TurbSim, cached by its inputs); runs in a worker."""
    from ..openfast import turbsim
    spec = turbsim.TurbulenceSpec.for_rotor(task.speed, task.seed, task.turbulence_class, task.hub_height,
                                            task.rotor_diameter, task.tmax)
    return str(turbsim.generate(spec, task.turbsim_cache))


@dataclass(frozen=True)
class CaseTask:
    """One OpenFAST run of the grid: everything a worker needs (picklable)."""

    model: str
    controller: Controller
    speed: float
    seed: int
    turbulence_class: str
    wind_file: str
    tmax: float
    transient: float
    case_dir: str
    initial: object  # InitialConditions
    reuse: bool = True

    @property
    def name(self) -> str:
        return f"{self.controller.label}, {self.speed:g} m/s, seed {self.seed}"


def run_case_task(task: CaseTask) -> dict:
    """Fly one case (or take it from the result cache) and return its record: the case, the controller's
    rated generator speed and the statistics (:func:`.statistics.case_statistics`), also written to
    ``<case>/dlc_case.json``.  Runs in a worker."""
    from ..openfast.case import WindSpec, run_case
    from ..openfast.controllers import discon_py_controller, rosco_controller
    from ..openfast.deck import Deck
    from ..openfast.discovery import find_openfast
    from .statistics import case_statistics, request_channels

    start = time.perf_counter()
    case_dir = Path(task.case_dir)
    case_dir.mkdir(parents=True, exist_ok=True)
    deck = Deck.read(task.model)
    request_channels(deck)
    c = task.controller
    setup = discon_py_controller(c.path, case_dir) if c.kind == DISCON_PY else rosco_controller(c.path)
    wind = WindSpec("turbulent", float(task.speed), int(task.seed), task.turbulence_class, path=Path(task.wind_file))
    result = run_case(task.model, setup, wind, task.tmax, case_dir, transient=task.transient, initial=task.initial,
                      name=c.kind, progress=False, openfast=find_openfast(), deck=deck,
                      cache=None if task.reuse else False)
    statistics = case_statistics(result.output, task.transient)
    record = {"controller": c.label, "kind": c.kind, "wind_speed": float(task.speed), "seed": int(task.seed),
              "status": "ok", "rated_generator_speed": float(setup.rated_generator_speed),
              "case_folder": str(case_dir), "outb": str(result.fst.with_suffix(".outb")),
              "reused": bool(result.info["result_cache"].get("reused", False)),
              "openfast_wall_seconds": float(result.info["wall_seconds"]),
              "seconds": time.perf_counter() - start,
              "metrics": {k: v for k, v in statistics.items() if k != "del_channels"},
              "del_channels": statistics["del_channels"]}
    (case_dir / CASE_RECORD).write_text(json.dumps(_finite(record), indent=1) + "\n")
    return record


def failed_record(task: CaseTask, error: BaseException) -> dict:
    """The record of a case whose run failed: status ``failed`` with the error, every metric NaN."""
    from .statistics import METRICS
    return {"controller": task.controller.label, "kind": task.controller.kind, "wind_speed": float(task.speed),
            "seed": int(task.seed), "rated_generator_speed": float("nan"), "case_folder": task.case_dir,
            "outb": None, "reused": False, "status": "failed", "error": f"{type(error).__name__}: {error}",
            "metrics": {m.key: float("nan") for m in METRICS}, "del_channels": {}}


def _finite(value):
    if isinstance(value, dict):
        return {k: _finite(v) for k, v in value.items()}
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


@dataclass
class Campaign:
    """What ``discon-py dlc`` flies: the model, controllers, grid, times and where."""

    model: str
    controllers: list[Controller]
    speeds: tuple[float, ...]
    seeds: tuple[int, ...]
    tmax: float = 400.0
    transient: float = 100.0
    turbulence_class: str = "B"
    output: str = "dlc"
    initial_conditions: str | None = None  # the discon_py file of the initial conditions (None: module docstring)
    training: tuple[tuple[float, int], ...] = ()
    reuse: bool = True
    turbsim_cache: str | None = None
    extra: dict = field(default_factory=dict)

    def __post_init__(self):
        if not self.speeds:
            raise ValueError("--speeds: no wind speed")
        if not self.seeds:
            raise ValueError("--seeds: no seed")
        if not (math.isfinite(self.tmax) and self.tmax > 0.0):
            raise ValueError(f"--tmax must be a positive number of seconds, found {self.tmax!r}")
        if not (math.isfinite(self.transient) and 0.0 <= self.transient < self.tmax):
            raise ValueError(f"--transient ({self.transient:g} s) must be at least 0 and below --tmax "
                             f"({self.tmax:g} s)")
        self.speeds = tuple(sorted(float(v) for v in self.speeds))
        self.seeds = tuple(int(s) for s in self.seeds)

    def case_dir(self, controller: Controller, speed: float, seed: int) -> Path:
        return Path(self.output).resolve() / "cases" / f"{speed:g}ms_seed{seed}" / controller.folder_name

    def initial_source(self) -> str | None:
        """The parameter file whose operating point starts every case (module docstring)."""
        if self.initial_conditions is not None:
            return str(Path(self.initial_conditions).resolve())
        return next((c.path for c in self.controllers if c.kind == DISCON_PY), None)


def run_campaign(campaign: Campaign, engine: str = "process", jobs: int | None = None,
                 scheduler: str | None = None, progress: bool = True) -> list[dict]:
    """Make the winds, fly every case and return the case records (in grid order: controllers, speeds,
    seeds), each with its ``split`` for its controller."""
    from tqdm import tqdm

    from ..openfast.deck import Deck
    from ..openfast.discovery import find_openfast, find_turbsim
    from ..openfast.initial_conditions import for_range_case
    from ..study.executors import open_executor

    find_openfast()  # fail before any worker starts, naming the missing executable
    find_turbsim()
    model = str(Path(campaign.model).resolve())
    deck = Deck.read(model)
    source = campaign.initial_source()
    ps = None
    if source is not None:
        from ..params.parameter_file import load
        ps = load(source)
    initial = {v: for_range_case(model, v, ps) for v in campaign.speeds}
    grid = [(v, s) for v in campaign.speeds for s in campaign.seeds]
    records: dict[tuple[str, float, int], dict] = {}
    with open_executor(engine, jobs, scheduler) as executor:
        winds: dict[tuple[float, int], str] = {}
        wind_tasks = [WindTask(v, s, campaign.turbulence_class, deck.hub_height, deck.rotor_diameter, campaign.tmax,
                               campaign.turbsim_cache) for v, s in grid]
        with tqdm(total=len(wind_tasks), desc="dlc: TurbSim winds", unit="wind", disable=not progress,
                  file=sys.stderr) as bar:
            for t, f in _completed(executor, make_wind, wind_tasks, engine == "serial"):
                winds[(t.speed, t.seed)] = f.result()
                bar.update()
        tasks = [CaseTask(model, c, v, s, campaign.turbulence_class, winds[(v, s)], campaign.tmax, campaign.transient,
                          str(campaign.case_dir(c, v, s)), initial[v], campaign.reuse)
                 for v, s in grid for c in campaign.controllers]  # case by case: a stopped campaign's done
        # cases are complete comparisons (every controller on the same wind), and a rerun reuses them
        with tqdm(total=len(tasks), desc="dlc: OpenFAST cases", unit="case", disable=not progress,
                  file=sys.stderr) as bar:
            for t, f in _completed(executor, run_case_task, tasks, engine == "serial"):
                try:
                    record = f.result()
                except Exception as e:  # noqa: BLE001 - one failed run (an unstable controller, OpenFAST's
                    # error) is reported as such; the campaign goes on and the cached runs stay
                    record = failed_record(t, e)
                    print(f"dlc: {t.name} failed: {e}", file=sys.stderr)
                record["split"] = ("training" if is_training(t.controller, t.speed, t.seed, campaign.training)
                                   else "held-out")
                records[(t.controller.label, t.speed, t.seed)] = record
                bar.set_postfix_str(f"{t.name}{' (cached)' if record['reused'] else ''}")
                bar.update()
    campaign.extra["initial_conditions"] = {f"{v:g}": initial[v].describe() for v in campaign.speeds}
    campaign.extra["initial_conditions_file"] = source
    return [records[(c.label, v, s)] for c in campaign.controllers for v, s in grid]


def _completed(executor, fn, tasks: Sequence, one_by_one: bool):
    """(task, finished future) of ``fn(task)`` for every task, as they finish; ``one_by_one`` (this process
    runs each call when it is submitted) submits each only when the previous one is reported, so a progress
    bar moves with the work."""
    from concurrent.futures import as_completed
    if one_by_one:
        for t in tasks:
            yield t, executor.submit(fn, t)
        return
    futures = {executor.submit(fn, t): t for t in tasks}
    for f in as_completed(futures):
        yield futures[f], f
