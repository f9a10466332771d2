"""Discrete linear filters on named state slots (Numba, no allocation).

Every filter is a biquad held in :data:`discon_py.law.state.BIQUAD_SIZE` consecutive
state slots starting at a named offset (``S.speed_lpf``...)::

    base+0..4  b0 b1 b2 a1 a2      coefficients
    base+5..8  x1 x2 y1 y2         memory

    y[k] = b0 x[k] + b1 x[k-1] + b2 x[k-2] - a1 y[k-1] - a2 y[k-2]

Continuous prototypes are discretised with the bilinear (Tustin) transform
s = K (1 - z^-1) / (1 + z^-1), K = 2 / dt, without pre-warping (as ROSCO
does), so the discrete response at frequency w equals the continuous one at
(2 / dt) tan(w dt / 2).  First-order prototypes get a first-order discrete
filter (no cancelled pole at z = -1).
"""
from __future__ import annotations

import numpy as np

from ..jit import per_step, per_step_inline

B0, B1, B2, A1, A2, X1, X2, Y1, Y2 = range(9)


@per_step_inline
def _set(state, base, b0, b1, b2, a1, a2):
    state[base + B0] = b0
    state[base + B1] = b1
    state[base + B2] = b2
    state[base + A1] = a1
    state[base + A2] = a2


@per_step
def set_identity(state, base):
    """y = x (a filter switched off)."""
    _set(state, base, 1.0, 0.0, 0.0, 0.0, 0.0)


@per_step
def set_first_order(state, base, n1, n0, d1, d0, dt):
    """H(s) = (n1 s + n0) / (d1 s + d0), Tustin."""
    k = 2.0 / dt
    den = d1 * k + d0
    _set(state, base, (n1 * k + n0) / den, (n0 - n1 * k) / den, 0.0, (d0 - d1 * k) / den, 0.0)


@per_step
def set_second_order(state, base, n2, n1, n0, d2, d1, d0, dt):
    """H(s) = (n2 s^2 + n1 s + n0) / (d2 s^2 + d1 s + d0), Tustin."""
    k = 2.0 / dt
    k2 = k * k
    den = d2 * k2 + d1 * k + d0
    _set(state, base,
         (n2 * k2 + n1 * k + n0) / den, (2.0 * n0 - 2.0 * n2 * k2) / den, (n2 * k2 - n1 * k + n0) / den,
         (2.0 * d0 - 2.0 * d2 * k2) / den, (d2 * k2 - d1 * k + d0) / den)


@per_step
def set_lowpass1(state, base, omega, dt):
    """First-order low-pass omega / (s + omega); omega <= 0 switches it off."""
    if omega <= 0.0:
        set_identity(state, base)
    else:
        set_first_order(state, base, 0.0, omega, 1.0, omega, dt)


@per_step
def set_lowpass2(state, base, omega, zeta, dt):
    """Second-order low-pass omega^2 / (s^2 + 2 zeta omega s + omega^2); omega <= 0: off."""
    if omega <= 0.0:
        set_identity(state, base)
    else:
        set_second_order(state, base, 0.0, 0.0, omega * omega, 1.0, 2.0 * zeta * omega, omega * omega, dt)


@per_step
def set_highpass1(state, base, omega, dt):
    """First-order high-pass s / (s + omega); omega <= 0 switches it off."""
    if omega <= 0.0:
        set_identity(state, base)
    else:
        set_first_order(state, base, 1.0, 0.0, 1.0, omega, dt)


@per_step
def set_notch(state, base, omega, beta_num, beta_den, dt):
    """Notch (s^2 + 2 beta_num omega s + omega^2) / (s^2 + 2 beta_den omega s + omega^2)."""
    w2 = omega * omega
    set_second_order(state, base, 1.0, 2.0 * beta_num * omega, w2, 1.0, 2.0 * beta_den * omega, w2, dt)


@per_step
def set_filtered_derivative(state, base, time_constant, dt):
    """Derivative with a first-order roll-off: s / (T s + 1)."""
    set_first_order(state, base, 1.0, 0.0, time_constant, 1.0, dt)


@per_step
def dc_gain(state, base):
    s = 1.0 + state[base + A1] + state[base + A2]
    return (state[base + B0] + state[base + B1] + state[base + B2]) / s


@per_step
def reset(state, base, x):
    """Set the memory to the steady state of a constant input ``x``."""
    y = dc_gain(state, base) * x
    state[base + X1] = x
    state[base + X2] = x
    state[base + Y1] = y
    state[base + Y2] = y
    return y


@per_step
def set_coefficients(state, base, b0, b1, b2, a1, a2):
    """Set the discrete coefficients directly (a filter discretised otherwise than by Tustin)."""
    _set(state, base, b0, b1, b2, a1, a2)


@per_step
def restart(state, base, x):
    """ROSCO's filter restart: the past inputs *and outputs* all set to ``x``
    (equal to :func:`reset` for a unit-DC-gain filter, not for a high- or band-pass)."""
    state[base + X1] = x
    state[base + X2] = x
    state[base + Y1] = x
    state[base + Y2] = x


@per_step
def step(state, base, x):
    """Advance the filter by one sample and return its output."""
    y = (state[base + B0] * x + state[base + B1] * state[base + X1] + state[base + B2] * state[base + X2]
         - state[base + A1] * state[base + Y1] - state[base + A2] * state[base + Y2])
    state[base + X2] = state[base + X1]
    state[base + X1] = x
    state[base + Y2] = state[base + Y1]
    state[base + Y1] = y
    return y


def frequency_response(coefficients: np.ndarray, omega: np.ndarray, dt: float) -> np.ndarray:
    """Complex response of a biquad (b0 b1 b2 a1 a2) at angular frequencies ``omega``."""
    b0, b1, b2, a1, a2 = coefficients[:5]
    z1 = np.exp(-1j * np.asarray(omega) * dt)
    return (b0 + b1 * z1 + b2 * z1 ** 2) / (1.0 + a1 * z1 + a2 * z1 ** 2)
