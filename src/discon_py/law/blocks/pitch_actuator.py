"""Pitch actuator model in the command path (Numba), ROSCO's ``PA_Mode`` 1 and 2.

The rate-limited pitch command beta_c passes through a model of the pitch
actuator before it is sent, so the controller's own notion of the blade pitch
(the next call's previous command, which indexes the gain schedule and feeds
the estimator) includes the actuator lag (ROSCO's documentation, "pitch
actuator model"):

    beta_a = H(s) beta_c,  H = omega_a / (s + omega_a)                 (first_order)
                           H = omega_a^2 / (s^2 + 2 zeta_a omega_a s + omega_a^2)  (second_order)

(Tustin, restarted on the first call), then limited to [pitch_floor, pitch_max]
and to the pitch rate limit from the last command sent.

State: ``S.pitch_actuator_lpf`` (biquad), ``S.pitch_pre_actuator`` (beta_c of the last call).
"""
from ...params.record import P, enum_index
from ..jit import per_step
from ..state import S
from . import filters
from .limits import rate_limit, saturate

NONE = enum_index("pitch_actuator_model", "none")
FIRST_ORDER = enum_index("pitch_actuator_model", "first_order")
SECOND_ORDER = enum_index("pitch_actuator_model", "second_order")


@per_step
def initialise(params, state, dt, pitch):
    model = int(params[P.pitch_actuator_model])
    omega = params[P.pitch_actuator_model_frequency]
    if model == FIRST_ORDER:
        filters.set_lowpass1(state, S.pitch_actuator_lpf, omega, dt)
    elif model == SECOND_ORDER:
        filters.set_lowpass2(state, S.pitch_actuator_lpf, omega, params[P.pitch_actuator_model_damping], dt)
    else:
        filters.set_identity(state, S.pitch_actuator_lpf)
    filters.reset(state, S.pitch_actuator_lpf, pitch)
    state[S.pitch_pre_actuator] = pitch


@per_step
def step(params, state, dt, command, last_sent, limited):
    """The pitch sent (rad) for the command ``command``: ``limited``, the rate limit's output the next call
    starts from, moved by the shutdown procedure where it has fired (the command itself otherwise)."""
    state[S.pitch_pre_actuator] = limited
    actuated = filters.step(state, S.pitch_actuator_lpf, command)
    actuated = saturate(actuated, params[P.pitch_floor_value], params[P.pitch_max])
    return rate_limit(actuated, last_sent, params[P.pitch_rate_max], dt)
