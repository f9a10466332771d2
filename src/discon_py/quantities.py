"""A named physical quantity: the shape shared by the law's signals, the
simulator's time-series columns and the study's metrics."""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Quantity:
    name: str
    unit: str  # SI, angles in radians ("-" for dimensionless)
    description: str
