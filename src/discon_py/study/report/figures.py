"""The paper's Figs. 4, 6, 7 and 8 drawn from the study's metrics (matplotlib, Agg backend),
each curve aggregated over the seeds of a wind speed (:mod:`.aggregation`)."""
from __future__ import annotations

from pathlib import Path
from typing import Sequence

from .aggregation import OVERSPEED_THRESHOLD, aggregate, controllers_in, label_of, speeds_in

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


#: what each kind of figure shows, after its name
_SHOWN = {"speed": ": speed STD (solid), max (dashed)", "tower": ": tower-base moment STD (solid), max (dashed)",
          "power": ""}


def figure_title(figure: str, kind: str, turbine: str = "") -> str:
    """A figure's title: ``turbine`` (when given) on a line above the figure's name and what it shows."""
    text = figure + _SHOWN[kind]
    return f"{turbine}\n{text}" if turbine else text


def plot_figures(rows: Sequence[dict], outdir: Path, reference_speed: float = 12.0, turbine: str = "") -> list[Path]:
    """The paper's Figs. 4, 6, 7 and 8 from the metrics (only figures with a controller to show);
    ``reference_speed`` [m/s] is the tower normaliser's, ``turbine`` (its name) heads each figure's
    title (:func:`figure_title`)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    present = controllers_in(rows)
    speeds = speeds_in(rows)
    written = []
    for filename, (figure, group, kind) in FIGURES.items():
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
        elif kind == "tower":
            ax.set_ylabel(f"tower-base moment / Baseline mean at {reference_speed:g} m/s [-]")
        else:
            ax.set_ylabel("mean electrical power [MW]")
        ax.set_title(figure_title(figure, kind, turbine), **({"fontsize": 9} if turbine else {}))
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="best")
        fig.tight_layout()
        path = outdir / filename
        fig.savefig(path)
        plt.close(fig)
        written.append(path)
    return written
