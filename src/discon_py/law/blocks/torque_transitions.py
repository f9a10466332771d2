"""k omega^2 torque with PI transitions into regions 1.5 and 2.5 (Numba).

This is ROSCO's ``VS_ControlMode 1`` generator torque law, offered so that a
ROSCO ``DISCON.IN`` runs unchanged (``torque_law = k_omega2_pi_transitions``);
discon_py's own default is the simpler hysteresis switch of
:mod:`discon_py.law.blocks.torque_control`.

Two PI loops on the filtered generator speed omega_f run on every call,
with the gains k_p,tau, k_i,tau (``torque_transition_kp/ki``, negative):

* above rated (region 2.5): e = omega_ref,tau - omega_f, output limited to
  [k omega_rated^2, r tau_g,rated] (r = ``transition_torque_max_ratio``),
  integral starting at k omega_rated^2;
* below rated (region 1.5): e = omega_min - omega_f, output limited to
  [torque_min, k omega_min^2], integral starting at k omega_min^2;

where omega_ref,tau is omega_rated (lowered by the setpoint smoother,
:mod:`discon_py.law.blocks.setpoint_smoother`, and never below omega_min) and
omega_min = min_rotor_speed x gearbox_ratio.

The region is chosen *before* this call's PI update, from the previous pitch
command and the PI outputs of the previous call (ROSCO's order of
operations):

1. previous pitch command >= pitch_min + region3_pitch_margin: region 3
   (rated torque, or P_rated / (eta omega_f) in constant-power mode);
2. on the first call: region 2;
3. region 2.5 PI output >= 1.01 k omega_rated^2: region 2.5 (that output);
4. omega_f < omega_rated and the region 1.5 PI output >= k omega_min^2:
   region 2 (k omega_f^2);
5. region 1.5 PI output < k omega_min^2: region 1.5 (that output);
6. otherwise (speed above rated, transition PI not yet 1 % above its floor)
   the previous torque command is held (ROSCO's undefined state, code 0).

The result is limited to [torque_min, tau_g,rated] in constant-torque mode
and to [torque_min, min(tau_g,max, P_rated / (eta omega_f))] in
constant-power mode, as ROSCO does.
"""
from ...params.record import P
from ..jit import per_step, per_step_inline
from ..state import S
from .limits import saturate
from .pi_control import pi_step
from .torque_control import CONSTANT_POWER

REGION_HOLD = 0.0
REGION_1_5 = 1.5
REGION_2 = 2.0
REGION_2_5 = 2.5
REGION_3 = 3.0
#: the transition PI must exceed its floor by this factor to enter region 2.5 (as ROSCO)
ENTRY_MARGIN = 1.01
_MIN_SPEED = 1e-3


@per_step_inline
def _min_generator_speed(params):
    return params[P.min_rotor_speed] * params[P.gearbox_ratio]


@per_step
def initialise(params, state):
    """Start both PI loops at their bumpless values (the torque at rated and at minimum speed)."""
    k = params[P.k_omega2]
    rated = params[P.torque_reference_speed_value]
    w_min = _min_generator_speed(params)
    state[S.torque_pi_above] = k * rated * rated
    state[S.torque_pi_above_output] = k * rated * rated
    state[S.torque_pi_below] = k * w_min * w_min
    state[S.torque_pi_below_output] = k * w_min * w_min
    state[S.torque_region] = REGION_2


@per_step
def step(params, state, dt, speed, reference, previous_pitch, previous_torque, min_pitch, first_call,
         torque_rating):
    """Return (torque before rate limit, region code) for this call; ``min_pitch`` is the last
    call's minimum pitch (pitch_min, or raised by peak shaving); ``torque_rating`` scales the torque
    above rated (:mod:`discon_py.law.blocks.power_reference`)."""
    k = params[P.k_omega2]
    rated_speed = params[P.torque_reference_speed_value]
    w_min = _min_generator_speed(params)
    floor_above = k * rated_speed * rated_speed
    ceiling_below = k * w_min * w_min
    constant_power = int(params[P.region3_mode]) == CONSTANT_POWER

    # region, from the previous call's pitch and PI outputs
    if previous_pitch >= min_pitch + params[P.region3_pitch_margin]:
        region = REGION_3
    elif first_call:
        region = REGION_2
    elif state[S.torque_pi_above_output] >= ENTRY_MARGIN * floor_above:
        region = REGION_2_5
    elif speed < rated_speed and state[S.torque_pi_below_output] >= ceiling_below:
        region = REGION_2
    elif state[S.torque_pi_below_output] < ceiling_below:
        region = REGION_1_5
    else:
        region = REGION_HOLD

    # the transition PI loops
    if first_call:
        above = state[S.torque_pi_above]
        below = state[S.torque_pi_below]
    else:
        kp = params[P.torque_transition_kp]
        ki = params[P.torque_transition_ki]
        ref = reference if reference > w_min else w_min
        above = pi_step(state, S.torque_pi_above, ref - speed, kp, ki, dt, floor_above,
                        params[P.transition_torque_max_ratio] * params[P.rated_generator_torque])
        below = pi_step(state, S.torque_pi_below, w_min - speed, kp, ki, dt, params[P.torque_min], ceiling_below)
    state[S.torque_pi_above_output] = above
    state[S.torque_pi_below_output] = below

    w = speed if speed > _MIN_SPEED else _MIN_SPEED
    power_torque = params[P.rated_mechanical_power] / w * torque_rating
    if region == REGION_3:
        torque = power_torque if constant_power else params[P.rated_generator_torque]
    elif region == REGION_2_5:
        torque = above
    elif region == REGION_2:
        torque = k * speed * speed
    elif region == REGION_1_5:
        torque = below
    else:
        torque = previous_torque
    state[S.torque_region] = region
    return saturate(torque, params[P.torque_min], upper_limit(params, speed, torque_rating)), region


@per_step
def upper_limit(params, speed, torque_rating):
    """The torque's upper limit (N m): the constant-power torque (at most torque_max) or the rated torque,
    scaled by ``torque_rating`` (ROSCO's VS_MaxTq of the call)."""
    if int(params[P.region3_mode]) == CONSTANT_POWER:
        w = speed if speed > _MIN_SPEED else _MIN_SPEED
        power_torque = params[P.rated_mechanical_power] / w * torque_rating
        return power_torque if power_torque < params[P.torque_max] else params[P.torque_max]
    return params[P.rated_generator_torque] * torque_rating
