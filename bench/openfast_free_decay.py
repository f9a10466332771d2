"""Free-decay tests of an OpenFAST floating model (still air, still water, rotor held).

Each test starts the platform from an offset (pitch, surge, or a tower-top deflection)
with aero, servo and waves off and the generator DOF off ("tower-rigid": the blades rigid and
the tower's second mode off, the built-in plant's flexibility; "tower-fixed": the platform held
as well, the fixed-base mode), and records PtfmPitch,
PtfmSurge, TTDspFA and TwrBsMyt.  For each it prints the rest position (the mean of the
last 100 s), the period of the first cycles from the zero crossings of the motion about
that rest position, and the peak-to-peak logarithmic decrement per cycle (linear damping
ratio at that amplitude), the figures the built-in plant's platform section is checked
against (docs/explanation/plant.md, "Where its parameters come from").

    OPENFAST=.../openfast .venv/bin/python bench/openfast_free_decay.py -o out/decay
    .venv/bin/python bench/openfast_free_decay.py -o out/decay --builtin params/iea15mw_volturnus.yaml --builtin-only

(three OpenFAST runs, 400 s, 400 s and 60 s of simulated time; a few minutes).
"""
from __future__ import annotations

import argparse
import json
import math
import subprocess
from pathlib import Path

import numpy as np

from discon_py.openfast import rosco_files
from discon_py.openfast.deck import Deck
from discon_py.openfast.discovery import find_openfast
from discon_py.openfast.output import read_output

TESTS = {"pitch": ("PtfmPitch", 5.0, 400.0), "surge": ("PtfmSurge", 10.0, 500.0), "tower": ("TTDspFA", 0.5, 60.0),
         "tower-rigid": ("TTDspFA", 0.5, 120.0), "tower-fixed": ("TTDspFA", 0.5, 40.0)}
#: the tower tests that keep only the tower's first fore-aft mode of the structure's flexibility (the built-in
#: plant's): rigid blades, no second mode; "tower-fixed" holds the platform as well (the fixed-base mode)
_RIGID = ("FlapDOF1", "FlapDOF2", "EdgeDOF", "TwFADOF2")
_PLATFORM = ("PtfmSgDOF", "PtfmSwDOF", "PtfmHvDOF", "PtfmRDOF", "PtfmPDOF", "PtfmYDOF")


def run_decay(model: Path, test: str, case: Path, exe) -> dict:
    channel, offset, tmax = TESTS[test]
    d = Deck.read(model)
    vt = d.fst_vt
    vt["Fst"].update(CompAero=0, CompInflow=0, CompServo=0, TMax=tmax, OutFileFmt=2)
    vt["SeaState"]["WaveMod"] = 0
    ed = vt["ElastoDyn"]
    ed["GenDOF"] = False
    ed["RotSpeed"] = 0.0
    ed["PtfmPitch"] = offset if test == "pitch" else 0.0
    ed["PtfmSurge"] = offset if test == "surge" else 0.0
    ed["TTDspFA"] = offset if test.startswith("tower") else 0.0
    for dof in (_RIGID if test in ("tower-rigid", "tower-fixed") else ()) + (_PLATFORM if test == "tower-fixed" else ()):
        ed[dof] = False
    out = vt["outlist"]["ElastoDyn"]
    for c in ("PtfmPitch", "PtfmSurge", "TTDspFA", "TwrBsMyt"):
        out[c] = True
    fst = d.write(case, test)
    subprocess.run([str(exe), str(fst)], cwd=case, check=True, capture_output=True)
    o = read_output(fst.with_suffix(".outb"))
    t = np.asarray(o["Time"], float)
    y = np.asarray(o[channel.upper()] if channel.upper() in o.channels else o[channel], float)
    res = analyse(t, y, tmax)
    def tail_mean(c):
        return float(np.mean(np.asarray(o[c.upper()] if c.upper() in o.channels else o[c])[t >= t[-1] - 50]))
    res.update(channel=channel, offset=offset, rest_other={c: tail_mean(c) for c in ("PtfmPitch", "PtfmSurge", "TwrBsMyt")})
    return res


def analyse(t: np.ndarray, y: np.ndarray, tmax: float) -> dict:
    """Rest (mean of the last 100 s or third), periods between up-crossings of the rest, and the damping
    ratio of each cycle's peak-to-peak logarithmic decrement."""
    rest = float(np.mean(y[t >= t[-1] - min(100.0, tmax / 3)]))
    z = y - rest
    up = np.where((z[:-1] < 0.0) & (z[1:] >= 0.0))[0]
    crossings = t[up] - z[up] * (t[up + 1] - t[up]) / (z[up + 1] - z[up])
    periods = np.diff(crossings)
    peaks = []
    for a, b in zip(up[:-1], up[1:]):
        peaks.append(float(np.max(z[a:b]) - np.min(z[a:b])))
    decrement = [math.log(p0 / p1) for p0, p1 in zip(peaks[:-1], peaks[1:]) if p1 > 0]
    zeta = [dl / math.sqrt(4 * math.pi ** 2 + dl ** 2) for dl in decrement]
    return {"rest": rest, "periods": periods[:6].tolist(), "peak_to_peak": peaks[:6], "damping_ratios": zeta[:5]}


def builtin_decay(params: Path, test: str) -> dict:
    """The same test on the built-in plant of a parameter file: still air (the wind at 0, the rotor
    parked and feathered, so neither the rotor nor the tower drag works), still water, the platform
    released from the offset about its rest."""
    from discon_py.params.parameter_file import load
    from discon_py.plant.integrator import new_work
    from discon_py.plant.layout import N_COMMANDS, N_STATES, U, X
    from discon_py.plant.model import Plant
    from discon_py.sim import simulator
    from discon_py.sim.timeseries import N_COLUMNS, C
    channel, offset, tmax = TESTS[test]
    plant = Plant.from_parameters(load(params))
    if test == "tower-fixed":  # the platform held: the mass matrix of the tower mode alone
        from discon_py.plant.layout import Q
        plant.q[Q.inverse_mass:Q.inverse_mass + 9] = 0.0
        plant.q[Q.inverse_mass + 8] = 1.0 / float(plant.values["tower_modal_mass"])
    x = np.zeros(N_STATES)
    x[X.platform_surge], x[X.platform_pitch], x[X.tower_deflection] = plant.static_offsets(0.0)
    state, column, scale = {"pitch": (X.platform_pitch, C.platform_pitch, math.radians(1.0)),
                            "surge": (X.platform_surge, C.platform_surge, 1.0),
                            "tower": (X.tower_deflection, C.tower_deflection, 1.0)}[test.split("-")[0]]
    x[state] += offset * scale
    u = np.zeros(N_COMMANDS)
    u[U.pitch_command] = x[X.blade_pitch] = math.radians(90.0)
    n = int(round(tmax / 0.01))
    rows = np.zeros((n + 1, N_COLUMNS))
    simulator.advance(plant.q, *plant.surfaces, np.array([0.0, 1e9]), np.zeros(2), 0.0, np.zeros(1), np.zeros((1, 2)),
                      0.0, x, u, np.zeros(3), 0, n, 0.01, plant.multistep_from(0.01, n), 1, rows, new_work())
    y = rows[:n, column] / scale
    res = analyse(np.arange(n) * 0.01, y, tmax)
    res.update(channel=f"built-in {test}", offset=offset)
    return res


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", default=None, help="OpenFAST model (default: ROSCO's IEA-15-240-RWT-UMaineSemi)")
    ap.add_argument("--tests", nargs="+", default=list(TESTS), choices=list(TESTS))
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--builtin", type=Path, default=None,
                    help="also run the tests on this parameter file's built-in plant")
    ap.add_argument("--builtin-only", action="store_true", help="only the built-in plant's tests")
    args = ap.parse_args()
    if args.builtin:
        for test in args.tests:
            r = builtin_decay(args.builtin, test)
            print(f"built-in {test}: from {r['offset']:g}, rest {r['rest']:.4g}; periods "
                  + ", ".join(f"{p:.2f}" for p in r["periods"]) + " s; damping ratios "
                  + ", ".join(f"{z:.3f}" for z in r["damping_ratios"]), flush=True)
        if args.builtin_only:
            return
    model = Path(args.model) if args.model else rosco_files.umaine_semi_model()
    exe = find_openfast()
    out = Path(args.output).resolve()
    results = {}
    for test in args.tests:
        r = run_decay(model, test, out / test, exe)
        results[test] = r
        print(f"{test}: {r['channel']} from {r['offset']:g}, rest {r['rest']:.4g}; periods "
              + ", ".join(f"{p:.2f}" for p in r["periods"]) + " s; damping ratios "
              + ", ".join(f"{z:.3f}" for z in r["damping_ratios"]) + f"; at rest {r['rest_other']}", flush=True)
    (out / "free_decay.json").write_text(json.dumps(results, indent=2) + "\n")


if __name__ == "__main__":
    main()
