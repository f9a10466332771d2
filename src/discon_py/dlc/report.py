"""The DLC report: per-bin figures, the range weighed by the site's wind, ratios and the verdict.

From the case records (:func:`.cases.run_campaign`; each with its controller, speed, seed, split and
statistics, :mod:`.statistics`):

* per controller and speed bin, the mean over the bin's seeds of every statistic (a DEL's seeds combined
  as their damage is, :func:`.wind_distribution.seed_mean_del`), the peak overspeed against the reference's
  rated generator speed (one rated speed for every controller), and each DEL's share of the lifetime DEL;
* over the range (:mod:`.wind_distribution`): the annual energy, the lifetime DELs, the annual pitch travel,
  and each controller's ratio to the reference (ROSCO when present, else the first controller);
* the verdict against :data:`TARGETS` (issue 27's), for each controller against the reference, on the cases
  held out for it only (a case listed in its file's ``provenance.training_cases`` or by ``--training`` is
  shown, never counted): in every bin with a held-out seed, power at least 99.5 % of the reference's and
  generator speed STD, peak overspeed and peak platform pitch no higher; over those bins, energy at least
  the reference's, tower-base DEL at least 5 % below, blade-root and low-speed-shaft DELs no higher, pitch
  travel at most 5 % above.  A failed run fails its bin.

Written: ``dlc.md``, ``dlc.json``, ``curves.png`` (each statistic against the wind speed, a line per
controller) and ``speed_<v>ms.png`` (the controllers' time series on the bin's first seed).
"""
from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Sequence

import numpy as np

from . import wind_distribution as wd
from .statistics import LOADS, METRIC_BY_KEY, METRICS

#: issue 27's targets: per bin (ratio to the reference, "min" or "max" bound) and over the range
BIN_TARGETS: tuple[tuple[str, str, str, float], ...] = (
    ("power_mean", "mean power", "min", 0.995),
    ("generator_speed_std", "generator speed STD", "max", 1.0),
    ("overspeed_peak", "peak overspeed", "max", 1.0),
    ("platform_pitch_peak", "peak platform pitch", "max", 1.0),
)
RANGE_TARGETS: tuple[tuple[str, str, str, float], ...] = (
    ("energy", "annual energy", "min", 1.0),
    ("del_tower", "tower-base lifetime DEL", "max", 0.95),
    ("del_blade_root", "blade-root lifetime DEL", "max", 1.0),
    ("del_shaft", "low-speed-shaft lifetime DEL", "max", 1.0),
    ("pitch_travel", "pitch travel", "max", 1.05),
)
TARGETS = {"bin": {k: (kind, bound) for k, _, kind, bound in BIN_TARGETS},
           "range": {k: (kind, bound) for k, _, kind, bound in RANGE_TARGETS}}
EXPONENT = {load.key: load.exponent for load in LOADS}
#: the per-bin statistics (the case metrics and the overspeed)
BIN_KEYS = tuple(m.key for m in METRICS) + ("overspeed_peak",)


def _ok(r: dict) -> bool:
    return r.get("status", "ok") == "ok"


def bin_mean(records: Sequence[dict], rated: float) -> dict:
    """The mean over ``records`` (one bin's seeds of one controller) of every statistic; DELs combined by
    damage; ``overspeed_peak`` = mean peak generator speed / ``rated`` - 1.  NaN when any run failed."""
    out = {}
    if not records or not all(_ok(r) for r in records):
        return {k: float("nan") for k in BIN_KEYS} | {"seeds": [r["seed"] for r in records]}
    for key in (m.key for m in METRICS):
        values = [float(r["metrics"][key]) for r in records]
        out[key] = wd.seed_mean_del(values, EXPONENT[key]) if key in EXPONENT else float(np.mean(values))
    out["overspeed_peak"] = out["generator_speed_max"] / rated - 1.0
    out["seeds"] = [r["seed"] for r in records]
    return out


def range_figures(speeds: Sequence[float], bins: dict[float, dict], weights: dict[float, float]) -> dict:
    """Energy (W h a year), lifetime DELs (N m), annual pitch travel (rad) over the bins of ``speeds``."""
    w = np.array([weights[v] for v in speeds])
    get = lambda key: np.array([bins[v][key] for v in speeds])  # noqa: E731
    out = {"energy": wd.annual_energy(w, get("power_mean")),
           "pitch_travel": wd.annual_travel(w, get("pitch_travel") / get("kept_seconds"))}
    for load in LOADS:
        out[load.key] = wd.lifetime_del(w, get(load.key), load.exponent)
    out["weight"] = float(np.sum(w))
    return out


def _passes(ratio: float, kind: str, bound: float) -> bool:
    if not math.isfinite(ratio):
        return False
    return ratio >= bound - 1e-12 if kind == "min" else ratio <= bound + 1e-12


def _ratio(a: float, b: float) -> float:
    return a / b if (math.isfinite(a) and math.isfinite(b) and b != 0.0) else float("nan")


def summarise(records: Sequence[dict], controllers: Sequence, reference_label: str, speeds: Sequence[float],
              distribution: wd.WindDistribution) -> dict:
    """Everything the report shows (module docstring) as plain data."""
    speeds = sorted(float(v) for v in speeds)
    weights_array = wd.bin_weights(speeds, distribution)
    weights = dict(zip(speeds, weights_array.tolist()))
    edges = wd.bin_edges(speeds).tolist()
    ref_records = [r for r in records if r["controller"] == reference_label and _ok(r)]
    rated = next((float(r["rated_generator_speed"]) for r in ref_records), float("nan"))
    if not math.isfinite(rated):
        rated = next((float(r["rated_generator_speed"]) for r in records if _ok(r)), float("nan"))
    labels = [c.label for c in controllers]
    by = {(r["controller"], float(r["wind_speed"])): [] for r in records}
    for r in records:
        by[(r["controller"], float(r["wind_speed"]))].append(r)
    per_bin = {c: {v: bin_mean(by.get((c, v), []), rated) for v in speeds} for c in labels}
    for c in labels:
        shares = {}
        for load in LOADS:
            d = [per_bin[c][v][load.key] for v in speeds]
            shares[load.key] = wd.bin_lifetime_dels(weights_array, d, load.exponent).tolist()
        for i, v in enumerate(speeds):
            for load in LOADS:
                per_bin[c][v][f"{load.key}_lifetime_share"] = shares[load.key][i]
    over_range = {c: range_figures(speeds, per_bin[c], weights) for c in labels}
    ratios = {c: {k: _ratio(over_range[c][k], over_range[reference_label][k])
                  for k in ("energy", "pitch_travel") + tuple(EXPONENT)} for c in labels}
    verdicts = {c: verdict(records, c, reference_label, speeds, weights, rated) for c in labels
                if c != reference_label}
    return {"speeds": speeds, "bin_edges": edges, "weights": [weights[v] for v in speeds],
            "distribution": {"mean": distribution.mean, "shape": distribution.shape,
                             "description": distribution.describe()},
            "reference": reference_label, "rated_generator_speed": rated,
            "per_bin": {c: {f"{v:g}": per_bin[c][v] for v in speeds} for c in labels},
            "over_range": over_range, "ratios": ratios, "verdicts": verdicts}


def verdict(records: Sequence[dict], label: str, reference_label: str, speeds: Sequence[float],
            weights: dict[float, float], rated: float) -> dict:
    """``label`` against the reference on the seeds held out for it (and for the reference) (module
    docstring): per-bin checks, the range checks over the bins with a held-out seed, and ``met``."""
    def held(c: str, v: float) -> dict[int, dict]:
        return {r["seed"]: r for r in records if r["controller"] == c and float(r["wind_speed"]) == v
                and r["split"] == "held-out"}

    bins, used, skipped = {}, [], []
    ours_bins, ref_bins = {}, {}
    for v in speeds:
        mine, theirs = held(label, v), held(reference_label, v)
        seeds = sorted(set(mine) & set(theirs))
        if not seeds:
            skipped.append(v)
            bins[f"{v:g}"] = {"seeds": [], "checks": {}, "met": None}
            continue
        used.append(v)
        ours_bins[v] = bin_mean([mine[s] for s in seeds], rated)
        ref_bins[v] = bin_mean([theirs[s] for s in seeds], rated)
        checks = {}
        for key, _, kind, bound in BIN_TARGETS:
            ratio = _ratio(ours_bins[v][key], ref_bins[v][key])
            if key == "overspeed_peak":  # compared as the peak speeds: the overspeed may be negative
                ratio = _ratio(ours_bins[v]["generator_speed_max"], ref_bins[v]["generator_speed_max"])
            checks[key] = {"value": ours_bins[v][key], "reference": ref_bins[v][key], "ratio": ratio,
                           "bound": bound, "kind": kind, "met": _passes(ratio, kind, bound)}
        bins[f"{v:g}"] = {"seeds": seeds, "checks": checks, "met": all(c["met"] for c in checks.values())}
    range_checks = {}
    if used:
        ours, ref = range_figures(used, ours_bins, weights), range_figures(used, ref_bins, weights)
        for key, _, kind, bound in RANGE_TARGETS:
            ratio = _ratio(ours[key], ref[key])
            range_checks[key] = {"value": ours[key], "reference": ref[key], "ratio": ratio, "bound": bound,
                                 "kind": kind, "met": _passes(ratio, kind, bound)}
    bins_met = [b["met"] for b in bins.values() if b["met"] is not None]
    return {"bins": bins, "range": range_checks, "bins_used": used, "bins_without_held_out_seed": skipped,
            "bins_met": sum(bool(m) for m in bins_met), "bins_judged": len(bins_met),
            "range_met": bool(range_checks) and all(c["met"] for c in range_checks.values()),
            "met": bool(used) and all(bins_met) and all(c["met"] for c in range_checks.values())}


# ------------------------------------------------------------------ writing
def _fmt(value: float, key: str) -> str:
    m = METRIC_BY_KEY.get(key)
    if not isinstance(value, (int, float)) or not math.isfinite(value):
        return "n/a"
    if key == "overspeed_peak":
        return f"{100.0 * value:+.1f} %"
    return format(value * m.scale, m.fmt) if m else f"{value:.4g}"


BIN_COLUMNS = ("power_mean", "generator_speed_std", "overspeed_peak", "platform_pitch_peak", "platform_pitch_std",
               "tower_moment_max", "tower_moment_min", "pitch_travel", "del_tower", "del_blade_root", "del_shaft")


def _heading(key: str) -> str:
    if key == "overspeed_peak":
        return "peak overspeed"
    m = METRIC_BY_KEY[key]
    return f"{m.label} [{m.shown_unit}]"


def write_report(summary: dict, records: Sequence[dict], campaign, out: str | Path, engine_text: str) -> Path:
    """``dlc.md`` and ``dlc.json`` in ``out`` (figures: :func:`write_figures`)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    ref = summary["reference"]
    labels = list(summary["per_bin"])
    speeds = summary["speeds"]
    failed = [r for r in records if not _ok(r)]
    reused = sum(bool(r.get("reused")) for r in records)
    lines = [f"# Whole-range evaluation (DLC 1.1): {Path(campaign.model).stem}", "",
             f"Model `{campaign.model}`.  Like IEC 61400-1 DLC 1.1 (power production in normal turbulence): every "
             f"controller flown in OpenFAST on the same TurbSim fields (IEC Kaimal NTM, turbulence class "
             f"{campaign.turbulence_class}), {campaign.tmax:g} s a case, statistics over t >= "
             f"{campaign.transient:g} s; speeds {', '.join(f'{v:g}' for v in speeds)} m/s x seeds "
             f"{', '.join(str(s) for s in campaign.seeds)}.  Cases run on: {engine_text}; {reused} of "
             f"{len(records)} runs from the result cache.", "",
             "## Controllers", "", "| controller | flown by | file | training cases in its file |",
             "| --- | --- | --- | ---: |"]
    for c in campaign.controllers:
        lib = "discon_py library" if c.kind == "discon_py" else "ROSCO's libdiscon.so"
        note = " (the model's own, reference)" if c.label == ref and c.model_own else (
            " (reference)" if c.label == ref else "")
        lines.append(f"| {c.label}{note} | {lib} | `{c.path}` | {len(c.training_cases)} |")
    lines += ["", f"Initial conditions of every controller: "
              + (f"the operating point of `{campaign.extra.get('initial_conditions_file')}`, the platform's from the "
                 f"model's table (moved beyond its speeds by that file's plant)" if campaign.extra.get("initial_conditions_file") else "the model table's or the "
                 "model's own") + ".", "",
              f"Wind distribution: {summary['distribution']['description']}; bins between the midpoints of the "
              f"speeds ({summary['bin_edges'][0]:g} to {summary['bin_edges'][-1]:g} m/s), weights "
              + ", ".join(f"{v:g}: {w:.4f}" for v, w in zip(speeds, summary["weights"]))
              + f" (sum {sum(summary['weights']):.4f} of the year).  DELs: pCrunch (fatpack rainflow, 100 bins, no "
              "Goodman correction), 1 Hz equivalent over the window; lifetime DEL = (sum w_i DEL_i^m / sum w_i)^(1/m) "
              "over the bins (discon_py.dlc.wind_distribution).  Peak overspeed against the reference's rated "
              f"generator speed, {summary['rated_generator_speed'] * 30.0 / math.pi:.2f} rpm.", ""]
    if failed:
        lines += ["**Failed runs** (their bins fail):", ""] + [
            f"- {r['controller']}, {r['wind_speed']:g} m/s, seed {r['seed']}: {r.get('error')}" for r in failed] + [""]
    lines += ["## Over the range (all cases)", "",
              f"Ratios to {ref}.  Energy a year in GWh; lifetime DELs in MN m; pitch travel in degrees a year.", "",
              "| controller | AEP [GWh] | ratio | tower DEL | ratio | blade-root DEL | ratio | LSS DEL | ratio | "
              "pitch travel [deg/yr] | ratio |", "| --- |" + " ---: |" * 10]
    for c in labels:
        r, q = summary["over_range"][c], summary["ratios"][c]
        cells = [f"{r['energy'] * 1e-9:.2f}", f"{q['energy']:.3f}"]
        for load in LOADS:
            cells += [f"{r[load.key] * 1e-6:.4g}", f"{q[load.key]:.3f}"]
        cells += [f"{r['pitch_travel'] * 180.0 / math.pi:.3g}", f"{q['pitch_travel']:.3f}"]
        lines.append(f"| {c} | " + " | ".join(cells) + " |")
    lines += ["", "## Verdict against the targets (held-out cases only)", "",
              "Per bin: mean power >= 99.5 % of the reference's; generator speed STD, peak overspeed (as the peak "
              "generator speed) and peak platform pitch no higher.  Over the bins with a held-out seed: energy >= "
              "the reference's, tower-base DEL <= 0.95x, blade-root and LSS DELs <= 1x, pitch travel <= 1.05x.", ""]
    for c, v in summary["verdicts"].items():
        lines += [f"### {c} against {ref}: {'**met**' if v['met'] else '**not met**'}", ""]
        if v["bins_without_held_out_seed"]:
            lines.append("Bins without a held-out seed (not judged): "
                         + ", ".join(f"{x:g}" for x in v["bins_without_held_out_seed"]) + " m/s.")
            lines.append("")
        lines += ["| over the range | value | reference | ratio | bound | met |", "| --- | ---: | ---: | ---: | ---: | --- |"]
        for key, label, kind, bound in RANGE_TARGETS:
            ch = v["range"].get(key)
            if ch is None:
                continue
            scale, unit = (1e-9, "GWh") if key == "energy" else ((180.0 / math.pi, "deg/yr") if key == "pitch_travel"
                                                                else (1e-6, "MN m"))
            lines.append(f"| {label} [{unit}] | {ch['value'] * scale:.4g} | {ch['reference'] * scale:.4g} | "
                         f"{ch['ratio']:.3f} | {'>=' if kind == 'min' else '<='} {bound:g} | "
                         f"{'yes' if ch['met'] else '**no**'} |")
        lines += ["", "| bin [m/s] | seeds | " + " | ".join(f"{label} ratio" for _, label, _, _ in BIN_TARGETS)
                  + " | met |", "| --- | --- |" + " ---: |" * len(BIN_TARGETS) + " --- |"]
        for speed, b in v["bins"].items():
            if b["met"] is None:
                lines.append(f"| {speed} | none held out |" + " |" * len(BIN_TARGETS) + " n/a |")
                continue
            cells = [f"{b['checks'][k]['ratio']:.3f}" + ("" if b["checks"][k]["met"] else " **x**")
                     for k, _, _, _ in BIN_TARGETS]
            lines.append(f"| {speed} | {', '.join(map(str, b['seeds']))} | " + " | ".join(cells)
                         + f" | {'yes' if b['met'] else '**no**'} |")
        lines += ["", f"{v['bins_met']} of {v['bins_judged']} judged bins met; the range "
                  f"{'met' if v['range_met'] else 'not met'}.", ""]
    lines += ["## Per speed bin (mean over all seeds)", "",
              "DELs: 1 Hz equivalent over the window (seeds combined by damage); in brackets each bin's share of "
              "the lifetime DEL.", ""]
    head = "| bin | controller | " + " | ".join(_heading(k) for k in BIN_COLUMNS) + " |"
    lines += [head, "| --- | --- |" + " ---: |" * len(BIN_COLUMNS)]
    for speed in speeds:
        for c in labels:
            b = summary["per_bin"][c][f"{speed:g}"]
            cells = []
            for k in BIN_COLUMNS:
                text = _fmt(b[k], k)
                if k in EXPONENT:
                    text += f" ({_fmt(b[f'{k}_lifetime_share'], k)})"
                cells.append(text)
            lines.append(f"| {speed:g} | {c} | " + " | ".join(cells) + " |")
    lines += ["", "## Cases", "", "| controller | speed | seed | split | status | from cache | mean power [MW] | "
              "speed STD [rpm] | tower DEL [MN m] | blade-root DEL [MN m] | LSS DEL [MN m] |",
              "| --- | ---: | ---: | --- | --- | --- | ---: | ---: | ---: | ---: | ---: |"]
    for r in records:
        m = r["metrics"]
        lines.append(f"| {r['controller']} | {r['wind_speed']:g} | {r['seed']} | {r['split']} | "
                     f"{r.get('status', 'ok')} | {'yes' if r.get('reused') else 'no'} | "
                     + " | ".join(_fmt(m[k], k) for k in ("power_mean", "generator_speed_std", "del_tower",
                                                          "del_blade_root", "del_shaft")) + " |")
    lines.append("")
    path = out / "dlc.md"
    path.write_text("\n".join(lines))
    doc = {"model": campaign.model, "speeds": speeds, "seeds": list(campaign.seeds), "tmax": campaign.tmax,
           "transient": campaign.transient, "turbulence_class": campaign.turbulence_class, "engine": engine_text,
           "controllers": [dict(c.__dict__) for c in campaign.controllers], "targets": TARGETS,
           "initial_conditions": campaign.extra.get("initial_conditions"),
           "initial_conditions_file": campaign.extra.get("initial_conditions_file"),
           "training": [list(t) for t in campaign.training], "summary": summary, "cases": list(records)}
    (out / "dlc.json").write_text(json.dumps(_plain(doc), indent=1) + "\n")
    return path


def _plain(value):
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, (np.floating, float)):
        return float(value) if math.isfinite(float(value)) else None
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.bool_):
        return bool(value)
    return value


CURVES = ("power_mean", "generator_speed_std", "overspeed_peak", "platform_pitch_peak", "platform_pitch_std",
          "tower_moment_max", "pitch_travel", "del_tower", "del_blade_root", "del_shaft", "blade_pitch_mean",
          "generator_speed_mean")


def write_figures(summary: dict, records: Sequence[dict], out: str | Path, transient: float) -> list[Path]:
    """``curves.png`` (each statistic against the wind speed, a line per controller) and, per speed,
    ``speed_<v>ms.png``: the controllers' time series on the bin's first seed (from their outputs)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..openfast.figure import plot_cases
    from ..openfast.output import read_output, to_time_series

    out = Path(out)
    speeds = summary["speeds"]
    cols = 4
    rows = math.ceil(len(CURVES) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.0 * cols, 3.0 * rows), sharex=True)
    for ax, key in zip(axes.flat, CURVES):
        for c, bins in summary["per_bin"].items():
            y = [bins[f"{v:g}"][key] for v in speeds]
            scale = 100.0 if key == "overspeed_peak" else METRIC_BY_KEY[key].scale
            ax.plot(speeds, np.asarray(y, dtype=float) * scale, marker="o", ms=3, lw=1.0, label=c)
        ax.set_title(_heading(key).replace("peak overspeed", "peak overspeed [%]"), fontsize="small")
        ax.grid(True, lw=0.3)
    for ax in axes.flat[len(CURVES):]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel("mean wind speed [m/s]")
    axes.flat[0].legend(fontsize="x-small")
    fig.suptitle("per speed bin, mean over seeds", fontsize="medium")
    fig.tight_layout()
    paths = [out / "curves.png"]
    fig.savefig(paths[0], dpi=100)
    plt.close(fig)
    for v in speeds:
        first = [r for r in records if float(r["wind_speed"]) == v and _ok(r) and r.get("outb")]
        if not first:
            continue
        seed = min(r["seed"] for r in first)
        series = [(r["controller"], to_time_series(read_output(r["outb"])))
                  for r in first if r["seed"] == seed and Path(r["outb"]).is_file()]
        if series:
            paths.append(plot_cases(series, out / f"speed_{v:g}ms.png", transient,
                                    title=f"{v:g} m/s, TurbSim seed {seed}"))
    return paths
