"""Helpers shared by the tests of the DISCON library (tests/test_library_*.py).

The library is driven by the C host (tests/c/host.c) in a subprocess, so a
crash fails a test instead of killing pytest.  Scripts for the host are
built here from named input sequences; expected commands come from the
Python :class:`~discon_py.harness.controller.Controller` fed the same float32-rounded
inputs.
"""
from __future__ import annotations

import os
import sys
import sysconfig
from pathlib import Path

import numpy as np

from discon_py.harness.controller import Controller
from discon_py.harness.library import command_records
from discon_py.law.signals import INPUTS
from discon_py.params.parameter_file import ParameterSet, load

ROOT = Path(__file__).resolve().parents[1]
PARAMS = ROOT / "params"

#: inputs the C host passes in every step of a comparison run
INPUT_NAMES = [s.name for s in INPUTS]


def full_features(ps: ParameterSet, **overrides) -> ParameterSet:
    """Every feature on with strong gains (so limits are reached), plus ``overrides``."""
    changes = dict(
        pitch_compensation=True, torque_compensation=True, ballast_control=True, cable_control=True,
        notch_enabled=True, platform_rate_hpf_frequency=0.01, platform_rate_lpf_frequency=1.0,
        schedule_filter_frequency=1.0,
        schedule_pitch=[0.0, 0.1, 0.3], kp=[-0.02, -0.01, -0.005], ki=[-0.002, -0.001, -0.0005],
        kc_pitch=[2.0, 1.0, 0.5], kc_torque=[2e6, 1e6, 1e6],
        ballast_integral_gain=1e6, cable_kp=5e9, cable_ki=1e8, cable_kd=5e9, cable_moment_max=1e8,
        tower_damping_mode="pitch", tower_damping_integral_gain=0.05, tower_damping_highpass_frequency=0.1,
        tower_damping_integral_limit=0.05, power_reference_mode="ratings", power_reference_torque_rating=0.95)
    changes.update(overrides)
    return ps.replace(**changes)


def write_parameters(ps: ParameterSet, path: Path) -> Path:
    ps.write(path)
    return path


def input_sequence(ps: ParameterSet, n: int, dt: float = 0.02, seed: int = 0) -> dict[str, np.ndarray]:
    """Turbulence-like float32 inputs around rated, every input of the law."""
    rng = np.random.default_rng(seed)
    t = np.arange(n) * dt
    gb = ps["gearbox_ratio"]
    rated = ps["rated_rotor_speed"] * gb
    speed = rated * (1 + 0.1 * np.sin(0.2 * t + seed) + 0.02 * rng.standard_normal(n))
    seq = {
        "time": t, "dt": np.full(n, dt), "generator_speed": speed, "rotor_speed": speed / gb,
        "blade_pitch": 0.1 + 0.05 * np.sin(0.2 * t), "generator_torque": np.full(n, 0.9 * ps["rated_generator_torque"]),
        "hub_wind_speed": 15 + rng.standard_normal(n), "platform_pitch": 0.05 * np.sin(0.23 * t),
        "platform_pitch_rate": 0.0115 * np.cos(0.23 * t), "nacelle_pitch_acceleration": 0.003 * np.sin(0.23 * t),
        "tower_top_acceleration": 0.3 * np.sin(0.23 * t), "generator_power": np.full(n, 0.95 * ps["rated_power"]),
    }
    # blade root moments with a 1P tilt moment on the azimuth (read by IPC and the flaps)
    psi = np.mod(np.cumsum(speed / gb) * dt, 2 * np.pi)
    seq["azimuth"] = psi
    seq["nacelle_vane"] = 0.1 * np.sin(0.05 * t)   # a yaw error of about 6 deg (the shutdown procedure, yaw control)
    seq["nacelle_heading"] = 0.2 + 0.01 * t          # the nacelle yawing slowly (the yaw control)
    for k in range(3):
        seq[f"blade_root_moment_{k + 1}"] = 1e7 * (1 + 0.3 * np.cos(psi + 2 * np.pi * k / 3)) \
            + 2e5 * rng.standard_normal(n)
    missing = set(INPUT_NAMES) - set(seq)
    assert not missing, f"input_sequence does not cover {missing}"
    return {k: np.asarray(v, dtype=np.float32) for k, v in seq.items()}


def step_lines(seq: dict[str, np.ndarray], first: int = 0, last: int | None = None, start_status: int = 0) -> list[str]:
    """``step`` commands for rows first..last-1; the first is iStatus ``start_status``."""
    n = len(seq["time"])
    last = n if last is None else last
    lines = []
    for j in range(first, last):
        kv = " ".join(f"{s.record}={float(seq[s.name][j])!r}" for s in INPUTS)
        lines.append(f"step {start_status if j == first else 1} {kv}")
    return lines


def watch_line(ps: ParameterSet) -> tuple[str, list[str]]:
    """The host's ``watch`` command for every command record, and the output names in order."""
    recs = command_records(ps.values)
    return "watch " + " ".join(str(r) for _, r in recs), [name for name, _ in recs]


def controller_commands(ps: ParameterSet, seq: dict[str, np.ndarray], names: list[str],
                        first: int = 0, last: int | None = None) -> tuple[np.ndarray, list[int]]:
    """float32 commands and fault codes of the Python Controller on the same inputs."""
    c = Controller(ps)
    n = len(seq["time"])
    last = n if last is None else last
    rows, faults = [], []
    for j in range(0, last):
        out = c.step(**{k: float(seq[k][j]) for k in INPUT_NAMES})
        if j >= first:
            rows.append([out[name] for name in names])
            faults.append(int(out["fault"]))
    return np.asarray(rows, dtype=np.float32), faults


def load_params(name: str) -> ParameterSet:
    return load(PARAMS / f"{name}.yaml")


def python_environment(prefix: Path) -> tuple[Path, Path]:
    """A Python environment laid out as ``python -m venv`` makes one (where the
    library looks for it): ``<prefix>/bin/pythonX.Y``, ``pyvenv.cfg`` and a
    site-packages whose ``deps.pth`` adds the source tree and this venv's
    packages after site-packages itself.  Returns (python, site-packages)."""
    version = f"{sys.version_info[0]}.{sys.version_info[1]}"
    site = prefix / "lib" / f"python{version}" / "site-packages"
    (prefix / "bin").mkdir(parents=True)
    python = prefix / "bin" / f"python{version}"
    os.symlink(Path(sys.base_prefix) / "bin" / f"python{version}", python)
    (prefix / "pyvenv.cfg").write_text(f"home = {Path(sys.base_prefix) / 'bin'}\n"
                                       "include-system-site-packages = false\n")
    site.mkdir(parents=True)
    (site / "deps.pth").write_text(f"{ROOT / 'src'}\n{sysconfig.get_paths()['purelib']}\n")
    return python, site
