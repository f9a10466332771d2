"""The declared design objective, evaluated on the built-in simulator over training winds from cut-in to
cut-out.

A candidate controller flies every training case (:class:`TrainingCases`: IEC NTM winds of the built-in
generator, speeds every 2 m/s from cut-in to cut-out, its own seeds).  Per case, after the transient:
mean electrical power, the tower-base fore-aft DEL and the low-speed-shaft torque DEL (m = 4, 1 Hz
equivalent; the shaft's torque of a rigid drivetrain, N_g tau_g), the rotor thrust's DEL (m = 10, the
blades' exponent: the built-in plant has no blades, and the collective thrust is the part of the blade-root
flapwise moment a collective controller moves), blade pitch travel, peak overspeed, peak platform pitch and
the generator speed STD.  Over the range, weighted by the site's Rayleigh bins, the same
weights, seed averaging and lifetime DEL as ``discon-py dlc`` (:mod:`discon_py.dlc.wind_distribution`):

* energy E = sum_i w_i P_i (mean power in production; times 8760 h it is the AEP),
* lifetime DELs D (tower base), S (shaft) and F (thrust) = (sum_i w_i DEL_i^m / sum_i w_i)^(1/m),
* pitch travel rate T = sum_i w_i travel_i / seconds_i / sum_i w_i,
* per bin i: the power P_i, the speed STD s_i, the peak overspeed o_i and the peak platform pitch p_i
  (the largest over the bin's seeds).

The figure of merit, minimised, in per cent of a reference's figures (subscript R): the model's own ROSCO
flown on the same training winds and plant (:mod:`.rosco_reference`), or, where there is no ROSCO, the
optimizer's start::

    J = -100 (E/E_R - 1) + tower_del_weight 100 (D/D_R - 1) + shaft_del_weight 100 (S/S_R - 1)
        + pitch_travel_weight 100 (T/T_R - 1)
        + constraint_weight 100 [ sum_i max(0, bin_power_ratio_min - P_i/P_R,i)
                                  + max(0, (1+o)/(1+o_R) - 1) + max(0, p/p_R - 1)
                                  + max(0, S/S_R - b) + max(0, F/F_R - b)
                                  + max(0, T/T_R - b pitch_travel_ratio_max) ]
        + soft_constraint_weight 100 mean_i [ max(0, (1+o_i)/(1+o_R,i) - 1) + max(0, p_i/p_R,i - 1)
                                              + max(0, s_i/s_R,i - b) ]

with o and p the peaks over all cases and b = 1 - margin.  Energy first: no bin may make less power than
the reference, and over the range a per cent of energy counts 1, a per cent of lifetime tower DEL
``tower_del_weight`` = 0.2, of shaft DEL ``shaft_del_weight`` = 0.05 and of pitch travel
``pitch_travel_weight`` = 0.02.  The dlc's targets are penalties: steep (``constraint_weight``) for a bin's
power, the peaks over the range, the shaft and thrust DELs (no higher than the reference's: the dlc's
bounds on the shaft and blade-root DELs) and the pitch travel (at most ``pitch_travel_ratio_max`` times it);
milder (``soft_constraint_weight``, averaged over the bins) for each bin's peaks and speed STD, whose
300-second values from two seeds are noisy.  The bounds on averages (speed STD, shaft and thrust DELs, pitch
travel) are held ``margin`` = 2 % inside: the simulator's statistics differ from OpenFAST's by a few per
cent on held-out winds (``discon-py validate``), so a design that only touches such a bound on the
simulator misses it in OpenFAST as often as not.  The peaks get no margin: a peak of
one window is a matter of one gust and one wave group, and where the controller barely acts on it (the
platform pitch in light wind is the waves' and the mean thrust's) a margin would only buy it with energy.
A case that faults or goes non-finite costs :data:`FAILED`.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from ..dlc import wind_distribution as wd

#: J of a candidate whose simulation failed (a fault, a non-finite state)
FAILED = 1.0e6

#: the Woehler exponent of the blades (composite), the dlc's blade-root DEL's, used for the thrust DEL
BLADE_WOEHLER = 10.0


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
    shaft_del_weight: float = 0.05
    pitch_travel_weight: float = 0.02
    constraint_weight: float = 10.0
    soft_constraint_weight: float = 3.0
    bin_power_ratio_min: float = 1.0
    pitch_travel_ratio_max: float = 1.0
    margin: float = 0.02
    woehler_exponent: float = 4.0

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass
class Evaluation:
    """One candidate's per-case metrics and range figures."""

    cases: list[dict[str, float]]
    energy: float = float("nan")
    tower_del: float = float("nan")
    shaft_del: float = float("nan")
    thrust_del: float = float("nan")
    pitch_travel_rate: float = float("nan")
    peak_overspeed: float = float("nan")
    peak_platform_pitch: float = float("nan")
    failed: bool = False
    bins: dict[str, list[float]] = field(default_factory=dict)

    def figures(self) -> dict[str, float]:
        return {"energy": self.energy, "tower_del": self.tower_del, "shaft_del": self.shaft_del,
                "thrust_del": self.thrust_del, "pitch_travel_rate": self.pitch_travel_rate,
                "peak_overspeed": self.peak_overspeed, "peak_platform_pitch": self.peak_platform_pitch}


def case_figures(ts, rated_generator_speed: float, discard: float, gearbox_ratio: float) -> dict[str, float]:
    """The per-case figures of one simulated case (module docstring)."""
    from ..sim.metrics import DELChoices, case_metrics, damage_equivalent_load
    choices = DELChoices(woehler_exponent=4.0)
    m = case_metrics(ts, rated_generator_speed, discard=discard, choices=choices)
    kept = ts.window(discard)
    ok = ts.ok and np.isfinite(m["power_mean"])
    pitch = kept["platform_pitch"]
    shaft = (damage_equivalent_load(float(gearbox_ratio) * kept["generator_torque"], m["kept_seconds"], choices)
             if ok else float("nan"))
    thrust = (damage_equivalent_load(kept["thrust"], m["kept_seconds"], DELChoices(woehler_exponent=BLADE_WOEHLER))
              if ok else float("nan"))
    return {"power_mean": m["power_mean"], "tower_del": m["tower_del"], "shaft_del": shaft, "thrust_del": thrust,
            "pitch_travel": m["pitch_travel"],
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
    per_bin = {k: [] for k in ("power_mean", "tower_del", "shaft_del", "thrust_del", "travel_rate", "speed_std",
                               "overspeed", "platform_pitch_max")}
    for v in bins:
        here = [c for c in cases if c["wind_speed"] == v]
        per_bin["power_mean"].append(float(np.mean([c["power_mean"] for c in here])))
        per_bin["tower_del"].append(wd.seed_mean_del([c["tower_del"] for c in here], m))
        per_bin["shaft_del"].append(wd.seed_mean_del([c["shaft_del"] for c in here], m))
        per_bin["thrust_del"].append(wd.seed_mean_del([c["thrust_del"] for c in here], BLADE_WOEHLER))
        per_bin["travel_rate"].append(float(np.mean([c["pitch_travel"] / c["seconds"] for c in here])))
        per_bin["speed_std"].append(float(np.mean([c["speed_std"] for c in here])))
        per_bin["overspeed"].append(float(max(c["overspeed"] for c in here)))
        per_bin["platform_pitch_max"].append(float(max(c["platform_pitch_max"] for c in here)))
    p, d, t = (np.asarray(per_bin[k]) for k in ("power_mean", "tower_del", "travel_rate"))
    ev.energy = float(np.sum(w * p))
    ev.tower_del = wd.lifetime_del(w, d, m)
    ev.shaft_del = wd.lifetime_del(w, np.asarray(per_bin["shaft_del"]), m)
    ev.thrust_del = wd.lifetime_del(w, np.asarray(per_bin["thrust_del"]), BLADE_WOEHLER)
    ev.pitch_travel_rate = float(np.sum(w * t) / np.sum(w))
    ev.peak_overspeed = float(max(c["overspeed"] for c in cases))
    ev.peak_platform_pitch = float(max(c["platform_pitch_max"] for c in cases))
    ev.bins = {"wind_speed": bins, "weight": w.tolist(), **per_bin}
    return ev


def merit(ev: Evaluation, reference: Evaluation, objective: Objective) -> float:
    """J of ``ev`` against ``reference`` (module docstring); :data:`FAILED` for a failed candidate."""
    if ev.failed or not np.isfinite([ev.energy, ev.tower_del, ev.shaft_del, ev.thrust_del,
                                     ev.pitch_travel_rate]).all():
        return FAILED
    o = objective
    bound = 1.0 - o.margin
    travel = ev.pitch_travel_rate / reference.pitch_travel_rate if reference.pitch_travel_rate > 0.0 else 1.0
    shaft = ev.shaft_del / reference.shaft_del if reference.shaft_del > 0.0 else 1.0
    thrust = ev.thrust_del / reference.thrust_del if reference.thrust_del > 0.0 else 1.0
    j = -100.0 * (ev.energy / reference.energy - 1.0)
    j += o.tower_del_weight * 100.0 * (ev.tower_del / reference.tower_del - 1.0)
    j += o.shaft_del_weight * 100.0 * (shaft - 1.0)
    j += o.pitch_travel_weight * 100.0 * (travel - 1.0)

    def ratio(key: str) -> np.ndarray:
        return np.asarray(ev.bins[key], dtype=float) / np.asarray(reference.bins[key], dtype=float)
    over = (1.0 + np.asarray(ev.bins["overspeed"])) / (1.0 + np.asarray(reference.bins["overspeed"]))
    hard = float(np.sum(np.maximum(0.0, o.bin_power_ratio_min - ratio("power_mean"))))
    hard += max(0.0, (1.0 + ev.peak_overspeed) / (1.0 + reference.peak_overspeed) - 1.0)
    hard += max(0.0, ev.peak_platform_pitch / reference.peak_platform_pitch - 1.0)
    hard += max(0.0, shaft - bound) + max(0.0, thrust - bound) + max(0.0, travel - bound * o.pitch_travel_ratio_max)
    soft = float(np.mean(np.maximum(0.0, over - 1.0)) + np.mean(np.maximum(0.0, ratio("platform_pitch_max") - 1.0))
                 + np.mean(np.maximum(0.0, ratio("speed_std") - bound)))
    return float(j + o.constraint_weight * 100.0 * hard + o.soft_constraint_weight * 100.0 * soft)
