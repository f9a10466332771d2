"""The IEA 22 MW semi's HydroDyn member division: the shipped 0.5 m against 5.0 m (docs/howto/iea22.md).

Each division: the v5 model from ``$DISCON_PY_IEA22_REPO`` (discon_py.openfast.iea22), a steady
16 m/s run of TMAX seconds with ROSCO's libdiscon.so and the model's DISCON.IN, started at the
operating point (blade pitch 14.1 deg, 7.06 rpm, platform pitch 1.8 deg, surge 11 m).  Writes
OUT/<division>/ (the case) and OUT/member_division.json, and prints the wall time of each run and the
mean, STD, minimum and maximum of rotor speed, blade pitch, platform pitch and surge, power and
tower-base fore-aft moment over the whole run (and the mean of its last 2 s), the OpenFAST
process's CPU time, and the largest difference between the runs' series.

    OPENFAST=... DISCON_PY_IEA22_REPO=tests/data/iea22 nice python bench/iea22_member_division.py \\
        --divisions 5.0,0.5 --tmax 20 -o reports/iea22_member_division
"""
from __future__ import annotations

import argparse
import json
import math
import resource
import time
from pathlib import Path

CHANNELS = (("RotSpeed", "rpm"), ("BldPitch1", "deg"), ("PtfmPitch", "deg"), ("PtfmSurge", "m"),
            ("GenPwr", "kW"), ("TwrBsMyt", "kN m"))


def run(division: float | None, tmax: float, out: Path, cache: Path) -> dict:
    from discon_py.openfast import case
    from discon_py.openfast.controllers import rosco_controller
    from discon_py.openfast.deck import Deck
    from discon_py.openfast.iea22 import iea22_semi_model
    from discon_py.openfast.initial_conditions import RPM, InitialConditions

    fst = iea22_semi_model(cache, member_division=division)
    deck = Deck.read(fst)
    setup = rosco_controller(deck.model_discon_in)
    initial = InitialConditions(math.radians(14.1), 7.06 * RPM, math.radians(1.8), 11.0)
    start = time.perf_counter()
    cpu0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    result = case.run_case(fst, setup, case.WindSpec("steady", 16.0), tmax, out / f"{division}", transient=0.0,
                           initial=initial, progress=False, deck=deck)
    wall = time.perf_counter() - start
    cpu1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (cpu1.ru_utime - cpu0.ru_utime) + (cpu1.ru_stime - cpu0.ru_stime)
    o = result.output
    final = o.time >= o.time[-1] - 2.0
    stats = {}
    for name, _ in CHANNELS:
        x = o[name]
        stats[name] = {"mean": float(x.mean()), "std": float(x.std()), "min": float(x.min()), "max": float(x.max()),
                       "final_mean": float(x[final].mean())}
    return {"member_division": division, "fst": str(fst), "wall_seconds": wall, "cpu_seconds": cpu, "stats": stats,
            "series": {name: o[name].tolist() for name, _ in CHANNELS}}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--divisions", default="5.0,0.5")
    ap.add_argument("--tmax", type=float, default=20.0)
    ap.add_argument("-o", "--output", required=True)
    args = ap.parse_args()
    out = Path(args.output).resolve()
    out.mkdir(parents=True, exist_ok=True)
    runs = []
    for text in args.divisions.split(","):
        r = run(float(text), args.tmax, out, out / "models")
        runs.append(r)
        print(f"MDivSize {r['member_division']:g} m: {r['wall_seconds']:.1f} s wall, {r['cpu_seconds']:.1f} s CPU "
              f"(OpenFAST)", flush=True)
        for name, unit in CHANNELS:
            s = r["stats"][name]
            print(f"  {name:10s} mean {s['mean']:.6g} std {s['std']:.4g} min {s['min']:.6g} max {s['max']:.6g} "
                  f"last 2 s {s['final_mean']:.6g} [{unit}]", flush=True)
        (out / "member_division.json").write_text(json.dumps(
            {"tmax": args.tmax, "runs": [{k: v for k, v in x.items() if k != "series"} for x in runs]}, indent=1))
    if len(runs) >= 2:
        import numpy as np
        a, b = runs[0]["series"], runs[1]["series"]
        for name, unit in CHANNELS:
            xa, xb = np.asarray(a[name]), np.asarray(b[name])
            n = min(xa.size, xb.size)
            d = float(np.max(np.abs(xa[:n] - xb[:n])))
            scale = float(np.max(np.abs(xb[:n]))) or 1.0
            print(f"  {name:10s} largest difference {d:.4g} {unit} ({d / scale:.2e} of its largest value)")


if __name__ == "__main__":
    main()
