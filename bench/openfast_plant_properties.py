"""The built-in plant's platform and tower parameters of an OpenFAST floating model.

Derives, for the plant of :mod:`discon_py.plant` (surge x and pitch phi of the
pitch centre z_rc = hub height - thrust_lever, and the tower's first fore-aft mode
as a tower-top deflection d):

* the structure's mass, centre of mass and pitch inertia about z_rc from ElastoDyn
  (platform, tower mass density, nacelle, hub and blades as the ElastoDyn summary
  gives them) and the WAMIT added mass at zero frequency (``.1``, period -1);
* the linear stiffness: WAMIT hydrostatics (``.hst``), the structure's weight
  (-M g z_G in pitch), and the mooring's stiffness from MoorDyn's quasi-static
  fairlead forces with the platform held at offsets in OpenFAST (aero and servo off,
  platform DOFs off): its surge restoring force at several offsets (fitted by
  k1 s + k3 s^3) and, at the operating offset, the derivatives of the surge force
  and pitch moment with respect to surge and pitch;
* the static pitch moment of the rotor-nacelle overhang's weight;
* the tower's first fore-aft mode (ElastoDyn's TwFAM1Sh polynomial psi, psi(top) = 1) with
  the RNA a rigid body above the tower top (its centre e above it, its pitch inertia J about
  that centre, the rotor's half its blades' polar moment; :func:`tower_mode`): the modal mass,
  the participation mass and its first moment about z_rc, and the fixed-base frequency from
  Rayleigh's quotient with the geometric (gravity) softening.

All are printed as YAML lines for the parameter file's ``platform`` section and
written to OUT/plant_properties.json.

    OPENFAST=.../openfast .venv/bin/python bench/openfast_plant_properties.py -o out/plant_properties
    .venv/bin/python bench/openfast_plant_properties.py -o out/plant_properties --tower-only

(about 15 short OpenFAST runs, a minute or two).
"""
from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import numpy as np

from discon_py.openfast import rosco_files
from discon_py.openfast.deck import Deck
from discon_py.openfast.discovery import find_openfast

GRAVITY = 9.80665
WATER_DENSITY = 1025.0


def wamit_matrices(root: Path) -> tuple[np.ndarray, np.ndarray]:
    """(zero-frequency added mass 6x6 [SI], hydrostatic stiffness 6x6 [SI]) from WAMIT .1 and .hst (ULEN 1)."""
    added = np.zeros((6, 6))
    for line in root.with_suffix(".1").read_text().splitlines():
        f = line.split()
        if len(f) >= 4 and float(f[0]) == -1.0:
            added[int(f[1]) - 1, int(f[2]) - 1] = float(f[3]) * WATER_DENSITY
    hst = np.zeros((6, 6))
    for line in root.with_suffix(".hst").read_text().splitlines():
        f = line.split()
        if len(f) == 3:
            hst[int(f[0]) - 1, int(f[1]) - 1] = float(f[2]) * WATER_DENSITY * GRAVITY
    return added, hst


def tower_mode(ed: dict, tower: dict, top_mass: float, top_offset: float = 0.0, top_inertia: float = 0.0,
               pitch_centre: float = 0.0) -> dict[str, float]:
    """Modal mass, fixed-base frequency and mass integrals of the first fore-aft tower mode.

    The RNA is a rigid body of mass ``top_mass`` whose centre of mass is ``top_offset`` above the tower
    top and whose pitch inertia about that centre is ``top_inertia``: the mode's slope s at the top
    turns it, so its centre moves by (1 + e s) d and it rotates by s d.  Hence the modal mass
    m_top (1 + e s)^2 + J s^2 + int mu psi^2, the participation m_top (1 + e s) + int mu psi, its
    first moment about the pitch centre ``pitch_centre`` (the mass matrix's pitch-tower coupling)
    m_top (1 + e s)(z_top + e - z_rc) + J s + int mu psi (z - z_rc), and the RNA's tilt in gravity
    softening the stiffness by g m_top e s^2."""
    z_b, z_t = float(ed["TowerBsHt"]), float(ed["TowerHt"])
    length = z_t - z_b
    eta = np.linspace(0.0, 1.0, 2001)
    frac = np.asarray(tower["HtFract"], float)
    mu = np.interp(eta, frac, np.asarray(tower["TMassDen"], float)) * float(tower["AdjTwMa"])
    ei = np.interp(eta, frac, np.asarray(tower["TwFAStif"], float)) * float(tower["AdjFASt"])
    c = [float(x) for x in tower["TwFAM1Sh"]]  # coefficients of eta^2 .. eta^6
    psi = sum(ci * eta ** (i + 2) for i, ci in enumerate(c))
    dpsi = sum((i + 2) * ci * eta ** (i + 1) for i, ci in enumerate(c)) / length
    ddpsi = sum((i + 2) * (i + 1) * ci * eta ** i for i, ci in enumerate(c)) / length ** 2
    z = z_b + eta * length
    dz = length * (eta[1] - eta[0])

    def integral(f):
        return float(np.trapezoid(f, dx=dz))

    mass_above = top_mass + np.array([integral(mu[k:]) for k in range(eta.size)])
    slope = float(dpsi[-1])
    moved = 1.0 + top_offset * slope  # the RNA's centre per unit tower-top deflection
    k_elastic = integral(ei * ddpsi ** 2)
    k_geometric = GRAVITY * (integral(mass_above * dpsi ** 2) + top_mass * top_offset * slope ** 2)
    m_modal = top_mass * moved ** 2 + top_inertia * slope ** 2 + integral(mu * psi ** 2)
    return {"tower_mass": integral(mu), "tower_centre_height": integral(mu * z) / integral(mu),
            "tower_second_moment_about_base": integral(mu * (z - z_b) ** 2),
            "tower_modal_mass": m_modal, "tower_participation_mass": top_mass * moved + integral(mu * psi),
            "tower_participation_moment": (top_mass * moved * (z_t + top_offset - pitch_centre) + top_inertia * slope
                                           + integral(mu * psi * (z - pitch_centre))),
            "tower_top_slope": slope,
            "tower_modal_stiffness": k_elastic - k_geometric,
            "tower_frequency": math.sqrt((k_elastic - k_geometric) / m_modal),
            "tower_frequency_no_gravity": math.sqrt(k_elastic / m_modal), "tower_length": length}


def mooring_load(model: Path, surge: float, pitch_deg: float, case: Path, exe,
                 pivot_height: float = 0.0) -> tuple[float, float]:
    """(surge force [N], pitch moment [N m]) of the mooring on the held platform (the tower, generator
    and blade DOFs held as well), the moment about the platform's point at ``pivot_height`` above its
    reference point, displaced with it (surge, then pitch about the reference point): a moment about
    a point fixed in space would add the lines' vertical pull times the surge."""
    from openfast_mooring_perturbation import PLATFORM_DOFS, fairlead_loads
    held = PLATFORM_DOFS + ("TwFADOF1", "TwFADOF2", "TwSSDOF1", "TwSSDOF2", "GenDOF", "FlapDOF1", "FlapDOF2",
                            "EdgeDOF")
    loads = fairlead_loads(model, surge, pitch_deg, case, exe, held=held, tmax=1.0)
    phi = math.radians(pitch_deg)
    x_c, z_c = surge + pivot_height * math.sin(phi), pivot_height * math.cos(phi)
    return (sum(fx for fx, _, _, _ in loads.values()),
            sum((pz - z_c) * fx - (px - x_c) * fz for fx, fz, px, pz in loads.values()))


def rotor_transverse_inertia(ed: dict, blade: dict) -> float:
    """The rotor's pitch (transverse) inertia about the hub centre [kg m^2]: for three or more blades
    evenly spaced, half their polar second moment int mu r^2 dr (r from the rotor axis), plus half
    the hub's inertia about the shaft."""
    frac = np.asarray(blade["BlFract"], float)
    hub, tip = float(ed["HubRad"]), float(ed["TipRad"])
    r = hub + frac * (tip - hub)
    mu = np.asarray(blade["BMassDen"], float) * float(blade.get("AdjBlMs", 1.0))
    n = int(ed.get("NumBl", 3))
    return 0.5 * n * float(np.trapezoid(mu * r ** 2, r)) + 0.5 * float(ed.get("HubIner", 0.0) or 0.0)


def rigid_body(ed: dict, tower: dict, tm: dict, rotor_inertia: float = 0.0) -> dict[str, float]:
    """Mass, centre-of-mass height and pitch inertia about the origin (SWL) of the whole structure,
    and the RNA's (mass, centre and pitch inertia about that centre, the rotor's ``rotor_inertia``
    about the hub included)."""
    z_t = float(ed["TowerHt"])
    hub_z = z_t + float(ed["Twr2Shft"]) + abs(float(ed["OverHang"])) * math.sin(math.radians(-float(ed["ShftTilt"])))
    parts = [  # (mass, x, z, own pitch inertia)
        (float(ed["PtfmMass"]), float(ed["PtfmCMxt"]), float(ed["PtfmCMzt"]), float(ed["PtfmPIner"])),
        (tm["tower_mass"], 0.0, tm["tower_centre_height"], 0.0),
        (float(ed["NacMass"]), float(ed["NacCMxn"]), z_t + float(ed["NacCMzn"]), float(ed["NacYIner"])),
        (float(ed["YawBrMass"]), 0.0, z_t, 0.0),
        (float(ed["HubMass"]) + 3 * float(ed.get("BladeMass", 0.0) or 0.0), float(ed["OverHang"]), hub_z, 0.0),
    ]
    mass = sum(p[0] for p in parts)
    z_g = sum(p[0] * p[2] for p in parts) / mass
    # tower's own inertia about its centre from the distribution: int mu (z - z_b)^2 - m (z_c - z_b)^2
    z_b = float(ed["TowerBsHt"])
    tower_own = tm["tower_second_moment_about_base"] - tm["tower_mass"] * (tm["tower_centre_height"] - z_b) ** 2
    inertia = sum(p[0] * p[2] ** 2 + p[3] for p in parts) + tower_own
    overhang_moment = GRAVITY * sum(p[0] * p[1] for p in parts)  # weight of parts upwind (x < 0) pitches upwind (< 0)
    top_mass = sum(p[0] for p in parts[2:])
    top_z = sum(p[0] * p[2] for p in parts[2:]) / top_mass
    top_x = sum(p[0] * p[1] for p in parts[2:]) / top_mass
    top_inertia = sum(p[0] * ((p[1] - top_x) ** 2 + (p[2] - top_z) ** 2) + p[3] for p in parts[2:]) + rotor_inertia
    return {"mass": mass, "z_g": z_g, "pitch_inertia_origin": inertia + rotor_inertia, "overhang_moment": overhang_moment,
            "top_mass": top_mass, "top_height": top_z, "top_inertia": top_inertia, "hub_height": hub_z}


def tower_drag(aerodyn: dict, hub_height: float, shear_exponent: float = 0.14) -> tuple[float, float]:
    """(drag area int C_d D (z / z_hub)^(2 alpha) dz [m^2], its centre of pressure [m above still water]) of
    AeroDyn's tower table (TwrElev, TwrDiam, TwrCd; 0 when TwrAero is off) under power-law shear alpha
    (the TurbSim fields' 0.14): platform.tower_drag_area and tower_drag_height."""
    if not aerodyn.get("TwrAero"):
        return 0.0, 0.0
    z_nodes = np.asarray(aerodyn["TwrElev"], float)
    z = np.linspace(z_nodes[0], z_nodes[-1], 4001)
    drag_coefficient = np.interp(z, z_nodes, np.asarray(aerodyn["TwrCd"], float))
    diameter = np.interp(z, z_nodes, np.asarray(aerodyn["TwrDiam"], float))
    weight = drag_coefficient * diameter * (z / hub_height) ** (2.0 * shear_exponent)
    area = float(np.trapezoid(weight, z))
    return area, float(np.trapezoid(weight * z, z)) / area


def _print_tower(tm: dict, rb: dict) -> None:
    print(f"  tower_modal_mass: {tm['tower_modal_mass']:.4g}   # kg: m_top (1 + e s)^2 + J_rna s^2 + int mu psi^2")
    print(f"  tower_participation_mass: {tm['tower_participation_mass']:.4g}   # kg, m_top (1 + e s) + int mu psi")
    print(f"  tower_participation_moment: {tm['tower_participation_moment']:.4g}   # kg m about z_rc")
    print(f"  tower_frequency: {tm['tower_frequency']:.4g}   # rad/s fixed-base first fore-aft, with gravity")
    print(f"  tower_mass: {tm['tower_mass']:.4g}   rna_mass: {rb['top_mass']:.4g}   RNA centre {rb['top_height']:.4g} m, "
          f"pitch inertia {rb['top_inertia']:.4g} kg m^2, mode slope at the top {tm['tower_top_slope']:.4g} /m")
    print(f"  tower_centre_height: {tm['tower_centre_height']:.4g}   # m above still water")
    print(f"  tower_second_moment: {tm['tower_second_moment_about_base']:.4g}   # kg m^2 about the tower base")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", default=None, help="OpenFAST model (default: ROSCO's IEA-15-240-RWT-UMaineSemi)")
    ap.add_argument("--thrust-lever", type=float, default=156.0, help="hub height - pitch centre height (m)")
    ap.add_argument("--surge", type=float, default=15.0, help="operating surge offset (m)")
    ap.add_argument("--pitch", type=float, default=2.6, help="operating pitch offset (deg)")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--tower-only", action="store_true", help="only the tower mode and the RNA (no OpenFAST runs)")
    args = ap.parse_args()
    model = Path(args.model) if args.model else rosco_files.umaine_semi_model()
    deck = Deck.read(model)
    vt = deck.fst_vt
    ed, tower = vt["ElastoDyn"], vt["ElastoDynTower"]
    blade = vt["ElastoDynBlade"]
    if not ed.get("BladeMass"):
        frac = np.asarray(blade["BlFract"], float)
        ed["BladeMass"] = float(np.trapezoid(np.asarray(blade["BMassDen"], float) * float(blade.get("AdjBlMs", 1.0)),
                                             frac * (float(ed["TipRad"]) - float(ed["HubRad"]))))
    rotor_inertia = rotor_transverse_inertia(ed, blade)
    rough = rigid_body(ed, tower, {"tower_mass": 0.0, "tower_centre_height": 0.0,
                                   "tower_second_moment_about_base": 0.0}, rotor_inertia)
    z_rc = rough["hub_height"] - args.thrust_lever
    tm = tower_mode(ed, tower, rough["top_mass"], rough["top_height"] - float(ed["TowerHt"]), rough["top_inertia"], z_rc)
    rb = rigid_body(ed, tower, tm, rotor_inertia)
    if args.tower_only:
        _print_tower(tm, rb)
        return
    hd = vt["HydroDyn"]
    pot = hd["PotFile"][0] if isinstance(hd["PotFile"], list) else hd["PotFile"]
    root = Path(model.parent, str(pot).strip('"'))  # openfast-io gives it absolute
    added, hst = wamit_matrices(root)
    exe = find_openfast()
    out = Path(args.output).resolve()
    out.mkdir(parents=True, exist_ok=True)
    # mooring: surge restoring curve at zero pitch, and the 2x2 stiffness at the operating offset
    curve = []
    for s in (0.0, 5.0, 10.0, 15.0, 20.0, 25.0):
        fx, _ = mooring_load(model, s, 0.0, out / f"curve{s:g}", exe)
        curve.append((s, fx))
    s_arr = np.array([c[0] for c in curve])
    f_arr = np.array([c[1] for c in curve]) - curve[0][1]
    k1, k3 = np.linalg.lstsq(np.stack([s_arr, s_arr ** 3], axis=1), -f_arr, rcond=None)[0]
    ds, dp = 1.0, 0.5
    f_sp, m_sp = mooring_load(model, args.surge + ds, args.pitch, out / "s+", exe)
    f_sm, m_sm = mooring_load(model, args.surge - ds, args.pitch, out / "s-", exe)
    f_pp, m_pp = mooring_load(model, args.surge, args.pitch + dp, out / "p+", exe)
    f_pm, m_pm = mooring_load(model, args.surge, args.pitch - dp, out / "p-", exe)
    rad = math.radians(dp)
    k_moor = -np.array([[(f_sp - f_sm) / (2 * ds), (f_pp - f_pm) / (2 * rad)],
                        [(m_sp - m_sm) / (2 * ds), (m_pp - m_pm) / (2 * rad)]])  # about the origin (SWL)
    # coordinates (x of the origin, phi) -> (x of z_rc, phi): x_origin = x_rc - z_rc phi
    T = np.array([[1.0, -z_rc], [0.0, 1.0]])
    m_struct = np.array([[rb["mass"], rb["mass"] * rb["z_g"]], [rb["mass"] * rb["z_g"], rb["pitch_inertia_origin"]]])
    m_total = T.T @ (m_struct + added[np.ix_([0, 4], [0, 4])]) @ T
    k_hydro = hst[np.ix_([0, 4], [0, 4])] + np.array([[0.0, 0.0], [0.0, -rb["mass"] * GRAVITY * rb["z_g"]]])
    k_moor_sym = 0.5 * (k_moor + k_moor.T)
    k_total = T.T @ (k_hydro + k_moor_sym) @ T
    k_linear_surge = T.T @ (k_hydro + np.array([[k1, k_moor_sym[0, 1]], [k_moor_sym[1, 0], k_moor_sym[1, 1]]])) @ T
    result = {
        "model": str(model), "pitch_centre_height": z_rc, "rigid_body": rb, "tower_mode": tm,
        "added_mass_zero_frequency": added[np.ix_([0, 4], [0, 4])].tolist(), "hydrostatic": hst[np.ix_([0, 4], [0, 4])].tolist(),
        "mooring_surge_curve": curve, "mooring_k1": k1, "mooring_k3": k3, "mooring_stiffness_at_offset": k_moor.tolist(),
        "mass_matrix_rc": m_total.tolist(), "stiffness_matrix_rc_at_offset": k_total.tolist(),
        "stiffness_matrix_rc_linear": k_linear_surge.tolist(),
        "tower_drag_area_and_height": list(tower_drag(vt["AeroDyn"], rb["hub_height"])),
    }
    (out / "plant_properties.json").write_text(json.dumps(result, indent=2) + "\n")
    w_p = math.sqrt(k_total[1, 1] / m_total[1, 1])
    w_s = math.sqrt(k_total[0, 0] / m_total[0, 0])
    print(f"# derived by bench/openfast_plant_properties.py from {model.name} (pitch centre z_rc = {z_rc:.2f} m)")
    print(f"  pitch_inertia: {m_total[1, 1]:.4g}   # kg m^2 about z_rc incl. zero-frequency added mass")
    print(f"  pitch_stiffness: {k_total[1, 1]:.4g}   # N m/rad: hydrostatics, weight, mooring at the offset")
    print(f"  surge_mass: {m_total[0, 0]:.4g}   # kg incl. added mass")
    print(f"  surge_pitch_mass: {m_total[0, 1]:.4g}   # kg m, coupling about z_rc")
    print(f"  surge_stiffness: {k1:.4g}   # N/m, mooring k1 (restoring k1 s + k3 s^3)")
    print(f"  surge_cubic_stiffness: {k3:.4g}   # N/m^3")
    print(f"  surge_pitch_stiffness: {k_total[0, 1]:.4g}   # N/rad about z_rc, at the offset (surge force per pitch "
          f"{(T.T @ k_moor @ T)[0, 1]:.4g}, pitch moment per surge {(T.T @ k_moor @ T)[1, 0]:.4g} N m/m)")
    print(f"  rna_weight_moment: {rb['overhang_moment']:.4g}   # N m, weight of the overhanging RNA")
    _print_tower(tm, rb)
    area, centre = tower_drag(vt["AeroDyn"], rb["hub_height"])
    print(f"  tower_drag_area: {area:.4g}   # m^2, AeroDyn's tower table (TwrAero) under the TurbSim shear 0.14")
    print(f"  tower_drag_height: {centre:.4g}   # m above still water, its centre of pressure")
    print(f"# uncoupled pitch {w_p:.4f} rad/s ({2 * math.pi / w_p:.1f} s), surge at the offset {w_s:.4f} rad/s "
          f"({2 * math.pi / w_s:.1f} s); surge slope at the offset {k_moor[0, 0]:.4g} N/m")


if __name__ == "__main__":
    main()
