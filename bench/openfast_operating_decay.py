"""Surge decay in operation: OpenFAST and the built-in plant released from a surge offset in steady wind.

Each case flies the discon_py library on a parameter file in steady wind (14 and 20 m/s by default),
in the model's own sea, from the measured operating point with the platform's surge moved downwind by
``--offset`` metres, for ``--tmax`` seconds; the built-in plant flies the same controller record in the
same wind and the run's own wave excitation (:func:`discon_py.openfast.validation.openfast_waves`)
from the same start.  For each it prints the surge's rest, the periods between up-crossings and the
damping ratio of each cycle's peak-to-peak decrement (``bench/openfast_free_decay.py``'s analysis), of
the surge averaged over 20 s (which takes the waves out): the operating damping, aerodynamic and controlled,
that a parked free decay (``bench/openfast_free_decay.py``) does not see.

    OPENFAST=.../openfast .venv/bin/python bench/openfast_operating_decay.py params/iea15mw_volturnus.yaml -o out/opdecay

(two OpenFAST runs of 600 s, about 5 minutes each on this machine; a run is reused from the result
cache, :mod:`discon_py.openfast.result_cache`, only when its deck, controller, wind, initial conditions
and OpenFAST are the same.)
"""
from __future__ import annotations

import argparse
from dataclasses import replace
from pathlib import Path

import numpy as np
from openfast_free_decay import analyse  # bench/, beside this script


def decay(t: np.ndarray, y: np.ndarray, tmax: float, average: float = 20.0) -> dict:
    """:func:`openfast_free_decay.analyse` of ``y`` averaged over ``average`` seconds (the waves taken
    out), its ends of half a window left out."""
    dt = float(t[1] - t[0])
    n = max(1, int(round(average / dt)))
    smooth = np.convolve(y, np.ones(n) / n, mode="same")
    keep = (t > t[0] + average) & (t < t[-1] - average)
    return analyse(t[keep], smooth[keep], tmax)


def report(result: dict) -> str:
    return (f"rest {result['rest']:.2f} m; periods {np.round(result['periods'], 1).tolist()} s; peak-to-peak "
            f"{np.round(result['peak_to_peak'], 2).tolist()} m; damping ratios "
            f"{np.round(result['damping_ratios'], 3).tolist()}")


def main() -> None:
    from discon_py.openfast import rosco_files
    from discon_py.openfast.case import WindSpec, run_case
    from discon_py.openfast.controllers import discon_py_controller
    from discon_py.openfast.deck import Deck
    from discon_py.openfast.initial_conditions import for_case
    from discon_py.openfast.output import read_output
    from discon_py.openfast.validation import initial_state, openfast_waves, reference_point_surge
    from discon_py.params.parameter_file import load
    from discon_py.plant.frame import pitch_centre_height
    from discon_py.sim import simulator, wind

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("params", type=Path)
    ap.add_argument("--model", default=None, help="OpenFAST model (default: ROSCO's IEA-15-240-RWT-UMaineSemi)")
    ap.add_argument("--speeds", default="14,20")
    ap.add_argument("--offset", type=float, default=4.0, help="surge offset from the operating point [m]")
    ap.add_argument("--tmax", type=float, default=600.0)
    ap.add_argument("-o", "--output", type=Path, required=True)
    args = ap.parse_args()
    model = Path(args.model) if args.model else rosco_files.umaine_semi_model()
    ps = load(args.params)
    deck = Deck.read(model)
    for v in (float(x) for x in args.speeds.split(",")):
        folder = args.output / f"{v:g}ms"
        outb = folder / "discon_py.outb"
        start = for_case(model, v, ps)
        start = replace(start, platform_surge=start.platform_surge + args.offset)
        setup = discon_py_controller(args.params, folder)
        run_case(model, setup, WindSpec("steady", v), args.tmax, folder, transient=min(100.0, args.tmax / 2),
                 initial=start, name="discon_py", progress=False)  # cached by its key inputs
        out = read_output(outb)
        t = np.asarray(out.si("Time"))
        of = decay(t, np.asarray(out.si("PtfmSurge")), args.tmax)
        print(f"{v:g} m/s OpenFAST: surge from {out.si('PtfmSurge')[0]:.2f} m, {report(of)}")
        steady = wind.steady(v, 1e5)
        x0 = initial_state(ps, start, steady, deck)
        bi = simulator.simulate(ps, steady, args.tmax, 0.01, initial=x0, waves=openfast_waves(deck, out, ps))
        surge = reference_point_surge(bi["platform_surge"], bi["platform_pitch"], pitch_centre_height(ps.values))
        b = decay(bi["time"], surge, args.tmax)
        print(f"{v:g} m/s built-in: {report(b)}")


if __name__ == "__main__":
    main()
