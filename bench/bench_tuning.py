"""Benchmark: automated tuning of one turbine (``tune_parameters``), after imports.

    .venv/bin/python bench/bench_tuning.py [--params params/usflowt.yaml] [--repeats R]

Times, in the same run (best and median of R repeats, wall clock):

* the whole ``tune_parameters(ps)`` call (rotor table read, operating points,
  linear model, PI / compensation / NMPZ / cable / ballast tuning, and the
  validated tuned ParameterSet) for 60 and 120 operating points, with the
  analytic derivatives of the bicubic interpolant;
* the same with ``derivative_method="finite_difference"`` (central differences
  of the interpolated torque and thrust) for comparison;
* stages for comparison: reading the table, building the surfaces, and the
  numerical core (steady pitch + partials + linear model + eq:pi_gains) for
  60 and 120 points with both derivative methods.

Target (issue 4): tuning one turbine over at least 50 operating points in
under 1 s after imports.  On a loaded 2-core machine run it with
``OPENBLAS_NUM_THREADS=1``: the surface construction's small matrix products
otherwise spin BLAS threads against the other processes (the header prints
the setting).
"""
from __future__ import annotations

import argparse
import os
import platform
import statistics
import time
from pathlib import Path

import numpy as np

from discon_py.aero.surfaces import RotorAerodynamics, RotorSurfaces
from discon_py.params.parameter_file import load
from discon_py.tuning.gains import pi_gains, pi_targets, tune_parameters
from discon_py.tuning.linear_model import build_linear_model
from discon_py.tuning.operating_points import find_operating_points

ROOT = Path(__file__).resolve().parents[1]


def timed(fn, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times), statistics.median(times)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--params", default=str(ROOT / "params" / "usflowt.yaml"))
    ap.add_argument("--repeats", type=int, default=15)
    args = ap.parse_args()
    ps = load(args.params)
    tune_parameters(ps)  # warm caches (file system, numpy)

    table = ps.rotor_performance()
    surfaces = RotorSurfaces(table)
    rows = []
    for n in (60, 120):
        for method in ("analytic", "finite_difference"):
            best, med = timed(lambda: tune_parameters(ps, operating_points=n, derivative_method=method),
                              args.repeats)
            rows.append((f"tune_parameters, {n} points, {method}", best, med))
    rows.append(("  stage: read the rotor table",) + timed(ps.rotor_performance, args.repeats))
    rows.append(("  stage: build the Cp/Ct/Cq bicubic surfaces",) + timed(lambda: RotorSurfaces(table),
                                                                            args.repeats))
    pts = find_operating_points(ps.values, surfaces)
    aero = RotorAerodynamics(surfaces, ps["rotor_radius"], ps["air_density"])
    omega = np.full(len(pts), pts.rotor_speed)
    rows.append(("  stage: partials at 60 points, analytic",)
                + timed(lambda: aero.partials(omega, pts.wind_speed, pts.pitch), args.repeats))
    rows.append(("  stage: partials at 60 points, finite_difference",)
                + timed(lambda: aero.partials_finite_difference(omega, pts.wind_speed, pts.pitch), args.repeats))
    for n in (60, 120):
        values = {**ps.values, "operating_points": n}
        for method in ("analytic", "finite_difference"):
            def stage():
                pts = find_operating_points(values, surfaces, derivative_method=method)
                model = build_linear_model(pts, values)
                omega, zeta = pi_targets("baseline", pts.wind_speed, values)
                return pi_gains(model.rotor_a, model.rotor_b_pitch, omega, zeta)
            rows.append((f"  stage: points + model + gains, {n} points, {method}",) + timed(stage, args.repeats))

    print(f"bench_tuning: {ps['name']} ({args.params}), {args.repeats} repeats, "
          f"python {platform.python_version()}, {platform.machine()}, "
          f"OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS', 'unset')}")
    for name, best, med in rows:
        print(f"  {name:64s} best {best * 1e3:8.2f} ms   median {med * 1e3:8.2f} ms")
    target = rows[0][2]
    print(f"target: tune one turbine over >= 50 points in < 1 s after imports: median {target:.3f} s -> "
          f"{'met' if target < 1.0 else 'NOT met'}")


if __name__ == "__main__":
    main()
