"""The packed parameter record read by the per-step law.

Every parameter declared with ``packed=True`` in :mod:`discon_py.params.declarations`
gets a slot range in one contiguous float64 vector, in declaration order:

* float / int / bool: one slot (bools as 0.0 / 1.0);
* enum: one slot holding the index of the choice in ``choices``;
* array: ``1 + capacity`` slots: the count, then the values (unused slots 0):
  :data:`ARRAY_LENGTH` and :data:`ARRAY_VALUES` are their places from the
  parameter's offset, and :func:`array_slots` the values' slice (the law reads
  them through :mod:`discon_py.law.record_arrays`).

``P.<name>`` is the offset of a parameter.  A few derived quantities the law
needs every step (rated generator speed, torque limits) are appended after
the declared parameters and named in ``P`` as well, so the law never
recomputes them.

Last comes the rotor table block read by the wind speed estimator (ROSCO's
Cp surface): ``cp_pitch`` (count, then up to :data:`CP_PITCH_CAPACITY` blade
pitch angles, rad), ``cp_tsr`` (count, then up to :data:`CP_TSR_CAPACITY`
tip-speed ratios) and ``cp_table`` (the power coefficients row by row, one
row per tip-speed ratio).  It is filled from ``turbine.performance_table``
when an estimator that reads the surface is selected (``pack(values,
rotor)``), and left zero otherwise.
"""
from __future__ import annotations

import hashlib
from enum import IntEnum

import numpy as np

from .declarations import PARAMETERS, Parameter

PACKED: tuple[Parameter, ...] = tuple(p for p in PARAMETERS if p.packed)

#: an array's slots from its offset ``P.<name>``: its length, then its values (value ``n`` at
#: ``P.<name> + ARRAY_VALUES + n``)
ARRAY_LENGTH = 0
ARRAY_VALUES = 1


def array_slots(offset: int, n: int) -> slice:
    """The slice of the first ``n`` values of the array at ``offset`` (a parameter's ``P.<name>``)."""
    return slice(offset + ARRAY_VALUES, offset + ARRAY_VALUES + n)


#: derived slots appended after the declared ones: name -> description
DERIVED = {
    "rated_generator_speed": "rated_rotor_speed * gearbox_ratio (rad/s)",
    "torque_max": "torque_max_ratio * rated_generator_torque (N m)",
    "rated_mechanical_power": "rated_power / generator_efficiency (W)",
    "drivetrain_inertia": "rotor_inertia + generator_inertia * gearbox_ratio^2, on the low-speed shaft (kg m^2)",
    "pitch_floor_value": "pitch_floor, or pitch_min where it is null (rad)",
    "torque_reference_speed_value": "torque reference_speed, or the rated generator speed where it is null (rad/s)",
}

#: capacities of the rotor table block (pitch angles, tip-speed ratios)
CP_PITCH_CAPACITY = 64
CP_TSR_CAPACITY = 64
#: the rotor table block: name -> slots
TABLE = {"cp_pitch": ARRAY_VALUES + CP_PITCH_CAPACITY, "cp_tsr": ARRAY_VALUES + CP_TSR_CAPACITY,
         "cp_table": CP_PITCH_CAPACITY * CP_TSR_CAPACITY}


def _layout() -> dict[str, int]:
    offsets: dict[str, int] = {}
    k = 0
    for p in PACKED:
        offsets[p.name] = k
        k += p.size  # an array's: ARRAY_VALUES + its capacity
    for name in DERIVED:
        offsets[name] = k
        k += 1
    for name, size in TABLE.items():
        offsets[name] = k
        k += size
    offsets["_size"] = k
    return offsets


_OFFSETS = _layout()
RECORD_SIZE: int = _OFFSETS.pop("_size")
P = IntEnum("P", _OFFSETS)

#: version of the layout; stored in checkpoints so a checkpoint cannot be
#: restored into an incompatible build
LAYOUT_HASH = hashlib.sha1(
    ";".join(f"{p.name}:{p.kind}:{p.size}" for p in PACKED).encode() + b"|" + ",".join(DERIVED).encode()
    + b"|" + ",".join(f"{k}:{v}" for k, v in TABLE.items()).encode()
).hexdigest()[:16]

#: estimator modes that read the rotor table
_TABLE_READERS = ("immersion_invariance", "extended_kalman")


def needs_rotor_table(values: dict[str, object]) -> bool:
    """True if the law reads the Cp surface with these parameters."""
    return values.get("wind_estimator") in _TABLE_READERS


def pack(values: dict[str, object], rotor=None) -> np.ndarray:
    """Pack validated parameter values (name -> value) into a record.

    ``rotor`` (a :class:`discon_py.aero.performance_table.RotorPerformance`)
    fills the rotor table block; it is required when :func:`needs_rotor_table`."""
    rec = np.zeros(RECORD_SIZE, dtype=np.float64)
    for p in PACKED:
        v = values[p.name]
        k = int(P[p.name])
        if p.kind == "array":
            arr = np.asarray(v, dtype=np.float64)
            rec[k + ARRAY_LENGTH] = arr.size
            rec[array_slots(k, arr.size)] = arr
        elif p.kind == "enum":
            rec[k] = p.choices.index(v)
        elif p.kind == "bool":
            rec[k] = 1.0 if v else 0.0
        else:
            rec[k] = float(v)
    rec[P.rated_generator_speed] = values["rated_rotor_speed"] * values["gearbox_ratio"]
    rec[P.torque_max] = values["torque_max_ratio"] * values["rated_generator_torque"]
    rec[P.rated_mechanical_power] = values["rated_power"] / values["generator_efficiency"]
    rec[P.drivetrain_inertia] = values["rotor_inertia"] + values["generator_inertia"] * values["gearbox_ratio"] ** 2
    floor = values["pitch_floor"]
    rec[P.pitch_floor_value] = values["pitch_min"] if floor is None else floor
    ref = values["torque_reference_speed"]
    rec[P.torque_reference_speed_value] = rec[P.rated_generator_speed] if ref is None else ref
    if rotor is not None:
        _pack_table(rec, rotor)
    elif needs_rotor_table(values):
        raise ValueError("the wind speed estimator reads the rotor table: pass the rotor performance")
    return rec


def _pack_table(rec: np.ndarray, rotor) -> None:
    from ..errors import ParameterError
    pitch, tsr, cp = (np.asarray(a, dtype=np.float64) for a in (rotor.pitch, rotor.tsr, rotor.cp))
    if pitch.size > CP_PITCH_CAPACITY or tsr.size > CP_TSR_CAPACITY:
        raise ParameterError(rotor.source, "turbine.performance_table",
                             f"at most {CP_PITCH_CAPACITY} pitch angles and {CP_TSR_CAPACITY} tip-speed ratios "
                             "(the estimator's table capacity)", f"{pitch.size} x {tsr.size}")
    rec[P.cp_pitch + ARRAY_LENGTH] = pitch.size
    rec[array_slots(P.cp_pitch, pitch.size)] = pitch
    rec[P.cp_tsr + ARRAY_LENGTH] = tsr.size
    rec[array_slots(P.cp_tsr, tsr.size)] = tsr
    rec[P.cp_table:P.cp_table + cp.size] = cp.reshape(-1)


def unpack(rec: np.ndarray) -> dict[str, object]:
    """Inverse of :func:`pack` for the declared (packed) parameters."""
    out: dict[str, object] = {}
    for p in PACKED:
        k = int(P[p.name])
        if p.kind == "array":
            n = int(rec[k + ARRAY_LENGTH])
            out[p.name] = [float(x) for x in rec[array_slots(k, n)]]
        elif p.kind == "enum":
            out[p.name] = p.choices[int(rec[k])]
        elif p.kind == "bool":
            out[p.name] = bool(rec[k] != 0.0)
        elif p.kind == "int":
            out[p.name] = int(rec[k])
        else:
            out[p.name] = float(rec[k])
    return out


def enum_index(name: str, choice: str) -> int:
    """Index of ``choice`` for the enum parameter ``name`` (as the law sees it)."""
    from .declarations import BY_NAME
    return BY_NAME[name].choices.index(choice)
