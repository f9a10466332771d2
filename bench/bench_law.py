"""Benchmark: one step of the full per-step law, called in a loop from Numba code.

    .venv/bin/python bench/bench_law.py [--steps N] [--repeats R]

Uses params/usflowt.yaml with every feature switched on (pitch and torque
compensation, ballast, cable, notch, platform-rate filters) and a
turbulence-like input sequence precomputed outside the timed loop.  Reports
ns per step (best and median of R repeats) for the full law and, in the same
run, for the PI-and-torque-only law, so the cost of the floating features is
visible.
"""
from __future__ import annotations

import argparse
import platform
import statistics
import time
from pathlib import Path

import numpy as np
from numba import njit

from discon_py.law import step as law
from discon_py.law.signals import N_INPUTS, N_OUTPUTS, I
from discon_py.law.state import new_state
from discon_py.params.parameter_file import load

ROOT = Path(__file__).resolve().parents[1]


def all_features(ps):
    return ps.replace(pitch_compensation=True, torque_compensation=True, ballast_control=True,
                      cable_control=True, notch_enabled=True, platform_rate_lpf_frequency=1.0,
                      platform_rate_hpf_frequency=0.01, schedule_filter_frequency=1.0,
                      kc_pitch=[0.5] * len(ps["schedule_pitch"]), kc_torque=[1e6] * len(ps["schedule_pitch"]),
                      ballast_integral_gain=1e5, cable_kp=1e9, cable_ki=1e7, cable_kd=5e9)


def input_sequence(rated_speed, n, dt):
    rng = np.random.default_rng(1)
    t = np.arange(n) * dt
    seq = np.zeros((n, N_INPUTS))
    seq[:, I.time] = t
    seq[:, I.dt] = dt
    seq[:, I.generator_speed] = rated_speed * (1.0 + 0.05 * np.sin(0.3 * t) + 0.01 * rng.standard_normal(n))
    seq[:, I.blade_pitch] = 0.15 + 0.02 * np.sin(0.3 * t)
    seq[:, I.platform_pitch] = 0.05 + 0.01 * np.sin(0.23 * t)
    seq[:, I.platform_pitch_rate] = 0.0023 * np.cos(0.23 * t)
    return seq


@njit  # not cached: a cached loop would keep an old copy of the law (Numba caches per file)
def run(params, state, seq, outputs):
    acc = 0.0
    for k in range(seq.shape[0]):
        law.step(params, state, seq[k], outputs)
        acc += outputs[0]
    return acc


def time_law(record, seq, repeats):
    out = np.zeros(N_OUTPUTS)
    run(record, new_state(), seq[:100], out)  # compile / load from cache
    per_step = []
    for _ in range(repeats):
        state = new_state()
        t0 = time.perf_counter()
        run(record, state, seq, out)
        per_step.append((time.perf_counter() - t0) / seq.shape[0] * 1e9)
    return min(per_step), statistics.median(per_step)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps", type=int, default=2_000_000)
    ap.add_argument("--repeats", type=int, default=7)
    args = ap.parse_args()
    ps = load(ROOT / "params" / "usflowt.yaml")
    seq = input_sequence(ps["rated_rotor_speed"] * ps["gearbox_ratio"], args.steps, 0.01)
    full = time_law(all_features(ps).record(), seq, args.repeats)
    basic = time_law(ps.record(), seq, args.repeats)
    print(f"machine: {platform.processor() or platform.machine()}, python {platform.python_version()}")
    print(f"full USFLOWT law (all features): best {full[0]:.1f} ns/step, median {full[1]:.1f} ns/step")
    print(f"PI pitch + k-omega^2 torque only: best {basic[0]:.1f} ns/step, median {basic[1]:.1f} ns/step")
    print(f"ratio full / basic (median): {full[1] / basic[1]:.2f}")


if __name__ == "__main__":
    main()
