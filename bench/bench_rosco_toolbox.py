"""Per-step cost of ROSCO's own toolbox simulator stepping ROSCO's library, against ours.

ROSCO's toolbox (``rosco.toolbox.sim.Sim``: a 1-DOF rotor model in Python
calling ``libdiscon.so`` through ctypes every step) needs the toolbox's full
dependency set (scipy, pandas, openfast_io, pyzmq...), which the project's
venv deliberately does not carry (rosco is installed there with --no-deps).
So the benchmark runs ROSCO's simulator in a separate environment and ours in
this one, in the same run:

    python3 -m venv /tmp/rosco-venv && /tmp/rosco-venv/bin/pip install rosco==2.10.6
    .venv/bin/python bench/bench_rosco_toolbox.py --rosco-python /tmp/rosco-venv/bin/python

ROSCO side: its NREL 5 MW turbine loaded from the shipped OpenFAST model and
Cp_Ct_Cq table, its shipped NREL 5 MW DISCON.IN with LoggingLevel 0, a wind
ramp 11 -> 20 m/s sampled at dt = 0.025 s, ``Sim.sim_ws_series``; the time
is the wall clock of that call divided by its steps.  Our side: the same
wind ramp on params/nrel5mw_oc3.yaml (rotor and platform, as-is gains) with
the compiled closed loop of ``discon_py.sim.simulator`` at the same dt.  Note that
ROSCO's model is a rigid rotor only, ours adds the platform and its actuators (ABM4/RK4).
"""
from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

ROSCO_SCRIPT = r'''
import contextlib, io, json, os, re, sys, time
import numpy as np
import rosco
from rosco import discon_lib_path
from rosco.toolbox import turbine as T, sim as S, control_interface as CI
from rosco.toolbox.inputs.validation import load_rosco_yaml
work, duration, dt, repeats = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4])
ex = os.path.join(os.path.dirname(os.path.dirname(rosco.__file__)), "Examples")
tune = os.path.join(ex, "Tune_Cases")
case = os.path.join(ex, "Test_Cases", "NREL-5MW")
with contextlib.redirect_stdout(io.StringIO()):
    inps = load_rosco_yaml(os.path.join(tune, "NREL5MW.yaml"))
    pp = inps["path_params"]
    turb = T.Turbine(inps["turbine_params"])
    cp = os.path.join(case, "Cp_Ct_Cq.NREL5MW.txt")
    turb.load_from_fast(pp["FAST_InputFile"], os.path.join(tune, pp["FAST_directory"]), rot_source="txt",
                        txt_filename=cp)
with open(os.path.join(case, "DISCON.IN")) as f:
    text = f.read()
text = re.sub(r"^\s*\d+(\s+! LoggingLevel)", r"0\1", text, flags=re.M)
text = re.sub(r'"Cp_Ct_Cq.NREL5MW.txt"', '"' + cp + '"', text)
infile = os.path.join(work, "DISCON.IN")
with open(infile, "w") as f:
    f.write(text)
t = np.arange(0.0, duration, dt)
ws = 11.0 + 9.0 * t / duration
times = []
for r in range(repeats):
    with contextlib.redirect_stdout(io.StringIO()):
        ci = CI.ControllerInterface(discon_lib_path, param_filename=infile, sim_name=os.path.join(work, f"s{r}"))
        sim = S.Sim(turb, ci)
        t0 = time.perf_counter()
        sim.sim_ws_series(t, ws, rotor_rpm_init=10)  # unloads the library at its end
        times.append(time.perf_counter() - t0)
print(json.dumps({"steps": int(t.size), "seconds": times, "max_gen_speed": float(np.max(sim.gen_speed))}))
'''


def rosco_side(python: str, duration: float, dt: float, repeats: int) -> dict:
    with tempfile.TemporaryDirectory() as work:
        run = subprocess.run([python, "-c", ROSCO_SCRIPT, work, str(duration), str(dt), str(repeats)],
                             capture_output=True, text=True, timeout=3600)
    lines = [ln for ln in run.stdout.splitlines() if ln.startswith("{")]
    if run.returncode != 0 or not lines:
        raise SystemExit(f"ROSCO toolbox simulation failed:\n{run.stderr[-3000:]}\n{run.stdout[-2000:]}")
    return json.loads(lines[-1])


def ours(duration: float, dt: float, repeats: int) -> dict:
    import numpy as np

    from discon_py.params.parameter_file import load
    from discon_py.sim.simulator import simulate
    from discon_py.sim.wind import WindSeries

    ps = load(ROOT / "params" / "nrel5mw_oc3.yaml")
    t = np.arange(0.0, duration + dt, dt)
    wind = WindSeries(t, 11.0 + 9.0 * t / duration)
    simulate(ps, wind, duration=duration, dt_plant=dt, dt_controller=dt)  # compile / load the cache
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        simulate(ps, wind, duration=duration, dt_plant=dt, dt_controller=dt)
        times.append(time.perf_counter() - t0)
    return {"steps": int(round(duration / dt)), "seconds": times}


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--rosco-python", required=True, help="python of an environment with rosco and its deps")
    ap.add_argument("--duration", type=float, default=400.0)
    ap.add_argument("--dt", type=float, default=0.025)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    r = rosco_side(args.rosco_python, args.duration, args.dt, args.repeats)
    o = ours(args.duration, args.dt, args.repeats)
    r_us = statistics.median(r["seconds"]) / r["steps"] * 1e6
    o_us = statistics.median(o["seconds"]) / o["steps"] * 1e6
    print(f"wind ramp 11 -> 20 m/s, {args.duration:g} s at dt = {args.dt:g} s ({r['steps']} steps), "
          f"median of {args.repeats} runs")
    print(f"ROSCO 2.10.6 toolbox Sim.sim_ws_series + libdiscon.so (NREL 5 MW, LoggingLevel 0): "
          f"{r_us:.2f} us per step")
    print(f"discon_py simulate() compiled closed loop (NREL 5 MW on OC3, law every step): "
          f"{o_us:.3f} us per step")
    print(f"ratio ROSCO toolbox / discon_py: {r_us / o_us:.0f} x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
