"""Initial conditions near the operating point: blade pitch, rotor speed, platform pitch and surge.

A short OpenFAST run started from rest spends minutes settling the platform;
started near the steady operating point of its mean wind it is usable after
a transient of about a minute.  Four ElastoDyn initial conditions matter:
``BlPitch(1..3)``, ``RotSpeed``, ``PtfmPitch`` and ``PtfmSurge``.

Where the numbers come from
---------------------------
* **A discon_py parameter file** (:func:`from_parameters`): above rated, the
  blade pitch is the tuning's steady operating point at the mean wind
  (:func:`discon_py.tuning.operating_points.find_operating_points`, rated rotor
  speed); at or below rated, the plant's region-2 equilibrium
  (:meth:`discon_py.plant.model.Plant.equilibrium`: fine pitch, the rotor speed where
  k omega^2 balances the aerodynamic torque).  The platform pitch is the
  parameter file's platform model at rest, ``h_t F_a / k_t``; the surge is not
  in a parameter file.
* **A model table** (:data:`MODEL_TABLES`, :func:`from_model`): states measured in
  OpenFAST for a known model, keyed by the .fst file's stem, interpolated
  linearly in the mean wind (and held beyond the table's ends).  It gives the
  platform pitch and surge of discon_py cases (a parameter file's rigid
  platform model is not the hydrodynamic one: it overestimates the IEA 15 MW
  VolturnUS-S's mean pitch at 14 m/s by about half) and all four states of ROSCO cases.
* Otherwise the model's own initial conditions are kept (``None`` fields).

All values are SI: rad, rad/s, m.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

RPM = 2.0 * math.pi / 60.0  # rad/s per rpm


@dataclass(frozen=True)
class InitialConditions:
    """ElastoDyn initial conditions; ``None`` keeps the model's value."""

    blade_pitch: float | None = None  # rad, all blades
    rotor_speed: float | None = None  # rad/s
    platform_pitch: float | None = None  # rad
    platform_surge: float | None = None  # m
    source: str = "the model's own"

    def merged(self, other: "InitialConditions") -> "InitialConditions":
        """These values, with ``other``'s where these are ``None``."""
        fields = {name: getattr(self, name) if getattr(self, name) is not None else getattr(other, name)
                  for name in ("blade_pitch", "rotor_speed", "platform_pitch", "platform_surge")}
        sources = [s for s in (self.source, other.source) if s and s != "the model's own"]
        return replace(self, **fields, source="; ".join(sources) or self.source)

    def describe(self) -> str:
        """One line in degrees and rpm, for people."""
        def fmt(x, scale, unit):
            return "model's" if x is None else f"{x / scale:.3g} {unit}"
        return (f"blade pitch {fmt(self.blade_pitch, math.radians(1), 'deg')}, rotor "
                f"{fmt(self.rotor_speed, RPM, 'rpm')}, platform pitch {fmt(self.platform_pitch, math.radians(1), 'deg')}, "
                f"surge {fmt(self.platform_surge, 1.0, 'm')} ({self.source})")


#: Measured steady states: .fst stem -> rows of (mean wind m/s, blade pitch deg, rotor rpm,
#: platform pitch deg, surge m).  IEA-15-240-RWT-UMaineSemi: OpenFAST v5.0.0 with ROSCO 2.10.6 and
#: the model's DISCON.IN (ROSCO 2.10.6 wheel, Examples/Test_Cases), means of settled runs.
MODEL_TABLES: dict[str, tuple[tuple[float, float, float, float, float], ...]] = {
    "IEA-15-240-RWT-UMaineSemi": (
        (14.0, 9.7, 7.56, 2.6, 15.0),
        (20.0, 17.5, 7.56, 1.55, 11.7),
    ),
}


def from_model(fst: str | Path, wind_speed: float) -> InitialConditions:
    """The model table's states at ``wind_speed`` (empty when the model has no table)."""
    rows = MODEL_TABLES.get(Path(fst).stem)
    if not rows:
        return InitialConditions()
    t = np.asarray(rows, dtype=float)
    v = float(wind_speed)
    at = [float(np.interp(v, t[:, 0], t[:, k])) for k in range(1, 5)]
    return InitialConditions(blade_pitch=math.radians(at[0]), rotor_speed=at[1] * RPM,
                             platform_pitch=math.radians(at[2]), platform_surge=at[3],
                             source=f"measured table of {Path(fst).stem}")


def from_parameters(ps, wind_speed: float) -> InitialConditions:
    """Blade pitch, rotor speed and platform pitch of a discon_py parameter set at ``wind_speed``."""
    from ..aero.surfaces import RotorSurfaces
    from ..plant.model import Plant
    from ..tuning.operating_points import find_operating_points

    v = ps.values
    steady = Plant.from_parameters(ps).equilibrium(float(wind_speed))
    pitch, speed = float(steady.blade_pitch), float(steady.rotor_speed)
    source = "plant equilibrium"
    if steady.region == 3:
        points = find_operating_points(v, RotorSurfaces(ps.rotor_performance()), wind_speeds=[float(wind_speed)])
        pitch, speed, source = float(points.pitch[0]), float(points.rotor_speed), "tuning operating point"
    return InitialConditions(blade_pitch=pitch, rotor_speed=speed, platform_pitch=float(steady.platform_pitch),
                             source=f"{source} of {Path(ps.source).name}")


def for_case(fst: str | Path, wind_speed: float | None, ps=None) -> InitialConditions:
    """The initial conditions of a case: the controller's pitch and rotor speed (``ps``, a
    discon_py parameter set, or None for ROSCO), the model table's platform states; no wind
    speed (a wind file of unknown mean) keeps the model's own."""
    if wind_speed is None:
        return InitialConditions()
    table = from_model(fst, wind_speed)
    if ps is None:
        return table
    own = from_parameters(ps, wind_speed)
    if table.platform_pitch is not None:
        own = replace(own, platform_pitch=None)
    return own.merged(table)


def for_range_case(fst: str | Path, wind_speed: float, ps=None) -> InitialConditions:
    """:func:`for_case`, with the platform's states carried beyond the ends of the model's measured table by
    the parameter set's own plant (``discon-py dlc`` flies 4 to 24 m/s; the table holds 14 and 20 m/s).

    Inside the table's speeds, or without a table or a parameter set, this is :func:`for_case`.  Outside,
    the table's holding its end value would start a 4 m/s case with the 14 m/s platform pitch and surge
    (2.6 deg and 15 m for the IEA 15 MW VolturnUS-S), and the slow surge mode would ring through the kept
    window.  Instead, the table's nearest row is moved by the change of the plant's steady state between
    the row's wind and the case's (:meth:`discon_py.plant.model.Plant.equilibrium`): platform pitch
    phi = phi_table(edge) + phi_plant(V) - phi_plant(edge), and the same for the surge of the reference
    point at still-water level, x_rc - z_rc sin(phi) (the plant's surge is the pitch centre's)."""
    from ..plant.frame import pitch_centre_height
    from ..plant.model import Plant

    ic = for_case(fst, wind_speed, ps)
    rows = MODEL_TABLES.get(Path(fst).stem)
    if ps is None or not rows or wind_speed is None:
        return ic
    speeds = [row[0] for row in rows]
    v = float(wind_speed)
    if speeds[0] <= v <= speeds[-1] or ic.platform_pitch is None:
        return ic
    edge = speeds[0] if v < speeds[0] else speeds[-1]
    plant = Plant.from_parameters(ps)
    z_rc = pitch_centre_height(ps.values)
    here, there = plant.equilibrium(v), plant.equilibrium(edge)

    def surge(steady) -> float:
        return float(steady.platform_surge) - z_rc * math.sin(float(steady.platform_pitch))

    pitch = ic.platform_pitch + float(here.platform_pitch) - float(there.platform_pitch)
    moved = ic.platform_surge + surge(here) - surge(there) if ic.platform_surge is not None else None
    return replace(ic, platform_pitch=pitch, platform_surge=moved,
                   source=f"{ic.source}, the platform's moved from {edge:g} m/s by the plant of {Path(ps.source).name}")
