"""Benchmark: the whole controller study, its scaling, and a per-step comparison with ROSCO.

    .venv/bin/python bench/bench_study.py [--skip-full] [--out DIR]

All in one run, on params/usflowt.yaml at the simulator's dt = 0.01 s (plant
ABM4/RK4 and controller every step), 800 s cases, first 200 s discarded:

1. **scaling on cut grids**: 10 controllers x 3 wind speeds (12, 18, 24) x
   2 seeds = 60 cases, serial (in this process), process pool with 1 worker
   and with 2 workers; 10 controllers x 13 speeds x 2 seeds = 260 cases with
   1 and 2 workers;
2. **the whole study**: 10 controllers x 13 speeds x 6 seeds = 780 cases,
   process pool with 2 workers (what ``make demo`` runs), with the peak
   memory of the process tree (the sum of the resident set sizes of this
   process and its workers, sampled every 50 ms from /proc);
   from the 2-worker runs (60, 260, 780 cases): the time per case and the
   fixed cost (tuning, worker start-up) of a least-squares fit ``t = a + b n``;
3. **per-step cost against ROSCO**: ROSCO's Python toolbox simulator
   (``rosco.toolbox.sim.Sim``) is tried first; it needs scipy, pandas,
   openfast_io and pyzmq, which the ``--no-deps`` install lacks, so when it
   cannot be imported the closest equivalent is measured: a Python loop
   that does what ``Sim.sim_ws_series`` does per step — 1-DOF explicit-Euler
   rotor ``J omega' = tau_a - N_g tau_g / eta`` with ``tau_a`` from the
   rotor's Cp table (bilinear interpolation in Python; the toolbox uses
   scipy's spline, which is slower, so this is a lower bound of the
   toolbox's cost), a ``turbine_state`` dict, the avrSWAP records filled as
   ``ControllerInterface.call_controller`` fills them and ROSCO's
   ``libdiscon.so`` (rosco 2.10.6 wheel, NREL-5MW DISCON.IN, LoggingLevel 0 and as shipped) called
   through ctypes.  Measured in a subprocess (ROSCO keeps Fortran SAVE state
   and prints banners).  Compared with, in the same run: (a) discon_py's
   compiled closed loop (plant + full USFLOWT law ``detune_comp_ptfm``
   every step, per plant step), (b) the same Python loop calling discon_py's
   Numba law, (c) the same Python loop calling discon_py's built DISCON
   library through cffi.
"""
from __future__ import annotations

import argparse
import ctypes
import json
import math
import os
import platform
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
PARAMS = ROOT / "params" / "usflowt.yaml"


# ---------------------------------------------------------------- memory
def _tree_rss_kb(pid: int) -> int:
    """Sum of VmRSS over ``pid`` and all its descendants (from /proc)."""
    children: dict[int, list[int]] = {}
    for d in os.listdir("/proc"):
        if not d.isdigit():
            continue
        try:
            with open(f"/proc/{d}/stat") as fh:
                ppid = int(fh.read().rsplit(")", 1)[1].split()[1])
        except (OSError, IndexError, ValueError):
            continue
        children.setdefault(ppid, []).append(int(d))
    total, stack = 0, [pid]
    while stack:
        p = stack.pop()
        stack.extend(children.get(p, []))
        try:
            with open(f"/proc/{p}/status") as fh:
                for line in fh:
                    if line.startswith("VmRSS:"):
                        total += int(line.split()[1])
                        break
        except OSError:
            pass
    return total


class PeakMemory:
    """Samples the process tree's RSS every ``period`` seconds while active."""

    def __init__(self, period: float = 0.05):
        self.period, self.peak_kb, self._stop = period, 0, threading.Event()

    def __enter__(self):
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()
        return self

    def _run(self):
        while not self._stop.is_set():
            self.peak_kb = max(self.peak_kb, _tree_rss_kb(os.getpid()))
            self._stop.wait(self.period)

    def __exit__(self, *exc):
        self._stop.set()
        self._thread.join()
        self.peak_kb = max(self.peak_kb, _tree_rss_kb(os.getpid()))


# ----------------------------------------------------------------- study
def run(spec, engine, workers):
    from discon_py.params.parameter_file import load
    from discon_py.study import runner as study
    ps = load(PARAMS)
    with PeakMemory() as mem:
        t0 = time.perf_counter()
        result = study.run_study(ps, spec, engine=engine, workers=workers, progress=False)
        wall = time.perf_counter() - t0
    return result, wall, mem.peak_kb / 1024.0


# ------------------------------------------------------ per-step comparison
NREL5MW = dict(radius=63.0, inertia=38759228.0 + 97.0 ** 2 * 534.116, gearbox=97.0, efficiency=0.944, rho=1.225)


def _bilinear(x_grid, y_grid, table, x, y):
    """table[y_index, x_index] (rows TSR, columns pitch), clamped: plain Python per call."""
    import bisect
    i = min(max(bisect.bisect_right(x_grid, x) - 1, 0), len(x_grid) - 2)
    j = min(max(bisect.bisect_right(y_grid, y) - 1, 0), len(y_grid) - 2)
    tx = min(max((x - x_grid[i]) / (x_grid[i + 1] - x_grid[i]), 0.0), 1.0)
    ty = min(max((y - y_grid[j]) / (y_grid[j + 1] - y_grid[j]), 0.0), 1.0)
    a, b = table[j][i], table[j][i + 1]
    c, d = table[j + 1][i], table[j + 1][i + 1]
    return (1 - ty) * ((1 - tx) * a + tx * b) + ty * ((1 - tx) * c + tx * d)


def python_loop(call_controller, wind_t, wind_v, rotor, cp_table, init_rpm=10.0):
    """The per-step work of rosco.toolbox.sim.Sim.sim_ws_series, with ``call_controller(state)``
    returning (generator torque, blade pitch); returns (seconds, steps, final rotor speed)."""
    pitch_grid, tsr_grid, cp = cp_table
    dt = wind_t[1] - wind_t[0]
    R, J, Ng, eff, rho = rotor["radius"], rotor["inertia"], rotor["gearbox"], rotor["efficiency"], rotor["rho"]
    rot_speed = init_rpm * 2 * math.pi / 60.0
    gen_torque, bld_pitch = 0.0, 0.0
    t0 = time.perf_counter()
    n = len(wind_t)
    for i in range(1, n):
        ws = float(wind_v[i])
        tsr = rot_speed * R / ws
        c_p = _bilinear(pitch_grid, tsr_grid, cp, bld_pitch, tsr)
        aero_torque = 0.5 * rho * (math.pi * R ** 3) * (c_p / tsr) * ws ** 2
        rot_speed = rot_speed + (dt / J) * (aero_torque - Ng * gen_torque / eff)
        state = {"iStatus": 1 if i < n - 1 else -1, "t": float(wind_t[i]), "dt": dt, "ws": ws,
                 "bld_pitch": bld_pitch, "gen_torque": gen_torque, "gen_speed": rot_speed * Ng, "gen_eff": eff,
                 "rot_speed": rot_speed, "Yaw_fromNorth": 0.0, "Y_MeasErr": 0.0}
        gen_torque, bld_pitch = call_controller(state)
    return time.perf_counter() - t0, n - 1, rot_speed


def _swap_writer(swap):
    def write(state):
        swap[0] = state["iStatus"]
        swap[1] = state["t"]
        swap[2] = state["dt"]
        swap[3] = swap[32] = swap[33] = state["bld_pitch"]
        swap[14] = state["gen_speed"] * state["gen_torque"] * state["gen_eff"]
        swap[22] = state["gen_torque"]
        swap[19] = state["gen_speed"]
        swap[20] = state["rot_speed"]
        swap[23] = state["Y_MeasErr"]
        swap[26] = state["ws"]
        swap[36] = state["Yaw_fromNorth"]
    return write


def _performance(path):
    from discon_py.aero.performance_table import read_performance_table
    t = read_performance_table(path)
    return list(map(float, t.pitch)), list(map(float, t.tsr)), t.cp.tolist()


def _rosco_subprocess(out_json: str, steps: int, logging_level: str) -> None:
    """Run in a fresh process: the ROSCO equivalent loop (see the module docstring)."""
    import rosco

    from discon_py.sim import wind
    root = Path(rosco.__file__).resolve().parent
    lib_path = root / "lib" / "libdiscon.so"
    case = root.parent / "Examples" / "Test_Cases" / "NREL-5MW"
    work = Path(tempfile.mkdtemp(prefix="rosco_bench_"))
    lines = []
    for line in (case / "DISCON.IN").read_text().splitlines():
        value, bang, comment = line.partition("!")
        key = comment.split()[0].upper() if bang and comment.split() else ""
        if key == "PERFFILENAME":
            line = f'"{(case / value.strip().strip(chr(34))).resolve()}"   !{comment}'
        elif key == "LOGGINGLEVEL" and logging_level != "shipped":
            line = f"{logging_level:<20}!{comment}"
        lines.append(line)
    infile = work / "DISCON.IN"
    infile.write_text("\n".join(lines) + "\n")
    os.chdir(work)
    lib = ctypes.CDLL(str(lib_path))
    discon = lib.DISCON
    discon.argtypes = [ctypes.POINTER(ctypes.c_float), ctypes.POINTER(ctypes.c_int), ctypes.c_char_p,
                       ctypes.c_char_p, ctypes.c_char_p]
    discon.restype = None
    swap = np.zeros(3300, dtype=np.float32)
    swap[128] = 3300
    swap[60] = 3
    msg = ctypes.create_string_buffer(1025)
    fail = ctypes.c_int(0)
    infile_b, outname_b = str(infile).encode(), str(work / "case.SrvD").encode()
    swap[48], swap[49], swap[50] = 1024, len(infile_b), len(outname_b)
    pointer = swap.ctypes.data_as(ctypes.POINTER(ctypes.c_float))
    write = _swap_writer(swap)
    first = [True]

    def call_controller(state):
        write(state)
        if first[0]:
            swap[0] = 0
            first[0] = False
        discon(pointer, ctypes.byref(fail), infile_b, outname_b, msg)
        return float(swap[46]), float(swap[44])

    w = wind.generate(16.0, 1, steps * 0.01, 0.01, "B", rotor_radius=63.0, hub_height=90.0)
    t, v = w.time[:steps + 1], w.speed[:steps + 1]
    devnull = os.open(os.devnull, os.O_WRONLY)
    saved = os.dup(1)
    os.dup2(devnull, 1)  # ROSCO's banners
    try:
        seconds, n, omega = python_loop(call_controller, t, v, NREL5MW, _performance(case / "Cp_Ct_Cq.NREL5MW.txt"))
        # the bare ctypes call, for the split
        k0 = time.perf_counter()
        for _ in range(20000):
            swap[0] = 1
            discon(pointer, ctypes.byref(fail), infile_b, outname_b, msg)
        bare = (time.perf_counter() - k0) / 20000
    finally:
        os.dup2(saved, 1)
    Path(out_json).write_text(json.dumps({"seconds": seconds, "steps": n, "final_rotor_speed": omega,
                                          "bare_call": bare, "fail": fail.value, "library": str(lib_path)}))


def per_step_comparison(steps: int = 40000) -> dict:
    from discon_py.law import step as law
    from discon_py.law.signals import N_INPUTS, N_OUTPUTS, I, O
    from discon_py.law.state import new_state
    from discon_py.params.parameter_file import load
    from discon_py.plant.model import Plant
    from discon_py.sim import simulator, wind
    from discon_py.tuning import variants

    out = {}
    try:
        import rosco.toolbox.sim  # noqa: F401
        out["toolbox"] = "rosco.toolbox.sim imported (not expected with --no-deps)"
    except Exception as e:  # noqa: BLE001
        out["toolbox"] = f"rosco.toolbox.sim cannot be imported: {type(e).__name__}: {e}"
    for level in ("0", "shipped"):  # LoggingLevel 0 (no .dbg file, like discon_py's log: false) and as shipped (1)
        with tempfile.TemporaryDirectory() as d:
            res = Path(d) / "rosco.json"
            proc = subprocess.run([sys.executable, __file__, "--rosco-subprocess", str(res), str(steps), level],
                                  capture_output=True, text=True, timeout=900)
            if proc.returncode != 0:
                raise RuntimeError(f"ROSCO subprocess failed:\n{proc.stdout[-2000:]}\n{proc.stderr[-2000:]}")
            rosco = json.loads(res.read_text())
        tag = "" if level == "0" else "_logging"
        out[f"rosco_loop_per_step{tag}"] = rosco["seconds"] / rosco["steps"]
        out[f"rosco_bare_call{tag}"] = rosco["bare_call"]
        out[f"rosco_final_rotor_speed{tag}"] = rosco["final_rotor_speed"]
    # (a) ours, compiled closed loop, 800 s at 0.01 s
    ps = load(PARAMS)
    p = variants.resolve(ps, "detune_comp_ptfm")
    plant = Plant.from_parameters(p)
    rec = p.record()
    w = wind.for_turbine(p, 16.0, 1, 800.0)
    simulator.simulate(p, w, 800.0, 0.01, plant=plant, record=rec)  # compile / load
    times = []
    for _ in range(7):
        t0 = time.perf_counter()
        simulator.simulate(p, w, 800.0, 0.01, plant=plant, record=rec)
        times.append(time.perf_counter() - t0)
    out["ours_compiled_per_step"] = sorted(times)[3] / 80000
    # (b) the same Python loop calling our Numba law (5 MW-like rotor model and our USFLOWT law: the
    # cost measured is the loop + the law call; the rotor model's numbers do not change it)
    state, inputs, outputs = new_state(), np.zeros(N_INPUTS), np.zeros(N_OUTPUTS)
    ww = wind.generate(16.0, 1, steps * 0.01, 0.01, "B", rotor_radius=89.15, hub_height=119.0)
    rotor = dict(radius=89.15, inertia=p["rotor_inertia"] + p["gearbox_ratio"] ** 2 * p["generator_inertia"],
                 gearbox=p["gearbox_ratio"], efficiency=1.0, rho=1.225)
    perf = _performance(p.performance_table_path)

    def call_law(st):
        inputs[I.time] = st["t"]
        inputs[I.dt] = st["dt"]
        inputs[I.generator_speed] = st["gen_speed"]
        inputs[I.rotor_speed] = st["rot_speed"]
        inputs[I.blade_pitch] = st["bld_pitch"]
        inputs[I.generator_torque] = st["gen_torque"]
        inputs[I.generator_power] = st["gen_speed"] * st["gen_torque"] * st["gen_eff"]
        inputs[I.hub_wind_speed] = st["ws"]
        law.step(rec, state, inputs, outputs)
        return float(outputs[O.torque_command]), float(outputs[O.pitch_command])

    t = ww.time[:steps + 1]
    v = ww.speed[:steps + 1]
    sec, n, _ = python_loop(call_law, t, v, rotor, perf, init_rpm=9.0)
    out["ours_python_loop_law_per_step"] = sec / n
    # (c) the same loop calling our built DISCON library
    try:
        from discon_py.harness.library import Library
        lib = Library()
        swap = np.zeros(3300, dtype=np.float32)
        swap[128] = 3300
        write = _swap_writer(swap)
        outname = str(Path(tempfile.mkdtemp(prefix="discon_py_bench_")) / "case.SrvD")
        first = [True]

        def call_lib(st):
            write(st)
            lib.call(swap, 0 if first[0] else 1, str(PARAMS), outname)
            first[0] = False
            return float(swap[46]), float(swap[44])

        sec, n, _ = python_loop(call_lib, t, v, rotor, perf, init_rpm=9.0)
        out["ours_python_loop_library_per_step"] = sec / n
    except Exception as e:  # noqa: BLE001
        out["ours_python_loop_library_per_step"] = float("nan")
        out["library_note"] = f"{type(e).__name__}: {e}"
    return out


# ------------------------------------------------------------------ main
def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--skip-full", action="store_true", help="skip the 780-case run")
    ap.add_argument("--rosco-subprocess", nargs=3, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.rosco_subprocess:
        _rosco_subprocess(args.rosco_subprocess[0], int(args.rosco_subprocess[1]), args.rosco_subprocess[2])
        return
    from discon_py.study import runner as study
    cpu = next((line.split(":", 1)[1].strip() for line in Path("/proc/cpuinfo").read_text().splitlines()
                if line.startswith("model name")), platform.processor())
    print(f"machine: {cpu}, {os.cpu_count()} cores, Python {platform.python_version()}, "
          f"load average {os.getloadavg()[0]:.2f} at start")
    cut = study.StudySpec(speeds=(12.0, 18.0, 24.0), seeds=(1, 2))
    mid = study.StudySpec(seeds=(1, 2))
    plan = [(cut, "serial", None), (cut, "process", 1), (cut, "process", 2), (mid, "process", 1), (mid, "process", 2)]
    if not args.skip_full:
        plan.append((study.StudySpec(), "process", 2))
    rows = []
    reference = {}
    for spec, engine, workers in plan:
        result, wall, mem = run(spec, engine, workers)
        n = len(result.rows)
        name = f"{n} cases, {engine}" + (f", {workers} worker(s)" if workers else " (in this process)")
        rows.append((name, n, wall, mem, result.case_seconds, workers or 1, engine))
        if n in reference:
            same = all(a == b or (isinstance(a, float) and math.isnan(a) and math.isnan(b))
                       for x, y in zip(reference[n], result.rows) for a, b in zip(x.values(), y.values()))
            print(f"  {name}: rows bit-identical to the first run of this grid: {same}")
        else:
            reference[n] = result.rows
        bad = sum(r["status"] != "ok" for r in result.rows)
        print(f"  {name}: {wall:.1f} s wall, tuning {result.tuning_seconds:.1f} s, {bad} diverged, "
              f"load average {os.getloadavg()[0]:.2f}")
    print(f"\n  {'run':40s} {'cases':>5s} {'wall [s]':>9s} {'per case [ms]':>14s} {'case time [s]':>14s} "
          f"{'peak RSS [MB]':>14s}")
    for name, n, wall, mem, cs, _, _ in rows:
        print(f"  {name:40s} {n:5d} {wall:9.2f} {1000 * wall / n:14.1f} {cs:14.2f} {mem:14.0f}")
    by = {(r[1], r[5], r[6]): r for r in rows}
    for n in (60, 260):
        one, two = by[(n, 1, "process")][2], by[(n, 2, "process")][2]
        print(f"  {n} cases: 2 workers vs 1 worker {one / two:.2f}x")
    two_worker = [(r[1], r[2]) for r in rows if r[5] == 2 and r[6] == "process"]
    if len(two_worker) >= 2:
        n_, t_ = np.array(two_worker, dtype=float).T
        b, a = np.polyfit(n_, t_, 1)
        print(f"  2 workers, least-squares t = a + b n over {', '.join(str(int(x)) for x in n_)} cases: "
              f"a = {a:.1f} s fixed, b = {1000 * b:.1f} ms per case ({1 / b:.1f} cases/s)")
    one_worker = [(r[1], r[2]) for r in rows if r[5] == 1 and r[6] == "process"]
    if len(one_worker) >= 2:
        n_, t_ = np.array(one_worker, dtype=float).T
        b, a = np.polyfit(n_, t_, 1)
        print(f"  1 worker, t = a + b n over {', '.join(str(int(x)) for x in n_)} cases: a = {a:.1f} s, "
              f"b = {1000 * b:.1f} ms per case")
    if not args.skip_full:
        full = rows[-1]
        print(f"  target: whole study <= 180 s and peak memory < 1024 MB: {full[2]:.1f} s, {full[3]:.0f} MB "
              f"-> {'met' if full[2] <= 180 and full[3] < 1024 else 'NOT met'}")
    print("\nper-step cost (microseconds per controller step):")
    c = per_step_comparison()
    print(f"  {c['toolbox']}")
    print(f"  ROSCO equivalent, LoggingLevel 0: Python loop (toolbox's 1-DOF rotor, Cp lookup, state dict, "
          f"avrSWAP) + ROSCO libdiscon.so via ctypes   {1e6 * c['rosco_loop_per_step']:8.2f}")
    print(f"    of which the bare ctypes DISCON call                                          "
          f"{1e6 * c['rosco_bare_call']:8.2f}")
    print(f"  ROSCO equivalent, DISCON.IN as shipped (LoggingLevel 1: a .dbg line per call)         "
          f"{1e6 * c['rosco_loop_per_step_logging']:8.2f}")
    print(f"    of which the bare ctypes DISCON call                                          "
          f"{1e6 * c['rosco_bare_call_logging']:8.2f}")
    print(f"  ours: same Python loop + discon_py Numba law (USFLOWT detune_comp_ptfm)               "
          f"{1e6 * c['ours_python_loop_law_per_step']:8.2f}")
    print(f"  ours: same Python loop + discon_py DISCON library via cffi                            "
          f"{1e6 * c['ours_python_loop_library_per_step']:8.2f}")
    print(f"  ours: compiled closed loop (plant + law every step, study's path)                      "
          f"{1e6 * c['ours_compiled_per_step']:8.2f}")
    print(f"  ratio ROSCO equivalent / ours compiled loop: {c['rosco_loop_per_step'] / c['ours_compiled_per_step']:.0f}x;"
          f" ROSCO equivalent / ours in the same Python loop: "
          f"{c['rosco_loop_per_step'] / c['ours_python_loop_law_per_step']:.2f}x (law), "
          f"{c['rosco_loop_per_step'] / c['ours_python_loop_library_per_step']:.2f}x (library)")


if __name__ == "__main__":
    main()
