"""The simulator's recorded time series: its columns (name, unit, description) and
:class:`TimeSeries` with CSV and JSON-metadata reading and writing.
"""
from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from enum import IntEnum
from pathlib import Path

import numpy as np

from ..quantities import Quantity

#: a recorded time-series column
Column = Quantity


COLUMNS: tuple[Column, ...] = (
    Column("time", "s", "simulation time"),
    Column("wind", "m/s", "rotor-effective wind speed v"),
    Column("relative_wind", "m/s", "relative wind v_r = v - (x_dot + h_t phi_dot + d_dot), see plant"),
    Column("generator_speed", "rad/s", "generator speed omega_g = N_g omega_r"),
    Column("rotor_speed", "rad/s", "rotor speed omega_r"),
    Column("blade_pitch", "rad", "blade pitch beta (actuator output)"),
    Column("pitch_command", "rad", "collective blade pitch command"),
    Column("generator_torque", "N m", "generator torque tau_g (actuator output, high-speed shaft)"),
    Column("torque_command", "N m", "generator torque command"),
    Column("electrical_power", "W", "electrical power eta tau_g omega_g"),
    Column("aero_torque", "N m", "aerodynamic torque tau_a (low-speed shaft)"),
    Column("thrust", "N", "rotor thrust F_a"),
    Column("tip_speed_ratio", "-", "tip-speed ratio omega_r R / v_r"),
    Column("platform_pitch", "rad", "platform pitch phi, positive downwind"),
    Column("platform_pitch_rate", "rad/s", "platform pitch rate phi_dot"),
    Column("platform_pitch_acceleration", "rad/s^2", "platform pitch acceleration phi_ddot"),
    Column("platform_surge", "m", "platform surge x of the pitch centre (0 when surge is not modelled)"),
    Column("tower_deflection", "m", "tower-top fore-aft deflection d of the first mode (0 for a rigid tower)"),
    Column("tower_base_moment", "N m", "tower-base fore-aft bending moment M_yt (force summation, see plant)"),
    Column("wave_surge_force", "N", "first-order wave excitation of surge held over the step (0 in still water)"),
    Column("wave_pitch_moment", "N m",
           "first-order wave excitation of pitch about the pitch centre, held over the step"),
    Column("rotor_tilt_moment", "N m", "the rotor's tilt moment M_y on the platform and the tower base, from the "
           "wind's vertical shear (see plant; 0 when not modelled)"),
    Column("ballast_moment", "N m", "ballast platform moment M_b = g l_b m_b (actuator output)"),
    Column("ballast_moment_command", "N m", "ballast moment command"),
    Column("cable_moment", "N m", "cable platform moment M_c made by the length changes, "
           "sum_i [M_i(DeltaL_i) - M_i(0)] at the current pitch (the lines' passive moment excluded)"),
    Column("cable_moment_command", "N m", "cable moment commanded in the law's model, sum_i g_i DeltaL_i"),
    Column("pitch_compensation", "rad", "blade pitch compensation beta_c reported by the controller"),
    Column("torque_compensation", "N m", "generator torque compensation tau_g,c reported by the controller"),
    Column("fault", "-", "controller fault code (0 healthy, see discon_py.law.faults)"),
    Column("ballast_mass", "kg", "ballast water moved m_b (signed, see discon_py.plant.actuators)"),
    Column("cable_tension_min", "N", "smallest cable line tension (0: a slack line)"),
    Column("cable_tension_max", "N", "largest cable line tension (actuators.cable_tension_max: a slipping brake)"),
)


C = IntEnum("C", {c.name: k for k, c in enumerate(COLUMNS)})


N_COLUMNS = len(COLUMNS)


_BY_NAME = {c.name: k for k, c in enumerate(COLUMNS)}


@dataclass
class TimeSeries:
    """Simulated time series: ``data[row, column]`` with :data:`COLUMNS` (see the module docstring)."""

    data: np.ndarray
    columns: tuple[Column, ...] = COLUMNS
    meta: dict = field(default_factory=dict)

    def __post_init__(self):
        self.data = np.asarray(self.data, dtype=np.float64)
        if self.data.ndim != 2 or self.data.shape[1] != len(self.columns):
            raise ValueError(f"data shaped {self.data.shape} does not match {len(self.columns)} columns")
        self._index = {c.name: k for k, c in enumerate(self.columns)}

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.data[:, self._index[name]]
        except KeyError:
            raise KeyError(f"no column {name!r}; columns: {', '.join(self.names)}") from None

    def __contains__(self, name: str) -> bool:
        return name in self._index

    def __len__(self) -> int:
        return self.data.shape[0]

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(c.name for c in self.columns)

    @property
    def units(self) -> dict[str, str]:
        return {c.name: c.unit for c in self.columns}

    @property
    def time(self) -> np.ndarray:
        return self["time"]

    @property
    def ok(self) -> bool:
        return self.meta.get("status", "ok") == "ok"

    def window(self, start: float, stop: float | None = None) -> "TimeSeries":
        """Rows with start <= time <= stop (the study discards the first 200 s this way): a view of
        those rows where the time column increases (a run that did not diverge; copy it to change
        it), else a copy of the rows that qualify."""
        t = self.time
        high = np.inf if stop is None else stop + 1e-9
        if t.size and np.isfinite(t[-1]) and (t.size < 2 or np.all(t[1:] > t[:-1])):
            first = int(np.searchsorted(t, start - 1e-9, side="left"))
            last = int(np.searchsorted(t, high, side="right"))
            rows = self.data[first:last]
        else:
            rows = self.data[(t >= start - 1e-9) & (t <= high)]
        return TimeSeries(rows, self.columns, dict(self.meta, window=(start, stop)))

    def header(self) -> list[str]:
        return [f"{c.name} [{c.unit}]" for c in self.columns]

    def write_csv(self, path: str | os.PathLike, comments: bool = False) -> Path:
        """CSV whose first row is the header ``name [unit]``, then one row per sample.

        ``comments=True`` puts the metadata first as ``# key: value`` lines
        (:meth:`read_csv` reads both forms); :meth:`write_meta` writes it to
        a JSON file instead."""
        path = Path(path)
        lines = []
        if comments:
            for k, v in self.meta.items():
                text = str(v).replace("\n", " ")
                lines.append(f"# {k}: {text}")
        lines.append(",".join(self.header()))
        with path.open("w") as fh:
            fh.write("\n".join(lines) + "\n")
            np.savetxt(fh, self.data, delimiter=",", fmt="%.10g")
        return path

    def write_meta(self, path: str | os.PathLike) -> Path:
        """The metadata and the column table (name, unit, description) as JSON."""
        path = Path(path)
        doc = {"meta": {k: (v if isinstance(v, (int, float, str, bool, type(None))) else str(v))
                        for k, v in self.meta.items()},
               "columns": [{"name": c.name, "unit": c.unit, "description": c.description} for c in self.columns]}
        path.write_text(json.dumps(doc, indent=1) + "\n")
        return path

    @classmethod
    def read_csv(cls, path: str | os.PathLike) -> "TimeSeries":
        """Read a file written by :meth:`write_csv` (any column set with ``name [unit]`` headers)."""
        path = Path(path)
        meta, header, skip = {}, None, 0
        with path.open() as fh:
            for line in fh:
                skip += 1
                if line.startswith("#"):
                    k, _, v = line[1:].strip().partition(": ")
                    meta[k] = v
                    continue
                header = line.strip()
                break
        if header is None:
            raise ValueError(f"{path}: no header row")
        columns = []
        for cell in header.split(","):
            cell = cell.strip()
            name, _, rest = cell.partition(" [")
            unit = rest[:-1] if rest.endswith("]") else ""
            known = COLUMNS[_BY_NAME[name]].description if name in _BY_NAME else ""
            columns.append(Column(name, unit, known))
        data = np.loadtxt(path, delimiter=",", comments=None, skiprows=skip, ndmin=2)
        return cls(data.reshape(-1, len(columns)), tuple(columns), meta)
