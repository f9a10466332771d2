"""The time-series figure of one or more OpenFAST cases.

Four panels against time: generator speed [rpm], blade pitch [deg], platform
pitch [deg] and generator torque [MN m], one line per case; the discarded
transient is shaded.  Series are the study's :class:`~discon_py.sim.simulator.TimeSeries`
(SI), converted for display only.
"""
from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Sequence

PANELS = (
    ("generator_speed", 60.0 / (2.0 * math.pi), "generator speed [rpm]"),
    ("blade_pitch", 180.0 / math.pi, "blade pitch [deg]"),
    ("platform_pitch", 180.0 / math.pi, "platform pitch [deg]"),
    ("generator_torque", 1e-6, "generator torque [MN m]"),
)


def plot_cases(cases: Sequence[tuple[str, object]], path: str | os.PathLike, transient: float = 0.0,
               title: str = "") -> Path:
    """Write a PNG of ``cases`` ((label, TimeSeries) pairs) to ``path``."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(PANELS), 1, figsize=(10, 9), sharex=True)
    for ax, (column, scale, label) in zip(axes, PANELS):
        for name, ts in cases:
            ax.plot(ts.time, ts[column] * scale, lw=0.8, label=name)
        if transient > 0.0:
            ax.axvspan(0.0, transient, color="0.9", zorder=0)
        ax.set_ylabel(label)
        ax.grid(True, lw=0.3)
        ax.ticklabel_format(axis="y", useOffset=False)  # a constant signal reads as its value, not as an offset
    axes[0].legend(loc="upper right", fontsize="small")
    axes[-1].set_xlabel("time [s] (shaded: transient not in the metrics)")
    if title:
        fig.suptitle(title, fontsize="medium")
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
