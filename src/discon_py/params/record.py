"""The packed parameter record read by the per-step law.

Every parameter declared with ``packed=True`` in :mod:`discon_py.params.declarations`
gets a slot range in one contiguous float64 vector, in declaration order:

* float / int / bool: one slot (bools as 0.0 / 1.0);
* enum: one slot holding the index of the choice in ``choices``;
* array: ``1 + capacity`` slots: the count, then the values (unused slots 0).

``P.<name>`` is the offset of a parameter.  A few derived quantities the law
needs every step (rated generator speed, torque limits) are appended after
the declared parameters and named in ``P`` as well, so the law never
recomputes them.
"""
from __future__ import annotations

import hashlib
from enum import IntEnum

import numpy as np

from .declarations import PARAMETERS, Parameter

PACKED: tuple[Parameter, ...] = tuple(p for p in PARAMETERS if p.packed)

#: derived slots appended after the declared ones: name -> description
DERIVED = {
    "rated_generator_speed": "rated_rotor_speed * gearbox_ratio (rad/s)",
    "torque_max": "torque_max_ratio * rated_generator_torque (N m)",
    "rated_mechanical_power": "rated_power / generator_efficiency (W)",
}


def _layout() -> dict[str, int]:
    offsets: dict[str, int] = {}
    k = 0
    for p in PACKED:
        offsets[p.name] = k
        k += p.size
    for name in DERIVED:
        offsets[name] = k
        k += 1
    offsets["_size"] = k
    return offsets


_OFFSETS = _layout()
RECORD_SIZE: int = _OFFSETS.pop("_size")
P = IntEnum("P", _OFFSETS)

#: version of the layout; stored in checkpoints so a checkpoint cannot be
#: restored into an incompatible build
LAYOUT_HASH = hashlib.sha1(
    ";".join(f"{p.name}:{p.kind}:{p.size}" for p in PACKED).encode() + b"|" + ",".join(DERIVED).encode()
).hexdigest()[:16]


def pack(values: dict[str, object]) -> np.ndarray:
    """Pack validated parameter values (name -> value) into a record."""
    rec = np.zeros(RECORD_SIZE, dtype=np.float64)
    for p in PACKED:
        v = values[p.name]
        k = int(P[p.name])
        if p.kind == "array":
            arr = np.asarray(v, dtype=np.float64)
            rec[k] = arr.size
            rec[k + 1:k + 1 + arr.size] = arr
        elif p.kind == "enum":
            rec[k] = p.choices.index(v)
        elif p.kind == "bool":
            rec[k] = 1.0 if v else 0.0
        else:
            rec[k] = float(v)
    rec[P.rated_generator_speed] = values["rated_rotor_speed"] * values["gearbox_ratio"]
    rec[P.torque_max] = values["torque_max_ratio"] * values["rated_generator_torque"]
    rec[P.rated_mechanical_power] = values["rated_power"] / values["generator_efficiency"]
    return rec


def unpack(rec: np.ndarray) -> dict[str, object]:
    """Inverse of :func:`pack` for the declared (packed) parameters."""
    out: dict[str, object] = {}
    for p in PACKED:
        k = int(P[p.name])
        if p.kind == "array":
            n = int(rec[k])
            out[p.name] = [float(x) for x in rec[k + 1:k + 1 + n]]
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
