"""Where the built-in plant and OpenFAST part, on the runs of ``discon-py validate``.

For each case of a validation folder (its OpenFAST runs are reused; the built-in runs are flown
again, which takes about a minute) it prints

* the rotor: the built-in thrust's mean against OpenFAST's aerodynamic rotor thrust ``RtFldFxh``, and
  OpenFAST's mean non-rotating shaft-tip tilt moment ``LSSTipMys`` (the rotor's weight and its
  aerodynamic tilt moment from the field's shear, which the plant's one rotor-equivalent wind lacks);
* the structure alone: the built-in plant's surge, pitch and tower equations driven open loop by
  OpenFAST's own rotor thrust (``RtFldFxh``), wave excitation (``B1WvsF1xi``, ``B1WvsM1yi``) and hub
  wind (for the tower's drag), from OpenFAST's start, by Heun's method on OpenFAST's output steps;
  its surge and pitch means and STDs against OpenFAST's.  A mean that differs here differs in the
  structure's statics, whatever the rotor does; the open-loop STDs lack the aerodynamic damping that
  the loads' feedback gives each simulator, so only their order is telling.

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
    from discon_py.sim.plant import X, structure_accelerations
    t = out.si("Time")
    thrust, force = out.si("RtFldFxh"), out.si("B1WvsF1xi")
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
        a = structure_accelerations(q, x, thrust[k], force[k], moment[k], wind[k])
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


def main() -> None:
    from discon_py.openfast.output import read_output
    from discon_py.openfast.validation import run_validation
    from discon_py.params.actuator_geometry import pitch_centre_height
    from discon_py.params.parameter_file import load
    from discon_py.sim.plant import Plant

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
    print("| case | thrust built-in [MN] | RtFldFxh [MN] | ratio | LSSTipMys [MN m] | open-loop surge mean / "
          "OpenFAST [m] | STD [m] | open-loop pitch mean / OpenFAST [deg] | STD [deg] |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for c in cases:
        out = read_output(args.output / f"{c.wind_speed:g}ms_seed{c.seed}" / "openfast" / "discon_py.outb")
        kept = out.si("Time") >= args.transient
        fx = float(out.si("RtFldFxh")[kept].mean())
        thrust = float(c.builtin.window(args.transient)["thrust"].mean())
        surge, pitch = open_loop(plant, out, z_rc, c.wind_speed)
        s_of, p_of = out.si("PtfmSurge")[kept], out.si("PtfmPitch")[kept]
        tilt = float(out.si("LSSTipMys")[kept].mean()) if "LSSTipMys" in out else float("nan")
        print(f"| {c.wind_speed:g} m/s, seed {c.seed} | {thrust / 1e6:.4f} | {fx / 1e6:.4f} | {thrust / fx:.3f} | "
              f"{tilt / 1e6:.2f} | "
              f"{surge[kept].mean():.2f} / {s_of.mean():.2f} | {surge[kept].std():.2f} / {s_of.std():.2f} | "
              f"{math.degrees(pitch[kept].mean()):.3f} / {math.degrees(p_of.mean()):.3f} | "
              f"{math.degrees(pitch[kept].std()):.3f} / {math.degrees(p_of.std()):.3f} |")


if __name__ == "__main__":
    main()
