"""`discon-py sim`: one closed-loop case on the built-in simulator, written as CSV + JSON."""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

from ..errors import error_message
from ..params import parameter_file
from ..params.parameter_file import ParameterSet
from ..tuning import variants
from . import wind as wind_module
from .callbacks import library_step_fn, open_library_turbine
from .simulator import simulate
from .timeseries import TimeSeries


def summary(ts: TimeSeries, params: ParameterSet) -> str:
    """A few lines describing a run (printed by ``discon-py sim``)."""
    rated = params["rated_rotor_speed"] * params["gearbox_ratio"]
    g = ts["generator_speed"]
    lines = [
        f"status              {ts.meta.get('status')}",
        f"rows                {len(ts)} ({ts.time[0]:g} to {ts.time[-1]:g} s)",
        f"wind                mean {np.nanmean(ts['wind']):.3f} m/s, std {np.nanstd(ts['wind']):.3f} m/s",
        f"generator speed     mean {np.nanmean(g) / rated:.4f}, std {np.nanstd(g) / rated:.4f}, "
        f"max {np.nanmax(g) / rated:.4f} x rated",
        f"electrical power    mean {np.nanmean(ts['electrical_power']) / 1e6:.3f} MW",
        f"blade pitch         mean {math.degrees(np.nanmean(ts['blade_pitch'])):.3f} deg",
        f"platform pitch      mean {math.degrees(np.nanmean(ts['platform_pitch'])):.3f} deg, "
        f"std {math.degrees(np.nanstd(ts['platform_pitch'])):.3f} deg",
        f"tower-base moment   mean {np.nanmean(ts['tower_base_moment']) / 1e6:.1f} MN m, "
        f"max {np.nanmax(ts['tower_base_moment']) / 1e6:.1f} MN m",
        f"faults              {int(np.count_nonzero(np.nan_to_num(ts['fault'])))} controller steps with a fault code",
    ]
    return "\n".join(lines)


def cli_sim(args: argparse.Namespace) -> int:
    """``discon-py sim PARAMS.yaml --wind 16 --seed 1 --duration 800 --controller NAME -o OUT.csv``."""
    ps = parameter_file.load(args.params)
    name = getattr(args, "controller", "as-is") or "as-is"
    try:
        variants.lookup(name)
    except ValueError as e:
        print(error_message("sim", e), file=sys.stderr)
        return 2
    resolved = variants.resolve(ps, name)
    duration = float(args.duration)
    dt_plant = float(getattr(args, "dt", None) or 0.01)
    dt_controller = getattr(args, "dt_controller", None)
    turbulence_class = getattr(args, "turbulence_class", "B") or "B"
    wind_file = getattr(args, "wind_file", None)
    if wind_file:
        from ..plant.model import Plant

        def steady_rotor_speed(mean_speed: float) -> float:  # a TurbSim field's blades turn at it (3P)
            return float(Plant.from_parameters(resolved).equilibrium(mean_speed).rotor_speed)

        w = wind_module.read_wind_file(wind_file, resolved["rotor_radius"], resolved["hub_height"],
                                       rotor_speed=steady_rotor_speed)
    elif getattr(args, "steady", False):
        w = wind_module.steady(float(args.wind), duration)
    else:
        w = wind_module.for_turbine(resolved, float(args.wind), int(args.seed), duration,
                                    turbulence_class=turbulence_class)
    step_fn = None
    turbine = None
    scratch = None
    if getattr(args, "library", False):
        import tempfile
        scratch = tempfile.TemporaryDirectory(prefix="discon_py_sim_")
        turbine = open_library_turbine(resolved, scratch.name)
        step_fn = library_step_fn(turbine, resolved)
    from ..plant import waves as wave_module
    sea = None if getattr(args, "still_water", False) else wave_module.for_turbine(resolved, int(args.seed), duration)
    try:
        ts = simulate(resolved, w, duration, dt_plant, dt_controller, step_fn=step_fn,
                      output_every=int(getattr(args, "output_every", 1) or 1), controller_name=name, waves=sea)
    finally:
        if turbine is not None:
            turbine.close()
            scratch.cleanup()
    if turbine is not None:
        ts.meta["controller_path"] = f"DISCON library {turbine.library.path} (Python loop)"
    if not wind_file:
        ts.meta["turbulence_class"] = turbulence_class
    path = ts.write_csv(args.output)
    meta = ts.write_meta(Path(args.output).with_suffix(".json"))
    print(f"wrote {path} ({len(ts)} rows x {len(ts.columns)} columns) and {meta}")
    print(summary(ts, resolved))
    return 0 if ts.ok else 1
