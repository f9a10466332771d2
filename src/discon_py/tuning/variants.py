"""Named controller variants: the paper's controller table as parameter-set transformations.

``resolve(ps, name) -> ParameterSet`` turns a turbine's parameter set into
the parameters of one controller of the study (../shared/reference/study.md,
the paper's Fig. 5):

=================== =============== ===================== =================
name                pitch PI tuning parallel compensation platform actuators
=================== =============== ===================== =================
baseline            baseline        none                  none
detuned             detuned         none                  none
scheduled_detuned   scheduled       none                  none
pitch_comp          baseline        pitch (m_beta)        none
torque_comp         baseline        torque (eq:m_tau)     none
dual_comp           baseline        dual                  none
detune_comp         scheduled       dual                  none
ballast             baseline        none                  ballast
cable               baseline        none                  cable
detune_comp_ptfm    scheduled       dual                  ballast and cable
=================== =============== ===================== =================

The study table lists Ballast and Cable "as combined with" other features;
alone they are combined with the baseline PI and no compensation here (the
paper's Fig. 8 compares them with the Baseline).  ``as-is`` keeps the file's
own gains and features untouched.

Each variant calls :func:`discon_py.tuning.gains.tune_parameters` with
``pi_mode`` and ``compensation`` (which tunes eq:pi_gains, the compensation
gains kc_pitch = m_beta gamma_c,beta and kc_torque = m_tau gamma_c,tau with
eq:m_tau, the cable PID and the ballast integrator from the file's tuning
block) and switches ``ballast_control`` / ``cable_control`` on or off.  The
file's own tuning targets (omega_pi, m_beta, phi_dot_max, cable_bandwidth...)
are used, so a study can change them in the file.

Names are matched case-insensitively, with spaces, ``+`` and ``-`` folded to
``_``, so the paper's labels ("Detune + Comp + Ptfm") work too.
"""
from __future__ import annotations

import re
from dataclasses import dataclass

from .gains import tune_parameters

AS_IS = "as-is"


@dataclass(frozen=True)
class ControllerVariant:
    name: str
    label: str  # the paper's label
    pi_mode: str  # baseline | detuned | scheduled
    compensation: str  # none | pitch | torque | dual
    ballast: bool
    cable: bool
    description: str

    def apply(self, ps):
        """The tuned parameter set of this variant."""

        tuned, _ = tune_parameters(ps, pi_mode=self.pi_mode, compensation=self.compensation)
        return self.switch_features(tuned)

    def switch_features(self, tuned):
        """``tuned`` (a parameter set tuned with this variant's ``pi_mode`` and ``compensation``)
        with the variant's compensation and platform-actuator features switched on or off: variants
        sharing a tuning (Baseline, Ballast and Cable share one) differ only here."""
        return tuned.replace(pitch_compensation=self.compensation in ("pitch", "dual"),
                             torque_compensation=self.compensation in ("torque", "dual"),
                             ballast_control=self.ballast, cable_control=self.cable)


VARIANTS: dict[str, ControllerVariant] = {v.name: v for v in (
    ControllerVariant("baseline", "Baseline", "baseline", "none", False, False,
                      "omega_pi 0.3 rad/s, zeta 0.7 at every operating point"),
    ControllerVariant("detuned", "Detuned", "detuned", "none", False, False, "omega_pi 0.2 rad/s, zeta 1.0"),
    ControllerVariant("scheduled_detuned", "Scheduled detuned", "scheduled", "none", False, False,
                      "(0.2, 1.0) just above rated to (0.5, 0.7) at high wind, linear in wind speed"),
    ControllerVariant("pitch_comp", "Pitch comp", "baseline", "pitch", False, False,
                      "baseline PI + blade pitch compensation, m_beta from the file (paper 0.5)"),
    ControllerVariant("torque_comp", "Torque comp", "baseline", "torque", False, False,
                      "baseline PI + generator torque compensation, m_tau from eq:m_tau"),
    ControllerVariant("dual_comp", "Dual comp", "baseline", "dual", False, False,
                      "baseline PI + torque (eq:m_tau) and pitch (m_beta = 1 - m_tau) compensation"),
    ControllerVariant("detune_comp", "Detune + Comp", "scheduled", "dual", False, False,
                      "scheduled detuning + dual compensation"),
    ControllerVariant("ballast", "Ballast", "baseline", "none", True, False,
                      "baseline PI + slow ballast integrator on the moving-average heel"),
    ControllerVariant("cable", "Cable", "baseline", "none", False, True,
                      "baseline PI + cable PID on platform pitch (about 1 rad/s)"),
    ControllerVariant("detune_comp_ptfm", "Detune + Comp + Ptfm", "scheduled", "dual", True, True,
                      "scheduled detuning + dual compensation + ballast and cable"),
)}


def normalise(name: str) -> str:
    """Lower case, with runs of spaces, '+' and '-' folded to '_'."""
    if name.strip().lower() in (AS_IS, "as_is", "asis"):
        return AS_IS
    return re.sub(r"[\s+\-_]+", "_", name.strip().lower()).strip("_")


def _by_label() -> dict[str, ControllerVariant]:
    return {normalise(v.label): v for v in VARIANTS.values()}


def names() -> tuple[str, ...]:
    """Every name :func:`resolve` accepts."""
    return (AS_IS,) + tuple(VARIANTS)


def lookup(name: str) -> ControllerVariant | None:
    """The variant of a name (None for as-is); raises ValueError naming the known names."""
    key = normalise(name)
    if key == AS_IS:
        return None
    if key in VARIANTS:
        return VARIANTS[key]
    labels = _by_label()
    if key in labels:
        return labels[key]
    raise ValueError(f"unknown controller {name!r}; known: {', '.join(names())}")


def resolve(ps, name: str):
    """The parameter set of controller ``name`` for the turbine of ``ps`` (see the module docstring)."""
    variant = lookup(name)
    if variant is None:
        return ps
    return variant.apply(ps)


def label(name: str) -> str:
    """The paper's label of a controller name ("detune_comp_ptfm" -> "Detune + Comp + Ptfm")."""
    v = VARIANTS.get(name)
    return v.label if v is not None else name
