"""Running OpenFAST (and TurbSim) as a subprocess, with a progress indication.

:func:`run_openfast` starts the executable in the case folder, copies
everything it prints to a log file (``<name>.log``), and follows its status
lines (``Time: 12.5 of 400 seconds.``, rewritten in place with carriage
returns every ``SttsTime`` simulated seconds) to drive a progress bar (tqdm,
on stderr) or a caller's callback.  A run that fails (non-zero exit status,
or no ``terminated normally`` at the end) raises :class:`OpenFASTError` with
the first error of its output and the log's path.

Finding the error: OpenFAST prints warnings and errors alike as paragraphs
``Routine:Routine:...:message`` wrapped at 98 columns; the error is the
paragraph just before ``OpenFAST encountered an error ...`` (warnings come
before it).  Lacking that marker, the first line naming an error is used.
"""
from __future__ import annotations

import os
import re
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

PROGRESS = re.compile(rb"Time:\s*([-+0-9.Ee]+)\s+of\s+([-+0-9.Ee]+)\s+seconds")
FAILURE_MARKERS = ("encountered an error", "Aborting OpenFAST", "Aborting TurbSim")
NORMAL_END = "terminated normally"
WRAP_WIDTH = 98  # OpenFAST's message width: a line this long was broken inside a word


class OpenFASTError(RuntimeError):
    """An OpenFAST or TurbSim run failed: ``first_error`` from its output, ``log`` its path."""

    def __init__(self, label: str, first_error: str, log: Path, returncode: int | None):
        self.label, self.first_error, self.log, self.returncode = label, first_error, Path(log), returncode
        status = f"exit status {returncode}" if returncode is not None else "no normal termination"
        super().__init__(f"{label} failed ({status}): {first_error} (log: {self.log})")


@dataclass(frozen=True)
class RunResult:
    """A finished run: the log, the wall-clock time (s) and the last status time (s)."""

    log: Path
    wall_seconds: float
    simulated_seconds: float


def _paragraphs(lines: list[str]) -> list[tuple[int, str]]:
    """(index of the first line, text) of each block of non-blank lines, wrapped lines joined."""
    out, block, start = [], [], 0
    for i, line in enumerate(lines + [""]):
        if line.strip():
            if not block:
                start = i
            block.append(line.rstrip())
            continue
        if block:
            text = block[0].strip()
            for prev, nxt in zip(block, block[1:]):
                text += ("" if len(prev) >= WRAP_WIDTH else " ") + nxt.strip()
            out.append((start, text))
            block = []
    return out


def first_error(output: str) -> str:
    """The first error message in an OpenFAST/TurbSim output (see the module docstring)."""
    lines = [seg for raw in output.splitlines() for seg in raw.split("\r")]
    paragraphs = _paragraphs(lines)
    for k, (_, text) in enumerate(paragraphs):
        if any(m in text for m in FAILURE_MARKERS):
            for _, before in reversed(paragraphs[:k]):
                if not before.startswith("Time:") and "Running " not in before:
                    return before
            return text
    for _, text in paragraphs:
        low = text.lower()
        if "error" in low and not low.startswith("warning"):
            return text
    tail = [t for _, t in paragraphs]
    return tail[-1] if tail else "no output"


def run_executable(command: list[str], cwd: Path, log: Path, label: str,
                   on_progress: Callable[[float, float], None] | None = None,
                   success_text: str | None = NORMAL_END) -> RunResult:
    """Run ``command`` in ``cwd`` writing its output to ``log``; ``on_progress(t, tmax)`` on each
    status line; :class:`OpenFASTError` unless it exits 0 (and prints ``success_text``)."""
    log = Path(log)
    start = time.perf_counter()
    last = 0.0
    buffer = b""
    with open(log, "wb") as sink:
        proc = subprocess.Popen(command, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                stdin=subprocess.DEVNULL)
        assert proc.stdout is not None
        while True:
            chunk = proc.stdout.read1(65536) if hasattr(proc.stdout, "read1") else proc.stdout.read(4096)
            if not chunk:
                break
            sink.write(chunk)
            buffer = (buffer + chunk)[-4096:]
            matches = list(PROGRESS.finditer(buffer))
            if matches:
                t, total = float(matches[-1].group(1)), float(matches[-1].group(2))
                buffer = buffer[matches[-1].end():]
                if t != last:
                    last = t
                    if on_progress is not None:
                        on_progress(t, total)
        returncode = proc.wait()
    text = log.read_text(errors="replace")
    ok = returncode == 0 and (success_text is None or success_text in text)
    if not ok:
        raise OpenFASTError(label, first_error(text), log, returncode if returncode != 0 else None)
    return RunResult(log, time.perf_counter() - start, last)


def run_openfast(fst: str | os.PathLike, executable: str | os.PathLike | None = None,
                 progress: bool = True, description: str = "OpenFAST", tmax: float | None = None) -> RunResult:
    """Run OpenFAST on ``fst`` in its folder (log ``<stem>.log`` beside it), with a tqdm bar in
    simulated seconds (of ``tmax``, until OpenFAST's first status line says) when ``progress``."""
    from .discovery import find_openfast

    fst = Path(fst).resolve()
    exe = Path(executable) if executable is not None else find_openfast()
    log = fst.with_suffix(".log")
    if not progress:
        return run_executable([str(exe), fst.name], fst.parent, log, "OpenFAST")
    from tqdm import tqdm
    with tqdm(total=float(tmax) if tmax else 1.0, unit="s", desc=description, file=sys.stderr, dynamic_ncols=True,
              bar_format="{desc}: {percentage:3.0f}%|{bar}| {n:.0f}/{total:.0f} simulated s "
                         "[{elapsed}<{remaining}]") as bar:
        def update(t: float, total: float) -> None:
            if bar.total != total:
                bar.total = total
            bar.n = t
            bar.refresh()
        return run_executable([str(exe), fst.name], fst.parent, log, "OpenFAST", update)
