"""`discon-py study`: parse the grid and the engine from the command line, run the study,
write the report.
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

from ..errors import StudyError
from ..params import parameter_file
from ..tuning import variants
from . import report
from .executors import EngineError
from .runner import DISCARD, DT, DURATION, SEEDS, SPEEDS, STUDY_CONTROLLERS, StudySpec, run_study


# ---------------------------------------------------------------------- CLI
def parse_speeds(text: str | None) -> tuple[float, ...]:
    """"12,16,20" or "12:24" (inclusive, step 1) or "12:24:2"; None -> 12..24."""
    if text is None or not str(text).strip():
        return SPEEDS
    out: list[float] = []
    for part in str(text).split(","):
        part = part.strip()
        if not part:
            continue
        if ":" in part:
            bits = [float(b) for b in part.split(":")]
            if len(bits) not in (2, 3) or (len(bits) == 3 and bits[2] <= 0):
                raise ValueError(f"bad speed range {part!r}: use start:stop or start:stop:step")
            step = bits[2] if len(bits) == 3 else 1.0
            n = int(math.floor((bits[1] - bits[0]) / step + 1e-9)) + 1
            out.extend(bits[0] + i * step for i in range(max(n, 0)))
        else:
            out.append(float(part))
    if not out:
        raise ValueError(f"no wind speed in {text!r}")
    return tuple(dict.fromkeys(out))


def parse_seeds(text) -> tuple[int, ...]:
    """"6" -> seeds 1..6; "1,4,5" -> those seeds."""
    if text is None:
        return SEEDS
    text = str(text).strip()
    if "," in text:
        seeds = tuple(dict.fromkeys(int(s) for s in text.split(",") if s.strip()))
    else:
        n = int(text)
        if n < 1:
            raise ValueError(f"--seeds must be >= 1, found {n}")
        seeds = tuple(range(1, n + 1))
    if not seeds:
        raise ValueError(f"no seed in {text!r}")
    return seeds


def parse_controllers(text: str | None) -> tuple[str, ...]:
    """Comma list of names or the paper's labels; None -> all ten."""
    if text is None or not str(text).strip():
        return STUDY_CONTROLLERS
    out = []
    for part in str(text).split(","):
        if not part.strip():
            continue
        v = variants.lookup(part)
        if not isinstance(v, variants.ControllerVariant):
            raise ValueError(f"controller {part!r} is not one of the study's: {', '.join(STUDY_CONTROLLERS)}")
        out.append(v.name)
    return tuple(dict.fromkeys(out))


def spec_from_args(args: argparse.Namespace) -> StudySpec:
    return StudySpec(
        speeds=parse_speeds(getattr(args, "speeds", None)),
        seeds=parse_seeds(getattr(args, "seeds", None)),
        duration=float(getattr(args, "duration", None) or DURATION),
        discard=float(DISCARD if getattr(args, "transient", None) is None else args.transient),
        controllers=parse_controllers(getattr(args, "controllers", None)),
        dt_plant=float(getattr(args, "dt", None) or DT),
        dt_controller=getattr(args, "dt_controller", None),
        turbulence_class=getattr(args, "turbulence_class", None) or "B",
        ballast_mode=(getattr(args, "ballast_mode", None) or "closed_loop").replace("-", "_"),
        simulator=getattr(args, "simulator", None) or "builtin",
        model=str(Path(args.model).resolve()) if getattr(args, "model", None) else None,
        workdir=str(Path(args.output).resolve() / "openfast_cases") if getattr(args, "output", None) else None)


def cli_study(args: argparse.Namespace) -> int:
    """``discon-py study PARAMS.yaml -o DIR [--speeds 12,16] [--seeds 2] [--duration 300]
    [--controllers ...] [--engine process|serial|dask|mpi] [--workers N] [--scheduler ADDR]``."""
    try:
        spec = spec_from_args(args)
    except ValueError as e:
        print(f"discon-py: error: {e}", file=sys.stderr)
        return 2
    ps = parameter_file.load(args.params)
    print(f"study: {spec.describe()}", file=sys.stderr)
    try:
        result = run_study(ps, spec, engine=getattr(args, "engine", None) or "process",
                           workers=getattr(args, "workers", None), scheduler=getattr(args, "scheduler", None),
                           progress=not getattr(args, "no_progress", False))
    except (EngineError, StudyError) as e:
        print(f"discon-py: error: {e}", file=sys.stderr)
        return 2
    files = report.write_report(result, args.output)
    bad = sum(1 for r in result.rows if r["status"] != "ok")
    print(f"ran {len(result.rows)} cases in {result.wall_seconds:.1f} s on {result.engine} "
          f"({result.case_seconds:.1f} s of case time); {bad} diverged")
    for f in files:
        print(f"wrote {f}")
    for line in report.findings_digest(result):
        print(line)
    return 0
