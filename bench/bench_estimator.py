"""Benchmark: one DISCON call with ROSCO's own NREL 5 MW DISCON.IN (TSR tracking on the extended
Kalman filter's wind estimate, peak shaving, setpoint smoother), discon_py's library against
ROSCO 2.10.6's libdiscon.so, the same file (LoggingLevel 0) and inputs, alternating in one run.

    .venv/bin/python bench/bench_estimator.py [--calls N] [--repeats R]

Runs through the C test host like bench_library.py (ServoDyn-like: dlopen, 3300 records,
pitch and torque fed back); generator speed 122.9 +- 3 rad/s and hub wind 15 +- 1 m/s
(sinusoids), so the rotor crosses rated and the estimator runs.
"""
from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_library import ROSCO_LIB, build_library, compile_host, rosco_input, run_host, timing, turbine_lines  # noqa


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--calls", type=int, default=1_000_000)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    work = Path(tempfile.mkdtemp(prefix="bench_estimator_"))
    library = build_library()
    host = compile_host(work)
    infile = rosco_input(work)
    results = {"discon_py": [], "rosco": []}
    for r in range(args.repeats):
        for kind, lib in (("discon_py", library), ("rosco", ROSCO_LIB)):
            text = "\n".join(["load", *turbine_lines(0, infile, work / f"{kind}{r}", "rosco"),
                              f"time {args.calls} 0.0125", "step -1"]) + "\n"
            run = run_host(host, lib, text, work, env=dict(os.environ, DISCON_PY_STEP="compiled"),
                           name=f"{kind}{r}", timeout=3600)
            if run.returncode != 0 or not run.timings:
                raise SystemExit(f"{kind}: host failed: {run.stderr[-2000:]}")
            t = timing(run)
            assert t["fails"] == 0, (kind, t)
            results[kind].append(t)
    print(f"{args.calls} calls x {args.repeats} repeats, NREL-5MW DISCON.IN (WE_Mode 2, VS_ControlMode 2, PS_Mode 1)")
    print("| library | mean (ns) | p50 | p99 | p99.9 | max |")
    print("| --- | --- | --- | --- | --- | --- |")
    for kind, rows in results.items():
        med = {k: statistics.median(x[k] for x in rows) for k in ("mean", "p50", "p99", "p999", "max")}
        print(f"| {kind} | {med['mean']:.0f} | {med['p50']:.0f} | {med['p99']:.0f} | {med['p999']:.0f} | "
              f"{med['max']:.0f} |")
    ratio = statistics.median(x["mean"] for x in results["discon_py"]) / statistics.median(
        x["mean"] for x in results["rosco"])
    print(f"discon_py / ROSCO mean: {ratio:.3f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
