"""OpenFAST's tabular output (``.out`` text, ``.outb`` binary) as named arrays with units.

:func:`read_output` reads either format with openfast-io's ``FASTOutputFile``
into an :class:`OpenFASTOutput`: ``out["GenSpeed"]`` is a float64 array in
OpenFAST's own unit (``out.units["GenSpeed"] == "rpm"``), ``out.si("GenSpeed")``
the same channel in SI (rad/s; :data:`SI_UNITS` lists the conversions).

:func:`to_time_series` maps a case's channels onto the built-in simulator's
:class:`~discon_py.sim.simulator.TimeSeries` columns, so that the study's own
:func:`discon_py.sim.metrics.case_metrics` computes the per-case metrics (the
mapping is :data:`STUDY_COLUMNS`; columns OpenFAST does not output are NaN,
the ballast and cable moments are zero: the plain case has no platform
actuators, and the fault count is the library's log's when there is one).
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

#: OpenFAST unit -> (SI unit, factor to SI)
SI_UNITS: dict[str, tuple[str, float]] = {
    "s": ("s", 1.0), "sec": ("s", 1.0),
    "deg": ("rad", math.pi / 180.0), "deg/s": ("rad/s", math.pi / 180.0),
    "deg/s^2": ("rad/s^2", math.pi / 180.0),
    "rpm": ("rad/s", 2.0 * math.pi / 60.0),
    "kN": ("N", 1e3), "kN-m": ("N m", 1e3), "kNm": ("N m", 1e3), "kW": ("W", 1e3),
    "N": ("N", 1.0), "N-m": ("N m", 1.0), "Nm": ("N m", 1.0), "W": ("W", 1.0),
    "m": ("m", 1.0), "m/s": ("m/s", 1.0), "m/s^2": ("m/s^2", 1.0), "-": ("-", 1.0), "": ("-", 1.0),
}

#: study column -> OpenFAST channel (converted to SI)
STUDY_COLUMNS: dict[str, str] = {
    "time": "Time",
    "wind": "Wind1VelX",
    "relative_wind": "RtVAvgxh",
    "generator_speed": "GenSpeed",
    "rotor_speed": "RotSpeed",
    "blade_pitch": "BldPitch1",
    "generator_torque": "GenTq",
    "electrical_power": "GenPwr",
    "aero_torque": "RtAeroMxh",
    "thrust": "RtAeroFxh",
    "tip_speed_ratio": "RtTSR",
    "platform_pitch": "PtfmPitch",
    "platform_surge": "PtfmSurge",
    "platform_pitch_rate": "PtfmRVyt",
    "platform_pitch_acceleration": "PtfmRAyt",
    "tower_base_moment": "TwrBsMyt",
}


class OutputError(ValueError):
    """An OpenFAST output file is missing, unreadable or lacks a channel."""


@dataclass
class OpenFASTOutput:
    """OpenFAST channels: name -> float64 array, and each channel's unit as OpenFAST writes it."""

    channels: dict[str, np.ndarray]
    units: dict[str, str]
    path: Path
    description: str = ""
    meta: dict = field(default_factory=dict)

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.channels[name]
        except KeyError:
            raise OutputError(f"{self.path}: no channel {name!r}") from None

    def __contains__(self, name: str) -> bool:
        return name in self.channels

    def __len__(self) -> int:
        return len(next(iter(self.channels.values()), ()))

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(self.channels)

    @property
    def time(self) -> np.ndarray:
        """The time channel (s): ``Time`` in OpenFAST output, ``time`` in the library's log."""
        return self["Time"] if "Time" in self.channels else self["time"]

    def si_unit(self, name: str) -> str:
        """The SI unit of a channel (:data:`SI_UNITS`; unknown units are kept)."""
        return SI_UNITS.get(self.units.get(name, ""), (self.units.get(name, ""), 1.0))[0]

    def si(self, name: str) -> np.ndarray:
        """A channel converted to SI (:meth:`si_unit`)."""
        factor = SI_UNITS.get(self.units.get(name, ""), ("", 1.0))[1]
        return self[name] * factor


def read_output(path: str | os.PathLike) -> OpenFASTOutput:
    """Read an OpenFAST ``.out`` or ``.outb`` file with openfast-io."""
    try:
        from openfast_io.FAST_output_reader import FASTOutputFile
    except ImportError as e:
        raise OutputError("reading OpenFAST output needs openfast-io: pip install 'discon_py[openfast]'") from e
    path = Path(path)
    if not path.is_file():
        raise OutputError(f"OpenFAST output {path} does not exist")
    try:
        f = FASTOutputFile(str(path))
    except (ValueError, OSError, IndexError) as e:
        raise OutputError(f"{path}: not a readable OpenFAST output file ({e})") from None
    names = [str(n) for n in f.info["attribute_names"]]
    units = [str(u).strip().strip("()") for u in f.info["attribute_units"]]
    data = np.asarray(f.data, dtype=np.float64)
    if data.ndim != 2 or data.shape[1] != len(names):
        raise OutputError(f"{path}: {len(names)} channel names for data shaped {data.shape}")
    channels = {n: np.ascontiguousarray(data[:, k]) for k, n in enumerate(names)}
    return OpenFASTOutput(channels, dict(zip(names, units)), path, str(f.info.get("description", "")))


def to_time_series(out: OpenFASTOutput, fault=None, meta: dict | None = None):
    """The study's :class:`~discon_py.sim.simulator.TimeSeries` of an OpenFAST case (SI units).

    ``fault`` (optional): the controller's fault code per output row (from the library's log)."""
    from ..sim.timeseries import COLUMNS, TimeSeries

    n = len(out)
    data = np.full((n, len(COLUMNS)), np.nan)
    for k, column in enumerate(COLUMNS):
        channel = STUDY_COLUMNS.get(column.name)
        if channel is not None and channel in out:
            data[:, k] = out.si(channel)
        elif column.name in ("ballast_moment", "ballast_moment_command", "cable_moment", "cable_moment_command",
                             "fault"):
            data[:, k] = 0.0
    for required in ("time", "generator_speed", "blade_pitch", "generator_torque", "electrical_power",
                     "platform_pitch", "tower_base_moment", "wind"):
        if STUDY_COLUMNS[required] not in out:
            raise OutputError(f"{out.path}: the metrics need channel {STUDY_COLUMNS[required]!r}, "
                              f"which the case did not output")
    if fault is not None:
        data[:, [c.name for c in COLUMNS].index("fault")] = np.asarray(fault, dtype=float)
    healthy = bool(np.all(np.isfinite(data[:, 0])))
    info = dict(meta or {}, status="ok" if healthy else "non-finite time")
    return TimeSeries(data, COLUMNS, info)


def read_library_log(path: str | os.PathLike) -> OpenFASTOutput:
    """The discon_py library's log (``<root>.discon_py.tsv``: a names row, a units row, then one
    tab-separated row per logged call) in the same container, in the library's SI units."""
    path = Path(path)
    with open(path) as f:
        names = f.readline().rstrip("\n").split("\t")
        units = f.readline().rstrip("\n").split("\t")
    data = np.loadtxt(path, delimiter="\t", skiprows=2, ndmin=2)
    if data.shape[1] != len(names):
        raise OutputError(f"{path}: {len(names)} column names for {data.shape[1]} columns")
    channels = {n: np.ascontiguousarray(data[:, k]) for k, n in enumerate(names)}
    return OpenFASTOutput(channels, dict(zip(names, units)), path, "discon_py library log")
