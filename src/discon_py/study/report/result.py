"""What the report reads from a study result (:class:`discon_py.study.runner.StudyResult`): its
turbine's bands and reference speed, its findings, and the run facts of ``study.json``."""
from __future__ import annotations

from ..grid import PAPER_BANDS, Bands
from .findings import Finding, evaluate_findings


def result_bands(result) -> Bands:
    """The bands of a study result (the paper's for a result without any)."""
    return getattr(result.spec, "bands", None) or PAPER_BANDS


def result_reference_speed(result) -> float:
    """The tower normaliser's reference speed of a study result [m/s] (the paper's 12 without one)."""
    v = getattr(result.spec, "reference_speed", None)
    return 12.0 if v is None else float(v)


def result_findings(result) -> list[Finding]:
    """The findings of a study result, with its turbine's bands and skipped controllers."""
    return evaluate_findings(result.rows, result_bands(result), getattr(result, "skipped", {}))


def findings_digest(result) -> list[str]:
    return [f"finding {f.number}: {f.verdict}" for f in result_findings(result)]


def study_facts(result, findings: list[Finding], choices: str) -> dict:
    """``study.json``: the grid, the run's facts and the findings' checks."""
    rows = result.rows
    turbine = getattr(result, "turbine", None)
    ref = result_reference_speed(result)
    bands = result_bands(result)
    return {
        "parameters": result.params_source, "grid": result.spec.describe(),
        "turbine": None if turbine is None else {
            "name": turbine.name, "rated_wind_speed": turbine.rated_wind_speed,
            "cut_out_wind_speed": turbine.cut_out_wind_speed, "own_speeds": list(turbine.speeds)},
        "reference_speed": ref, "bands": {"low_max": bands.low_max, "high_min": bands.high_min},
        "skipped": dict(getattr(result, "skipped", {}) or {}),
        "normaliser_note": getattr(result, "normaliser_note", ""),
        "speeds": list(result.spec.speeds), "seeds": list(result.spec.seeds),
        "controllers": list(result.spec.controllers), "duration": result.spec.duration,
        "discard": result.spec.discard, "dt_plant": result.spec.dt_plant,
        "ballast_mode": result.spec.ballast_mode, "engine": result.engine, "machine": result.machine,
        "cases": len(rows), "wall_seconds": result.wall_seconds, "case_seconds": result.case_seconds,
        "tuning_seconds": result.tuning_seconds, "tower_normaliser": result.tower_normaliser,
        "plant": result.plant_facts,
        "del_choices": choices,
        "findings": [{"number": f.number, "verdict": f.verdict, "claim": f.claim,
                      "checks": [{"name": c.name, "criterion": c.criterion, "passed": c.passed,
                                  "evidence": c.evidence} for c in f.checks]} for f in findings],
    }
