"""The report's Markdown: ``summary.md`` (:func:`summary_lines`) and ``report.md``
(:func:`report_lines`), with the sections they share."""
from __future__ import annotations

import math
from pathlib import Path

from .aggregation import aggregate, controllers_in, label_of
from .findings import Finding
from .result import result_bands, result_reference_speed
from .tables import per_speed_table, summary_table


def simulated_plant(facts: dict) -> str:
    """What the built-in plant of a study simulates, from :func:`discon_py.study.runner.plant_facts`."""
    dofs = "platform pitch of eq:ptfm" + (" and surge" if facts.get("surge_modelled") else "")
    tower = "the tower's first fore-aft mode" if facts.get("tower_mode_modelled") else "rigid tower"
    sea = "first-order waves on surge and pitch" if facts.get("waves") else "no waves"
    return f"{dofs}, {tower}, rotor eq:rotor with the Cp/Ct surfaces, actuator models; {sea}"


def summary_lines(result, choices: str) -> list[str]:
    """``summary.md``: the grid, what each column means, the DEL choices, the summary table and the
    skipped controllers."""
    rows = result.rows
    ref = result_reference_speed(result)
    summary = ["# Summary", "",
               f"{result.spec.describe()}; parameters {result.params_source}.", "",
               "Per controller over all its cases: speed STD = mean of the cases' STD of the generator speed / "
               "rated; speed max = largest |speed - rated| / rated of any case; tower STD / max = the tower-base "
               f"fore-aft moment's STD (mean over cases) / maximum (of any case) over the Baseline's mean moment at "
               f"{ref:g} m/s ({result.tower_normaliser / 1e6:.2f} MN m); mean power over all cases; pitch travel = "
               f"sum |d beta| per case (mean); tower DEL combined over the cases as (mean DEL^m)^(1/m); cases "
               f"with a fault code: the law reported a fault in the kept window (e.g. its overspeed shutdown, after "
               f"which the rotor stops and the speed deviation reaches 1); ballast water moved = sum |d m_b| per "
               f"case (mean); cable tension min / max = the smallest / largest line tension of any case (0: a line "
               f"went slack; actuators.cable_tension_max: a winch brake slipped).", "",
               f"DEL choices: {choices}.", ""] + summary_table(rows)
    if getattr(result, "skipped", None):
        summary += [""] + skipped_section(result)
    return summary


def report_lines(result, findings: list[Finding], figures: list[Path], choices: str) -> list[str]:
    """``report.md``: the set-up, controllers, summary, figures, how the cases behaved, the findings
    with their criteria and evidence, the per-wind-speed tables, tuning notes and the files."""
    rows = result.rows
    spec = result.spec
    bad = [r for r in rows if r["status"] != "ok"]
    if getattr(spec, "simulator", "builtin") == "openfast":
        head = ["# Controller study in OpenFAST", "",
                f"The paper's controller comparison (shared/reference/study.md) flown in OpenFAST on the model "
                f"`{spec.model}`, the discon_py DISCON library in the loop, each controller tuned from the "
                f"parameter file; the case folders (deck, output, metrics) are under `{spec.workdir}`.", ""]
        wind_line = (f"- wind: TurbSim IEC 61400-1 NTM class {spec.turbulence_class}, one full field per "
                     f"(speed, seed) shared by all controllers")
    else:
        head = ["# Controller study on the built-in simulator", "",
                "The paper's controller comparison (shared/reference/study.md) re-run on discon_py's reduced-order "
                f"floating-turbine simulator ({simulated_plant(result.plant_facts)}) instead of OpenFAST.", ""]
        wind_line = (f"- wind: IEC 61400-1 NTM class {spec.turbulence_class}, Kaimal spectrum, rotor-effective, one "
                     f"series per (speed, seed) shared by all controllers")
    ref = result_reference_speed(result)
    turbine = getattr(result, "turbine", None)
    shared = getattr(result, "turbines_in_run", 1)
    normaliser = (f"- tower-base moment normaliser (Baseline mean at {ref:g} m/s): "
                  f"{result.tower_normaliser / 1e6:.3f} MN m"
                  + (" (from reference cases run for it)" if result.reference_rows else ""))
    if getattr(result, "normaliser_note", ""):
        normaliser += f"; {result.normaliser_note}"
    lines = head + ["## Set-up", "",
             f"- parameters: `{result.params_source}`"
             + (f" ({turbine.name})" if turbine is not None else ""),
             ]
    if turbine is not None:
        lines.append(f"- the turbine's own study grid (discon_py.study.grid): {turbine.describe()}")
    lines += [
             f"- grid: {spec.describe()}",
             wind_line,
             f"- engine: {result.engine}; machine: {result.machine}",
             f"- run time: {result.wall_seconds:.1f} s wall clock"
             + (f" for the whole run of {shared} turbines" if shared > 1 else "")
             + f" ({result.tuning_seconds:.1f} s tuning this turbine's "
             f"controllers, {result.case_seconds:.1f} s of its case time summed over workers)",
             normaliser,
             f"- diverged cases: {len(bad)}" + (" (" + ", ".join(f"{r['label']} {r['wind_speed']:g} m/s seed "
                                                               f"{r['seed']}" for r in bad[:10]) + ")" if bad else ""),
             "", "## Controllers", ""] + _controller_table(result)
    if getattr(result, "skipped", None):
        lines += [""] + skipped_section(result)[:-1]
    if spec.ballast_mode == "closed_loop":
        lines += ["", "Ballast closed loop: the law's ballast integrator moves the simulator's ballast actuator from "
                      "the unballasted equilibrium; the kept window sees the end of its settling."]
    else:
        lines += ["", "Ballast a priori (as the paper): the ballast moment is fixed per case at the value levelling "
                      "the platform at the mean wind; the ballast integrator is off."]
    lines += ["", "## Summary", "",
              "Over all cases of each controller; speed and tower metrics normalised as in the paper (speed by "
              f"rated generator speed, tower-base moment by the Baseline's mean moment at {ref:g} m/s). "
              f"DEL: {choices}; the cases' DELs combined as (mean DEL^m)^(1/m).", ""] + summary_table(rows)
    lines += ["", "## Figures", ""]
    for f in figures:
        lines += [f"![{f.stem}]({f.name})", ""]
    lines += _health_section(result)
    bands = result_bands(result)
    lines += ["## The paper's findings", "",
              "Each finding is the paper's claim (its wording, for its DTU 10 MW turbine), checked against explicit "
              "criteria computed from the metrics above (seeds pooled per wind speed: STDs averaged, maxima "
              f"maximised; this turbine's bands: {bands.describe()}).", ""]
    for f in findings:
        lines += [f"### Finding {f.number}: {f.verdict}", "", f"> {f.claim}", ""]
        for c in f.checks:
            mark = {True: "yes", False: "no", None: "not tested"}[c.passed]
            lines.append(f"- {c.criterion}: **{mark}** ({c.evidence})")
        lines.append("")
    lines += ["## Per wind speed", "", "Generator speed STD / rated (mean over seeds):", ""]
    lines += per_speed_table(rows, "speed_std", "{:.4f}")
    lines += ["", "Generator speed max |deviation| / rated (max over seeds):", ""]
    lines += per_speed_table(rows, "speed_max", "{:.3f}")
    lines += ["", f"Tower-base moment STD / Baseline mean at {ref:g} m/s (mean over seeds):", ""]
    lines += per_speed_table(rows, "tower_std", "{:.4f}")
    lines += ["", f"Tower-base moment max / Baseline mean at {ref:g} m/s (max over seeds):", ""]
    lines += per_speed_table(rows, "tower_max", "{:.3f}")
    lines += ["", f"Tower-base DEL [MN m] ({choices}; combined over seeds):", ""]
    lines += per_speed_table(rows, "tower_del", "{:.2f}", 1e-6)
    lines += ["", "Mean electrical power [MW]:", ""]
    lines += per_speed_table(rows, "power_mean", "{:.3f}", 1e-6)
    lines += ["", "Platform pitch STD [deg] (mean over seeds):", ""]
    lines += per_speed_table(rows, "platform_pitch_std", "{:.2f}", 180.0 / math.pi)
    notes = {c: w for c, w in result.tuning_notes.items() if w and c in spec.controllers}
    if notes:
        lines += ["", "## Tuning notes", ""]
        for c, ws in notes.items():
            for w in ws:
                lines.append(f"- {label_of(rows, c)}: {w}")
    lines += ["", "## Files", "",
              "- `cases.csv`: every case's metrics (header `name [unit]`)",
              "- `summary.md`: the summary table", "- `study.json`: the grid, run facts and the findings' checks",
              "- " + ", ".join(f"`{f.name}`" for f in figures)]
    return lines


def _controller_table(result) -> list[str]:
    from ...tuning import variants
    skipped = getattr(result, "skipped", {}) or {}
    lines = ["| controller | pitch PI tuning | parallel compensation | platform actuators | run |",
             "|---|---|---|---|---|"]
    for c in list(result.spec.controllers) + [c for c in skipped if c not in result.spec.controllers]:
        v = variants.VARIANTS[c]
        ptfm = " and ".join(x for x, on in (("ballast", v.ballast), ("cable", v.cable)) if on) or "none"
        if v.ballast:
            ptfm += f" (ballast {result.spec.ballast_mode.replace('_', ' ')})"
        run = "skipped (see below)" if c in skipped else "yes"
        lines.append(f"| {v.label} | {v.pi_mode} | {v.compensation} | {ptfm} | {run} |")
    return lines


def skipped_section(result) -> list[str]:
    """The controllers the turbine's file could not support, each with its reason."""
    skipped = getattr(result, "skipped", {}) or {}
    if not skipped:
        return []
    from ...tuning.variants import label
    lines = ["## Skipped controllers", "",
             "Requested but not run, because the turbine's parameter file cannot support them "
             "(discon_py.study.support); the findings' criteria that need them are not tested:", ""]
    lines += [f"- {label(c)}: {why}" for c, why in skipped.items()]
    return lines + [""]


def _health_section(result) -> list[str]:
    """How healthy the simulated cases were (computed): shutdowns, platform motion, and the
    platform mode the PI bandwidths sit against, so the findings can be read in context."""
    rows = result.rows
    facts = result.plant_facts
    lines = ["## How the cases behaved", ""]
    if facts and getattr(result.spec, "simulator", "builtin") == "builtin":
        wn = facts["platform_natural_frequency"]
        lines.append(f"- simulated platform pitch mode: {wn:.3f} rad/s ({2 * math.pi / wn:.1f} s), linear damping "
                     f"{100 * facts['platform_damping_ratio']:.1f} % of critical, quadratic damping coefficient "
                     f"{facts['platform_quadratic_damping']:.3g} N m s^2/rad^2; Baseline omega_pi "
                     f"{facts['omega_pi_baseline']:g} rad/s is "
                     + ("above" if facts["omega_pi_baseline"] > wn else "below") +
                     f" it, the detuned {facts['omega_pi_detuned']:g} rad/s "
                     + ("above" if facts["omega_pi_detuned"] > wn else "below") + " it")
    for c in controllers_in(rows):
        a = aggregate(rows, c)
        worst = max((r for r in rows if r["controller"] == c and math.isfinite(r["platform_pitch_std"])),
                    key=lambda r: r["platform_pitch_std"], default=None)
        text = (f"- {label_of(rows, c)}: platform pitch STD {math.degrees(a['platform_pitch_std']):.2f} deg on "
                f"average")
        if worst is not None:
            text += (f", largest {math.degrees(worst['platform_pitch_std']):.2f} deg ({worst['wind_speed']:g} m/s, "
                     f"seed {worst['seed']})")
        text += f"; {a['faulted']} of {a['cases']} cases with a controller fault code in the kept window"
        if a["diverged"]:
            text += f", {a['diverged']} diverged"
        lines.append(text)
    lines += ["", "A fault code is any non-zero code the law returned (discon_py.law.faults), for example its "
              "overspeed protection (a safe shutdown latched above controller.safety.overspeed_ratio x rated speed, "
              "after which the case runs on with the rotor feathered: its speed deviation approaches 1 and its "
              "mean power drops).", ""]
    return lines
