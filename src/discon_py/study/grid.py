"""A turbine's own study grid: wind speeds, the tower normaliser's reference speed, the findings' bands.

The paper's study (shared/reference/study.md) is written for the DTU 10 MW
rotor (rated wind speed 11.4 m/s, cut-out 25 m/s): mean wind speeds 12, 13,
..., 24 m/s, the tower-base moment normalised by the Baseline's mean moment
at 12 m/s, "just above rated" / "the lower above-rated winds" = 12-14 m/s and
"high winds" = 20-24 m/s.  Turbines with another rated wind speed need the
same grid *relative to their own operating range*, so every per-turbine
constant of the study comes from the parameter file's ``turbine`` block
(:func:`turbine_grid`):

* ``speeds``: every integer wind speed ``V`` [m/s] with
  ``V_rated < V < V_cut-out`` (``turbine.rated_wind_speed``,
  ``turbine.cut_out_wind_speed``): the paper's 12..24 m/s for 11.4 and 25 m/s;
* ``reference_speed``: the first of them, the lowest integer speed above
  rated (the paper's 12 m/s), where the Baseline's mean tower-base moment
  normalises the tower metrics;
* ``bands.low_max`` = ``reference_speed + LOW_BAND_SPAN`` (2 m/s: the paper's
  12-14 m/s): the speeds "just above rated";
* ``bands.high_min`` = ``V_cut-out - HIGH_BAND_DEPTH`` (5 m/s: the paper's
  20 m/s with its 25 m/s cut-out): the "high winds".

With the shipped files: USFLOWT (11.4, 25 m/s) 12-24 m/s, reference 12,
bands <= 14 and >= 20, as the paper; IEA 15 MW (10.74, 25 m/s) 11-24 m/s,
reference 11, bands <= 13 and >= 20; NREL 5 MW (11.4, 25 m/s) as USFLOWT.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

#: m/s above the reference speed that still count as "just above rated" (the paper: 12-14 m/s)
LOW_BAND_SPAN = 2.0
#: m/s below cut-out where the "high winds" start (the paper: from 20 m/s, cut-out 25 m/s)
HIGH_BAND_DEPTH = 5.0


@dataclass(frozen=True)
class Bands:
    """The wind-speed bands the findings speak of [m/s]: "just above rated" = speeds
    ``<= low_max``, "high winds" = speeds ``>= high_min``."""

    low_max: float
    high_min: float

    def low(self, speeds) -> list[float]:
        return [v for v in speeds if v <= self.low_max]

    def high(self, speeds) -> list[float]:
        return [v for v in speeds if v >= self.high_min]

    def describe(self) -> str:
        return f"just above rated = up to {self.low_max:g} m/s, high winds = from {self.high_min:g} m/s"


#: the paper's bands (DTU 10 MW: 12-14 m/s and 20-24 m/s)
PAPER_BANDS = Bands(low_max=14.0, high_min=20.0)


@dataclass(frozen=True)
class TurbineGrid:
    """The study's per-turbine constants, from one parameter file (see the module docstring)."""

    name: str
    source: str
    rated_wind_speed: float  # m/s
    cut_out_wind_speed: float  # m/s
    speeds: tuple[float, ...]  # m/s, the default grid
    reference_speed: float  # m/s, where the Baseline's mean tower-base moment is the normaliser
    bands: Bands

    def describe(self) -> str:
        v = self.speeds
        grid = f"{v[0]:g}-{v[-1]:g} m/s ({len(v)} speeds)" if len(v) > 1 else f"{v[0]:g} m/s"
        return (f"rated {self.rated_wind_speed:g} m/s, cut-out {self.cut_out_wind_speed:g} m/s: grid {grid}, "
                f"tower normaliser at {self.reference_speed:g} m/s, {self.bands.describe()}")


def default_speeds(rated: float, cut_out: float) -> tuple[float, ...]:
    """Every integer wind speed strictly between ``rated`` and ``cut_out`` [m/s]."""
    first, last = math.floor(rated) + 1, math.ceil(cut_out) - 1
    return tuple(float(v) for v in range(first, last + 1))


def turbine_grid(ps) -> TurbineGrid:
    """The study grid of the turbine of parameter set ``ps`` (see the module docstring); a
    ValueError names the file and the keys when the file leaves no integer speed above rated."""
    v = ps.values
    rated, cut_out = float(v["rated_wind_speed"]), float(v["cut_out_wind_speed"])
    speeds = default_speeds(rated, cut_out)
    if not speeds:
        raise ValueError(f"{ps.source}: turbine.rated_wind_speed ({rated:g} m/s) and turbine.cut_out_wind_speed "
                         f"({cut_out:g} m/s) leave no integer wind speed above rated for the study's grid")
    reference = speeds[0]
    return TurbineGrid(name=str(v["name"]), source=str(ps.source), rated_wind_speed=rated,
                       cut_out_wind_speed=cut_out, speeds=speeds, reference_speed=reference,
                       bands=Bands(low_max=reference + LOW_BAND_SPAN, high_min=cut_out - HIGH_BAND_DEPTH))
