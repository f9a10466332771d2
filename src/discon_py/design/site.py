"""The site's wind distribution: the weights that turn per-speed results into energy and lifetime figures.

IEC 61400-1 (ed. 4, 6.3.2.1) takes the 10-minute mean wind speed at hub height as Rayleigh distributed,
P(V < v) = 1 - exp(-pi/4 (v / V_ave)^2), with V_ave 10, 8.5 and 7.5 m/s for classes I, II and III.  A speed
bin centred on v_i spans the midpoints to its neighbours (the first and last stop at cut-in and cut-out);
its weight is the probability of that span, so the weights of a grid from cut-in to cut-out sum to the
turbine's share of the time in production.
"""
from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

#: IEC 61400-1 annual mean wind speed at hub height per turbine class (m/s)
CLASS_MEAN_WIND = {"I": 10.0, "II": 8.5, "III": 7.5}


def rayleigh_cdf(v, mean_wind: float) -> np.ndarray:
    """P(V < v) of the Rayleigh distribution with mean ``mean_wind``."""
    if not mean_wind > 0.0:
        raise ValueError(f"the mean wind speed must be > 0 m/s, found {mean_wind!r}")
    v = np.maximum(np.asarray(v, dtype=float), 0.0)
    return 1.0 - np.exp(-math.pi / 4.0 * (v / mean_wind) ** 2)


def bin_edges(speeds: Sequence[float], cut_in: float, cut_out: float) -> np.ndarray:
    """Edges of the bins centred on ``speeds`` (increasing): midpoints, bounded by cut-in and cut-out."""
    s = np.asarray(speeds, dtype=float)
    if s.ndim != 1 or s.size == 0 or np.any(np.diff(s) <= 0.0):
        raise ValueError(f"the bin speeds must be an increasing list, found {list(s)}")
    if not (cut_in <= s[0] and s[-1] <= cut_out):
        raise ValueError(f"the bin speeds {s[0]:g}-{s[-1]:g} m/s must lie within cut-in {cut_in:g} and cut-out "
                         f"{cut_out:g} m/s")
    mid = 0.5 * (s[1:] + s[:-1])
    return np.concatenate(([cut_in], mid, [cut_out]))


def bin_weights(speeds: Sequence[float], mean_wind: float, cut_in: float, cut_out: float) -> np.ndarray:
    """Probability of each speed bin (see the module docstring)."""
    return np.diff(rayleigh_cdf(bin_edges(speeds, cut_in, cut_out), mean_wind))


def mean_wind_of(turbine_class: str | float) -> float:
    """V_ave of an IEC class name (I, II, III) or a number in m/s."""
    if isinstance(turbine_class, str):
        key = turbine_class.strip().upper()
        if key in CLASS_MEAN_WIND:
            return CLASS_MEAN_WIND[key]
        try:
            return float(key)
        except ValueError:
            raise ValueError(f"a wind class must be I, II, III or a mean wind speed in m/s, found "
                             f"{turbine_class!r}") from None
    return float(turbine_class)
