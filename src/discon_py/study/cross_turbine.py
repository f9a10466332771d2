"""The study on several turbines: one report with the cross-turbine verdicts and a section per turbine.

``discon-py study A.yaml B.yaml C.yaml -o DIR`` (:func:`discon_py.study.runner.run_studies`)
writes each turbine's own report directory (:func:`discon_py.study.report.write_report`)
into ``DIR/<file stem>/`` and, with :func:`write_report`, into ``DIR``:

* ``report.md``: the set-up, the table of the paper's findings' verdicts per
  turbine (which finding holds on which turbine), the table of every
  criterion per turbine (yes / no / not tested), then one section per turbine
  (its grid, reference speed and bands, its skipped controllers with their
  reasons, its summary table and its findings with criteria and evidence);
* ``verdicts.json``: the same verdicts and criteria, per turbine;
* ``cases.csv``: every turbine's cases, with a leading ``turbine`` column
  (the file stem).

Verdicts are computed per turbine from its own metrics by
:func:`discon_py.study.report.result_findings` (the paper's claims, generic
criteria on the turbine's own bands); nothing here is written in advance.
"""
from __future__ import annotations

import json
from pathlib import Path
from typing import Sequence

from . import report

MARK = {True: "yes", False: "no", None: "not tested"}


def turbine_key(result) -> str:
    """The short name of a turbine in the tables: its parameter file's stem."""
    return Path(result.params_source).stem


def _findings(results) -> list[list[report.Finding]]:
    return [report.result_findings(r) for r in results]


def verdict_table(results: Sequence, findings: list[list[report.Finding]] | None = None) -> list[str]:
    """| finding | claim | verdict on each turbine |."""
    findings = _findings(results) if findings is None else findings
    keys = [turbine_key(r) for r in results]
    lines = ["| finding | the paper's claim (short) | " + " | ".join(f"`{k}`" for k in keys) + " |",
             "|---|---|" + "---|" * len(keys)]
    for j, f in enumerate(findings[0]):
        cells = [fs[j].verdict for fs in findings]
        lines.append(f"| {f.number} | {report.SHORT_CLAIMS.get(f.number, '')} | " + " | ".join(cells) + " |")
    return lines


def check_table(results: Sequence, findings: list[list[report.Finding]] | None = None) -> list[str]:
    """| finding | criterion | yes / no / not tested on each turbine |."""
    findings = _findings(results) if findings is None else findings
    keys = [turbine_key(r) for r in results]
    lines = ["| finding | criterion | " + " | ".join(f"`{k}`" for k in keys) + " |",
             "|---|---|" + "---|" * len(keys)]
    for j, f in enumerate(findings[0]):
        for m, c in enumerate(f.checks):
            cells = [MARK[fs[j].checks[m].passed] for fs in findings]
            lines.append(f"| {f.number} | {c.name} | " + " | ".join(cells) + " |")
    return lines


def _turbine_section(result, findings: list[report.Finding], folder: Path | None, outdir: Path) -> list[str]:
    t = result.turbine
    key = turbine_key(result)
    name = t.name if t is not None else key
    bad = sum(1 for r in result.rows if r["status"] != "ok")
    ref = report.result_reference_speed(result)
    lines = [f"## {name} (`{key}`)", ""]
    if folder is not None:
        try:
            rel = Path(folder).resolve().relative_to(outdir.resolve())
        except ValueError:
            rel = Path(folder)
        lines += [f"Full report (figures, per-speed tables, tuning notes): [{rel}/report.md]({rel}/report.md).", ""]
    lines += [f"- parameters: `{result.params_source}`"]
    if t is not None:
        lines.append(f"- own grid: {t.describe()}")
    lines += [f"- run: {result.spec.describe()}",
              f"- tower-base normaliser (Baseline mean at {ref:g} m/s): {result.tower_normaliser / 1e6:.3f} MN m"
              + (f"; {result.normaliser_note}" if result.normaliser_note else ""),
              f"- cases: {len(result.rows)}, diverged {bad}; {result.case_seconds:.1f} s of case time, "
              f"{result.tuning_seconds:.1f} s tuning", ""]
    lines += report.skipped_section(result)
    lines += [f"### Summary ({key})", ""] + report.summary_table(result.rows) + [""]
    lines += [f"### Findings ({key})", ""]
    for f in findings:
        lines += [f"**Finding {f.number}: {f.verdict}**", ""]
        for c in f.checks:
            lines.append(f"- {c.criterion}: **{MARK[c.passed]}** ({c.evidence})")
        lines.append("")
    return lines


def write_report(results: Sequence, outdir, folders: Sequence | None = None) -> list[Path]:
    """Write the cross-turbine ``report.md``, ``verdicts.json`` and ``cases.csv`` into ``outdir``
    (``folders``: where each turbine's own report is, for the links); returns the files."""
    if not results:
        raise ValueError("a cross-turbine report needs at least one turbine's study")
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    folders = list(folders) if folders is not None else [None] * len(results)
    findings = _findings(results)
    keys = [turbine_key(r) for r in results]
    first = results[0]
    files = []

    rows = [dict(r, turbine=k) for result, k in zip(results, keys) for r in result.rows]
    files.append(report.write_cases_csv(rows, outdir / "cases.csv", leading=("turbine",)))

    facts = {"turbines": [{
        "key": k, "parameters": r.params_source, "name": r.turbine.name if r.turbine is not None else k,
        "speeds": list(r.spec.speeds), "reference_speed": report.result_reference_speed(r),
        "bands": {"low_max": report.result_bands(r).low_max, "high_min": report.result_bands(r).high_min},
        "cases": len(r.rows), "skipped": dict(r.skipped),
        "findings": [{"number": f.number, "verdict": f.verdict,
                      "checks": [{"name": c.name, "passed": c.passed, "criterion": c.criterion,
                                  "evidence": c.evidence} for c in f.checks]} for f in fs]}
        for k, r, fs in zip(keys, results, findings)],
        "wall_seconds": first.wall_seconds, "engine": first.engine, "machine": first.machine}
    path = outdir / "verdicts.json"
    path.write_text(json.dumps(facts, indent=1) + "\n")
    files.append(path)

    spec = first.spec
    lines = [f"# Controller study on {len(results)} turbines", "",
             "The paper's controller comparison (shared/reference/study.md) re-run on each turbine's own wind "
             "speeds (every integer speed between its rated and cut-out wind speed, discon_py.study.grid), its "
             "controllers tuned from its own parameter file.  Each finding is the paper's claim, in the paper's "
             "wording (written for its DTU 10 MW turbine), tested by the same generic criteria on every turbine: "
             "the bands \"just above rated\" and \"high winds\" and the tower normaliser's reference speed are "
             "the turbine's own.", "",
             "## Set-up", ""]
    for k, r in zip(keys, results):
        lines.append(f"- `{k}`: {r.turbine.name if r.turbine is not None else k}: wind speeds "
                     f"{', '.join(f'{v:g}' for v in r.spec.speeds)} m/s; {r.spec.describe()}"
                     + (f"; skipped: {', '.join(report.label_of(r.rows, c) for c in r.skipped)}" if r.skipped
                        else ""))
    lines += [f"- seeds {', '.join(str(s) for s in spec.seeds)}; {spec.duration:g} s per case, first "
              f"{spec.discard:g} s discarded; ballast {spec.ballast_mode.replace('_', ' ')}",
              f"- engine: {first.engine}; machine: {first.machine}",
              f"- run time: {first.wall_seconds:.1f} s wall clock for all {len(results)} turbines "
              f"({sum(len(r.rows) + len(r.reference_rows) for r in results)} cases, "
              f"{sum(r.tuning_seconds for r in results):.1f} s tuning)", "",
              "## Verdicts across turbines", ""]
    lines += verdict_table(results, findings)
    lines += ["", "Verdicts: confirmed / partly confirmed / not confirmed by the criteria below; \"where tested\" "
                  "when the grid or a skipped controller left some criteria untested.", "",
              "## Criteria across turbines", ""]
    lines += check_table(results, findings)
    lines += ["", "The criteria with this turbine's numbers and evidence are in each turbine's section.", ""]
    for r, fs, folder in zip(results, findings, folders):
        lines += _turbine_section(r, fs, folder, outdir)
    lines += ["## Files", "",
              "- `cases.csv`: every turbine's cases (leading column `turbine`, the file stem)",
              "- `verdicts.json`: the verdicts and criteria per turbine",
              "- " + ", ".join(f"`{Path(f).name}/`" for f in folders if f is not None)
              + ": each turbine's own report directory"]
    path = outdir / "report.md"
    path.write_text("\n".join(lines) + "\n")
    files.append(path)
    return files
