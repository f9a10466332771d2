"""Parallel compensation of platform pitch rate (Numba).

Blade pitch (eq:beta_c):  beta_c = -k_c,beta phi_dot, added to the PI command
before the pitch saturation.  Generator torque (the equation after eq:beta_c):
tau_g,c = -k_c,tau phi_dot, added inside the torque saturation at
tau_g,max.  Both gains are scheduled per operating point
(k_c,x = m_x gamma_c,x, produced by tuning).
"""
from ..jit import per_step_inline


@per_step_inline
def pitch_compensation(kc_pitch, platform_pitch_rate):
    """beta_c = -k_c,beta phi_dot (rad)."""
    return -kc_pitch * platform_pitch_rate


@per_step_inline
def torque_compensation(kc_torque, platform_pitch_rate):
    """tau_g,c = -k_c,tau phi_dot (N m)."""
    return -kc_torque * platform_pitch_rate
