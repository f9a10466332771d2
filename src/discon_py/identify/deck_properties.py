"""What an OpenFAST floating model's deck states about the plant, read with openfast-io (no run).

For the built-in plant (surge x and pitch phi of the pitch centre z_rc, and the tower's first fore-aft
mode as a tower-top deflection d):

* the structure's mass, centre of mass and pitch inertia about the still-water origin from ElastoDyn
  (platform, tower mass density, nacelle, yaw bearing, hub and blades) and the rotor's inertias from the
  blade mass distribution (:func:`rigid_body`, :func:`rotor_inertias`);
* WAMIT's zero-frequency added mass (``.1``, period -1) and hydrostatic stiffness (``.hst``)
  (:func:`wamit_matrices`);
* the tower's first fore-aft mode (ElastoDyn's TwFAM1Sh polynomial psi, psi(top) = 1) with the RNA a rigid
  body above the tower top: modal mass, participation mass and first moment, and the fixed-base frequency
  from Rayleigh's quotient with gravity softening (:func:`tower_mode`);
* AeroDyn's tower drag area and centre of pressure under power-law shear (:func:`tower_drag`);
* the hub height (:func:`hub_height`).

Each function takes openfast-io's dictionaries (``Deck.fst_vt[...]``); :mod:`.plant_file` reads the
drivetrain, geometry and sea state and records, for every number, the deck key it came from.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..errors import ParameterError

GRAVITY = 9.80665


def _float(section: dict, key: str, source: str) -> float:
    """``section[key]`` as a finite float; a ParameterError names the deck file and key otherwise."""
    try:
        x = float(section[key])
    except KeyError:
        raise ParameterError(source, key, "a number", "missing key") from None
    except (TypeError, ValueError):
        raise ParameterError(source, key, "a number", section[key]) from None
    if not math.isfinite(x):
        raise ParameterError(source, key, "a finite number", section[key])
    return x


def wamit_matrices(root: Path, water_density: float) -> tuple[np.ndarray, np.ndarray]:
    """(zero-frequency added mass 6x6 [SI], hydrostatic stiffness 6x6 [SI]) from WAMIT ``root.1`` and
    ``root.hst`` (WAMIT's nondimensional values, ULEN 1, times rho and rho g)."""
    added = np.zeros((6, 6))
    hst = np.zeros((6, 6))
    for suffix, width, scale, target in ((".1", 4, water_density, added), (".hst", 3, water_density * GRAVITY, hst)):
        path = Path(str(root) + suffix)
        try:
            lines = path.read_text().splitlines()
        except OSError as e:
            raise ParameterError(str(path), "HydroDyn PotFile", f"a readable WAMIT {suffix} file",
                                 e.strerror or str(e)) from None
        for number, line in enumerate(lines, 1):
            f = line.split()
            if not f:
                continue
            try:
                if suffix == ".1" and len(f) >= width and float(f[0]) == -1.0:
                    target[int(f[1]) - 1, int(f[2]) - 1] = float(f[3]) * scale
                elif suffix == ".hst" and len(f) == width:
                    target[int(f[0]) - 1, int(f[1]) - 1] = float(f[2]) * scale
            except (ValueError, IndexError):
                raise ParameterError(str(path), f"line {number}", f"WAMIT {suffix} columns", line.strip()) from None
    if not added[0, 0] > 0.0:
        raise ParameterError(str(root) + ".1", "period -1", "the zero-frequency added mass in surge", "none")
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


def blade_mass(ed: dict, blade: dict) -> float:
    """One blade's mass [kg]: ElastoDyn's BMassDen integrated over the span (AdjBlMs applied)."""
    frac = np.asarray(blade["BlFract"], float)
    span = frac * (float(ed["TipRad"]) - float(ed["HubRad"]))
    return float(np.trapezoid(np.asarray(blade["BMassDen"], float) * float(blade.get("AdjBlMs", 1.0)), span))


def rotor_inertias(ed: dict, blade: dict) -> tuple[float, float]:
    """(the rotor's inertia about the shaft, its transverse (pitch) inertia about the hub centre) [kg m^2].

    About the shaft: the hub's HubIner plus the blades' int mu (r cos(precone))^2 dr; transverse, for three
    or more blades evenly spaced, half the blades' polar moment plus half the hub's inertia."""
    frac = np.asarray(blade["BlFract"], float)
    hub, tip = float(ed["HubRad"]), float(ed["TipRad"])
    eta = np.linspace(0.0, 1.0, 2001)  # the mass density linear between the stations, r^2 exact on a fine grid
    r = hub + eta * (tip - hub)
    mu = np.interp(eta, frac, np.asarray(blade["BMassDen"], float)) * float(blade.get("AdjBlMs", 1.0))
    n = int(ed.get("NumBl", 3))
    cone = math.radians(float(np.atleast_1d(ed.get("PreCone", 0.0))[0] or 0.0))
    polar = n * float(np.trapezoid(mu * (r * math.cos(cone)) ** 2, r))
    hub_inertia = float(ed.get("HubIner", 0.0) or 0.0)
    return polar + hub_inertia, 0.5 * polar + 0.5 * hub_inertia


def hub_height(ed: dict) -> float:
    """The hub centre's height above still water [m]: tower top + Twr2Shft + |OverHang| sin(tilt)."""
    return float(ed["TowerHt"]) + float(ed["Twr2Shft"]) + abs(float(ed["OverHang"])) * math.sin(
        math.radians(-float(ed["ShftTilt"])))


def rigid_body(ed: dict, tower_properties: dict, rotor_transverse_inertia: float = 0.0) -> dict[str, float]:
    """Mass, centre-of-mass height and pitch inertia about the origin (SWL) of the whole structure,
    and the RNA's (mass, centre and pitch inertia about that centre, the rotor's transverse inertia
    about the hub included), and the moment of the parts' weight about the tower axis."""
    z_t = float(ed["TowerHt"])
    blades = int(ed.get("NumBl", 3)) * float(ed.get("BladeMass", 0.0) or 0.0)
    parts = [  # (mass, x, z, own pitch inertia)
        (float(ed["PtfmMass"]), float(ed["PtfmCMxt"]), float(ed["PtfmCMzt"]), float(ed["PtfmPIner"])),
        (tower_properties["tower_mass"], 0.0, tower_properties["tower_centre_height"], 0.0),
        (float(ed["NacMass"]), float(ed["NacCMxn"]), z_t + float(ed["NacCMzn"]), float(ed["NacYIner"])),
        (float(ed["YawBrMass"]), 0.0, z_t, 0.0),
        (float(ed["HubMass"]) + blades, float(ed["OverHang"]), hub_height(ed), 0.0),
    ]
    mass = sum(p[0] for p in parts)
    z_g = sum(p[0] * p[2] for p in parts) / mass
    z_b = float(ed["TowerBsHt"])
    tower_own = (tower_properties["tower_second_moment_about_base"]
                 - tower_properties["tower_mass"] * (tower_properties["tower_centre_height"] - z_b) ** 2)
    inertia = sum(p[0] * p[2] ** 2 + p[3] for p in parts) + tower_own
    overhang_moment = GRAVITY * sum(p[0] * p[1] for p in parts)  # parts upwind (x < 0) pitch it upwind (< 0)
    top_mass = sum(p[0] for p in parts[2:])
    top_z = sum(p[0] * p[2] for p in parts[2:]) / top_mass
    top_x = sum(p[0] * p[1] for p in parts[2:]) / top_mass
    top_inertia = (sum(p[0] * ((p[1] - top_x) ** 2 + (p[2] - top_z) ** 2) + p[3] for p in parts[2:])
                   + rotor_transverse_inertia)
    return {"mass": mass, "z_g": z_g, "pitch_inertia_origin": inertia + rotor_transverse_inertia,
            "overhang_moment": overhang_moment, "top_mass": top_mass, "top_height": top_z,
            "top_inertia": top_inertia, "hub_height": hub_height(ed)}


def tower_drag(aerodyn: dict, hub_height_: float, shear_exponent: float) -> tuple[float, float]:
    """(drag area int C_d D (z / z_hub)^(2 alpha) dz [m^2], its centre of pressure [m above still water]) of
    AeroDyn's tower table (TwrElev, TwrDiam, TwrCd; 0 when TwrAero is off) under power-law shear alpha."""
    if not aerodyn.get("TwrAero"):
        return 0.0, 0.0
    z_nodes = np.asarray(aerodyn["TwrElev"], float)
    z = np.linspace(z_nodes[0], z_nodes[-1], 4001)
    drag_coefficient = np.interp(z, z_nodes, np.asarray(aerodyn["TwrCd"], float))
    diameter = np.interp(z, z_nodes, np.asarray(aerodyn["TwrDiam"], float))
    weight = drag_coefficient * diameter * (np.maximum(z, 0.0) / hub_height_) ** (2.0 * shear_exponent)
    area = float(np.trapezoid(weight, z))
    return area, float(np.trapezoid(weight * z, z)) / area
