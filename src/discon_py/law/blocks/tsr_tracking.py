"""Generator torque by tip-speed-ratio tracking (Numba), ROSCO's ``VS_ControlMode`` 2, 3 and 4.

Below rated the torque loop tracks a generator speed reference by a PI on
the filtered generator speed (Abbas et al. 2022, WES 7, sect. 2.2, eq. 10-12):

    omega_ref = lambda_opt v_hat N / R          (tsr_reference = wind_estimate, mode 2)
              = (max(P, 0) / (eta k))^(1/3)     (power, mode 3: no estimator)
              = (max(tau_prev, 0) / k)^(1/2)    (torque, mode 4)

with v_hat the wind speed estimate (:mod:`discon_py.law.blocks.wind_estimator`),
P the measured electrical power, tau_prev the last torque command and k the
region-2 gain.  omega_ref is low-passed (first order, ``tsr_reference_frequency``,
restarted on the first call), limited to [omega_min, omega_ref,max] (``torque_reference_speed``, ROSCO VS_RefSpd), lowered by
the setpoint smoother's shift when it is positive
(:mod:`discon_py.law.blocks.setpoint_smoother`) and kept at or above omega_min.

    tau = PI(omega_ref - omega_f; k_p,tau, k_i,tau)   in [torque_min, tau_upper]

with the gains ``torque_transition_kp/ki`` (ROSCO VS_KP, VS_KI), the integral
starting from the initial torque, and tau_upper the rated torque, or
min(P_rated / (eta omega_f), tau_g,max) in constant-power mode.  Above rated
the PI saturates at tau_upper while the pitch loop regulates the speed (ROSCO's
fixed-pitch variants, VS_FBP > 0, are not implemented).

State: ``S.tsr_reference_lpf`` (biquad), ``S.tsr_pi`` (PI integral),
``S.tsr_reference`` (omega_ref of the last call).
"""
from ...params.record import P, enum_index
from ..jit import per_step
from ..state import S
from . import filters, resonance_avoidance
from .limits import saturate
from .pi_control import pi_step
from .torque_control import CONSTANT_POWER

WIND_ESTIMATE = enum_index("tsr_reference", "wind_estimate")
POWER = enum_index("tsr_reference", "power")
TORQUE = enum_index("tsr_reference", "torque")
_ONE_THIRD = 1.0 / 3.0
_MIN_SPEED = 1e-3


@per_step
def initialise(params, state, dt, initial_torque):
    filters.set_lowpass1(state, S.tsr_reference_lpf, params[P.tsr_reference_frequency], dt)
    state[S.tsr_pi] = initial_torque
    state[S.tsr_reference] = params[P.rated_generator_speed]


@per_step
def upper_limit(params, speed, torque_rating):
    """The torque PI's upper limit (N m), the rated torque or power scaled by ``torque_rating``."""
    if int(params[P.region3_mode]) == CONSTANT_POWER:
        w = speed if speed > _MIN_SPEED else _MIN_SPEED
        power_torque = params[P.rated_mechanical_power] / w * torque_rating
        return power_torque if power_torque < params[P.torque_max] else params[P.torque_max]
    return params[P.rated_generator_torque] * torque_rating


@per_step
def reference(params, state, dt, wind_estimate, power, last_torque, smoother_shift, first_call, speed_rating,
              table_speed, use_table):
    """This call's generator speed reference (rad/s), at most ``torque_reference_speed`` x ``speed_rating``,
    out of the resonance avoidance's band (:mod:`discon_py.law.blocks.resonance_avoidance`) when it is on."""
    kind = int(params[P.tsr_reference])
    k = params[P.k_omega2]
    if kind == WIND_ESTIMATE:
        raw = params[P.tsr_optimal] * wind_estimate / params[P.rotor_radius] * params[P.gearbox_ratio]
    elif kind == POWER:
        raw = (max(power, 0.0) / params[P.generator_efficiency] / k) ** _ONE_THIRD
    else:
        raw = (max(last_torque, 0.0) / k) ** 0.5
    if first_call:
        ref = filters.reset(state, S.tsr_reference_lpf, raw)
    else:
        ref = filters.step(state, S.tsr_reference_lpf, raw)
    if params[P.resonance_avoidance] != 0.0:
        ref = resonance_avoidance.step(params, state, dt, ref, first_call)
    w_min = params[P.min_rotor_speed] * params[P.gearbox_ratio]
    ref = saturate(ref, w_min, params[P.torque_reference_speed_value] * speed_rating)
    if use_table:
        ref = table_speed  # the power reference's speed table (ROSCO PRC_Mode 1) replaces it
    if smoother_shift > 0.0:
        ref = ref - smoother_shift
    if ref < w_min:
        ref = w_min
    state[S.tsr_reference] = ref
    return ref


@per_step
def step(params, state, dt, speed, ref, first_call, torque_rating):
    """Torque before the rate limit (N m)."""
    upper = upper_limit(params, speed, torque_rating)
    if first_call:
        torque = state[S.tsr_pi]
    else:
        torque = pi_step(state, S.tsr_pi, ref - speed, params[P.torque_transition_kp],
                         params[P.torque_transition_ki], dt, params[P.torque_min], upper)
    return saturate(torque, params[P.torque_min], upper)
