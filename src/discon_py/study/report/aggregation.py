"""Aggregation of the study's case metrics over seeds, wind speeds or all of a controller's cases.

STD-type metrics are averaged over the cases, maxima are the maximum over the cases, mean power is
averaged, DELs are combined as ``(mean_i DEL_i^m)^(1/m)``
(:func:`discon_py.sim.metrics.combined_del`).  Metrics are read by name from
:data:`discon_py.sim.metrics.METRICS` when aggregated: a metric added there later is aggregated
(maximum for a ``*_max`` name, mean otherwise) without a change here, and a row lacking a metric
gives NaN for it.
"""
from __future__ import annotations

import math
from typing import Callable, Iterable, Sequence

import numpy as np

from ...sim import metrics as metrics_module

OVERSPEED_THRESHOLD = 0.20  # the paper's safety threshold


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
    return list(dict.fromkeys(list(AGGREGATE) + [m.name for m in metrics_module.METRICS]))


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
    from ...tuning.variants import label
    return label(controller)
