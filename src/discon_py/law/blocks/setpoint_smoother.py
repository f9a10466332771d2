"""Setpoint smoother: moves the pitch and torque speed references apart near rated (Numba).

Near rated wind both the blade pitch PI (eq:pi_gains gains) and the
generator-torque law regulate generator speed; with one shared reference
omega_rated they fight.  The smoother (ROSCO's ``SS_Mode 1``) computes a
reference shift

    d = omega_rated [ g_tau (beta_prev - beta_min) / 0.524
                      - g_beta (P_rated - P_prev) / P_rated ]

from the previous pitch command beta_prev (how far into region 3 the rotor
is) and the previous electrical power P_prev (how far below rated power it
is), low-passes it (first order, corner ``setpoint_smoother_frequency``) to
d_f, and on the *next* step uses

* pitch reference  omega_rated - d_f  when d_f < 0 (raised below rated, so
  the pitch loop stays at fine pitch while torque tracks),
* torque reference omega_rated - d_f  when d_f > 0 (lowered above rated, so
  the torque loop saturates while pitch regulates).

0.524 rad (30 deg) normalises the pitch term.  g_tau is
``setpoint_smoother_torque_gain`` (ROSCO SS_VSGain), g_beta
``setpoint_smoother_pitch_gain`` (SS_PCGain).

State: ``S.smoother_lpf`` (biquad), ``S.smoother_shift`` (d_f of the last
call), ``S.smoother_last_power`` (P_prev).
"""
from ...params.record import P, enum_index
from ..jit import per_step, per_step_inline
from ..state import S
from . import filters

#: pitch normalisation of the reference shift (30 degrees), as ROSCO 2.10
PITCH_NORMALISATION = 0.524
ROSCO_FIRST_CALL_POWER = enum_index("setpoint_smoother_first_call_power", "rosco")


@per_step
def initialise(params, state, dt, measured_power):
    """Set the filter and the power memory before the first call's update."""
    filters.set_lowpass1(state, S.smoother_lpf, params[P.setpoint_smoother_frequency], dt)
    state[S.smoother_shift] = 0.0
    if int(params[P.setpoint_smoother_first_call_power]) == ROSCO_FIRST_CALL_POWER:
        state[S.smoother_last_power] = 0.0
    else:
        state[S.smoother_last_power] = measured_power


@per_step
def rosco_initial_torque(params, generator_speed):
    """ROSCO 2.10's torque before the first call: rated torque above 0.98 x rated speed,
    else min(rated torque, k omega^2) on the raw generator speed (N m)."""
    rated_torque = params[P.rated_generator_torque]
    if generator_speed > 0.98 * params[P.rated_generator_speed]:
        return rated_torque
    return min(rated_torque, params[P.k_omega2] * generator_speed * generator_speed)


@per_step
def rosco_initial_power(params, generator_speed):
    """ROSCO 2.10's power estimate after the first call: :func:`rosco_initial_torque` times the raw
    generator speed and the efficiency (W)."""
    return rosco_initial_torque(params, generator_speed) * generator_speed * params[P.generator_efficiency]


@per_step_inline
def pitch_reference(state, reference):
    """Speed reference of the pitch PI for this step (rad/s): ``reference`` (rated speed, derated or from the
    power reference's table), raised."""
    shift = state[S.smoother_shift]
    return reference - shift if shift < 0.0 else reference


@per_step_inline
def torque_reference(state, reference):
    """Speed reference of the region 2.5 torque PI for this step (rad/s), before its lower limit:
    ``reference`` (:func:`rated_torque_reference`, or the power reference's table), lowered."""
    shift = state[S.smoother_shift]
    return reference - shift if shift > 0.0 else reference


@per_step_inline
def rated_torque_reference(params, speed_rating, base):
    """The torque loops' speed reference before the shift: ``base`` (``torque_reference_speed``, or what
    the resonance avoidance made of it) within [minimum speed, ``torque_reference_speed`` x
    ``speed_rating``] (ROSCO's VS_RefSpd saturated by PRC_R_Speed)."""
    upper = params[P.torque_reference_speed_value] * speed_rating
    lower = params[P.min_rotor_speed] * params[P.gearbox_ratio]
    if base < lower:
        base = lower
    return upper if base > upper else base


@per_step
def update(params, state, previous_pitch, min_pitch, measured_power, first_call, initial_power, power_rating):
    """Compute this step's filtered shift (used from the next step on) and remember the power.

    ``initial_power`` is the power remembered after the first call in the
    ROSCO start mode (initial torque x raw speed x efficiency); ``min_pitch`` the
    last call's minimum pitch (pitch_min, or raised by peak shaving);
    ``power_rating`` scales the rated power the power is compared with
    (:mod:`discon_py.law.blocks.power_reference`).
    """
    rated_power = params[P.rated_power]
    reference_power = rated_power * power_rating
    shift = ((previous_pitch - min_pitch) / PITCH_NORMALISATION * params[P.setpoint_smoother_torque_gain]
             - (reference_power - state[S.smoother_last_power]) / rated_power * params[P.setpoint_smoother_pitch_gain])
    shift *= params[P.rated_generator_speed]
    if first_call:
        filtered = filters.reset(state, S.smoother_lpf, shift)
    else:
        filtered = filters.step(state, S.smoother_lpf, shift)
    state[S.smoother_shift] = filtered
    if first_call and int(params[P.setpoint_smoother_first_call_power]) == ROSCO_FIRST_CALL_POWER:
        state[S.smoother_last_power] = initial_power
    else:
        state[S.smoother_last_power] = measured_power
    return filtered
