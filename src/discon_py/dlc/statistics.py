"""One DLC case's statistics and damage-equivalent loads from its OpenFAST output, computed by pCrunch.

pCrunch (NREL's post-processing of OpenFAST outputs, ``pip install pCrunch``; 2.1 installs cleanly beside
discon_py's pins, bringing fatpack, numexpr and scipy, and is in the ``openfast`` extra) does the work:

* the statistics over the kept window ``t >= transient`` (:class:`pCrunch.AeroelasticOutput`, trimmed,
  ``summary_stats``: mean, STD, minimum, maximum, absolute maximum per channel);
* the damage-equivalent loads (``AeroelasticOutput.get_DELs`` with a :class:`pCrunch.FatigueParams` of
  Woehler slope ``m`` per channel): fatpack's rainflow count of the series, ranges binned in pCrunch's
  default 100 bins, the residue's half cycles counted as full ones, no mean-stress (Goodman) correction,
  ``N_eq`` = the window's seconds (a 1 Hz equivalent).  On a turbulent moment series this gives about
  0.8 % more than :func:`discon_py.sim.metrics.damage_equivalent_load` (the exact ranges, half cycles as
  0.5), the DEL ``discon-py study`` and ``validate`` report: compare DELs of one tool only.

The loads (:data:`LOADS`): the tower-base fore-aft moment ``TwrBsMyt`` (m = 4, welded steel), the blade-root
out-of-plane moment of blade 1 ``RootMyc1`` (m = 10, composite), the low-speed shaft torque (m = 4) under
whichever of ElastoDyn's names for it the deck outputs (``LSShftMxa``, ``LSShftTq``, ``RotTorq``: one
quantity); :func:`request_channels` switches a load's first name on in a deck that outputs none of them.

The pitch travel is blade 1's ``sum |d beta|`` over the window (:func:`discon_py.sim.metrics.travel`), not
pCrunch's ``total_travel`` (the integral of a central-difference gradient, which halves a one-sample step).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Load:
    """A load whose DEL the report gives: the metric key, its label, ElastoDyn's names for it (the first
    one the output has is used) and the Woehler exponent."""

    key: str
    label: str
    channels: tuple[str, ...]
    exponent: float


LOADS: tuple[Load, ...] = (
    Load("del_tower", "tower-base fore-aft moment", ("TwrBsMyt",), 4.0),
    Load("del_blade_root", "blade-root out-of-plane moment (blade 1)", ("RootMyc1",), 10.0),
    Load("del_shaft", "low-speed shaft torque", ("LSShftMxa", "LSShftTq", "RotTorq"), 4.0),
)


@dataclass(frozen=True)
class Metric:
    """A per-case metric: key, label, SI unit, the unit shown and the scale from SI to it, and the format."""

    key: str
    label: str
    unit: str
    shown_unit: str
    scale: float
    fmt: str = ".3g"


RPM = 60.0 / (2.0 * math.pi)
DEG = 180.0 / math.pi
METRICS: tuple[Metric, ...] = (
    Metric("power_mean", "mean power", "W", "MW", 1e-6, ".3f"),
    Metric("generator_speed_mean", "mean generator speed", "rad/s", "rpm", RPM, ".2f"),
    Metric("generator_speed_std", "generator speed STD", "rad/s", "rpm", RPM, ".3f"),
    Metric("generator_speed_max", "peak generator speed", "rad/s", "rpm", RPM, ".2f"),
    Metric("blade_pitch_mean", "mean blade pitch", "rad", "deg", DEG, ".2f"),
    Metric("pitch_travel", "pitch travel (blade 1)", "rad", "deg", DEG, ".0f"),
    Metric("platform_pitch_mean", "mean platform pitch", "rad", "deg", DEG, ".2f"),
    Metric("platform_pitch_std", "platform pitch STD", "rad", "deg", DEG, ".3f"),
    Metric("platform_pitch_peak", "peak |platform pitch|", "rad", "deg", DEG, ".2f"),
    Metric("tower_moment_max", "tower-base fore-aft moment max", "N m", "MN m", 1e-6, ".1f"),
    Metric("tower_moment_min", "tower-base fore-aft moment min", "N m", "MN m", 1e-6, ".1f"),
    Metric("del_tower", "tower-base DEL (m = 4)", "N m", "MN m", 1e-6, ".1f"),
    Metric("del_blade_root", "blade-root DEL (m = 10)", "N m", "MN m", 1e-6, ".1f"),
    Metric("del_shaft", "low-speed shaft DEL (m = 4)", "N m", "MN m", 1e-6, ".3g"),
    Metric("wind_mean", "mean hub wind", "m/s", "m/s", 1.0, ".2f"),
    Metric("kept_seconds", "kept window", "s", "s", 1.0, ".0f"),
)
METRIC_BY_KEY = {m.key: m for m in METRICS}

#: the channels the statistics read (besides the loads): metric source -> OpenFAST channel
CHANNELS = {"power": "GenPwr", "generator_speed": "GenSpeed", "blade_pitch": "BldPitch1",
            "platform_pitch": "PtfmPitch", "tower_moment": "TwrBsMyt", "wind": "Wind1VelX"}


def require_pcrunch():
    """The ``pCrunch`` package, or a ValueError saying how to install it."""
    try:
        import pCrunch
    except ImportError as e:
        raise ValueError(f"discon-py dlc needs pCrunch for its statistics and DELs: pip install 'discon_py[openfast]' "
                         f"({e})") from None
    return pCrunch


def request_channels(deck) -> dict[str, str]:
    """Switch on, in ``deck``'s ElastoDyn outputs, each load of :data:`LOADS` of which it outputs no name
    (its first name); {load key: the channel it will be read from}.  A deck that already outputs the loads is
    left as it is, so its runs are the same runs (and result-cache entries) as other commands'."""
    outputs = deck.fst_vt["outlist"]["ElastoDyn"]
    chosen = {}
    for load in LOADS:
        on = [c for c in load.channels if outputs.get(c)]
        if not on:
            outputs[load.channels[0]] = True
            on = [load.channels[0]]
        chosen[load.key] = on[0]
    return chosen


def case_statistics(out, transient: float) -> dict:
    """The :data:`METRICS` of one OpenFAST output (:class:`discon_py.openfast.output.OpenFASTOutput`) over
    ``t >= transient``, in SI units, and ``del_channels``: the channel each DEL was read from (module
    docstring).  A load the output lacks gets a NaN DEL."""
    pcrunch = require_pcrunch()
    AeroelasticOutput, FatigueParams = pcrunch.AeroelasticOutput, pcrunch.FatigueParams

    from ..openfast.output import OutputError
    from ..sim.metrics import travel

    missing = [c for c in CHANNELS.values() if c not in out]
    if missing:
        raise OutputError(f"{out.path}: the DLC statistics need channel(s) {', '.join(missing)}, which the case "
                          f"did not output")
    data = {"Time": np.asarray(out.si("Time"), dtype=float)}
    for channel in CHANNELS.values():
        data[channel] = np.asarray(out.si(channel), dtype=float)
    del_channels: dict[str, str | None] = {}
    fatigue = {}
    for load in LOADS:
        channel = next((c for c in load.channels if c in out), None)
        del_channels[load.key] = channel
        if channel is not None:
            data[channel] = np.asarray(out.si(channel), dtype=float)
            fatigue[channel] = FatigueParams(slope=load.exponent)
    t = data["Time"]
    if not np.any(t >= transient) or t[-1] - transient <= 0.0:
        raise ValueError(f"{out.path}: the output ends at {t[-1]:g} s, before the transient of {transient:g} s ends")
    crunched = AeroelasticOutput(data, trim_data=(float(transient), np.inf), fatigue_channels=fatigue)
    stats = crunched.summary_stats()
    dels, _damage = crunched.get_DELs()
    kept_pitch = crunched[CHANNELS["blade_pitch"]]
    c = CHANNELS
    values = {
        "power_mean": stats[c["power"]]["mean"],
        "generator_speed_mean": stats[c["generator_speed"]]["mean"],
        "generator_speed_std": stats[c["generator_speed"]]["std"],
        "generator_speed_max": stats[c["generator_speed"]]["max"],
        "blade_pitch_mean": stats[c["blade_pitch"]]["mean"],
        "pitch_travel": travel(kept_pitch),
        "platform_pitch_mean": stats[c["platform_pitch"]]["mean"],
        "platform_pitch_std": stats[c["platform_pitch"]]["std"],
        "platform_pitch_peak": stats[c["platform_pitch"]]["abs"],
        "tower_moment_max": stats[c["tower_moment"]]["max"],
        "tower_moment_min": stats[c["tower_moment"]]["min"],
        "wind_mean": stats[c["wind"]]["mean"],
        "kept_seconds": float(crunched.elapsed_time),
    }
    for load in LOADS:
        channel = del_channels[load.key]
        values[load.key] = float(dels[channel]) if channel is not None else float("nan")
    values = {k: float(v) for k, v in values.items()}
    values["del_channels"] = del_channels
    return values
