"""The platform actuators in OpenFAST: ballast as ServoDyn substructure StCs, cables as MoorDyn line control.

When the discon_py parameter file switches a platform actuator on, the library
writes its records (:mod:`discon_py.discon.record_map`), and the case's deck
must give ServoDyn and MoorDyn somewhere to put them.  :func:`configure` does
that on openfast-io's ``fst_vt`` (OpenFAST v5; behaviour read from ServoDyn's
``BladedInterface_EX.f90`` and ``StrucCtrl.f90`` and MoorDyn's ``MoorDyn.f90``):

**Ballast** (``controller.features.ballast_control``): one substructure
structural controller per ballast column, written with openfast-io's StC
writer (``SStC_column<k>.dat`` beside the ServoDyn file), ``NumSStC`` = the
number of columns:

* ``StC_DOF_MODE 7`` (force from the external DLL: no StC states, the force
  the DLL commands is applied as it is, in global coordinates, so a vertical
  command stays vertical like the weight of the water it stands for);
* ``StC_CMODE 5`` (active control through the Bladed interface) and
  ``StC_CChan`` = g = ``interface.ballast_first_stc_group`` + k - 1, the
  group whose z force record J + 18 (J = 2800 + 25 (g - 1), 25 records a
  group in v5) the library writes;
* ``PrescribedForcesCoord 1`` (global; StrucCtrl refuses mode 7 otherwise);
* position ``StC_P_X, StC_P_Y`` = r (cos a_k, sin a_k), r =
  ``actuators.ballast_column_radius``, a_k = ``ballast_first_azimuth`` +
  2 pi (k - 1)/n, the column the law allocates force k to; ``StC_P_Z`` 0
  (the still-water line; a vertical force's moment does not depend on it).
  Positions are relative to the platform reference point, and the StC moves
  with the platform;
* no mass, stiffness or damping (unused in mode 7), and the outputs
  ``SStC<k>_Fzi`` (kN, global) so a run shows the force ServoDyn applied;
* ``ModCoupling 2`` and ``DT_UJac`` 0.5 s (:data:`JACOBIAN_INTERVAL`): with
  structural controllers ServoDyn is part of OpenFAST v5's input-output
  solve, and the model's single Jacobian at t = 0 (``DT_UJac 99999``) let
  the platform sink 10 m in 2.5 s even with zero StC force (measured).

The least-norm allocation of the law gives forces that sum to zero for three
or more equally spaced columns: water moved between columns, the platform's
weight unchanged, its centre of gravity shifted (the pitch moment
-sum x_k F_k equals the law's ballast moment).

**Cables** (``controller.features.cable_control``): ServoDyn ``CCmode 5``
and a MoorDyn ``CONTROL`` section mapping channel c =
``interface.cable_first_channel`` + k - 1 to the line whose fairlead
(its vessel-attached point) lies nearest the cable's azimuth a_k =
``cable_first_azimuth`` + 2 pi (k - 1)/n; an error names a cable with no
line within :data:`AZIMUTH_TOLERANCE`.  MoorDyn applies DeltaL to the
fairlead-end segment (segment N, at the line's end B) and stops the run when
DeltaL exceeds that segment's length L/N or falls below -L/(2N): the
parameter file's ``actuators.cable_length_min/max`` must lie within those
bounds (checked here, naming the line, its segments and the largest segment
count that would do), and ``cable_segments`` changes ``NumSegs`` of the
controlled lines.  With ``line_outputs`` each controlled line writes its
segment stretched lengths and strains (``Outputs`` ``ls``:
``<root>.MD.Line<n>.out``), from which :func:`line_delta_length` recovers the
unstretched fairlead segment, i.e. the DeltaL MoorDyn applied.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

#: largest angle between a cable's azimuth and its line's fairlead azimuth (rad)
AZIMUTH_TOLERANCE = math.radians(10.0)
#: StrucCtrl switches (OpenFAST v5 StrucCtrl.f90)
STC_DOF_MODE_FORCE_DLL = 7
STC_CMODE_DLL = 5
STC_FORCE_GLOBAL = 1
#: with substructure StCs ServoDyn joins OpenFAST v5's input-output solve: the solver's Jacobian
#: must be refreshed (ModCoupling 2, DT_UJac at most this, s); with the model's one Jacobian at
#: t = 0 (DT_UJac 99999) the platform sinks within seconds, StC force or not
JACOBIAN_INTERVAL = 0.5
#: ServoDyn cable control from the Bladed-style DLL
CCMODE_DLL = 5
#: MoorDyn line output flags: segment stretched length (l) and strain (s)
LINE_OUTPUT_FLAGS = "ls"


class ActuatorSetupError(ValueError):
    """The model cannot carry the parameter file's platform actuators."""


def column_positions(ps) -> list[tuple[float, float]]:
    """(x, y) of each ballast column (m, platform frame, x downwind) as the law allocates them."""
    n = int(ps["ballast_columns"])
    r = float(ps["ballast_column_radius"])
    a0 = float(ps["ballast_first_azimuth"])
    return [(r * math.cos(a0 + 2.0 * math.pi * k / n), r * math.sin(a0 + 2.0 * math.pi * k / n)) for k in range(n)]


def cable_azimuths(ps) -> list[float]:
    n = int(ps["cable_count"])
    a0 = float(ps["cable_first_azimuth"])
    return [a0 + 2.0 * math.pi * k / n for k in range(n)]


def stc_file_name(k: int) -> str:
    """File name of ballast column k's (0-based) StC input, relative to the ServoDyn file."""
    return f"SStC_column{k + 1}.dat"


def configure_ballast(fst_vt: dict, ps) -> list[str]:
    """Substructure StCs for the ballast columns (module docstring); returns the StC output channels."""
    from openfast_io.StC_defaults import default_StC_vt

    sd = fst_vt["ServoDyn"]
    existing = int(sd.get("NumSStC", 0) or 0)
    if existing:
        raise ActuatorSetupError(f"the model already has {existing} substructure StC(s) (NumSStC); discon_py's "
                                 "ballast columns need ServoDyn's substructure StCs to themselves")
    first = int(ps["ballast_first_stc_group"])
    group_size = int(ps["stc_group_size"])
    if group_size != 25:
        raise ActuatorSetupError(f"interface.stc_group_size is {group_size}; OpenFAST v5's ServoDyn uses 25 "
                                 "records per structural-control group")
    columns = column_positions(ps)
    last = first + len(columns) - 1
    if first < 1 or last > 8:  # ServoDyn v5: 200 StC records / 25 per group
        raise ActuatorSetupError(f"ballast StC groups {first}..{last}: ServoDyn v5 has groups 1..8 "
                                 "(interface.ballast_first_stc_group)")
    if len(columns) > 4:
        raise ActuatorSetupError(f"{len(columns)} ballast columns: ServoDyn v5 outputs at most 4 substructure StCs")
    stcs, files, channels = [], [], []
    for k, (x, y) in enumerate(columns):
        stc = default_StC_vt()
        stc.setdefault("StC_Omni_M", 0.0)  # the v5 writer's key; openfast-io 5.0's defaults name it StC_XY_M
        stc["Echo"] = False
        stc["StC_DOF_MODE"] = STC_DOF_MODE_FORCE_DLL
        stc["StC_P_X"], stc["StC_P_Y"], stc["StC_P_Z"] = round(x, 6), round(y, 6), 0.0
        stc["StC_CMODE"] = STC_CMODE_DLL
        stc["StC_CChan"] = first + k
        stc["PrescribedForcesCoord"] = STC_FORCE_GLOBAL
        stcs.append(stc)
        files.append(stc_file_name(k))
        channels.append(f"SStC{k + 1}_Fzi")
    fst = fst_vt["Fst"]
    if float(fst["DT_UJac"]) > JACOBIAN_INTERVAL:
        fst["DT_UJac"] = JACOBIAN_INTERVAL
    if int(fst["ModCoupling"]) == 1:
        fst["ModCoupling"] = 2
    sd["NumSStC"] = len(stcs)
    sd["SStCfiles"] = files
    fst_vt["SStC"] = stcs
    for name in channels:
        fst_vt["outlist"]["ServoDyn"][name] = True
    return channels


def _fairlead_azimuths(md: dict) -> dict[int, float]:
    """Line ID -> azimuth of its vessel-attached end (rad, atan2(y, x))."""
    points = {int(i): (str(a), float(x), float(y))
              for i, a, x, y in zip(md["Point_ID"], md["Attachment"], md["X"], md["Y"])}
    out = {}
    for line, a, b in zip(md["Line_ID"], md["AttachA"], md["AttachB"]):
        for end in (b, a):
            p = points.get(int(end)) if str(end).lstrip("-").isdigit() else None
            if p is not None and p[0].lower() in ("vessel", "coupled"):
                out[int(line)] = math.atan2(p[2], p[1])
                break
    return out


def _angle(a: float, b: float) -> float:
    return abs((a - b + math.pi) % (2.0 * math.pi) - math.pi)


def configure_cables(fst_vt: dict, ps, segments: int | None = None, line_outputs: bool = False) -> dict[int, int]:
    """MoorDyn line control for the cables (module docstring); returns {channel: line ID}."""
    if int(fst_vt["Fst"]["CompMooring"]) != 3:
        raise ActuatorSetupError(f"CompMooring is {fst_vt['Fst']['CompMooring']}; cable control needs MoorDyn (3)")
    md = fst_vt["MoorDyn"]
    fairleads = _fairlead_azimuths(md)
    if not fairleads:
        raise ActuatorSetupError("MoorDyn has no line attached to the platform (a Vessel/Coupled point)")
    if md.get("ChannelID"):
        raise ActuatorSetupError("the MoorDyn file already has a CONTROL section; discon_py's cables need it")
    first = int(ps["cable_first_channel"])
    lo, hi = float(ps["cable_length_min"]), float(ps["cable_length_max"])
    mapping: dict[int, int] = {}
    for k, a in enumerate(cable_azimuths(ps)):
        line, az = min(fairleads.items(), key=lambda item: _angle(item[1], a))
        if _angle(az, a) > AZIMUTH_TOLERANCE or line in mapping.values():
            raise ActuatorSetupError(
                f"cable {k + 1} at azimuth {math.degrees(a):.1f} deg (actuators.cable_first_azimuth) has no MoorDyn "
                f"line of its own within {math.degrees(AZIMUTH_TOLERANCE):.0f} deg; fairlead azimuths: "
                + ", ".join(f"line {i} {math.degrees(v):.1f} deg" for i, v in sorted(fairleads.items())))
        mapping[first + k] = line
    index = {int(i): j for j, i in enumerate(md["Line_ID"])}
    for channel, line in mapping.items():
        j = index[line]
        if segments is not None:
            md["NumSegs"][j] = int(segments)
        seg = float(md["UnstrLen"][j]) / int(md["NumSegs"][j])
        if hi > seg or lo < -0.5 * seg:
            fit = int(math.floor(float(md["UnstrLen"][j]) / max(hi, -2.0 * lo)))
            raise ActuatorSetupError(
                f"MoorDyn line {line} ({md['UnstrLen'][j]:g} m, {md['NumSegs'][j]} segments of {seg:.3g} m) accepts "
                f"DeltaL in [{-0.5 * seg:.3g}, {seg:.3g}] m, but actuators.cable_length_min/max are [{lo:g}, {hi:g}] m; "
                f"use at most {fit} segments (--cable-segments) or narrower limits")
        if line_outputs:
            md["Outputs"][j] = LINE_OUTPUT_FLAGS
    md["ChannelID"] = list(mapping)
    md["Lines_Control"] = [[str(line)] for line in mapping.values()]
    fst_vt["ServoDyn"]["CCmode"] = CCMODE_DLL
    return mapping


def configure(fst_vt: dict, ps, cable_segments: int | None = None, line_outputs: bool = False) -> dict:
    """Ballast StCs and cable control for the features ``ps`` switches on; a summary for the case record."""
    info: dict = {}
    if ps is None:
        return info
    if bool(ps["ballast_control"]):
        info["ballast_stc_channels"] = configure_ballast(fst_vt, ps)
        info["ballast_stc_files"] = list(fst_vt["ServoDyn"]["SStCfiles"])
    if bool(ps["cable_control"]):
        info["cable_lines"] = {str(c): line for c, line in configure_cables(fst_vt, ps, cable_segments,
                                                                            line_outputs).items()}
    elif cable_segments is not None:
        raise ActuatorSetupError("--cable-segments needs controller.features.cable_control on")
    return info


# ----------------------------------------------------------------- reading back
def line_output_path(fst: str | Path, line: int) -> Path:
    """MoorDyn's output file of line ``line`` for the case ``fst``."""
    fst = Path(fst)
    return fst.with_name(f"{fst.stem}.MD.Line{line}.out")


def read_line_output(path: str | Path) -> dict[str, np.ndarray]:
    """A MoorDyn line output file (a names row, a units row, numbers) as named arrays."""
    path = Path(path)
    with open(path) as f:
        names = f.readline().split()
        f.readline()
        data = np.loadtxt(f, ndmin=2)
    return {n: data[:, i] for i, n in enumerate(names)}


def line_delta_length(path: str | Path, unstretched_length: float, segments: int) -> tuple[np.ndarray, np.ndarray]:
    """(time, DeltaL) of a controlled line from its output file: the fairlead segment's unstretched
    length lstr / (1 + strain) minus L/N (MoorDyn's own state, not the command)."""
    d = read_line_output(path)
    n = int(segments)
    lst, strain = d[f"Seg{n}Lst"], d[f"Seg{n}Str"]
    return d["Time"], lst / (1.0 + strain) - float(unstretched_length) / n
