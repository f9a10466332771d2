"""The paper's five findings (study.md) checked against explicit criteria computed from the
study's metrics (:func:`evaluate_findings`); the criteria are printed with their evidence, and
nothing in the verdicts is written in advance.

The claims keep the paper's wording (written for its DTU 10 MW turbine); the criteria are
generic: "just above rated" / "lower above-rated winds" are the study's speeds up to the
turbine's ``bands.low_max``, "high winds" those from its ``bands.high_min``
(:mod:`discon_py.study.grid`: the paper's 14 and 20 m/s, :data:`PAPER_BANDS`, on the paper's
turbine), and the tower metrics are normalised at the turbine's reference speed (the paper's
12 m/s).  A controller the turbine's file cannot support (skipped, with its reason) leaves the
criteria that need it untested, and says so.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Sequence

from ..grid import PAPER_BANDS, Bands
from .aggregation import OVERSPEED_THRESHOLD, aggregate, controllers_in, label_of, speeds_in

LOW_BAND_MAX = PAPER_BANDS.low_max  # the paper's, 14 m/s; a study uses its turbine's (grid.turbine_grid)
HIGH_BAND_MIN = PAPER_BANDS.high_min  # the paper's, 20 m/s
ABOUT_30_PERCENT = (0.20, 0.40)  # "overspeed reaching about 30 %"
CLEAR_IMPROVEMENT = 0.10  # "clearly improves": at least 10 % lower
MATCH_TOLERANCE = 0.10  # "matches": within 10 %
SEVERAL_PERCENT = 0.02  # "differs by several percent": at least 2 %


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


def _band(band: Sequence[float], name: str) -> str:
    if not band:
        return f"the {name} band (none run)"
    return f"{min(band):g}-{max(band):g} m/s" if len(band) > 1 else f"{band[0]:g} m/s"


def _rel(x: float, ref: float) -> str:
    return f"{x / ref - 1.0:+.1%}" if math.isfinite(x) and math.isfinite(ref) and ref != 0 else "n/a"


class _Evidence:
    """The cases a finding is checked on: the rows, the controllers run and skipped, and the
    turbine's low and high bands of the speeds run."""

    def __init__(self, rows: Sequence[dict], bands: Bands, skipped: dict[str, str]):
        self.rows = rows
        self.skipped = skipped
        self.present = set(controllers_in(rows))
        self.speeds = speeds_in(rows)
        self.low = bands.low(self.speeds)
        self.high = bands.high(self.speeds)

    def agg(self, controller: str, band=None) -> dict[str, float]:
        """The controller's metrics aggregated over the speeds of ``band`` (None: all its cases)."""
        return aggregate(self.rows, controller, speeds=band)

    def at(self, controller: str, speed: float) -> dict[str, float]:
        """The controller's metrics aggregated over the seeds of one wind speed."""
        return aggregate(self.rows, controller, speed)

    def lab(self, controller: str) -> str:
        return label_of(self.rows, controller)

    def missing(self, criterion: str, *names: str, band=None, band_name: str = "") -> Check | None:
        """The untested check of ``criterion`` if a controller it needs was not run (or was skipped)
        or its band holds no speed run; None if it can be tested."""
        lacking = [self.lab(n) for n in names if n not in self.present and n not in self.skipped]
        why = [f"skipped on this turbine: {self.lab(n)} ({self.skipped[n]})" for n in names
               if n not in self.present and n in self.skipped]
        if lacking:
            why.append("not run: " + ", ".join(lacking))
        if band is not None and not band:
            why.append(f"no wind speed in the {band_name} band")
        return Check(criterion, None, "; ".join(why)) if why else None


def evaluate_findings(rows: Sequence[dict], bands: Bands | None = None,
                      skipped: dict[str, str] | None = None) -> list[Finding]:
    """The paper's five findings checked against the metrics (see the module docstring), with the
    turbine's ``bands`` (default: the paper's, :data:`PAPER_BANDS`); ``skipped`` {controller:
    reason} names the controllers the turbine could not run (their criteria: not tested)."""
    ev = _Evidence(rows, PAPER_BANDS if bands is None else bands, skipped or {})
    findings = [_detuning(ev), _parallel_compensation(ev), _overspeed_safety(ev), _platform_control(ev),
                _mean_power(ev)]
    for f in findings:
        for c, name in zip(f.checks, CHECK_NAMES[f.number]):
            c.name = name
    return findings


def _detuning(ev: _Evidence) -> Finding:
    """Finding 1: detuning helps just above rated; PI-only overspeed about 30 % at high winds."""
    low, high, lab = ev.low, ev.high, ev.lab
    f = Finding(1, CLAIMS[1])
    for c in ("detuned", "scheduled_detuned"):
        crit = f"{lab(c)}: mean speed STD at {_band(low, 'low')} below the Baseline's"
        chk = ev.missing(crit, "baseline", c, band=low, band_name="low")
        if chk is None:
            b, d = ev.agg("baseline", low)["speed_std"], ev.agg(c, low)["speed_std"]
            chk = Check(crit, bool(d < b), f"{_pct(d)} vs Baseline {_pct(b)} ({_rel(d, b)})")
        f.checks.append(chk)
    pi_only = [c for c in ("baseline", "detuned", "scheduled_detuned")]
    crit = (f"every PI-only controller (Baseline, Detuned, Scheduled detuned): peak overspeed at "
            f"{_band(high, 'high')} between {_pct(ABOUT_30_PERCENT[0])} and {_pct(ABOUT_30_PERCENT[1])}")
    chk = ev.missing(crit, *pi_only, band=high, band_name="high")
    if chk is None:
        peaks = {c: ev.agg(c, high)["overspeed"] for c in pi_only}
        ok = all(ABOUT_30_PERCENT[0] <= p <= ABOUT_30_PERCENT[1] for p in peaks.values())
        chk = Check(crit, bool(ok), ", ".join(f"{lab(c)} {_pct(p)}" for c, p in peaks.items()))
    f.checks.append(chk)
    return f


def _parallel_compensation(ev: _Evidence) -> Finding:
    """Finding 2: pitch, torque and dual compensation as the paper ranks them."""
    low, high = ev.low, ev.high
    f = Finding(2, CLAIMS[2])
    crit = "Pitch comp: mean speed STD over all speeds below the Baseline's"
    chk = ev.missing(crit, "baseline", "pitch_comp")
    if chk is None:
        b, p = ev.agg("baseline")["speed_std"], ev.agg("pitch_comp")["speed_std"]
        chk = Check(crit, bool(p < b), f"{_pct(p)} vs Baseline {_pct(b)} ({_rel(p, b)})")
    f.checks.append(chk)
    crit = f"Pitch comp: peak speed deviation above the Baseline's at one or more speeds of {_band(low, 'low')}"
    chk = ev.missing(crit, "baseline", "pitch_comp", band=low, band_name="low")
    if chk is None:
        worse = [v for v in low if ev.at("pitch_comp", v)["speed_max"] > ev.at("baseline", v)["speed_max"]]
        chk = Check(crit, bool(worse), ("worse at " + ", ".join(f"{v:g}" for v in worse) + " m/s") if worse else
                    "not worse at any low-band speed")
    f.checks.append(chk)
    crit = (f"Torque comp: mean speed STD at {_band(low, 'low')} at least {_pct(CLEAR_IMPROVEMENT)} below the "
            f"Baseline's, and its peak deviation there not above the Baseline's")
    chk = ev.missing(crit, "baseline", "torque_comp", band=low, band_name="low")
    if chk is None:
        b, t = ev.agg("baseline", low), ev.agg("torque_comp", low)
        ok = t["speed_std"] <= (1.0 - CLEAR_IMPROVEMENT) * b["speed_std"] and t["speed_max"] <= b["speed_max"]
        chk = Check(crit, bool(ok), f"STD {_pct(t['speed_std'])} vs {_pct(b['speed_std'])} "
                                   f"({_rel(t['speed_std'], b['speed_std'])}); peak {_pct(t['speed_max'])} vs "
                                   f"{_pct(b['speed_max'])}")
    f.checks.append(chk)
    crit = "Torque comp: its relative STD improvement over the Baseline smaller at high winds than just above rated"
    chk = ev.missing(crit, "baseline", "torque_comp", band=low and high, band_name="low or high")
    if chk is None:
        gain_low = 1.0 - ev.agg("torque_comp", low)["speed_std"] / ev.agg("baseline", low)["speed_std"]
        gain_high = 1.0 - ev.agg("torque_comp", high)["speed_std"] / ev.agg("baseline", high)["speed_std"]
        chk = Check(crit, bool(gain_high < gain_low), f"improvement {_pct(gain_low)} just above rated, "
                                                      f"{_pct(gain_high)} at high winds")
    f.checks.append(chk)
    crit = f"Dual comp: mean speed STD at {_band(low, 'low')} within {_pct(MATCH_TOLERANCE)} of Torque comp's"
    chk = ev.missing(crit, "dual_comp", "torque_comp", band=low, band_name="low")
    if chk is None:
        d, t = ev.agg("dual_comp", low)["speed_std"], ev.agg("torque_comp", low)["speed_std"]
        chk = Check(crit, bool(abs(d / t - 1.0) <= MATCH_TOLERANCE), f"{_pct(d)} vs {_pct(t)} ({_rel(d, t)})")
    f.checks.append(chk)
    crit = f"Dual comp: mean speed STD at {_band(high, 'high')} below both Pitch comp's and Torque comp's"
    chk = ev.missing(crit, "dual_comp", "torque_comp", "pitch_comp", band=high, band_name="high")
    if chk is None:
        d, t, p = (ev.agg(c, high)["speed_std"] for c in ("dual_comp", "torque_comp", "pitch_comp"))
        chk = Check(crit, bool(d < min(t, p)), f"Dual {_pct(d)}, Torque {_pct(t)}, Pitch {_pct(p)}")
    f.checks.append(chk)
    return f


def _overspeed_safety(ev: _Evidence) -> Finding:
    """Finding 3: Detune + Comp never above the overspeed threshold."""
    f = Finding(3, CLAIMS[3])
    crit = f"Detune + Comp: overspeed at most {_pct(OVERSPEED_THRESHOLD)} in every case"
    chk = ev.missing(crit, "detune_comp")
    if chk is None:
        a = ev.agg("detune_comp")
        chk = Check(crit, bool(a["over_threshold"] == 0 and a["diverged"] == 0 and math.isfinite(a["overspeed"])),
                    f"peak overspeed {_pct(a['overspeed'])}; {a['over_threshold']} of {a['cases']} cases above "
                    f"the threshold, {a['diverged']} diverged")
    f.checks.append(chk)
    return f


def _platform_control(ev: _Evidence) -> Finding:
    """Finding 4: platform control lowers the tower-base load, most with Detune + Comp."""
    speeds = ev.speeds
    f = Finding(4, CLAIMS[4])
    for c in ("ballast", "cable", "detune_comp_ptfm"):
        crit = (f"{ev.lab(c)}: tower-base moment STD and maximum each below the Baseline's "
                f"at more than half of the wind speeds")
        chk = ev.missing(crit, "baseline", c)
        if chk is None:
            n_std = sum(ev.at(c, v)["tower_std"] < ev.at("baseline", v)["tower_std"] for v in speeds)
            n_max = sum(ev.at(c, v)["tower_max"] < ev.at("baseline", v)["tower_max"] for v in speeds)
            ok = n_std > len(speeds) / 2 and n_max > len(speeds) / 2
            chk = Check(crit, bool(ok), f"STD lower at {n_std} of {len(speeds)} speeds, maximum lower at {n_max}")
        f.checks.append(chk)
    crit = ("Detune + Comp + Ptfm: mean tower-base STD and overall maximum below those of Ballast and of Cable "
            "(alone, with the baseline PI)")
    chk = ev.missing(crit, "detune_comp_ptfm", "ballast", "cable")
    if chk is None:
        a, b, c = (ev.agg(n) for n in ("detune_comp_ptfm", "ballast", "cable"))
        ok = a["tower_std"] < min(b["tower_std"], c["tower_std"]) and a["tower_max"] < min(b["tower_max"],
                                                                                           c["tower_max"])
        chk = Check(crit, bool(ok), f"STD {a['tower_std']:.3g} vs Ballast {b['tower_std']:.3g}, Cable "
                                   f"{c['tower_std']:.3g}; max {a['tower_max']:.3g} vs {b['tower_max']:.3g}, "
                                   f"{c['tower_max']:.3g} (normalised)")
    f.checks.append(chk)
    return f


def _mean_power(ev: _Evidence) -> Finding:
    """Finding 5: mean power differs by several percent between the Baseline and the others."""
    lab = ev.lab
    f = Finding(5, CLAIMS[5])
    improved = [c for c in controllers_in(ev.rows) if c != "baseline"]
    crit = (f"some improved controller's mean power over all cases differs from the Baseline's by at least "
            f"{_pct(SEVERAL_PERCENT)}")
    chk = ev.missing(crit, "baseline")
    if chk is None and not improved:
        chk = Check(crit, None, "no controller besides the Baseline was run")
    if chk is None:
        b = ev.agg("baseline")["power_mean"]
        diffs = {c: ev.agg(c)["power_mean"] / b - 1.0 for c in improved}
        best = max(diffs, key=lambda c: abs(diffs[c]) if math.isfinite(diffs[c]) else -1.0)
        chk = Check(crit, bool(abs(diffs[best]) >= SEVERAL_PERCENT),
                    f"largest: {lab(best)} {diffs[best]:+.2%} (Baseline {b / 1e6:.3f} MW); "
                    + ", ".join(f"{lab(c)} {d:+.2%}" for c, d in diffs.items()))
    f.checks.append(chk)
    return f
