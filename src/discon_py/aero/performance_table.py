"""Rotor performance surfaces Cp, Ct, Cq(TSR, pitch) and their reader.

The text layout is the one the ROSCO toolbox writes (``Cp_Ct_Cq.*.txt``; see
``src/discon_py/data/README.md``): a pitch vector in degrees, a tip-speed
ratio vector, one wind speed, then the three matrices with one row per TSR
and one column per pitch.  Pitch is converted to radians on reading.
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import MAX_TABLE_BYTES, ParameterError, read_text


@dataclass(frozen=True)
class RotorPerformance:
    """Tabulated rotor coefficients; ``pitch`` in rad, matrices shaped (tsr, pitch)."""

    pitch: np.ndarray
    tsr: np.ndarray
    cp: np.ndarray
    ct: np.ndarray
    cq: np.ndarray
    source: str = "<table>"


_SECTIONS = ("pitch", "tsr", "wind", "cp", "ct", "cq")


def _section_of(comment: str) -> str | None:
    c = comment.lower()
    if "pitch angle vector" in c:
        return "pitch"
    if "tsr vector" in c:
        return "tsr"
    if "wind speed vector" in c:
        return "wind"
    if "power coefficient" in c:
        return "cp"
    if "thrust coefficient" in c:
        return "ct"
    if "torque coefficient" in c:
        return "cq"
    return None


def read_performance_table(path: str | os.PathLike) -> RotorPerformance:
    """Read a ROSCO ``Cp_Ct_Cq`` text file.

    Raises :class:`ParameterError` naming the file and the section (``pitch``,
    ``tsr``, ``cp``...) on any malformed content, and a ParameterError on the
    file (key ``<file>``) if it cannot be read, is not a regular file or holds
    more than :data:`~discon_py.errors.MAX_TABLE_BYTES` bytes.
    """
    path = Path(path)
    source = str(path)
    text = read_text(path, "rotor performance table", limit=MAX_TABLE_BYTES)
    rows: dict[str, list[list[float]]] = {}
    current: str | None = None
    for lineno, line in enumerate(text.splitlines(), 1):
        s = line.strip()
        if not s:
            continue
        if s.startswith("#"):
            sec = _section_of(s)
            if sec is not None:
                if sec in rows:
                    raise ParameterError(source, sec, "one section of each kind", f"a second one at line {lineno}")
                rows[sec] = []
                current = sec
            continue
        if current is None:
            raise ParameterError(source, f"line {lineno}", "a '# ... vector' header before data", s[:40])
        try:
            vals = [float(t) for t in s.split()]
        except ValueError:
            raise ParameterError(source, f"{current} (line {lineno})", "numbers", s[:40]) from None
        if not all(math.isfinite(v) for v in vals):
            raise ParameterError(source, f"{current} (line {lineno})", "finite numbers", s[:40])
        rows[current].append(vals)
    for sec in _SECTIONS:
        if sec not in rows or not rows[sec]:
            raise ParameterError(source, sec, f"a '{sec}' section with data", "none")
    vec = {}
    for sec in ("pitch", "tsr"):
        if len(rows[sec]) != 1:
            raise ParameterError(source, sec, "one line of values", f"{len(rows[sec])} lines")
        v = np.array(rows[sec][0], dtype=float)
        if v.size < 2 or np.any(np.diff(v) <= 0):
            raise ParameterError(source, sec, "at least two strictly increasing values", rows[sec][0][:6])
        vec[sec] = v
    npitch, ntsr = vec["pitch"].size, vec["tsr"].size
    mats = {}
    for sec in ("cp", "ct", "cq"):
        m = rows[sec]
        if len(m) != ntsr or any(len(r) != npitch for r in m):
            shape = f"{len(m)} rows of {sorted({len(r) for r in m})} values"
            raise ParameterError(source, sec, f"{ntsr} rows (TSR) of {npitch} values (pitch)", shape)
        mats[sec] = np.array(m, dtype=float)
    return RotorPerformance(pitch=np.deg2rad(vec["pitch"]), tsr=vec["tsr"], cp=mats["cp"], ct=mats["ct"],
                            cq=mats["cq"], source=source)
