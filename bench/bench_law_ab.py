"""A/B benchmark of the per-step law: another copy of the package against the working tree, in one process.

    git archive HEAD src/discon_py | tar -x -C /tmp/law_head
    .venv/bin/python bench/bench_law_ab.py --before /tmp/law_head/src/discon_py [--steps N] [--repeats R]

On a shared machine the load changes between two runs of ``bench_law.py``; here the two laws are
timed in alternating repeats within one process on the same inputs (best and median of R
repeats), so a difference of a few ns/step is visible.  The ``before`` package is copied into a
temporary folder as ``discon_py_before`` (the package uses relative imports only; its Numba
cache goes there too).  Both read params/usflowt.yaml; keys the older copy does not know are left out
of its copy (and named when they do not hold their defaults).  Cases: the full USFLOWT law and the
PI-and-torque-only law (as ``bench_law.py``), and the ROSCO-compatible law read from ROSCO's NREL 5 MW
and IEA 15 MW DISCON.IN files restricted to the common feature set (needs the ``rosco`` wheel; for the
older copy when it reads ROSCO files).  Each case run by both prints the ratio of the medians and
whether the final state after the whole sequence is the same bit for bit (every named block of the state
both layouts hold with the same size).
"""
from __future__ import annotations

import argparse
import importlib
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from numba import njit

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))
sys.path.insert(0, str(ROOT / "tests"))


def same_state(state_a, layout_a, state_b, layout_b) -> bool:
    """Whether two final states agree bit for bit in every named block both layouts hold with the same size
    (a newer law adds blocks; the io vector's blocks are left out when the signals differ)."""
    sizes_a = {name: n for name, n, _ in layout_a.BLOCKS}
    for name, n, _ in layout_b.BLOCKS:
        if sizes_a.get(name) != n:
            continue
        a = state_a[layout_a.S[name]:layout_a.S[name] + n]
        b = state_b[layout_b.S[name]:layout_b.S[name] + n]
        if a.tobytes() != b.tobytes():
            return False
    return True


def runner(law):
    @njit
    def run(params, state, seq, outputs):
        acc = 0.0
        for k in range(seq.shape[0]):
            law.step(params, state, seq[k], outputs)
            acc += outputs[0]
        return acc
    return run


def package(name: str):
    """The benchmark's modules of package ``name``, in whichever layout it has."""
    from package_layouts import modules
    return modules(name, ("law", "parameter_file", "signals", "state"))


def inputs(signals, ps, n: int, dt: float = 0.01) -> np.ndarray:
    I = signals.I
    rng = np.random.default_rng(1)
    t = np.arange(n) * dt
    seq = np.zeros((n, signals.N_INPUTS))
    rated = ps["rated_rotor_speed"] * ps["gearbox_ratio"]
    seq[:, I.time] = t
    seq[:, I.dt] = dt
    seq[:, I.generator_speed] = rated * (1.0 + 0.05 * np.sin(0.3 * t) + 0.01 * rng.standard_normal(n))
    seq[:, I.blade_pitch] = 0.15 + 0.02 * np.sin(0.3 * t)
    seq[:, I.platform_pitch] = 0.05 + 0.01 * np.sin(0.23 * t)
    seq[:, I.platform_pitch_rate] = 0.0023 * np.cos(0.23 * t)
    if "nacelle_pitch_acceleration" in I.__members__:
        seq[:, I.nacelle_pitch_acceleration] = 0.002 * np.sin(0.23 * t)
    if "generator_power" in I.__members__:
        seq[:, I.generator_power] = 0.95 * ps["rated_power"]
    return seq


def rosco_cases(folder: Path):
    """(name, DISCON.IN) copies of ROSCO's files restricted to the common feature set."""
    try:
        from rosco_reference import rosco_paths, write_discon_in
        _, examples = rosco_paths()
    except ImportError:
        return []
    common = {"LoggingLevel": "0", "WE_Mode": "0", "PS_Mode": "0", "PA_Mode": "0", "VS_ControlMode": "1"}
    iea = examples / "IEA-15-240-RWT" / "IEA-15-240-RWT-UMaineSemi" / "IEA-15-240-RWT-UMaineSemi_DISCON.IN"
    return [("ROSCO NREL 5 MW DISCON.IN", write_discon_in(examples / "NREL-5MW" / "DISCON.IN",
                                                          folder / "nrel" / "DISCON.IN", common)),
            ("ROSCO IEA 15 MW DISCON.IN, Fl_Mode 2", write_discon_in(
                iea, folder / "iea" / "DISCON.IN",
                {**common, "F_TwrTopNotch_N": "0", "F_GenSpdNotch_N": "1", "F_GenSpdNotch_Ind": "1"}))]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--before", required=True, help="folder of the other discon_py package")
    ap.add_argument("--steps", type=int, default=1_000_000)
    ap.add_argument("--repeats", type=int, default=15)
    args = ap.parse_args()
    tmp = Path(tempfile.mkdtemp(prefix="bench_law_ab_"))
    shutil.copytree(args.before, tmp / "discon_py_before", ignore=shutil.ignore_patterns("__pycache__"))
    sys.path.insert(0, str(tmp))
    import bench_law
    from package_layouts import known_keys_only

    from discon_py.params.parameter_file import load
    from discon_py.rosco import convert

    current = load(ROOT / "params" / "usflowt.yaml")
    case_file = tmp / "usflowt.yaml"
    current.write(case_file, header="bench_law_ab: params/usflowt.yaml")  # the table path made absolute-safe
    cases = {}
    for label, name in (("before", "discon_py_before"), ("after", "discon_py")):
        m = package(name)
        ps = m["parameter_file"].load(known_keys_only(case_file, name, current))
        run = runner(m["law"])
        seq = inputs(m["signals"], ps, args.steps)
        for variant, p in (("full USFLOWT law", bench_law.all_features(ps)), ("PI + k omega^2 only", ps)):
            cases[(label, variant)] = (run, p.record(), m, seq)
    for variant, path in rosco_cases(tmp):
        ps = convert.read(path)
        for label, name in (("before", "discon_py_before"), ("after", "discon_py")):
            m = package(name)
            try:  # the older copy's own reading of the file, where it has one
                before_ps = importlib.import_module(f"{name}.rosco.convert").read(path)
            except (ImportError, AttributeError):
                continue
            cases[(label, variant)] = (runner(m["law"]), before_ps.record(), m, inputs(m["signals"], ps, args.steps))
    for run, rec, m, seq in cases.values():
        run(rec, m["state"].new_state(), seq[:100], np.zeros(m["signals"].N_OUTPUTS))   # compile
    # the same commands from both: the final state after every step of the sequence, bit for bit
    identical = {}
    for (label, variant), (run, rec, m, seq) in cases.items():
        if label == "after" and ("before", variant) in cases:
            finals = []
            for run_, rec_, m_, seq_ in (cases[("before", variant)], cases[("after", variant)]):
                state = m_["state"].new_state()
                run_(rec_, state, seq_, np.zeros(m_["signals"].N_OUTPUTS))
                finals.append((state, m_["state"]))
            identical[variant] = same_state(*finals[0], *finals[1])
    times = {k: [] for k in cases}
    for _ in range(args.repeats):
        for key, (run, rec, m, seq) in cases.items():
            state, out = m["state"].new_state(), np.zeros(m["signals"].N_OUTPUTS)
            t0 = time.perf_counter()
            run(rec, state, seq, out)
            times[key].append((time.perf_counter() - t0) / seq.shape[0] * 1e9)
    print(f"{args.steps} steps, {args.repeats} alternating repeats; before = {args.before}")
    for (label, variant), v in times.items():
        print(f"  {label:6s} {variant:38s} best {min(v):6.1f} ns/step   median {statistics.median(v):6.1f} ns/step")
    for variant in identical:
        ratio = statistics.median(times[("after", variant)]) / statistics.median(times[("before", variant)])
        same = "identical" if identical[variant] else "DIFFERENT"
        print(f"  after / before {variant:38s} median {ratio:5.3f}   final state {same}")
    shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
