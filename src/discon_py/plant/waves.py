"""First-order wave excitation of the platform for the built-in simulator: a sea state's surge
force and pitch moment as time series.

Model
-----
Linear (Airy) waves travelling downwind (+x, WAMIT heading 0 deg), the platform at its
undisplaced position (HydroDyn's ExctnDisp = 0).  The wave elevation at the platform's
reference point (0, 0) is a sum of harmonics ``eta(t) = Re sum_k A_k exp(i omega_k t)``; the
excitation of degree of freedom j is ``F_j(t) = Re sum_k X_j(omega_k) A_k exp(i omega_k t)``
with ``X_j`` the WAMIT first-order excitation per unit wave amplitude (the ``.3`` file,
dimensional ``X_j = rho g L^m Xbar_j``, m = 2 for forces and 3 for moments, L the WAMIT length
scale).  The plant's pitch degree of freedom turns about the pitch centre z_rc (hub height minus
thrust_lever), so the pitch moment is taken there: ``M_rc = M_y - z_rc F_x`` (WAMIT's moment is
about the reference point at still-water level).  Radiation is the platform parameters' constant
added mass and damping; heave, second-order (drift) loads and wave kinematics on the tower are
not modelled.

Sea states
----------
:func:`realise`: the JONSWAP spectrum of IEC 61400-3 (:func:`jonswap`; peak-shape factor from
Hs and Tp when 0, as OpenFAST's ``WavePkShp = DEFAULT``) on the frequency grid
``omega_k = k 2 pi / T`` of a record ``T`` at least the case's duration, with complex normal
amplitudes (OpenFAST's ``WaveNDAmp = TRUE``): ``A_k = sqrt(S(omega_k) d_omega) (n_1 + i n_2)``,
``n`` standard normal from a generator seeded by the case seed (a stream separate from the
wind's).  :func:`from_elevation`: the loads of a recorded elevation at (0, 0), e.g. OpenFAST's
``Wave1Elev``, by its discrete Fourier transform (the record is taken as periodic, so the loads are
wrong near its ends unless it is a whole period of the sea: OpenFAST's SeaState repeats every
``WaveTMax``; where a run outputs HydroDyn's own excitation, :func:`discon_py.openfast.validation.
openfast_waves` replays that instead).

The series are sampled uniformly (default 0.05 s) and read by the plant at the times it evaluates
its rates, the ends of each plant step (:mod:`discon_py.plant.integrator`, driven by
:mod:`discon_py.sim.simulator`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import ParameterError
from .frame import GRAVITY, pitch_centre_height

#: seeds the waves' generator together with the case seed (a stream apart from the wind's)
WAVE_STREAM = 0x57415645


@dataclass(frozen=True)
class ExcitationTable:
    """First-order excitation per unit wave amplitude at heading 0: ``surge`` [N/m] and
    ``pitch`` [N m/m, about the reference point at still-water level], complex, at the
    increasing frequencies ``omega`` [rad/s]."""

    omega: np.ndarray
    surge: np.ndarray
    pitch: np.ndarray
    source: str

    @classmethod
    def from_wamit(cls, path, length_scale: float = 1.0, water_density: float = 1025.0,
                   gravity: float = GRAVITY) -> "ExcitationTable":
        """Read a WAMIT ``.3`` file (columns PER [s], BETA [deg], I, Mod, Pha, Re, Im of the
        nondimensional excitation); rows of heading 0 and modes 1 (surge) and 5 (pitch), positive
        periods (WAMIT's 0 and -1 stand for the infinite- and zero-frequency limits)."""
        path = Path(path)
        try:
            rows = np.loadtxt(path, ndmin=2)
        except (OSError, ValueError) as e:
            raise ParameterError(str(path), "platform.wave_excitation_file",
                                 "a WAMIT .3 file (PER BETA I Mod Pha Re Im per row)", str(e)) from None
        if rows.shape[1] != 7:
            raise ParameterError(str(path), "platform.wave_excitation_file",
                                 "7 columns per row (PER BETA I Mod Pha Re Im)", f"{rows.shape[1]} columns")
        keep = (np.abs(rows[:, 1]) < 1e-6) & (rows[:, 0] > 0.0)
        by_mode = {}
        for mode in (1, 5):
            r = rows[keep & (rows[:, 2] == mode)]
            if r.size == 0:
                raise ParameterError(str(path), "platform.wave_excitation_file",
                                     f"rows of heading 0 deg for mode {mode}", "none")
            order = np.argsort(2.0 * np.pi / r[:, 0])
            by_mode[mode] = (2.0 * np.pi / r[order, 0], r[order, 5] + 1j * r[order, 6])
        omega = by_mode[1][0]
        if by_mode[5][0].shape != omega.shape or not np.allclose(by_mode[5][0], omega):
            raise ParameterError(str(path), "platform.wave_excitation_file",
                                 "the same periods for surge and pitch", "different periods")
        scale = water_density * gravity
        return cls(omega, scale * length_scale ** 2 * by_mode[1][1], scale * length_scale ** 3 * by_mode[5][1],
                   str(path))

    def at(self, omega: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(surge, pitch) excitation at ``omega``, linear in the real and imaginary parts, zero
        outside the table's frequencies."""
        omega = np.asarray(omega, dtype=float)
        inside = (omega >= self.omega[0]) & (omega <= self.omega[-1])

        def interp(values):
            out = np.interp(omega, self.omega, values.real) + 1j * np.interp(omega, self.omega, values.imag)
            return np.where(inside, out, 0.0)
        return interp(self.surge), interp(self.pitch)


def peak_shape(hs: float, tp: float) -> float:
    """IEC 61400-3 peak-shape factor gamma of the JONSWAP spectrum from Hs [m] and Tp [s]."""
    r = tp / math.sqrt(hs)
    if r <= 3.6:
        return 5.0
    if r >= 5.0:
        return 1.0
    return math.exp(5.75 - 1.15 * r)


def jonswap(omega, hs: float, tp: float, gamma: float = 0.0) -> np.ndarray:
    """One-sided JONSWAP spectral density S(omega) [m^2 s/rad] of IEC 61400-3 (gamma 0: :func:`peak_shape`)."""
    omega = np.asarray(omega, dtype=float)
    g = peak_shape(hs, tp) if gamma <= 0.0 else float(gamma)
    f = np.where(omega > 0.0, omega * tp / (2.0 * np.pi), np.inf)
    sigma = np.where(f <= 1.0, 0.07, 0.09)
    with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
        s = (5.0 / 32.0 / np.pi) * hs ** 2 * tp * f ** -5 * np.exp(-1.25 * f ** -4) * (1.0 - 0.287 * math.log(g)) \
            * g ** np.exp(-0.5 * ((f - 1.0) / sigma) ** 2)
    return np.where(np.isfinite(s), s, 0.0)


@dataclass
class WaveSeries:
    """Wave elevation at (0, 0) [m] and the excitation on the plant's degrees of freedom: surge
    force [N] and pitch moment about the pitch centre [N m], on the uniform ``time`` grid."""

    time: np.ndarray
    elevation: np.ndarray
    surge_force: np.ndarray
    pitch_moment: np.ndarray
    description: str
    seed: int | None = None

    @property
    def loads(self) -> np.ndarray:
        """(n, 2) contiguous array of (surge force, pitch moment) for the plant's kernels."""
        return np.ascontiguousarray(np.column_stack([self.surge_force, self.pitch_moment]))


def _loads(table: ExcitationTable, omega, amplitudes, n, dt, z_rc):
    """Elevation, surge force and pitch moment about z_rc of the harmonics ``amplitudes`` (complex,
    at ``omega`` = 2 pi k / (n dt), k = 0 .. n // 2) on n samples of dt."""
    surge, pitch = table.at(omega)
    pitch = pitch - z_rc * surge

    def series(spectrum):
        return np.fft.irfft(spectrum, n) * (n / 2.0)  # irfft divides by n; Re sum = half the two-sided sum
    # Re sum_k c_k exp(i w_k t) = (1/2) sum over +-k: irfft of c with the 1/n and the factor 2 undone
    return series(amplitudes), series(surge * amplitudes), series(pitch * amplitudes)


def realise(table: ExcitationTable, hs: float, tp: float, gamma: float, seed: int, duration: float,
            z_rc: float, dt: float = 0.05) -> WaveSeries:
    """A JONSWAP sea state (module docstring) over ``duration`` [s] sampled at ``dt``."""
    n = int(math.ceil((duration + dt) / dt))
    n += n % 2
    omega = 2.0 * np.pi * np.fft.rfftfreq(n, dt)
    d_omega = omega[1] - omega[0]
    rng = np.random.default_rng([int(seed), WAVE_STREAM])
    normal = rng.standard_normal((2, omega.size))
    amplitudes = np.sqrt(jonswap(omega, hs, tp, gamma) * d_omega) * (normal[0] + 1j * normal[1])
    amplitudes[0] = 0.0
    amplitudes[-1] = 0.0  # the Nyquist bin has no imaginary part: leave it out
    eta, fx, my = _loads(table, omega, amplitudes, n, dt, z_rc)
    time = np.arange(n) * dt
    return WaveSeries(time, eta, fx, my, f"JONSWAP Hs {hs:g} m, Tp {tp:g} s, gamma {gamma or peak_shape(hs, tp):g}, "
                      f"seed {seed}, heading 0 ({Path(table.source).name})", int(seed))


def from_elevation(table: ExcitationTable, time, elevation, z_rc: float, description: str = "") -> WaveSeries:
    """The loads of a recorded elevation at (0, 0) on a uniform time grid (module docstring: the record
    is taken as periodic, and the loads near its ends are wrong unless it is a whole period of the sea)."""
    time = np.asarray(time, dtype=float)
    eta = np.asarray(elevation, dtype=float)
    n = eta.size
    dt = float(time[1] - time[0])
    if n < 4 or not np.allclose(np.diff(time), dt, rtol=1e-6, atol=1e-9):
        raise ValueError("the wave elevation must be sampled uniformly (at least 4 samples)")
    omega = 2.0 * np.pi * np.fft.rfftfreq(n, dt)
    amplitudes = np.fft.rfft(eta - eta.mean()) / (n / 2.0)
    _, fx, my = _loads(table, omega, amplitudes, n, dt, z_rc)
    return WaveSeries(time, eta, fx, my, description or f"recorded elevation ({n} samples of {dt:g} s)")


def excitation_table(ps) -> ExcitationTable | None:
    """The parameter set's WAMIT table (platform.wave_excitation_file), or None."""
    if ps["wave_excitation_file"] is None:
        return None
    return ExcitationTable.from_wamit(ps.path_of("wave_excitation_file"), ps["wave_length_scale"],
                                      ps["water_density"])


def for_turbine(ps, seed: int, duration: float, dt: float = 0.05) -> WaveSeries | None:
    """The sea state of the parameter set (platform.wave_height, wave_peak_period,
    wave_peak_shape) for a case seed, or None in still water (wave_height 0)."""
    if ps["wave_height"] <= 0.0:
        return None
    table = excitation_table(ps)
    return realise(table, ps["wave_height"], ps["wave_peak_period"], ps["wave_peak_shape"], seed, duration,
                   pitch_centre_height(ps.values), dt)
