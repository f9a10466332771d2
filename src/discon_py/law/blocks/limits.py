"""Saturation and rate limits (Numba)."""
from ..jit import per_step_inline


@per_step_inline
def saturate(x, lower, upper):
    """Clamp ``x`` to [lower, upper]."""
    if x < lower:
        return lower
    if x > upper:
        return upper
    return x


@per_step_inline
def rate_limit(target, previous, rate_max, dt):
    """Move from ``previous`` towards ``target`` by at most ``rate_max * dt``."""
    step = rate_max * dt
    return saturate(target, previous - step, previous + step)
