"""Where the built-in plant and OpenFAST part, on the runs of ``discon-py validate``.

For each case of a validation folder (its OpenFAST runs are reused; the built-in runs are flown
again, which takes about a minute) it prints

* the rotor: the built-in thrust's mean against OpenFAST's aerodynamic rotor thrust ``RtFldFxh``, and
  the field's mean vertical shear over the window (:func:`discon_py.sim.wind.disc_shear_series` of
  the run's ``.bts``), and the built-in rotor's tilt moment M_y (:mod:`discon_py.plant.rotor_aerodynamics`) against
  OpenFAST's non-rotating shaft-tip moment ``LSSTipMys`` (the rotor's weight and its aerodynamic tilt
  moment), mean and STD;
* the structure alone: the built-in plant's surge, pitch and tower equations driven open loop by
  OpenFAST's own rotor thrust (``RtFldFxh``), tilt moment (``LSSTipMys``), wave excitation
  (``B1WvsF1xi``, ``B1WvsM1yi``) and hub wind (for the tower's drag), from OpenFAST's start, by Heun's
  method on OpenFAST's output steps;
  its surge and pitch means and STDs against OpenFAST's.  A mean that differs here differs in the
  structure's statics, whatever the rotor does; the open-loop STDs lack the aerodynamic damping that
  the loads' feedback gives each simulator, so only their order is telling;
* the tower base: OpenFAST's mean ``TwrBsMyt`` less the plant's tower-base formula
  (:func:`discon_py.plant.tower_mode.tower_base_moment`, without the tilt moment) evaluated on OpenFAST's own
  thrust ``RtFldFxh``, platform pitch, tower-top deflection ``YawBrTDxt`` and hub wind (the inertia
  terms, whose means vanish, left out): what the formula misses of OpenFAST's statics, to set against
  ``LSSTipMys``.

    OPENFAST=.../openfast .venv/bin/python bench/validation_diagnostics.py params/iea15mw_volturnus.yaml \\
        --model $M --speeds 14,17,20 --seeds 1001,1002 -o out/validate [--set tower_drag_area=0 ...]
"""
from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np


def open_loop(plant, out, z_rc: float, equilibrium_wind: float) -> tuple[np.ndarray, np.ndarray]:
    """(surge at the still-water reference point [m], pitch [rad]) of the built-in structure under
    OpenFAST's loads in ``out``."""
    from discon_py.openfast.validation import pitch_centre_surge, reference_point_surge
    from discon_py.plant.layout import X
    from discon_py.plant.rigid_platform import structure_accelerations
    t = out.si("Time")
    thrust, force = out.si("RtFldFxh"), out.si("B1WvsF1xi")
    tilt = out.si("LSSTipMys")
    moment = out.si("B1WvsM1yi") - z_rc * force
    wind = out.si("Wind1VelX")
    x = plant.equilibrium(equilibrium_wind).state()
    phi0 = float(out.si("PtfmPitch")[0])
    x[X.platform_pitch] = phi0
    x[X.platform_surge] = pitch_centre_surge(float(out.si("PtfmSurge")[0]), phi0, z_rc)
    x[X.tower_deflection] = 0.0
    body = [X.platform_surge, X.platform_surge_rate, X.platform_pitch, X.platform_pitch_rate, X.tower_deflection,
            X.tower_deflection_rate]
    for i in body[1::2]:
        x[i] = 0.0
    q = plant.q

    def rate(state, k):
        x[body] = state
        a = structure_accelerations(q, x, thrust[k], force[k], moment[k], wind[k], tilt[k])
        return np.array([state[1], a[0], state[3], a[1], state[5], a[2]])

    state = x[body].copy()
    surge, pitch = np.empty(t.size), np.empty(t.size)
    surge[0], pitch[0] = state[0], phi0
    for k in range(t.size - 1):
        dt = t[k + 1] - t[k]
        k1 = rate(state, k)
        k2 = rate(state + dt * k1, k + 1)
        state = state + 0.5 * dt * (k1 + k2)
        surge[k + 1] = state[0]
        pitch[k + 1] = state[2]
    return reference_point_surge(surge, pitch, z_rc), pitch


def window_shear(case_dir: Path, ps, transient: float) -> float:
    """Mean vertical shear [1/s] after ``transient`` of the TurbSim field the case's OpenFAST run read."""
    from discon_py.openfast.deck import Deck
    from discon_py.sim.wind import read_turbsim
    field = Deck.read(case_dir / "openfast" / "discon_py.fst").fst_vt["InflowWind"]["FileName_BTS"]
    w = read_turbsim(str(field).strip('"'), float(ps["rotor_radius"]), float(ps["hub_height"]))
    return float(w.vertical_shear[w.time >= transient].mean())


def tower_base_residual(plant, out, kept) -> float:
    """Mean of OpenFAST's TwrBsMyt less the plant's tower-base moment on OpenFAST's states [N m]."""
    from discon_py.plant.layout import N_STATES, X
    from discon_py.plant.tower_mode import tower_base_moment
    x, dx = np.zeros(N_STATES), np.zeros(N_STATES)
    thrust, pitch = out.si("RtFldFxh")[kept], out.si("PtfmPitch")[kept]
    deflection, wind = out.si("YawBrTDxt")[kept], out.si("Wind1VelX")[kept]
    formula = np.empty(thrust.size)
    for k in range(thrust.size):
        x[X.platform_pitch], x[X.tower_deflection] = pitch[k], deflection[k]
        formula[k] = tower_base_moment(plant.q, x, thrust[k], dx, wind[k])
    return float(np.mean(out.si("TwrBsMyt")[kept] - formula))


def main() -> None:
    from discon_py.openfast.output import read_output
    from discon_py.openfast.validation import run_validation
    from discon_py.params.parameter_file import load
    from discon_py.plant.frame import pitch_centre_height
    from discon_py.plant.model import Plant

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("params", type=Path)
    ap.add_argument("--model", required=True)
    ap.add_argument("--speeds", default="14,17,20")
    ap.add_argument("--seeds", default="1001,1002")
    ap.add_argument("--tmax", type=float, default=400.0)
    ap.add_argument("--transient", type=float, default=100.0)
    ap.add_argument("-o", "--output", type=Path, required=True, help="the validation folder")
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                    help="a plant parameter of the open-loop structure changed (repeatable), e.g. tower_drag_area=0")
    args = ap.parse_args()
    speeds = [float(v) for v in args.speeds.split(",")]
    seeds = [int(s) for s in args.seeds.split(",")]
    cases = run_validation(args.model, args.params, speeds, seeds, args.tmax, args.transient, args.output,
                           progress=False)
    ps = load(args.params)
    changes = {name: float(value) for name, _, value in (item.partition("=") for item in args.set)}
    plant = Plant.from_parameters(ps.replace(**changes) if changes else ps)
    if changes:
        print(f"open-loop structure with {changes}")
    z_rc = pitch_centre_height(ps.values)
    print("| case | thrust built-in [MN] | RtFldFxh [MN] | ratio | s_z [1/s] | M_y built-in / LSSTipMys [MN m] | "
          "STD [MN m] | "
          "open-loop surge mean / OpenFAST [m] | STD [m] | open-loop pitch mean / OpenFAST [deg] | STD [deg] | "
          "TwrBsMyt less the formula [MN m] |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for c in cases:
        case_dir = args.output / f"{c.wind_speed:g}ms_seed{c.seed}"
        out = read_output(case_dir / "openfast" / "discon_py.outb")
        kept = out.si("Time") >= args.transient
        fx = float(out.si("RtFldFxh")[kept].mean())
        thrust = float(c.builtin.window(args.transient)["thrust"].mean())
        surge, pitch = open_loop(plant, out, z_rc, c.wind_speed)
        s_of, p_of = out.si("PtfmSurge")[kept], out.si("PtfmPitch")[kept]
        tilt = out.si("LSSTipMys")[kept]
        own = c.builtin.window(args.transient)["rotor_tilt_moment"]
        print(f"| {c.wind_speed:g} m/s, seed {c.seed} | {thrust / 1e6:.4f} | {fx / 1e6:.4f} | {thrust / fx:.3f} | "
              f"{window_shear(case_dir, ps, args.transient):.5f} | "
              f"{own.mean() / 1e6:.2f} / {tilt.mean() / 1e6:.2f} | {own.std() / 1e6:.2f} / {tilt.std() / 1e6:.2f} | "
              f"{surge[kept].mean():.2f} / {s_of.mean():.2f} | {surge[kept].std():.2f} / {s_of.std():.2f} | "
              f"{math.degrees(pitch[kept].mean()):.3f} / {math.degrees(p_of.mean()):.3f} | "
              f"{math.degrees(pitch[kept].std()):.3f} / {math.degrees(p_of.std()):.3f} | "
              f"{tower_base_residual(plant, out, kept) / 1e6:.2f} |")


if __name__ == "__main__":
    main()
