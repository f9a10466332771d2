"""Which of the study's controllers a turbine's parameter file can support, and why not.

A controller that a file cannot support is *skipped* with a reason that names
the file and the key, never silently dropped; the report lists it and every
finding that needed it says so.  Two kinds of reasons:

* the platform actuator the variant switches on is not there
  (:func:`actuator_gaps`): a ballast needs a restoring moment and a moment
  rate, ``actuators.ballast_moment_max`` > 0 N m and
  ``actuators.ballast_moment_rate_max`` > 0 N m/s; cables need a pitch moment
  per metre of length change ``actuators.cable_moment_per_length`` != 0 N m/m,
  a length range ``actuators.cable_length_max`` > ``actuators.cable_length_min``
  [m], a length rate ``actuators.cable_length_rate_max`` > 0 m/s and an
  authority ``controller.cable.moment_max`` > 0 N m (a file declares "no such
  actuator" by a zero authority: the declarations require at least one column
  and one cable);
* the tuning refuses the variant (a :class:`~discon_py.errors.TuningError` or
  :class:`~discon_py.errors.ParameterError` from
  :func:`discon_py.tuning.gains.tune_parameters`): its message is the reason.
"""
from __future__ import annotations

from ..params.declarations import BY_NAME
from ..tuning import variants


def _key(name: str) -> str:
    return BY_NAME[name].key


def actuator_gaps(ps) -> dict[str, str]:
    """{"ballast" | "cable": why the file has no usable such actuator} (empty: both usable)."""
    v = ps.values
    gaps = {}
    why = [f"{_key(n)} = {v[n]:g}" for n in ("ballast_moment_max", "ballast_moment_rate_max") if not v[n] > 0.0]
    if why:
        gaps["ballast"] = f"{ps.source}: no ballast actuator ({', '.join(why)}; > 0 needed)"
    why = []
    if v["cable_moment_per_length"] == 0.0:
        why.append(f"{_key('cable_moment_per_length')} = 0 (!= 0 needed)")
    if not v["cable_length_max"] > v["cable_length_min"]:
        why.append(f"{_key('cable_length_max')} = {v['cable_length_max']:g} not above "
                   f"{_key('cable_length_min')} = {v['cable_length_min']:g}")
    for n in ("cable_length_rate_max", "cable_moment_max"):
        if not v[n] > 0.0:
            why.append(f"{_key(n)} = {v[n]:g} (> 0 needed)")
    if why:
        gaps["cable"] = f"{ps.source}: no cable actuator ({'; '.join(why)})"
    return gaps


def unsupported(ps, name: str, gaps: dict[str, str] | None = None) -> str | None:
    """Why the file of ``ps`` cannot support controller ``name`` for want of an actuator, or None."""
    variant = variants.VARIANTS[name]
    gaps = actuator_gaps(ps) if gaps is None else gaps
    needed = [g for g, on in (("ballast", variant.ballast), ("cable", variant.cable)) if on and g in gaps]
    return "; ".join(gaps[g] for g in needed) or None
