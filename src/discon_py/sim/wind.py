"""Hub-height and rotor-effective wind for the built-in simulator.

Turbulence: IEC 61400-1 (ed. 3) normal turbulence model (NTM)
----------------------------------------------------------------
* longitudinal standard deviation at hub height
  ``sigma_1 = I_ref (0.75 V_hub + 5.6)`` with ``I_ref`` = 0.18 (class A+),
  0.16 (A), 0.14 (B), 0.12 (C) (:func:`ntm_sigma`);
* turbulence scale ``Lambda_1 = 0.7 z_hub`` for ``z_hub < 60 m``, else 42 m;
* Kaimal spectrum (one-sided, Hz), integral scale ``L_1 = 8.1 Lambda_1``::

      S_1(f) = 4 sigma_1^2 (L_1 / V) / (1 + 6 f L_1 / V)^(5/3)

  which integrates to ``sigma_1^2`` over ``0 < f < inf`` (:func:`kaimal_spectrum`);
* IEC exponential coherence between two points a distance ``r`` apart,
  coherence scale ``L_c = 8.1 Lambda_1``::

      Coh(r, f) = exp(-12 sqrt((f r / V)^2 + (0.12 r / L_c)^2))

Rotor-effective wind (derivation)
---------------------------------
The rotor sees the disc average ``v(t) = (1/A) int_A u(x, t) dA`` of the
longitudinal wind ``u``.  With a homogeneous field of point spectrum ``S_1``
and (real, zero-phase) coherence ``Coh``, the cross-spectrum of two points
is ``S_1(f) Coh(|x - x'|, f)``, so the spectrum of the average is::

      S_rotor(f) = S_1(f) chi(f),
      chi(f) = (1/A^2) int_A int_A Coh(|x - x'|, f) dA dA'
             = E[Coh(r, f)]   over two independent uniform points of the disc.

The distance ``r`` between two uniform points of a disc of radius ``R`` has
the density (the disc's "chord-length" / disc line picking law)::

      p(r) = (4 r / (pi R^2)) [acos(r / 2R) - (r / 2R) sqrt(1 - (r / 2R)^2)],  0 <= r <= 2R,

so ``chi(f) = int_0^2R Coh(r, f) p(r) dr``, a one-dimensional integral
evaluated by composite Gauss-Legendre quadrature refined towards r = 0
(:func:`rotor_averaging_filter`).
The variance ratio ``(sigma_rotor / sigma_1)^2 = int S_1 chi df / sigma_1^2``
(:func:`rotor_averaging_factor`).  Writing ``n = f L_1 / V`` shows that
both ``S_1 df / sigma_1^2`` and ``Coh`` depend on ``n`` and ``r / L_1`` only,
so the factor depends on ``R / L_1`` alone, not on the mean speed; for the
DTU 10 MW (R = 89.15 m, L_1 = 340.2 m) it is 0.624 (the reference notes
quote about 0.62).  ``chi(0) = E[exp(-1.44 r / L_c)] < 1``: the IEC model's
coherence does not reach 1 at zero frequency, so even the slowest
fluctuations are partly averaged out.

Synthesis
---------
:func:`generate` builds an ``N``-sample series (``N`` odd, spacing ``dt``,
period ``T = N dt >= duration``) as a sum of cosines at ``f_k = k / T``,
``k = 1 .. (N - 1) / 2``, by one inverse real FFT::

      u(t) = V + sum_k sqrt(2 s_k) cos(2 pi f_k t + theta_k)

with independent uniform phases ``theta_k`` (random phases, deterministic
amplitudes, as TurbSim does) and bin variances ``s_k = S(f_k) / T``, the
first bin integrating the spectrum over ``0 < f < 1.5 / T`` so the content
below the lowest resolved frequency is kept.  The amplitudes are then scaled
by one common factor so that the series' variance equals the target
``sigma^2 = int_0^inf S df`` exactly (the correction is the spectrum beyond
the Nyquist frequency ``f_N`` plus the midpoint-rule error: 0.13 % in
variance for the DTU 10 MW rotor-effective wind at ``dt = 0.05 s``; for a hub
point the Kaimal variance above ``f_N`` is ``(1 + 6 f_N L_1 / V)^(-2/3)`` of
the total, 0.9 % at 16 m/s and ``dt = 0.05 s``).  The phases come from
``numpy.random.Generator(PCG64(SeedSequence([seed, round(1000 V)])))``, so a
series is a deterministic function of (mean speed, seed, duration, dt): the
same seed at another mean speed gives independent phases, and a smaller
``dt`` only adds high-frequency bins (the first phases are shared).

Files
-----
* :func:`read_csv`: a hub-height series with a header row; the time column
  is the first whose name starts with ``time``, the speed column the first
  named ``wind``/``wind_speed``/``speed``/``hub_wind_speed``/``v`` (units
  in brackets allowed, as :mod:`discon_py.sim.simulator` writes them) or, failing
  that, the second column.
* :func:`read_uniform_wind`: OpenFAST InflowWind uniform wind text files
  (``.wnd``, ``.hh``): ``!`` comment lines, columns time, horizontal speed,
  direction (deg), vertical speed, horizontal shear, power-law exponent,
  linear vertical shear, gust speed; the horizontal speed plus the gust
  speed, projected on the rotor axis of a turbine facing 0 deg
  (``V cos(direction)``), is the rotor wind.
* :func:`read_turbsim` reduces a TurbSim full-field ``.bts`` file (what OpenFAST's
  InflowWind reads) to its rotor-effective wind;
* :func:`read_wind_file` dispatches on the suffix.

Vertical shear
--------------
A series also carries the wind's vertical shear across the disc at each time, ``vertical_shear`` =
``s_z`` [1/s]: the slope ``b`` of the plane ``u = a + b z + c y`` fitted by least squares, over the
disc's area, to the wind (``z`` up and ``y`` lateral from the hub), which sets the rotor's tilt
moment (:mod:`discon_py.plant.rotor_aerodynamics`).  :func:`read_turbsim` fits it to the field's grid points inside
the disc at each time (:func:`disc_shear`); :func:`for_turbine` and :func:`power_law_shear` to the power-law
profile ``u = V (z / z_hub)^alpha`` with IEC 61400-3-1's normal wind profile offshore, alpha = 0.14
(:data:`NORMAL_SHEAR_EXPONENT`, TurbSim's ``PLExp`` in :mod:`discon_py.openfast.turbsim`): a little
more than the hub's ``alpha V / z_hub`` (the profile's curvature over the disc; 11 % more for the IEA
15 MW's 120 m radius at a 150 m hub); a steady wind, a CSV or a uniform wind file has none (0).

API
---
``WindSeries(time, speed)`` holds a strictly increasing time vector (s) and
the speed (m/s); ``series(t)`` interpolates linearly (ends held);
``series.mean_speed`` / ``.seed`` / ``.description`` describe the origin.
"""
from __future__ import annotations

import csv
import functools
import math
import os
import re
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Callable

import numpy as np

from ..errors import ParameterError, read_text

#: IEC 61400-3-1's normal wind profile offshore: the power-law shear exponent
NORMAL_SHEAR_EXPONENT = 0.14

#: IEC 61400-1 reference turbulence intensity I_ref per turbulence class
REFERENCE_INTENSITY = {"A+": 0.18, "A": 0.16, "B": 0.14, "C": 0.12}



# ----------------------------------------------------------------- the model
def ntm_sigma(mean_speed: float, turbulence_class: str = "B") -> float:
    """IEC NTM hub-height longitudinal standard deviation sigma_1 (m/s)."""
    try:
        i_ref = REFERENCE_INTENSITY[turbulence_class]
    except KeyError:
        raise ValueError(f"turbulence class must be one of {', '.join(REFERENCE_INTENSITY)}, "
                         f"found {turbulence_class!r}") from None
    return i_ref * (0.75 * mean_speed + 5.6)


def turbulence_scale(hub_height: float) -> float:
    """IEC longitudinal turbulence scale parameter Lambda_1 (m)."""
    return 0.7 * hub_height if hub_height < 60.0 else 42.0


def kaimal_length_scale(hub_height: float) -> float:
    """Kaimal integral scale L_1 = 8.1 Lambda_1 (m); also the coherence scale L_c."""
    return 8.1 * turbulence_scale(hub_height)


def kaimal_spectrum(f, mean_speed: float, sigma: float, length_scale: float):
    """One-sided Kaimal spectrum S_1(f) in (m/s)^2/Hz."""
    f = np.asarray(f, dtype=float)
    tl = length_scale / mean_speed
    return 4.0 * sigma ** 2 * tl / (1.0 + 6.0 * f * tl) ** (5.0 / 3.0)


def coherence(r, f, mean_speed: float, coherence_scale: float):
    """IEC exponential coherence of the longitudinal component."""
    r = np.asarray(r, dtype=float)
    f = np.asarray(f, dtype=float)
    return np.exp(-12.0 * np.sqrt((f * r / mean_speed) ** 2 + (0.12 * r / coherence_scale) ** 2))


def disc_distance_density(r, rotor_radius: float):
    """Density of the distance between two independent uniform points of a disc."""
    r = np.asarray(r, dtype=float)
    x = np.clip(r / (2.0 * rotor_radius), 0.0, 1.0)
    p = 4.0 * r / (math.pi * rotor_radius ** 2) * (np.arccos(x) - x * np.sqrt(1.0 - x * x))
    return np.where((r >= 0.0) & (r <= 2.0 * rotor_radius), p, 0.0)


@functools.lru_cache(maxsize=8)
def _distance_quadrature(rotor_radius: float) -> tuple[np.ndarray, np.ndarray]:
    """Nodes r_j and weights w_j p(r_j) with sum_j w_j g(r_j) ~ E[g(r)].

    Composite Gauss-Legendre (16 nodes per piece) on pieces that shrink
    geometrically towards r = 0, where the coherence of the small eddies
    lives at high frequency."""
    x, w = np.polynomial.legendre.leggauss(16)
    edges = rotor_radius * np.array([0.0, 1e-4, 1e-3, 0.01, 0.03, 0.1, 0.3, 1.0, 2.0])
    nodes, weights = [], []
    for a, b in zip(edges[:-1], edges[1:]):
        nodes.append(0.5 * (b - a) * (x + 1.0) + a)
        weights.append(0.5 * (b - a) * w)
    r = np.concatenate(nodes)
    weights = np.concatenate(weights) * disc_distance_density(r, rotor_radius)
    weights /= weights.sum()  # exact normalisation (the density integrates to 1)
    return r, weights


def rotor_averaging_filter(f, mean_speed: float, rotor_radius: float, coherence_scale: float):
    """chi(f) = E[Coh(r, f)] over the rotor disc: S_rotor = S_1 chi (see the module docstring)."""
    f = np.atleast_1d(np.asarray(f, dtype=float))
    r, w = _distance_quadrature(float(rotor_radius))
    out = np.empty(f.shape)
    flat_f, flat_out = f.reshape(-1), out.reshape(-1)
    chunk = 4096
    for i in range(0, flat_f.size, chunk):
        fc = flat_f[i:i + chunk]
        flat_out[i:i + chunk] = coherence(r[None, :], fc[:, None], mean_speed, coherence_scale) @ w
    return out


@functools.lru_cache(maxsize=64)
def _chi_table(radius_over_scale: float) -> tuple[np.ndarray, np.ndarray]:
    """chi as a function of the reduced frequency n = f L / V, on a log grid.

    chi depends on f r / V = n (r / L) and r / L only, so one table per R / L
    serves every mean speed; it is smooth in log n and interpolated there.
    """
    n = np.logspace(-7.0, 4.0, 2201)
    chi = rotor_averaging_filter(n, 1.0, radius_over_scale, 1.0)
    return np.log(n), chi


def _chi_interp(f, mean_speed, rotor_radius, length_scale):
    logn, chi = _chi_table(round(rotor_radius / length_scale, 12))
    n = np.asarray(f, dtype=float) * length_scale / mean_speed
    with np.errstate(divide="ignore"):
        ln = np.log(np.maximum(n, 1e-300))
    return np.interp(ln, logn, chi, left=chi[0], right=chi[-1])


@functools.lru_cache(maxsize=64)
def _factor_reduced(radius_over_scale: float) -> float:
    # int_0^inf 4 (1 + 6 n)^(-5/3) chi(n) dn on a log grid in n (sigma = 1, L/V = 1)
    logn, chi = _chi_table(radius_over_scale)
    n = np.exp(logn)
    integrand = 4.0 * (1.0 + 6.0 * n) ** (-5.0 / 3.0) * chi * n  # d n = n d(log n)
    head = 4.0 * chi[0] * n[0]  # 0 < n < n_min, spectrum and chi flat there
    tail_n = n[-1]
    tail = 4.0 / 6.0 ** (5.0 / 3.0) * chi[-1] * 1.5 * tail_n ** (-2.0 / 3.0)  # power-law tail
    return float(np.sqrt(head + np.trapezoid(integrand, logn) + tail))


def rotor_averaging_factor(rotor_radius: float, hub_height: float) -> float:
    """sigma_rotor / sigma_1 for the IEC Kaimal spectrum and exponential coherence.

    Independent of the mean speed (see the module docstring); 0.624 for the
    DTU 10 MW rotor (R = 89.15 m, z_hub = 119 m).
    """
    if rotor_radius <= 0.0:
        return 1.0
    return _factor_reduced(round(rotor_radius / kaimal_length_scale(hub_height), 12))


def rotor_effective_spectrum(f, mean_speed: float, turbulence_class: str, rotor_radius: float,
                             hub_height: float):
    """S_rotor(f) = S_1(f) chi(f) in (m/s)^2/Hz (rotor_radius 0: the hub point S_1)."""
    length = kaimal_length_scale(hub_height)
    s1 = kaimal_spectrum(f, mean_speed, ntm_sigma(mean_speed, turbulence_class), length)
    if rotor_radius <= 0.0:
        return s1
    return s1 * _chi_interp(f, mean_speed, rotor_radius, length)


# ------------------------------------------------------------- the series
@dataclass(frozen=True)
class WindSeries:
    """A wind speed time series: ``time`` (s, strictly increasing) and ``speed`` (m/s).

    ``series(t)`` interpolates linearly and holds the end values outside the
    record.  ``mean_speed`` and ``seed`` record the origin of a synthetic
    series (``seed`` is None for a file or a steady wind).
    """

    time: np.ndarray
    speed: np.ndarray
    mean_speed: float = float("nan")
    seed: int | None = None
    description: str = ""
    sigma_target: float = float("nan")
    meta: dict = field(default_factory=dict, compare=False)
    #: s_z [1/s] at each time (module docstring, "Vertical shear"); a number for a constant shear
    vertical_shear: np.ndarray | float = field(default=0.0, compare=False)

    def __post_init__(self):
        t = np.ascontiguousarray(self.time, dtype=np.float64)
        v = np.ascontiguousarray(self.speed, dtype=np.float64)
        if t.ndim != 1 or t.shape != v.shape or t.size < 2:
            raise ValueError("WindSeries needs two 1-D arrays of the same length (at least 2 samples)")
        if not (np.all(np.isfinite(t)) and np.all(np.isfinite(v))):
            raise ValueError("WindSeries time and speed must be finite")
        if np.any(np.diff(t) <= 0.0):
            raise ValueError("WindSeries time must be strictly increasing")
        object.__setattr__(self, "time", t)
        object.__setattr__(self, "speed", v)
        if not math.isfinite(self.mean_speed):
            object.__setattr__(self, "mean_speed", float(np.mean(v)))
        try:
            given = np.asarray(self.vertical_shear, dtype=np.float64)
        except (TypeError, ValueError):
            raise ValueError(f"WindSeries vertical_shear must be numbers [1/s], found {self.vertical_shear!r:.80}") from None
        try:
            shear = np.ascontiguousarray(np.broadcast_to(given, t.shape))
        except ValueError:
            raise ValueError(f"WindSeries vertical_shear must be a number or one value per time "
                             f"({t.size}), found shape {given.shape}") from None
        if not np.all(np.isfinite(shear)):
            raise ValueError("WindSeries vertical_shear must be finite")
        object.__setattr__(self, "vertical_shear", shear)

    def __call__(self, t):
        return np.interp(t, self.time, self.speed)

    @property
    def duration(self) -> float:
        return float(self.time[-1] - self.time[0])

    @property
    def dt(self) -> float:
        """Mean sample spacing (s)."""
        return self.duration / (self.time.size - 1)


def _disc_plane(y, z, rotor_radius: float) -> tuple[np.ndarray, np.ndarray]:
    """(the points inside the disc, the design matrix [1, z, y] of the plane over them) for points
    ``(y, z)`` of one shape (m from the hub)."""
    inside = y ** 2 + z ** 2 <= rotor_radius ** 2
    if np.count_nonzero(inside) < 3:
        raise ValueError(f"a vertical shear needs 3 or more points inside the disc of radius {rotor_radius:g} m")
    return inside, np.column_stack([np.ones(np.count_nonzero(inside)), z[inside], y[inside]])


def disc_shear(y, z, u, rotor_radius: float) -> float:
    """s_z [1/s]: the slope in ``z`` of the plane ``a + b z + c y`` fitted by least squares to the
    samples ``u`` at the points ``(y, z)`` (m from the hub; arrays of one shape) inside the disc of
    radius ``rotor_radius``, each standing for an equal area (module docstring, "Vertical shear")."""
    y, z, u = (np.asarray(a, dtype=float).ravel() for a in np.broadcast_arrays(y, z, u))
    inside, design = _disc_plane(y, z, rotor_radius)
    return float(np.linalg.lstsq(design, u[inside], rcond=None)[0][1])


def disc_shear_series(y, z, u, rotor_radius: float) -> np.ndarray:
    """:func:`disc_shear` at each time of a field ``u`` shaped (time, y, z) on the grid ``y``, ``z``
    (m from the hub), in one least-squares solve."""
    y_grid, z_grid = np.meshgrid(np.asarray(y, float), np.asarray(z, float), indexing="ij")
    inside, design = _disc_plane(y_grid, z_grid, rotor_radius)
    samples = np.asarray(u, float)[:, inside]  # (time, points)
    return np.ascontiguousarray(np.linalg.lstsq(design, samples.T, rcond=None)[0][1])


def power_law_shear(hub_speed: float, hub_height: float, exponent: float, rotor_radius: float) -> float:
    """:func:`disc_shear` of the profile ``u(z) = hub_speed ((hub_height + z) / hub_height)^exponent``
    over the disc.  A profile of z alone is even in y and the disc symmetric, so the plane's slope is
    ``int z u dA / int z^2 dA`` with ``dA = 2 sqrt(R^2 - z^2) dz``: Gauss-Chebyshev quadrature of the
    second kind in z / R (64 nodes, exact for polynomials of degree up to 127)."""
    if not (hub_height > rotor_radius > 0.0):
        raise ValueError(f"the disc (radius {rotor_radius!r} m) must lie above the ground (hub {hub_height!r} m)")
    x, w = _CHEBYSHEV_U_NODES
    z = rotor_radius * x
    u = hub_speed * ((hub_height + z) / hub_height) ** exponent
    return float(np.sum(w * x * u) / (rotor_radius * np.sum(w * x * x)))


def _chebyshev_u_nodes(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Nodes and weights of int_{-1}^{1} f(x) sqrt(1 - x^2) dx = sum w_k f(x_k)."""
    k = np.arange(1, n + 1)
    theta = k * math.pi / (n + 1)
    return np.cos(theta), math.pi / (n + 1) * np.sin(theta) ** 2


_CHEBYSHEV_U_NODES = _chebyshev_u_nodes(64)


def steady(speed: float, duration: float = 1.0e6) -> WindSeries:
    """A constant wind."""
    return WindSeries(np.array([0.0, float(duration)]), np.array([float(speed), float(speed)]),
                      mean_speed=float(speed), description=f"steady {speed:g} m/s")


def seed_sequence(mean_speed: float, seed: int) -> np.random.SeedSequence:
    """The seed sequence of a (mean speed, seed) case: mixes the speed in mm/s."""
    if int(seed) != seed or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, found {seed!r}")
    return np.random.SeedSequence([int(seed), int(round(1000.0 * float(mean_speed)))])


def generate(mean_speed: float, seed: int, duration: float, dt: float = 0.05, turbulence_class: str = "B",
             rotor_radius: float = 0.0, hub_height: float = 90.0) -> WindSeries:
    """Synthesise an NTM turbulent series (see the module docstring).

    ``rotor_radius > 0`` gives the rotor-effective wind (Kaimal times the
    rotor-averaging filter chi); ``rotor_radius = 0`` the hub-point wind.
    The series covers ``0 <= t <= duration`` (at least) with spacing ``dt``.
    """
    if not (mean_speed > 0.0 and math.isfinite(mean_speed)):
        raise ValueError(f"mean wind speed must be positive, found {mean_speed!r}")
    if not (duration > 0.0 and dt > 0.0):
        raise ValueError("duration and dt must be positive")
    n = int(math.ceil(duration / dt - 1e-9)) + 1
    if n % 2 == 0:
        n += 1
    n = max(n, 3)
    period = n * dt
    k_max = (n - 1) // 2
    df = 1.0 / period
    f = df * np.arange(1, k_max + 1)
    sigma_1 = ntm_sigma(mean_speed, turbulence_class)
    factor = rotor_averaging_factor(rotor_radius, hub_height)
    sigma = sigma_1 * factor

    def spectrum(x):
        return rotor_effective_spectrum(x, mean_speed, turbulence_class, rotor_radius, hub_height)

    variance = spectrum(f) * df
    # first bin: 0 < f < 1.5 df (Gauss-Legendre, 16 nodes)
    xg, wg = np.polynomial.legendre.leggauss(16)
    fb = 0.75 * df * (xg + 1.0)
    variance[0] = float(np.sum(0.75 * df * wg * spectrum(fb)))
    scale = sigma ** 2 / float(variance.sum())
    amplitude = np.sqrt(2.0 * variance * scale)
    rng = np.random.Generator(np.random.PCG64(seed_sequence(mean_speed, seed)))
    phase = rng.uniform(0.0, 2.0 * math.pi, k_max)
    spectrum_coeffs = np.zeros(k_max + 1, dtype=np.complex128)
    spectrum_coeffs[0] = n * mean_speed
    spectrum_coeffs[1:] = 0.5 * n * amplitude * np.exp(1j * phase)
    u = np.fft.irfft(spectrum_coeffs, n=n)
    t = dt * np.arange(n)
    kind = "rotor-effective" if rotor_radius > 0.0 else "hub-point"
    return WindSeries(t, u, mean_speed=float(mean_speed), seed=int(seed), sigma_target=sigma,
                      description=f"IEC NTM class {turbulence_class}, Kaimal, {kind}, "
                                  f"V = {mean_speed:g} m/s, seed {seed}",
                      meta={"turbulence_class": turbulence_class, "rotor_radius": float(rotor_radius),
                            "hub_height": float(hub_height), "sigma_1": sigma_1,
                            "rotor_averaging_factor": factor, "variance_scale": scale, "dt": dt})


def for_turbine(params, mean_speed: float, seed: int, duration: float, dt: float = 0.05,
                turbulence_class: str = "B", rotor_averaged: bool = True) -> WindSeries:
    """:func:`generate` with the rotor radius and hub height of a ParameterSet, and the vertical shear
    of the normal wind profile (:func:`power_law_shear`, :data:`NORMAL_SHEAR_EXPONENT`)."""
    v = params.values if hasattr(params, "values") else params
    series = generate(mean_speed, seed, duration, dt, turbulence_class,
                      rotor_radius=float(v["rotor_radius"]) if rotor_averaged else 0.0,
                      hub_height=float(v["hub_height"]))
    shear = power_law_shear(mean_speed, float(v["hub_height"]), NORMAL_SHEAR_EXPONENT, float(v["rotor_radius"]))
    return replace(series, vertical_shear=shear)


# ---------------------------------------------------------------- readers
_SPEED_NAMES = ("wind", "wind_speed", "speed", "hub_wind_speed", "v", "windspeed", "horizontal_speed")


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _bare(name: str) -> str:
    return re.sub(r"\s*[\[(].*$", "", name.strip()).strip().lower().replace(" ", "_")


def _series_from_rows(rows, source, columns, first_line):
    if len(rows) < 2:
        raise ParameterError(source, "<data>", "at least two data rows", f"{len(rows)} rows")
    t = np.array([r[0] for r in rows])
    v = np.array([r[1] for r in rows])
    for i in range(1, t.size):
        if not t[i] > t[i - 1]:
            raise ParameterError(source, f"line {first_line[i]}, column {columns[0]}",
                                 f"strictly increasing time (> {float(t[i - 1])!r})", float(t[i]))
    for i in range(v.size):
        if v[i] < 0.0:
            raise ParameterError(source, f"line {first_line[i]}, column {columns[1]}",
                                 "a wind speed >= 0", float(v[i]))
    return t, v


def read_csv(path: str | os.PathLike) -> WindSeries:
    """Read a hub-height wind series from a CSV file with a header row (see the module docstring)."""
    path = Path(path)
    source = str(path)
    text = read_text(path, "wind series file")
    lines = [(i, line) for i, line in enumerate(text.splitlines(), 1)
             if line.strip() and not line.lstrip().startswith("#")]
    if not lines:
        raise ParameterError(source, "<header>", "a header row naming the columns", "an empty file")
    header = next(csv.reader([lines[0][1]]))
    names = [_bare(h) for h in header]
    if len(names) < 2:
        raise ParameterError(source, f"line {lines[0][0]}", "at least two comma-separated columns (time, wind)",
                             lines[0][1][:60])
    if _is_number(header[0]):
        raise ParameterError(source, f"line {lines[0][0]}", "a header row naming the columns (time, wind speed)",
                             lines[0][1][:60])
    it = next((i for i, n in enumerate(names) if n.startswith("time")), None)
    if it is None:
        raise ParameterError(source, "<header>", "a column whose name starts with 'time'", header)
    iv = next((i for i, n in enumerate(names) if n in _SPEED_NAMES and i != it), None)
    if iv is None:
        iv = 1 if it != 1 else 0
    rows, line_of = [], []
    for lineno, line in lines[1:]:
        cells = next(csv.reader([line]))
        if len(cells) <= max(it, iv):
            raise ParameterError(source, f"line {lineno}", f"at least {max(it, iv) + 1} columns", line[:60])
        vals = []
        for j in (it, iv):
            try:
                x = float(cells[j])
            except ValueError:
                raise ParameterError(source, f"line {lineno}, column {header[j].strip()}", "a number",
                                     cells[j].strip()) from None
            if not math.isfinite(x):
                raise ParameterError(source, f"line {lineno}, column {header[j].strip()}", "a finite number",
                                     cells[j].strip())
            vals.append(x)
        rows.append(vals)
        line_of.append(lineno)
    t, v = _series_from_rows(rows, source, (header[it].strip(), header[iv].strip()), line_of)
    return WindSeries(t, v, description=f"hub-height series from {path.name}")


def read_uniform_wind(path: str | os.PathLike, project_direction: bool = True) -> WindSeries:
    """Read an OpenFAST uniform wind file (``.wnd`` / ``.hh``; see the module docstring)."""
    path = Path(path)
    source = str(path)
    text = read_text(path, "uniform wind file")
    rows, line_of, direction = [], [], []
    for lineno, line in enumerate(text.splitlines(), 1):
        s = line.strip()
        if not s or s.startswith("!"):
            continue
        tokens = s.replace(",", " ").split()
        try:
            vals = [float(x) for x in tokens]
        except ValueError:
            raise ParameterError(source, f"line {lineno}", "numbers (time, speed, direction, ...) or a '!' comment",
                                 s[:60]) from None
        if len(vals) < 2:
            raise ParameterError(source, f"line {lineno}", "at least 2 columns (time, horizontal speed)", s[:60])
        if not all(math.isfinite(x) for x in vals):
            raise ParameterError(source, f"line {lineno}", "finite numbers", s[:60])
        gust = vals[7] if len(vals) >= 8 else 0.0
        d = math.radians(vals[2]) if len(vals) >= 3 else 0.0
        speed = vals[1] + gust
        if project_direction:
            speed *= math.cos(d)
        rows.append([vals[0], speed])
        line_of.append(lineno)
        direction.append(d)
    if len(rows) == 1:  # a single line means a steady wind
        rows.append([rows[0][0] + 1.0e6, rows[0][1]])
        line_of.append(line_of[0])
        direction.append(direction[0])
    t, v = _series_from_rows(rows, source, ("time", "horizontal speed"), line_of)
    return WindSeries(t, v, description=f"uniform wind file {path.name}",
                      meta={"direction": np.array(direction)})


#: how :func:`read_turbsim` reduces the disc to one speed
DISC_AVERAGES = ("equivalent", "mean")


#: radial stations per blade of the rotationally sampled reduction (:func:`read_turbsim`)
BLADE_STATIONS = 24


def _blade_samples(u, y, z, t, z_hub, rotor_radius, rotor_speed, blade_count, azimuth, path):
    """u at ``BLADE_STATIONS`` radial stations on each blade at each time: (nt, blade_count * stations),
    with the weights r_j of the disc's area (bilinear in the grid, as InflowWind interpolates)."""
    stations = (np.arange(BLADE_STATIONS) + 0.5) * rotor_radius / BLADE_STATIONS
    psi = (azimuth + rotor_speed * t[:, None, None]
           + 2.0 * math.pi * np.arange(blade_count)[None, :, None] / blade_count)
    # azimuth 0: blade 1 up; positive rotation clockwise seen from upwind (OpenFAST's)
    py = np.broadcast_to(stations * np.sin(psi), (t.size, blade_count, stations.size)).reshape(t.size, -1)
    pz = np.broadcast_to(z_hub + stations * np.cos(psi), (t.size, blade_count, stations.size)).reshape(t.size, -1)
    if y[0] > -rotor_radius or y[-1] < rotor_radius or z[0] > z_hub - rotor_radius or z[-1] < z_hub + rotor_radius:
        raise ParameterError(str(path), "wind file", f"a grid covering the rotor (radius {rotor_radius:g} m at "
                             f"{z_hub:g} m) to sample the blades", f"a grid y {y[0]:g}..{y[-1]:g} m, z {z[0]:g}..{z[-1]:g} m")
    iy = np.clip(np.searchsorted(y, py, side="right") - 1, 0, y.size - 2)
    iz = np.clip(np.searchsorted(z, pz, side="right") - 1, 0, z.size - 2)
    fy = (py - y[iy]) / (y[iy + 1] - y[iy])
    fz = (pz - z[iz]) / (z[iz + 1] - z[iz])
    k = np.arange(t.size)[:, None]
    samples = ((1.0 - fy) * (1.0 - fz) * u[k, iy, iz] + fy * (1.0 - fz) * u[k, iy + 1, iz]
               + (1.0 - fy) * fz * u[k, iy, iz + 1] + fy * fz * u[k, iy + 1, iz + 1])
    weights = np.tile(stations, blade_count)
    return samples, weights / weights.sum()


def read_turbsim(path: str | os.PathLike, rotor_radius: float, hub_height: float | None = None,
                 average: str = "equivalent", rotor_speed: float | Callable[[float], float] | None = None,
                 blade_count: int = 3, azimuth: float = 0.0) -> WindSeries:
    """The rotor-effective wind of a TurbSim full-field file (``.bts``) over the grid points inside the
    rotor disc of radius ``rotor_radius`` centred at ``(y = 0, z = hub_height)`` (the file's reference
    height when None), at each time: with ``average="equivalent"`` (the default) the rotor-equivalent
    wind speed ``v(t) = ((1/A) int_A u^3 dA)^(1/3)`` (IEC 61400-12-1's REWS, the speed of a uniform wind
    with the disc's kinetic-energy flux: the rotor's power follows it, and in shear it is above the
    plain mean); with ``"mean"`` the disc average ``(1/A) int_A u dA`` of the module docstring.  The time axis is OpenFAST's: InflowWind starts a
    non-periodic full field half its grid width upstream, so the plane of file time t reaches the
    rotor at ``t - (W / 2) / U`` (W the grid width, U the mean speed; Taylor's frozen turbulence), and
    the samples before time 0 are dropped (measured: OpenFAST's hub wind equals the file's hub point
    10 s later for a 280 m grid at 14 m/s).  Read with openfast-io's reader (the ``openfast``
    extra).

    With ``rotor_speed`` [rad/s], the rotationally sampled reduction instead: the same average (u^3
    or u, area-weighted) over :data:`BLADE_STATIONS` stations on each of ``blade_count`` blades,
    interpolated bilinearly in the grid at the blades' azimuths ``azimuth + rotor_speed t + 2 pi b /
    blade_count`` at each time.  Three blades sweeping the field's eddies load the rotor at 3P and
    its multiples, which the disc average leaves out (a rotor speed held at that value: the blades'
    phase drifts from a real rotor's, their spectrum does not).  ``rotor_speed`` may also be a function
    of the field's mean speed (its ``uRef``) giving that rotor speed, so that a caller that needs the
    mean to choose the speed reads the file once.  The series' ``vertical_shear`` is
    :func:`disc_shear_series` of the grid points inside the disc at each time."""
    try:
        from openfast_io.turbsim_file import TurbSimFile
    except ImportError:
        raise ParameterError(str(path), "wind file", "openfast-io to read a TurbSim .bts file "
                             "(pip install 'discon_py[openfast]')", "it is not installed") from None
    if not (math.isfinite(rotor_radius) and rotor_radius > 0.0):
        raise ValueError(f"rotor_radius must be finite and > 0, got {rotor_radius!r}")
    try:
        field = TurbSimFile(str(path))
    except (OSError, ValueError, Exception) as e:  # the reader raises plain Exceptions on bad files
        raise ParameterError(str(path), "wind file", "a TurbSim full-field (.bts) file", f"{type(e).__name__}: {e}") \
            from None
    z_hub = float(field["zRef"]) if hub_height is None else float(hub_height)
    y, z = np.asarray(field["y"], dtype=float), np.asarray(field["z"], dtype=float)
    inside = (y[:, None] ** 2 + (z[None, :] - z_hub) ** 2) <= rotor_radius ** 2
    if not inside.any():
        raise ParameterError(str(path), "wind file", f"grid points inside the rotor disc (radius {rotor_radius:g} m "
                             f"at {z_hub:g} m)", f"a grid y {y[0]:g}..{y[-1]:g} m, z {z[0]:g}..{z[-1]:g} m")
    if average not in DISC_AVERAGES:
        raise ValueError(f"average must be one of {DISC_AVERAGES}, got {average!r}")
    u = np.asarray(field["u"][0], dtype=float)  # (nt, ny, nz)
    # InflowWind advects a (non-periodic) full field so that its plane at file time t reaches the
    # rotor at t - (half the grid width) / (mean speed): shift to the rotor's time, drop t < 0
    lead = 0.5 * (y[-1] - y[0]) / float(field["uRef"]) if float(field["uRef"]) > 0.0 else 0.0
    t = np.asarray(field["t"], dtype=float) - lead
    keep = t >= -1e-9
    t, u = np.maximum(t[keep], 0.0), u[keep]
    kind = "rotor-equivalent" if average == "equivalent" else "disc"
    if rotor_speed is None:
        disc = u[:, inside]
        speed = np.cbrt(np.mean(disc ** 3, axis=1)) if average == "equivalent" else disc.mean(axis=1)
        description = f"TurbSim {Path(path).name}: {kind} average over {int(inside.sum())} grid points"
    else:
        if callable(rotor_speed):
            rotor_speed = rotor_speed(float(field["uRef"]))
        if not (math.isfinite(rotor_speed) and rotor_speed >= 0.0):
            raise ValueError(f"rotor_speed must be finite and >= 0, got {rotor_speed!r}")
        if int(blade_count) < 1:
            raise ValueError(f"blade_count must be >= 1, got {blade_count!r}")
        samples, weights = _blade_samples(u, y, z, t, z_hub, rotor_radius, float(rotor_speed), int(blade_count),
                                          float(azimuth), path)
        speed = np.cbrt((samples ** 3) @ weights) if average == "equivalent" else samples @ weights
        description = (f"TurbSim {Path(path).name}: {kind} average over {int(blade_count)} blades sampled at "
                       f"{rotor_speed * 30.0 / math.pi:.4g} rpm")
    shear = disc_shear_series(y, z - z_hub, u, rotor_radius)
    return WindSeries(t, speed, mean_speed=float(field["uRef"]), description=description,
                      meta={"grid_points": int(inside.sum()), "hub_height": z_hub,
                            "rotor_speed": None if rotor_speed is None else float(rotor_speed)},
                      vertical_shear=shear)


def read_wind_file(path: str | os.PathLike, rotor_radius: float | None = None,
                   hub_height: float | None = None,
                   rotor_speed: float | Callable[[float], float] | None = None) -> WindSeries:
    """Read ``.csv`` with :func:`read_csv`, ``.bts`` with :func:`read_turbsim` (which needs the rotor
    radius; sampled by the blades at ``rotor_speed`` when given), anything else (``.wnd``, ``.hh``)
    with :func:`read_uniform_wind`."""
    suffix = Path(path).suffix.lower()
    if suffix == ".csv":
        return read_csv(path)
    if suffix == ".bts":
        if rotor_radius is None:
            raise ValueError(f"{path}: a TurbSim .bts file is reduced to the rotor-effective wind: give the rotor radius")
        return read_turbsim(path, rotor_radius, hub_height, rotor_speed=rotor_speed)
    return read_uniform_wind(path)
