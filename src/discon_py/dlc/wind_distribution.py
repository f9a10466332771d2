"""The site's wind distribution and what it weighs: speed-bin weights, annual energy, lifetime DELs.

The distribution (IEC 61400-1 ed. 3, 6.3.1.1)
---------------------------------------------
The 10-minute mean wind at hub height follows a Weibull distribution of shape ``k`` and mean ``V_ave``,

    F(V) = 1 - exp(-(V / C)^k),   C = V_ave / Gamma(1 + 1/k),

whose shape ``k = 2`` is the Rayleigh distribution the standard prescribes for the design load cases,
F(V) = 1 - exp(-pi (V / (2 V_ave))^2), with ``V_ave = 0.2 V_ref``: 10 m/s for IEC class I, 8.5 m/s for class
II and 7.5 m/s for class III (:data:`IEC_CLASS_MEAN`).  The CDF is pCrunch's
(:func:`pCrunch.utility.weibull_mean`, scipy's ``weibull_min``).

The bins
--------
Each evaluated mean speed ``v_i`` stands for the bin between the midpoints to its neighbours; the first and
last bins reach half a spacing beyond the ends, so ``4:24:2`` gives 3-5, 5-7, ..., 23-25 m/s (the IEA 15 MW's
cut-in and cut-out).  The bin's weight ``w_i = F(hi_i) - F(lo_i)`` is the fraction of the year's hours the
turbine spends in it; the hours outside every bin (below cut-in, above cut-out) make no energy and, parked,
no fatigue damage here (they are not simulated).

Annual energy
-------------
``AEP = 8760 h x sum_i w_i P_i`` with ``P_i`` the bin's mean electrical power (a 365-day year, as pCrunch's
``Crunch.compute_aep``; no availability or other losses).

Lifetime damage-equivalent load
-------------------------------
A case's DEL is the 1 Hz equivalent over its window of ``T`` seconds: ``T DEL^m = sum_j n_j S_j^m`` (its
rainflow cycles).  The damage of a bin's hours over a life of ``L`` seconds is ``w_i L DEL_i^m`` (the seeds'
``DEL^m`` averaged first: :func:`seed_mean_del`), and the lifetime DEL, the 1 Hz equivalent over the
operating hours ``L sum_i w_i``, is

    DEL_life = (sum_i w_i DEL_i^m / sum_i w_i)^(1/m),

which does not depend on the life's length; a bin's share, ``(w_i DEL_i^m / sum_i w_i)^(1/m)``, is the DEL
its hours alone would give over the operating life (the shares' m-th powers add up to ``DEL_life^m``).
Ratios between controllers on the same bins are the same whatever the equivalent cycle count.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

#: IEC 61400-1 ed. 3 wind turbine classes: the annual mean wind speed V_ave = 0.2 V_ref (m/s)
IEC_CLASS_MEAN = {"I": 10.0, "II": 8.5, "III": 7.5}
HOURS_PER_YEAR = 8760.0
SECONDS_PER_YEAR = HOURS_PER_YEAR * 3600.0


@dataclass(frozen=True)
class WindDistribution:
    """A Weibull distribution of the 10-minute mean hub-height wind: its mean (m/s) and shape
    (2: Rayleigh), and where the numbers came from."""

    mean: float = IEC_CLASS_MEAN["I"]
    shape: float = 2.0
    source: str = "IEC class I"

    def __post_init__(self):
        if not (math.isfinite(self.mean) and self.mean > 0.0):
            raise ValueError(f"--mean-wind: the mean wind speed must be positive, found {self.mean!r}")
        if not (math.isfinite(self.shape) and self.shape > 0.0):
            raise ValueError(f"--weibull-shape must be positive, found {self.shape!r}")

    @classmethod
    def iec(cls, wind_class: str = "I", mean: float | None = None, shape: float = 2.0) -> "WindDistribution":
        """IEC class ``wind_class``'s mean (:data:`IEC_CLASS_MEAN`), or ``mean`` when given."""
        if mean is not None:
            return cls(float(mean), float(shape), f"mean {float(mean):g} m/s")
        key = str(wind_class).upper()
        if key not in IEC_CLASS_MEAN:
            raise ValueError(f"--iec-class: {wind_class!r} is not an IEC wind turbine class: use one of "
                             f"{', '.join(IEC_CLASS_MEAN)}")
        return cls(IEC_CLASS_MEAN[key], float(shape), f"IEC class {key}")

    @property
    def scale(self) -> float:
        """The Weibull scale C = V_ave / Gamma(1 + 1/k) (m/s)."""
        return self.mean / math.gamma(1.0 + 1.0 / self.shape)

    def cdf(self, speed) -> np.ndarray:
        """F(V): the probability that the 10-minute mean is below ``speed`` (pCrunch's Weibull CDF)."""
        from pCrunch.utility import weibull_mean
        return np.asarray(weibull_mean(np.asarray(speed, dtype=float), self.shape, self.mean, kind="cdf"),
                          dtype=float)

    def describe(self) -> str:
        kind = "Rayleigh" if self.shape == 2.0 else f"Weibull k = {self.shape:g}"
        return f"{kind}, mean {self.mean:g} m/s ({self.source})"


def bin_edges(speeds: Sequence[float]) -> np.ndarray:
    """The edges of the bins of ``speeds`` (sorted, distinct): midpoints between neighbours, the ends half
    a spacing beyond the first and last speed (a single speed: +-1 m/s)."""
    v = np.asarray(speeds, dtype=float)
    if v.size == 0:
        raise ValueError("no wind speed to weigh")
    if np.any(np.diff(v) <= 0.0):
        raise ValueError(f"the wind speeds must be distinct and increasing, found {list(v)}")
    if v.size == 1:
        return np.array([max(v[0] - 1.0, 0.0), v[0] + 1.0])
    mid = 0.5 * (v[1:] + v[:-1])
    low = max(v[0] - 0.5 * (v[1] - v[0]), 0.0)
    high = v[-1] + 0.5 * (v[-1] - v[-2])
    return np.concatenate(([low], mid, [high]))


def bin_weights(speeds: Sequence[float], distribution: WindDistribution) -> np.ndarray:
    """w_i = F(hi_i) - F(lo_i): the fraction of the year's hours in each speed's bin (module docstring)."""
    return np.diff(distribution.cdf(bin_edges(speeds)))


def annual_energy(weights: Sequence[float], powers: Sequence[float]) -> float:
    """AEP = 8760 h x sum_i w_i P_i (W h with the powers in W)."""
    w, p = np.asarray(weights, dtype=float), np.asarray(powers, dtype=float)
    return float(HOURS_PER_YEAR * np.sum(w * p))


def seed_mean_del(dels: Sequence[float], exponent: float) -> float:
    """The DEL of a bin's seeds together (each as likely): (mean_k DEL_k^m)^(1/m)."""
    d = np.asarray(dels, dtype=float)
    return float(np.mean(d ** exponent) ** (1.0 / exponent)) if d.size else float("nan")


def lifetime_del(weights: Sequence[float], dels: Sequence[float], exponent: float) -> float:
    """DEL_life = (sum_i w_i DEL_i^m / sum_i w_i)^(1/m) (module docstring)."""
    w, d = np.asarray(weights, dtype=float), np.asarray(dels, dtype=float)
    total = float(np.sum(w))
    if not total > 0.0:
        raise ValueError("the bins carry no weight: no hours to weigh the DELs by")
    return float((np.sum(w * d ** exponent) / total) ** (1.0 / exponent))


def bin_lifetime_dels(weights: Sequence[float], dels: Sequence[float], exponent: float) -> np.ndarray:
    """Each bin's share of the lifetime DEL, (w_i DEL_i^m / sum_j w_j)^(1/m)."""
    w, d = np.asarray(weights, dtype=float), np.asarray(dels, dtype=float)
    return (w * d ** exponent / float(np.sum(w))) ** (1.0 / exponent)


def annual_travel(weights: Sequence[float], travel_per_second: Sequence[float]) -> float:
    """An actuator's travel in a year: seconds per year x sum_i w_i (travel / s)_i."""
    w, r = np.asarray(weights, dtype=float), np.asarray(travel_per_second, dtype=float)
    return float(SECONDS_PER_YEAR * np.sum(w * r))
