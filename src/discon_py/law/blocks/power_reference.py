"""Power reference: a derated or up-rated turbine by three ratings (Numba; ROSCO PRC_Mode 2 with constant
inputs, PRC_Comm 0), or a generator speed scheduled on the estimated wind (ROSCO PRC_Mode 1).

Three ratings r_omega, r_tau, r_beta (``controller.power_reference.speed_rating``, ``torque_rating``,
``pitch_rating``; all 1 when the mode is ``none``) move the setpoints the other blocks use:

* the pitch PI's speed reference is omega_rated r_omega (before the setpoint smoother's shift);
* the torque loops' speed reference (ROSCO's VS_RefSpd) is held at most at omega_ref r_omega: the
  region 2.5 torque PI's and the TSR tracking's upper limit;
* the torque above rated is held at most at tau_rated r_tau (constant torque), or is
  P_rated / (eta omega) r_tau (constant power), and the TSR tracking's torque PI is limited there;
* the setpoint smoother compares the power with P_rated r_omega r_tau r_beta;
* with peak shaving on, the minimum pitch is also at least beta_min(r_beta), the piecewise-linear
  table ``min_pitch_table`` over ``rating_table`` (ends held): a fine pitch that sheds power below
  rated (ROSCO applies it only with PS_Mode 1, and so does this block).

Mode ``speed_table``: the wind speed estimate passes a first-order low-pass (``lowpass_frequency``,
restarted on the first call) and the table ``generator_speeds`` over ``wind_speeds`` (ends held) gives
the speed reference of the pitch PI and of the torque loops, before the setpoint smoother's shifts (the
torque loops' after their own limits and the resonance avoidance); the ratings are then 1.
"""
from ...params.record import P, enum_index
from ..jit import per_step, per_step_inline
from ..state import S
from . import filters
from .wind_estimator import lookup

NONE = enum_index("power_reference_mode", "none")
RATINGS = enum_index("power_reference_mode", "ratings")
SPEED_TABLE = enum_index("power_reference_mode", "speed_table")


@per_step_inline
def ratings(params):
    """(r_omega, r_tau, r_beta): the speed, torque and pitch ratings (1, 1, 1 when off)."""
    if int(params[P.power_reference_mode]) != RATINGS:
        return 1.0, 1.0, 1.0
    return (params[P.power_reference_speed_rating], params[P.power_reference_torque_rating],
            params[P.power_reference_pitch_rating])


@per_step_inline
def min_pitch(params, pitch_rating):
    """beta_min(r_beta) [rad], the fine pitch of the pitch rating; -inf without the ratings."""
    if int(params[P.power_reference_mode]) != RATINGS:
        return -1.0e300
    return lookup(params, P.power_reference_rating_table, P.power_reference_min_pitch_table, pitch_rating)


@per_step
def initialise(params, state, dt):
    filters.set_lowpass1(state, S.power_reference_wind_lpf, params[P.power_reference_lowpass_frequency], dt)


@per_step
def table_speed(params, state, wind_estimate, first_call):
    """The speed table's generator speed reference (rad/s) at this call's filtered wind estimate."""
    if first_call:
        filters.restart(state, S.power_reference_wind_lpf, wind_estimate)
    wind = filters.step(state, S.power_reference_wind_lpf, wind_estimate)
    return lookup(params, P.power_reference_wind_speeds, P.power_reference_generator_speeds, wind)
