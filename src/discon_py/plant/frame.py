"""The plant's frame: axes, the platform's pitch centre and gravity.

x downwind, y to port (azimuth a counter-clockwise seen from above, a = 0 downwind), z up;
heights are measured from the platform's pitch centre ``z_rc = hub_height - thrust_lever``
(above still water).  Platform pitch phi is the rotation about +y (phi > 0 tilts the tower
downwind, as eq:ptfm); surge s is a rigid translation along x.

Sign convention: phi > 0 tilts downwind; a platform moment tau_p > 0 tilts downwind (the law's
ballast and cable moments are restoring, i.e. negative for a downwind heel).
"""
from __future__ import annotations

from typing import Any, Mapping

import numpy as np

#: standard gravity [m/s^2]
GRAVITY = 9.80665


def pitch_centre_height(values: Mapping[str, Any]) -> float:
    """z_rc = hub_height - thrust_lever [m above still water]."""
    return float(values["hub_height"]) - float(values["thrust_lever"])


def reference_point_surge(surge, pitch, z_rc: float):
    """The surge of the still-water reference point (OpenFAST's PtfmSurge) from the plant's pitch-centre
    surge at platform pitch ``pitch``: x_ref = x_rc - z_rc sin(phi) (rigid platform)."""
    return surge - z_rc * np.sin(pitch)


def pitch_centre_surge(surge, pitch, z_rc: float):
    """The plant's pitch-centre surge from the reference point's: x_rc = x_ref + z_rc sin(phi)."""
    return surge + z_rc * np.sin(pitch)
