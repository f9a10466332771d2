"""Individual pitch control and trailing-edge flaps at unit level (law/blocks/ipc.py, flaps.py): the
Coleman transform, ROSCO's gain ramp, the rejection of a 1P moment by the IPC integral, the flap loop,
and the per-blade outputs of the law.  The agreement with ROSCO's library is in test_rosco_agreement.py."""
from __future__ import annotations

import math

import numpy as np
import pytest

from discon_py.law import step as law
from discon_py.law.blocks import flaps, ipc
from discon_py.law.signals import N_INPUTS, N_OUTPUTS, I, O
from discon_py.law.state import S, new_state
from discon_py.rosco import convert

from conftest import require_rosco  # noqa: E402

rosco = require_rosco()
from rosco_reference import rosco_paths  # noqa: E402

EXAMPLES = rosco_paths()[1]
IPC_FILE = EXAMPLES / "NREL_2p8_127" / "NREL-2p8-127_DISCON.IN"
FLAP_FILE = EXAMPLES / "BAR_10" / "BAR_10_DISCON.IN"
DT = 0.0125
PHASES = 2 * np.pi * np.arange(3) / 3


@pytest.mark.parametrize("n", [1.0, 2.0])
def test_coleman_round_trip(n):
    """Inverse then forward transform is the identity on (d, q) for the 1P and 2P harmonics, at any azimuth;
    and a blade quantity d cos(n(psi + phi_k)) + q sin(n(psi + phi_k)) transforms to (d, q)."""
    rng = np.random.default_rng(1)
    for _ in range(20):
        d, q, psi = rng.normal(size=2).tolist() + [rng.uniform(0, 2 * np.pi)]
        m = [ipc.coleman_inverse(d, q, psi, n, 0.0, k) for k in range(3)]
        np.testing.assert_allclose(ipc.coleman(m[0], m[1], m[2], psi, n), (d, q), atol=1e-14)
        a = n * (psi + PHASES)
        np.testing.assert_allclose(m, d * np.cos(a) + q * np.sin(a), atol=1e-14)
    # a collective (0P) moment has no 1P or 2P content
    np.testing.assert_allclose(ipc.coleman(5.0, 5.0, 5.0, 0.7, n), (0.0, 0.0), atol=1e-14)


def test_coleman_inverse_offset_shifts_the_phase():
    d, q, psi, off = 0.3, -0.1, 1.1, 0.25
    for k in range(3):
        assert ipc.coleman_inverse(d, q, psi, 1.0, off, k) == pytest.approx(ipc.coleman_inverse(d, q, psi + off, 1.0,
                                                                                                0.0, k), abs=1e-15)


def test_sigma_ramp():
    """ROSCO's cubic ramp: 0 below the start, the full value above the end, half way at the midpoint,
    monotone and flat at both ends."""
    v = np.linspace(8.0, 13.0, 501)
    k = np.array([ipc.sigma(x, 9.12, 11.4, 0.0, 2.0) for x in v])
    assert k[v < 9.12].max() == 0.0 and k[v > 11.4].min() == 2.0
    assert ipc.sigma(0.5 * (9.12 + 11.4), 9.12, 11.4, 0.0, 2.0) == pytest.approx(1.0)
    assert np.all(np.diff(k) >= -1e-12)
    assert ipc.sigma(9.13, 9.12, 11.4, 0.0, 2.0) < 3e-4 and ipc.sigma(11.39, 9.12, 11.4, 0.0, 2.0) > 2.0 - 3e-4


@pytest.fixture(scope="module")
def ipc_params():
    return convert.read(IPC_FILE)


def _reject(ps, ki, seconds=80.0):
    """IPC alone against a rotor whose blade moments are a 1P tilt/yaw moment A cos(psi + phi_k - 0.6) minus
    G times the blade's IPC pitch; returns the 1P amplitude of the moment over the first 1 s and the last 5 s."""
    rec = ps.replace(ipc_ki_1p=ki, ipc_kp_1p=0.0, ipc_ramp_start=0.0, ipc_ramp_end=0.0,
                     ipc_saturation="none").record()
    state = new_state()
    inputs = np.zeros(N_INPUTS)
    ipc.initialise(rec, state, DT)
    omega, amplitude, gain = 1.2, 2e6, 2e7          # rad/s, N m, N m per rad of pitch
    n = int(seconds / DT)
    amp = np.zeros(n)
    psi = 0.0
    for j in range(n):
        psi = (psi + omega * DT) % (2 * np.pi)
        m = amplitude * np.cos(psi + PHASES - 0.6) - gain * state[S.ipc_pitch:S.ipc_pitch + 3]
        inputs[I.blade_root_moment_1:I.blade_root_moment_1 + 3] = m
        inputs[I.azimuth] = psi
        ipc.step(rec, state, DT, inputs, omega, 12.0, 0.2, 0.0, j == 0)
        amp[j] = math.hypot(*ipc.coleman(m[0], m[1], m[2], psi, 1.0))
    return amp[:int(1.0 / DT)].mean(), amp[-int(5.0 / DT):].mean(), state


def test_ipc_integral_rejects_a_1p_moment(ipc_params):
    """With the integral on, the 1P moment falls below 5 % of its open-loop amplitude, the IPC pitch settles
    at A / G on the d/q axes, and the collective moment path is untouched; with zero gain nothing moves."""
    before, after, state = _reject(ipc_params, 1e-8)          # closed-loop time constant 1 / (k_i G) = 5 s
    assert before > 0.8 * 2e6 and after < 0.05 * 2e6
    assert math.hypot(state[S.ipc_integral_1p_d], state[S.ipc_integral_1p_q]) == pytest.approx(2e6 / 2e7, rel=0.05)
    assert abs(sum(state[S.ipc_pitch:S.ipc_pitch + 3])) < 1e-12       # a pure 1P pitch has no collective part
    before, after, state = _reject(ipc_params, 0.0)
    assert after == pytest.approx(before, rel=1e-3) and not np.any(state[S.ipc_pitch:S.ipc_pitch + 3])


def test_ipc_axis_limit(ipc_params):
    """The d/q commands and their integrals stay within IPC_IntSat."""
    rec = ipc_params.replace(ipc_ki_1p=1e-6, ipc_ramp_start=0.0, ipc_ramp_end=0.0, ipc_saturation="none",
                             ipc_integral_limit=0.05).record()
    state, inputs = new_state(), np.zeros(N_INPUTS)
    ipc.initialise(rec, state, DT)
    for j in range(2000):
        psi = (j * DT * 1.2) % (2 * np.pi)
        inputs[I.blade_root_moment_1:I.blade_root_moment_1 + 3] = 5e6 * np.cos(psi + PHASES)
        inputs[I.azimuth] = psi
        ipc.step(rec, state, DT, inputs, 1.2, 12.0, 0.2, 0.0, j == 0)
        assert abs(state[S.ipc_integral_1p_d]) <= 0.05 and abs(state[S.ipc_integral_1p_q]) <= 0.05
    assert max(abs(state[S.ipc_integral_1p_d]), abs(state[S.ipc_integral_1p_q])) == pytest.approx(0.05)


def _run_law(ps, moments, azimuth, n):
    rec, state, inputs, outputs = ps.record(), new_state(), np.zeros(N_INPUTS), np.zeros(N_OUTPUTS)
    rated = ps["rated_rotor_speed"] * ps["gearbox_ratio"]
    rows = []
    for j in range(n):
        inputs[I.time], inputs[I.dt] = j * DT, DT
        inputs[I.generator_speed], inputs[I.rotor_speed] = 1.05 * rated, 1.05 * ps["rated_rotor_speed"]
        inputs[I.blade_pitch] = 0.1
        inputs[I.generator_torque] = ps["rated_generator_torque"]
        inputs[I.generator_power] = ps["rated_power"]
        inputs[I.hub_wind_speed] = 14.0
        inputs[I.blade_root_moment_1:I.blade_root_moment_1 + 3] = moments(j)
        inputs[I.azimuth] = azimuth(j)
        assert law.step(rec, state, inputs, outputs) == 0
        rows.append(outputs.copy())
    return np.array(rows), state


def test_law_blade_commands_with_ipc(ipc_params):
    """In the law the three blades differ by the IPC pitch, the collective output is their mean (what the
    schedule reads next call), record 45's value is blade 1's, and without IPC all three equal the collective."""
    omega = 1.05 * ipc_params["rated_rotor_speed"]
    psi = lambda j: (j * DT * omega) % (2 * np.pi)  # noqa: E731
    moments = lambda j: 8e6 + 3e6 * np.cos(psi(j) + PHASES - 0.4)  # noqa: E731
    out, state = _run_law(ipc_params, moments, psi, 4000)
    blades = out[:, O.blade_pitch_command_1:O.blade_pitch_command_1 + 3]
    assert np.ptp(blades[:, 0] - blades[:, 1]) > 0.01
    np.testing.assert_allclose(out[:, O.pitch_command], blades.mean(axis=1), rtol=0, atol=1e-15)
    assert state[S.pitch_command] == out[-1, O.pitch_command]
    out, _ = _run_law(ipc_params.replace(ipc_mode="none"), moments, psi, 400)
    for k in range(3):
        np.testing.assert_array_equal(out[:, O.blade_pitch_command_1 + k], out[:, O.pitch_command])
    assert not np.any(out[:, O.flap_command_1:O.flap_command_1 + 3])


def test_law_faults_on_a_bad_blade_moment(ipc_params):
    rec, state, inputs, outputs = ipc_params.record(), new_state(), np.zeros(N_INPUTS), np.zeros(N_OUTPUTS)
    inputs[I.dt], inputs[I.generator_speed], inputs[I.rotor_speed] = DT, 100.0, 1.0
    inputs[I.blade_root_moment_2] = math.nan
    assert law.step(rec, state, inputs, outputs) != 0
    assert outputs[O.fault_input] == int(I.blade_root_moment_2)


@pytest.fixture(scope="module")
def flap_params():
    return convert.read(FLAP_FILE)


def test_flaps_counter_a_moment_step_and_return_to_zero(flap_params):
    """A step of blade 1's root moment deflects its flap against it (negative for a positive moment), within
    Flp_MaxPit; the high-pass and the return integral bring it back towards zero; the other flaps stay."""
    rec, state, inputs = flap_params.record(), new_state(), np.zeros(N_INPUTS)
    flaps.initialise(rec, state, DT)
    n = int(60.0 / DT)
    angle = np.zeros((n, 3))
    for j in range(n):
        inputs[I.blade_root_moment_1] = 1e7 if j * DT >= 1.0 else 0.0
        flaps.step(rec, state, DT, inputs, j == 0)
        angle[j] = state[S.flap_angle:S.flap_angle + 3]
    limit = flap_params["flap_max_angle"]
    assert angle[:, 0].min() < -0.05 and np.abs(angle).max() <= limit
    assert abs(angle[-1, 0]) < 0.1 * abs(angle[:, 0].min())
    assert not np.any(angle[:, 1:])
    # the proportional path acts at once (through the moment low-pass): the flap moves on the next step
    j = int(1.0 / DT)
    assert angle[j - 1, 0] == 0.0 and angle[j + 1, 0] < 0.0


def test_flap_commands_in_the_law(flap_params):
    omega = flap_params["rated_rotor_speed"]
    psi = lambda j: (j * DT * omega) % (2 * np.pi)  # noqa: E731
    moments = lambda j: 8e6 + 3e6 * np.cos(psi(j) + PHASES)  # noqa: E731
    out, state = _run_law(flap_params, moments, psi, 2000)
    flap = out[:, O.flap_command_1:O.flap_command_1 + 3]
    assert np.ptp(flap) > 0.05 and np.abs(flap).max() <= flap_params["flap_max_angle"]
    np.testing.assert_array_equal(flap[-1], state[S.flap_angle:S.flap_angle + 3])
