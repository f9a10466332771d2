"""Parallel compensation of platform pitch rate (Numba).

Blade pitch (eq:beta_c):  beta_c = -k_c,beta phi_dot, added to the PI command
before the pitch saturation.  Generator torque (the equation after eq:beta_c):
tau_g,c = -k_c,tau phi_dot, added inside the torque saturation at
tau_g,max.  Both gains are scheduled per operating point
(k_c,x = m_x gamma_c,x, produced by tuning).  The pitch gain may be faded in
with the filtered estimated wind speed v_f on ROSCO's cubic ramp between
``compensation_ramp_start`` and ``compensation_ramp_end`` (k_c,beta times
:func:`ramp`), so that below rated, where the pitch sits on its minimum and a
pitch-up only costs energy, the platform is not fed back through pitch; the
torque compensation, whose cost there is a small speed excursion, is not
ramped.
"""
from ...params.record import P
from ..jit import per_step, per_step_inline
from .gain_schedule import sigma


@per_step_inline
def pitch_compensation(kc_pitch, platform_pitch_rate):
    """beta_c = -k_c,beta phi_dot (rad)."""
    return -kc_pitch * platform_pitch_rate


@per_step_inline
def torque_compensation(kc_torque, platform_pitch_rate):
    """tau_g,c = -k_c,tau phi_dot (N m)."""
    return -kc_torque * platform_pitch_rate


@per_step_inline
def uses_ramp(params):
    """Whether the pitch compensation gain is faded in with the estimated wind (an end above zero)."""
    return params[P.compensation_ramp_end] > 0.0


@per_step
def ramp(params, wind_filtered):
    """The pitch compensation gain's factor in [0, 1] at the filtered estimated wind speed (1 without a ramp)."""
    if not uses_ramp(params):
        return 1.0
    return sigma(wind_filtered, params[P.compensation_ramp_start], params[P.compensation_ramp_end], 0.0, 1.0)
