"""The design variables the optimizer chooses, their bounds and start, and how a point becomes a controller.

Every other design input is derived (:mod:`.rules`) or is the base file's.  A point x (one value per
variable) becomes a parameter set in three steps: the rules' values, then ``discon-py tune``'s model-based
design with the PI targets (omega_pi, zeta_pi), the pitch compensation share m_beta and the peak-shaving
thrust ratio (:func:`discon_py.tuning.gains.tune_parameters`, with its platform_damping rule), then the
per-step settings the tuner does not own: the pitch compensation's wind ramp, TSR tracking's torque PI and
the speed-limited minimum pitch below rated (:func:`.rules.speed_limited_pitch`); and the tuned k_p never
positive (:func:`proportional_gains`).

=============================  ===========  =========  ==========================================================
variable                       bounds       start      meaning
=============================  ===========  =========  ==========================================================
omega_pi                       0.08 - 0.40  0.20       pitch PI closed-loop natural frequency, rad/s
zeta_pi                        0.5 - 1.5    1.0        pitch PI closed-loop damping ratio
m_beta                         -4.0 - 0.0   -2.0       blade pitch compensation share (negative damps the platform)
peak_shaving_thrust_ratio      0.70 - 1.00  0.85       thrust limit as a fraction of the steady curve's peak
ramp_start_ratio               0.70 - 1.10  0.90       pitch compensation ramp start / rated wind speed
ramp_width_ratio               0.02 - 0.40  0.15       ramp width / rated wind speed
omega_vs                       0.05 - 0.40  0.15       TSR tracking torque PI natural frequency, rad/s
zeta_vs                        0.5 - 1.5    1.0        TSR tracking torque PI damping ratio
=============================  ===========  =========  ==========================================================

The starts are mid-range round values, not another controller's tuning; the optimizer moves from there.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..aero.surfaces import RotorSurfaces
from ..tuning.gains import tune_parameters
from . import rules


@dataclass(frozen=True)
class Variable:
    name: str
    lower: float
    upper: float
    start: float
    meaning: str

    def value(self, unit: float) -> float:
        """The variable at ``unit`` in [0, 1] of its bounds."""
        return float(self.lower + (self.upper - self.lower) * min(max(unit, 0.0), 1.0))

    def unit(self, value: float) -> float:
        return float((value - self.lower) / (self.upper - self.lower))


PI_VARIABLES = (
    Variable("omega_pi", 0.08, 0.40, 0.20, "pitch PI closed-loop natural frequency, rad/s"),
    Variable("zeta_pi", 0.5, 1.5, 1.0, "pitch PI closed-loop damping ratio"),
    Variable("m_beta", -4.0, 0.0, -2.0, "blade pitch compensation share (negative damps the platform)"),
    Variable("peak_shaving_thrust_ratio", 0.70, 1.00, 0.85, "thrust limit / the steady curve's peak thrust"),
    Variable("ramp_start_ratio", 0.70, 1.10, 0.90, "pitch compensation ramp start / rated wind speed"),
    Variable("ramp_width_ratio", 0.02, 0.40, 0.15, "pitch compensation ramp width / rated wind speed"),
)
TORQUE_VARIABLES = (
    Variable("omega_vs", 0.05, 0.40, 0.15, "TSR tracking torque PI natural frequency, rad/s"),
    Variable("zeta_vs", 0.5, 1.5, 1.0, "TSR tracking torque PI damping ratio"),
)


#: the compensation modes init flies at the best point (discrete, after the search: :mod:`.optimizer`)
COMPENSATION_ALTERNATIVES = ("pitch", "torque", "dual")


def variables(base) -> tuple[Variable, ...]:
    """The variables for a base parameter set (the torque PI's only with TSR tracking)."""
    tsr = base.values["torque_law"] == "tsr_tracking"
    return PI_VARIABLES + (TORQUE_VARIABLES if tsr else ())


def with_rules(base):
    """The base parameter set with every :mod:`.rules` value applied (returns it and the values)."""
    surfaces = RotorSurfaces(base.rotor_performance())
    derived: dict[str, Any] = {}
    derived.update(rules.region2_torque(base.values, surfaces))
    derived.update(rules.filters(base.values))
    derived.update(pi_mode="baseline", compensation="pitch", m_beta_min=-4.0, peak_shaving=True)
    return base.replace(**derived), derived


def controller(ruled, point: dict[str, float]):
    """The controller at ``point`` (variable name -> value) on the ruled base (module docstring)."""
    v = ruled.values
    tuned, _ = tune_parameters(ruled, omega_pi=point["omega_pi"], zeta_pi=point["zeta_pi"],
                               m_beta=point["m_beta"], peak_shaving_thrust_ratio=point["peak_shaving_thrust_ratio"])
    rated = float(v["rated_wind_speed"])
    start = point["ramp_start_ratio"] * rated
    changes: dict[str, Any] = {"compensation_ramp_start": start,
                               "compensation_ramp_end": start + point["ramp_width_ratio"] * rated,
                               "kp": proportional_gains(tuned.values["kp"])}
    surfaces = RotorSurfaces(ruled.rotor_performance())
    floor = rules.speed_limited_pitch(v, surfaces, tuned.values["peak_shaving_wind_speeds"])
    changes["peak_shaving_pitch_min"] = np.maximum(np.asarray(tuned.values["peak_shaving_pitch_min"]), floor).tolist()
    if v["torque_law"] == "tsr_tracking":
        changes.update(rules.torque_pi(v, surfaces, point["omega_vs"], point["zeta_vs"]))
    return tuned.replace(**changes)


def proportional_gains(kp) -> list[float]:
    """The tuned k_p with every positive value set to 0.

    Where the rotor's own damping exceeds what eq:pi_gains asks for (a detuned omega_pi near rated), the
    pole placement gives k_p > 0: a PI that removes damping.  Below rated the speed error stays positive
    and the integral sits on the pitch floor, so such a k_p lifts the pitch off it all through region 2
    and costs energy; at 0 the loop keeps the rotor's own, larger, damping."""
    return [min(float(k), 0.0) for k in kp]


def point_of(names: tuple[Variable, ...], units: np.ndarray) -> dict[str, float]:
    return {var.name: var.value(u) for var, u in zip(names, units)}
