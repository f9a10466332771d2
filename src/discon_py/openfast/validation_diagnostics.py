"""Where the built-in plant and OpenFAST part, load by load (``discon-py validate --diagnostics``).

For each case of a validation (:func:`discon_py.openfast.validation.run_validation`), from its OpenFAST
run and its built-in run:

* the rotor: the built-in thrust's mean against OpenFAST's aerodynamic rotor thrust ``RtFldFxh``, the
  field's mean vertical shear over the window (:func:`discon_py.sim.wind.read_turbsim` of the run's
  ``.bts``), and the built-in rotor's tilt moment M_y (:mod:`discon_py.plant.rotor_aerodynamics`)
  against OpenFAST's non-rotating shaft-tip moment ``LSSTipMys`` (the rotor's weight and its
  aerodynamic tilt moment), mean and STD;
* the structure alone (:func:`open_loop`): the built-in plant's surge, pitch and tower equations
  driven open loop by OpenFAST's own rotor thrust, tilt moment, wave excitation (``B1WvsF1xi``,
  ``B1WvsM1yi``) and hub wind (the tower's drag), from OpenFAST's start, by Heun's method on
  OpenFAST's output steps; a mean that differs here differs in the structure's statics, whatever the
  rotor does.  The open-loop STDs lack the aerodynamic damping the loads' feedback gives each
  simulator, so only their order is telling;
* the tower base (:func:`tower_base_residual`): OpenFAST's mean ``TwrBsMyt`` less the plant's
  tower-base formula (:func:`discon_py.plant.tower_mode.tower_base_moment`, without the tilt moment)
  on OpenFAST's own thrust, platform pitch, tower-top deflection ``YawBrTDxt`` and hub wind.
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Sequence

import numpy as np

from ..plant.frame import pitch_centre_surge, reference_point_surge

#: the table's header rows (Markdown)
HEADER = (
    "| case | thrust built-in [MN] | RtFldFxh [MN] | ratio | s_z [1/s] | M_y built-in / LSSTipMys [MN m] | "
    "STD [MN m] | open-loop surge mean / OpenFAST [m] | STD [m] | open-loop pitch mean / OpenFAST [deg] | "
    "STD [deg] | TwrBsMyt less the formula [MN m] |",
    "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
)


def open_loop(plant, out, z_rc: float, equilibrium_wind: float) -> tuple[np.ndarray, np.ndarray]:
    """(surge at the still-water reference point [m], pitch [rad]) of the built-in structure under
    OpenFAST's loads in ``out`` (an :class:`discon_py.openfast.output.OpenFASTOutput`)."""
    from ..plant.layout import X
    from ..plant.rigid_platform import structure_accelerations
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


def window_shear(fst: Path, ps, transient: float) -> float:
    """Mean vertical shear [1/s] after ``transient`` of the TurbSim field the OpenFAST deck ``fst`` read."""
    from ..sim.wind import read_turbsim
    from .deck import Deck
    field = Deck.read(fst).fst_vt["InflowWind"]["FileName_BTS"]
    w = read_turbsim(str(field).strip('"'), float(ps["rotor_radius"]), float(ps["hub_height"]))
    return float(w.vertical_shear[w.time >= transient].mean())


def tower_base_residual(plant, out, kept) -> float:
    """Mean of OpenFAST's TwrBsMyt less the plant's tower-base moment on OpenFAST's states [N m]."""
    from ..plant.layout import N_STATES, X
    from ..plant.tower_mode import tower_base_moment
    x, dx = np.zeros(N_STATES), np.zeros(N_STATES)
    thrust, pitch = out.si("RtFldFxh")[kept], out.si("PtfmPitch")[kept]
    deflection, wind = out.si("YawBrTDxt")[kept], out.si("Wind1VelX")[kept]
    formula = np.empty(thrust.size)
    for k in range(thrust.size):
        x[X.platform_pitch], x[X.tower_deflection] = pitch[k], deflection[k]
        formula[k] = tower_base_moment(plant.q, x, thrust[k], dx, wind[k])
    return float(np.mean(out.si("TwrBsMyt")[kept] - formula))


def case_row(case, case_dir: Path, ps, plant) -> dict[str, float]:
    """The diagnostics of one :class:`~discon_py.openfast.validation.ValidationCase` whose OpenFAST run is
    in ``case_dir/openfast`` (SI units)."""
    from .output import read_output
    out = read_output(case_dir / "openfast" / "discon_py.outb")
    transient = case.transient
    kept = out.si("Time") >= transient
    builtin = case.builtin.window(transient)
    surge, pitch = open_loop(plant, out, case.pitch_centre_height, case.wind_speed)
    s_of, p_of, tilt = out.si("PtfmSurge")[kept], out.si("PtfmPitch")[kept], out.si("LSSTipMys")[kept]
    own = builtin["rotor_tilt_moment"]
    return {
        "thrust_builtin": float(builtin["thrust"].mean()), "thrust_openfast": float(out.si("RtFldFxh")[kept].mean()),
        "vertical_shear": window_shear(case_dir / "openfast" / "discon_py.fst", ps, transient),
        "tilt_mean_builtin": float(own.mean()), "tilt_mean_openfast": float(tilt.mean()),
        "tilt_std_builtin": float(own.std()), "tilt_std_openfast": float(tilt.std()),
        "surge_mean_open_loop": float(surge[kept].mean()), "surge_mean_openfast": float(s_of.mean()),
        "surge_std_open_loop": float(surge[kept].std()), "surge_std_openfast": float(s_of.std()),
        "pitch_mean_open_loop": float(pitch[kept].mean()), "pitch_mean_openfast": float(p_of.mean()),
        "pitch_std_open_loop": float(pitch[kept].std()), "pitch_std_openfast": float(p_of.std()),
        "tower_base_residual": tower_base_residual(plant, out, kept),
    }


def table_row(name: str, r: dict[str, float]) -> str:
    """One Markdown row of :data:`HEADER` from :func:`case_row`'s values."""
    mn = 1e-6
    return (f"| {name} | {r['thrust_builtin'] * mn:.4f} | {r['thrust_openfast'] * mn:.4f} | "
            f"{r['thrust_builtin'] / r['thrust_openfast']:.3f} | {r['vertical_shear']:.5f} | "
            f"{r['tilt_mean_builtin'] * mn:.2f} / {r['tilt_mean_openfast'] * mn:.2f} | "
            f"{r['tilt_std_builtin'] * mn:.2f} / {r['tilt_std_openfast'] * mn:.2f} | "
            f"{r['surge_mean_open_loop']:.2f} / {r['surge_mean_openfast']:.2f} | "
            f"{r['surge_std_open_loop']:.2f} / {r['surge_std_openfast']:.2f} | "
            f"{math.degrees(r['pitch_mean_open_loop']):.3f} / {math.degrees(r['pitch_mean_openfast']):.3f} | "
            f"{math.degrees(r['pitch_std_open_loop']):.3f} / {math.degrees(r['pitch_std_openfast']):.3f} | "
            f"{r['tower_base_residual'] * mn:.2f} |")


def write_diagnostics(cases: Sequence, output: Path, params_path) -> tuple[Path, list[dict[str, float]]]:
    """Write ``output/diagnostics.md`` for the validation's ``cases`` (its OpenFAST runs in
    ``output/<speed>ms_seed<seed>/openfast``) with the built-in plant of ``params_path``; returns the
    file and each case's :func:`case_row`."""
    from ..params.parameter_file import load
    from ..plant.model import Plant
    output = Path(output)
    ps = load(params_path)
    plant = Plant.from_parameters(ps)
    rows = [case_row(c, output / f"{c.wind_speed:g}ms_seed{c.seed}", ps, plant) for c in cases]
    lines = ["# Where the built-in plant and OpenFAST part", "",
             f"Plant: {params_path}; each case after its transient. The open-loop columns drive the built-in "
             "structure with OpenFAST's own loads (docs/howto/validate.md).", "", *HEADER]
    lines += [table_row(c.name, r) for c, r in zip(cases, rows)]
    path = output / "diagnostics.md"
    path.write_text("\n".join(lines) + "\n")
    return path, rows
