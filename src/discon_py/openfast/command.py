"""The ``discon-py openfast`` command.

::

    discon-py openfast MODEL.fst CONTROLLER (--wind V --seed S [--turbulence-class B] | --wind-file F | --steady V)
                       [--tmax 400] [--transient 100] -o OUTDIR [--compare] [--log]
    discon-py openfast MODEL.fst --rosco [DISCON.IN] (wind) -o OUTDIR

CONTROLLER is a discon_py YAML parameter file or a ROSCO ``DISCON.IN`` flown
by the discon_py library; ``--rosco`` flies ROSCO's own library with the
model's ``DISCON.IN`` (or the one given); ``--compare`` flies the discon_py
CONTROLLER and ROSCO (the model's ``DISCON.IN``) on the same wind and initial
conditions and writes ``OUTDIR/compare.md``.  ``--wind-file`` takes a TurbSim
``.bts`` or a uniform wind file (``--wind-speed`` gives its mean for the
initial conditions).  Exit status 0 on success, 2 on an error (the message
names what is missing: the executable's environment variable, the file, or
OpenFAST's first error line and its log): :data:`discon_py.errors.EXIT_STATUS_HELP`.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from .case import WindSpec


def build_parser() -> argparse.ArgumentParser:
    from ..errors import EXIT_STATUS_HELP
    ap = argparse.ArgumentParser(prog="discon-py openfast",
                                 description="fly discon_py (or ROSCO) in an OpenFAST model and write the "
                                             "study's per-case metrics and a time-series figure",
                                 epilog=EXIT_STATUS_HELP, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("model", help="the OpenFAST model (.fst); it is copied, never written to")
    ap.add_argument("controller", nargs="?", default=None,
                    help="discon_py YAML parameter file or ROSCO DISCON.IN (with --rosco: a DISCON.IN for ROSCO)")
    who = ap.add_mutually_exclusive_group()
    who.add_argument("--rosco", action="store_true", help="fly ROSCO's own libdiscon.so (installed rosco package)")
    who.add_argument("--compare", action="store_true",
                     help="fly CONTROLLER (discon_py) and ROSCO (the model's DISCON.IN) on the same wind")
    wind = ap.add_mutually_exclusive_group(required=True)
    wind.add_argument("--wind", type=float, help="mean wind speed (m/s) of IEC turbulence made by TurbSim")
    wind.add_argument("--wind-file", help="TurbSim .bts or uniform wind file")
    wind.add_argument("--steady", type=float, help="steady wind speed (m/s)")
    ap.add_argument("--seed", type=int, default=1, help="TurbSim random seed (with --wind; default 1)")
    ap.add_argument("--turbulence-class", default="B", help="IEC turbulence class A, B or C (default B)")
    ap.add_argument("--wind-speed", type=float, default=None,
                    help="mean speed of --wind-file (m/s), for the initial conditions")
    ap.add_argument("--tmax", type=float, default=400.0, help="simulated time (s, default 400)")
    ap.add_argument("--transient", type=float, default=100.0,
                    help="seconds discarded before the metrics (default 100)")
    ap.add_argument("-o", "--output", required=True, help="output folder")
    ap.add_argument("--log", action="store_true", help="write the discon_py library's log (<case>.discon_py.tsv)")
    ap.add_argument("--turbsim-cache", default=None,
                    help="folder of cached .bts files (default $DISCON_PY_TURBSIM_CACHE or ~/.cache/discon_py/turbsim)")
    ap.add_argument("--no-cache", action="store_true",
                    help="run OpenFAST even when the result cache holds this very run (docs/explanation/reliability.md)")
    ap.add_argument("--cable-segments", type=int, default=None,
                    help="MoorDyn segments of each controlled line (with controller.features.cable_control; "
                         "default: the model's)")
    ap.add_argument("--no-progress", action="store_true", help="no progress bar")
    return ap


def _wind(args: argparse.Namespace, ap: argparse.ArgumentParser) -> WindSpec:
    from .case import WindSpec
    if args.steady is not None:
        if not args.steady > 0.0:
            ap.error(f"--steady must be positive, found {args.steady:g}")
        return WindSpec("steady", args.steady)
    if args.wind is not None:
        if not args.wind > 0.0:
            ap.error(f"--wind must be positive, found {args.wind:g}")
        return WindSpec("turbulent", args.wind, args.seed, args.turbulence_class.upper())
    return WindSpec("file", args.wind_speed, path=Path(args.wind_file).resolve())


def _errors() -> tuple[type[BaseException], ...]:
    from ..errors import ParameterError, TuningError
    from .controllers import ControllerError
    from .deck import DeckError
    from .discovery import ExecutableNotFound
    from .output import OutputError
    from .rosco_files import RoscoNotFound
    from .run import OpenFASTError
    return (ParameterError, TuningError, ControllerError, DeckError, ExecutableNotFound, OutputError,
            RoscoNotFound, OpenFASTError, ValueError, FileNotFoundError)


def run(args: argparse.Namespace, ap: argparse.ArgumentParser) -> int:
    """Carry out parsed arguments; returns the exit status."""
    from . import case as case_module
    from .controllers import discon_py_controller, rosco_controller
    from .deck import Deck
    from .discovery import find_openfast

    openfast = find_openfast()  # fail before any file is written
    out = Path(args.output).resolve()
    wind = _wind(args, ap)
    progress = not args.no_progress
    if args.compare or not args.rosco:
        if args.controller is None:
            ap.error("a CONTROLLER (discon_py YAML or DISCON.IN) is needed unless --rosco is given")
    deck = Deck.read(args.model)
    if args.compare:
        ours = discon_py_controller(args.controller, out / "discon_py", log=args.log)
        theirs = rosco_controller(deck.model_discon_in)
        results = case_module.compare(args.model, [ours, theirs], wind, args.tmax, out, args.transient,
                                      progress=progress, openfast=openfast, turbsim_cache=args.turbsim_cache,
                                      cache=False if args.no_cache else None)
        print(case_module.compare_table(results), end="")
        print(f"wrote {out / 'compare.md'}")
        return 0
    if args.rosco:
        setup = rosco_controller(args.controller or deck.model_discon_in)
    else:
        setup = discon_py_controller(args.controller, out, log=args.log)
    wind = case_module.resolve_wind(wind, deck, args.tmax, args.turbsim_cache)
    result = case_module.run_case(args.model, setup, wind, args.tmax, out, args.transient, progress=progress,
                                  openfast=openfast, deck=deck, cable_segments=args.cable_segments,
                                  cache=False if args.no_cache else None)
    print(case_module.compare_table([result]), end="")
    print(f"wrote {out / case_module.METRICS_MD}, {out / case_module.METRICS_JSON}, {out / case_module.FIGURE}")
    return 0


def cli_openfast(argv: list[str] | None = None) -> int:
    """``discon-py openfast`` with ``argv`` (default ``sys.argv[2:]``-style list); exit status."""
    ap = build_parser()
    args = ap.parse_args(argv)
    try:
        return run(args, ap)
    except _errors() as e:
        from ..errors import error_message
        print(error_message("openfast", e), file=sys.stderr)
        return 2
