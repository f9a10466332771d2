"""The report's Markdown tables of aggregated metrics: the summary table (one row per controller
over all its cases) and the per-wind-speed tables (one column per speed, seeds pooled)."""
from __future__ import annotations

import math
from typing import Sequence

from .aggregation import aggregate, controllers_in, label_of, speeds_in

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
