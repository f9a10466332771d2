"""Fits that turn the identification runs into plant parameters, each with its residual.

* :func:`decay` - a free decay's rest, damped period and, per half cycle, the logarithmic decrement of the
  swing between successive extrema; :func:`damping_from_decay` splits the equivalent linear damping of each cycle
  into a linear and a quadratic part, D_eq(A) = D + (8 / (3 pi)) B omega A (the cycle's energy loss of
  B x'|x'| at amplitude A equals that of D_eq);
* :func:`restoring` - the mooring's surge restoring force F(s) = -(k1 s + k3 s^3) by least squares;
* :func:`cosine_moment` - the pitch moment per metre of line lengthening g_i = c cos(a_i) over the lines'
  azimuths a_i.

A residual is the root-mean-square misfit relative to the root-mean-square of the data fitted; a fit whose
residual exceeds :data:`MAX_RESIDUAL` is refused (:class:`~.experiments.IdentificationError`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .experiments import IdentificationError

#: the largest relative residual a fit may have before identification stops
MAX_RESIDUAL = 0.25
#: the same for the law's one-parameter c cos(a_i) model of the lines' pitch moments: catenaries pulled by a
#: surge offset answer unevenly, so the fit is looser by nature (its residual is written beside it)
COSINE_MAX_RESIDUAL = 0.5


@dataclass(frozen=True)
class Fit:
    """A fitted value, how it was fitted and its relative residual."""

    value: float
    method: str
    residual: float

    def provenance(self, run: str | list[str]) -> dict:
        return {"run": run, "fit": self.method, "residual": round(float(self.residual), 6)}


def _relative_rms(misfit: np.ndarray, data: np.ndarray) -> float:
    scale = float(np.sqrt(np.mean(np.square(data))))
    return float(np.sqrt(np.mean(np.square(misfit)))) / scale if scale > 0.0 else float("inf")


def _check(fit: Fit, what: str, limit: float = MAX_RESIDUAL) -> Fit:
    if not (math.isfinite(fit.value) and math.isfinite(fit.residual)) or fit.residual > limit:
        raise IdentificationError(f"the fit of {what} ({fit.method}) has a relative residual of {fit.residual:.3g}, "
                                  f"above {limit:g} (value {fit.value:.4g}): the run does not show what the "
                                  "fit assumes")
    return fit


@dataclass(frozen=True)
class Decay:
    """A free decay: rest position, damped periods [s], and per cycle its amplitude and damping ratio."""

    rest: float
    periods: np.ndarray
    amplitudes: np.ndarray  # the mean half swing of two successive half cycles
    damping_ratios: np.ndarray  # of their decrement

    @property
    def period(self) -> float:
        return float(np.mean(self.periods))


def decay(t: np.ndarray, y: np.ndarray, rest_window: float = 100.0, half_cycles: int = 12) -> Decay:
    """The decay's rest (the mean of the last ``rest_window`` s or third of the run), the periods between
    up-crossings of the rest, and, per half cycle, the damping ratio of the decrement of the peak-to-peak
    swing between successive extrema (twice the points of whole cycles; a swing does not depend on the
    rest, which a slow decay has not reached by the end of its run)."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    rest = float(np.mean(y[t >= t[-1] - min(rest_window, (t[-1] - t[0]) / 3.0)]))
    z = y - rest
    sign = np.signbit(z)
    crossing = np.where(sign[:-1] != sign[1:])[0]
    up = crossing[z[crossing + 1] >= 0.0]
    if up.size < 3:
        raise IdentificationError(f"the free decay shows {up.size} up-crossings of its rest in {t[-1] - t[0]:g} s: "
                                  "too few to fit (a longer run, or an overdamped mode)")
    times = t[up] - z[up] * (t[up + 1] - t[up]) / (z[up + 1] - z[up])
    bounds = np.concatenate([[0], crossing + 1, [z.size]])
    extrema = np.array([z[a:b][np.argmax(np.abs(z[a:b]))] for a, b in zip(bounds[:-1], bounds[1:]) if b > a])
    swings = np.abs(np.diff(extrema))[:half_cycles + 1]
    keep = (swings[1:] > 0.0) & (swings[:-1] > 0.0)
    decrement = 2.0 * np.log(swings[:-1][keep] / swings[1:][keep])  # per whole cycle
    zeta = decrement / np.sqrt(4.0 * math.pi ** 2 + decrement ** 2)
    amplitude = 0.25 * (swings[:-1][keep] + swings[1:][keep])
    return Decay(rest, np.diff(times), amplitude, zeta)


def damping_from_decay(d: Decay, inertia: float, what: str) -> tuple[Fit, Fit]:
    """(linear damping D, quadratic damping B) of a mode of ``inertia`` (kg, or kg m^2 with rad) from the
    equivalent linear damping of each cycle, 2 zeta_i inertia omega = D + (8 / (3 pi)) B omega A_i, by least
    squares on the cycles (with D >= 0 and B >= 0: a negative part is dropped and the other refitted)."""
    omega = 2.0 * math.pi / d.period
    d_eq = 2.0 * d.damping_ratios * inertia * omega
    slope_per_b = (8.0 / (3.0 * math.pi)) * omega * d.amplitudes
    if d_eq.size < 2:
        raise IdentificationError(f"the free decay of {what} has {d_eq.size} cycle(s): too few to fit its damping")
    design = np.stack([np.ones_like(slope_per_b), slope_per_b], axis=1)
    (linear, quadratic), *_ = np.linalg.lstsq(design, d_eq, rcond=None)
    method = "equivalent linear damping per cycle, D + (8/(3 pi)) B omega A, least squares"
    if quadratic < 0.0:
        linear, quadratic, method = float(np.mean(d_eq)), 0.0, "mean equivalent linear damping of the cycles"
    elif linear < 0.0:
        linear, quadratic = 0.0, float(np.dot(slope_per_b, d_eq) / np.dot(slope_per_b, slope_per_b))
        method = "equivalent linear damping per cycle, (8/(3 pi)) B omega A, least squares (D = 0)"
    misfit = d_eq - (linear + quadratic * slope_per_b)
    residual = _relative_rms(misfit, d_eq)
    return (_check(Fit(float(linear), method, residual), f"the linear damping of {what}"),
            Fit(float(quadratic), method, residual))


def restoring(surge: np.ndarray, force: np.ndarray) -> tuple[Fit, Fit]:
    """(k1, k3) of the restoring force -(k1 s + k3 s^3) through the origin, least squares, from the
    mooring's surge force ``force`` at the offsets ``surge`` (relative to its value at s = 0)."""
    s = np.asarray(surge, float)
    f = np.asarray(force, float)
    design = np.stack([s, s ** 3], axis=1)
    (k1, k3), *_ = np.linalg.lstsq(design, -f, rcond=None)
    residual = _relative_rms(-f - design @ np.array([k1, k3]), f[s != 0.0])
    method = "least squares of F(s) - F(0) = -(k1 s + k3 s^3)"
    return _check(Fit(float(k1), method, residual), "the mooring's surge stiffness"), Fit(float(k3), method, residual)


def cosine_moment(azimuths: np.ndarray, moments: np.ndarray) -> Fit:
    """c in g_i = c cos(a_i), least squares over the lines."""
    cos = np.cos(np.asarray(azimuths, float))
    g = np.asarray(moments, float)
    c = float(np.dot(g, cos) / np.dot(cos, cos))
    return _check(Fit(c, "least squares of g_i = c cos(a_i) over the lines", _relative_rms(g - c * cos, g)),
                  "the cable moment per metre", COSINE_MAX_RESIDUAL)
