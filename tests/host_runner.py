"""Compile and run the C test host ``tests/c/host.c``, which loads the built
library through ``dlopen`` and calls ``DISCON`` as ServoDyn does, and parse
what it prints (one ``R`` line per call, ``L``/``M``/``N``/``V``/``TIMING``
lines for loads, memory, log line counts, violations and timings).

Used by the tests and by the library benchmarks under bench/.
"""
from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import numpy as np


def host_source() -> Path:
    """``tests/c/host.c``: the C host behaving like ServoDyn."""
    path = Path(__file__).resolve().parent / "c" / "host.c"
    if not path.exists():
        raise FileNotFoundError(f"{path}: the C test host ships with the source tree only")
    return path


def compile_host(output_dir: str | os.PathLike, cc: str | None = None) -> Path:
    """Compile the C test host with the system compiler; returns the executable."""
    cc = cc or os.environ.get("CC") or shutil.which("cc") or "cc"
    out = Path(output_dir) / "discon_host"
    subprocess.run([cc, "-O2", "-Wall", "-o", str(out), str(host_source()), "-ldl", "-lpthread", "-lm"],
                   check=True, capture_output=True, text=True)
    return out


class HostCall:
    """One ``R`` line of the host's output: a DISCON call."""

    __slots__ = ("turbine", "istatus", "fail", "seconds", "values", "message")

    def __init__(self, line: str):
        head, _, message = line.partition(" | ")
        parts = head.split()
        self.turbine, self.istatus, self.fail = int(parts[1]), int(parts[2]), int(parts[3])
        self.seconds = float(parts[4])
        self.values = np.array([float(x) for x in parts[5:]], dtype=np.float32)
        self.message = message

    def __repr__(self) -> str:
        return (f"HostCall(turbine={self.turbine}, istatus={self.istatus}, fail={self.fail}, "
                f"values={self.values.tolist()}, message={self.message!r})")


class HostRun:
    """Parsed output of one host run."""

    def __init__(self, text: str, returncode: int, stdout: str, stderr: str):
        self.text, self.returncode, self.stdout, self.stderr = text, returncode, stdout, stderr
        self.calls = [HostCall(line) for line in text.splitlines() if line.startswith("R ")]
        self.loads = [float(line.split()[1]) for line in text.splitlines()
                      if line.startswith("L ") and line.split()[1] != "error"]
        self.rss_kb = [int(line.split()[1]) for line in text.splitlines() if line.startswith("M ")]
        self.line_counts = [int(line.split()[1]) for line in text.splitlines() if line.startswith("N ")]
        self.violations = [line for line in text.splitlines() if line.startswith("V ")]
        self.timings = [line.split()[1:] for line in text.splitlines() if line.startswith("TIMING ")]
        self.loop_means = [line.split()[1:] for line in text.splitlines() if line.startswith("LOOPMEAN ")]

    def of(self, turbine: int) -> list[HostCall]:
        return [c for c in self.calls if c.turbine == turbine]


def run_host(host: str | os.PathLike, library: str | os.PathLike, script: str, workdir: str | os.PathLike,
             env: dict | None = None, timeout: float = 300.0, name: str = "script") -> HostRun:
    """Run the C host on ``script`` (text) in ``workdir``; returns the parsed output."""
    workdir = Path(workdir)
    script_path = workdir / f"{name}.txt"
    out_path = workdir / f"{name}.out"
    script_path.write_text(script)
    proc = subprocess.run([str(host), str(library), str(script_path), str(out_path)], cwd=workdir, env=env,
                          capture_output=True, text=True, timeout=timeout)
    text = out_path.read_text() if out_path.exists() else ""
    return HostRun(text, proc.returncode, proc.stdout, proc.stderr)
