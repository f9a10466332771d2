"""Where a parameter file's numbers came from: its ``provenance`` section.

The section is metadata, not parameters: nothing in it reaches the packed record or the law.  It
records what was used to make the file, so that later judgements of the file can stay honest:

* ``training_cases``: every wind case (speed and seed of a turbulent field, or a steady wind) that a
  fit, an identification run or a design choice behind the file used.  ``discon-py validate`` marks a
  case of its grid ``training`` when it is listed here and ``held-out`` otherwise, and its targets count
  the held-out cases only;
* ``values``: for an identified or designed key (``platform.pitch_stiffness``), a mapping saying how it
  was obtained (``source``: the deck file and key, or the identification run, the fit and its residual);
* anything else a writer wants to keep (``generated_by``, ``model``, ``openfast``...): free mappings and
  scalars.

    provenance:
      generated_by: discon-py identify
      training_cases:
        - {wind_speed: 14.0, seed: 1001}
        - {wind_speed: 16.0, wind: steady}
      values:
        platform.pitch_damping: {run: decay_pitch, fit: logarithmic decrement, residual: 0.012}
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from ..errors import ParameterError

#: the top-level key of the section
SECTION = "provenance"


@dataclass(frozen=True)
class TrainingCase:
    """A wind case some fit or choice used: a turbulent field (speed, seed) or a steady wind (seed None)."""

    wind_speed: float
    seed: int | None = None

    def matches(self, wind_speed: float, seed: int | None) -> bool:
        return math.isclose(self.wind_speed, float(wind_speed), abs_tol=1e-9) and self.seed == seed

    def to_dict(self) -> dict[str, Any]:
        return {"wind_speed": self.wind_speed, "seed": self.seed} if self.seed is not None else \
            {"wind_speed": self.wind_speed, "wind": "steady"}


@dataclass(frozen=True)
class Provenance:
    """The parsed ``provenance`` section (empty when a file has none)."""

    training_cases: tuple[TrainingCase, ...] = ()
    values: dict[str, dict[str, Any]] = field(default_factory=dict)
    raw: dict[str, Any] = field(default_factory=dict)

    def is_training(self, wind_speed: float, seed: int | None) -> bool:
        """Whether the turbulent case (``wind_speed``, ``seed``) was used by a fit or a choice."""
        return any(c.matches(wind_speed, seed) for c in self.training_cases)


def _number(x: Any) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(float(x))


def parse(raw: Any, source: str) -> Provenance:
    """Validate the raw ``provenance`` mapping of the file ``source``."""
    if raw is None:
        return Provenance()
    if not isinstance(raw, dict):
        raise ParameterError(source, SECTION, "a mapping (section)", raw)
    cases = raw.get("training_cases", []) or []
    if not isinstance(cases, list):
        raise ParameterError(source, f"{SECTION}.training_cases", "a list of {wind_speed, seed} mappings", cases)
    parsed = []
    for i, c in enumerate(cases):
        key = f"{SECTION}.training_cases[{i}]"
        if not isinstance(c, dict):
            raise ParameterError(source, key, "a mapping {wind_speed: m/s, seed: integer} or {wind_speed, wind: "
                                 "steady}", c)
        unknown = set(c) - {"wind_speed", "seed", "wind", "use"}
        if unknown:
            raise ParameterError(source, f"{key}.{sorted(unknown)[0]}", "one of wind_speed, seed, wind, use",
                                 "unknown key")
        if not (_number(c.get("wind_speed")) and float(c["wind_speed"]) > 0.0):
            raise ParameterError(source, f"{key}.wind_speed", "a finite number > 0 (m/s)",
                                 c.get("wind_speed", "missing key"))
        steady = c.get("wind") == "steady"
        if "wind" in c and not steady:
            raise ParameterError(source, f"{key}.wind", "'steady' (or no key: a turbulent seed)", c["wind"])
        seed = c.get("seed")
        if steady:
            if seed is not None:
                raise ParameterError(source, f"{key}.seed", "no seed for a steady wind", seed)
        elif not (isinstance(seed, int) and not isinstance(seed, bool)):
            raise ParameterError(source, f"{key}.seed", "an integer TurbSim seed", seed if "seed" in c else
                                 "missing key")
        parsed.append(TrainingCase(float(c["wind_speed"]), None if steady else int(seed)))
    values = raw.get("values", {}) or {}
    if not isinstance(values, dict) or not all(isinstance(k, str) and isinstance(v, dict) for k, v in values.items()):
        raise ParameterError(source, f"{SECTION}.values", "a mapping of parameter keys to mappings", values)
    return Provenance(tuple(parsed), dict(values), dict(raw))
