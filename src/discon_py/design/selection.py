"""``discon-py select DLC.json -o FILE``: the choice among designed controllers by the design objective
evaluated in OpenFAST.

``discon-py init`` searches on the built-in simulator, which is fast but ranks some trades wrongly: at
10 m/s the IEA 15 MW design's blade pitch compensation made it pitch 1.03 times as much as ROSCO on the
simulator and 1.60 times as much in OpenFAST (docs/results/dlc.md).  A search in OpenFAST is
what WEIS does, at hours a candidate; ``select`` spends OpenFAST only on the last step: ``discon-py dlc``
flies a few candidates (``init``'s files, e.g. one per compensation mode) and the model's ROSCO on
*training* winds, and ``select`` computes each candidate's J (:func:`.objective.merit`, the same objective
and weights as ``init``) against ROSCO from OpenFAST's figures of those runs, then writes the candidate of
the lowest J.

OpenFAST's figures stand for the simulator's one for one (:func:`case_figures`): mean electrical power,
the tower-base and low-speed-shaft DELs (m = 4), pitch travel, the generator speed STD and peak, the peak
platform pitch, and for the thrust DEL (m = 10), the simulator's stand-in for the blade-root DEL, the
blade-root DEL itself.

The written file is the chosen candidate with, in ``provenance``: ``selection`` (the report, the rule,
the objective, the cases, every candidate's J and figures) and the flown winds added to
``training_cases`` (``use: selection (OpenFAST)``), so that a later ``discon-py dlc`` of those winds counts
them as training, never as the held-out evidence.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import sys
from pathlib import Path
from typing import Any

from . import objective as obj

#: what ``use`` the selection's winds get in the written file's ``provenance.training_cases``
SELECTION_USE = "selection (OpenFAST)"


class SelectionError(ValueError):
    """A dlc report that cannot support a choice (no reference, no candidate, a failed reference run)."""


def case_figures(record: dict, rated_generator_speed: float) -> dict[str, float]:
    """:func:`.objective.case_figures`'s figures of one dlc case record (its ``metrics``, SI units); the
    overspeed against ``rated_generator_speed`` (rad/s), the reference's, as the dlc report's."""
    base = {"wind_speed": float(record["wind_speed"]), "seed": int(record["seed"])}
    m = record.get("metrics") or {}
    if record.get("status", "ok") != "ok" or not m:
        return {**base, "failed": 1.0}
    figures = {"power_mean": m["power_mean"], "tower_del": m["del_tower"], "shaft_del": m["del_shaft"],
               "thrust_del": m["del_blade_root"], "pitch_travel": m["pitch_travel"],
               "seconds": m["kept_seconds"], "overspeed": m["generator_speed_max"] / rated_generator_speed - 1.0,
               "platform_pitch_max": m["platform_pitch_peak"], "speed_std": m["generator_speed_std"]}
    finite = all(math.isfinite(float(v)) for v in figures.values())
    return {**base, **{k: float(v) for k, v in figures.items()}, "failed": 0.0 if finite else 1.0}


def evaluate(report: dict, objective: obj.Objective) -> tuple[str, dict[str, obj.Evaluation], list[tuple]]:
    """(the reference's label, every controller's :class:`.objective.Evaluation`, the cases) of a dlc
    report (its dlc.json as a dict)."""
    summary = report.get("summary") or {}
    reference = summary.get("reference")
    labels = [c["label"] for c in report.get("controllers", [])]
    if reference not in labels:
        raise SelectionError("the dlc report has no reference controller: fly the model's ROSCO beside the "
                             "candidates (discon-py dlc ... --rosco)")
    rated = float(summary.get("rated_generator_speed", float("nan")))
    if not (math.isfinite(rated) and rated > 0.0):
        raise SelectionError(f"the dlc report's rated generator speed is {rated!r}")
    speeds = [float(v) for v in report["speeds"]]
    records = report.get("cases", [])
    cases = sorted({(float(r["wind_speed"]), int(r["seed"])) for r in records})
    out = {}
    for label in labels:
        mine = [case_figures(r, rated) for r in records if r["controller"] == label]
        if sorted((c["wind_speed"], c["seed"]) for c in mine) != cases:
            raise SelectionError(f"controller {label!r} was not flown on every case of the report")
        out[label] = obj.aggregate(mine, speeds, objective)
    if out[reference].failed:
        bad = next(c for c in out[reference].cases if c["failed"])
        raise SelectionError(f"the reference {reference} failed at {bad['wind_speed']:g} m/s, seed {bad['seed']} "
                             "(a failed run or a non-finite statistic)")
    return reference, out, cases


def _read(report_path: Path, objective: obj.Objective | None):
    """(the report, the objective, :func:`evaluate`'s result) of one dlc.json."""
    try:
        report = json.loads(report_path.read_text())
        if objective is None:
            mean = ((report.get("summary") or {}).get("distribution") or {}).get("mean", obj.Objective.mean_wind)
            objective = obj.Objective(mean_wind=float(mean))
        return report, objective, evaluate(report, objective)
    except (KeyError, TypeError, AttributeError, json.JSONDecodeError) as e:
        raise SelectionError(f"{report_path}: not a discon-py dlc report (dlc.json): {type(e).__name__}: {e}") from None
    except SelectionError as e:
        raise SelectionError(f"{report_path}: {e}") from None


def choose(report_paths, output: str | os.PathLike,
           objective: obj.Objective | None = None) -> tuple[Path, dict[str, Any]]:
    """Write the discon_py candidate of the lowest J against the reference, among the candidates of one or
    more dlc reports (paths) of the same cases and reference runs, to ``output``; returns (the written
    path, the selection record of its provenance)."""
    from ..params import parameter_file
    from .command import _plain, relocated_plant
    paths = [Path(report_paths)] if isinstance(report_paths, (str, os.PathLike)) else [Path(p) for p in report_paths]
    if not paths:
        raise SelectionError("no dlc report to choose from")
    listed, labels = [], set()
    reference = cases = reference_evaluation = None
    for report_path in paths:
        report, objective, (ref, evaluations, here) = _read(report_path, objective)
        if reference is None:
            reference, cases, reference_evaluation = ref, here, evaluations[ref]
        elif (ref, here) != (reference, cases) or any(
                not math.isclose(v, reference_evaluation.figures()[k], rel_tol=1e-9)
                for k, v in evaluations[ref].figures().items()):
            raise SelectionError(f"{report_path}: its cases or its reference's runs differ from {paths[0]}'s: "
                                 "the reports must fly the same winds with the same reference")
        for c in report["controllers"]:
            if c["label"] == ref or c["kind"] != "discon_py":
                continue
            if c["label"] in labels:
                raise SelectionError(f"{report_path}: a second candidate named {c['label']!r}")
            labels.add(c["label"])
            ev = evaluations[c["label"]]
            figures = {("blade_root_del" if k == "thrust_del" else k): v for k, v in ev.figures().items()}
            listed.append({"label": c["label"], "file": c["path"], "report": report_path,
                           "merit": obj.merit(ev, reference_evaluation, objective),
                           "figures": figures if not ev.failed else {}})
    if not listed:
        raise SelectionError("the dlc report has no discon_py candidate beside the reference")
    best = min(listed, key=lambda c: c["merit"])
    if best["merit"] >= obj.FAILED:
        raise SelectionError("every candidate failed a case of the report")
    chosen = parameter_file.load(best["file"])
    output = Path(output).resolve()
    output.parent.mkdir(parents=True, exist_ok=True)
    provenance = dict(chosen.provenance.raw)
    if isinstance(provenance.get("plant"), str):  # kept pointing at the same plant file from the new folder
        provenance["plant"] = relocated_plant(provenance["plant"], best["file"], output)
    for c in listed:
        c["file"] = os.path.relpath(Path(c["file"]).resolve(), output.parent)
        c["report"] = os.path.relpath(c["report"].resolve(), output.parent)
    record = {"rule": "the candidate of the lowest J in OpenFAST against the reference, on the reports' "
                      "winds (discon_py.design.selection)",
              "reports": [os.path.relpath(p.resolve(), output.parent) for p in paths], "reference": reference,
              "objective": objective.to_dict(), "cases": [[v, s] for v, s in cases],
              "candidates": listed, "chosen": best["label"]}
    provenance["selection"] = record
    provenance["training_cases"] = list(provenance.get("training_cases", [])) + [
        {"wind_speed": v, "seed": s, "use": SELECTION_USE} for v, s in cases]
    ps = chosen.with_provenance(_plain(provenance))
    ps.write(output, header=f"Controller chosen by `discon-py select` from {', '.join(record['reports'])}: "
                            f"{best['label']}, the lowest J in OpenFAST\n(provenance.selection; provenance.design: "
                            "how `discon-py init` designed it; do not edit by hand)")
    return output, record


def cli_select(args: argparse.Namespace) -> int:
    from ..errors import ParameterError, error_message
    try:
        path, record = choose(args.reports, args.output)
    except (SelectionError, ParameterError, OSError, ValueError, KeyError) as e:
        print(error_message("select", e), file=sys.stderr)
        return 2
    for c in sorted(record["candidates"], key=lambda c: c["merit"]):
        print(f"  {c['label']}: J {c['merit']:.3f}")
    print(f"wrote {path}: {record['chosen']}, the lowest J in OpenFAST against {record['reference']} on "
          f"{len(record['cases'])} cases")
    return 0
