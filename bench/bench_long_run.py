"""Benchmark: one turbine stepped for 24 simulated hours at 80 Hz (6.9 million calls) in the C host.

    .venv/bin/python bench/bench_long_run.py [--hours H] [--rate HZ] [--write]

The run of tests/long_run.py (the script of tests/test_library_long_run.py):
the full USFLOWT law with its log on (a row per simulated second, the log
capped at DISCON_PY_LOG_MAX_BYTES = 20 MB here so that it rotates), from the
YAML file and from its pack, one after the other in fresh host processes.
Reported: wall time and wall time per call (the host's own work included:
14 sinusoids and the record checks of tests/c/host.c per call), resident
memory after the first simulated minute and its largest growth after it, the
log's two files, and whether the turbine restored from the checkpoint at the
end steps bit-identically beside the running one for two simulated minutes.

``--write`` appends the Markdown summary to BENCHMARKS.md.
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

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))
sys.path.insert(0, str(ROOT / "tests"))

import long_run  # noqa: E402
from host_runner import compile_host, run_host  # noqa: E402
from library_support import full_features  # noqa: E402

from discon_py.discon.build import build_library  # noqa: E402
from discon_py.discon.pack import write_pack  # noqa: E402
from discon_py.params.parameter_file import load  # noqa: E402

LOG_CAP = 20_000_000
COMPARE = 9600


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--hours", type=float, default=24.0)
    ap.add_argument("--rate", type=float, default=80.0)
    ap.add_argument("--write", action="store_true")
    args = ap.parse_args()
    work = Path(tempfile.mkdtemp(prefix="bench_long_run_"))
    library = build_library()
    host = compile_host(work)
    ps = full_features(load(ROOT / "params" / "usflowt.yaml"), log_enabled=True, log_decimation=int(args.rate))
    yaml_path = work / "long.yaml"
    ps.write(yaml_path)
    dpk = write_pack(yaml_path, work / "long.dpk")
    load_before = " ".join(Path("/proc/loadavg").read_text().split()[:3])
    rows = []
    for form, infile in (("YAML", yaml_path), ("pack", dpk)):
        root = work / form
        t0 = time.perf_counter()
        run = run_host(host, library, long_run.script(ps, infile, root, args.hours, args.rate, COMPARE), work,
                       env=dict(os.environ, DISCON_PY_LOG_MAX_BYTES=str(LOG_CAP)), timeout=7200, name=form)
        wall = time.perf_counter() - t0
        if run.returncode != 0:
            raise SystemExit(f"{form}: host failed: {run.stderr[-2000:]}")
        r = long_run.parse(run)
        log = Path(f"{root}A.discon_py.tsv")
        sizes = [p.stat().st_size for p in (log.with_name(log.name + ".1"), log) if p.exists()]
        total_calls = r.calls + 2 * COMPARE
        rows.append((form, r.calls, r.failed, wall, 1e9 * wall / total_calls, r.rss_kb[0],
                     max(r.rss_kb) - r.rss_kb[0], sizes, bool(np.array_equal(r.a, r.b)) and r.a.shape == (COMPARE, 2)))
    load_after = " ".join(Path("/proc/loadavg").read_text().split()[:3])
    cpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    model = next((line.split(":", 1)[1].strip() for line in cpu.splitlines() if line.startswith("Model name")), "?")
    lines = [
        "",
        f"## bench/bench_long_run.py: {args.hours:g} simulated hours at {args.rate:g} Hz in the C host",
        "",
        f"Command: `.venv/bin/python bench/bench_long_run.py --hours {args.hours:g} --rate {args.rate:g}"
        f"{' --write' if args.write else ''}`",
        f"Machine: {os.cpu_count()} cores, `lscpu`: {model}; {platform.system()} {platform.release()}, Python "
        f"{platform.python_version()}; load average {load_before} at the start, {load_after} at the end.",
        "",
        "| parameter file | calls | failed | wall (s) | wall per call (ns) | RSS after 1 min (kB) | "
        "RSS growth after (kB) | log files (bytes) | restored = running |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- |",
        *[f"| {form} | {calls:,} | {failed} | {wall:.1f} | {per:.0f} | {rss0} | {growth} | "
          f"{' + '.join(f'{s:,}' for s in sizes)} | {'yes' if same else '**no**'} |"
          for form, calls, failed, wall, per, rss0, growth, sizes, same in rows],
        "",
    ]
    text = "\n".join(lines)
    print(text)
    if args.write:
        with open(ROOT / "BENCHMARKS.md", "a") as f:
            f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
