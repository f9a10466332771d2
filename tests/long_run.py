"""A long run of one turbine in the C host (tests/c/host.c): the script and what its output says.

One turbine (A) is stepped at RATE Hz for HOURS simulated hours on inputs that
are sinusoids of the time (no two of them periodic together), with its
resident memory read every simulated minute (the host's ``rss``: VmRSS of
/proc/self/status).  Then A writes a checkpoint, a second turbine (B) is
restored from it in the same process (a fresh start at the same state), and
both are stepped COMPARE more calls on the same inputs: their commands must be
the same, bit for bit.  Used by tests/test_library_long_run.py (1 simulated
hour) and bench/bench_long_run.py (24 hours, 6.9 million calls).
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from host_runner import HostCall, HostRun


def signals(ps) -> list[tuple[int, float, float, float]]:
    """(record, mean, amplitude, rad/s) of every input of the law, around rated."""
    rated = ps["rated_rotor_speed"] * ps["gearbox_ratio"]
    gb = ps["gearbox_ratio"]
    return [
        (20, rated, 0.06 * rated, 0.2113), (21, rated / gb, 0.06 * rated / gb, 0.2113),
        (4, 0.1, 0.05, 0.1931), (23, 0.9 * ps["rated_generator_torque"], 0.05 * ps["rated_generator_torque"], 0.0713),
        (27, 15.0, 2.0, 0.0517), (1005, 0.0, 0.05, 0.2290), (1011, 0.0, 0.0115, 0.2290 * 1.0001),
        (83, 0.0, 0.003, 0.2291), (53, 0.0, 0.3, 0.2289),
        (15, 0.95 * ps["rated_power"], 0.02 * ps["rated_power"], 0.0311),
        (30, 1e7, 3e6, 0.9121), (31, 1e7, 3e6, 0.9122), (32, 1e7, 3e6, 0.9123), (60, np.pi, np.pi, 0.9127),
    ]


def script(ps, infile: Path, root: Path, hours: float, rate: float, compare: int) -> str:
    dt = 1.0 / rate
    per_minute = int(round(60 * rate))
    minutes = int(round(hours * 60))
    sig = signals(ps)
    setup = [f"signal {r} {m!r} {a!r} {w!r}" for r, m, a, w in sig]
    lines = ["load", f"turbine 0 {infile} {root}A", "watch 45 47", *setup, *[f"set {r} {m!r}" for r, m, _, _ in sig],
             f"set 3 {dt!r}", "step 0", f"quiet {per_minute - 1} {dt!r}", "rss",
             f"repeat {minutes - 1}", f"quiet {per_minute} {dt!r}", "rss", "end",
             "step -8",
             f"turbine 1 {root}A.discon_py.chkp {root}B", "watch 45 47", *setup, f"set 3 {dt!r}", "sameclock 0",
             "step -9",
             "echo A", "use 0", f"quiet {compare} {dt!r} 1", "echo B", "use 1", f"quiet {compare} {dt!r} 1",
             "echo end", "use 0", "step -1", "use 1", "step -1"]
    return "\n".join(lines) + "\n"


@dataclass
class LongRun:
    run: HostRun
    calls: int               # calls of A before the checkpoint
    failed: int              # of them, answering aviFAIL != 0
    rss_kb: list[int]        # after each simulated minute
    a: np.ndarray            # A's commands after the checkpoint
    b: np.ndarray            # B's, restored from it
    last: HostCall           # A's last call before the checkpoint


def parse(run: HostRun, watch_records: int = 2) -> LongRun:
    lines = run.text.splitlines()
    q = [line.split() for line in lines if line.startswith("Q ")]
    before = q[:-2]  # the two after the restore are the comparison's
    marks = {name: lines.index(f"E {name}") for name in ("A", "B", "end")}

    def commands(first: int, last: int) -> np.ndarray:
        return np.array([HostCall(line).values for line in lines[first:last] if line.startswith("R ")],
                        dtype=np.float32)
    last_r = [line for line in lines[:marks["A"]] if line.startswith("R ")]
    return LongRun(run, 1 + sum(int(x[2]) for x in before), sum(int(x[3]) for x in before), run.rss_kb,
                   commands(marks["A"], marks["B"]), commands(marks["B"], marks["end"]), HostCall(last_r[-3]))
