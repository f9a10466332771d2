"""Proportional-integral control with anti-windup (Numba).

The blade pitch PI acts on the generator speed error e = omega_ref - omega_f
with scheduled gains k_p, k_i from eq:pi_gains (negative, since
d tau_a / d beta < 0):  u = k_p e + I,  I[k] = I[k-1] + k_i e dt.
Anti-windup: the integral term is clamped to the output limits and the output
is saturated, so after a saturation the output leaves the limit as soon as
the error changes sign (ROSCO clamps the same way).
"""
from ..jit import per_step
from .limits import saturate


@per_step
def pi_step(state, integral_slot, error, kp, ki, dt, lower, upper):
    """One PI step; the integral lives in ``state[integral_slot]``. Returns u."""
    integral = saturate(state[integral_slot] + ki * error * dt, lower, upper)
    state[integral_slot] = integral
    return saturate(kp * error + integral, lower, upper)
