"""Automated tuning from the paper's low-order linear model (eq:ss_model).

``tune_parameters(ps, **overrides) -> (tuned ParameterSet, TuningResult)``
builds the operating points (:mod:`discon_py.tuning.operating_points`) and the
linear model (:mod:`discon_py.tuning.linear_model`) of a parameter set and produces:

* the pitch PI gain schedule (eq:pi_gains) on GENERATOR speed, in one of three
  modes: ``baseline`` (omega_pi, zeta_pi), ``detuned`` (omega_pi_detuned,
  zeta_pi_detuned) or ``scheduled`` (linear in wind speed from
  (omega_pi_low, zeta_pi_low) at the first operating point to
  (omega_pi_high, zeta_pi_high) at the last).  The law computes
  ``pitch = k_p e + integral(k_i e)`` with ``e = omega_ref - omega_g`` (ROSCO's
  sign convention), so with ``b = (N_g/J_r) dtau_a/dbeta < 0`` the gains are
  negative;
* parallel compensation gains per operating point: full compensation
  ``gamma_c,beta = -h_t (dtau_a/dv) / (dtau_a/dbeta)`` and
  ``gamma_c,tau = (h_t / N_g) dtau_a/dv`` (the equations after eq:beta_c), the
  saturation share ``m_tau`` (eq:m_tau) and, per ``compensation`` mode,
  ``kc_pitch = m_beta gamma_c,beta`` and ``kc_torque = m_tau gamma_c,tau``:
  ``none``; ``pitch`` (m_beta = tuning.m_beta); ``torque`` (m_tau from the
  rule); ``dual`` (m_tau from the rule, m_beta = 1 - m_tau);
* the non-minimum-phase test eq:nmpz and its compensated form eq:nmpz_comp;
* the cable PID for a requested closed-loop bandwidth on eq:ptfm
  (:func:`tune_cable_pid`), with the law's moment limit
  ``controller.cable.moment_max`` held to what the cable lines can deliver
  (:meth:`discon_py.plant.mooring.CableLines.moment_authority`:
  the length limits and the tension range [0, T_max] at rest; the file's
  value if smaller), and the ballast integrator for a requested settling
  time (:func:`tune_ballast`);
* optionally the generator speed low-pass corner.

The tuned parameter set is complete: the schedule arrays share the pitch
breakpoints, and the features ``pitch_compensation`` / ``torque_compensation``
follow the compensation mode.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Mapping

import numpy as np

from ..aero.surfaces import RotorSurfaces
from ..errors import ParameterError, TuningError
from ..params.declarations import BY_NAME
from ..plant.mooring import CableLines
from .actuator_gains import (
    CABLE_MIN_DAMPING,
    BallastTuning,
    CablePID,
    cable_poles_with_actuator_lag,
    tune_ballast,
    tune_cable_pid,
)
from .linear_model import (
    LinearModel,
    PlatformModel,
    build_linear_model,
    closed_loop_matrix,
    is_non_minimum_phase,
    nmpz_margin,
    smallest_damping,
)
from .operating_points import DERIVATIVE_METHODS, OperatingPoints, find_operating_points
from .peak_shaving import estimator_poles, peak_shaving_table, peak_shaving_wind_speeds

PI_MODES = ("baseline", "detuned", "scheduled")
COMPENSATION_MODES = ("none", "pitch", "torque", "dual")


# --------------------------------------------------------------------------- PI gains
def pi_targets(mode: str, wind_speed: np.ndarray, values: Mapping[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    """Desired closed-loop (omega_pi, zeta_pi) at each operating point for a PI mode."""
    v = np.asarray(wind_speed, dtype=float)
    ones = np.ones_like(v)
    if mode == "baseline":
        omega, zeta = values["omega_pi"] * ones, values["zeta_pi"] * ones
    elif mode == "detuned":
        omega, zeta = values["omega_pi_detuned"] * ones, values["zeta_pi_detuned"] * ones
    elif mode == "scheduled":
        s = (v - v[0]) / (v[-1] - v[0]) if v.size > 1 else np.zeros_like(v)
        omega = values["omega_pi_low"] + s * (values["omega_pi_high"] - values["omega_pi_low"])
        zeta = values["zeta_pi_low"] + s * (values["zeta_pi_high"] - values["zeta_pi_low"])
    else:
        raise TuningError(f"pi_mode must be one of {PI_MODES}, found {mode!r}")
    for name, x in (("omega_pi", omega), ("zeta_pi", zeta)):
        if not np.all(np.isfinite(x)) or np.any(x <= 0.0):
            raise TuningError(f"{name} must be > 0 at every operating point ({mode} mode), found {x.min()!r}")
    return omega, zeta


def pi_gains(rotor_a, rotor_b_pitch, omega_pi, zeta_pi) -> tuple[np.ndarray, np.ndarray]:
    """eq:pi_gains: ``k_p = (a + 2 zeta omega) / b``, ``k_i = omega^2 / b``.

    ``a = A[1,1]`` and ``b = B[1,1]`` of eq:ss_model (per unit generator
    speed).  With ``e = omega_ref - omega_g`` and ``beta = k_p e + k_i integral(e)``
    the closed loop ``s^2 + (b k_p - a) s + b k_i`` then has natural frequency
    omega_pi and damping zeta_pi.
    """
    a = np.asarray(rotor_a, dtype=float)
    b = np.asarray(rotor_b_pitch, dtype=float)
    omega = np.asarray(omega_pi, dtype=float)
    zeta = np.asarray(zeta_pi, dtype=float)
    if np.any(~np.isfinite(omega)) or np.any(omega <= 0.0):
        raise TuningError(f"omega_pi must be finite and > 0, found {np.atleast_1d(omega).min()!r}")
    if np.any(~np.isfinite(zeta)) or np.any(zeta <= 0.0):
        raise TuningError(f"zeta_pi must be finite and > 0, found {np.atleast_1d(zeta).min()!r}")
    if np.any(~(b < 0.0)):
        raise TuningError("dtau_a/dbeta must be < 0 at every operating point (pitching to feather must lower "
                          f"the aerodynamic torque), found {np.atleast_1d(b).max()!r}")
    return (a + 2.0 * zeta * omega) / b, omega * omega / b


# --------------------------------------------------------------- parallel compensation
def full_compensation_gains(points: OperatingPoints, platform: PlatformModel) -> tuple[np.ndarray, np.ndarray]:
    """(gamma_c,beta, gamma_c,tau): the gains that zero A(2,4) of eq:ss_model alone.

    gamma_c,beta = -h_t (dtau_a/dv) / (dtau_a/dbeta)   [rad per rad/s]  (after eq:beta_c)
    gamma_c,tau  = (h_t / N_g) dtau_a/dv              [N m s/rad]
    """
    h = platform.thrust_lever
    return (-h * points.dtorque_dv / points.dtorque_dbeta,
            h / points.gearbox_ratio * points.dtorque_dv)


def torque_share(gamma_c_torque, torque_rated: float, torque_max: float, phi_dot_max: float) -> np.ndarray:
    """eq:m_tau, clamped to [0, 1]: the largest torque-compensation share that keeps
    ``tau_g,rated + m_tau gamma_c,tau phi_dot_max <= tau_g,max``.

    The paper writes the denominator as ``-gamma_c,tau phi_dot_max``: the
    compensation ``tau_g,c = -k_c,tau phi_dot`` raises the torque when the rotor
    swings upwind (``phi_dot = -phi_dot_max < 0``), so with the magnitude
    ``phi_dot_max > 0`` used here the rule reads
    ``m_tau = (tau_g,max - tau_g,rated) / (gamma_c,tau phi_dot_max) >= 0``.
    The torque command at that pitch rate is then exactly tau_g,max wherever the
    clamp is not active.
    """
    g = np.asarray(gamma_c_torque, dtype=float)
    if not (math.isfinite(phi_dot_max) and phi_dot_max > 0.0):
        raise TuningError(f"tuning.phi_dot_max must be > 0, found {phi_dot_max!r}")
    if not torque_max >= torque_rated:
        raise TuningError(f"tau_g,max ({torque_max}) must not be below tau_g,rated ({torque_rated})")
    if np.any(~(g > 0.0)):
        raise TuningError("gamma_c,tau must be > 0 (dtau_a/dv > 0) at every operating point, "
                          f"found {np.atleast_1d(g).min()!r}")
    return np.clip((torque_max - torque_rated) / (g * phi_dot_max), 0.0, 1.0)


def compensation_shares(mode: str, m_beta: float, m_tau_rule: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(m_beta, m_tau) per operating point for a compensation mode."""
    z = np.zeros_like(m_tau_rule)
    if mode == "none":
        return z, z.copy()
    if mode == "pitch":
        return np.full_like(m_tau_rule, float(m_beta)), z
    if mode == "torque":
        return z, m_tau_rule.copy()
    if mode == "dual":
        return 1.0 - m_tau_rule, m_tau_rule.copy()
    raise TuningError(f"compensation must be one of {COMPENSATION_MODES}, found {mode!r}")


# ------------------------------------------------- the platform-damping rule (issue 14)
@dataclass
class DampingRule:
    """What :func:`platform_damping_rule` did (``applied`` False: the paper's gains kept)."""

    applied: bool
    damping_before: np.ndarray  # smallest closed-loop damping ratio per operating point, paper's gains
    damping: np.ndarray  # the same with the rule's gains
    m_beta_changed: np.ndarray  # bool per operating point
    omega_changed: np.ndarray  # bool per operating point
    rate_lowpass: tuple  # (frequency, damping) of the rate low-pass the gains were designed with


def _law_filters(values: Mapping[str, Any]) -> dict:
    return dict(speed_filter=(int(values["speed_filter_order"]), float(values["speed_filter_frequency"]),
                              float(values["speed_filter_damping"])),
                rate_highpass=float(values["platform_rate_hpf_frequency"]),
                rate_lowpass=(float(values["platform_rate_lpf_frequency"]), float(values["platform_rate_lpf_damping"])))


def closed_loop_damping(model: LinearModel, kp, ki, kc_pitch, kc_torque, filters: Mapping[str, Any]) -> np.ndarray:
    """Smallest damping ratio of the closed loop (:func:`discon_py.linear_model.closed_loop_matrix`) per point."""
    n = len(model)
    kc_pitch = np.broadcast_to(np.asarray(kc_pitch, dtype=float), (n,))
    kc_torque = np.broadcast_to(np.asarray(kc_torque, dtype=float), (n,))
    return np.array([smallest_damping(closed_loop_matrix(model, i, kp[i], ki[i], kc_pitch[i], kc_torque[i], **filters))
                     for i in range(n)])


def platform_damping_rule(model: LinearModel, values: Mapping[str, Any], omega, zeta, m_beta, m_tau,
                          gamma_pitch, gamma_torque, pitch_comp: bool):
    """The ``platform_damping`` stability rule (see the declaration of ``tuning.stability_rule``).

    The paper tunes the PI on the rotor alone and the compensation to zero
    A(2,4); on a platform whose pitch damping is mostly aerodynamic (VolturnUS-S,
    OC3) both take that damping away: a PI near the platform frequency pitches
    to feather as the rotor swings upwind (negative damping), and
    ``m_beta > 0`` does the same on purpose.  The rule closes all loops on
    eq:ss_model and, where the platform mode's damping ratio is below
    ``platform_damping_min`` anywhere: (1) with pitch compensation it picks
    ``m_beta`` in ``[m_beta_min, m_beta]`` maximising the damping at every point
    (only where the target is missed when the file's ``m_beta`` is already negative) (negative:
    ROSCO's Fl_Kp sign), with the rate low-pass at the platform natural
    frequency and damping 1 (where the filter's 90 deg lag turns the rate
    feedback into one that adds damping together with the PI); (2) it lowers
    omega_pi (x 0.95 steps, zeta kept) until the damping is reached or
    ``omega_pi_floor``.  Returns ``(omega, m_beta, rate_lowpass, DampingRule)``.
    """
    target = float(values["platform_damping_min"])
    filters = _law_filters(values)
    omega = np.array(omega, dtype=float)
    zeta = np.asarray(zeta, dtype=float)
    m_beta = np.array(m_beta, dtype=float)
    m_tau = np.asarray(m_tau, dtype=float)
    a, b = model.rotor_a, model.rotor_b_pitch

    def damping_at(i, om, mb, flt):
        kp, ki = pi_gains(a[i:i + 1], b[i:i + 1], om, zeta[i])
        M = closed_loop_matrix(model, i, float(kp[0]), float(ki[0]), mb * gamma_pitch[i], m_tau[i] * gamma_torque[i],
                               **flt)
        return smallest_damping(M)

    n = len(model)
    before = np.array([damping_at(i, omega[i], m_beta[i], filters) for i in range(n)])
    m_changed = np.zeros(n, dtype=bool)
    w_changed = np.zeros(n, dtype=bool)
    if np.all(before >= target):
        return omega, m_beta, filters["rate_lowpass"], DampingRule(False, before, before, m_changed, w_changed,
                                                                    filters["rate_lowpass"])
    if pitch_comp:
        lp = values.get("rate_lowpass_frequency")
        filters = dict(filters, rate_lowpass=(float(lp) if lp is not None else model.platform.natural_frequency, 1.0))
        m_lo = float(values["m_beta_min"])
        for i in range(n):
            # a designer's m_beta < 0 (platform damping already) is kept where it meets the target; the
            # paper's m_beta >= 0 is re-chosen at every point, so the schedule keeps one sign
            if m_beta[i] < 0.0 and damping_at(i, omega[i], m_beta[i], filters) >= target:
                continue
            grid = np.linspace(m_lo, m_beta[i], max(2, int(round((m_beta[i] - m_lo) / 0.05)) + 1))
            d = [damping_at(i, omega[i], m, filters) for m in grid]
            k = int(np.argmax(d))
            if d[k] > damping_at(i, omega[i], m_beta[i], filters):
                m_beta[i] = grid[k]
                m_changed[i] = True
    floor = float(values["omega_pi_floor"])
    after = np.empty(n)
    for i in range(n):
        d = damping_at(i, omega[i], m_beta[i], filters)
        while d < target and omega[i] * 0.95 >= floor:
            omega[i] *= 0.95
            w_changed[i] = True
            d = damping_at(i, omega[i], m_beta[i], filters)
        after[i] = d
    return omega, m_beta, filters["rate_lowpass"], DampingRule(True, before, after, m_changed, w_changed,
                                                              filters["rate_lowpass"])


# ------------------------------------------------------------------------- the tuner
@dataclass
class TuningResult:
    """Everything tuning computed, per operating point where it applies."""

    source: str
    pi_mode: str
    compensation: str
    points: OperatingPoints
    model: LinearModel
    omega_pi: np.ndarray
    zeta_pi: np.ndarray
    kp: np.ndarray
    ki: np.ndarray
    gamma_c_pitch: np.ndarray
    gamma_c_torque: np.ndarray
    m_tau_rule: np.ndarray  # eq:m_tau clamped to [0, 1]
    m_beta: np.ndarray
    m_tau: np.ndarray
    kc_pitch: np.ndarray
    kc_torque: np.ndarray
    nmpz: np.ndarray  # eq:nmpz: True where NMPZs are present
    nmpz_compensated: np.ndarray  # eq:nmpz_comp with the mode's m_tau
    nmpz_margin: np.ndarray  # N m s/rad, negative where NMPZs are present
    torque_rated: float
    torque_max: float
    phi_dot_max: float
    cable: CablePID
    ballast: BallastTuning
    speed_filter_frequency: float  # in the tuned file
    speed_filter_recommended: float  # ratio x fastest omega_pi
    cable_lag_poles: np.ndarray  # diagnostic, with the simulator's cable lag
    values: dict = field(default_factory=dict)  # the tuned parameter values
    cable_authority: float = float("nan")  # N m: the largest moment the cable lines deliver (CableLines)
    cable_moment_max_requested: float = float("nan")  # N m: the file's controller.cable.moment_max
    damping_rule: Any = None  # DampingRule when tuning.stability_rule = platform_damping
    warnings: list = field(default_factory=list)  # findings worth a user's attention
    peak_shaving_thrust_limit: float | None = None  # N, when peak shaving is tuned

    def __len__(self) -> int:
        return len(self.points)

    @property
    def wind_speed(self) -> np.ndarray:
        return self.points.wind_speed

    @property
    def pitch(self) -> np.ndarray:
        return self.points.pitch

    def pi_schedule(self, mode: str) -> tuple[np.ndarray, np.ndarray]:
        """(kp, ki) this model gives in another PI mode (used by the report's figures)."""
        omega, zeta = pi_targets(mode, self.wind_speed, self.values)
        return pi_gains(self.model.rotor_a, self.model.rotor_b_pitch, omega, zeta)


_EXTRA_OPTIONS = ("derivative_method", "speed_filter")


def tune_parameters(ps, **overrides):
    """Tune a parameter set; returns ``(tuned ParameterSet, TuningResult)``.

    ``overrides`` are parameter names (for example ``pi_mode="scheduled"``,
    ``compensation="dual"``, ``omega_pi=0.25``, ``operating_points=80``),
    applied and validated before tuning and kept in the tuned file's tuning
    block, plus two options: ``derivative_method`` ("analytic", the default,
    or "finite_difference") and ``speed_filter`` (True: set the generator speed
    low-pass corner to ``tuning.speed_filter_frequency_ratio`` x the fastest
    omega_pi; default False keeps the file's corner and only reports the
    recommendation).
    """
    from ..params.parameter_file import ParameterSet

    if not isinstance(ps, ParameterSet):
        raise TypeError("tune_parameters expects a ParameterSet (parameter_file.load)")
    options = {k: overrides.pop(k) for k in _EXTRA_OPTIONS if k in overrides}
    unknown = [k for k in overrides if k not in BY_NAME]
    if unknown:
        raise TuningError(f"unknown tuning override(s) {', '.join(map(repr, unknown))}: pass parameter names "
                          f"(e.g. pi_mode, compensation, omega_pi) or one of {', '.join(_EXTRA_OPTIONS)}")
    derivative_method = options.get("derivative_method", "analytic")
    if derivative_method not in DERIVATIVE_METHODS:
        raise TuningError(f"derivative_method must be one of {DERIVATIVE_METHODS}, found {derivative_method!r}")
    if overrides:
        try:
            ps = ps.replace(**overrides)
        except ParameterError as e:
            raise TuningError(f"bad tuning override: {e}") from None
    v = ps.values
    surfaces = RotorSurfaces(ps.rotor_performance())
    points = find_operating_points(v, surfaces, derivative_method=derivative_method)
    if len(points) > BY_NAME["schedule_pitch"].capacity:
        raise TuningError(f"{len(points)} operating points exceed the schedule capacity "
                          f"{BY_NAME['schedule_pitch'].capacity}")
    model = build_linear_model(points, v)
    platform = model.platform
    mode, comp = v["pi_mode"], v["compensation"]
    omega_pi, zeta_pi = pi_targets(mode, points.wind_speed, v)
    gamma_pitch, gamma_torque = full_compensation_gains(points, platform)
    torque_rated = float(v["rated_generator_torque"])
    torque_max = torque_rated * float(v["torque_max_ratio"])
    m_rule = torque_share(gamma_torque, torque_rated, torque_max, float(v["phi_dot_max"]))
    m_beta, m_tau = compensation_shares(comp, v["m_beta"], m_rule)
    rule = None
    rate_lowpass = None
    if v["stability_rule"] == "platform_damping":
        omega_pi, m_beta, rate_lowpass, rule = platform_damping_rule(
            model, v, omega_pi, zeta_pi, m_beta, m_tau, gamma_pitch, gamma_torque, comp in ("pitch", "dual"))
    kp, ki = pi_gains(model.rotor_a, model.rotor_b_pitch, omega_pi, zeta_pi)
    kc_pitch = m_beta * gamma_pitch
    kc_torque = m_tau * gamma_torque
    cable = tune_cable_pid(platform, float(v["cable_bandwidth"]), float(v["cable_damping"]),
                           actuator_time_constant=float(v["cable_time_constant"]), lower_bandwidth=True)
    lines = CableLines.from_values(v, ps.source)
    authority = lines.moment_authority()
    ballast = tune_ballast(platform.pitch_stiffness, float(v["ballast_average_time_constant"]),
                           float(v["ballast_settling_time"]))
    recommended = float(v["speed_filter_frequency_ratio"]) * float(np.max(omega_pi))
    changes: dict[str, Any] = dict(
        schedule_pitch=points.pitch.tolist(), kp=kp.tolist(), ki=ki.tolist(),
        kc_pitch=kc_pitch.tolist(), kc_torque=kc_torque.tolist(),
        pitch_compensation=comp in ("pitch", "dual"), torque_compensation=comp in ("torque", "dual"),
        cable_kp=cable.kp, cable_ki=cable.ki, cable_kd=cable.kd,
        cable_derivative_time_constant=cable.derivative_time_constant,
        cable_moment_max=min(float(v["cable_moment_max"]), authority),
        ballast_integral_gain=ballast.integral_gain)
    if options.get("speed_filter", False):
        changes["speed_filter_frequency"] = recommended
    grid = peak_shaving_wind_speeds(v, v["peak_shaving_points"])
    thrust_limit = None
    if v["peak_shaving"]:
        speeds, pitch_min, thrust_limit = peak_shaving_table(v, surfaces, float(v["peak_shaving_thrust_ratio"]), grid)
        changes["peak_shaving_wind_speeds"] = speeds.tolist()
        changes["peak_shaving_pitch_min"] = pitch_min.tolist()
    if v["wind_estimator"] == "extended_kalman":
        speeds, poles = estimator_poles(v, surfaces, grid)
        changes["pole_wind_speeds"] = speeds.tolist()
        changes["poles"] = poles.tolist()
    if rule is not None and rule.applied:
        changes["platform_rate_lpf_frequency"] = float(rate_lowpass[0])
        changes["platform_rate_lpf_damping"] = float(rate_lowpass[1])
    for p in BY_NAME.values():  # other per-operating-point arrays must follow the new breakpoints
        if p.kind == "array" and p.same_length_as == "controller.schedule.pitch" and p.name not in changes:
            old = list(v[p.name])
            if len(old) != len(points):
                if any(x != old[0] for x in old):
                    raise TuningError(f"{p.key} has {len(old)} values for the old breakpoints and is not tuned; "
                                      f"it cannot follow {len(points)} new operating points")
                changes[p.name] = old[:1]
    try:
        tuned = ps.replace(**changes)
    except ParameterError as e:
        raise TuningError(f"the tuned values do not validate: {e}") from None
    result = TuningResult(
        source=ps.source, pi_mode=mode, compensation=comp, points=points, model=model,
        omega_pi=omega_pi, zeta_pi=zeta_pi, kp=kp, ki=ki, gamma_c_pitch=gamma_pitch, gamma_c_torque=gamma_torque,
        m_tau_rule=m_rule, m_beta=m_beta, m_tau=m_tau, kc_pitch=kc_pitch, kc_torque=kc_torque,
        nmpz=is_non_minimum_phase(points, platform), nmpz_compensated=is_non_minimum_phase(points, platform, m_tau),
        nmpz_margin=nmpz_margin(points, platform), torque_rated=torque_rated, torque_max=torque_max,
        phi_dot_max=float(v["phi_dot_max"]), cable=cable, ballast=ballast,
        speed_filter_frequency=float(tuned.values["speed_filter_frequency"]), speed_filter_recommended=recommended,
        cable_lag_poles=cable_poles_with_actuator_lag(platform, cable, float(v["cable_time_constant"])),
        values=dict(tuned.values), damping_rule=rule, peak_shaving_thrust_limit=thrust_limit,
        cable_authority=authority, cable_moment_max_requested=float(v["cable_moment_max"]))
    result.warnings.extend(_findings(result))
    return tuned, result


def _cable_findings(r: TuningResult) -> list[str]:
    """What the cable lines' authority means for the cable PID."""
    v = r.values
    out = []
    authority = r.cable_authority
    if not math.isfinite(authority):
        return out
    if r.cable_moment_max_requested > authority:
        out.append(f"controller.cable.moment_max {r.cable_moment_max_requested:.3g} N m exceeds what the cable lines "
                   f"deliver, {authority:.3g} N m (lengths [{v['cable_length_min']:g}, {v['cable_length_max']:g}] m, "
                   f"tensions [0, {v['cable_tension_max']:.3g}] N at rest): tuned to the lines' authority, so the PID's "
                   f"integral does not wind up beyond it")
    lines = CableLines.from_values(v)
    c, model = float(v["cable_moment_per_length"]), lines.moment_per_length
    if abs(model - c) > 0.05 * abs(model):
        out.append(f"actuators.cable_moment_per_length {c:.4g} N m/m differs from the cable line model's "
                   f"{model:.4g} N m/m at rest: the law allocates the lengths with the wrong gain")
    limit = float(v["cable_moment_max"])
    if r.cable.kp > 0.0 and limit > 0.0:
        heel = r.model.platform.thrust_lever * r.points.aero.thrust
        above = np.flatnonzero(heel > limit)
        note = (f"the cable PID's proportional term alone reaches its limit {limit:.3g} N m at a platform pitch of "
                f"{math.degrees(limit / r.cable.kp):.3g} deg")
        if above.size:
            note += (f"; the mean thrust moment h_t F_a exceeds it from {r.wind_speed[above[0]]:g} to "
                     f"{r.wind_speed[above[-1]]:g} m/s, where the cables saturate on the mean heel (leave that to the "
                     f"ballast)")
        out.append(note)
    return out


def _findings(r: TuningResult) -> list[str]:
    out = []
    d = r.damping_rule
    if d is not None and d.applied:
        out.append(f"platform_damping rule applied: closed-loop damping ratio {d.damping_before.min():.3g} -> "
                   f"{d.damping.min():.3g} (target {r.values['platform_damping_min']:g}); m_beta re-chosen at "
                   f"{int(d.m_beta_changed.sum())} and omega_pi lowered at {int(d.omega_changed.sum())} of "
                   f"{len(d.damping)} operating points; rate low-pass {d.rate_lowpass[0]:.4g} rad/s, "
                   f"damping {d.rate_lowpass[1]:g}")
        if np.any(d.damping < r.values["platform_damping_min"]):
            out.append(f"platform_damping rule: the target is not reached at {int((d.damping < r.values['platform_damping_min']).sum())} "
                       f"operating points (smallest {d.damping.min():.3g}) with omega_pi at tuning.omega_pi_floor")
    positive = np.flatnonzero(r.kp > 0.0)
    if positive.size:
        out.append(f"k_p > 0 at {positive.size} operating points from {r.wind_speed[positive[0]]:g} m/s: there the "
                   f"rotor's own damping -A(2,2) exceeds 2 zeta_pi omega_pi, and eq:pi_gains removes the excess")
    if np.any(r.cable_lag_poles.real >= 0.0):
        tau = r.values.get("cable_time_constant")
        out.append(f"the cable PID (dominant pair at {r.cable.bandwidth:g} rad/s) is UNSTABLE with the simulator's "
                   f"cable lag 1/({tau:g} s + 1) (actuators.cable_time_constant): lower tuning.cable_bandwidth "
                   f"or the lag")
    if r.cable.bandwidth < r.cable.requested_bandwidth:
        out.append(f"the cable lag {r.cable.actuator_time_constant:g} s (actuators.cable_time_constant) cannot be "
                   f"damped to {CABLE_MIN_DAMPING:g} at the requested {r.cable.requested_bandwidth:g} rad/s: the "
                   f"cable PID is tuned for {r.cable.bandwidth:.3g} rad/s instead (damping {r.cable.damping:.3g})")
    elif r.cable.damping < r.cable.requested_damping:
        out.append(f"the cable lag {r.cable.actuator_time_constant:g} s (actuators.cable_time_constant) leaves the "
                   f"cable loop at {r.cable.bandwidth:g} rad/s a damping of {r.cable.damping:.3g} (repeated pair) "
                   f"instead of the requested {r.cable.requested_damping:g}; a lower tuning.cable_bandwidth "
                   f"keeps more damping")
    out.extend(_cable_findings(r))
    if r.compensation != "none" and np.any(r.nmpz_compensated):
        k = np.flatnonzero(r.nmpz_compensated)
        out.append(f"with {r.compensation} compensation NMPZs remain (eq:nmpz_comp) at {k.size} operating points, "
                   f"{r.wind_speed[k[0]]:g} to {r.wind_speed[k[-1]]:g} m/s")
    return out
