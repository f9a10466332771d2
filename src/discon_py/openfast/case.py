"""One OpenFAST case end to end, and a comparison of controllers on the same wind.

:func:`run_case`: copy the model into the case folder with the controller,
the wind, ``TMax`` and initial conditions (:mod:`.deck`), run OpenFAST
(:mod:`.run`), read its output (:mod:`.output`), compute the built-in study's
per-case metrics over ``t >= transient`` with
:func:`discon_py.sim.metrics.case_metrics`, and write beside the deck:

* ``metrics.json``: the case (model, controller, wind, times, initial
  conditions, run time) and every metric in SI units with its unit;
* ``metrics.md``: the same as a table for people;
* ``timeseries.png``: generator speed, blade pitch, platform pitch, torque.

:func:`compare`: the same wind (one TurbSim field) and the same initial
conditions for every controller, one folder per controller, and
``compare.md`` / ``compare.json`` / ``compare.png`` with a row per controller.

The tower-base metrics ``tower_std``/``tower_max`` are the study's
normalised ones (by its Baseline's mean moment at 12 m/s) and stay NaN here;
``tower_std_moment``, ``tower_max_moment`` and ``tower_del`` are in N m.
"""
from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence

import numpy as np

from .controllers import ControllerSetup
from .initial_conditions import InitialConditions

METRICS_JSON, METRICS_MD, FIGURE = "metrics.json", "metrics.md", "timeseries.png"

#: the comparison table's columns: (metric, header, scale from SI, format)
COMPARE_COLUMNS: tuple[tuple[str, str, float, str], ...] = (
    ("speed_std_rpm", "gen. speed STD [rpm]", 1.0, ".3f"),
    ("speed_std", "gen. speed STD [% rated]", 100.0, ".2f"),
    ("overspeed", "peak overspeed [%]", 100.0, ".1f"),
    ("power_mean", "mean power [MW]", 1e-6, ".2f"),
    ("pitch_travel", "pitch travel [deg]", 180.0 / math.pi, ".0f"),
    ("torque_travel", "torque travel [MN m]", 1e-6, ".1f"),
    ("platform_pitch_mean", "platform pitch mean [deg]", 180.0 / math.pi, ".2f"),
    ("platform_pitch_std", "platform pitch STD [deg]", 180.0 / math.pi, ".3f"),
    ("tower_std_moment", "tower-base My STD [MN m]", 1e-6, ".1f"),
    ("tower_del", "tower-base DEL [MN m]", 1e-6, ".1f"),
    ("wind_mean", "hub wind mean [m/s]", 1.0, ".2f"),
)


@dataclass(frozen=True)
class WindSpec:
    """The wind of a case: ``steady`` (speed), ``turbulent`` (TurbSim) or ``file`` (path)."""

    kind: str
    speed: float | None = None  # m/s: the steady or mean speed (None for a file of unknown mean)
    seed: int | None = None
    turbulence_class: str = "B"
    path: Path | None = None  # .bts or uniform wind file

    def describe(self) -> str:
        if self.kind == "steady":
            return f"steady {self.speed:g} m/s"
        if self.kind == "turbulent":
            return (f"IEC NTM class {self.turbulence_class}, {self.speed:g} m/s, seed {self.seed} "
                    f"(TurbSim {self.path.name if self.path else ''})").replace(" ()", "")
        return f"wind file {self.path}" + (f" (mean {self.speed:g} m/s)" if self.speed else "")


@dataclass
class CaseResult:
    """A finished case: its folder, output, study time series and metrics."""

    name: str
    case_dir: Path
    fst: Path
    controller: ControllerSetup
    wind: WindSpec
    initial: InitialConditions
    output: object  # OpenFASTOutput
    series: object  # TimeSeries
    metrics: dict[str, float]
    info: dict = field(default_factory=dict)


def resolve_wind(wind: WindSpec, deck, tmax: float, cache_dir=None) -> WindSpec:
    """A turbulent wind gets its ``.bts`` (TurbSim, cached); other winds are returned as they are."""
    if wind.kind != "turbulent" or wind.path is not None:
        return wind
    from . import turbsim
    spec = turbsim.TurbulenceSpec.for_rotor(wind.speed, wind.seed, wind.turbulence_class, deck.hub_height,
                                            deck.rotor_diameter, tmax)
    return WindSpec("turbulent", wind.speed, wind.seed, wind.turbulence_class, turbsim.generate(spec, cache_dir))


def apply_wind(deck, wind: WindSpec) -> None:
    """Set the deck's InflowWind for ``wind`` (turbulent winds resolved first)."""
    if wind.kind == "steady":
        deck.set_steady_wind(wind.speed)
    else:
        deck.set_wind_file(wind.path)


def _library_log(case_dir: Path, name: str):
    from .output import read_library_log
    path = case_dir / f"{name}.discon_py.tsv"
    return read_library_log(path) if path.is_file() else None


def run_case(model: str | os.PathLike, controller: ControllerSetup, wind: WindSpec, tmax: float,
             case_dir: str | os.PathLike, transient: float = 100.0, initial: InitialConditions | None = None,
             name: str | None = None, progress: bool = True, openfast: str | os.PathLike | None = None,
             deck=None, cable_segments: int | None = None, cache=None) -> CaseResult:
    """Run one case in ``case_dir`` and write its metrics and figure (see the module docstring).

    OpenFAST's output files are cached (:mod:`.result_cache`, keyed on the written deck and every file
    it names, the controller and the executable): a case whose key inputs are those of an earlier run
    gets that run's files copied into ``case_dir`` instead of running OpenFAST again.  ``cache``: a
    :class:`~.result_cache.ResultCache` or folder, None for the default one, False for no cache."""
    from ..sim import metrics as metrics_module
    from .deck import Deck
    from .figure import plot_cases
    from .initial_conditions import for_case
    from .output import read_output, to_time_series

    if not tmax > transient:
        raise ValueError(f"--tmax ({tmax:g} s) must be longer than --transient ({transient:g} s)")
    model = Path(model).resolve()
    case_dir = Path(case_dir).resolve()
    name = name or controller.kind
    deck = deck if deck is not None else Deck.read(model)
    if initial is None:
        initial = for_case(model, wind.speed, controller.parameters)
    actuator_info = deck.configure(controller, tmax, initial, cable_segments=cable_segments)
    apply_wind(deck, wind)
    inputs = _cache_inputs(deck, name, controller, openfast, cache)  # before the deck's names become the case's
    fst = deck.write(case_dir, name)
    run, cache_info = _run_cached(inputs, fst, controller, openfast, progress, tmax, cache)
    out = read_output(fst.with_suffix(".outb"))
    log = _library_log(case_dir, name)
    ts = to_time_series(out, meta={"controller": controller.label, "model": str(model)})
    values = metrics_module.case_metrics(ts, controller.rated_generator_speed, transient)
    values["speed_std_rpm"] = values["speed_std"] * controller.rated_generator_speed * 60.0 / (2.0 * math.pi)
    if log is not None and "fault" in log:
        kept = log["time"] >= transient - 1e-9
        values["fault_steps"] = float(np.count_nonzero(log["fault"][kept]))
    else:  # OpenFAST does not output the controller's fault code: unknown without the library's log
        values["fault_steps"] = float("nan")
    values.update(actuator_metrics(out, transient))
    info = {
        "model": str(model), "case_folder": str(case_dir), "fst": str(fst),
        "controller": controller.label, "library": str(controller.library),
        "controller_input": str(controller.input_file), "controller_source": str(controller.source),
        "rated_generator_speed": controller.rated_generator_speed,
        "wind": wind.describe(), "wind_file": str(wind.path) if wind.path else None,
        "tmax": float(tmax), "transient": float(transient), "dt": float(deck.fst_vt["Fst"]["DT"]),
        "initial_conditions": {k: getattr(initial, k) for k in ("blade_pitch", "rotor_speed", "platform_pitch",
                                                                 "platform_surge")},
        "initial_conditions_source": initial.source,
        "wall_seconds": run.wall_seconds, "openfast_log": str(run.log), "result_cache": cache_info,
        "library_log": str(case_dir / f"{name}.discon_py.tsv") if log is not None else None,
        "platform_actuators": actuator_info,
    }
    result = CaseResult(name, case_dir, fst, controller, wind, initial, out, ts, values, info)
    write_case_files(result)
    plot_cases([(controller.label, ts)], case_dir / FIGURE, transient,
               title=f"{model.stem}: {controller.label}, {wind.describe()}")
    return result


RUN_RECORD = "openfast_run.json"


def _snapshot(folder: Path) -> dict[str, tuple[int, int]]:
    return {str(p.relative_to(folder)): (p.stat().st_mtime_ns, p.stat().st_size)
            for p in folder.rglob("*") if p.is_file()}


def _store(cache):
    """The result cache a ``cache`` argument of :func:`run_case` names, or None for none."""
    from . import result_cache
    store = result_cache.default_cache("openfast") if cache is None else cache
    if store is False or store is None:
        return None
    return store if isinstance(store, result_cache.ResultCache) else result_cache.ResultCache(store)


def _cache_inputs(deck, name: str, controller: ControllerSetup, openfast, cache) -> dict | None:
    """The key inputs of the case (:func:`.result_cache.openfast_inputs`), taken from the deck as read and
    configured, before :meth:`.deck.Deck.write` renames its files to the case's: every module file, blade
    file, airfoil polar and data file the model names enters by its bytes.  None without a cache."""
    from . import result_cache
    from .discovery import find_openfast
    if _store(cache) is None:
        return None
    exe = Path(openfast) if openfast is not None else find_openfast()
    return result_cache.openfast_inputs(deck, name, controller, exe)


def _run_cached(inputs: dict | None, fst: Path, controller: ControllerSetup, openfast, progress: bool,
                tmax: float, cache):
    """Run OpenFAST on the written ``fst``, or restore an earlier identical run's files from the result
    cache (:mod:`.result_cache`); (RunResult, what the cache did)."""
    import shutil

    from . import result_cache
    from .discovery import find_openfast
    from .run import RunResult, run_openfast

    exe = Path(openfast) if openfast is not None else find_openfast()
    description = f"OpenFAST {controller.label}"
    store = _store(cache)
    if store is None or inputs is None:
        return run_openfast(fst, exe, progress=progress, description=description, tmax=tmax), {"used": False}
    case_dir = fst.parent
    ran: list = []

    def produce(folder: Path) -> None:
        before = _snapshot(case_dir)
        run = run_openfast(fst, exe, progress=progress, description=description, tmax=tmax)
        ran.append(run)
        for rel, stamp in _snapshot(case_dir).items():  # what the run wrote: outputs, logs, the library's log
            if before.get(rel) != stamp:
                (folder / rel).parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(case_dir / rel, folder / rel)
        (folder / RUN_RECORD).write_text(json.dumps(
            {"wall_seconds": run.wall_seconds, "simulated_seconds": run.simulated_seconds,
             "log": str(run.log.relative_to(case_dir))}))

    entry = result_cache.cached_run(inputs, produce, store)
    record = json.loads((entry / RUN_RECORD).read_text())
    if ran:
        return ran[0], {"used": True, "reused": False, "entry": str(entry)}
    for p in sorted(entry.rglob("*")):
        rel = p.relative_to(entry)
        if not p.is_file() or rel.name in (RUN_RECORD, result_cache.MANIFEST):
            continue
        target = case_dir / rel
        st = p.stat()
        if target.is_file() and (target.stat().st_size, target.stat().st_mtime_ns) == (st.st_size, st.st_mtime_ns):
            continue  # already this run's file (a case folder run again)
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(p, target)
    run = RunResult(case_dir / record["log"], float(record["wall_seconds"]), float(record["simulated_seconds"]))
    return run, {"used": True, "reused": True, "entry": str(entry)}


#: MoorDyn's fairlead tension channels of the model (N after SI conversion)
FAIRLEAD_TENSIONS = ("FAIRTEN1", "FAIRTEN2", "FAIRTEN3")


def actuator_metrics(out, transient: float) -> dict[str, float]:
    """Fairlead tension extremes (MoorDyn's FairTen channels) and the ballast StC forces' mean
    (ServoDyn's SStC<k>_Fzi) over ``t >= transient``, where the output has them."""
    t = out["Time"]
    kept = t >= transient - 1e-9
    values: dict[str, float] = {}
    tensions = [out.si(c)[kept] for c in FAIRLEAD_TENSIONS if c in out.channels]
    if tensions:
        values["fairlead_tension_min"] = float(min(x.min() for x in tensions))
        values["fairlead_tension_max"] = float(max(x.max() for x in tensions))
    k = 1
    while f"SStC{k}_Fzi" in out.channels:
        values[f"ballast_stc{k}_force_mean"] = float(np.mean(out.si(f"SStC{k}_Fzi")[kept]))
        k += 1
    return values


def _metric_units() -> dict[str, tuple[str, str]]:
    from ..sim.metrics import METRICS
    units = {m.name: (m.unit, m.description) for m in METRICS}
    units["speed_std_rpm"] = ("rpm", "generator speed STD")
    units["fairlead_tension_min"] = ("N", "smallest MoorDyn fairlead tension")
    units["fairlead_tension_max"] = ("N", "largest MoorDyn fairlead tension")
    for k in range(1, 5):
        units[f"ballast_stc{k}_force_mean"] = ("N", f"mean vertical force of ballast StC {k} (ServoDyn)")
    return units


def write_case_files(result: CaseResult) -> None:
    """``metrics.json`` and ``metrics.md`` of a case."""
    units = _metric_units()
    doc = {"case": result.info,
           "metrics": {k: (None if not math.isfinite(v) else v) for k, v in result.metrics.items()},
           "units": {k: units.get(k, ("", ""))[0] for k in result.metrics}}
    (result.case_dir / METRICS_JSON).write_text(json.dumps(doc, indent=2) + "\n")
    lines = [f"# OpenFAST case: {result.controller.label}", "",
             f"- model: `{result.info['model']}`",
             f"- controller: {result.controller.label}, `{result.controller.input_file}`",
             f"- wind: {result.wind.describe()}",
             f"- TMax {result.info['tmax']:g} s, metrics over t >= {result.info['transient']:g} s",
             f"- initial conditions: {result.initial.describe()}",
             f"- OpenFAST wall time {result.info['wall_seconds']:.0f} s", "",
             "| metric | value | unit | description |", "| --- | ---: | --- | --- |"]
    for k, v in result.metrics.items():
        unit, text = units.get(k, ("", ""))
        lines.append(f"| `{k}` | {v:.6g} | {unit} | {text} |")
    (result.case_dir / METRICS_MD).write_text("\n".join(lines) + "\n")


def compare_table(results: Sequence[CaseResult]) -> str:
    """A Markdown table with one row per case (:data:`COMPARE_COLUMNS`)."""
    head = "| controller | " + " | ".join(h for _, h, _, _ in COMPARE_COLUMNS) + " |"
    rule = "| --- | " + " | ".join("---:" for _ in COMPARE_COLUMNS) + " |"
    rows = [head, rule]
    for r in results:
        cells = []
        for key, _, scale, fmt in COMPARE_COLUMNS:
            v = r.metrics.get(key, float("nan"))
            cells.append(format(v * scale, fmt) if math.isfinite(v) else "n/a")
        rows.append(f"| {r.controller.label} | " + " | ".join(cells) + " |")
    return "\n".join(rows) + "\n"


def compare(model: str | os.PathLike, controllers: Sequence[ControllerSetup], wind: WindSpec, tmax: float,
            out_dir: str | os.PathLike, transient: float = 100.0, progress: bool = True,
            openfast=None, turbsim_cache=None, initial: InitialConditions | None = None,
            cache=None) -> list[CaseResult]:
    """Every controller on the same wind and initial conditions; writes ``compare.md/json/png``
    (``cache``: :func:`run_case`'s)."""
    from .deck import Deck
    from .figure import plot_cases
    from .initial_conditions import for_case

    model = Path(model).resolve()
    out_dir = Path(out_dir).resolve()
    wind = resolve_wind(wind, Deck.read(model), tmax, turbsim_cache)
    if initial is None:
        ps = next((c.parameters for c in controllers if c.parameters is not None), None)
        initial = for_case(model, wind.speed, ps)
    results = [run_case(model, c, wind, tmax, out_dir / c.kind, transient, initial, progress=progress,
                        openfast=openfast, cache=cache) for c in controllers]
    text = (f"# {model.stem}: {', '.join(r.controller.label for r in results)}\n\n"
            f"Wind: {wind.describe()}; TMax {tmax:g} s; metrics over t >= {transient:g} s; "
            f"initial conditions {initial.describe()}.\n\n" + compare_table(results))
    (out_dir / "compare.md").write_text(text)
    (out_dir / "compare.json").write_text(json.dumps(
        {"wind": wind.describe(), "tmax": tmax, "transient": transient,
         "cases": {r.controller.kind: {"case": r.info, "metrics": {k: (v if math.isfinite(v) else None)
                                                                    for k, v in r.metrics.items()}}
                   for r in results}}, indent=2) + "\n")
    plot_cases([(r.controller.label, r.series) for r in results], out_dir / "compare.png", transient,
               title=f"{model.stem}: {wind.describe()}")
    return results
