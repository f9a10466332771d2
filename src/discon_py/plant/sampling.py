"""The plant's inputs between their samples: linear interpolation of a sampled series (the wind, the
wave and tilt loads) at the integrator's evaluation times, O(1) on a uniform grid."""
from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, inline="always", error_model="numpy")
def wind_at(wind_time, wind_speed, inv_dt, t):
    """Linear interpolation of the wind series (ends held); O(1) when ``inv_dt`` > 0 (uniform samples)."""
    n = wind_time.size
    if t <= wind_time[0]:
        return wind_speed[0]
    if t >= wind_time[n - 1]:
        return wind_speed[n - 1]
    if inv_dt > 0.0:
        k = int((t - wind_time[0]) * inv_dt)
        if k > n - 2:
            k = n - 2
    else:
        k = np.searchsorted(wind_time, t, side="right") - 1
    w = (t - wind_time[k]) / (wind_time[k + 1] - wind_time[k])
    return wind_speed[k] + w * (wind_speed[k + 1] - wind_speed[k])


def uniform_inverse_step(grid: np.ndarray) -> float:
    """1 / spacing if ``grid`` is uniformly spaced (to 1e-9 relative), else 0."""
    grid = np.asarray(grid, dtype=float)
    d = np.diff(grid)
    if d.size and np.all(np.abs(d - d.mean()) <= 1e-9 * abs(d.mean())):
        return float(1.0 / d.mean())
    return 0.0
