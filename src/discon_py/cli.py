"""discon-py: tune, check, simulate and fly a floating wind turbine controller.

Each subcommand is a small function here that parses its arguments and calls
the module that owns the capability; modules are imported lazily so that
``discon-py check`` does not pay for Numba.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .errors import EXIT_STATUS_HELP, ParameterError, TuningError, error_message


def _cmd_check(args: argparse.Namespace) -> int:
    from .params import parameter_file
    from .params.declarations import PARAMETERS

    ps = parameter_file.load(args.params)
    v = ps.values
    on = [p.field for p in PARAMETERS if p.section == "controller.features" and v[p.name]]
    table = ps.rotor_performance()
    print(f"{args.params}: OK")
    print(f"  turbine            {v['name']}")
    print(f"  rated              {v['rated_power'] / 1e6:g} MW at {v['rated_wind_speed']:g} m/s, "
          f"{v['rated_rotor_speed']:g} rad/s rotor, {v['rated_generator_torque']:g} N m generator")
    from .plant.mooring import CableLines, total_pitch_stiffness
    k_t = total_pitch_stiffness(v)
    lines = CableLines.from_values(v)
    print(f"  platform           J_t {v['pitch_inertia']:.3g} kg m^2, k_t {k_t:.3g} N m/rad "
          f"(cable lines {lines.pitch_stiffness:.3g}), h_t {v['thrust_lever']:g} m, period "
          f"{2 * 3.141592653589793 / (k_t / v['pitch_inertia']) ** 0.5:.1f} s")
    print(f"  cable lines        EA {lines.axial_stiffness:.3g} N{' (derived)' if lines.axial_stiffness_derived else ''}, "
          f"pretension {lines.pretension:.3g} N, moment per metre {lines.moment_per_length:.3g} N m/m "
          f"(law: {v['cable_moment_per_length']:.3g}), authority {lines.moment_authority():.3g} N m")
    print(f"  schedule           {len(v['schedule_pitch'])} operating points, pitch "
          f"{v['schedule_pitch'][0]:.4f} to {v['schedule_pitch'][-1]:.4f} rad")
    print(f"  features on        {', '.join(on) if on else 'none (PI pitch and k-omega^2 torque only)'}")
    print(f"  performance table  {ps.performance_table_path} ({table.tsr.size} TSR x {table.pitch.size} pitch)")
    return 0


def _cmd_docs(args: argparse.Namespace) -> int:
    from .params.reference import write_reference
    path = write_reference(Path(args.output))
    print(f"wrote {path}")
    return 0


def _cmd_libpath(args: argparse.Namespace) -> int:
    from .discon.build import library_path, pack_library_path
    path = pack_library_path() if args.pack_only else library_path()
    if not path.exists():
        why = " (a build without the compiled step makes none: see `discon-py build`'s messages)" \
            if args.pack_only else ""
        print(f"discon-py: the library is not built yet ({path}){why}; run `discon-py build`", file=sys.stderr)
        return 1
    print(path)
    return 0


def _cmd_build(args: argparse.Namespace) -> int:
    from .discon.build import build_library, pack_library_path
    path = build_library(verbose=args.verbose, force=args.force)
    print(path)
    if pack_library_path().exists():  # built beside it from the same sources (not without a compiled step)
        print(pack_library_path())
    return 0


def _cmd_tune(args: argparse.Namespace) -> int:
    from .tuning.command import cli_tune
    return cli_tune(args)


def _cmd_sim(args: argparse.Namespace) -> int:
    from .sim.command import cli_sim
    return cli_sim(args)


def _cmd_study(args: argparse.Namespace) -> int:
    from .study.command import cli_study
    return cli_study(args)


def _cmd_identify(args: argparse.Namespace) -> int:
    from .identify.command import cli_identify
    return cli_identify(args)


def _cmd_init(args: argparse.Namespace) -> int:
    from .design.command import cli_init
    return cli_init(args)


def _cmd_vary(args: argparse.Namespace) -> int:
    from .design.variants import cli_vary
    return cli_vary(args)


def _cmd_select(args: argparse.Namespace) -> int:
    from .design.selection import cli_select
    return cli_select(args)


def _cmd_validate(args: argparse.Namespace) -> int:
    from .openfast.validation import cli_validate
    return cli_validate(args)


def _cmd_convert(args: argparse.Namespace) -> int:
    from .rosco.convert import cli_convert
    return cli_convert(args)


def _cmd_upgrade(args: argparse.Namespace) -> int:
    from .openfast.upgrade import cli_upgrade
    return cli_upgrade(args)


def _cmd_dlc(args: argparse.Namespace) -> int:
    from .dlc.command import cli_dlc
    return cli_dlc(args)


def _cmd_openfast(args: argparse.Namespace) -> int:
    from .openfast import cli_openfast
    return cli_openfast(args.args)


def _version() -> str:
    from . import __version__
    return __version__


# ---------------------------------------------------------------- shared options (one meaning everywhere)
def _add_speeds(p: argparse.ArgumentParser, default: list[str] | None, default_text: str) -> None:
    p.add_argument("--speeds", nargs="+", default=default, metavar="SPEED",
                   help="mean wind speeds (m/s): values, comma lists or start:stop[:step] ranges, e.g. "
                        f"--speeds 14 17 20 or --speeds 12:24 (default: {default_text})")


def _add_seeds(p: argparse.ArgumentParser, default: list[str] | None, default_text: str) -> None:
    p.add_argument("--seeds", nargs="+", default=default, metavar="SEED",
                   help="seed values: values, comma lists or a:b ranges, e.g. --seeds 1001 1002 or "
                        f"--seeds 1001:1003 (default: {default_text})")


# ---- discon-py pack (discon_py.discon.pack): a parameter file compiled ahead for a host without Python
def _cmd_pack(args: argparse.Namespace) -> int:
    from .discon.pack import SUFFIX, PackError, write_pack
    output = args.output or str(Path(args.params).with_suffix(SUFFIX))
    try:
        path = write_pack(args.params, output)
    except PackError as e:
        print(error_message("pack", e), file=sys.stderr)
        return 2
    print(path)
    return 0


def _add_pack(sub) -> None:
    p = sub.add_parser("pack", help="validate a parameter file (YAML or DISCON.IN) and write its pack, which the "
                                    "DISCON library reads without Python (docs/howto/deployment.md)")
    p.add_argument("params", help="parameter file (YAML) or ROSCO DISCON.IN")
    p.add_argument("-o", "--output", default=None, help="the pack to write (default: PARAMS with suffix .dpk)")
    p.set_defaults(func=_cmd_pack)
# ---- end of discon-py pack


def build_parser() -> argparse.ArgumentParser:
    """The ``discon-py`` argument parser (every subcommand but ``openfast``, which parses its own
    options: :func:`discon_py.openfast.command.build_parser`)."""
    ap = argparse.ArgumentParser(prog="discon-py", description=__doc__.splitlines()[0].split(": ", 1)[1],
                                 epilog=EXIT_STATUS_HELP, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-V", "--version", action="version", version=f"%(prog)s {_version()}")
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser("check", help="validate a parameter file and print a summary")
    p.add_argument("params", help="parameter file (YAML)")
    p.set_defaults(func=_cmd_check)

    p = sub.add_parser("docs", help="write the parameter reference (Markdown)")
    p.add_argument("-o", "--output", default="docs/parameters.md",
                   help="the Markdown file to write (default docs/parameters.md)")
    p.set_defaults(func=_cmd_docs)

    p = sub.add_parser("libpath", help="print the absolute path of the built DISCON library")
    p.add_argument("--pack-only", action="store_true",
                   help="the pack-only library instead (libdiscon_py_pack.so: no Python linked; reads packs only)")
    p.set_defaults(func=_cmd_libpath)

    p = sub.add_parser("build", help="(re)build the DISCON shared library and its pack-only form (skipped when up "
                                     "to date)")
    p.add_argument("-v", "--verbose", action="store_true", help="show the compiler's commands")
    p.add_argument("-f", "--force", action="store_true", help="rebuild even if the library is up to date")
    p.set_defaults(func=_cmd_build)

    p = sub.add_parser("tune", help="tune gain schedules from the linear model; write a parameter file")
    p.add_argument("params", help="parameter file (YAML) to tune")
    p.add_argument("-o", "--output", default=None, help="complete tuned parameter file to write")
    p.add_argument("--update-schedule", action="store_true",
                   help="rewrite the controller.schedule arrays of PARAMS in place (comments kept)")
    p.add_argument("--speed-filter", action="store_true",
                   help="also set the speed low-pass corner to tuning.speed_filter_frequency_ratio x omega_pi")
    p.add_argument("--plots", default=None, help="folder for PNG figures of the schedules")
    p.add_argument("--report", default=None, help="Markdown tuning report (default: next to the output)")
    p.add_argument("--pi-mode", default=None, choices=("baseline", "detuned", "scheduled"),
                   help="pitch PI tuning: one (omega, zeta), the detuned pair, or the scheduled detuning "
                        "(default: the file's tuning.pi_mode)")
    p.add_argument("--compensation", default=None, choices=("none", "pitch", "torque", "dual"),
                   help="parallel compensation (default: the file's tuning.compensation)")
    p.set_defaults(func=_cmd_tune)

    p = sub.add_parser("sim", help="simulate one case on the built-in floating-turbine model")
    p.add_argument("params", help="parameter file (YAML)")
    p.add_argument("--wind", type=float, default=16.0, help="mean wind speed (m/s)")
    p.add_argument("--wind-file", default=None, help="wind file: a hub-height series (.csv, .wnd or .hh) or a TurbSim field (.bts, sampled by "
                   "three blades at the steady rotor speed)")
    p.add_argument("--seed", type=int, default=1, help="turbulence seed (default 1)")
    p.add_argument("--duration", type=float, default=800.0, help="simulated time (s, default 800)")
    p.add_argument("--controller", default="baseline",
                   help="controller variant (discon_py.tuning.variants: as-is, baseline, detuned, ...)")
    p.add_argument("--turbulence-class", default="B", choices=("A+", "A", "B", "C"),
                   help="IEC turbulence class (default B)")
    p.add_argument("--library", action="store_true", help="step the built DISCON library instead of the Numba law")
    p.add_argument("--steady", action="store_true", help="constant wind at --wind instead of turbulence")
    p.add_argument("--dt", type=float, default=0.01, help="plant time step (s)")
    p.add_argument("--dt-controller", type=float, default=None,
                   help="controller time step, a multiple of --dt (default: --dt)")
    p.add_argument("--output-every", type=int, default=1, help="write every n-th plant step")
    p.add_argument("--still-water", action="store_true",
                   help="no waves, whatever the file's platform.wave_height (default: the file's sea, seeded by --seed)")
    p.add_argument("-o", "--output", required=True, help="CSV time series to write")
    p.set_defaults(func=_cmd_sim)

    p = sub.add_parser("study", help="run the paper's controller study on one or more turbines and write a report")
    p.add_argument("params", nargs="+",
                   help="parameter file(s); with several, DIR gets the cross-turbine report and DIR/<stem>/ each "
                        "turbine's own")
    p.add_argument("-o", "--output", required=True, help="output folder of the report")
    _add_speeds(p, None, "each turbine's own, every integer speed between its rated and cut-out wind speed")
    p.add_argument("--speed-step", type=int, default=1,
                   help="keep every N-th m/s of each turbine's own wind speeds, from its first (default 1)")
    _add_seeds(p, None, "the seeds 1 to 6")
    p.add_argument("--n-seeds", type=int, default=None, metavar="N", help="the seeds 1 to N (instead of --seeds)")
    p.add_argument("--duration", type=float, default=800.0, help="simulated time per case (s, default 800)")
    p.add_argument("--transient", type=float, default=200.0, help="seconds discarded at the start (default 200)")
    p.add_argument("--controllers", default=None,
                   help="comma list of controller names or the paper's labels (default all ten)")
    p.add_argument("--engine", default="process", choices=("process", "serial", "dask", "mpi"),
                   help="where the cases run (default: a local process pool)")
    p.add_argument("--workers", type=int, default=None, help="worker processes (default: the usable cores)")
    p.add_argument("--scheduler", default=None, help="Dask scheduler address (default: a local cluster)")
    p.add_argument("--ballast-mode", default="closed_loop", choices=("closed_loop", "a_priori"),
                   help="closed-loop ballast integrator (default) or the paper's a-priori fixed ballast")
    p.add_argument("--dt", type=float, default=0.01, help="plant and controller time step (s)")
    p.add_argument("--turbulence-class", default="B", choices=("A+", "A", "B", "C"),
                   help="IEC turbulence class (default B)")
    p.add_argument("--simulator", default="builtin", choices=("builtin", "openfast"),
                   help="the built-in simulator (default) or OpenFAST ($OPENFAST or PATH; TurbSim for the wind)")
    p.add_argument("--model", default=None, help="the OpenFAST model (.fst) of --simulator openfast")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=_cmd_study)

    p = sub.add_parser("validate", help="the built-in simulator against OpenFAST on the same TurbSim winds")
    p.add_argument("params", help="parameter file (YAML) of the turbine")
    p.add_argument("--model", required=True, help="the OpenFAST model (.fst) of the same turbine")
    p.add_argument("-o", "--output", required=True,
                   help="output folder (validation.md, validation.json, a figure per case)")
    _add_speeds(p, ["14", "17", "20"], "14 17 20")
    _add_seeds(p, ["1", "2"], "1 2")
    p.add_argument("--tmax", type=float, default=400.0, help="simulated time per case (s, default 400)")
    p.add_argument("--transient", type=float, default=100.0,
                   help="seconds discarded before the statistics (default 100)")
    p.add_argument("--turbulence-class", default="B", choices=("A+", "A", "B", "C"),
                   help="IEC turbulence class (default B)")
    p.add_argument("--no-reuse", action="store_true",
                   help="run OpenFAST again even where the result cache holds the same run (docs/explanation/reliability.md)")
    p.add_argument("--controller", default=None, metavar="FILE.yaml",
                   help="fly this file's controller in both loops (default: PARAMS's); PARAMS gives the built-in plant")
    p.add_argument("--training", nargs="*", default=[], metavar="SPEED:SEED",
                   help="cases to mark training beside the parameter file's provenance.training_cases "
                        "(shown, not counted in the targets)")
    p.add_argument("--diagnostics", action="store_true",
                   help="also write diagnostics.md: thrust, tilt moment, the structure driven open loop by "
                        "OpenFAST's loads, and the tower-base residual, per case")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=_cmd_validate)

    p = sub.add_parser("identify", help="the turbine and platform sections of a parameter file from an OpenFAST "
                                        "floating model (its deck and short OpenFAST runs of it)")
    p.add_argument("model", help="the OpenFAST model (.fst)")
    p.add_argument("-o", "--output", required=True, help="the parameter file to write")
    p.add_argument("--merge", default=None, metavar="FILE.yaml",
                   help="merge the identified sections into this parameter file (its other keys kept)")
    p.add_argument("--rosco", default=None, metavar="DISCON.IN",
                   help="the model's ROSCO input for the ratings and rotor table (default: ServoDyn's DLL_InFile)")
    p.add_argument("--table", default=None, metavar="CP_CT_CQ", help="the rotor performance table to use instead")
    p.add_argument("--cache", default=None, help="the OpenFAST runs' cache folder (default: the result cache's "
                                                 "identify folder, $DISCON_PY_RESULT_CACHE)")
    p.add_argument("--jobs", type=int, default=None, help="OpenFAST runs at once (default: the machine's cores)")
    p.add_argument("--data-dir", default=None, metavar="DIR",
                   help="copy the rotor table and the WAMIT excitation's heading-0 surge and pitch rows there, so "
                        "the file does not depend on the model's folder")
    p.add_argument("--no-progress", action="store_true", help="no progress lines")
    p.set_defaults(func=_cmd_identify)

    p = sub.add_parser("init", help="a controller designed for an OpenFAST floating model: its plant identified, "
                                    "inputs derived by rules, the rest chosen by CMA-ES on the built-in simulator")
    p.add_argument("model", help="the OpenFAST model (.fst)")
    p.add_argument("-o", "--output", required=True, help="the controller's parameter file to write")
    p.add_argument("--rosco", default=None, metavar="DISCON.IN",
                   help="the model's ROSCO input for the ratings, rotor table and structure (default: ServoDyn's "
                        "DLL_InFile)")
    p.add_argument("--table", default=None, metavar="CP_CT_CQ", help="the rotor performance table to use instead")
    p.add_argument("--plant", default=None, metavar="PLANT.yaml",
                   help="design on this identified plant file (discon-py identify's output) instead of identifying "
                        "the model again")
    p.add_argument("--data-dir", default=None, metavar="DIR",
                   help="where identify copies the files the plant reads (default: OUTPUT's folder/data)")
    p.add_argument("--cache", default=None, help="identify's OpenFAST run cache (default: the result cache)")
    p.add_argument("--jobs", type=int, default=None,
                   help="OpenFAST runs and design simulations at once (default: the machine's cores)")
    p.add_argument("--evaluations", type=int, default=300,
                   help="candidate controllers the optimizer may fly (default 300)")
    p.add_argument("--seeds", nargs="+", default=None, metavar="SEED",
                   help="training seeds of the built-in wind at every speed (default 101 102)")
    p.add_argument("--duration", type=float, default=500.0, help="simulated seconds per training case (default 500; "
                                                                 "the first 100 are discarded)")
    p.add_argument("--wind-class", default="I", metavar="CLASS",
                   help="the site's IEC class (I, II, III: Rayleigh mean 10, 8.5, 7.5 m/s) or its mean wind in m/s "
                        "(default I)")
    p.add_argument("--compensation", default="auto", choices=("auto", "pitch", "torque", "dual"),
                   help="platform compensation: auto (searched with pitch, then the mode of the lowest objective "
                        "among pitch, torque and dual) or one mode, searched with it (default auto)")
    p.add_argument("--no-progress", action="store_true", help="no progress lines")
    p.set_defaults(func=_cmd_init)

    p = sub.add_parser("vary", help="a file of discon-py init made again at its chosen point with design variables "
                                    "moved (a candidate for select)")
    p.add_argument("params", help="the designed controller (discon-py init's file)")
    p.add_argument("changes", nargs="+", metavar="NAME=VALUE",
                   help="design variables and their values, e.g. ramp_start_ratio=1.0")
    p.add_argument("-o", "--output", required=True, help="the parameter file to write")
    p.set_defaults(func=_cmd_vary)

    p = sub.add_parser("select", help="the designed controller of the lowest design objective in OpenFAST: from dlc "
                                      "reports of candidates and the model's ROSCO on training winds")
    p.add_argument("reports", nargs="+", metavar="DLC.json",
                   help="dlc reports (dlc.json of discon-py dlc ... --rosco) of the candidates, on the same winds")
    p.add_argument("-o", "--output", required=True, help="the chosen controller's parameter file to write")
    p.set_defaults(func=_cmd_select)

    p = sub.add_parser("convert", help="convert a ROSCO DISCON.IN into a discon_py parameter file")
    p.add_argument("discon_in", help="the ROSCO DISCON.IN to convert")
    p.add_argument("-o", "--output", required=True, help="discon_py parameter file (YAML) to write")
    p.add_argument("--companion", default=None,
                   help="partial discon_py YAML with what DISCON.IN lacks (default: <DISCON.IN>.discon_py.yaml "
                        "if it exists)")
    p.set_defaults(func=_cmd_convert)

    p = sub.add_parser("upgrade", help="copy an OpenFAST v4 model (and every file it names) as v5; v5 files pass "
                                       "unchanged")
    p.add_argument("model", help="the model's .fst (never written to)")
    p.add_argument("-o", "--output", required=True, help="new folder for the upgraded model (must not exist or be empty)")
    p.add_argument("--member-division", type=float, default=None, metavar="M",
                   help="divide every HydroDyn strip-theory member every M metres (MDivSize; default: the model's)")
    p.set_defaults(func=_cmd_upgrade)

    # the sub-command parses its own options (discon_py.openfast.command): this parser takes none
    p = sub.add_parser("openfast", add_help=False, prefix_chars="\0",
                       help="fly discon_py (or ROSCO) in an OpenFAST model: discon-py openfast --help")
    p.add_argument("args", nargs=argparse.REMAINDER)
    p.set_defaults(func=_cmd_openfast)
    from .dlc.command import add_parser as add_dlc
    add_dlc(sub).set_defaults(func=_cmd_dlc)
    _add_pack(sub)
    _document_subcommands(sub)
    return ap


def _document_subcommands(sub) -> None:
    """Every subcommand's --help: its one-line help as the description, and the exit statuses."""
    for action in sub._choices_actions:
        parser = sub.choices[action.dest]
        parser.description = parser.description or action.help
        parser.epilog = EXIT_STATUS_HELP
        parser.formatter_class = argparse.RawDescriptionHelpFormatter


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except (ParameterError, TuningError) as e:
        print(error_message(args.command, e), file=sys.stderr)
        return 2
    except OSError as e:  # an output that cannot be written: the command could not do its work
        print(error_message(args.command, f"{e.filename}: <file>: {e.strerror}" if e.filename else e), file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
