"""Platform pitch rate measurement phi_dot for parallel compensation (Numba).

Sources (controller.platform_rate.source):
* ``platform_motion``: the platform pitch rate signal (avrSWAP record 1011);
* ``nacelle_acceleration``: the integral of the nacelle nodding angular
  acceleration (record 83);
* ``tower_top_acceleration``: the integral of the tower-top fore-aft
  acceleration (record 53) divided by the thrust lever h_t (rigid tower
  rotating about the pitch centre).
Integrated signals drift, so a first-order high-pass follows (its corner is
controller.platform_rate.highpass_frequency), then a second-order low-pass.
The integration is trapezoidal, or (``platform_rate_integration =
backward_euler``) v[k] = v[k-1] + dt a[k] with the first call's sample not
integrated: the chain is linear and time-invariant, so integrating first and
filtering after equals ROSCO's Fl_Mode order (low-pass, high-pass, then the
same integrator, whose first input ROSCO forces to zero) up to rounding.
Up to NOTCH_CAPACITY notch filters (``rate_notch_frequency``,
``rate_notch_beta_num/den``; ROSCO's F_TwrTopNotch) follow the low-pass; the
whole chain still starts from zero, so the commutation argument holds.

The paper feeds back tower-top pitch rate, equal to platform pitch rate for a
rigid tower.
"""
from ...params.record import P, enum_index
from ..jit import per_step
from ..record_arrays import array_item, array_length
from ..signals import I
from ..state import BIQUAD_SIZE, S
from . import filters

PLATFORM_MOTION = enum_index("platform_rate_source", "platform_motion")
NACELLE_ACCELERATION = enum_index("platform_rate_source", "nacelle_acceleration")
TOWER_TOP_ACCELERATION = enum_index("platform_rate_source", "tower_top_acceleration")
BACKWARD_EULER = enum_index("platform_rate_integration", "backward_euler")


@per_step
def _raw_acceleration(params, inputs, source):
    if source == NACELLE_ACCELERATION:
        return inputs[I.nacelle_pitch_acceleration]
    return inputs[I.tower_top_acceleration] / params[P.thrust_lever]


@per_step
def initialise(params, state, dt, inputs):
    filters.set_highpass1(state, S.rate_hpf, params[P.platform_rate_hpf_frequency], dt)
    filters.set_lowpass2(state, S.rate_lpf, params[P.platform_rate_lpf_frequency],
                         params[P.platform_rate_lpf_damping], dt)
    source = int(params[P.platform_rate_source])
    if source == PLATFORM_MOTION:
        raw = inputs[I.platform_pitch_rate]
    else:
        state[S.rate_integrator] = 0.0
        state[S.rate_acc_prev] = _raw_acceleration(params, inputs, source)
        raw = 0.0
    y = filters.reset(state, S.rate_lpf, filters.reset(state, S.rate_hpf, raw))
    for n in range(array_length(params, P.rate_notch_frequency)):
        base = S.rate_notches + n * BIQUAD_SIZE
        filters.set_notch(state, base, array_item(params, P.rate_notch_frequency, n),
                          array_item(params, P.rate_notch_beta_num, n), array_item(params, P.rate_notch_beta_den, n),
                          dt)
        y = filters.reset(state, base, y)
    return y


@per_step
def step(params, state, dt, inputs):
    """Filtered platform pitch rate (rad/s)."""
    source = int(params[P.platform_rate_source])
    if source == PLATFORM_MOTION:
        raw = inputs[I.platform_pitch_rate]
    else:
        a = _raw_acceleration(params, inputs, source)
        if int(params[P.platform_rate_integration]) == BACKWARD_EULER:
            raw = state[S.rate_integrator] + dt * a if state[S.steps] > 0.0 else 0.0
        else:
            raw = state[S.rate_integrator] + 0.5 * dt * (a + state[S.rate_acc_prev])
        state[S.rate_integrator] = raw
        state[S.rate_acc_prev] = a
    y = filters.step(state, S.rate_lpf, filters.step(state, S.rate_hpf, raw))
    for n in range(array_length(params, P.rate_notch_frequency)):
        y = filters.step(state, S.rate_notches + n * BIQUAD_SIZE, y)
    return y
