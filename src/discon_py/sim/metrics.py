"""Per-case metrics of the controller study (the paper's section IV, study.md).

Every metric is computed over the kept window of one simulated case: the
first ``discard`` seconds (200 s in the paper) are dropped as start-up
transient, the rest (600 s of an 800 s case) is kept.

Metrics (names are the per-case CSV columns, see :data:`METRICS`)
------------------------------------------------------------------
* generator speed, normalised by the rated generator speed
  ``omega_g,rated = N_g omega_r,rated``: ``speed_std`` = STD(omega_g) / rated,
  ``speed_max`` = max |omega_g - rated| / rated (the paper's absolute maximum
  of the deviation) and ``overspeed`` = max(omega_g) / rated - 1 (what the 20 %
  safety threshold is about);
* tower-base fore-aft bending moment M_yt (``tower_base_moment`` of the
  simulator, see :mod:`discon_py.plant`): mean, STD and absolute maximum in
  N m; the paper normalises STD and maximum by the Baseline controller's
  mean moment at 12 m/s, which only the study knows, so :func:`normalise_tower`
  adds ``tower_std`` and ``tower_max`` afterwards;
* tower-base damage-equivalent load ``tower_del`` (:func:`damage_equivalent_load`);
* mean electrical power ``power_mean`` [W];
* actuator duty: pitch travel ``pitch_travel`` = sum |Delta beta| [rad] over
  the kept window (the actuator's angle), torque travel ``torque_travel`` =
  sum |Delta tau_g| [N m], cable and ballast effort: the mean absolute
  delivered moment (``cable_effort``, ``ballast_effort``), its absolute
  maximum and its travel (sum |Delta M|); the cable lines' tension range,
  ``cable_tension_min`` and ``cable_tension_max`` [N] over every line and the
  kept window (0: a line went slack; actuators.cable_tension_max: a winch brake
  slipped), and the ballast water moved ``ballast_mass_moved`` = sum |Delta m_b|
  [kg] (the pumps' throughput; NaN where the simulator does not record them, as
  OpenFAST cases);
* platform pitch mean and STD, the count of controller steps with a fault
  code, and the case status (a diverged case gives NaN metrics).

Damage-equivalent load: the choices (stated wherever a DEL is shown)
--------------------------------------------------------------------
``DEL = (sum_i n_i S_i^m / N_eq)^(1/m)`` over the rainflow cycles of the
moment series, counted by the maintained ``rainflow`` package (ASTM E1049
four-point counting of the series' reversals):

* Woehler (S-N) exponent ``m = 4`` (welded steel tower);
* ``N_eq`` = number of seconds of the kept window (a 1 Hz equivalent load);
* half cycles (the residue) count as 0.5, full cycles as 1;
* cycle ranges ``S_i`` are used exactly, without binning, and no mean-stress
  (Goodman) correction is applied.

A constant-amplitude sine of amplitude ``A`` with ``n`` cycles in the window
thus gives ``DEL = 2 A (n / N_eq)^(1/m)``.  The turning points are extracted
with NumPy first (:func:`turning_points`) and handed to ``rainflow``: the
counting only depends on the reversals, so the cycles are the same as on the
full series (a test checks this) at a fraction of the time.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np

from ..quantities import Quantity

DISCARD = 200.0  # s, the paper's start-up transient
WOEHLER_EXPONENT = 4.0  # steel tower
EQUIVALENT_RATE = 1.0  # Hz: N_eq = kept seconds
HALF_CYCLE_WEIGHT = 0.5


@dataclass(frozen=True)
class DELChoices:
    """The choices behind a damage-equivalent load (see the module docstring)."""

    woehler_exponent: float = WOEHLER_EXPONENT
    equivalent_rate: float = EQUIVALENT_RATE  # N_eq per second of the kept window
    half_cycle_weight: float = HALF_CYCLE_WEIGHT

    def describe(self) -> str:
        """One sentence to put beside every DEL."""
        import rainflow
        version = getattr(rainflow, "__version__", "")
        return (f"rainflow counting (Python package rainflow {version}".rstrip() + "), Woehler exponent "
                f"m = {self.woehler_exponent:g} (steel tower), N_eq = {self.equivalent_rate:g} per second of "
                f"the kept window ({self.equivalent_rate:g} Hz equivalent), half cycles counted as "
                f"{self.half_cycle_weight:g}, no range binning, no mean-stress correction")


#: a per-case metric
Metric = Quantity


METRICS: tuple[Metric, ...] = (
    Metric("speed_std", "-", "generator speed STD / rated generator speed"),
    Metric("speed_max", "-", "max |generator speed - rated| / rated generator speed"),
    Metric("overspeed", "-", "max generator speed / rated - 1"),
    Metric("speed_mean", "-", "mean generator speed / rated"),
    Metric("tower_mean_moment", "N m", "mean tower-base fore-aft moment"),
    Metric("tower_std_moment", "N m", "STD of the tower-base fore-aft moment"),
    Metric("tower_max_moment", "N m", "max |tower-base fore-aft moment|"),
    Metric("tower_std", "-", "tower-base moment STD / Baseline mean moment at the reference speed (12 m/s)"),
    Metric("tower_max", "-", "max |tower-base moment| / Baseline mean moment at the reference speed (12 m/s)"),
    Metric("tower_del", "N m", "tower-base damage-equivalent load (m = 4, N_eq = kept seconds, see metrics)"),
    Metric("power_mean", "W", "mean electrical power"),
    Metric("pitch_travel", "rad", "blade pitch travel sum |d beta| of the actuator"),
    Metric("torque_travel", "N m", "generator torque travel sum |d tau_g|"),
    Metric("ballast_effort", "N m", "mean |ballast moment| delivered"),
    Metric("ballast_max", "N m", "max |ballast moment| delivered"),
    Metric("ballast_travel", "N m", "ballast moment travel sum |d M_b|"),
    Metric("ballast_mass_moved", "kg", "ballast water moved sum |d m_b|"),
    Metric("cable_effort", "N m", "mean |cable moment| delivered"),
    Metric("cable_max", "N m", "max |cable moment| delivered"),
    Metric("cable_travel", "N m", "cable moment travel sum |d M_c|"),
    Metric("cable_tension_min", "N", "smallest cable line tension (0: slack)"),
    Metric("cable_tension_max", "N", "largest cable line tension (actuators.cable_tension_max: the brake slipped)"),
    Metric("platform_pitch_mean", "rad", "mean platform pitch"),
    Metric("platform_pitch_std", "rad", "platform pitch STD"),
    Metric("wind_mean", "m/s", "mean rotor-effective wind"),
    Metric("fault_steps", "-", "samples with a non-zero controller fault code"),
    Metric("kept_seconds", "s", "length of the kept window"),
)
METRIC_NAMES = tuple(m.name for m in METRICS)


# ------------------------------------------------------------------ primitives
def standard_deviation(x) -> float:
    """Population standard deviation (ddof = 0)."""
    return float(np.std(np.asarray(x, dtype=float)))


def absolute_max(x, reference: float = 0.0) -> float:
    """max |x - reference|."""
    return float(np.max(np.abs(np.asarray(x, dtype=float) - reference)))


def travel(x) -> float:
    """Total variation sum |x[k+1] - x[k]| (pitch travel, torque travel, ...)."""
    x = np.asarray(x, dtype=float)
    return float(np.sum(np.abs(np.diff(x)))) if x.size > 1 else 0.0


def turning_points(x) -> np.ndarray:
    """The series' reversals: first and last sample and every local extremum (plateaus
    collapsed to one sample), in order.  Rainflow counting on these gives the cycles of
    counting ``x`` itself (up to cycles of zero range, which carry no damage)."""
    x = np.asarray(x, dtype=float).ravel()
    if x.size < 3:
        return x.copy()
    d = np.diff(x)
    keep = np.flatnonzero(d != 0.0)
    if keep.size == 0:
        return x[:1].copy()
    # a sample k+1 is a reversal where the sign of the non-zero steps changes
    s = np.sign(d[keep])
    change = np.flatnonzero(s[1:] != s[:-1])
    inner = keep[change + 1]  # index of the step after the reversal: its start sample is the extremum
    idx = np.concatenate(([0], inner, [x.size - 1]))
    return x[idx]


def rainflow_cycles(x) -> tuple[np.ndarray, np.ndarray]:
    """(ranges, counts) of the rainflow cycles of ``x`` (counts 1.0 or 0.5 for half cycles)."""
    import rainflow
    tp = turning_points(x)
    if tp.size < 2:
        return np.zeros(0), np.zeros(0)
    if tp.size == 2:  # one half cycle (rainflow needs three reversals to report it)
        return np.array([abs(tp[1] - tp[0])]), np.array([0.5])
    ranges, counts = [], []
    for rng, _mean, count, _i0, _i1 in rainflow.extract_cycles(tp):
        ranges.append(rng)
        counts.append(count)
    return np.asarray(ranges, dtype=float), np.asarray(counts, dtype=float)


def damage_equivalent_load(x, kept_seconds: float, choices: DELChoices = DELChoices()) -> float:
    """``(sum_i w_i S_i^m / N_eq)^(1/m)`` with ``N_eq = equivalent_rate x kept_seconds``
    (see the module docstring for the choices)."""
    if not (kept_seconds > 0.0 and math.isfinite(kept_seconds)):
        raise ValueError(f"kept_seconds must be positive, found {kept_seconds!r}")
    x = np.asarray(x, dtype=float)
    if not np.all(np.isfinite(x)):
        return float("nan")
    ranges, counts = rainflow_cycles(x)
    if ranges.size == 0:
        return 0.0
    weights = np.where(counts == 0.5, choices.half_cycle_weight, counts)
    m = choices.woehler_exponent
    n_eq = choices.equivalent_rate * kept_seconds
    return float((np.sum(weights * ranges ** m) / n_eq) ** (1.0 / m))


# ------------------------------------------------------------------- per case
def case_metrics(ts, rated_generator_speed: float, discard: float = DISCARD,
                 choices: DELChoices = DELChoices()) -> dict[str, float]:
    """All :data:`METRICS` of one :class:`~discon_py.sim.timeseries.TimeSeries` over ``t >= discard``
    (``tower_std``/``tower_max`` are NaN until :func:`normalise_tower`)."""
    if not rated_generator_speed > 0.0:
        raise ValueError(f"rated generator speed must be positive, found {rated_generator_speed!r}")
    kept = ts.window(discard)
    if len(kept) < 2:
        raise ValueError(f"the kept window (t >= {discard:g} s) has {len(kept)} samples: the case is too short")
    t = kept["time"]
    seconds = float(t[-1] - t[0])
    out = dict.fromkeys(METRIC_NAMES, float("nan"))
    out["kept_seconds"] = seconds
    g = kept["generator_speed"]
    if not (ts.ok and np.all(np.isfinite(g))):
        out["fault_steps"] = float(np.count_nonzero(np.nan_to_num(kept["fault"])))
        return out
    rated = float(rated_generator_speed)
    out["speed_std"] = standard_deviation(g) / rated
    out["speed_max"] = absolute_max(g, rated) / rated
    out["overspeed"] = float(np.max(g)) / rated - 1.0
    out["speed_mean"] = float(np.mean(g)) / rated
    m = kept["tower_base_moment"]
    out["tower_mean_moment"] = float(np.mean(m))
    out["tower_std_moment"] = standard_deviation(m)
    out["tower_max_moment"] = absolute_max(m)
    out["tower_del"] = damage_equivalent_load(m, seconds, choices)
    out["power_mean"] = float(np.mean(kept["electrical_power"]))
    out["pitch_travel"] = travel(kept["blade_pitch"])
    out["torque_travel"] = travel(kept["generator_torque"])
    for name, column in (("ballast", "ballast_moment"), ("cable", "cable_moment")):
        x = kept[column]
        out[f"{name}_effort"] = float(np.mean(np.abs(x)))
        out[f"{name}_max"] = absolute_max(x)
        out[f"{name}_travel"] = travel(x)
    out["ballast_mass_moved"] = travel(kept["ballast_mass"]) if "ballast_mass" in kept else float("nan")
    if "cable_tension_min" in kept and "cable_tension_max" in kept:
        out["cable_tension_min"] = float(np.min(kept["cable_tension_min"]))
        out["cable_tension_max"] = float(np.max(kept["cable_tension_max"]))
    out["platform_pitch_mean"] = float(np.mean(kept["platform_pitch"]))
    out["platform_pitch_std"] = standard_deviation(kept["platform_pitch"])
    out["wind_mean"] = float(np.mean(kept["wind"]))
    out["fault_steps"] = float(np.count_nonzero(kept["fault"]))
    return out


def tower_normaliser(rows: Sequence[Mapping], reference_controller: str = "baseline",
                     reference_speed: float = 12.0) -> float:
    """The paper's normaliser: the mean tower-base moment of the reference controller at the
    reference speed, averaged over its seeds (the cases' own means)."""
    means = [float(r["tower_mean_moment"]) for r in rows
             if r["controller"] == reference_controller and float(r["wind_speed"]) == reference_speed]
    means = [x for x in means if math.isfinite(x)]
    if not means:
        raise ValueError(f"no healthy {reference_controller!r} case at {reference_speed:g} m/s to normalise the "
                         f"tower-base moment")
    value = float(np.mean(means))
    if not abs(value) > 0.0:
        raise ValueError("the reference mean tower-base moment is zero")
    return value


def normalise_tower(rows: list[dict], normaliser: float) -> list[dict]:
    """Fill ``tower_std`` and ``tower_max`` (STD and max divided by ``normaliser``) in place."""
    for r in rows:
        r["tower_std"] = float(r["tower_std_moment"]) / abs(normaliser)
        r["tower_max"] = float(r["tower_max_moment"]) / abs(normaliser)
    return rows


def combined_del(dels, choices: DELChoices = DELChoices()) -> float:
    """DEL of several equally long, equally weighted cases: ``(mean_i DEL_i^m)^(1/m)``
    (the damage adds; no wind-speed distribution weighting)."""
    d = np.asarray([x for x in dels if math.isfinite(x)], dtype=float)
    if d.size == 0:
        return float("nan")
    m = choices.woehler_exponent
    return float(np.mean(d ** m) ** (1.0 / m))
