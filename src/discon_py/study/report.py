"""The study's report directory (:func:`write_report`).

Files written into ``DIR``:

* ``cases.csv``: one row per case (controller, wind speed, seed, status and
  every metric of :mod:`discon_py.study.metrics`, header ``name [unit]``);
* ``summary.md``: the summary table, one row per controller over all its
  cases;
* ``fig4_detuning.png``, ``fig6_parallel_compensation.png``,
  ``fig7_platform_control.png``, ``fig8_mean_power.png``: the paper's
  Figs. 4, 6, 7 and 8 from the simulation (matplotlib, Agg backend);
* ``study.json``: the grid, the run's facts and the findings' verdicts;
* ``report.md``: everything tied together, with the findings section and
  per-wind-speed tables.

Aggregation over the seeds of one wind speed (the figures and the per-speed
tables): STD-type metrics are averaged over the seeds, maxima are the
maximum over the seeds, mean power is averaged, DELs are combined as
``(mean_i DEL_i^m)^(1/m)`` (:func:`discon_py.study.metrics.combined_del`).  The
summary table does the same over all of a controller's cases.

The paper's findings (study.md) are checked by :func:`evaluate_findings`
against explicit criteria computed from the metrics (the criteria are
printed with their evidence); nothing in the verdicts is written in advance.
The claims keep the paper's wording (written for its DTU 10 MW turbine); the
criteria are generic: "just above rated" / "lower above-rated winds" are the
study's speeds up to the turbine's ``bands.low_max``, "high winds" those from
its ``bands.high_min`` (:mod:`discon_py.study.grid`: the paper's 14 and 20 m/s,
:data:`PAPER_BANDS`, on the paper's turbine), and the tower metrics are
normalised at the turbine's reference speed (the paper's 12 m/s).  A
controller the turbine's file cannot support (skipped, with its reason) leaves
the criteria that need it untested, and says so.

Metrics are read by name from :data:`discon_py.sim.metrics.METRICS`; a metric
added there later is written to ``cases.csv`` and aggregated (maximum for a
``*_max`` name, mean otherwise) without a change here, and a row lacking a
metric gives NaN for it.
"""
from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterable, Sequence

import numpy as np

from ..sim import metrics as metrics_module
from ..sim.metrics import METRICS
from .grid import PAPER_BANDS, Bands

LOW_BAND_MAX = PAPER_BANDS.low_max  # the paper's, 14 m/s; a study uses its turbine's (grid.turbine_grid)
HIGH_BAND_MIN = PAPER_BANDS.high_min  # the paper's, 20 m/s
OVERSPEED_THRESHOLD = 0.20  # the paper's safety threshold
ABOUT_30_PERCENT = (0.20, 0.40)  # "overspeed reaching about 30 %"
CLEAR_IMPROVEMENT = 0.10  # "clearly improves": at least 10 % lower
MATCH_TOLERANCE = 0.10  # "matches": within 10 %
SEVERAL_PERCENT = 0.02  # "differs by several percent": at least 2 %

FIGURES = {
    "fig4_detuning.png": ("Fig. 4: detuning", ("baseline", "detuned", "scheduled_detuned"), "speed"),
    "fig6_parallel_compensation.png": ("Fig. 6: parallel compensation",
                                       ("baseline", "pitch_comp", "torque_comp", "dual_comp", "detune_comp"),
                                       "speed"),
    "fig7_platform_control.png": ("Fig. 7: platform control",
                                  ("baseline", "ballast", "cable", "detune_comp", "detune_comp_ptfm"), "tower"),
    "fig8_mean_power.png": ("Fig. 8: mean power",
                            ("baseline", "pitch_comp", "torque_comp", "dual_comp", "detune_comp", "ballast", "cable",
                             "detune_comp_ptfm"), "power"),
}


# ------------------------------------------------------------------ aggregation
def _finite(values) -> np.ndarray:
    a = np.asarray(list(values), dtype=float)
    return a[np.isfinite(a)]


def _mean(values) -> float:
    a = _finite(values)
    return float(np.mean(a)) if a.size else float("nan")


def _max(values) -> float:
    a = _finite(values)
    return float(np.max(a)) if a.size else float("nan")


def _min(values) -> float:
    a = _finite(values)
    return float(np.min(a)) if a.size else float("nan")


AGGREGATE: dict[str, Callable] = {
    "speed_std": _mean, "speed_max": _max, "overspeed": _max, "speed_mean": _mean,
    "tower_mean_moment": _mean, "tower_std_moment": _mean, "tower_max_moment": _max,
    "tower_std": _mean, "tower_max": _max, "tower_del": metrics_module.combined_del,
    "power_mean": _mean, "pitch_travel": _mean, "torque_travel": _mean,
    "ballast_effort": _mean, "ballast_max": _max, "ballast_travel": _mean, "ballast_mass_moved": _mean,
    "cable_effort": _mean, "cable_max": _max, "cable_travel": _mean,
    "cable_tension_min": _min, "cable_tension_max": _max,
    "platform_pitch_mean": _mean, "platform_pitch_std": _mean, "wind_mean": _mean,
    "fault_steps": lambda v: float(np.sum(_finite(v))), "kept_seconds": _mean,
}


def aggregator(name: str) -> Callable:
    """How a metric combines over cases: :data:`AGGREGATE`'s rule, else the maximum for a
    ``*_max`` / ``max_*`` name and the mean for any other (metrics added to METRICS later)."""
    rule = AGGREGATE.get(name)
    if rule is not None:
        return rule
    return _max if name.endswith("_max") or name.startswith("max_") else _mean


def _metric_names() -> list[str]:
    return list(dict.fromkeys(list(AGGREGATE) + [m.name for m in METRICS]))


def _value(r: dict, name: str) -> float:
    x = r.get(name, float("nan"))
    return float(x) if isinstance(x, (int, float)) else float("nan")


def aggregate(rows: Sequence[dict], controller: str, speed: float | None = None,
              speeds: Iterable[float] | None = None) -> dict[str, float]:
    """Aggregated metrics of one controller over its cases at ``speed`` (or in ``speeds``, or all)."""
    band = None if speeds is None else set(speeds)
    sel = [r for r in rows if r["controller"] == controller and
           (speed is None or r["wind_speed"] == speed) and (band is None or r["wind_speed"] in band)]
    out = {name: (aggregator(name)([_value(r, name) for r in sel]) if sel else float("nan"))
           for name in _metric_names()}
    out["cases"] = len(sel)
    out["diverged"] = sum(1 for r in sel if r["status"] != "ok")
    out["over_threshold"] = sum(1 for r in sel if math.isfinite(_value(r, "overspeed"))
                                and _value(r, "overspeed") > OVERSPEED_THRESHOLD)
    out["faulted"] = sum(1 for r in sel if math.isfinite(_value(r, "fault_steps")) and _value(r, "fault_steps") > 0)
    return out


def controllers_in(rows: Sequence[dict]) -> list[str]:
    return list(dict.fromkeys(r["controller"] for r in rows))


def speeds_in(rows: Sequence[dict]) -> list[float]:
    return sorted({r["wind_speed"] for r in rows})


def label_of(rows: Sequence[dict], controller: str) -> str:
    for r in rows:
        if r["controller"] == controller:
            return r["label"]
    from ..tuning.variants import label
    return label(controller)


# --------------------------------------------------------------------- findings
@dataclass
class Check:
    criterion: str
    passed: bool | None  # None: not testable with this grid (or a controller it needs was not run)
    evidence: str
    name: str = ""  # a short, turbine-independent name of the criterion (CHECK_NAMES)


@dataclass
class Finding:
    number: int
    claim: str
    checks: list[Check] = field(default_factory=list)

    @property
    def verdict(self) -> str:
        """confirmed / partly confirmed / not confirmed / not tested (", where tested" when the
        grid left some criteria untestable)."""
        known = [c.passed for c in self.checks if c.passed is not None]
        if not known:
            return "not tested"
        where = "" if len(known) == len(self.checks) else " where tested"
        if all(known):
            return "confirmed" + where
        if not any(known):
            return "not confirmed" + where
        return "partly confirmed" + where


#: a few words per finding, for the cross-turbine table (the claim itself is CLAIMS)
SHORT_CLAIMS = {
    1: "detuning helps just above rated; PI-only overspeed about 30 % at high winds",
    2: "pitch / torque / dual compensation as the paper ranks them",
    3: "Detune + Comp never above the 20 % overspeed threshold",
    4: "platform control lowers the tower-base load, most with Detune + Comp",
    5: "mean power differs by several percent",
}

CLAIMS = {
    1: "Both detuned controllers slightly improve speed tracking at the lower above-rated winds; at high winds "
       "all PI-only controllers let transient overspeed reach about 30 %.",
    2: "Blade pitch compensation modestly lowers speed STD but can worsen peak overspeed just above rated; torque "
       "compensation clearly improves tracking just above rated, less at high wind; dual compensation matches "
       "torque just above rated and beats either alone at high wind.",
    3: "Scheduled detuning with dual compensation never exceeds the 20 % overspeed threshold in any case.",
    4: "Platform control mostly lowers tower-base load (STD and maximum), more so combined with detuning and dual "
       "compensation.",
    5: "Mean power differs by several percent between Baseline and the improved controllers.",
}


#: short names of each finding's criteria, in the order evaluate_findings checks them (the
#: cross-turbine table's rows; the criteria themselves name the turbine's bands and numbers)
CHECK_NAMES = {
    1: ("Detuned: lower speed STD just above rated", "Scheduled detuned: lower speed STD just above rated",
        "PI-only controllers: peak overspeed about 30 % at high winds"),
    2: ("Pitch comp: lower speed STD", "Pitch comp: worse peak just above rated",
        "Torque comp: clearly better just above rated", "Torque comp: smaller gain at high winds",
        "Dual comp: matches Torque comp just above rated", "Dual comp: beats both at high winds"),
    3: ("Detune + Comp: no case above 20 % overspeed",),
    4: ("Ballast: lower tower STD and max", "Cable: lower tower STD and max",
        "Detune + Comp + Ptfm: lower tower STD and max", "Detune + Comp + Ptfm: below Ballast and Cable"),
    5: ("some controller's mean power differs by >= 2 %",),
}


def _pct(x: float) -> str:
    return f"{100.0 * x:.1f} %" if math.isfinite(x) else "n/a"


def evaluate_findings(rows: Sequence[dict], bands: Bands | None = None,
                      skipped: dict[str, str] | None = None) -> list[Finding]:
    """The paper's five findings checked against the metrics (see the module docstring), with the
    turbine's ``bands`` (default: the paper's, :data:`PAPER_BANDS`); ``skipped`` {controller:
    reason} names the controllers the turbine could not run (their criteria: not tested)."""
    bands = PAPER_BANDS if bands is None else bands
    skipped = skipped or {}
    present = set(controllers_in(rows))
    speeds = speeds_in(rows)
    low = bands.low(speeds)
    high = bands.high(speeds)

    def have(*names):
        return all(n in present for n in names)

    def agg(c, band):
        return aggregate(rows, c, speeds=band)

    def lab(c):
        return label_of(rows, c)

    def missing(criterion, *names, band=None, band_name=""):
        lacking = [lab(n) for n in names if n not in present and n not in skipped]
        why = [f"skipped on this turbine: {lab(n)} ({skipped[n]})" for n in names if n not in present and n in skipped]
        if lacking:
            why.append("not run: " + ", ".join(lacking))
        if band is not None and not band:
            why.append(f"no wind speed in the {band_name} band")
        return Check(criterion, None, "; ".join(why)) if why else None

    findings = []
    # ---------------------------------------------------------------- 1
    f = Finding(1, CLAIMS[1])
    for c in ("detuned", "scheduled_detuned"):
        crit = f"{lab(c)}: mean speed STD at {_band(low, 'low')} below the Baseline's"
        chk = missing(crit, "baseline", c, band=low, band_name="low")
        if chk is None:
            b, d = agg("baseline", low)["speed_std"], agg(c, low)["speed_std"]
            chk = Check(crit, bool(d < b), f"{_pct(d)} vs Baseline {_pct(b)} ({_rel(d, b)})")
        f.checks.append(chk)
    pi_only = [c for c in ("baseline", "detuned", "scheduled_detuned")]
    crit = (f"every PI-only controller (Baseline, Detuned, Scheduled detuned): peak overspeed at "
            f"{_band(high, 'high')} between {_pct(ABOUT_30_PERCENT[0])} and {_pct(ABOUT_30_PERCENT[1])}")
    chk = missing(crit, *pi_only, band=high, band_name="high")
    if chk is None:
        peaks = {c: agg(c, high)["overspeed"] for c in pi_only}
        ok = all(ABOUT_30_PERCENT[0] <= p <= ABOUT_30_PERCENT[1] for p in peaks.values())
        chk = Check(crit, bool(ok), ", ".join(f"{lab(c)} {_pct(p)}" for c, p in peaks.items()))
    f.checks.append(chk)
    findings.append(f)
    # ---------------------------------------------------------------- 2
    f = Finding(2, CLAIMS[2])
    crit = "Pitch comp: mean speed STD over all speeds below the Baseline's"
    chk = missing(crit, "baseline", "pitch_comp")
    if chk is None:
        b, p = aggregate(rows, "baseline")["speed_std"], aggregate(rows, "pitch_comp")["speed_std"]
        chk = Check(crit, bool(p < b), f"{_pct(p)} vs Baseline {_pct(b)} ({_rel(p, b)})")
    f.checks.append(chk)
    crit = f"Pitch comp: peak speed deviation above the Baseline's at one or more speeds of {_band(low, 'low')}"
    chk = missing(crit, "baseline", "pitch_comp", band=low, band_name="low")
    if chk is None:
        worse = [v for v in low if aggregate(rows, "pitch_comp", v)["speed_max"] > aggregate(rows, "baseline", v)["speed_max"]]
        chk = Check(crit, bool(worse), ("worse at " + ", ".join(f"{v:g}" for v in worse) + " m/s") if worse else
                    "not worse at any low-band speed")
    f.checks.append(chk)
    crit = (f"Torque comp: mean speed STD at {_band(low, 'low')} at least {_pct(CLEAR_IMPROVEMENT)} below the "
            f"Baseline's, and its peak deviation there not above the Baseline's")
    chk = missing(crit, "baseline", "torque_comp", band=low, band_name="low")
    if chk is None:
        b, t = agg("baseline", low), agg("torque_comp", low)
        ok = t["speed_std"] <= (1.0 - CLEAR_IMPROVEMENT) * b["speed_std"] and t["speed_max"] <= b["speed_max"]
        chk = Check(crit, bool(ok), f"STD {_pct(t['speed_std'])} vs {_pct(b['speed_std'])} "
                                   f"({_rel(t['speed_std'], b['speed_std'])}); peak {_pct(t['speed_max'])} vs "
                                   f"{_pct(b['speed_max'])}")
    f.checks.append(chk)
    crit = "Torque comp: its relative STD improvement over the Baseline smaller at high winds than just above rated"
    chk = missing(crit, "baseline", "torque_comp", band=low and high, band_name="low or high")
    if chk is None:
        gain_low = 1.0 - agg("torque_comp", low)["speed_std"] / agg("baseline", low)["speed_std"]
        gain_high = 1.0 - agg("torque_comp", high)["speed_std"] / agg("baseline", high)["speed_std"]
        chk = Check(crit, bool(gain_high < gain_low), f"improvement {_pct(gain_low)} just above rated, "
                                                      f"{_pct(gain_high)} at high winds")
    f.checks.append(chk)
    crit = f"Dual comp: mean speed STD at {_band(low, 'low')} within {_pct(MATCH_TOLERANCE)} of Torque comp's"
    chk = missing(crit, "dual_comp", "torque_comp", band=low, band_name="low")
    if chk is None:
        d, t = agg("dual_comp", low)["speed_std"], agg("torque_comp", low)["speed_std"]
        chk = Check(crit, bool(abs(d / t - 1.0) <= MATCH_TOLERANCE), f"{_pct(d)} vs {_pct(t)} ({_rel(d, t)})")
    f.checks.append(chk)
    crit = f"Dual comp: mean speed STD at {_band(high, 'high')} below both Pitch comp's and Torque comp's"
    chk = missing(crit, "dual_comp", "torque_comp", "pitch_comp", band=high, band_name="high")
    if chk is None:
        d, t, p = (agg(c, high)["speed_std"] for c in ("dual_comp", "torque_comp", "pitch_comp"))
        chk = Check(crit, bool(d < min(t, p)), f"Dual {_pct(d)}, Torque {_pct(t)}, Pitch {_pct(p)}")
    f.checks.append(chk)
    findings.append(f)
    # ---------------------------------------------------------------- 3
    f = Finding(3, CLAIMS[3])
    crit = f"Detune + Comp: overspeed at most {_pct(OVERSPEED_THRESHOLD)} in every case"
    chk = missing(crit, "detune_comp")
    if chk is None:
        a = aggregate(rows, "detune_comp")
        chk = Check(crit, bool(a["over_threshold"] == 0 and a["diverged"] == 0 and math.isfinite(a["overspeed"])),
                    f"peak overspeed {_pct(a['overspeed'])}; {a['over_threshold']} of {a['cases']} cases above "
                    f"the threshold, {a['diverged']} diverged")
    f.checks.append(chk)
    findings.append(f)
    # ---------------------------------------------------------------- 4
    f = Finding(4, CLAIMS[4])
    for c in ("ballast", "cable", "detune_comp_ptfm"):
        crit = (f"{lab(c)}: tower-base moment STD and maximum each below the Baseline's "
                f"at more than half of the wind speeds")
        chk = missing(crit, "baseline", c)
        if chk is None:
            n_std = sum(aggregate(rows, c, v)["tower_std"] < aggregate(rows, "baseline", v)["tower_std"] for v in speeds)
            n_max = sum(aggregate(rows, c, v)["tower_max"] < aggregate(rows, "baseline", v)["tower_max"] for v in speeds)
            ok = n_std > len(speeds) / 2 and n_max > len(speeds) / 2
            chk = Check(crit, bool(ok), f"STD lower at {n_std} of {len(speeds)} speeds, maximum lower at {n_max}")
        f.checks.append(chk)
    crit = ("Detune + Comp + Ptfm: mean tower-base STD and overall maximum below those of Ballast and of Cable "
            "(alone, with the baseline PI)")
    chk = missing(crit, "detune_comp_ptfm", "ballast", "cable")
    if chk is None:
        a, b, c = (aggregate(rows, n) for n in ("detune_comp_ptfm", "ballast", "cable"))
        ok = a["tower_std"] < min(b["tower_std"], c["tower_std"]) and a["tower_max"] < min(b["tower_max"],
                                                                                           c["tower_max"])
        chk = Check(crit, bool(ok), f"STD {a['tower_std']:.3g} vs Ballast {b['tower_std']:.3g}, Cable "
                                   f"{c['tower_std']:.3g}; max {a['tower_max']:.3g} vs {b['tower_max']:.3g}, "
                                   f"{c['tower_max']:.3g} (normalised)")
    f.checks.append(chk)
    findings.append(f)
    # ---------------------------------------------------------------- 5
    f = Finding(5, CLAIMS[5])
    improved = [c for c in controllers_in(rows) if c != "baseline"]
    crit = (f"some improved controller's mean power over all cases differs from the Baseline's by at least "
            f"{_pct(SEVERAL_PERCENT)}")
    chk = missing(crit, "baseline")
    if chk is None and not improved:
        chk = Check(crit, None, "no controller besides the Baseline was run")
    if chk is None:
        b = aggregate(rows, "baseline")["power_mean"]
        diffs = {c: aggregate(rows, c)["power_mean"] / b - 1.0 for c in improved}
        best = max(diffs, key=lambda c: abs(diffs[c]) if math.isfinite(diffs[c]) else -1.0)
        chk = Check(crit, bool(abs(diffs[best]) >= SEVERAL_PERCENT),
                    f"largest: {lab(best)} {diffs[best]:+.2%} (Baseline {b / 1e6:.3f} MW); "
                    + ", ".join(f"{lab(c)} {d:+.2%}" for c, d in diffs.items()))
    f.checks.append(chk)
    findings.append(f)
    for f in findings:
        for c, name in zip(f.checks, CHECK_NAMES[f.number]):
            c.name = name
    return findings


def _band(band: Sequence[float], name: str) -> str:
    if not band:
        return f"the {name} band (none run)"
    return f"{min(band):g}-{max(band):g} m/s" if len(band) > 1 else f"{band[0]:g} m/s"


def _rel(x: float, ref: float) -> str:
    return f"{x / ref - 1.0:+.1%}" if math.isfinite(x) and math.isfinite(ref) and ref != 0 else "n/a"


# ------------------------------------------------------------------------ files
TEXT_COLUMNS = ("turbine", "controller", "label", "ballast_mode", "status")


def write_cases_csv(rows: Sequence[dict], path: Path, leading: Sequence[str] = ()) -> Path:
    """One row per case: ``leading`` text columns (e.g. ``turbine``), then the case's keys and
    every metric of METRICS (header ``name [unit]``; a metric a row lacks is written as nan)."""
    units = {m.name: m.unit for m in METRICS}
    keys = list(leading) + ["controller", "label", "wind_speed", "seed", "ballast_mode", "status"] + \
        [m.name for m in METRICS]
    header = [k if k not in units and k != "wind_speed" else f"{k} [{units.get(k, 'm/s')}]" for k in keys]
    with path.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(header)
        for r in rows:
            w.writerow([_cell(r.get(k, float("nan"))) for k in keys])
    return path


def read_cases_csv(path) -> list[dict]:
    """Rows of a ``cases.csv`` (units stripped from the keys, numbers as floats)."""
    out = []
    with Path(path).open(newline="") as fh:
        rd = csv.reader(fh)
        header = [h.split(" [")[0] for h in next(rd)]
        for line in rd:
            row = {}
            for k, cell in zip(header, line):
                if k in TEXT_COLUMNS:
                    row[k] = cell
                elif k == "seed":
                    row[k] = int(cell)
                else:
                    row[k] = float(cell) if cell not in ("", "nan") else float("nan")
            out.append(row)
    return out


def _cell(v):
    if isinstance(v, float):
        return repr(v) if math.isfinite(v) else "nan"
    return v


SUMMARY_COLUMNS = (
    ("speed STD [-]", "speed_std", "{:.4f}"),
    ("speed max [-]", "speed_max", "{:.4f}"),
    ("cases > 20 % overspeed", "over_threshold", "{:d}"),
    ("tower STD [-]", "tower_std", "{:.4f}"),
    ("tower max [-]", "tower_max", "{:.4f}"),
    ("tower DEL [MN m]", "tower_del", "{:.2f}", 1e-6),
    ("mean power [MW]", "power_mean", "{:.3f}", 1e-6),
    ("pitch travel [deg]", "pitch_travel", "{:.0f}", 180.0 / math.pi),
    ("torque travel [MN m]", "torque_travel", "{:.2f}", 1e-6),
    ("ballast effort [MN m]", "ballast_effort", "{:.1f}", 1e-6),
    ("ballast water moved [t]", "ballast_mass_moved", "{:.0f}", 1e-3),
    ("cable effort [MN m]", "cable_effort", "{:.1f}", 1e-6),
    ("cable travel [MN m]", "cable_travel", "{:.0f}", 1e-6),
    ("cable tension min [kN]", "cable_tension_min", "{:.0f}", 1e-3),
    ("cable tension max [kN]", "cable_tension_max", "{:.0f}", 1e-3),
    ("platform pitch STD [deg]", "platform_pitch_std", "{:.2f}", 180.0 / math.pi),
    ("cases with a fault code", "faulted", "{:d}"),
    ("diverged", "diverged", "{:d}"),
)


def _fmt(spec, value, scale=1.0):
    if isinstance(value, int):
        return spec.format(value)
    if value is None or not math.isfinite(value):
        return "n/a"
    return spec.format(value * scale)


def summary_table(rows: Sequence[dict]) -> list[str]:
    head = ["controller"] + [c[0] for c in SUMMARY_COLUMNS]
    lines = ["| " + " | ".join(head) + " |", "|" + "|".join(["---"] + ["---:"] * len(SUMMARY_COLUMNS)) + "|"]
    for c in controllers_in(rows):
        a = aggregate(rows, c)
        cells = [label_of(rows, c)]
        for col in SUMMARY_COLUMNS:
            scale = col[3] if len(col) > 3 else 1.0
            cells.append(_fmt(col[2], a[col[1]], scale))
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def per_speed_table(rows: Sequence[dict], metric: str, spec: str, scale: float = 1.0) -> list[str]:
    speeds = speeds_in(rows)
    lines = ["| controller | " + " | ".join(f"{v:g}" for v in speeds) + " |",
             "|---|" + "---:|" * len(speeds)]
    for c in controllers_in(rows):
        cells = [_fmt(spec, aggregate(rows, c, v)[metric], scale) for v in speeds]
        lines.append(f"| {label_of(rows, c)} | " + " | ".join(cells) + " |")
    return lines


def plot_figures(rows: Sequence[dict], outdir: Path, reference_speed: float = 12.0, title: str = "") -> list[Path]:
    """The paper's Figs. 4, 6, 7 and 8 from the metrics (only figures with a controller to show);
    ``reference_speed`` [m/s] is the tower normaliser's, ``title`` prefixes the figures' titles."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    present = controllers_in(rows)
    speeds = speeds_in(rows)
    written = []
    for filename, (title, group, kind) in FIGURES.items():
        shown = [c for c in group if c in present]
        if not shown:
            continue
        fig, ax = plt.subplots(figsize=(6.4, 4.2), dpi=110)
        for k, c in enumerate(shown):
            colour = f"C{k}"
            if kind == "speed":
                std = [aggregate(rows, c, v)["speed_std"] for v in speeds]
                mx = [aggregate(rows, c, v)["speed_max"] for v in speeds]
                ax.plot(speeds, std, "-o", color=colour, ms=3, label=f"{label_of(rows, c)}")
                ax.plot(speeds, mx, "--o", color=colour, ms=3)
            elif kind == "tower":
                std = [aggregate(rows, c, v)["tower_std"] for v in speeds]
                mx = [aggregate(rows, c, v)["tower_max"] for v in speeds]
                ax.plot(speeds, std, "-o", color=colour, ms=3, label=f"{label_of(rows, c)}")
                ax.plot(speeds, mx, "--o", color=colour, ms=3)
            else:
                pw = [aggregate(rows, c, v)["power_mean"] / 1e6 for v in speeds]
                ax.plot(speeds, pw, "-o", color=colour, ms=3, label=label_of(rows, c))
        ax.set_xlabel("mean wind speed [m/s]")
        if kind == "speed":
            ax.axhline(OVERSPEED_THRESHOLD, color="0.5", ls=":", lw=1.2, label="20 % safety threshold")
            ax.set_ylabel("generator speed deviation / rated [-]")
            ax.set_title(f"{title}: speed STD (solid), max (dashed)")
        elif kind == "tower":
            ax.set_ylabel(f"tower-base moment / Baseline mean at {reference_speed:g} m/s [-]")
            ax.set_title(f"{title}: tower-base moment STD (solid), max (dashed)")
        else:
            ax.set_ylabel("mean electrical power [MW]")
            ax.set_title(title)
        if title:
            ax.set_title(f"{title}\n{ax.get_title()}", fontsize=9)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="best")
        fig.tight_layout()
        path = outdir / filename
        fig.savefig(path)
        plt.close(fig)
        written.append(path)
    return written


def _controller_table(result) -> list[str]:
    from ..tuning import variants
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


def skipped_section(result) -> list[str]:
    """The controllers the turbine's file could not support, each with its reason."""
    skipped = getattr(result, "skipped", {}) or {}
    if not skipped:
        return []
    from ..tuning.variants import label
    lines = ["## Skipped controllers", "",
             "Requested but not run, because the turbine's parameter file cannot support them "
             "(discon_py.study.support); the findings' criteria that need them are not tested:", ""]
    lines += [f"- {label(c)}: {why}" for c, why in skipped.items()]
    return lines + [""]


def write_report(result, outdir) -> list[Path]:
    """Write the report directory of a :class:`discon_py.study.runner.StudyResult`; returns the files."""
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    rows = result.rows
    files = [write_cases_csv(rows, outdir / "cases.csv")]
    choices = result.del_choices.describe()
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
    path = outdir / "summary.md"
    path.write_text("\n".join(summary) + "\n")
    files.append(path)
    turbine = getattr(result, "turbine", None)
    figures = plot_figures(rows, outdir, ref, turbine.name if turbine is not None else "")
    files += figures
    findings = result_findings(result)
    bands = result_bands(result)
    facts = {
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
    path = outdir / "study.json"
    path.write_text(json.dumps(facts, indent=1) + "\n")
    files.append(path)
    files.append(_write_report_md(result, outdir, findings, figures, choices))
    return files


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


def _write_report_md(result, outdir: Path, findings: list[Finding], figures: list[Path], choices: str) -> Path:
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
                "floating-turbine simulator (rigid tower, single platform pitch degree of freedom of eq:ptfm, "
                "rotor eq:rotor with the Cp/Ct surfaces, actuator models; no waves) instead of OpenFAST.", ""]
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
    path = outdir / "report.md"
    path.write_text("\n".join(lines) + "\n")
    return path
