"""`discon-py study`: parse the grid and the engine from the command line, run the study,
write the report.

``discon-py study PARAMS.yaml -o DIR`` writes one turbine's report into DIR
(:mod:`discon_py.study.report`); ``discon-py study A.yaml B.yaml ... -o DIR``
runs the study on every file, each turbine on its own wind speeds
(:mod:`discon_py.study.grid`) unless ``--speeds`` gives the same ones to all,
and writes the cross-turbine report into DIR and each turbine's own report
into ``DIR/<file stem>/`` (:mod:`discon_py.study.cross_turbine`).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..cli_values import parse_seeds, parse_speeds, seed_range
from ..errors import StudyError, error_message
from ..params import parameter_file
from ..tuning import variants
from . import cross_turbine, report
from .executors import EngineError
from .grid import turbine_grid
from .runner import DISCARD, DT, DURATION, SEEDS, STUDY_CONTROLLERS, StudySpec, run_studies


# ---------------------------------------------------------------------- CLI
def study_seeds(seeds, n_seeds) -> tuple[int, ...]:
    """The study's seeds: ``--seeds`` (values), or ``--n-seeds N`` (the seeds 1..N), or the paper's six."""
    if seeds is not None and n_seeds is not None:
        raise ValueError("give --seeds (seed values) or --n-seeds (a number of seeds), not both")
    if n_seeds is not None:
        return seed_range(int(n_seeds))
    return parse_seeds(seeds) or SEEDS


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
        seeds=study_seeds(getattr(args, "seeds", None), getattr(args, "n_seeds", None)),
        duration=float(getattr(args, "duration", None) or DURATION),
        discard=float(DISCARD if getattr(args, "transient", None) is None else args.transient),
        controllers=parse_controllers(getattr(args, "controllers", None)),
        speed_step=int(getattr(args, "speed_step", None) or 1),
        dt_plant=float(getattr(args, "dt", None) or DT),
        dt_controller=getattr(args, "dt_controller", None),
        turbulence_class=getattr(args, "turbulence_class", None) or "B",
        ballast_mode=(getattr(args, "ballast_mode", None) or "closed_loop").replace("-", "_"),
        simulator=getattr(args, "simulator", None) or "builtin",
        model=str(Path(args.model).resolve()) if getattr(args, "model", None) else None,
        workdir=str(Path(args.output).resolve() / "openfast_cases") if getattr(args, "output", None) else None)


def output_folders(params: list[str], output) -> list[Path]:
    """Where each turbine's own report goes: ``output`` for one file, ``output/<file stem>`` for
    several (a ValueError names the files whose stems collide)."""
    if len(params) == 1:
        return [Path(output)]
    stems: dict[str, list[str]] = {}
    for p in params:
        stems.setdefault(Path(p).stem, []).append(p)
    clash = {k: v for k, v in stems.items() if len(v) > 1}
    if clash:
        raise ValueError("the turbines' reports go to -o DIR/<file stem>: these files share a stem: "
                         + "; ".join(", ".join(v) for v in clash.values()))
    return [Path(output) / Path(p).stem for p in params]


def cli_study(args: argparse.Namespace) -> int:
    """``discon-py study PARAMS.yaml [MORE.yaml ...] -o DIR [--speeds 12 16 | --speed-step 4]
    [--n-seeds 2 | --seeds 1001 1002] [--duration 300] [--controllers ...] [--engine process|serial|dask|mpi] [--workers N] [--scheduler ADDR]``."""
    params = list(args.params) if isinstance(args.params, (list, tuple)) else [args.params]
    seeds_given = getattr(args, "seeds", None) or []
    seeds_given = [seeds_given] if isinstance(seeds_given, str) else list(seeds_given)
    if len(seeds_given) == 1 and str(seeds_given[0]).isdigit() and 1 < int(seeds_given[0]) <= 100:
        n = int(seeds_given[0])  # what --seeds N meant before it meant seed values
        print(f"study: --seeds {n} is the one seed {n}; for the seeds 1 to {n} write --n-seeds {n}", file=sys.stderr)
    try:
        spec = spec_from_args(args)
        folders = output_folders(params, args.output)
        if spec.simulator == "openfast" and len(params) > 1:
            raise ValueError(f"--simulator openfast flies one model ({spec.model}): give one parameter file, "
                             f"not {len(params)}")
    except ValueError as e:
        print(error_message("study", e), file=sys.stderr)
        return 2
    turbines = [parameter_file.load(p) for p in params]
    studies = []
    for p, ps in zip(params, turbines):
        try:
            resolved = spec.on_turbine(turbine_grid(ps))
        except ValueError as e:
            print(error_message("study", e), file=sys.stderr)
            return 2
        print(f"study: {p}: {resolved.describe()}", file=sys.stderr)
        studies.append((ps, spec))
    try:
        results = run_studies(studies, engine=getattr(args, "engine", None) or "process",
                              workers=getattr(args, "workers", None), scheduler=getattr(args, "scheduler", None),
                              progress=not getattr(args, "no_progress", False))
    except (EngineError, StudyError) as e:
        print(error_message("study", e), file=sys.stderr)
        return 2
    files = []
    for result, folder in zip(results, folders):
        files += report.write_report(result, folder)
    if len(results) > 1:
        files += cross_turbine.write_report(results, args.output, folders)
    wall = results[0].wall_seconds
    for p, result in zip(params, results):
        bad = sum(1 for r in result.rows if r["status"] != "ok")
        print(f"{p}: ran {len(result.rows)} cases ({result.case_seconds:.1f} s of case time); {bad} diverged"
              + (f"; skipped {', '.join(variants.label(c) for c in result.skipped)}" if result.skipped else ""))
    print(f"ran {sum(len(r.rows) for r in results)} cases in {wall:.1f} s on {results[0].engine}")
    for f in files:
        print(f"wrote {f}")
    for p, result in zip(params, results):
        prefix = f"{Path(p).stem}: " if len(results) > 1 else ""
        for line in report.findings_digest(result):
            print(prefix + line)
        for c, why in result.skipped.items():
            print(f"{prefix}skipped {variants.label(c)}: {why}")
    return 0
