"""Benchmark: one 800 s closed-loop case of the built-in simulator at dt = 0.01 s.

    .venv/bin/python bench/bench_simulator.py [--duration 800] [--dt 0.01] [--repeats 7] [--no-pin]
    git archive REV src/discon_py | tar -x -C /tmp/sim_before
    .venv/bin/python bench/bench_simulator.py --before /tmp/sim_before/src/discon_py [--repeats 9]

``--before DIR`` runs only the compiled loop of this case, alternating between
the package in DIR (copied as ``discon_py_before``; flat or subpackage layout)
and this one on the same parameters and wind, and checks that both give the
same time series.

Case: params/usflowt.yaml resolved to the ``detune_comp_ptfm`` controller
(scheduled detuning, pitch and torque compensation, ballast and cable) with
the remaining optional blocks switched on as well (speed notch, schedule input
low-pass, platform-rate high- and low-pass), IEC NTM class B rotor-effective
wind at 16 m/s, seed 1, with the gains ``discon_py.tuning.gains`` produces.  The process is pinned to one core (``sched_setaffinity``)
unless ``--no-pin``, and BLAS runs one thread.

Reported, all in the same run:

* compiled loop (``simulate`` with a prebuilt plant and record; the Numba law
  called from the Numba loop): best and median of ``--repeats``;
* the plant alone (the same plant steps and rows with the commands held);
* the whole ``simulate`` call including the plant (its table fit is cached per
  process after the first build), the steady initial state and the parameter
  record, plus the wind synthesis;
* the callback path with the compiled law called from a Python loop
  (``callbacks.law_step_fn``), the way the DISCON library is put in the loop;
* the pure-Python-per-step path: ``Controller.step(**named_inputs) -> dict``
  (``callbacks.controller_step_fn``);
* the built DISCON library in the loop (``callbacks.library_step_fn``), when built;
and the ratios against the compiled loop.
"""
from __future__ import annotations

import os

# one core: no BLAS thread pool competing with the pinned process (set before numpy loads)
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import platform  # noqa: E402
import statistics  # noqa: E402
import subprocess  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from discon_py.harness.controller import Controller  # noqa: E402
from discon_py.params.parameter_file import load  # noqa: E402
from discon_py.plant import integrator, sampling  # noqa: E402
from discon_py.plant.layout import Q  # noqa: E402
from discon_py.plant.model import Plant  # noqa: E402
from discon_py.sim import callbacks, simulator, wind  # noqa: E402
from discon_py.tuning import variants  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def full_law_parameters():
    ps = load(ROOT / "params" / "usflowt.yaml")
    p = variants.resolve(ps, "detune_comp_ptfm")
    return p.replace(notch_enabled=True, schedule_filter_frequency=0.5,
                     platform_rate_hpf_frequency=max(p["platform_rate_hpf_frequency"], 0.01),
                     platform_rate_lpf_frequency=max(p["platform_rate_lpf_frequency"], 1.0))


def timed(fn, repeats):
    times = []
    result = None
    for _ in range(repeats):
        t0 = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - t0)
    return min(times), statistics.median(times), result


def cpu_model() -> str:
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True, check=True).stdout
        for line in out.splitlines():
            if line.startswith("Model name"):
                return line.split(":", 1)[1].strip()
    except (OSError, subprocess.CalledProcessError):
        pass
    return platform.processor() or platform.machine()


def _modules(name: str) -> dict:
    from package_layouts import modules
    return modules(name, ("parameter_file", "simulator", "plant"))


def known_keys_only(path, package, ps):
    from package_layouts import known_keys_only as prune
    return prune(path, package, ps)


def paired_before(args) -> None:
    """The compiled loop of this case, alternating between the package in ``args.before`` and this one."""
    import shutil
    import sys
    import tempfile
    tmp = Path(tempfile.mkdtemp(prefix="bench_simulator_ab_"))
    shutil.copytree(args.before, tmp / "discon_py_before", ignore=shutil.ignore_patterns("__pycache__", "lib"))
    sys.path.insert(0, str(tmp))
    p = full_law_parameters()
    path = tmp / "case.yaml"
    p.write(path, header="bench_simulator --before: the benchmark case")
    w = wind.for_turbine(p, 16.0, 1, args.duration)
    cases = {}
    for label, name in (("before", "discon_py_before"), ("after", "discon_py")):
        m = _modules(name)
        ps = m["parameter_file"].load(known_keys_only(path, name, p))
        plant, record = m["plant"].Plant.from_parameters(ps), ps.record()
        sim = m["simulator"]
        cases[label] = (lambda sim=sim, ps=ps, plant=plant, record=record:
                        sim.simulate(ps, w, args.duration, args.dt, plant=plant, record=record))
    results = {label: run() for label, run in cases.items()}  # compile or load the caches
    names = {label: [c.name for c in r.columns] for label, r in results.items()}
    common = [c for c in names["after"] if c in names["before"]]
    same = all(np.array_equal(results["before"][c], results["after"][c], equal_nan=True) for c in common)
    worst = max(float(np.nanmax(np.abs(results["before"][c] - results["after"][c]))
                      / max(float(np.nanmax(np.abs(results["before"][c]))), 1e-300)) for c in common)
    times = {label: [] for label in cases}
    for _ in range(args.repeats):
        for label, run in cases.items():
            t0 = time.perf_counter()
            run()
            times[label].append(time.perf_counter() - t0)
    load1, _, _ = os.getloadavg()
    print(f"machine: {cpu_model()}, pinned to {'all' if args.no_pin else 'one'} core; load average {load1:.2f}")
    print(f"{args.duration:g} s case at dt {args.dt:g} s, {args.repeats} alternating repeats; before = {args.before}")
    for label, v in times.items():
        print(f"  {label:6s} compiled loop: best {min(v) * 1e3:.1f} ms, median {statistics.median(v) * 1e3:.1f} ms")
    print(f"  after / before (median): {statistics.median(times['after']) / statistics.median(times['before']):.3f}; "
          "time series " + ("identical" if same else f"differ (largest difference {worst:.2g} of a column's largest value)"))
    shutil.rmtree(tmp, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--before", help="folder of another discon_py package: a paired run of the compiled loop")
    ap.add_argument("--duration", type=float, default=800.0)
    ap.add_argument("--dt", type=float, default=0.01)
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--no-pin", action="store_true")
    args = ap.parse_args()
    if not args.no_pin and hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    if args.before:
        paired_before(args)
        return
    n_steps = int(round(args.duration / args.dt))

    p = full_law_parameters()
    w = wind.for_turbine(p, 16.0, 1, args.duration)
    plant = Plant.from_parameters(p)
    record = p.record()
    t0 = time.perf_counter()
    first = simulator.simulate(p, w, args.duration, args.dt, plant=plant, record=record)
    warm = time.perf_counter() - t0

    best, median, ts = timed(lambda: simulator.simulate(p, w, args.duration, args.dt, plant=plant, record=record),
                             args.repeats)
    assert np.array_equal(ts.data, first.data, equal_nan=True)  # deterministic
    # the plant alone: the same 80 000 plant steps and rows with the commands held (no controller)
    steady = plant.equilibrium(16.0)
    rows = np.zeros_like(ts.data)
    inv_dt = sampling.uniform_inverse_step(w.time)

    def plant_alone(q=plant.q, output_every=1):
        x, u = steady.state(), steady.commands()
        still_water = (np.zeros(1), np.zeros((1, 3)), 0.0)
        simulator.advance(q, *plant.surfaces, w.time, w.speed, inv_dt, *still_water, x, u, np.zeros(3), 0,
                          n_steps, args.dt, plant.multistep_from(args.dt, n_steps), output_every, rows,
                          integrator.new_work())

    plant_only = timed(plant_alone, args.repeats)
    # what the rows and the cable lines cost of it: the same steps with one row only, and with no lines
    no_lines = plant.q.copy()
    no_lines[Q.cable_count] = 0.0
    plant_no_rows = timed(lambda: plant_alone(output_every=n_steps + 1), args.repeats)
    plant_no_lines = timed(lambda: plant_alone(q=no_lines), args.repeats)
    whole = timed(lambda: (wind.for_turbine(p, 16.0, 1, args.duration),
                           simulator.simulate(p, w, args.duration, args.dt)), max(3, args.repeats // 2))
    wind_only = timed(lambda: wind.for_turbine(p, 16.0, 1, args.duration), args.repeats)
    cb = timed(lambda: simulator.simulate(p, w, args.duration, args.dt, plant=plant,
                                          step_fn=callbacks.law_step_fn(p)), 2)
    named = timed(lambda: simulator.simulate(p, w, args.duration, args.dt, plant=plant,
                                             step_fn=callbacks.controller_step_fn(Controller(p))), 1)
    assert np.array_equal(cb[2].data, ts.data, equal_nan=True)
    assert np.array_equal(named[2].data, ts.data, equal_nan=True)
    library = None
    from discon_py.discon.build import library_path
    if library_path().exists():
        import tempfile
        with tempfile.TemporaryDirectory() as d:
            turbine = callbacks.open_library_turbine(p, d)
            library = timed(lambda: simulator.simulate(p, w, args.duration, args.dt, plant=plant,
                                                       step_fn=callbacks.library_step_fn(turbine, p)), 1)
            turbine.close()
    rated = p["rated_rotor_speed"] * p["gearbox_ratio"]
    win = ts.window(200.0)
    features = [k for k in ("pitch_compensation", "torque_compensation", "ballast_control", "cable_control",
                            "notch_enabled") if p[k]]
    load1, load5, _ = os.getloadavg()
    print(f"machine: {cpu_model()}, {os.cpu_count()} logical CPUs, pinned to "
          f"{'all' if args.no_pin else 'one'} core; python {platform.python_version()}; "
          f"load average {load1:.2f} (1 min), {load5:.2f} (5 min) at the end")
    print(f"case: USFLOWT detune_comp_ptfm + notch/schedule/rate filters ({', '.join(features)}), "
          f"NTM B 16 m/s seed 1, {args.duration:g} s, dt {args.dt:g} s ({n_steps} plant steps, {n_steps} law calls)")
    print(f"  run status {ts.meta['status']}; generator speed std {win['generator_speed'].std() / rated:.4f}, "
          f"max {win['generator_speed'].max() / rated:.4f} x rated; faults {int(np.count_nonzero(ts['fault']))}")
    print(f"  cable PID (tuned) k_p {p['cable_kp']:.3g}, k_i {p['cable_ki']:.3g}, k_d {p['cable_kd']:.3g}; "
          f"tower-base moment std {win['tower_base_moment'].std() / 1e6:.1f} MN m")
    print(f"first call (compile or load cache + run): {warm:.2f} s")
    print(f"compiled loop (Numba law in the Numba loop): best {best * 1e3:.1f} ms, median {median * 1e3:.1f} ms "
          f"({median / n_steps * 1e9:.0f} ns per plant+controller step)")
    print(f"  of which the plant alone (integration + rows, commands held): best {plant_only[0] * 1e3:.1f} ms, "
          f"median {plant_only[1] * 1e3:.1f} ms; without the rows (one row kept) median "
          f"{plant_no_rows[1] * 1e3:.1f} ms, without the {int(plant.q[Q.cable_count])} cable lines "
          f"median {plant_no_lines[1] * 1e3:.1f} ms")
    print(f"whole simulate() incl. plant build (table fit cached per process), steady start, record + wind "
          f"synthesis: median {whole[1] * 1e3:.1f} ms (wind alone {wind_only[1] * 1e3:.1f} ms)")
    print(f"callback path, compiled law from a Python loop: {cb[1]:.2f} s "
          f"({cb[1] / median:.0f} x the compiled loop)")
    if library is not None:
        diff = np.abs(library[2]["generator_speed"] - ts["generator_speed"]).max() / rated
        print(f"DISCON library in the loop (float32 avrSWAP, Python loop): {library[1]:.2f} s "
              f"({library[1] / median:.0f} x the compiled loop; max generator speed difference {diff:.1e} x rated)")
    print(f"pure-Python stepping through Controller.step(**named) -> dict: {named[1]:.2f} s "
          f"({named[1] / median:.0f} x the compiled loop, {named[1] / n_steps * 1e6:.1f} us per step)")


if __name__ == "__main__":
    main()
