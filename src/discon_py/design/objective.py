"""The declared design objective, evaluated on the built-in simulator over training winds from cut-in to
cut-out.

A candidate controller flies every training case (:class:`TrainingCases`: IEC NTM winds of the built-in
generator, speeds every 2 m/s from cut-in to cut-out, its own seeds).  Per case, after the transient:
mean electrical power, the tower-base fore-aft DEL (m = 4, 1 Hz equivalent), blade pitch travel, peak
overspeed and peak platform pitch.  Over the range, weighted by the site's Rayleigh bins, the same weights,
seed averaging and lifetime DEL as ``discon-py dlc`` (:mod:`discon_py.dlc.wind_distribution`):

* energy E = sum_i w_i P_i (mean power in production; times 8760 h it is the AEP),
* lifetime tower DEL D = (sum_i w_i DEL_i^m / sum_i w_i)^(1/m),
* pitch travel rate T = sum_i w_i travel_i / seconds_i / sum_i w_i,
* peaks: the largest overspeed and the largest |platform pitch| over all cases.

The figure of merit, minimised, in per cent of a reference's figures (E_R, D_R, T_R, peaks_R): the model's
own ROSCO flown on the same training winds and plant (:mod:`.rosco_reference`), or, where there is no
ROSCO, the optimizer's start::

    J = -100 (E/E_R - 1) + tower_del_weight 100 (D/D_R - 1) + pitch_travel_weight 100 (T/T_R - 1)
        + constraint_weight 100 [sum_i max(0, bin_power_ratio_min - P_i/P_R,i)
                                 + max(0, o/o_R - 1) + max(0, p/p_R - 1)]
        + soft_constraint_weight 100 [max(0, T/T_R - pitch_travel_ratio_max)
                                      + sum_i max(0, s_i/s_R,i - 1) / n]

with P_i the bin's mean power, o the peak overspeed ratio (1 + overspeed), p the peak platform pitch, s_i
the bin's generator speed STD and n the number of bins.  Energy first: no bin may make less power than the
reference (a steep penalty), and over the range a per cent of energy counts 1, a per cent of lifetime tower
DEL ``tower_del_weight`` = 0.2 and a per cent of pitch travel ``pitch_travel_weight`` = 0.02; the peaks are
held to the reference's (steep), the pitch travel to ``pitch_travel_ratio_max`` times it and each bin's
speed STD to the reference's (soft).  A case that faults or goes non-finite costs :data:`FAILED`.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from ..dlc import wind_distribution as wd

#: J of a candidate whose simulation failed (a fault, a non-finite state)
FAILED = 1.0e6


@dataclass(frozen=True)
class TrainingCases:
    """The winds a design is trained on (never the cases that judge it)."""

    speeds: tuple[float, ...]
    seeds: tuple[int, ...] = (101, 102)
    duration: float = 500.0
    discard: float = 100.0
    turbulence_class: str = "B"

    @classmethod
    def spanning(cls, cut_in: float, cut_out: float, step: float = 2.0, **kw) -> "TrainingCases":
        """Speeds every ``step`` m/s from the first even speed above cut-in to the last below cut-out."""
        first = step * np.ceil((cut_in + 1e-9) / step)
        speeds = np.arange(first, cut_out - 1e-9 + 1e-12, step)
        if speeds.size == 0:
            raise ValueError(f"no training speed between cut-in {cut_in:g} and cut-out {cut_out:g} m/s")
        return cls(tuple(float(s) for s in speeds), **kw)

    def cases(self) -> list[tuple[float, int]]:
        return [(v, s) for v in self.speeds for s in self.seeds]

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["speeds"], d["seeds"] = list(self.speeds), list(self.seeds)
        return d


@dataclass(frozen=True)
class Objective:
    """The weights of J (module docstring) and the site."""

    mean_wind: float = wd.IEC_CLASS_MEAN["I"]
    tower_del_weight: float = 0.2
    pitch_travel_weight: float = 0.02
    constraint_weight: float = 10.0
    soft_constraint_weight: float = 1.0
    bin_power_ratio_min: float = 1.0
    pitch_travel_ratio_max: float = 1.0
    woehler_exponent: float = 4.0

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass
class Evaluation:
    """One candidate's per-case metrics and range figures."""

    cases: list[dict[str, float]]
    energy: float = float("nan")
    tower_del: float = float("nan")
    pitch_travel_rate: float = float("nan")
    peak_overspeed: float = float("nan")
    peak_platform_pitch: float = float("nan")
    failed: bool = False
    bins: dict[str, list[float]] = field(default_factory=dict)

    def figures(self) -> dict[str, float]:
        return {"energy": self.energy, "tower_del": self.tower_del, "pitch_travel_rate": self.pitch_travel_rate,
                "peak_overspeed": self.peak_overspeed, "peak_platform_pitch": self.peak_platform_pitch}


def case_figures(ts, rated_generator_speed: float, discard: float) -> dict[str, float]:
    """The per-case figures of one simulated case (module docstring)."""
    from ..sim.metrics import DELChoices, case_metrics
    m = case_metrics(ts, rated_generator_speed, discard=discard, choices=DELChoices(woehler_exponent=4.0))
    kept = ts.window(discard)
    ok = ts.ok and np.isfinite(m["power_mean"])
    pitch = kept["platform_pitch"]
    return {"power_mean": m["power_mean"], "tower_del": m["tower_del"], "pitch_travel": m["pitch_travel"],
            "seconds": m["kept_seconds"], "overspeed": m["overspeed"],
            "platform_pitch_max": float(np.max(np.abs(pitch))) if ok else float("nan"),
            "speed_std": m["speed_std"], "failed": 0.0 if ok and m["fault_steps"] == 0 else 1.0}


def aggregate(cases: list[dict[str, float]], speeds: list[float], objective: Objective) -> Evaluation:
    """Range figures from per-case figures (each case dict carries its ``wind_speed``)."""
    ev = Evaluation(cases=cases)
    if any(c["failed"] for c in cases):
        ev.failed = True
        return ev
    bins = sorted(set(float(s) for s in speeds))
    w = wd.bin_weights(bins, wd.WindDistribution(objective.mean_wind))
    m = objective.woehler_exponent
    per_bin = {k: [] for k in ("power_mean", "tower_del", "travel_rate", "speed_std")}
    for v in bins:
        here = [c for c in cases if c["wind_speed"] == v]
        per_bin["power_mean"].append(float(np.mean([c["power_mean"] for c in here])))
        per_bin["tower_del"].append(wd.seed_mean_del([c["tower_del"] for c in here], m))
        per_bin["travel_rate"].append(float(np.mean([c["pitch_travel"] / c["seconds"] for c in here])))
        per_bin["speed_std"].append(float(np.mean([c["speed_std"] for c in here])))
    p, d, t = (np.asarray(per_bin[k]) for k in ("power_mean", "tower_del", "travel_rate"))
    ev.energy = float(np.sum(w * p))
    ev.tower_del = wd.lifetime_del(w, d, m)
    ev.pitch_travel_rate = float(np.sum(w * t) / np.sum(w))
    ev.peak_overspeed = float(max(c["overspeed"] for c in cases))
    ev.peak_platform_pitch = float(max(c["platform_pitch_max"] for c in cases))
    ev.bins = {"wind_speed": bins, "weight": w.tolist(), **per_bin}
    return ev


def merit(ev: Evaluation, reference: Evaluation, objective: Objective) -> float:
    """J of ``ev`` against ``reference`` (module docstring); :data:`FAILED` for a failed candidate."""
    if ev.failed or not np.isfinite([ev.energy, ev.tower_del, ev.pitch_travel_rate]).all():
        return FAILED
    o = objective
    travel = ev.pitch_travel_rate / reference.pitch_travel_rate if reference.pitch_travel_rate > 0.0 else 1.0
    j = -100.0 * (ev.energy / reference.energy - 1.0)
    j += o.tower_del_weight * 100.0 * (ev.tower_del / reference.tower_del - 1.0)
    j += o.pitch_travel_weight * 100.0 * (travel - 1.0)
    power = np.asarray(ev.bins["power_mean"]) / np.asarray(reference.bins["power_mean"])
    hard = float(np.sum(np.maximum(0.0, o.bin_power_ratio_min - power)))
    hard += max(0.0, (1.0 + ev.peak_overspeed) / (1.0 + reference.peak_overspeed) - 1.0)
    hard += max(0.0, ev.peak_platform_pitch / reference.peak_platform_pitch - 1.0)
    speed = np.asarray(ev.bins["speed_std"]) / np.asarray(reference.bins["speed_std"])
    soft = max(0.0, travel - o.pitch_travel_ratio_max) + float(np.mean(np.maximum(0.0, speed - 1.0)))
    return float(j + o.constraint_weight * 100.0 * hard + o.soft_constraint_weight * 100.0 * soft)
