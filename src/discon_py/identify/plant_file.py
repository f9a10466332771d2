"""``discon-py identify``: the turbine and platform sections of a parameter file from an OpenFAST model.

The rules, each recorded in the written file's ``provenance.values`` beside the number it gave:

* read from the deck (:mod:`.deck_properties`): the rotor radius (ElastoDyn TipRad), hub height, gearbox,
  the rotor's and the generator's inertias, shaft tilt and overhang, the generator efficiency (ServoDyn
  GenEff), the structure's masses and the tower's first fore-aft mode, WAMIT's added mass and hydrostatics,
  AeroDyn's tower drag under the deck's own shear exponent, the sea state, the fairleads and anchors;
* the pitch centre z_rc is where the mass matrix (structure plus zero-frequency added mass) couples surge
  and pitch no more: z_rc = m_x,phi / m_x,x about the still-water origin; the thrust lever is the hub height
  above it;
* the operating offset, where the mooring is linearised, is OpenFAST's mean surge and pitch in the unsheared
  steady-wind run with the model's own controller (below); without ROSCO, the static equilibrium under the
  rated thrust (the rotor table's C_t at the rated wind, rotor speed and fine pitch): surge from the
  identified mooring curve, pitch from the hydrostatic, weight and mooring stiffness;
* identified from OpenFAST runs of the model itself (:mod:`.experiments`, :mod:`.fits`): the mooring's surge
  curve (the platform held at offsets from 0 to 12.5 % of the water depth), its stiffness matrix at the
  operating offset (central differences of +-1 m and +-0.5 deg), the linear and quadratic damping of pitch and
  surge from free decays from the operating offset, and the pitch moment per metre of each line's lengthening.

* with the model's own ROSCO controller (ROSCO's library and the DISCON.IN ServoDyn names), two steady-wind
  runs at 1.5 x the rated wind speed, without and with shear: the rotor's tilt moment M_y = (dF_a/dv) r_s^2
  s_z + M_0 and the pitch moment on the platform that puts the built-in plant's static pitch where OpenFAST's
  mean pitch is (these runs are the file's training cases).  Without ROSCO they are not identified: a merged
  file keeps its values, a new file takes the declarations' defaults, and the provenance says so.
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np

from ..errors import ParameterError
from . import deck_properties as dp, experiments, fits
from .experiments import IdentificationError

#: the keys identify writes (turbine and platform sections, and the cable lines' geometry)
IDENTIFIED_KEYS: tuple[str, ...] = (
    "turbine.rotor_radius", "turbine.hub_height", "turbine.gearbox_ratio", "turbine.rotor_inertia",
    "turbine.generator_inertia", "turbine.generator_efficiency", "turbine.shaft_tilt", "turbine.rotor_overhang",
    "platform.pitch_inertia", "platform.pitch_damping", "platform.pitch_stiffness",
    "platform.pitch_stiffness_includes_lines", "platform.thrust_lever", "platform.pitch_quadratic_damping",
    "platform.tower_base_height", "platform.rna_mass", "platform.tower_mass", "platform.tower_centre_height",
    "platform.tower_second_moment", "platform.rna_weight_moment", "platform.surge_mass",
    "platform.surge_pitch_mass", "platform.surge_stiffness", "platform.surge_cubic_stiffness",
    "platform.surge_pitch_stiffness", "platform.surge_damping", "platform.surge_quadratic_damping",
    "platform.tower_modal_mass", "platform.tower_participation_mass", "platform.tower_participation_moment",
    "platform.tower_frequency", "platform.tower_damping_ratio", "platform.tower_drag_area",
    "platform.tower_drag_height", "platform.wave_height", "platform.wave_peak_period", "platform.wave_peak_shape",
    "platform.wave_excitation_file", "platform.wave_length_scale", "platform.water_density",
    "actuators.cable_count", "actuators.cable_first_azimuth", "actuators.cable_moment_per_length",
    "actuators.cable_fairlead_radius", "actuators.cable_fairlead_height", "actuators.cable_anchor_radius",
    "actuators.cable_anchor_depth", "actuators.cable_pretension",
    "platform.pitch_moment_offset", "platform.shear_moment_radius", "platform.rotor_tilt_moment",
)
#: identified only with the model's own controller flying the rotor (steady-wind runs with ROSCO); without it a
#: merged file keeps its values and a new file the declarations' defaults
NOT_IDENTIFIED = ("platform.pitch_moment_offset", "platform.shear_moment_radius", "platform.rotor_tilt_moment")
#: the mooring curve's offsets, as fractions of the water depth
CURVE_FRACTIONS = (0.0, 0.025, 0.05, 0.075, 0.1, 0.125)
SURGE_STEP = 1.0  # m, the stiffness matrix's central differences
PITCH_STEP = math.radians(0.5)
LINE_STEP = 1.0  # m of lengthening
PITCH_DECAY_SECONDS = 200.0
SURGE_DECAY_SECONDS = 600.0
SURGE_DECAY_FRACTION = 0.1  # the surge decay starts from 10 % of the water depth
#: the steady-wind runs of the rotor's tilt moment: the speed per rated wind speed, the second shear exponent,
#: the run's length and the transient before its means
TILT_SPEED_PER_RATED = 1.5
TILT_SHEAR = 0.2
TILT_SECONDS = 200.0
TILT_TRANSIENT = 120.0


@dataclass
class Identified:
    """The identified values {parameter key: value} and their provenance {key: how}."""

    model: Path
    values: dict[str, Any] = field(default_factory=dict)
    how: dict[str, dict] = field(default_factory=dict)
    runs: list[dict] = field(default_factory=list)
    training_cases: list[dict] = field(default_factory=list)  # the steady winds the fits used

    def put(self, key: str, value: Any, **how: Any) -> None:
        if key not in IDENTIFIED_KEYS:
            raise AssertionError(f"{key} is not one of identify's keys")
        self.values[key] = float(value) if isinstance(value, (float, np.floating)) else value
        self.how[key] = {k: v for k, v in how.items() if v is not None}

    def provenance(self, openfast: str) -> dict:
        return {"generated_by": "discon-py identify", "model": str(self.model), "openfast": openfast,
                "training_cases": list(self.training_cases),
                "not_identified": [k for k in NOT_IDENTIFIED if k not in self.values],
                "runs": [{k: r[k] for k in ("run", "key", "tmax")} for r in self.runs],
                "cache": "discon_py.openfast.result_cache (the key: SHA-256 of the deck, its files, the controller "
                         "and OpenFAST)",
                "values": {k: self.how[k] for k in IDENTIFIED_KEYS if k in self.how}}


def _setting(vt: dict, key: str, default: float) -> float:
    """A sea setting: SeaState's, unless it is "default" or absent, then the .fst's (then ``default``)."""
    for section in (vt.get("SeaState", {}), vt["Fst"]):
        raw = section.get(key)
        try:
            return float(raw)
        except (TypeError, ValueError):
            continue
    return float(default)


def _source(deck, module: str) -> str:
    return f"{deck.source.name} ({module})"


def _rated_thrust(ps) -> float:
    """The rotor's thrust [N] at the rated wind speed, rated rotor speed and fine pitch (the rotor table's
    C_t at the nearest tabulated pitch, interpolated in the tip-speed ratio)."""
    table = ps.rotor_performance()
    v = float(ps["rated_wind_speed"])
    radius = float(ps["rotor_radius"])
    tsr = float(ps["rated_rotor_speed"]) * radius / v
    column = int(np.argmin(np.abs(table.pitch - float(ps["pitch_min"]))))
    ct = float(np.interp(tsr, table.tsr, table.ct[:, column]))
    return 0.5 * float(ps["air_density"]) * math.pi * radius ** 2 * v * v * ct


def identify(model: str | os.PathLike, controller, cache: str | os.PathLike, exe: Path,
             on_run: Callable[[str, bool], None] | None = None, rosco_input: Path | None = None,
             workers: int = 2) -> Identified:
    """Identify the plant of the OpenFAST ``model`` (``controller``: the validated parameter set of its
    controller, for the rotor table and the ratings of the operating offset; ``rosco_input``: the model's
    ROSCO DISCON.IN, which flies the steady-wind runs of the rotor's tilt moment, or None to leave those
    parameters unidentified); ``workers``: OpenFAST runs at once."""
    from ..openfast.deck import Deck
    deck = Deck.read(model)
    vt = deck.fst_vt
    ident = Identified(deck.source)
    ed, tower, blade = vt["ElastoDyn"], vt["ElastoDynTower"], vt["ElastoDynBlade"]
    if isinstance(blade, list):
        blade = blade[0]
    ed_src, tower_src = _source(deck, "ElastoDyn"), _source(deck, "ElastoDyn tower")
    for key in ("TipRad", "HubRad", "TowerHt", "TowerBsHt", "Twr2Shft", "OverHang", "ShftTilt", "GBRatio",
                "PtfmMass", "PtfmPIner", "NacMass", "HubMass", "YawBrMass"):
        dp._float(ed, key, ed_src)
    if int(vt["Fst"].get("CompHydro", 0)) != 1 or int(vt["Fst"].get("CompMooring", 0)) != 3:
        raise ParameterError(str(deck.source), "CompHydro, CompMooring",
                             "a floating model with HydroDyn (1) and MoorDyn (3)",
                             f"{vt['Fst'].get('CompHydro')}, {vt['Fst'].get('CompMooring')}")
    ed.setdefault("BladeMass", None)
    if not ed["BladeMass"]:
        ed["BladeMass"] = dp.blade_mass(ed, blade)
    tilt = math.radians(-float(ed["ShftTilt"]))
    rotor_inertia, rotor_transverse = dp.rotor_inertias(ed, blade)
    ident.put("turbine.rotor_radius", float(ed["TipRad"]), source=f"{ed_src} TipRad")
    ident.put("turbine.hub_height", dp.hub_height(ed), source=f"{ed_src} TowerHt + Twr2Shft + |OverHang| sin(tilt)")
    ident.put("turbine.gearbox_ratio", float(ed["GBRatio"]), source=f"{ed_src} GBRatio")
    ident.put("turbine.rotor_inertia", rotor_inertia,
              source=f"{ed_src} HubIner + NumBl int mu (r cos(PreCone))^2 dr of the blade file")
    ident.put("turbine.generator_inertia", float(ed.get("GenIner", 0.0) or 0.0), source=f"{ed_src} GenIner")
    ident.put("turbine.generator_efficiency", float(vt["ServoDyn"].get("GenEff", 100.0)) / 100.0,
              source=f"{_source(deck, 'ServoDyn')} GenEff")
    ident.put("turbine.shaft_tilt", tilt, source=f"{ed_src} -ShftTilt")
    ident.put("turbine.rotor_overhang", abs(float(ed["OverHang"])) * math.cos(tilt), source=f"{ed_src} |OverHang| cos(tilt)")

    # the structure and the added mass about the still-water origin
    rough = dp.rigid_body(ed, {"tower_mass": 0.0, "tower_centre_height": 0.0, "tower_second_moment_about_base": 0.0},
                          rotor_transverse)
    tm0 = dp.tower_mode(ed, tower, rough["top_mass"], rough["top_height"] - float(ed["TowerHt"]), rough["top_inertia"])
    rb = dp.rigid_body(ed, tm0, rotor_transverse)
    hd = vt["HydroDyn"]
    pot = hd["PotFile"][0] if isinstance(hd["PotFile"], (list, tuple)) else hd["PotFile"]
    root = Path(str(pot).strip('"'))
    if not root.is_absolute():
        root = deck.source.parent / root
    rho_w = _setting(vt, "WtrDens", 1025.0)
    added, hst = dp.wamit_matrices(root, rho_w)
    idx = np.ix_([0, 4], [0, 4])
    m_origin = np.array([[rb["mass"], rb["mass"] * rb["z_g"]], [rb["mass"] * rb["z_g"], rb["pitch_inertia_origin"]]])
    m_origin = m_origin + added[idx]
    z_rc = float(m_origin[0, 1] / m_origin[0, 0])
    transform = np.array([[1.0, -z_rc], [0.0, 1.0]])  # (x of z_rc, phi) -> (x of the origin, phi)
    m_rc = transform.T @ m_origin @ transform
    tm = dp.tower_mode(ed, tower, rb["top_mass"], rb["top_height"] - float(ed["TowerHt"]), rb["top_inertia"], z_rc)
    wamit = f"{root.name}.1 (period -1) and ElastoDyn's masses"
    ident.put("platform.thrust_lever", rb["hub_height"] - z_rc,
              source=f"hub height minus z_rc = m_x,phi / m_x,x = {z_rc:.3f} m (structure + {wamit})")
    ident.put("platform.pitch_inertia", m_rc[1, 1], source=f"{wamit}, about z_rc")
    ident.put("platform.surge_mass", m_rc[0, 0], source=f"{wamit}")
    ident.put("platform.surge_pitch_mass", m_rc[0, 1], source="zero by the choice of z_rc")
    ident.put("platform.rna_mass", rb["top_mass"], source=f"{ed_src} NacMass + YawBrMass + HubMass + blades")
    ident.put("platform.rna_weight_moment", rb["overhang_moment"], source=f"{ed_src} g sum m_i x_i of the parts")
    ident.put("platform.tower_base_height", float(ed["TowerBsHt"]), source=f"{ed_src} TowerBsHt")
    ident.put("platform.tower_mass", tm["tower_mass"], source=f"{tower_src} TMassDen x AdjTwMa integrated")
    ident.put("platform.tower_centre_height", tm["tower_centre_height"], source=f"{tower_src} mass distribution")
    ident.put("platform.tower_second_moment", tm["tower_second_moment_about_base"], source=f"{tower_src} about the base")
    for key in ("tower_modal_mass", "tower_participation_mass", "tower_participation_moment", "tower_frequency"):
        ident.put(f"platform.{key}", tm[key], source=f"{tower_src} TwFAM1Sh, TwFAStif with the RNA rigid above the "
                  "top (Rayleigh quotient with gravity softening)")
    ident.put("platform.tower_damping_ratio", float(tower.get("TwrFADmp1", 1.0)) / 100.0, source=f"{tower_src} TwrFADmp(1)")
    shear = float(vt["InflowWind"].get("PLExp", 0.14))
    area, height = dp.tower_drag(vt["AeroDyn"], rb["hub_height"], shear)
    ident.put("platform.tower_drag_area", area, source=f"{_source(deck, 'AeroDyn')} TwrDiam, TwrCd under PLExp {shear:g}")
    ident.put("platform.tower_drag_height", height if area > 0 else 0.0, source="its centre of pressure")
    sea = vt.get("SeaState", {})
    waves = int(sea.get("WaveMod", 0) or 0) != 0
    ident.put("platform.wave_height", float(sea.get("WaveHs", 0.0)) if waves else 0.0, source="SeaState WaveHs")
    ident.put("platform.wave_peak_period", float(sea.get("WaveTp", 10.0)) or 10.0, source="SeaState WaveTp")
    shape = sea.get("WavePkShp", 0.0)
    ident.put("platform.wave_peak_shape", float(shape) if isinstance(shape, (int, float)) else 0.0,
              source="SeaState WavePkShp (DEFAULT: 0, the spectrum's own)")
    ident.put("platform.wave_excitation_file", str(Path(str(root) + ".3")), source="HydroDyn PotFile .3")
    ulen = hd.get("WAMITULEN", 1.0)
    ident.put("platform.wave_length_scale", float(np.atleast_1d(ulen)[0]), source="HydroDyn WAMITULEN")
    ident.put("platform.water_density", rho_w, source="SeaState WtrDens")

    # the OpenFAST runs, in three rounds of independent runs (each round on ``workers`` at once)
    runner = experiments.Runner(deck, Path(cache), exe, on_run)
    depth = _setting(vt, "WtrDpth", 200.0)
    offsets = [f * depth for f in CURVE_FRACTIONS]
    thrust = _rated_thrust(controller)
    k_hydro = hst[idx] + np.array([[0.0, 0.0], [0.0, -rb["mass"] * dp.GRAVITY * rb["z_g"]]])
    load = np.array([thrust, thrust * rb["hub_height"] + rb["overhang_moment"]])  # about the origin
    pitch_guess = float(load[1] / k_hydro[1, 1])
    tilt = None
    if rosco_input is not None:
        from ..openfast.controllers import rosco_controller
        from ..openfast.initial_conditions import for_case
        tilt_speed = TILT_SPEED_PER_RATED * float(controller["rated_wind_speed"])
        initial = for_case(deck.source, tilt_speed)  # a measured table of the model, where there is one
        if initial.blade_pitch is None:  # else the controller's steady state
            initial = for_case(deck.source, tilt_speed, controller)
        tilt = (rosco_controller(rosco_input), tilt_speed, initial)
    first = [lambda s=s: experiments.held_mooring_loads(runner, s, 0.0) for s in offsets]
    first += [lambda: experiments.free_decay(runner, "pitch", pitch_guess, PITCH_DECAY_SECONDS),
              lambda: experiments.free_decay(runner, "surge", SURGE_DECAY_FRACTION * depth, SURGE_DECAY_SECONDS)]
    if tilt is not None:
        first += [lambda e=e: experiments.steady_wind(runner, tilt[0], tilt[1], e, TILT_SECONDS, TILT_TRANSIENT,
                                                      tilt[2]) for e in (0.0, TILT_SHEAR)]
    results = experiments.run_all(first, workers)
    curve_results, (pitch_run, surge_run), tilt_runs = results[:len(offsets)], results[len(offsets):len(offsets) + 2], \
        results[len(offsets) + 2:]

    # the mooring's surge curve
    curve, names = [], []
    for loads, record in curve_results:
        ident.runs.append(record)
        names.append(record["run"])
        curve.append(sum(f[0] for f in loads.values()))
    at_rest = curve_results[0][0]
    k1, k3 = fits.restoring(np.array(offsets), np.array(curve) - curve[0])
    ident.put("platform.surge_stiffness", k1.value, **k1.provenance(names))
    ident.put("platform.surge_cubic_stiffness", k3.value, **k3.provenance(names))

    def stiffness_at(surge: float, pitch: float) -> list:
        """The four held runs of MoorDyn's stiffness at an offset (see :func:`_stiffness`)."""
        return [lambda s=s, p=p: experiments.held_mooring_loads(runner, s, p)
                for s, p in ((surge + SURGE_STEP, pitch), (surge - SURGE_STEP, pitch),
                             (surge, pitch + PITCH_STEP), (surge, pitch - PITCH_STEP))]

    if tilt_runs:
        # the operating offset: OpenFAST's mean surge and pitch in the unsheared steady-wind run with the
        # model's own controller (the tilt moment's run at 1.5 x rated)
        means, record = tilt_runs[0]
        surge_op, pitch_op = float(means["PtfmSurge"]), float(means["PtfmPitch"])
        offset_rule = f"OpenFAST's mean offset in {record['run']} (steady {tilt[1]:.2f} m/s, the model's ROSCO)"
    else:
        # without a controller: the surge from the mooring curve under the rated thrust; the pitch from the
        # rated thrust's moment over the pitch stiffness of hydrostatics, weight and the mooring (its pitch
        # stiffness taken at that surge and the pitch of hydrostatics and weight alone)
        roots = np.roots([k3.value, 0.0, k1.value, -thrust])
        surge_op = float(min(r.real for r in roots if abs(r.imag) < 1e-9 and r.real >= 0.0))
        k_guess, _ = _stiffness(experiments.run_all(stiffness_at(surge_op, pitch_guess), workers), ident,
                                surge_op, pitch_guess)
        pitch_op = float(load[1] / (k_hydro[1, 1] + k_guess[1, 1]))
        offset_rule = (f"the rated thrust {thrust / 1e6:.3f} MN on the mooring curve; the pitch moment balanced by "
                       "the hydrostatic, weight and mooring stiffness")

    # the stiffness there, and the lines' moments per metre of lengthening
    md = vt["MoorDyn"]
    point = {int(p): (float(x), float(yy), float(z)) for p, x, yy, z in zip(md["Point_ID"], md["X"], md["Y"], md["Z"])}
    fairleads = experiments.fairlead_points(vt)
    lines = [(int(i), int(a), int(b)) for i, a, b in zip(md["Line_ID"], md["AttachA"], md["AttachB"])]
    line_calls = [lambda line=line, sign=sign: experiments.held_mooring_loads(runner, surge_op, pitch_op, line,
                                                                              sign * LINE_STEP)
                  for line, _, _ in lines for sign in (+1.0, -1.0)]
    third = experiments.run_all(stiffness_at(surge_op, pitch_op) + line_calls, workers)
    k_moor, offset_runs = _stiffness(third[:4], ident, surge_op, pitch_op)
    asymmetry = abs(k_moor[0, 1] - k_moor[1, 0]) / max(abs(k_moor[0, 1]), abs(k_moor[1, 0]), 1e-12)
    k_rc = transform.T @ (k_hydro + 0.5 * (k_moor + k_moor.T)) @ transform
    at = f"at the operating offset {surge_op:.2f} m, {math.degrees(pitch_op):.2f} deg ({offset_rule})"
    ident.put("platform.pitch_stiffness", k_rc[1, 1], run=offset_runs,
              fit=f"WAMIT .hst + weight -M g z_G + MoorDyn's central differences {at}, about z_rc; residual: the "
                  "mooring matrix's asymmetry", residual=round(float(asymmetry), 6))
    ident.put("platform.pitch_stiffness_includes_lines", True, source="the mooring's stiffness is in pitch_stiffness")
    ident.put("platform.surge_pitch_stiffness", k_rc[0, 1], run=offset_runs,
              fit=f"the symmetrised coupling {at}", residual=round(float(asymmetry), 6))

    # damping from the free decays
    for (t, y, record), kind, key, inertia in ((pitch_run, "pitch", "pitch", m_rc[1, 1]),
                                               (surge_run, "surge", "surge", m_rc[0, 0])):
        ident.runs.append(record)
        observed = fits.decay(t, y)
        linear, quadratic = fits.damping_from_decay(observed, inertia, f"platform {kind}")
        note = (f"from {record['offset']:.4g} {'rad' if kind == 'pitch' else 'm'}: period {observed.period:.2f} s, "
                "damping ratios per half cycle " + ", ".join(f"{z:.4f}" for z in observed.damping_ratios))
        ident.put(f"platform.{key}_damping", linear.value, **linear.provenance(record["run"]), observed=note)
        ident.put(f"platform.{key}_quadratic_damping", quadratic.value, **quadratic.provenance(record["run"]))

    # the lines: geometry from MoorDyn, the pitch moment per metre of lengthening at the operating offset
    azimuths, moments, line_runs = [], [], []
    for k, (line, a, b) in enumerate(lines):
        fair = b if b in fairleads else a
        azimuths.append(math.atan2(point[fair][1], point[fair][0]))
        pair = []
        for loads, record in third[4 + 2 * k: 6 + 2 * k]:
            ident.runs.append(record)
            line_runs.append(record["run"])
            pair.append(sum((pz * fx - (px - surge_op) * fz) for fx, fz, px, pz in loads.values()))
        moments.append((pair[0] - pair[1]) / (2.0 * LINE_STEP))
    c = fits.cosine_moment(np.array(azimuths), np.array(moments))
    first_fair, first_anchor = next(((b, a) if b in fairleads else (a, b)) for _, a, b in lines[:1])
    ident.put("actuators.cable_count", len(lines), source="MoorDyn's lines")
    ident.put("actuators.cable_first_azimuth", azimuths[0] % (2.0 * math.pi), source="line 1's fairlead")
    ident.put("actuators.cable_moment_per_length", c.value, **c.provenance(line_runs))
    ident.put("actuators.cable_fairlead_radius", math.hypot(*point[first_fair][:2]), source="MoorDyn line 1's fairlead")
    ident.put("actuators.cable_fairlead_height", point[first_fair][2], source="MoorDyn line 1's fairlead")
    ident.put("actuators.cable_anchor_radius", math.hypot(*point[first_anchor][:2]), source="MoorDyn line 1's anchor")
    ident.put("actuators.cable_anchor_depth", -point[first_anchor][2], source="MoorDyn line 1's anchor")
    fx, fz, _, _ = at_rest[first_fair] if first_fair in at_rest else next(iter(at_rest.values()))
    ident.put("actuators.cable_pretension", math.hypot(fx, fz), run=names[0],
              fit="|(F_x, F_z)| of line 1's fairlead force at rest (its vertical plane)", residual=0.0)
    if tilt is not None:
        _rotor_tilt(ident, tilt_runs, tilt[1], deck, controller, k_rc)
    return ident


def _stiffness(runs: list, ident: Identified, surge: float, pitch: float) -> tuple[np.ndarray, list[str]]:
    """MoorDyn's stiffness [[dF/ds, dF/dphi], [dM/ds, dM/dphi]] (restoring positive) from the four held runs at
    surge +- SURGE_STEP and pitch +- PITCH_STEP about (``surge``, ``pitch``), the moment about the origin
    displaced with the platform (surge, then pitch about it)."""
    at = []
    for (loads, record), s in zip(runs, (surge + SURGE_STEP, surge - SURGE_STEP, surge, surge)):
        ident.runs.append(record)
        at.append((sum(f[0] for f in loads.values()),
                   sum(pz * fx - (px - s) * fz for fx, fz, px, pz in loads.values()), record["run"]))
    k = -np.array([[(at[0][0] - at[1][0]) / (2 * SURGE_STEP), (at[2][0] - at[3][0]) / (2 * PITCH_STEP)],
                   [(at[0][1] - at[1][1]) / (2 * SURGE_STEP), (at[2][1] - at[3][1]) / (2 * PITCH_STEP)]])
    return k, [v[2] for v in at]


def _rotor_tilt(ident: Identified, runs: list, speed: float, deck, controller, k_rc) -> None:
    """The rotor's tilt moment M_y = (dF_a/dv) r_s^2 s_z + M_0 and the mean-pitch offset, from the two steady-wind
    runs ``runs`` with the model's own controller at ``speed`` (:data:`TILT_SPEED_PER_RATED` x the rated wind
    speed), shear exponents 0 and :data:`TILT_SHEAR`: r_s from the difference of their shaft-tip tilt moments
    (dF_a/dv at OpenFAST's mean operating point on the rotor table, s_z the slope of the plane fitted to the
    profile over the disc), M_0 the moment at exponent 0; then the moment on the platform alone that puts the
    built-in plant's static pitch, under OpenFAST's mean thrust and tilt moment of the unsheared run, where
    OpenFAST's mean pitch is."""
    from ..aero.surfaces import RotorAerodynamics, RotorSurfaces
    from ..params.parameter_file import from_dict
    from ..plant.model import Plant
    from ..sim.wind import power_law_shear
    rotor = RotorAerodynamics(RotorSurfaces(controller.rotor_performance()), ident.values["turbine.rotor_radius"],
                              float(controller["air_density"]))
    rows = []
    for (means, record), exponent in zip(runs, (0.0, TILT_SHEAR)):
        ident.runs.append(record)
        sensitivity = float(rotor.partials(means["RotSpeed"], means["RtVAvgxh"], means["BldPitch1"],
                                           check=False).dthrust_dv)
        shear = power_law_shear(speed, ident.values["turbine.hub_height"], exponent,
                                ident.values["turbine.rotor_radius"])
        rows.append((means, sensitivity, shear, record["run"]))
    (m0, k0, s0, run0), (m1, k1_, s1, run1) = rows
    radius_squared = (m1["LSSTipMys"] - m0["LSSTipMys"]) / (0.5 * (k0 + k1_) * (s1 - s0))
    if not radius_squared > 0.0:
        raise IdentificationError(f"identification runs {run0!r} and {run1!r}: the shaft-tip tilt moment did not grow "
                                  f"with the shear ({m0['LSSTipMys']:.4g} and {m1['LSSTipMys']:.4g} N m)")
    tilt_fit = f"M_y = (dF_a/dv) r_s^2 s_z + M_0 from LSSTipMys at shear exponents 0 and {TILT_SHEAR:g}, {speed:.2f} m/s"
    ident.put("platform.shear_moment_radius", math.sqrt(radius_squared), run=[run0, run1], fit=tilt_fit,
              residual=0.0)
    ident.put("platform.rotor_tilt_moment", m0["LSSTipMys"], run=run0, fit=tilt_fit, residual=0.0)
    data = _merged_data(controller, ident.values)
    data["platform"]["pitch_moment_offset"] = 0.0
    without = from_dict(data, source=str(deck.source), base_dir=deck.source.parent)
    pitch_without = Plant.from_parameters(without).static_offsets(m0["RtFldFxh"], wind_speed=speed,
                                                                  tilt_moment=m0["LSSTipMys"])[1]
    offset = float(k_rc[1, 1] * (m0["PtfmPitch"] - pitch_without))
    pitch_with = Plant.from_parameters(without.replace(pitch_moment_offset=offset)).static_offsets(
        m0["RtFldFxh"], wind_speed=speed, tilt_moment=m0["LSSTipMys"])[1]
    ident.put("platform.pitch_moment_offset", offset, run=run0,
              fit=f"k_t (OpenFAST's mean pitch {math.degrees(m0['PtfmPitch']):.4f} deg - the built-in static pitch "
                  f"{math.degrees(pitch_without):.4f} deg under OpenFAST's mean thrust and tilt moment)",
              residual=round(abs(pitch_with - m0["PtfmPitch"]) / abs(m0["PtfmPitch"]), 6))
    ident.training_cases.append({"wind_speed": round(speed, 6), "wind": "steady"})


def copy_data(data: dict, data_dir: Path, stem: str) -> dict[str, dict]:
    """Copy the files ``data`` names that the plant reads (the rotor table; of the WAMIT excitation, the rows the
    simulator reads: heading 0, surge and pitch) into ``data_dir`` and point ``data`` at the copies; returns
    {key: {"from": the source, "sha256": of the source}}."""
    import hashlib
    import shutil
    data_dir.mkdir(parents=True, exist_ok=True)
    copied = {}
    table = Path(data["turbine"]["performance_table"])
    target = data_dir / table.name
    if table.resolve() != target.resolve():
        shutil.copyfile(table, target)
    copied["turbine.performance_table"] = {"from": str(table), "sha256": hashlib.sha256(table.read_bytes()).hexdigest()}
    data["turbine"]["performance_table"] = str(target)
    waves = data["platform"].get("wave_excitation_file")
    if waves:
        source = Path(waves)
        rows = [line for line in source.read_text().splitlines()
                if len(line.split()) == 7 and abs(float(line.split()[1])) < 1e-6 and line.split()[2] in ("1", "5")]
        target = data_dir / f"{stem}.heading0.3"
        target.write_text("\n".join(rows) + "\n")
        copied["platform.wave_excitation_file"] = {"from": str(source), "rows": "heading 0, modes 1 and 5",
                                                   "sha256": hashlib.sha256(source.read_bytes()).hexdigest()}
        data["platform"]["wave_excitation_file"] = str(target)
    return copied


def write(ident: Identified, controller, output: str | os.PathLike, merge_into: str | os.PathLike | None,
          openfast: str, data_dir: str | os.PathLike | None = None) -> Path:
    """Write the identified sections: merged into the parameter file ``merge_into`` (its other keys kept), or
    into ``controller``'s complete parameter set; with ``data_dir``, the files the plant reads are copied there
    (:func:`copy_data`).  Validated before anything is written; written to a temporary file and renamed, so
    nothing is left half-way."""
    from ..params.parameter_file import PROVENANCE, from_dict, read_yaml
    from ..params.provenance import parse as parse_provenance
    output = Path(output).resolve()
    if merge_into is not None:
        base_path = Path(merge_into).resolve()
        data = read_yaml(base_path, "YAML parameter file")
        base_ps = from_dict(data, source=str(base_path), base_dir=base_path.parent)
    else:
        base_ps = controller
    data = _merged_data(base_ps, ident.values)
    kept = {}
    for key in (k for k in NOT_IDENTIFIED if k not in ident.values):
        section, name = key.split(".")
        kept[key] = data[section][name]
    provenance = ident.provenance(openfast)
    previous = base_ps.provenance.raw if merge_into is not None else {}
    provenance["training_cases"] = list(previous.get("training_cases", [])) + [
        c for c in provenance["training_cases"] if c not in previous.get("training_cases", [])]
    provenance["kept"] = {k: {"value": v, "from": str(merge_into) if merge_into else "the declarations' default"}
                          for k, v in kept.items()}
    provenance["model"] = _relative(ident.model, output.parent)
    data[PROVENANCE] = provenance
    ps = from_dict(data, source=str(output), base_dir=output.parent)  # refused before anything is written
    if data_dir is not None:
        provenance["copied"] = copy_data(data, Path(data_dir).resolve(), ident.model.stem)
        for entry in provenance["copied"].values():
            entry["from"] = _relative(Path(entry["from"]), output.parent)
        ps = from_dict(data, source=str(output), base_dir=output.parent)
    parse_provenance(provenance, str(output))
    output.parent.mkdir(parents=True, exist_ok=True)
    ps.write(output, header=f"Turbine and platform identified by `discon-py identify` from "
                            f"{_relative(ident.model, output.parent)}\n"
                            "(provenance: where every identified number came from; do not edit by hand)")
    return output


def _relative(path: Path, folder: Path) -> str:
    """``path`` relative to ``folder`` where it can be (the written file stays the same from any clone)."""
    try:
        return os.path.relpath(Path(path).resolve(), folder)
    except ValueError:
        return str(path)


def _merged_data(base, values: dict[str, Any]) -> dict:
    """The nested data of the parameter set ``base`` with its file paths absolute and the identified
    ``values`` {key: value} put in."""
    data = base.to_dict()
    for key in ("turbine.performance_table", "platform.wave_excitation_file"):
        section, name = key.split(".")
        path = base.path_of(name)
        if path is not None:
            data[section][name] = str(path)
    for key, value in values.items():
        section, name = key.split(".")
        data[section][name] = value
    return data
