"""discon_py against ROSCO in OpenFAST on a grid of turbulent cases (issue 14's acceptance check).

Each case is what ``discon-py openfast MODEL PARAMS --compare --wind V --seed S`` runs (discon_py's
library and ROSCO's ``libdiscon.so`` with the model's own DISCON.IN on the same TurbSim field and
initial conditions), through the same functions; cases run ``--jobs`` at a time.  The script reads every case's
``compare.json`` and writes ``OUT/verdict.md``: per case, both controllers' generator speed STD,
peak overspeed, platform pitch STD, tower-base fore-aft moment STD and mean power, and whether
discon_py is no worse than ROSCO on each (power: at least 99 % of ROSCO's), with the margin.

::

    M=.venv/lib/python3.11/site-packages/Examples/Test_Cases/IEA-15-240-RWT/IEA-15-240-RWT-UMaineSemi/IEA-15-240-RWT-UMaineSemi.fst
    .venv/bin/python bench/openfast_vs_rosco.py $M params/iea15mw_volturnus.yaml \\
        --speeds 14 17 20 --seeds 1001 1002 1003 --tmax 400 -o out/vs_rosco

A controller's run is reused from the result cache (:mod:`discon_py.openfast.result_cache`) only when
everything that changes it is the same (deck, wind field, TMax, initial conditions, controller library
and input, OpenFAST);
``--report-only`` only writes the table, ``--figures`` an overlay figure per case as well.  Needs ``$OPENFAST`` and ``$TURBSIM`` (or both on PATH)
and the ``rosco`` package.
"""
from __future__ import annotations

import argparse
import json
import math
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

#: (metric key, column heading, scale, format, "lower" if smaller is better else "power")
CRITERIA = (
    ("speed_std_rpm", "gen. speed STD [rpm]", 1.0, ".3f", "lower"),
    ("overspeed", "peak overspeed [%]", 100.0, ".1f", "lower"),
    ("platform_pitch_std", "platform pitch STD [deg]", 180.0 / math.pi, ".3f", "lower"),
    ("tower_std_moment", "tower-base My STD [MN m]", 1e-6, ".1f", "lower"),
    ("power_mean", "mean power [MW]", 1e-6, ".2f", "power"),
)
POWER_RATIO_MIN = 0.99


def case_dir(out: Path, speed: float, seed: int) -> Path:
    return out / f"v{speed:g}_seed{seed}"


def controller_digest(params: str) -> str:
    from discon_py.openfast.controllers import controller_digest as digest_of
    from discon_py.params.parameter_file import load
    return digest_of(load(params))


def run_case(model: str, params: str, speed: float, seed: int, tmax: float, out: Path) -> Path:
    """Both controllers on one TurbSim field from the same initial conditions (as ``--compare``),
    in ``CASE/<controller>/``.  Each run comes from the result cache when its key inputs are those of
    an earlier run (so a new discon_py controller reruns only discon_py), else from OpenFAST."""
    from discon_py.openfast import case as case_module
    from discon_py.openfast.controllers import discon_py_controller, rosco_controller
    from discon_py.openfast.deck import Deck
    from discon_py.openfast.discovery import find_openfast
    from discon_py.openfast.initial_conditions import for_case

    folder = case_dir(out, speed, seed)
    digest = controller_digest(params)
    ours_dir, rosco_dir = folder / "discon_py", folder / "rosco"
    deck = Deck.read(model)
    openfast = find_openfast()
    wind = case_module.resolve_wind(case_module.WindSpec("turbulent", float(speed), int(seed), "B"), deck, tmax)
    ours = discon_py_controller(params, ours_dir)
    initial = for_case(Path(model).resolve(), float(speed), ours.parameters)
    results = {}
    for setup, where in ((ours, ours_dir), (rosco_controller(deck.model_discon_in), rosco_dir)):
        r = case_module.run_case(model, setup, wind, tmax, where, 100.0, initial, progress=False, openfast=openfast)
        results[setup.kind] = {k: (v if math.isfinite(v) else None) for k, v in r.metrics.items()}
    (folder / "compare.json").write_text(json.dumps(
        {"wind": wind.describe(), "tmax": tmax, "transient": 100.0, "parameters_sha256": digest,
         "cases": {k: {"metrics": m} for k, m in results.items()}}, indent=2) + "\n")
    return folder


def write_figure(folder: Path, title: str) -> Path:
    """``CASE/compare.png``: generator speed, blade pitch and platform pitch of both runs overlaid."""
    from discon_py.openfast.figure import plot_cases
    from discon_py.openfast.output import read_output, to_time_series
    series = [(label, to_time_series(read_output(folder / kind / f"{kind}.outb")))
              for label, kind in (("discon_py", "discon_py"), ("ROSCO", "rosco"))]
    path = folder / "compare.png"
    plot_cases(series, path, 100.0, title=title)
    return path


def margins(ours: dict, rosco: dict) -> dict[str, float]:
    """Relative margin per criterion: > 0 means discon_py is better than the bound."""
    out = {}
    for key, _, _, _, kind in CRITERIA:
        a, b = ours[key], rosco[key]
        if kind == "lower":
            out[key] = (b - a) / abs(b) if b else -math.inf
        else:
            out[key] = a / b - POWER_RATIO_MIN
    return out


def verdict_table(out: Path, speeds, seeds) -> tuple[str, bool]:
    lines = ["| case | controller | " + " | ".join(h for _, h, _, _, _ in CRITERIA) + " |",
             "| --- | --- | " + " | ".join("---:" for _ in CRITERIA) + " |"]
    all_met = True
    worst = {key: math.inf for key, *_ in CRITERIA}
    for v in speeds:
        for s in seeds:
            doc = json.loads((case_dir(out, v, s) / "compare.json").read_text())
            ours, rosco = doc["cases"]["discon_py"]["metrics"], doc["cases"]["rosco"]["metrics"]
            m = margins(ours, rosco)
            for key in m:
                worst[key] = min(worst[key], m[key])
            cells_r = [format(rosco[k] * sc, f) for k, _, sc, f, _ in CRITERIA]
            cells_o = []
            for k, _, sc, f, kind in CRITERIA:
                ok = m[k] >= 0
                all_met &= ok
                note = f"{100 * ours[k] / rosco[k]:.1f} %" if kind == "power" else f"{-100 * m[k]:+.0f} %"
                cells_o.append(f"{format(ours[k] * sc, f)} ({note}){'' if ok else ' **worse**'}")
            lines.append(f"| {v:g} m/s seed {s} | ROSCO | " + " | ".join(cells_r) + " |")
            lines.append(f"| {v:g} m/s seed {s} | discon_py | " + " | ".join(cells_o) + " |")
    lines.append("")
    lines.append("Smallest margin over the grid (discon_py better than the bound by): " + ", ".join(
        f"{h.split(' [')[0]} {100 * worst[k]:.1f} %" for k, h, *_ in CRITERIA) + ".")
    lines.append(f"All criteria met in every case: {'yes' if all_met else 'no'}.")
    return "\n".join(lines) + "\n", all_met


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("model")
    ap.add_argument("params")
    ap.add_argument("--speeds", type=float, nargs="+", default=[14.0, 17.0, 20.0])
    ap.add_argument("--seeds", type=int, nargs="+", default=[1001, 1002, 1003])
    ap.add_argument("--tmax", type=float, default=400.0)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("-o", "--output", default="out/vs_rosco")
    ap.add_argument("--report-only", action="store_true")
    ap.add_argument("--figures", action="store_true", help="also write CASE/compare.png for every case")
    args = ap.parse_args(argv)
    out = Path(args.output).resolve()
    if not args.report_only:
        cases = [(v, s) for v in args.speeds for s in args.seeds]
        with ThreadPoolExecutor(args.jobs) as pool:
            for folder in pool.map(lambda c: run_case(args.model, args.params, c[0], c[1], args.tmax, out),
                                   cases):
                print(f"done {folder.name}", flush=True)
    if args.figures:
        for v in args.speeds:
            for seed in args.seeds:
                write_figure(case_dir(out, v, seed), f"{Path(args.model).stem}: {v:g} m/s, TurbSim seed {seed}")
    text, met = verdict_table(out, args.speeds, args.seeds)
    header = (f"# discon_py (`{args.params}`) against ROSCO in OpenFAST\n\n"
              f"Model `{Path(args.model).name}`; TurbSim IEC class B NTM; TMax {args.tmax:g} s, metrics after "
              "100 s. In brackets: discon_py against ROSCO (negative is better; power: percent of ROSCO's, "
              f"bound {100 * POWER_RATIO_MIN:g} %).\n\n")
    (out / "verdict.md").write_text(header + text)
    print(header + text, end="")
    return 0 if met else 1


if __name__ == "__main__":
    raise SystemExit(main())
