"""``discon-py dlc``: the whole-range evaluation from the command line.

::

    discon-py dlc MODEL.fst [CONTROLLER ...] [--rosco] --speeds 4:24:2 (--seeds S1 S2 | --n-seeds N) -o DIR
                  [--tmax 400] [--transient 100] [--turbulence-class B] [--iec-class I | --mean-wind V]
                  [--jobs N] [--engine process|serial|dask|mpi] [--training SPEED:SEED ...]

CONTROLLER: a discon_py YAML (the discon_py library flies it) or a ROSCO DISCON.IN (ROSCO's library);
``--rosco`` adds the model's own DISCON.IN with ROSCO's library.  Exit status 0 when the report is written
(whatever its verdict), 2 on an error naming what is wrong.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path


def add_parser(sub) -> argparse.ArgumentParser:
    """The ``dlc`` subcommand's parser (shared options spelt as the other commands spell them)."""
    p = sub.add_parser("dlc", help="fly controllers in OpenFAST over the whole wind range on the same TurbSim winds "
                                   "(like IEC 61400-1 DLC 1.1) and weigh them by the site's wind: AEP, lifetime "
                                   "DELs, extremes, pitch travel, a verdict against ROSCO")
    p.add_argument("model", help="the OpenFAST model (.fst); copied per case, never written to")
    p.add_argument("controllers", nargs="*", metavar="CONTROLLER",
                   help="discon_py YAML (flown by the discon_py library) or ROSCO DISCON.IN (flown by ROSCO's "
                        "libdiscon.so); several are compared on the same winds")
    p.add_argument("--rosco", action="store_true",
                   help="add the model's own DISCON.IN (the one its ServoDyn names) flown by ROSCO's library: "
                        "the reference of the ratios and the verdict")
    p.add_argument("--speeds", nargs="+", default=["4:24:2"], metavar="SPEED",
                   help="mean wind speeds (m/s): values, comma lists or start:stop[:step] ranges "
                        "(default: 4:24:2)")
    p.add_argument("--seeds", nargs="+", default=None, metavar="SEED",
                   help="seed values: values, comma lists or a:b ranges, e.g. --seeds 2001 2002 (default: 1 2)")
    p.add_argument("--n-seeds", type=int, default=None, metavar="N", help="the seeds 1 to N (instead of --seeds)")
    p.add_argument("-o", "--output", required=True, help="output folder (dlc.md, dlc.json, figures, cases/)")
    p.add_argument("--tmax", type=float, default=400.0, help="simulated time per case (s, default 400)")
    p.add_argument("--transient", type=float, default=100.0,
                   help="seconds discarded before the statistics (default 100)")
    p.add_argument("--turbulence-class", default="B", choices=("A+", "A", "B", "C"),
                   help="IEC turbulence class of the TurbSim NTM fields (default B)")
    p.add_argument("--iec-class", default="I", choices=("I", "II", "III"),
                   help="IEC wind class of the site's Rayleigh distribution: mean 10, 8.5 or 7.5 m/s (default I; "
                        "an OpenFAST deck does not record its class)")
    p.add_argument("--mean-wind", type=float, default=None, metavar="V",
                   help="the site's annual mean wind speed (m/s) instead of --iec-class's")
    p.add_argument("--weibull-shape", type=float, default=2.0, metavar="K",
                   help="shape of the Weibull distribution (default 2: Rayleigh, as IEC 61400-1)")
    p.add_argument("--training", nargs="*", default=[], metavar="SPEED:SEED",
                   help="cases to mark training for every controller, beside each file's "
                        "provenance.training_cases (shown, not counted in the verdict)")
    p.add_argument("--initial-conditions", default=None, metavar="FILE.yaml",
                   help="the discon_py file whose operating point starts every case (default: the first discon_py "
                        "CONTROLLER); pin it to keep the other runs cached when a controller is put first")
    p.add_argument("--jobs", type=int, default=None, metavar="N",
                   help="OpenFAST runs at once (workers; default: the usable cores)")
    p.add_argument("--engine", default="process", choices=("process", "serial", "dask", "mpi"),
                   help="where the cases run: a local process pool (default), this process, a Dask cluster or MPI "
                        "(discon_py.study.executors)")
    p.add_argument("--scheduler", default=None, help="Dask scheduler address (default: a local cluster)")
    p.add_argument("--no-reuse", action="store_true",
                   help="run OpenFAST again even where the result cache holds the same run")
    p.add_argument("--turbsim-cache", default=None,
                   help="folder of cached TurbSim fields (default $DISCON_PY_TURBSIM_CACHE or "
                        "~/.cache/discon_py/turbsim)")
    p.add_argument("--no-figures", action="store_true", help="no curves.png or per-speed figures")
    p.add_argument("--no-progress", action="store_true", help="no progress bars")
    return p


def campaign_from_args(args: argparse.Namespace):
    """The :class:`.cases.Campaign` and the wind distribution of parsed arguments; a ValueError names the
    option that is wrong."""
    from ..cli_values import parse_seeds, parse_speeds, seed_range
    from ..openfast.deck import Deck
    from ..openfast.validation import parse_case
    from .cases import Campaign, controllers_from
    from .statistics import require_pcrunch
    from .wind_distribution import WindDistribution

    require_pcrunch()
    if args.seeds is not None and args.n_seeds is not None:
        raise ValueError("give --seeds (seed values) or --n-seeds (a number of seeds), not both")
    seeds = seed_range(int(args.n_seeds)) if args.n_seeds is not None else (parse_seeds(args.seeds) or (1, 2))
    speeds = parse_speeds(args.speeds)
    if not speeds:
        raise ValueError("--speeds: no wind speed")
    training = tuple(parse_case(x) for x in (args.training or []))
    if args.jobs is not None and args.jobs < 1:
        raise ValueError(f"--jobs must be >= 1, found {args.jobs}")
    if args.initial_conditions is not None and not Path(args.initial_conditions).is_file():
        raise ValueError(f"--initial-conditions {args.initial_conditions}: no such file")
    distribution = WindDistribution.iec(args.iec_class, args.mean_wind, args.weibull_shape)
    model = Path(args.model)
    if not model.is_file():
        raise ValueError(f"MODEL {args.model}: no such OpenFAST model (.fst)")
    if not args.controllers and not args.rosco:
        raise ValueError("no controller: give one or more CONTROLLER files, or --rosco")
    discon_in = None
    if args.rosco:
        discon_in = Deck.read(model).model_discon_in
    controllers = controllers_from(args.controllers, discon_in, args.rosco)
    campaign = Campaign(str(model.resolve()), controllers, speeds, seeds, float(args.tmax), float(args.transient),
                        args.turbulence_class, str(Path(args.output).resolve()), args.initial_conditions, training,
                        reuse=not args.no_reuse, turbsim_cache=args.turbsim_cache)
    return campaign, distribution


def cli_dlc(args: argparse.Namespace) -> int:
    from ..errors import error_message
    from ..openfast.command import _errors
    from ..study.executors import EngineError, describe
    from . import report
    from .cases import reference, run_campaign

    try:
        campaign, distribution = campaign_from_args(args)
        records = run_campaign(campaign, args.engine, args.jobs, args.scheduler, progress=not args.no_progress)
        summary = report.summarise(records, campaign.controllers, reference(campaign.controllers).label,
                                   campaign.speeds, distribution)
        path = report.write_report(summary, records, campaign, campaign.output,
                                   describe(args.engine, args.jobs, args.scheduler))
        if not args.no_figures:
            report.write_figures(summary, records, campaign.output, campaign.transient)
    except (EngineError,) + _errors() as e:
        print(error_message("dlc", e), file=sys.stderr)
        return 2
    print(path.read_text(), end="")
    print(f"wrote {path} and {path.with_suffix('.json')} ({len(records)} cases)")
    return 0
