"""Saturation and rate limits (Numba)."""
from numba import njit


@njit(cache=True, inline="always")
def saturate(x, lower, upper):
    """Clamp ``x`` to [lower, upper]."""
    if x < lower:
        return lower
    if x > upper:
        return upper
    return x


@njit(cache=True, inline="always")
def rate_limit(target, previous, rate_max, dt):
    """Move from ``previous`` towards ``target`` by at most ``rate_max * dt``."""
    step = rate_max * dt
    return saturate(target, previous - step, previous + step)
