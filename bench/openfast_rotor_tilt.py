"""The rotor's tilt moment in OpenFAST against the wind's vertical shear: platform.shear_moment_radius
and platform.rotor_tilt_moment.

The rotor's moment about its lateral axis, OpenFAST's non-rotating shaft-tip moment ``LSSTipMys``,
loads the platform and the tower base like the thrust does.  For a vertical shear ``s_z = du/dz`` across
the disc, blade-element reasoning gives the aerodynamic part as the thrust's sensitivity to the local
wind times the second moment of the disc: ``M_y = (dF_a/dv) r_s^2 s_z``, with ``r_s = R / 2`` if that
sensitivity were spread evenly over the disc and larger where the outer blade carries it.  The rest,
``M_0``, is the rotor's weight about the shaft tip (precone and prebend put the blades' centre of mass
upwind of it) and the aerodynamics of the tilted rotor's skewed inflow.

Each case flies the discon_py library on a parameter file in OpenFAST in steady wind with a power-law
profile, in still water, at the ``--speeds`` and the shear exponents ``--exponents`` (default 0 and
0.2), for ``--tmax`` seconds; the statistics are means after ``--transient``.  For each speed it prints
the means, and ``r_s = sqrt(dM / (dF_a/dv ds_z))`` from the exponents' difference, with ``dF_a/dv``
(rotor speed and pitch held) from the parameter file's rotor table at OpenFAST's mean operating
point and ``s_z`` the slope of the plane fitted to the profile over the disc
(:func:`discon_py.sim.wind.power_law_shear`, as :func:`discon_py.sim.wind.read_turbsim` reduces a
field); ``M_0`` is ``LSSTipMys`` at exponent 0.

    OPENFAST=.../openfast .venv/bin/python bench/openfast_rotor_tilt.py params/iea15mw_volturnus.yaml -o out/tilt

(six OpenFAST runs of 200 s, about 2 minutes each on this machine; a run is reused from the result
cache, :mod:`discon_py.openfast.result_cache`, only when its deck, controller, wind, initial conditions
and OpenFAST are the same.)
"""
from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np


def non_rotating_aero_tilt(out) -> np.ndarray:
    """AeroDyn's rotor moment about the non-rotating lateral axis [N m]: RtFldMyh and RtFldMzh, which
    turn with the hub, turned back through the azimuth."""
    psi = out.si("Azimuth")
    return out.si("RtFldMyh") * np.cos(psi) - out.si("RtFldMzh") * np.sin(psi)


def main() -> None:
    from discon_py.openfast import rosco_files
    from discon_py.openfast.case import WindSpec, run_case
    from discon_py.openfast.controllers import discon_py_controller
    from discon_py.openfast.deck import Deck
    from discon_py.openfast.initial_conditions import for_case
    from discon_py.openfast.output import read_output
    from discon_py.params.parameter_file import load
    from discon_py.sim.plant import Plant
    from discon_py.sim.wind import power_law_shear

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("params", type=Path)
    ap.add_argument("--model", default=None, help="OpenFAST model (default: ROSCO's IEA-15-240-RWT-UMaineSemi)")
    ap.add_argument("--speeds", default="14,17,20")
    ap.add_argument("--exponents", default="0,0.2")
    ap.add_argument("--tmax", type=float, default=200.0)
    ap.add_argument("--transient", type=float, default=100.0)
    ap.add_argument("-o", "--output", type=Path, required=True)
    args = ap.parse_args()
    model = Path(args.model) if args.model else rosco_files.umaine_semi_model()
    ps = load(args.params)
    plant = Plant.from_parameters(ps)
    radius = float(ps["rotor_radius"])
    exponents = [float(a) for a in args.exponents.split(",")]
    radii = []
    offsets = []
    for v in (float(x) for x in args.speeds.split(",")):
        rows = []
        for alpha in exponents:
            folder = args.output / f"{v:g}ms_alpha{alpha:g}"
            outb = folder / "discon_py.outb"
            deck = Deck.read(model)
            deck.fst_vt["InflowWind"]["PLExp"] = alpha
            deck.fst_vt["SeaState"]["WaveMod"] = 0  # still water
            setup = discon_py_controller(args.params, folder)
            run_case(model, setup, WindSpec("steady", v), args.tmax, folder, transient=args.transient,
                     initial=for_case(model, v, ps), name="discon_py", progress=False, deck=deck)  # cached
            out = read_output(outb)
            keep = np.asarray(out.si("Time")) >= args.transient - 1e-9

            def mean(values):
                return float(np.mean(np.asarray(values, float)[keep]))

            tilt = mean(out.si("LSSTipMys"))
            aero_tilt = mean(non_rotating_aero_tilt(out))
            rotor_speed, pitch = mean(out.si("RotSpeed")), mean(out.si("BldPitch1"))
            disc_wind = mean(out.si("RtVAvgxh"))
            h = 0.25
            sensitivity = (plant.aero(rotor_speed, disc_wind + h, pitch)[1]
                           - plant.aero(rotor_speed, disc_wind - h, pitch)[1]) / (2.0 * h)
            shear = power_law_shear(v, float(ps["hub_height"]), alpha, radius)
            rows.append((alpha, shear, tilt, aero_tilt, sensitivity))
            print(f"{v:g} m/s, exponent {alpha:g}: s_z {shear:.5f} 1/s; LSSTipMys {tilt / 1e6:.2f} MN m "
                  f"(aerodynamic {aero_tilt / 1e6:.2f}, the rest {(tilt - aero_tilt) / 1e6:.2f}); thrust "
                  f"{mean(out.si('RtFldFxh')) / 1e6:.3f} MN, dF_a/dv {sensitivity / 1e3:.1f} kN/(m/s), "
                  f"rotor {rotor_speed * 30 / math.pi:.3f} rpm, pitch {math.degrees(pitch):.2f} deg, "
                  f"platform pitch {math.degrees(mean(out.si('PtfmPitch'))):.3f} deg")
        (_, s0, m0, _, k0), (_, s1, m1, _, k1) = rows[0], rows[-1]
        r_s = math.sqrt(max((m1 - m0) / (0.5 * (k0 + k1) * (s1 - s0)), 0.0))
        radii.append(r_s)
        offsets.append(m0 - k0 * r_s ** 2 * s0)
        print(f"{v:g} m/s: r_s {r_s:.1f} m ({r_s / radius:.3f} R), M_0 {offsets[-1] / 1e6:.2f} MN m")
    print(f"mean over the speeds: shear_moment_radius {np.mean(radii):.1f} m, rotor_tilt_moment "
          f"{np.mean(offsets):.3g} N m (spread {np.ptp(radii):.1f} m, {np.ptp(offsets) / 1e6:.2f} MN m)")


if __name__ == "__main__":
    main()
