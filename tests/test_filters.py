"""Filters against their continuous-time transfer functions."""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from discon_py.law.blocks import filters
from discon_py.law.state import BIQUAD_SIZE

DT = 0.01


def make(setter, *args):
    s = np.zeros(BIQUAD_SIZE)
    setter(s, 0, *args)
    return s


def continuous(kind, w, zeta=0.7, bn=0.0, bd=0.25, tc=0.5):
    s = 1j * w
    wc = 1.3
    return {
        "lp1": lambda: wc / (s + wc),
        "lp2": lambda: wc ** 2 / (s ** 2 + 2 * zeta * wc * s + wc ** 2),
        "hp1": lambda: s / (s + wc),
        "notch": lambda: (s ** 2 + 2 * bn * wc * s + wc ** 2) / (s ** 2 + 2 * bd * wc * s + wc ** 2),
        "deriv": lambda: s / (tc * s + 1),
    }[kind]()


SETTERS = {
    "lp1": (filters.set_lowpass1, (1.3, DT)),
    "lp2": (filters.set_lowpass2, (1.3, 0.7, DT)),
    "hp1": (filters.set_highpass1, (1.3, DT)),
    "notch": (filters.set_notch, (1.3, 0.0, 0.25, DT)),
    "deriv": (filters.set_filtered_derivative, (0.5, DT)),
}


@pytest.mark.parametrize("kind", list(SETTERS))
def test_tustin_response_is_the_warped_continuous_one(kind):
    setter, args = SETTERS[kind]
    s = make(setter, *args)
    w = np.linspace(0.01, 0.9 * math.pi / DT, 400)
    discrete = filters.frequency_response(s, w, DT)
    warped = (2 / DT) * np.tan(w * DT / 2)
    np.testing.assert_allclose(discrete, continuous(kind, warped), rtol=1e-9, atol=1e-9)


@pytest.mark.parametrize("kind", list(SETTERS))
def test_response_matches_continuous_well_below_nyquist(kind):
    setter, args = SETTERS[kind]
    s = make(setter, *args)
    w = np.linspace(0.01, 0.05 * math.pi / DT, 200)   # up to 15.7 rad/s
    np.testing.assert_allclose(filters.frequency_response(s, w, DT), continuous(kind, w), rtol=0.02, atol=2e-3)


def test_notch_removes_its_frequency_by_simulation():
    s = make(filters.set_notch, 4.52, 0.0, 0.25, DT)
    t = np.arange(0, 60, DT)
    x = np.sin(4.52 * t) + 0.5
    y = np.array([filters.step(s, 0, v) for v in x])
    tail = y[t > 40]
    assert abs(tail.mean() - 0.5) < 0.01
    assert np.ptp(tail) < 0.02          # the 4.52 rad/s tone is gone (0.2 % of its 2.0 peak-to-peak)


def test_first_order_step_response():
    s = make(filters.set_lowpass1, 0.5, DT)
    y = np.array([filters.step(s, 0, 1.0) for _ in range(int(2.0 / DT))])   # 1 time constant
    # Tustin's step response lags the continuous one by half a sample
    t = (np.arange(y.size) + 0.5) * DT
    np.testing.assert_allclose(y, 1 - np.exp(-0.5 * t), atol=1e-5)


def test_second_order_step_overshoot():
    zeta = 0.5
    s = make(filters.set_lowpass2, 2.0, zeta, DT)
    y = np.array([filters.step(s, 0, 1.0) for _ in range(2000)])
    overshoot = y.max() - 1
    assert overshoot == pytest.approx(math.exp(-zeta * math.pi / math.sqrt(1 - zeta ** 2)), abs=0.005)
    assert y[-1] == pytest.approx(1.0, abs=1e-6)


def test_reset_gives_steady_state():
    s = make(filters.set_lowpass2, 1.0, 0.7, DT)
    y0 = filters.reset(s, 0, 3.0)
    assert y0 == pytest.approx(3.0, rel=1e-12)
    assert all(filters.step(s, 0, 3.0) == pytest.approx(3.0, rel=1e-12) for _ in range(100))
    h = make(filters.set_highpass1, 1.0, DT)
    assert filters.reset(h, 0, 3.0) == 0.0 and filters.step(h, 0, 3.0) == pytest.approx(0.0, abs=1e-15)


def test_off_is_identity():
    s = make(filters.set_lowpass1, 0.0, DT)
    assert [filters.step(s, 0, v) for v in (1.0, -2.0, 5.5)] == [1.0, -2.0, 5.5]


@settings(max_examples=60, deadline=None)
@given(omega=st.floats(0.01, 100.0), zeta=st.floats(0.1, 3.0),
       xs=st.lists(st.floats(-1e6, 1e6), min_size=1, max_size=200))
def test_lowpass_output_bounded_for_bounded_input(omega, zeta, xs):
    """A stable low-pass with non-negative impulse response never exceeds the
    input's range (critically damped or more); with less damping the bound
    is the peak overshoot factor."""
    s = make(filters.set_lowpass2, omega, zeta, DT)
    filters.reset(s, 0, 0.0)
    bound = max(abs(v) for v in xs)
    # L1 norm of the discrete impulse response bounds the output
    imp = np.zeros(BIQUAD_SIZE)
    imp[:5] = s[:5]
    l1 = sum(abs(filters.step(imp, 0, 1.0 if k == 0 else 0.0)) for k in range(20000))
    for v in xs:
        y = filters.step(s, 0, v)
        assert math.isfinite(y) and abs(y) <= l1 * bound * (1 + 1e-9) + 1e-9
