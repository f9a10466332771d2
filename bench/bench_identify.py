"""Wall time of ``discon-py identify`` on a floating model with an empty cache (every OpenFAST run made), and
with the cache full (every run reused), against the issue's target of 10 minutes on 2 cores.

    OPENFAST=.../openfast .venv/bin/python bench/bench_identify.py [--model MODEL.fst] [--jobs 2]

(default model: ROSCO's IEA-15-240-RWT-UMaineSemi, merged into params/iea15mw_volturnus.yaml; the written
files go to a temporary folder.)
"""
from __future__ import annotations

import argparse
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TARGET_SECONDS = 600.0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", default=None)
    ap.add_argument("--merge", default=str(ROOT / "params" / "iea15mw_volturnus.yaml"))
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    args = ap.parse_args()
    if args.model is None:
        from discon_py.openfast import rosco_files
        args.model = str(rosco_files.umaine_semi_model())
    exe = Path(sys.executable).with_name("discon-py")
    with tempfile.TemporaryDirectory() as tmp:
        figures = []
        for label in ("empty cache", "full cache"):
            start = time.perf_counter()
            cpu = os.times()
            subprocess.run([str(exe), "identify", args.model, "-o", f"{tmp}/plant.yaml", "--merge", args.merge,
                            "--cache", f"{tmp}/cache", "--jobs", str(args.jobs), "--no-progress"], check=True)
            after = os.times()
            figures.append((label, time.perf_counter() - start,
                            after.children_user + after.children_system - cpu.children_user - cpu.children_system))
    print(f"machine: {platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}; "
          f"model {Path(args.model).name}, --jobs {args.jobs}")
    for label, wall, cpu_seconds in figures:
        print(f"  {label}: {wall:.1f} s wall, {cpu_seconds:.1f} s CPU of OpenFAST and Python")
    met = figures[0][1] <= TARGET_SECONDS
    print(f"target: {TARGET_SECONDS:.0f} s wall with an empty cache: {'met' if met else 'not met'}")


if __name__ == "__main__":
    main()
