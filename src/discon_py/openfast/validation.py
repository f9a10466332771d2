"""The built-in simulator against OpenFAST on the same case (``discon-py validate``).

For each (wind speed, seed) of a small grid, one TurbSim field drives both:
OpenFAST flies the model with the discon_py library (:func:`.case.run_case`),
and the built-in simulator flies the parameter file's own plant with the same
library in the loop (:func:`discon_py.sim.callbacks.library_step_fn`), on the
field's rotor-effective wind (:func:`discon_py.sim.wind.read_turbsim`: the
rotor-equivalent average of ``u`` over three blades sampling the field at the
case's initial rotor speed, so the built-in rotor feels the 3P that OpenFAST's
blades do), with the field's vertical shear across the disc at each time (the rotor's tilt moment,
:mod:`discon_py.plant.rotor_aerodynamics`), and in OpenFAST's sea (:func:`openfast_waves`).  Both start from the same
initial conditions, and the statistics are taken over the same window after the transient.

The table gives, per case and quantity (generator speed, blade pitch, platform
pitch, tower-base fore-aft moment, electrical power), the mean and the STD of
each simulator and their ratio built-in / OpenFAST; :data:`TARGETS` are the
agreement the built-in simulator aims at.  The USFLOWT platform of the paper
cannot be validated this way: no OpenFAST model of it is public.
"""
from __future__ import annotations

import copy
import json
import math
import os
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np

from ..plant.frame import pitch_centre_surge, reference_point_surge



@dataclass(frozen=True)
class Quantity:
    """One compared quantity: a time-series column, its label, the scale from SI to the unit shown, and
    whether its comparisons count in the targets (``counted``) or are only shown, with the reason."""

    column: str
    label: str
    scale: float
    unit: str
    counted: bool = True
    why_shown_only: str = ""


#: the compared quantities: mean and STD of each, and the DEL of :data:`DEL_QUANTITIES`
QUANTITIES: tuple[Quantity, ...] = (
    Quantity("generator_speed", "generator speed", 60.0 / (2.0 * math.pi), "rpm"),
    Quantity("blade_pitch", "blade pitch", 180.0 / math.pi, "deg"),
    Quantity("platform_pitch", "platform pitch", 180.0 / math.pi, "deg"),
    Quantity("tower_base_moment", "tower-base fore-aft moment", 1e-6, "MN m"),
    Quantity("electrical_power", "electrical power", 1e-6, "MW", counted=False,
             why_shown_only="both loops fly the same torque law, so power is a fixed function of the generator "
                            "speed (P = eta tau_g(omega) omega): its agreement is the speed's, not more evidence"),
    Quantity("platform_surge", "platform surge", 1.0, "m", counted=False,
             why_shown_only="not one of the validated quantities: the surge of the reference point at still-water "
                            "level (OpenFAST's PtfmSurge; the built-in pitch-centre surge moved there)"),
)
#: the quantities whose damage-equivalent load is compared (Woehler exponent m = 4, N_eq = the kept seconds:
#: :func:`discon_py.sim.metrics.damage_equivalent_load`)
DEL_QUANTITIES: tuple[str, ...] = ("tower_base_moment",)
#: the agreement aimed at on held-out cases: |ratio - 1| of every counted mean, STD and DEL, and the
#: band of the average of the counted STD ratios over all held-out comparisons (no bias)
TARGETS = {"mean": 0.03, "std": 0.10, "del": 0.10, "std_bias": (0.97, 1.03)}
#: a case's split: used by a fit, identification run or choice (``training``) or not (``held-out``)
SPLITS = ("training", "held-out")


@dataclass
class ValidationCase:
    wind_speed: float
    seed: int
    openfast: object  # TimeSeries
    builtin: object  # TimeSeries
    transient: float
    pitch_centre_height: float = 0.0  # z_rc [m]: where the built-in plant's surge is taken
    split: str = "held-out"  # one of SPLITS

    def __post_init__(self):
        if self.split not in SPLITS:
            raise ValueError(f"a validation case's split is one of {', '.join(SPLITS)}, not {self.split!r}")

    @property
    def name(self) -> str:
        return f"{self.wind_speed:g} m/s, seed {self.seed}"

    def series(self, label: str, column: str) -> np.ndarray:
        """``column`` of the ``"builtin"`` or ``"openfast"`` run after the transient; the built-in surge
        at the reference point at still-water level, x_rc - z_rc sin(phi), as OpenFAST's PtfmSurge is."""
        window = (self.builtin if label == "builtin" else self.openfast).window(self.transient)
        if label == "builtin" and column == "platform_surge":
            return reference_point_surge(window[column], window["platform_pitch"], self.pitch_centre_height)
        return window[column]

    def statistics(self) -> dict[str, dict[str, float]]:
        """{quantity: {mean_builtin, mean_openfast, std_builtin, std_openfast[, del_builtin, del_openfast]}}
        after the transient, for every one of :data:`QUANTITIES` (the DELs for :data:`DEL_QUANTITIES`, in
        the unit shown)."""
        from ..sim.metrics import damage_equivalent_load
        out = {}
        for q in QUANTITIES:
            row = {}
            for label in ("builtin", "openfast"):
                kept = self.series(label, q.column) * q.scale
                kept = kept[np.isfinite(kept)]
                row[f"mean_{label}"] = float(kept.mean()) if kept.size else float("nan")
                row[f"std_{label}"] = float(kept.std()) if kept.size else float("nan")
                if q.column in DEL_QUANTITIES:
                    seconds = float(self._kept_seconds(label))
                    row[f"del_{label}"] = (damage_equivalent_load(kept, seconds) if kept.size > 2 and seconds > 0
                                           else float("nan"))
            out[q.column] = row
        return out

    def _kept_seconds(self, label: str) -> float:
        t = (self.builtin if label == "builtin" else self.openfast).window(self.transient)["time"]
        return float(t[-1] - t[0]) if len(t) > 1 else 0.0


def run_validation(model: str | os.PathLike, params_path: str | os.PathLike, speeds: Sequence[float],
                   seeds: Sequence[int], tmax: float, transient: float, out: str | os.PathLike,
                   turbulence_class: str = "B", progress: bool = True, reuse: bool = True,
                   turbsim_cache=None, training: Sequence[tuple[float, int]] = (),
                   controller_path: str | os.PathLike | None = None) -> list[ValidationCase]:
    """Run the grid in both simulators and write ``validation.md``, ``validation.json`` and one
    overlay figure per case into ``out``.

    A case is ``training`` when the parameter file's ``provenance.training_cases`` lists it, or
    ``training`` does ((speed, seed) pairs), and ``held-out`` otherwise.

    ``controller_path``: the parameter file whose controller the library flies in both loops (default:
    ``params_path``, which always gives the built-in plant), so that two plants can be judged against the
    same OpenFAST runs.

    With ``reuse``, a case's OpenFAST run comes from the result cache (:mod:`.result_cache`) when one
    with the same key inputs (deck, controller as the library reads it, wind, time, initial conditions,
    executable) ran before: the built-in plant's own parameters can then be changed and compared in
    seconds."""
    from ..harness.library import Library
    from ..plant.frame import pitch_centre_height
    from ..sim import callbacks, simulator, wind as wind_module
    from .case import WindSpec, resolve_wind, run_case
    from .controllers import discon_py_controller
    from .deck import Deck
    from .discovery import find_openfast
    from .figure import plot_cases
    from .initial_conditions import for_case

    from ..params.parameter_file import load
    openfast = find_openfast()
    ps = load(params_path)  # the built-in plant
    out = Path(out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    deck = Deck.read(model)  # read once: each case configures its own copy
    library = Library()
    cases = []
    grid = [(v, s) for v in speeds for s in seeds]
    from tqdm import tqdm
    with tqdm(grid, desc="validate: cases", unit="case", disable=not progress, file=sys.stderr) as bar:
        for v, s in bar:
            bar.set_postfix_str(f"{v:g} m/s, seed {s}")
            folder = out / f"{v:g}ms_seed{s}"
            setup = discon_py_controller(controller_path or params_path, folder / "openfast")
            controller = setup.parameters
            wind = resolve_wind(WindSpec("turbulent", float(v), int(s), turbulence_class), deck, tmax,
                                turbsim_cache)  # the runner's cache: the same seed is the same field
            initial = for_case(model, float(v), controller)
            result = run_case(model, setup, wind, tmax, folder / "openfast", transient=transient, initial=initial,
                              name="discon_py", progress=progress, openfast=openfast, cache=None if reuse else False,
                              deck=Deck(copy.deepcopy(deck.fst_vt), deck.source))
            output, series = result.output, result.series  # reused from the result cache when it is the same
            # the blades sample the field at the case's initial rotor speed: the 3P of OpenFAST's rotor
            omega = initial.rotor_speed if initial.rotor_speed is not None else ps["rated_rotor_speed"]
            w = wind_module.read_turbsim(wind.path, float(ps["rotor_radius"]), float(ps["hub_height"]),
                                         rotor_speed=float(omega))
            x0 = initial_state(ps, initial, w, deck)
            sea = openfast_waves(deck, output, ps)
            turbine = callbacks.open_library_turbine(controller, folder / "builtin", library)
            try:
                builtin = simulator.simulate(ps, w, tmax, 0.01,
                                             step_fn=callbacks.library_step_fn(turbine, controller),
                                             initial=x0, controller_name="discon_py library", waves=sea)
            finally:
                turbine.close()
            is_training = any(p.provenance.is_training(float(v), int(s)) for p in (ps, controller)) or any(
                math.isclose(float(v), float(tv)) and int(s) == int(ts) for tv, ts in training)
            case = ValidationCase(float(v), int(s), series, builtin, transient, pitch_centre_height(ps.values),
                                  split="training" if is_training else "held-out")
            cases.append(case)
            plot_cases([("OpenFAST", series), ("built-in", builtin)], folder / "overlay.png", transient,
                       title=f"{Path(model).stem}: built-in against OpenFAST, {wind.describe()}")
    write_tables(cases, out, model, params_path, tmax, transient)
    return cases


def openfast_waves(deck, out, ps):
    """The waves of an OpenFAST run (its output ``out``) for the built-in plant, or None (still water)
    when the model has no waves at the platform's reference point.

    HydroDyn's own first-order excitation where the run output it (``B1WvsF1xi``, ``B1WvsM1yi``:
    :data:`.deck.WAVE_EXCITATION_CHANNELS`, which :meth:`.deck.Deck.configure` switches on), the pitch
    moment moved from the still-water reference point to the pitch centre z_rc; otherwise the run's
    ``Wave1Elev`` through the parameter file's WAMIT table (:func:`discon_py.plant.waves.from_elevation`),
    or None without such a table.  The excitation is the better source: SeaState's sea repeats every
    ``WaveTMax`` (850 s in the VolturnUS-S model), so the transform of a shorter record, which takes
    that record as periodic, is wrong near its ends (at t = 0 of a 400 s case it gave +0.28 MN of surge
    force where HydroDyn applied -0.65 MN), and that start kicks the platform's lightly damped surge
    mode for the whole run."""
    from ..plant import waves
    from ..plant.frame import pitch_centre_height
    from .deck import WAVE_EXCITATION_CHANNELS
    sea = deck.fst_vt.get("SeaState", {})
    at_origin = [float(sea.get(k, [0.0])[0]) for k in ("WaveElevxi", "WaveElevyi")] == [0.0, 0.0]
    if int(deck.fst_vt["Fst"].get("CompSeaSt", 0)) != 1 or int(sea.get("WaveMod", 0)) == 0:
        return None
    z_rc = pitch_centre_height(ps.values)
    state = f"WaveMod {sea.get('WaveMod')}, Hs {sea.get('WaveHs')} m, Tp {sea.get('WaveTp')} s"
    if all(c in out for c in WAVE_EXCITATION_CHANNELS):
        force, moment = (np.asarray(out.si(c), dtype=float) for c in WAVE_EXCITATION_CHANNELS)
        time = np.asarray(out.si("Time"), dtype=float)
        elevation = np.asarray(out.si("Wave1Elev"), dtype=float) if "Wave1Elev" in out else np.zeros_like(time)
        return waves.WaveSeries(time, elevation, force, moment - z_rc * force,
                                f"HydroDyn's first-order excitation in {Path(out.path).name} "
                                f"({', '.join(WAVE_EXCITATION_CHANNELS)}; {state})")
    table = waves.excitation_table(ps)
    if table is None or "Wave1Elev" not in out or not at_origin:
        return None
    return waves.from_elevation(table, out["Time"], out["Wave1Elev"], z_rc,
                                f"OpenFAST's Wave1Elev of {Path(out.path).name} ({state}) through "
                                f"{Path(table.source).name}")


def initial_state(ps, initial, w, deck=None):
    """The built-in plant's state at OpenFAST's initial conditions ``initial`` (the rest at the plant's
    steady state in the wind ``w``'s first speed); OpenFAST's initial surge is the reference point's at
    still-water level, the plant's the pitch centre's (:func:`pitch_centre_surge`).  With the OpenFAST
    ``deck``, the tower starts at its ElastoDyn ``TTDspFA`` (without, at the plant's steady deflection)."""
    from ..plant.frame import pitch_centre_height
    from ..plant.layout import X
    from ..plant.model import Plant
    from ..plant.structure_mass import modelled_degrees_of_freedom
    surge_modelled, _, tower_modelled = modelled_degrees_of_freedom(ps.values)
    plant = Plant.from_parameters(ps)
    x0 = plant.equilibrium(float(w.speed[0])).state()
    x0[X.rotor_speed] = initial.rotor_speed
    x0[X.blade_pitch] = initial.blade_pitch
    x0[X.platform_pitch] = initial.platform_pitch
    if initial.platform_surge is not None and surge_modelled:
        x0[X.platform_surge] = pitch_centre_surge(initial.platform_surge, x0[X.platform_pitch],
                                                  pitch_centre_height(ps.values))
    if deck is not None and tower_modelled:
        x0[X.tower_deflection] = float(deck.fst_vt["ElastoDyn"].get("TTDspFA", 0.0) or 0.0)
    return x0


def _ratio(built: float, reference: float) -> float:
    return built / reference if reference else float("nan")


def comparisons(cases: Sequence[ValidationCase], statistics: dict[str, dict] | None = None) -> list[dict]:
    """One record per (case, quantity, statistic) of :data:`QUANTITIES`: the two values, their ratio
    built-in / OpenFAST, whether the comparison counts in the targets (a counted quantity on a held-out
    case) and whether it is within its target.  ``statistics``: {case name: its
    :meth:`ValidationCase.statistics`} where already computed."""
    records = []
    for c in cases:
        st_case = statistics[c.name] if statistics is not None else c.statistics()
        for q in QUANTITIES:
            st = st_case[q.column]
            for statistic in ("mean", "std", "del"):
                if f"{statistic}_openfast" not in st:
                    continue
                ratio = _ratio(st[f"{statistic}_builtin"], st[f"{statistic}_openfast"])
                records.append({"case": c.name, "wind_speed": c.wind_speed, "seed": c.seed, "split": c.split,
                                "quantity": q.column, "unit": q.unit, "statistic": statistic,
                                "builtin": st[f"{statistic}_builtin"], "openfast": st[f"{statistic}_openfast"],
                                "ratio": ratio, "within": bool(abs(ratio - 1.0) <= TARGETS[statistic]),
                                "counted": bool(q.counted and c.split == "held-out")})
    return records


def summary(records: Sequence[dict]) -> dict:
    """The targets' verdict over the counted comparisons (held-out cases, counted quantities)."""
    counted = [r for r in records if r["counted"]]
    std_ratios = [r["ratio"] for r in counted if r["statistic"] == "std" and math.isfinite(r["ratio"])]
    bias = float(np.mean(std_ratios)) if std_ratios else float("nan")
    low, high = TARGETS["std_bias"]
    by_statistic = {}
    for statistic in ("mean", "std", "del"):
        rows = [r for r in counted if r["statistic"] == statistic]
        by_statistic[statistic] = {"met": sum(r["within"] for r in rows), "of": len(rows)}
    return {"counted": len(counted), "met": sum(r["within"] for r in counted), "by_statistic": by_statistic,
            "std_ratio_average": bias, "std_bias_met": bool(low <= bias <= high),
            "held_out_cases": len({r["case"] for r in records if r["split"] == "held-out"}),
            "training_cases": len({r["case"] for r in records if r["split"] == "training"})}


def write_tables(cases: Sequence[ValidationCase], out: Path, model, params_path, tmax: float,
                 transient: float) -> Path:
    """``validation.md`` (the cases with their split, then one table per quantity) and ``validation.json``
    (``cases``: each with its ``split`` and statistics; ``comparisons``; ``summary``)."""
    statistics = {c.name: c.statistics() for c in cases}  # the DELs' rainflow counts once per case
    records = comparisons(cases, statistics)
    verdict = summary(records)
    low, high = TARGETS["std_bias"]
    lines = ["# The built-in simulator against OpenFAST", "",
             f"Model `{model}`, parameters `{params_path}`, the discon_py library in both loops; {tmax:g} s per "
             f"case, statistics after {transient:g} s.  Ratio = built-in / OpenFAST.  Targets, on held-out cases "
             f"only: every counted mean within {TARGETS['mean']:.0%}, every counted STD within "
             f"{TARGETS['std']:.0%}, the tower-base DEL (m = 4) within {TARGETS['del']:.0%}, and the average of "
             f"the counted STD ratios between {low:g} and {high:g} (no bias).", "",
             "Waves in the built-in plant: " + "; ".join(sorted({str(c.builtin.meta.get("waves", "still water"))
                                                                  for c in cases})) + ".", "",
             "## Cases", "",
             "A case is *training* when the parameter file's `provenance.training_cases` lists it (a fit, an "
             "identification run or a design choice used it) and *held-out* otherwise; training cases are "
             "shown and never counted.", "",
             "| case | split |", "| --- | --- |"]
    lines += [f"| {c.name} | {c.split} |" for c in cases]
    lines.append("")
    by_case = {c.name: c for c in cases}
    for q in QUANTITIES:
        heading = f"## {q.label} [{q.unit}]"
        lines += [heading + ("" if q.counted else " (shown, not counted)"), ""]
        if not q.counted:
            lines += [f"Not counted: {q.why_shown_only}.", ""]
        has_del = q.column in DEL_QUANTITIES
        header = "| case | split | mean built-in | mean OpenFAST | ratio | STD built-in | STD OpenFAST | ratio |"
        rule = "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |"
        if has_del:
            header += " DEL built-in | DEL OpenFAST | ratio |"
            rule += " ---: | ---: | ---: |"
        lines += [header, rule]
        for name in by_case:
            rows = {r["statistic"]: r for r in records if r["case"] == name and r["quantity"] == q.column}
            cells = [name, by_case[name].split]
            for statistic in ("mean", "std", "del"):
                if statistic not in rows:
                    continue
                r = rows[statistic]
                mark = "" if r["within"] else (" (missed)" if r["counted"] else " (beyond)")
                cells += [f"{r['builtin']:.4g}", f"{r['openfast']:.4g}", f"{r['ratio']:.3f}{mark}"]
            lines.append("| " + " | ".join(cells) + " |")
        lines.append("")
    bs = verdict["by_statistic"]
    lines += [f"Targets met on {verdict['held_out_cases']} held-out case(s): {verdict['met']} of {verdict['counted']} "
              f"counted comparisons (means {bs['mean']['met']} of {bs['mean']['of']}, STDs {bs['std']['met']} of "
              f"{bs['std']['of']}, DELs {bs['del']['met']} of {bs['del']['of']}); average STD ratio "
              f"{verdict['std_ratio_average']:.3f} ({'within' if verdict['std_bias_met'] else 'outside'} "
              f"{low:g}-{high:g}).  {verdict['training_cases']} training case(s) shown, not counted.", ""]
    path = out / "validation.md"
    path.write_text("\n".join(lines))
    (out / "validation.json").write_text(json.dumps(
        {"model": str(model), "parameters": str(params_path), "tmax": tmax, "transient": transient,
         "targets": TARGETS,
         "cases": [{"wind_speed": c.wind_speed, "seed": c.seed, "split": c.split, "statistics": statistics[c.name]}
                   for c in cases],
         "comparisons": records, "summary": verdict}, indent=1))
    return path


def read_cases(path: str | os.PathLike) -> list[dict]:
    """The ``cases`` of a ``validation.json`` (each with ``wind_speed``, ``seed``, ``split`` and
    ``statistics``), checked: a file without them or with an unknown split is refused naming it."""
    from ..errors import ParameterError
    data = json.loads(Path(path).read_text())
    cases = data.get("cases") if isinstance(data, dict) else None
    if not isinstance(cases, list):
        raise ParameterError(str(path), "cases", "a list of validation cases", "missing key")
    for i, c in enumerate(cases):
        if not isinstance(c, dict) or c.get("split") not in SPLITS:
            raise ParameterError(str(path), f"cases[{i}].split", " or ".join(SPLITS),
                                 c.get("split", "missing key") if isinstance(c, dict) else c)
    return cases


def parse_case(text: str) -> tuple[float, int]:
    """``SPEED:SEED`` (``14:1001``) -> (14.0, 1001); a ValueError names the text."""
    try:
        speed, seed = str(text).split(":")
        return float(speed), int(seed)
    except ValueError:
        raise ValueError(f"--training: expected SPEED:SEED such as 14:1001, found {text!r}") from None


def cli_validate(args) -> int:
    """``discon-py validate --model MODEL.fst PARAMS [--speeds 14 17 20] [--seeds 1001 1002] [--tmax 400]``."""
    import sys

    from ..cli_values import parse_seeds, parse_speeds
    from ..errors import error_message
    from .command import _errors
    try:
        speeds = list(parse_speeds(args.speeds) or ())
        seeds = list(parse_seeds(args.seeds) or ())
        training = [parse_case(x) for x in (getattr(args, "training", None) or [])]
        cases = run_validation(args.model, args.params, speeds, seeds, float(args.tmax), float(args.transient),
                               args.output, args.turbulence_class, progress=not args.no_progress,
                               reuse=not getattr(args, "no_reuse", False), training=training,
                               controller_path=getattr(args, "controller", None))
        diagnostics = None
        if getattr(args, "diagnostics", False):
            from .validation_diagnostics import write_diagnostics
            diagnostics, _ = write_diagnostics(cases, Path(args.output), args.params)
    except _errors() as e:
        print(error_message("validate", e), file=sys.stderr)
        return 2
    print((Path(args.output) / "validation.md").read_text(), end="")
    print(f"wrote {Path(args.output) / 'validation.md'} ({len(cases)} cases)")
    if diagnostics is not None:
        print(diagnostics.read_text(), end="")
        print(f"wrote {diagnostics}")
    return 0
