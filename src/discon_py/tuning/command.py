"""`discon-py tune`: tune a parameter file and write the tuned file, the report and figures."""
from __future__ import annotations

import math
import sys
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import TuningError
from ..params import parameter_file
from .gains import tune_parameters
from .report import write_plots, write_report
from .schedule_file import SCHEDULE_MARKER, write_schedule_in_place


def cli_tune(args) -> int:
    """``discon-py tune PARAMS.yaml -o TUNED.yaml [--plots DIR] [--report R.md] [--pi-mode M]
    [--compensation C] [--speed-filter] [--update-schedule]``."""
    output = getattr(args, "output", None)
    in_place = getattr(args, "update_schedule", False)
    if not output and not in_place:
        raise TuningError("give -o TUNED.yaml (a complete tuned parameter file) and/or --update-schedule")
    ps = parameter_file.load(args.params)
    overrides: dict[str, Any] = {}
    if getattr(args, "pi_mode", None):
        overrides["pi_mode"] = args.pi_mode
    if getattr(args, "compensation", None):
        overrides["compensation"] = args.compensation
    if getattr(args, "speed_filter", False):
        overrides["speed_filter"] = True
    tuned, result = tune_parameters(ps, **overrides)
    note = f"pi_mode {result.pi_mode}, compensation {result.compensation}, {len(result)} operating points"
    written = []
    if output:
        out = Path(output)
        out.parent.mkdir(parents=True, exist_ok=True)
        header = (f"Complete parameter file {SCHEDULE_MARKER} from {args.params}\n"
                  f"({note}, {result.wind_speed[0]:g} to {result.wind_speed[-1]:g} m/s).")
        tuned.write(out, header=header)
        written.append(str(out))
    if in_place:
        write_schedule_in_place(args.params, tuned.values, note)
        written.append(f"{args.params} (controller.schedule)")
    report = getattr(args, "report", None)
    if report is None and output:
        report = str(Path(output).with_suffix("")) + ".tuning.md"
    plots = getattr(args, "plots", None)
    figures = write_plots(result, Path(plots)) if plots else []
    if report:
        write_report(result, Path(report), figures=figures)
        written.append(report)
    written.extend(str(f) for f in figures)
    n_nmpz = int(np.count_nonzero(result.nmpz))
    n_nmpz_c = int(np.count_nonzero(result.nmpz_compensated))
    print(f"tuned {len(result)} operating points ({result.wind_speed[0]:g}-{result.wind_speed[-1]:g} m/s, pitch "
          f"{math.degrees(result.pitch[0]):.2f}-{math.degrees(result.pitch[-1]):.2f} deg): {note}")
    print(f"  NMPZ (eq:nmpz) at {n_nmpz} points, with the mode's compensation (eq:nmpz_comp) at {n_nmpz_c}")
    print(f"  cable PID kp {result.cable.kp:.4g} ki {result.cable.ki:.4g} kd {result.cable.kd:.4g} "
          f"(bandwidth {result.cable.bandwidth:.4g} rad/s); ballast gain {result.ballast.integral_gain:.4g} "
          f"(settling {result.ballast.settling_time:.1f} s)")
    for w in result.warnings:
        print(f"  note: {w}")
    for w in written:
        print(f"  wrote {w}")
    sys.stdout.flush()
    return 0
