"""The study's report directory (:func:`write_report`), one module per part:

* ``cases.csv`` (:mod:`.cases_csv`): one row per case (controller, wind speed, seed, status and
  every metric of :mod:`discon_py.sim.metrics`, header ``name [unit]``);
* ``summary.md`` (:mod:`.markdown`, tables in :mod:`.tables`): the summary table, one row per
  controller over all its cases;
* ``fig4_detuning.png``, ``fig6_parallel_compensation.png``, ``fig7_platform_control.png``,
  ``fig8_mean_power.png`` (:mod:`.figures`): the paper's Figs. 4, 6, 7 and 8 from the simulation;
* ``study.json`` (:mod:`.result`): the grid, the run's facts and the findings' verdicts;
* ``report.md`` (:mod:`.markdown`): everything tied together, with the findings section
  (:mod:`.findings`) and per-wind-speed tables.

Aggregation over the seeds of one wind speed (the figures and the per-speed tables) and over all
of a controller's cases (the summary table): :mod:`.aggregation`.  The paper's findings are
checked by :func:`evaluate_findings` against explicit criteria computed from the metrics.
"""
from __future__ import annotations

import json
from pathlib import Path

from .aggregation import AGGREGATE, OVERSPEED_THRESHOLD, aggregate, aggregator, controllers_in, label_of, speeds_in
from .cases_csv import TEXT_COLUMNS, read_cases_csv, write_cases_csv
from .figures import FIGURES, plot_figures
from .findings import CHECK_NAMES, CLAIMS, SHORT_CLAIMS, Check, Finding, evaluate_findings
from .markdown import report_lines, skipped_section, summary_lines
from .result import findings_digest, result_bands, result_findings, result_reference_speed, study_facts
from .tables import SUMMARY_COLUMNS, per_speed_table, summary_table

__all__ = [
    "AGGREGATE", "CHECK_NAMES", "CLAIMS", "FIGURES", "OVERSPEED_THRESHOLD", "SHORT_CLAIMS", "SUMMARY_COLUMNS",
    "TEXT_COLUMNS", "Check", "Finding", "aggregate", "aggregator", "controllers_in", "evaluate_findings",
    "findings_digest", "label_of", "per_speed_table", "plot_figures", "read_cases_csv", "result_bands",
    "result_findings", "result_reference_speed", "skipped_section", "speeds_in", "summary_table",
    "write_cases_csv", "write_report",
]


def write_report(result, outdir) -> list[Path]:
    """Write the report directory of a :class:`discon_py.study.runner.StudyResult`; returns the files."""
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    files = [write_cases_csv(result.rows, outdir / "cases.csv")]
    choices = result.del_choices.describe()
    files.append(_write_lines(outdir / "summary.md", summary_lines(result, choices)))
    turbine = getattr(result, "turbine", None)
    figures = plot_figures(result.rows, outdir, result_reference_speed(result),
                           turbine.name if turbine is not None else "")
    files += figures
    findings = result_findings(result)
    path = outdir / "study.json"
    path.write_text(json.dumps(study_facts(result, findings, choices), indent=1) + "\n")
    files.append(path)
    files.append(_write_lines(outdir / "report.md", report_lines(result, findings, figures, choices)))
    return files


def _write_lines(path: Path, lines: list[str]) -> Path:
    path.write_text("\n".join(lines) + "\n")
    return path
