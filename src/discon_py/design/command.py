"""``discon-py init MODEL.fst -o turbine.yaml [--rosco DISCON.IN] [--plant PLANT.yaml] ...``: a controller
designed for an OpenFAST floating model.

1. The plant: ``discon-py identify`` of the model (written beside the output as ``<stem>.plant.yaml``), the
   controller's structure and ratings from the model's ROSCO DISCON.IN converted (or ``--plant``: an
   identified file made before, no OpenFAST run).
2. The derived inputs (:mod:`.rules`), then the optimizer's (:mod:`.optimizer`) on the built-in simulator
   over the training winds (:class:`.objective.TrainingCases`) against the declared objective
   (:class:`.objective.Objective`).
3. The file: the best controller, and in its ``provenance`` the objective, the training cases, every
   derived value with its rule, every chosen value with its bounds and start, and the optimizer's trace.
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path
from typing import Any


def _identified_plant(args, started: float) -> Path:
    from ..identify.command import _default_cache, _openfast_version, controller_parameters, rosco_input
    from ..identify.plant_file import identify, write
    from ..openfast.deck import Deck
    from ..openfast.discovery import find_openfast
    output = Path(args.output)
    plant = output.with_name(output.stem + ".plant.yaml")
    deck = Deck.read(args.model)
    controller = controller_parameters(deck, args.rosco, args.table, None)
    exe = find_openfast()

    def report(name: str, reused: bool) -> None:
        if not args.no_progress:
            print(f"  identify: {'reused' if reused else 'ran'} {name} ({time.perf_counter() - started:.0f} s)",
                  file=sys.stderr, flush=True)
    ident = identify(args.model, controller, Path(args.cache) if args.cache else _default_cache(), exe, report,
                     rosco_input(deck, args.rosco), workers=max(1, int(args.jobs or os.cpu_count() or 1)))
    data_dir = Path(args.data_dir) if args.data_dir else output.parent / "data"
    return write(ident, controller, plant, None, _openfast_version(exe), data_dir)


def design_file(plant_path: str | os.PathLike, output: str | os.PathLike, training, objective,
                evaluations: int, workers: int | None, progress=None,
                rosco: tuple[str, str] | None = None, compensation: str = "auto") -> tuple[Path, Any]:
    """Design from an identified plant file and write the controller file (validated, then renamed into place);
    ``rosco`` = (its DISCON.IN, its libdiscon.so): the reference the design is measured against (else the
    optimizer's start); ``compensation`` ``auto`` searches with pitch compensation and keeps the mode of the
    lowest J at the best point, a mode (pitch, torque, dual) searches with that mode alone."""
    from ..params import parameter_file
    from . import optimizer, space
    from .rules import RULES
    output = Path(output).resolve()
    output.parent.mkdir(parents=True, exist_ok=True)
    base = parameter_file.load(plant_path)
    ruled, derived = space.with_rules(base)
    if compensation != "auto":
        if compensation not in space.COMPENSATION_ALTERNATIVES:
            raise ValueError(f"--compensation: one of auto, {', '.join(space.COMPENSATION_ALTERNATIVES)}, found "
                             f"{compensation!r}")
        ruled = ruled.replace(compensation=compensation)
    with tempfile.TemporaryDirectory(dir=output.parent, prefix=".init-") as tmp:
        ruled_path = Path(tmp) / "ruled.yaml"
        ruled.write(ruled_path)
        reference_cases = None
        if rosco is not None:
            from . import rosco_reference
            reference_cases = rosco_reference.evaluate(plant_path, rosco[0], rosco[1], training,
                                                       workers=max(1, int(workers or os.cpu_count() or 1)))
        result = optimizer.optimise(ruled, str(ruled_path), training, objective, evaluations, workers, progress,
                                    reference_cases, choose_compensation=compensation == "auto")
    final = space.controller(ruled.replace(compensation=result.compensation), result.best_point)
    if "torque_transition_kp" in final.values and final.values["torque_law"] == "tsr_tracking":
        derived.update({k: final.values[k] for k in ("torque_transition_kp", "torque_transition_ki",
                                                     "tsr_reference_frequency")})
    derived["compensation"] = result.compensation
    derived["compensation_ramp_start"] = final.values["compensation_ramp_start"]
    derived["compensation_ramp_end"] = final.values["compensation_ramp_end"]
    provenance = dict(base.provenance.raw)
    cases = [c for c in provenance.get("training_cases", [])]
    cases += [{"wind_speed": v, "seed": s, "use": "design (built-in simulator wind)"} for v, s in training.cases()]
    provenance["training_cases"] = cases
    provenance["generated_by"] = "discon-py init"
    provenance["plant"] = os.path.relpath(Path(plant_path).resolve(), output.parent)
    provenance["design"] = {
        "objective": {**result.objective.to_dict(),
                      "definition": "J = -100 (E/E_R - 1) + tower_del_weight 100 (D/D_R - 1) "
                      "+ shaft_del_weight 100 (S/S_R - 1) + pitch_travel_weight 100 (T/T_R - 1) "
                      "+ constraint_weight 100 [per-bin power, peaks, shaft and thrust DELs, pitch travel] "
                      "+ soft_constraint_weight 100 mean over bins [peaks, speed STD], each bound held margin "
                      "inside, R the reference "
                      "(discon_py.design.objective)"},
        "training": training.to_dict(),
        "derived": {k: {"value": v, "rule": ("--compensation" if k == "compensation" and compensation != "auto" else
                                             RULES.get(k, _RAMP_RULES.get(k, "set by discon_py.design.space")))}
                    for k, v in derived.items()},
        "chosen": {var.name: {"value": result.best_point[var.name], "bounds": [var.lower, var.upper],
                              "start": var.start, "meaning": var.meaning} for var in result.variables},
        "optimizer": {"method": "CMA-ES (cma)", "seed": optimizer.SEED, "sigma0": optimizer.SIGMA0,
                      "evaluations": result.evaluations, "merit": result.best_merit},
        "compensation": {"chosen": result.compensation,
                         "rule": ("the mode of the lowest J at the best point (searched with pitch compensation); "
                                  "the others flown on the training winds at the same point"
                                  if compensation == "auto" else "--compensation: searched with this mode alone"),
                         "alternatives": result.alternatives},
        "reference": {"name": result.reference_name, "what": _REFERENCE[result.reference_name],
                      "figures": result.reference.figures(), "bins": result.reference.bins},
        "start_figures": result.start.figures(),
        "result_figures": result.best.figures(),
        "result_bins": result.best.bins,
        "trace": result.trace,
    }
    ps = final.with_provenance(_plain(provenance))  # refused before anything is written
    ps.write(output, header=f"Controller designed by `discon-py init` on the plant {provenance['plant']}\n"
                            "(provenance.design: the objective, the training winds, every derived and chosen value, "
                            "the optimizer's trace; do not edit by hand)")
    return output, result


_REFERENCE = {"rosco": "the model's ROSCO DISCON.IN with ROSCO's libdiscon.so on the built-in simulator, on the "
                       "training winds (discon_py.design.rosco_reference)",
              "start": "the optimizer's start point (no ROSCO to compare against)"}

_RAMP_RULES = {"compensation_ramp_start": "ramp_start_ratio x turbine.rated_wind_speed (chosen)",
               "compensation_ramp_end": "compensation_ramp_start + ramp_width_ratio x turbine.rated_wind_speed "
                                        "(chosen)",
               "pi_mode": "one (omega_pi, zeta_pi): the optimizer's",
               "compensation": "searched with pitch, then the mode of the lowest J (provenance.design.compensation)",
               "m_beta_min": "the m_beta bound of the optimizer", "peak_shaving": "on: the thrust peak is shaved"}


def relocated_plant(plant: str, source: str | os.PathLike, output: str | os.PathLike) -> str:
    """A designed file's ``provenance.plant`` (relative to the file ``source``'s folder) as the same plant
    file seen from the folder of ``output``, the file written from it (``vary``, ``select``)."""
    target = (Path(source).resolve().parent / plant).resolve()
    return os.path.relpath(target, Path(output).resolve().parent)


def _plain(x):
    """YAML-safe builtins (numpy scalars and tuples made plain)."""
    import numpy as np
    if isinstance(x, dict):
        return {str(k): _plain(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_plain(v) for v in x]
    if isinstance(x, np.generic):
        return x.item()
    return x


def _mean_wind(wind_class: str) -> float:
    """V_ave of ``--wind-class``: an IEC class (I, II, III) or a mean wind speed in m/s."""
    from ..dlc.wind_distribution import IEC_CLASS_MEAN, WindDistribution
    key = str(wind_class).strip().upper()
    if key in IEC_CLASS_MEAN:
        return IEC_CLASS_MEAN[key]
    try:
        return WindDistribution(float(key)).mean
    except ValueError:
        raise ValueError(f"--wind-class: a wind class must be I, II, III or a mean wind speed in m/s, found "
                         f"{wind_class!r}") from None


def _rosco_reference_inputs(args) -> tuple[str, str] | None:
    """(DISCON.IN, libdiscon.so) of the model's ROSCO, or None with a note when ROSCO or the file is missing."""
    from ..openfast import rosco_files
    from ..openfast.deck import Deck
    try:
        library = rosco_files.library()
    except rosco_files.RoscoNotFound as e:
        print(f"discon-py init: note: {e}; the design is measured against its own start instead of ROSCO",
              file=sys.stderr)
        return None
    path = Path(args.rosco) if args.rosco else Deck.read(args.model).model_discon_in
    if not path.is_file():
        print(f"discon-py init: note: no ROSCO input at {path}; the design is measured against its own start "
              "instead of ROSCO", file=sys.stderr)
        return None
    return str(path), str(library)


def cli_init(args: argparse.Namespace) -> int:
    from ..errors import ParameterError, TuningError, error_message
    from ..openfast.deck import DeckError
    from ..openfast.run import OpenFASTError
    from ..identify.experiments import IdentificationError
    from ..params import parameter_file
    from .objective import Objective, TrainingCases
    started = time.perf_counter()
    try:
        plant = Path(args.plant) if args.plant else _identified_plant(args, started)
        base = parameter_file.load(plant)
        v = base.values
        seeds = tuple(int(s) for s in args.seeds) if args.seeds else (101, 102)
        training = TrainingCases.spanning(float(v["cut_in_wind_speed"]), float(v["cut_out_wind_speed"]),
                                          seeds=seeds, duration=float(args.duration))
        objective = Objective(mean_wind=_mean_wind(args.wind_class))

        def progress(done: int, total: int, best: float) -> None:
            if not args.no_progress:
                print(f"  design: {done}/{total} candidates, best J {best:.3f} "
                      f"({time.perf_counter() - started:.0f} s)", file=sys.stderr, flush=True)
        path, result = design_file(plant, args.output, training, objective, int(args.evaluations), args.jobs,
                                   progress, _rosco_reference_inputs(args), compensation=args.compensation)
    except (ParameterError, TuningError, DeckError, IdentificationError, OpenFASTError, OSError, ValueError,
            RuntimeError) as e:
        print(error_message("init", e), file=sys.stderr)
        return 2
    ref, best = result.reference, result.best
    print(f"wrote {path}: J {result.best_merit:.3f} after {result.evaluations} candidates in "
          f"{time.perf_counter() - started:.0f} s; against the {result.reference_name}: energy "
          f"{best.energy / ref.energy:.4f}x, "
          f"tower DEL {best.tower_del / ref.tower_del:.4f}x, shaft DEL {best.shaft_del / ref.shaft_del:.4f}x, "
          f"pitch travel "
          f"{best.pitch_travel_rate / ref.pitch_travel_rate:.3f}x (built-in simulator, training winds)")
    return 0
