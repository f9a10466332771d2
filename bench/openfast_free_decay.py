"""Free-decay tests of an OpenFAST floating model (still air, still water, rotor held).

Each test starts the platform from an offset (pitch, surge, or a tower-top deflection)
with aero, servo and waves off and the generator DOF off, and records PtfmPitch,
PtfmSurge, TTDspFA and TwrBsMyt.  For each it prints the rest position (the mean of the
last 100 s), the period of the first cycles from the zero crossings of the motion about
that rest position, and the peak-to-peak logarithmic decrement per cycle (linear damping
ratio at that amplitude), the figures the built-in plant's platform section is checked
against (README, "The built-in simulator against OpenFAST").

    OPENFAST=.../openfast .venv/bin/python bench/openfast_free_decay.py -o out/decay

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

TESTS = {"pitch": ("PtfmPitch", 5.0, 400.0), "surge": ("PtfmSurge", 10.0, 500.0), "tower": ("TTDspFA", 0.5, 60.0)}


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
    ed["TTDspFA"] = offset if test == "tower" else 0.0
    out = vt["outlist"]["ElastoDyn"]
    for c in ("PtfmPitch", "PtfmSurge", "TTDspFA", "TwrBsMyt"):
        out[c] = True
    fst = d.write(case, test)
    subprocess.run([str(exe), str(fst)], cwd=case, check=True, capture_output=True)
    o = read_output(fst.with_suffix(".outb"))
    t = np.asarray(o["Time"], float)
    y = np.asarray(o[channel.upper()] if channel.upper() in o.channels else o[channel], float)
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
    res = {"channel": channel, "offset": offset, "rest": rest, "periods": periods[:6].tolist(),
           "peak_to_peak": peaks[:6], "damping_ratios": zeta[:5],
           "rest_other": {c: float(np.mean(np.asarray(o[c.upper()] if c.upper() in o.channels else o[c])[t >= t[-1] - 50]))
                          for c in ("PtfmPitch", "PtfmSurge", "TwrBsMyt")}}
    return res


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", default=None, help="OpenFAST model (default: ROSCO's IEA-15-240-RWT-UMaineSemi)")
    ap.add_argument("--tests", nargs="+", default=list(TESTS), choices=list(TESTS))
    ap.add_argument("-o", "--output", required=True)
    args = ap.parse_args()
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
