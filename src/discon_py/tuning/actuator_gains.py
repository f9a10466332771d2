"""Gain design for the platform actuators: the cable PID by pole placement on the
platform pitch model (eq:ptfm) with the actuator lag, and the ballast integrator
for a requested settling time.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import TuningError
from .linear_model import PlatformModel

#: lag-free cable design: the double real pole sits this factor above the requested bandwidth
CABLE_FAST_POLE_RATIO = 5.0


#: lagged cable design: the derivative-filter pole stays within this factor of the bandwidth
CABLE_FILTER_POLE_RATIO = 10.0


#: lagged cable design: the smallest damping of the repeated pair accepted
CABLE_MIN_DAMPING = 0.3


#: the settling band of the ballast loop (2 %)
SETTLING_BAND = 0.02


# ------------------------------------------------------------------------ cable PID
@dataclass(frozen=True)
class CablePID:
    """Cable PID on platform pitch (see :func:`tune_cable_pid`)."""

    kp: float  # N m/rad
    ki: float  # N m/(rad s)
    kd: float  # N m s/rad
    derivative_time_constant: float  # T_d [s]
    bandwidth: float  # natural frequency of the dominant closed-loop pair [rad/s]
    damping: float  # placed damping of the dominant pair (may be below the request, see tune_cable_pid)
    fast_pole: float  # lag-free design: the double real pole; with the lag: the derivative-filter pole r [rad/s]
    poles: np.ndarray  # closed-loop poles of the design model (with the actuator lag when it is > 0)
    actuator_time_constant: float = 0.0  # tau_c [s] the design accounted for (0: eq:ptfm alone)
    requested_damping: float = float("nan")  # tuning.cable_damping
    requested_bandwidth: float = float("nan")  # tuning.cable_bandwidth (bandwidth is lower if the lag forced it)

    def closed_loop_polynomials(self, platform: PlatformModel) -> tuple[np.ndarray, np.ndarray]:
        return cable_closed_loop(platform, self.kp, self.ki, self.kd, self.derivative_time_constant,
                                 self.actuator_time_constant)


def cable_closed_loop(platform: PlatformModel, kp: float, ki: float, kd: float, T: float,
                      actuator_time_constant: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Numerator ``N`` and characteristic polynomial (highest power first) of the cable loop.

    Plant eq:ptfm ``P = 1/(J_t s^2 + D_t s + k_t)`` from moment to pitch, the
    cable actuator ``1/(tau_c s + 1)`` from commanded to delivered moment
    (``tau_c = 0``: none); the law's PID ``tau_p = -C phi`` with
    ``C = k_p + k_i/s + k_d s/(T s + 1)``, written ``C = N / (s (T s + 1))``.
    The characteristic polynomial is
    ``s (T s + 1)(tau_c s + 1)(J_t s^2 + D_t s + k_t) + N``; a disturbance
    moment ``d`` reaches the pitch as ``s (T s + 1)(tau_c s + 1) / char``.
    """
    J, D, k = platform.pitch_inertia, platform.pitch_damping, platform.pitch_stiffness
    num = np.polyadd(np.polymul([kp, 0.0], [T, 1.0]), np.polyadd(np.polymul([ki], [T, 1.0]), [kd, 0.0, 0.0]))
    den = np.polymul(np.polymul([1.0, 0.0], [T, 1.0]), [J, D, k])
    if actuator_time_constant > 0.0:
        den = np.polymul(den, [float(actuator_time_constant), 1.0])
    return num, np.polyadd(den, num)


def _check_cable_request(bandwidth: float, damping: float) -> None:
    if not (math.isfinite(bandwidth) and bandwidth > 0.0):
        raise TuningError(f"tuning.cable_bandwidth must be > 0, found {bandwidth!r}")
    if not (math.isfinite(damping) and damping > 0.0):
        raise TuningError(f"tuning.cable_damping must be > 0, found {damping!r}")


def _gains_from_characteristic(platform: PlatformModel, T: float, tau: float, target: np.ndarray,
                               bandwidth: float) -> tuple[float, float, float]:
    """k_p, k_i, k_d that make the characteristic polynomial equal ``lead x target`` (monic
    ``target``), given T_d: the three lowest coefficients are linear in (k_i, k_p, k_d)."""
    J, D, k = platform.pitch_inertia, platform.pitch_damping, platform.pitch_stiffness
    base = np.polymul(np.polymul([1.0, 0.0], [T, 1.0]), [J, D, k])
    if tau > 0.0:
        base = np.polymul(base, [tau, 1.0])
    wanted = base[0] * np.asarray(target, dtype=float)
    n2, n1, n0 = (wanted - base)[-3:]
    ki = n0
    kp = n1 - ki * T
    kd = n2 - kp * T
    for name, g in (("kp", kp), ("ki", ki), ("kd", kd)):
        if not g >= 0.0:
            raise TuningError(f"cable PID: the requested bandwidth {bandwidth:g} rad/s needs a negative {name} "
                              f"({g:.4g}) on this platform (natural frequency "
                              f"{platform.natural_frequency:.4g} rad/s); request a higher bandwidth")
    return float(kp), float(ki), float(kd)


def cable_filter_pole_limit(platform: PlatformModel, bandwidth: float, actuator_time_constant: float,
                            filter_pole_ratio: float | None = None) -> float:
    """Largest derivative-filter pole ``r`` the lagged design accepts:
    ``max(filter_pole_ratio x w, 2 a)``, ``a = 1/tau_c + D_t/J_t`` (``r > a`` always;
    with a fast actuator the bound is ``2 a``, so ``T_d`` stays above about ``tau_c``)."""
    ratio = CABLE_FILTER_POLE_RATIO if filter_pole_ratio is None else float(filter_pole_ratio)
    a = 1.0 / float(actuator_time_constant) + platform.pitch_damping / platform.pitch_inertia
    return max(ratio * float(bandwidth), 2.0 * a)


def cable_damping_limit(platform: PlatformModel, bandwidth: float, actuator_time_constant: float,
                        filter_pole_ratio: float | None = None) -> float:
    """Largest damping of the repeated pair the lagged cable loop can be given at ``bandwidth``
    with the derivative-filter pole within :func:`cable_filter_pole_limit` (see :func:`tune_cable_pid`);
    0 when even an undamped pair needs a faster filter pole."""
    J, D, k = platform.pitch_inertia, platform.pitch_damping, platform.pitch_stiffness
    w, tau = float(bandwidth), float(actuator_time_constant)
    a = 1.0 / tau + D / J
    kappa = k / J + D / (J * tau)
    rw = cable_filter_pole_limit(platform, w, tau, filter_pole_ratio)
    # r(zeta) = a + (w^2 (2 + 4 zeta^2) - kappa) / (a - 4 zeta w) = rw, a quadratic in zeta
    qa, qb, qc = 4.0 * w * w, 4.0 * w * (rw - a), 2.0 * w * w - kappa - (rw - a) * a
    if qc >= 0.0:
        return 0.0
    return (-qb + math.sqrt(qb * qb - 4.0 * qa * qc)) / (2.0 * qa)


def tune_cable_pid(platform: PlatformModel, bandwidth: float, damping: float,
                   fast_pole_ratio: float = CABLE_FAST_POLE_RATIO,
                   actuator_time_constant: float = 0.0, lower_bandwidth: bool = False) -> CablePID:
    """Cable PID for a requested closed-loop bandwidth on the platform model eq:ptfm,
    with the cable actuator lag ``1/(tau_c s + 1)`` accounted for when ``tau_c > 0``.

    Both designs are pole placements of the PID-closed loop with the derivative
    filter accounted for (:func:`cable_closed_loop`), ``w`` = tuning.cable_bandwidth,
    ``zeta`` = tuning.cable_damping.

    **No lag** (``actuator_time_constant = 0``): the loop is of fourth order and
    its four coefficients are matched to

        (s^2 + 2 zeta w s + w^2) (s + p)^2,   p = fast_pole_ratio x w,

    which fixes ``T_d`` (from the s^3 coefficient, ``1/T_d + D_t/J_t = 2 zeta w + 2 p``)
    and then ``k_i``, ``k_p``, ``k_d`` linearly.

    **With the lag** (the simulator's and the real actuator's ``tau_c`` =
    actuators.cable_time_constant): the loop is of fifth order, and the
    unknowns (k_p, k_i, k_d, T_d) cannot place five poles freely.  Writing the
    monic characteristic polynomial's coefficients ``c4 .. c0``, ``T_d`` alone
    sets ``c4 = 1/tau_c + 1/T_d + D_t/J_t`` and
    ``c3 = 1/(T_d tau_c) + (D_t/J_t)(1/tau_c + 1/T_d) + k_t/J_t``; eliminating
    ``T_d`` leaves one constraint on any placeable pole set,
    ``e2 = a (e1 - a) + kappa`` with ``a = 1/tau_c + D_t/J_t``,
    ``kappa = k_t/J_t + D_t/(J_t tau_c)`` and ``e1``,
    ``e2`` the sum of the poles and of their pairwise products.  The target is
    a repeated pair and a real pole,

        (s^2 + 2 zeta_c w s + w^2)^2 (s + r),

    for which the constraint gives ``r = a + (w^2 (2 + 4 zeta_c^2) - kappa) / (a - 4 zeta_c w)``
    and ``T_d = 1 / (4 zeta_c w + r - a)``; then ``k_i``, ``k_p``, ``k_d``
    follow linearly.  The pair's real parts must share the budget
    ``4 zeta_c w < a`` that the actuator lag leaves (the actuator pole
    ``1/tau_c`` cannot be moved for free), and ``r`` grows without bound as
    ``4 zeta_c w`` approaches ``a``.  So ``zeta_c = min(zeta, zeta_max)``
    where ``zeta_max`` (:func:`cable_damping_limit`) keeps the filter pole at
    ``r <= max(CABLE_FILTER_POLE_RATIO x w, 2 a)`` (:func:`cable_filter_pole_limit`;
    T_d then stays several controller steps long); below :data:`CABLE_MIN_DAMPING` the request is rejected
    (lower the bandwidth or the lag) unless ``lower_bandwidth`` is set: then
    the bandwidth is lowered, by bisection, to the largest at which the lag
    still allows :data:`CABLE_MIN_DAMPING` (``zeta_max`` falls with the
    bandwidth), and the result records the requested bandwidth
    (:func:`tune_parameters` does this and reports it among its warnings).  For USFLOWT (tau_c = 0.5 s, w = 1 rad/s)
    the requested 0.7 becomes about 0.42: all five poles are placed exactly,
    which the lag-free design could not guarantee (with the 0.5 s lag its loop
    had a 2.3 rad/s pair at damping 0.012 and oscillated in the simulator).

    Both models omit the aerodynamic damping of the platform (conservative)
    and the actuator's rate and authority limits (checked in the simulator).
    The authority is the cable lines' (their length limits and tension range,
    :meth:`discon_py.plant.mooring.CableLines.moment_authority`):
    :func:`discon_py.tuning.gains.tune_parameters` holds the law's moment limit
    ``controller.cable.moment_max`` to it, which is what keeps the PID's
    integral from winding up beyond what the lines deliver (on USFLOWT a
    limit of 1e9 N m against the lines' 1.06e8 made the Cable controller's
    platform pitch STD at 18 m/s about 7.6 deg instead of 0.2-0.3 deg, worse
    than the Baseline's; tests/test_tuning.py).  The gains themselves are not
    lowered to the authority: the same PID with its gains divided by ten did
    worse in the simulator, while the high-bandwidth loop, saturated most of
    the time near rated, acts as a bang-bang damper.
    """
    _check_cable_request(bandwidth, damping)
    J, D, k = platform.pitch_inertia, platform.pitch_damping, platform.pitch_stiffness
    w, z = float(bandwidth), float(damping)
    tau = float(actuator_time_constant)
    if not (math.isfinite(tau) and tau >= 0.0):
        raise TuningError(f"actuators.cable_time_constant must be >= 0, found {tau!r}")
    if tau == 0.0:
        p = fast_pole_ratio * w
        rate = 2.0 * z * w + 2.0 * p - D / J
        if not rate > 0.0:
            raise TuningError(f"cable PID: the platform's own damping D_t/J_t = {D / J:.4g} 1/s exceeds the pole "
                              f"sum {2.0 * z * w + 2.0 * p:.4g} 1/s of the requested loop")
        T = 1.0 / rate
        target = np.polymul([1.0, 2.0 * z * w, w * w], np.polymul([1.0, p], [1.0, p]))
        kp, ki, kd = _gains_from_characteristic(platform, T, 0.0, target, w)
        zc, fast = z, p
    else:
        a = 1.0 / tau + D / J
        zc = min(z, cable_damping_limit(platform, w, tau))
        if zc < CABLE_MIN_DAMPING and lower_bandwidth:
            lo, hi = 0.0, w
            for _ in range(100):
                mid = 0.5 * (lo + hi)
                if cable_damping_limit(platform, mid, tau) >= CABLE_MIN_DAMPING:
                    lo = mid
                else:
                    hi = mid
            w = lo
            zc = min(z, cable_damping_limit(platform, w, tau))
        if not zc >= CABLE_MIN_DAMPING:
            raise TuningError(
                f"cable PID: with the cable lag actuators.cable_time_constant = {tau:g} s the loop at "
                f"tuning.cable_bandwidth {w:g} rad/s can only be damped to {zc:.3g} (< {CABLE_MIN_DAMPING:g}; the "
                f"pole budget 1/tau_c + D_t/J_t is {a:.4g} 1/s); lower the bandwidth or the lag")
        sigma = 4.0 * zc * w
        fast = a + (w * w * (2.0 + 4.0 * zc * zc) - (k / J + D / (J * tau))) / (a - sigma)
        T = 1.0 / (sigma + fast - a)
        pair = [1.0, 2.0 * zc * w, w * w]
        target = np.polymul(np.polymul(pair, pair), [1.0, fast])
        kp, ki, kd = _gains_from_characteristic(platform, T, tau, target, w)
    _, den = cable_closed_loop(platform, kp, ki, kd, T, tau)
    return CablePID(kp=kp, ki=ki, kd=kd, derivative_time_constant=T, bandwidth=w, damping=zc, fast_pole=fast,
                    poles=np.roots(den), actuator_time_constant=tau, requested_damping=z,
                    requested_bandwidth=float(bandwidth))


def cable_poles_with_actuator_lag(platform: PlatformModel, pid: CablePID, time_constant: float) -> np.ndarray:
    """Closed-loop poles of the PID ``pid`` when the moment reaches the platform through
    ``1/(tau s + 1)`` (a check of a design against a lag, e.g. the simulator's)."""
    _, den = cable_closed_loop(platform, pid.kp, pid.ki, pid.kd, pid.derivative_time_constant, time_constant)
    return np.roots(den)


# ------------------------------------------------------------------------- ballast
@dataclass(frozen=True)
class BallastTuning:
    """Ballast integrator on the quasi-static heel loop (see :func:`tune_ballast`)."""

    integral_gain: float  # k_b [N m/(rad s)]
    settling_time: float  # achieved 2 % settling time [s]
    natural_frequency: float
    damping: float
    fastest_settling_time: float


def ballast_step_error(K: float, T: float, t) -> np.ndarray:
    """``1 - y(t)`` for the unit step response of ``K / (T s^2 + s + K)``.

    This is the averaged heel after a step in the target, and equally the heel
    itself after a step in mean thrust (it returns as ``1 - y``).
    """
    t = np.asarray(t, dtype=float)
    w = math.sqrt(K / T)
    z = 1.0 / (2.0 * math.sqrt(K * T))
    if z < 1.0:
        wd = w * math.sqrt(1.0 - z * z)
        return np.exp(-z * w * t) * (np.cos(wd * t) + z / math.sqrt(1.0 - z * z) * np.sin(wd * t))
    if z == 1.0:
        return np.exp(-w * t) * (1.0 + w * t)
    r = math.sqrt(z * z - 1.0)
    p1, p2 = w * (z - r), w * (z + r)  # slow, fast
    return (p2 * np.exp(-p1 * t) - p1 * np.exp(-p2 * t)) / (p2 - p1)


def ballast_settling_time(K: float, T: float, band: float = SETTLING_BAND) -> float:
    """2 % settling time of ``K / (T s^2 + s + K)`` for overshoot below the band.

    With overshoot below ``band`` the error falls monotonically until the first
    peak, so the settling time is the first time the error reaches ``band``.
    """
    w = math.sqrt(K / T)
    z = 1.0 / (2.0 * math.sqrt(K * T))
    if z < 1.0:
        if math.exp(-math.pi * z / math.sqrt(1.0 - z * z)) >= band:
            raise TuningError("ballast loop overshoot exceeds the settling band")
        hi = math.pi / (w * math.sqrt(1.0 - z * z))  # first peak
    else:
        hi = 1.0 / w
        while ballast_step_error(K, T, hi) > band:
            hi *= 2.0
    lo = 0.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if ballast_step_error(K, T, mid) > band:
            lo = mid
        else:
            hi = mid
        if hi - lo <= 1e-13 * hi:
            break
    return 0.5 * (lo + hi)


def tune_ballast(pitch_stiffness: float, average_time_constant: float, settling_time: float) -> BallastTuning:
    """Ballast integrator gain for a requested 2 % settling time.

    Loop (quasi-static, the platform in equilibrium at every instant):
    heel ``phi = (h_t F_a + tau_p) / k_t``, averaged heel
    ``phi_avg = phi / (T s + 1)`` (controller.ballast.average_time_constant T),
    and the law's ``tau_p = -k_b integral(phi_avg - phi_target)``.  The averaged
    heel follows a target step as ``K / (T s^2 + s + K)``, ``K = k_b / k_t``,
    and the heel recovers from a thrust step as one minus the same response.
    ``K`` is solved by bisection on the branch without overshoot beyond the
    band (damping above about 0.78), where the settling time falls
    monotonically with ``K``; a request faster than that branch's fastest
    settling time is rejected.
    """
    T = float(average_time_constant)
    k_t = float(pitch_stiffness)
    if not (math.isfinite(settling_time) and settling_time > 0.0):
        raise TuningError(f"tuning.ballast_settling_time must be > 0, found {settling_time!r}")
    if not (math.isfinite(T) and T > 0.0):
        raise TuningError(f"controller.ballast.average_time_constant must be > 0, found {T!r}")
    # damping at which the overshoot equals the band: exp(-pi z / sqrt(1 - z^2)) = band
    lb = math.log(SETTLING_BAND)
    z_band = -lb / math.sqrt(math.pi ** 2 + lb * lb)
    k_fast = 1.0 / (4.0 * T * (z_band * (1.0 + 1e-9)) ** 2)
    fastest = ballast_settling_time(k_fast, T)
    if settling_time < fastest:
        raise TuningError(
            f"tuning.ballast_settling_time {settling_time:g} s is faster than the ballast loop can settle with "
            f"controller.ballast.average_time_constant {T:g} s (fastest {fastest:.1f} s within 2 %); raise the "
            f"settling time or shorten the averaging")
    lo, hi = k_fast, k_fast
    while ballast_settling_time(lo, T) < settling_time:
        lo *= 0.5
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if ballast_settling_time(mid, T) > settling_time:
            lo = mid
        else:
            hi = mid
        if hi - lo <= 1e-15 * hi:
            break
    K = 0.5 * (lo + hi)
    return BallastTuning(integral_gain=K * k_t, settling_time=ballast_settling_time(K, T),
                         natural_frequency=math.sqrt(K / T), damping=1.0 / (2.0 * math.sqrt(K * T)),
                         fastest_settling_time=fastest)
