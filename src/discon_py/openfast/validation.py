"""The built-in simulator against OpenFAST on the same case (``discon-py validate``).

For each (wind speed, seed) of a small grid, one TurbSim field drives both:
OpenFAST flies the model with the discon_py library (:func:`.case.run_case`),
and the built-in simulator flies the parameter file's own plant with the same
library in the loop (:func:`discon_py.sim.callbacks.library_step_fn`), on the
field's rotor-effective wind (:func:`discon_py.sim.wind.read_turbsim`: the
rotor-equivalent average of ``u`` over three blades sampling the field at the
case's initial rotor speed, so the built-in rotor feels the 3P that OpenFAST's
blades do), with the field's vertical shear across the disc at each time (the rotor's tilt moment,
:mod:`discon_py.sim.plant`), and in OpenFAST's sea (:func:`openfast_waves`).  Both start from the same
initial conditions, and the statistics are taken over the same window after the transient.

The table gives, per case and quantity (generator speed, blade pitch, platform
pitch, tower-base fore-aft moment, electrical power), the mean and the STD of
each simulator and their ratio built-in / OpenFAST; :data:`TARGETS` are the
agreement the built-in simulator aims at.  The USFLOWT platform of the paper
cannot be validated this way: no OpenFAST model of it is public.
"""
from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np

#: (time-series column, label, scale from SI, unit shown)
QUANTITIES: tuple[tuple[str, str, float, str], ...] = (
    ("generator_speed", "generator speed", 60.0 / (2.0 * math.pi), "rpm"),
    ("blade_pitch", "blade pitch", 180.0 / math.pi, "deg"),
    ("platform_pitch", "platform pitch", 180.0 / math.pi, "deg"),
    ("tower_base_moment", "tower-base fore-aft moment", 1e-6, "MN m"),
    ("electrical_power", "electrical power", 1e-6, "MW"),
)
#: the agreement aimed at: |ratio - 1| of every STD and of every mean of :data:`QUANTITIES`
TARGETS = {"std": 0.15, "mean": 0.05}
#: quantities compared and reported beside :data:`QUANTITIES`, outside the targets' count: the surge of
#: the platform's reference point at still-water level (OpenFAST's PtfmSurge; the built-in plant's
#: pitch-centre surge moved there, :meth:`ValidationCase.series`)
REPORTED: tuple[tuple[str, str, float, str], ...] = (
    ("platform_surge", "platform surge", 1.0, "m"),
)


def reference_point_surge(surge, pitch, z_rc: float):
    """The surge of the still-water reference point (OpenFAST's PtfmSurge) from the plant's pitch-centre
    surge at platform pitch ``pitch``: x_ref = x_rc - z_rc sin(phi) (rigid platform)."""
    return surge - z_rc * np.sin(pitch)


def pitch_centre_surge(surge, pitch, z_rc: float):
    """The plant's pitch-centre surge from the reference point's: x_rc = x_ref + z_rc sin(phi)."""
    return surge + z_rc * np.sin(pitch)


@dataclass
class ValidationCase:
    wind_speed: float
    seed: int
    openfast: object  # TimeSeries
    builtin: object  # TimeSeries
    transient: float
    pitch_centre_height: float = 0.0  # z_rc [m]: where the built-in plant's surge is taken

    def series(self, label: str, column: str) -> np.ndarray:
        """``column`` of the ``"builtin"`` or ``"openfast"`` run after the transient; the built-in surge
        at the reference point at still-water level, x_rc - z_rc sin(phi), as OpenFAST's PtfmSurge is."""
        window = (self.builtin if label == "builtin" else self.openfast).window(self.transient)
        if label == "builtin" and column == "platform_surge":
            return reference_point_surge(window[column], window["platform_pitch"], self.pitch_centre_height)
        return window[column]

    def statistics(self) -> dict[str, dict[str, float]]:
        """{quantity: {mean_builtin, mean_openfast, std_builtin, std_openfast}} after the transient, for
        :data:`QUANTITIES` and :data:`REPORTED`."""
        out = {}
        for column, _, scale, _ in QUANTITIES + REPORTED:
            row = {}
            for label in ("builtin", "openfast"):
                kept = self.series(label, column) * scale
                kept = kept[np.isfinite(kept)]
                row[f"mean_{label}"] = float(kept.mean()) if kept.size else float("nan")
                row[f"std_{label}"] = float(kept.std()) if kept.size else float("nan")
            out[column] = row
        return out


def run_validation(model: str | os.PathLike, params_path: str | os.PathLike, speeds: Sequence[float],
                   seeds: Sequence[int], tmax: float, transient: float, out: str | os.PathLike,
                   turbulence_class: str = "B", progress: bool = True, reuse: bool = True,
                   turbsim_cache=None) -> list[ValidationCase]:
    """Run the grid in both simulators and write ``validation.md``, ``validation.json`` and one
    overlay figure per case into ``out``.

    With ``reuse``, a case's OpenFAST run comes from the result cache (:mod:`.result_cache`) when one
    with the same key inputs (deck, controller as the library reads it, wind, time, initial conditions,
    executable) ran before: the built-in plant's own parameters can then be changed and compared in
    seconds."""
    from ..harness.library import Library
    from ..params.actuator_geometry import pitch_centre_height
    from ..sim import callbacks, simulator, wind as wind_module
    from .case import WindSpec, resolve_wind, run_case
    from .controllers import discon_py_controller
    from .deck import Deck
    from .discovery import find_openfast
    from .figure import plot_cases
    from .initial_conditions import for_case

    openfast = find_openfast()
    out = Path(out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    deck = Deck.read(model)
    library = Library()
    cases = []
    for v in speeds:
        for s in seeds:
            folder = out / f"{v:g}ms_seed{s}"
            setup = discon_py_controller(params_path, folder / "openfast")
            ps = setup.parameters
            wind = resolve_wind(WindSpec("turbulent", float(v), int(s), turbulence_class), deck, tmax,
                                turbsim_cache)  # the runner's cache: the same seed is the same field
            initial = for_case(model, float(v), ps)
            result = run_case(model, setup, wind, tmax, folder / "openfast", transient=transient, initial=initial,
                              name="discon_py", progress=progress, openfast=openfast, cache=None if reuse else False)
            output, series = result.output, result.series  # reused from the result cache when it is the same
            # the blades sample the field at the case's initial rotor speed: the 3P of OpenFAST's rotor
            omega = initial.rotor_speed if initial.rotor_speed is not None else ps["rated_rotor_speed"]
            w = wind_module.read_turbsim(wind.path, float(ps["rotor_radius"]), float(ps["hub_height"]),
                                         rotor_speed=float(omega))
            x0 = initial_state(ps, initial, w, deck)
            sea = openfast_waves(deck, output, ps)
            turbine = callbacks.open_library_turbine(ps, folder / "builtin", library)
            try:
                builtin = simulator.simulate(ps, w, tmax, 0.01, step_fn=callbacks.library_step_fn(turbine, ps),
                                             initial=x0, controller_name="discon_py library", waves=sea)
            finally:
                turbine.close()
            case = ValidationCase(float(v), int(s), series, builtin, transient, pitch_centre_height(ps.values))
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
    ``Wave1Elev`` through the parameter file's WAMIT table (:func:`discon_py.sim.waves.from_elevation`),
    or None without such a table.  The excitation is the better source: SeaState's sea repeats every
    ``WaveTMax`` (850 s in the VolturnUS-S model), so the transform of a shorter record, which takes
    that record as periodic, is wrong near its ends (at t = 0 of a 400 s case it gave +0.28 MN of surge
    force where HydroDyn applied -0.65 MN), and that start kicks the platform's lightly damped surge
    mode for the whole run."""
    from ..params.actuator_geometry import pitch_centre_height
    from ..sim import waves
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
    from ..params.actuator_geometry import pitch_centre_height
    from ..sim.plant import Plant, Q, X
    plant = Plant.from_parameters(ps)
    x0 = plant.equilibrium(float(w.speed[0])).state()
    x0[X.rotor_speed] = initial.rotor_speed
    x0[X.blade_pitch] = initial.blade_pitch
    x0[X.platform_pitch] = initial.platform_pitch
    if initial.platform_surge is not None and plant.q[Q.inverse_mass] != 0.0:  # surge is modelled
        x0[X.platform_surge] = pitch_centre_surge(initial.platform_surge, x0[X.platform_pitch],
                                                  pitch_centre_height(ps.values))
    if deck is not None and plant.q[Q.inverse_mass + 8] != 0.0:  # the tower mode is modelled
        x0[X.tower_deflection] = float(deck.fst_vt["ElastoDyn"].get("TTDspFA", 0.0) or 0.0)
    return x0


def write_tables(cases: Sequence[ValidationCase], out: Path, model, params_path, tmax: float,
                 transient: float) -> Path:
    """``validation.md`` (one table per quantity) and ``validation.json``."""
    lines = ["# The built-in simulator against OpenFAST", "",
             f"Model `{model}`, parameters `{params_path}`, the discon_py library in both loops; {tmax:g} s per "
             f"case, statistics after {transient:g} s.  Ratio = built-in / OpenFAST; the target is every STD "
             f"within {TARGETS['std']:.0%} and every mean within {TARGETS['mean']:.0%}.", "",
             "Waves in the built-in plant: " + "; ".join(sorted({str(c.builtin.meta.get("waves", "still water"))
                                                                  for c in cases})) + ".", ""]
    records = []
    missed = {True: 0, False: 0}  # by "counted in the targets"
    statistics = [c.statistics() for c in cases]
    for (column, label, _, unit), counted in [(q, True) for q in QUANTITIES] + [(q, False) for q in REPORTED]:
        lines += [f"## {label} [{unit}]" + ("" if counted else " (reported beside the targets)"), "",
                  "| case | mean built-in | mean OpenFAST | ratio | STD built-in | STD OpenFAST | ratio |",
                  "| --- | ---: | ---: | ---: | ---: | ---: | ---: |"]
        mark = " (missed)" if counted else " (beyond)"
        for c, st_case in zip(cases, statistics):
            st = st_case[column]
            rm = st["mean_builtin"] / st["mean_openfast"] if st["mean_openfast"] else float("nan")
            rs = st["std_builtin"] / st["std_openfast"] if st["std_openfast"] else float("nan")
            ok_m = abs(rm - 1.0) <= TARGETS["mean"]
            ok_s = abs(rs - 1.0) <= TARGETS["std"]
            missed[counted] += (not ok_m) + (not ok_s)
            lines.append(f"| {c.wind_speed:g} m/s, seed {c.seed} | {st['mean_builtin']:.4g} | "
                         f"{st['mean_openfast']:.4g} | {rm:.3f}{'' if ok_m else mark} | "
                         f"{st['std_builtin']:.4g} | {st['std_openfast']:.4g} | {rs:.3f}{'' if ok_s else mark} |")
            records.append({"quantity": column, "unit": unit, "wind_speed": c.wind_speed, "seed": c.seed, **st,
                            "mean_ratio": rm, "std_ratio": rs, "in_targets": counted})
        lines.append("")
    total = 2 * len(QUANTITIES) * len(cases)
    beside = 2 * len(REPORTED) * len(cases)
    lines += [f"Targets met: {total - missed[True]} of {total} comparisons.  Reported beside them ("
              f"{', '.join(label for _, label, _, _ in REPORTED)}): {beside - missed[False]} of {beside} within "
              "the same bounds.", ""]
    path = out / "validation.md"
    path.write_text("\n".join(lines))
    (out / "validation.json").write_text(json.dumps({"model": str(model), "parameters": str(params_path),
                                                     "tmax": tmax, "transient": transient, "targets": TARGETS,
                                                     "rows": records}, indent=1))
    return path


def cli_validate(args) -> int:
    """``discon-py validate --model MODEL.fst PARAMS [--speeds 14,17,20] [--seeds 1,2] [--tmax 400]``."""
    import sys

    from .command import _errors
    try:
        speeds = [float(x) for x in str(args.speeds).split(",") if x.strip()]
        seeds = [int(x) for x in str(args.seeds).split(",") if x.strip()]
        cases = run_validation(args.model, args.params, speeds, seeds, float(args.tmax), float(args.transient),
                               args.output, args.turbulence_class, progress=not args.no_progress,
                               reuse=not getattr(args, "no_reuse", False))
    except _errors() as e:
        print(f"discon-py validate: error: {e}", file=sys.stderr)
        return 2
    print((Path(args.output) / "validation.md").read_text(), end="")
    print(f"wrote {Path(args.output) / 'validation.md'} ({len(cases)} cases)")
    return 0
