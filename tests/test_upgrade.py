"""OpenFAST v4 to v5 (discon_py.openfast.upgrade) and the IEA 22 MW semi-submersible (discon_py.openfast.iea22).

Each step on a small hand-made v4 snippet of its file kind: what it inserts and where, that a second
pass changes nothing, that the v5 form passes unchanged, that a malformed file gives an error naming
the file and the key or line.  On the real IEA 22 MW deck (``$DISCON_PY_IEA22_REPO``; .ci/run points
it at tests/data/iea22; skipped with the reason otherwise): the upgraded model reads with openfast-io,
a second upgrade and ROSCO's v5 IEA 15 MW deck pass byte for byte, the command's errors, and with
``$OPENFAST`` a 10 s steady 16 m/s flight with ROSCO's library and the model's own DISCON.IN.
"""
from __future__ import annotations

import filecmp
import math
from pathlib import Path

import pytest
from conftest import missing, openfast_executable, require_openfast_io
from openfast_reference import check as check_reference

from discon_py.openfast import upgrade as up
from discon_py.openfast.upgrade import TextFile, UpgradeError, line_key


def _file(tmp_path: Path, name: str, text: str) -> TextFile:
    path = tmp_path / name
    path.write_text(text)
    return TextFile.read(path)


def _keys(tf: TextFile) -> list[str]:
    return [k for k in map(line_key, tf.lines) if k]


def _twice(step, tf: TextFile) -> str:
    """Apply ``step``; a second pass must change nothing; returns the text after the first."""
    assert step(tf) is True
    text = tf.text
    assert step(tf) is False
    assert tf.text == text
    return text


FST_V4 = """\
------- OpenFAST INPUT FILE -------------------------------------------
hand-made v4 snippet
---------------------- SIMULATION CONTROL --------------------------------------
False                  Echo        - Echo input data (flag)
720.0                  TMax        - Total run time (s)
0.01                   DT          - Recommended module time step (s)
2                      InterpOrder - Interpolation order (-)
1                      NumCrctn    - Number of correction iterations (-)
99999.0                DT_UJac     - Time between calls to get Jacobians (s)
---------------------- FEATURE SWITCHES AND FLAGS ------------------------------
1                      CompElast   - Compute structural dynamics (switch)
0                      CompIce     - Compute ice loads (switch)
0                      MHK         - MHK turbine type (switch)
---------------------- INPUT FILES ---------------------------------------------
"ed.dat"               EDFile      - ElastoDyn file (quoted string)
"../shared/bd.dat"     BDBldFile(1) - BeamDyn file for blade 1 (quoted string)
"../shared/bd.dat"     BDBldFile(2) - BeamDyn file for blade 2 (quoted string)
"../shared/bd.dat"     BDBldFile(3) - BeamDyn file for blade 3 (quoted string)
"none"                 IceFile     - Ice file (quoted string)
---------------------- OUTPUT --------------------------------------------------
"""


# ------------------------------------------------------------------ line keys
@pytest.mark.parametrize("line, key", [
    ("0.01                   DT          - Recommended module time step (s)", "DT"),
    ('"FATAL"                AbortLevel  - Error level', "AbortLevel"),
    ("2, 4, 6, 8 TwrGagNd    - List of tower nodes", "TwrGagNd"),
    ("TwrElev        TwrDiam        TwrCd          TwrTI          TwrCb !TwrTI used only", None),
    ("DEFAULT                  InterpOrd   ! Interpolation order", "InterpOrd"),
    ("0.0                    TipMass(3)  - Tip-brake mass, blade 3 (kg)", "TipMass(3)"),
    ("                   OutList             - The next line(s) contains a list", "OutList"),
    ('"default"        Z_Depth        \u2013 Depth of the domain', "Z_Depth"),
    ("2                   ! LoggingLevel		- 0: write no debug files", "LoggingLevel"),
    ("---------------------- FEATURE SWITCHES AND FLAGS ------------------------------", None),
    (' 1.5e+01  1.0e+01  5.0e-01', None),
    ('"RtFldCp"', None),
])
def test_the_key_of_a_line_is_the_name_after_its_value(line, key):
    assert line_key(line) == key


# ---------------------------------------------------------------------- .fst
def test_fst_steps_insert_the_v5_lines_in_v5_order(tmp_path):
    tf = _file(tmp_path, "m.fst", FST_V4)
    _twice(up.fst_unused_beamdyn, tf)
    _twice(up.fst_coupling, tf)
    _twice(up.fst_rotors_and_soil, tf)
    assert _keys(tf) == ["Echo", "TMax", "DT", "ModCoupling", "InterpOrder", "NumCrctn", "RhoInf", "ConvTol",
                         "MaxConvIter", "DT_UJac", "NRotors", "CompElast", "CompIce", "CompSoil", "MHK",
                         "MirrorRotor", "EDFile", "BDBldFile(1)", "BDBldFile(2)", "BDBldFile(3)", "IceFile",
                         "SoilFile"]
    values = {line_key(l): l.split()[0] for l in tf.lines if line_key(l)}
    assert (values["ModCoupling"], values["RhoInf"], values["ConvTol"], values["MaxConvIter"]) == ("1", "0.0",
                                                                                                  "1e-4", "6")
    assert (values["NRotors"], values["CompSoil"], values["MirrorRotor"], values["SoilFile"]) == ("1", "0", "F",
                                                                                                 '"unused"')
    assert [values[f"BDBldFile({k})"] for k in (1, 2, 3)] == ['"unused"'] * 3  # CompElast 1 reads no BeamDyn
    assert values["EDFile"] == '"ed.dat"'


def test_beamdyn_names_stay_with_beamdyn_or_in_a_v5_fst(tmp_path):
    tf = _file(tmp_path, "m.fst", FST_V4.replace("1                      CompElast", "2   CompElast"))
    assert up.fst_unused_beamdyn(tf) is False
    tf = _file(tmp_path, "m5.fst", FST_V4)
    up.fst_coupling(tf)  # now a v5 .fst (ModCoupling): its BeamDyn names are the user's business
    assert up.fst_unused_beamdyn(tf) is False
    assert '"../shared/bd.dat"' in tf.text


def test_a_malformed_fst_names_the_file_and_the_missing_key(tmp_path):
    tf = _file(tmp_path, "bad.fst", FST_V4.replace("0.01                   DT          -", "0.01   DTx -"))
    with pytest.raises(UpgradeError, match=r"bad\.fst: key DT not found .*ModCoupling"):
        up.fst_coupling(tf)
    tf = _file(tmp_path, "bad2.fst", FST_V4.replace("1                      CompElast", "one  CompElast"))
    with pytest.raises(UpgradeError, match=r"bad2\.fst: line 11: key CompElast: 'one' is not an integer"):
        up.fst_unused_beamdyn(tf)


# ----------------------------------------------------------------- ElastoDyn
ED_V4 = """\
------- ELASTODYN v1.03.* INPUT FILE -------------------------------------------
snippet
---------------------- DEGREES OF FREEDOM --------------------------------------
True                   FlapDOF1    - First flapwise blade mode DOF (flag)
True                   EdgeDOF     - First edgewise blade mode DOF (flag)
False                  TeetDOF     - Rotor-teeter DOF (flag)
---------------------- TURBINE CONFIGURATION -----------------------------------
-15.2                  PtfmCMzt    - Vertical distance to the platform CM (meters)
0.0                    PtfmRefzt   - Vertical distance to the platform reference point (meters)
---------------------- MASS AND INERTIA ----------------------------------------
0.0                    TipMass(3)  - Tip-brake mass, blade 3 (kg)
120447.7               HubMass     - Hub mass (kg)
1882498.9              HubIner     - Hub inertia about rotor axis (kg m^2)
3117597.5              GenIner     - Generator inertia about HSS (kg m^2)
---------------------- OUTPUT --------------------------------------------------
                   OutList             - The next line(s) contains a list of output parameters.
"RotSpeed"
"BldPitch1"
END of input file (the word "END" must appear in the first 3 columns of this last OutList line)
---------------------------------------------------------------------------------------
"""


def test_elastodyn_steps(tmp_path):
    tf = _file(tmp_path, "ed.dat", ED_V4)
    _twice(up.elastodyn_pitch_and_platform, tf)
    _twice(up.elastodyn_nodal_outputs, tf)
    assert _keys(tf) == ["FlapDOF1", "EdgeDOF", "PitchDOF", "TeetDOF", "PtfmCMzt", "PtfmRefxt", "PtfmRefyt",
                         "PtfmRefzt", "TipMass(3)", "PBrIner(1)", "PBrIner(2)", "PBrIner(3)", "BlPIner(1)",
                         "BlPIner(2)", "BlPIner(3)", "HubMass", "HubIner", "HubIner_Teeter", "GenIner", "OutList",
                         "BldNd_BladesOut", "BldNd_BlOutNd", "OutList"]
    lines = tf.text.splitlines()
    assert lines[lines.index(next(l for l in lines if "PitchDOF" in l))].split()[0] == "False"
    ends = [i for i, l in enumerate(lines) if l.startswith("END")]
    assert len(ends) == 2 and lines[ends[0] + 1].startswith("-----") and "NODE OUTPUTS" in lines[ends[0] + 1]
    assert lines[ends[0] + 2].split()[:2] == ["0", "BldNd_BladesOut"]
    assert lines[ends[1] + 1].startswith("-----")  # the file's own last line is kept after the new section


def test_elastodyn_without_its_anchor_names_the_key(tmp_path):
    tf = _file(tmp_path, "ed.dat", ED_V4.replace("EdgeDOF", "EdgeDoF_x"))
    with pytest.raises(UpgradeError, match=r"ed\.dat: key EdgeDOF not found \(the v5 line\(s\) PitchDOF go after"):
        up.elastodyn_pitch_and_platform(tf)


ED_BLADE_V4 = """\
------- ELASTODYN V1.00.* INDIVIDUAL BLADE INPUT FILE --------------------------
snippet
---------------------- BLADE PARAMETERS ----------------------------------------
3                      NBlInpSt    - Number of blade input stations (-)
---------------------- DISTRIBUTED BLADE PROPERTIES ----------------------------
    BlFract      PitchAxis      StrcTwst       BMassDen        FlpStff        EdgStff
      (-)           (-)          (deg)          (kg/m)         (Nm^2)         (Nm^2)
 0.000000000000000e+00  5.000000000000000e-01  1.200000000000000e+01  3.685585372948352e+03  2.1e+11  2.2e+11
 5.000000000000000e-01  4.997963585690139e-01  1.199929008004368e+01  3.685948566551721e+03  2.3e+11  2.4e+11
 1.000000000000000e+00  4.924449169609099e-01  1.199454985568889e+01  2.569851274108736e+03  2.5e+11  2.6e+11
---------------------- BLADE MODE SHAPES ---------------------------------------
"""


def test_elastodyn_blade_loses_its_pitch_axis_column(tmp_path):
    tf = _file(tmp_path, "blade.dat", ED_BLADE_V4)
    text = _twice(up.elastodyn_blade_pitch_axis, tf)
    lines = text.splitlines()
    assert lines[5].split() == ["BlFract", "StrcTwst", "BMassDen", "FlpStff", "EdgStff"]
    assert lines[6].split() == ["(-)", "(deg)", "(kg/m)", "(Nm^2)", "(Nm^2)"]
    assert lines[7].split() == ["0.000000000000000e+00", "1.200000000000000e+01", "3.685585372948352e+03",
                                "2.1e+11", "2.2e+11"]
    assert lines[9].split()[1] == "1.199454985568889e+01" and lines[10].startswith("-----")


def test_a_short_blade_row_names_its_line(tmp_path):
    tf = _file(tmp_path, "blade.dat", ED_BLADE_V4.replace("  2.5e+11  2.6e+11", ""))
    with pytest.raises(UpgradeError, match=r"blade\.dat: line 10: 4 columns where the header has 6"):
        up.elastodyn_blade_pitch_axis(tf)


# ------------------------------------------------------------------ ServoDyn
SERVO_V4 = """\
------- SERVODYN INPUT FILE --------------------------------------------
snippet
---------------------- PITCH CONTROL -------------------------------------------
5                      PCMode      - Pitch control mode (switch)
0.0                    TPCOn       - Time to enable active pitch control (s)
9999.9                 TPitManS(1) - Time to start override pitch maneuver for blade 1 (s)
"""


def test_servodyn_gets_a_pitch_actuator_of_nothing(tmp_path):
    tf = _file(tmp_path, "sd.dat", SERVO_V4)
    _twice(up.servodyn_pitch_actuator, tf)
    assert _keys(tf) == ["PCMode", "TPCOn"] + [f"{n}({k})" for n in ("PitNeut", "PitSpr", "PitDamp")
                                               for k in (1, 2, 3)] + ["TPitManS(1)"]
    assert all(l.split()[0] == "0" for l in tf.lines if "Pit" in l and "TPitManS" not in l and "PCMode" not in l)


# ------------------------------------------------------------------- AeroDyn
AERO_V4 = """\
------- AERODYN v15.03.* INPUT FILE ------------------------------------------------
snippet
======  General Options  ============================================================================
False                  Echo        - Echo the input to "<rootname>.AD.ech"?  (flag)
False                  CavitCheck  - Perform cavitation check? (flag)
False                  Buoyancy    - Include buoyancy effects? (flag)
False                  NacelleDrag - Include Nacelle Drag effects? (flag)
======  Tower Influence and Aerodynamics =============================================================
2                      NumTwrNds   - Number of tower nodes used in the analysis  (-)
TwrElev        TwrDiam        TwrCd          TwrTI          TwrCb !TwrTI used only with TwrShadow=2
(m)              (m)           (-)            (-)            (-)
 1.500000000000000e+01  1.000000000000000e+01  5.000000000000000e-01  1.000000000000000e-01  0.000000000000000e+00
 1.643860000000000e+02  6.000000000000001e+00  5.000000000000000e-01  1.000000000000000e-01  0.000000000000000e+00
======  Outputs  ====================================================================================
                   OutList             - The next line(s) contains a list of output parameters.
"RtAeroCp"
END of input file (the word "END" must appear in the first 3 columns of this last OutList line)
---------------------------------------------------------------------------------------
"""


def test_aerodyn_steps(tmp_path):
    tf = _file(tmp_path, "ad.dat", AERO_V4)
    _twice(up.aerodyn_buoyancy, tf)
    _twice(up.aerodyn_tower_columns, tf)
    _twice(up.aerodyn_nodal_outputs, tf)
    assert _keys(tf) == ["Echo", "CavitCheck", "NacelleDrag", "NumTwrNds", "OutList", "BldNd_BladesOut",
                         "BldNd_BlOutNd", "OutList"]
    lines = tf.text.splitlines()
    header = next(i for i, l in enumerate(lines) if l.startswith("TwrElev"))
    assert lines[header].split("!")[0].split() == ["TwrElev", "TwrDiam", "TwrCd", "TwrTI", "TwrCb", "TwrCp", "TwrCa"]
    assert "!TwrTI used only" in lines[header]
    assert len(lines[header + 1].split()) == 7
    for row in lines[header + 2:header + 4]:
        assert [float(v) for v in row.split()[4:]] == [0.0, 0.0, 0.0]
    assert lines[header + 3].split()[0] == "1.643860000000000e+02"


def test_aerodyn_buoyancy_true_is_refused_with_file_line_and_key(tmp_path):
    tf = _file(tmp_path, "ad.dat", AERO_V4.replace("False                  Buoyancy", "True   Buoyancy"))
    with pytest.raises(UpgradeError, match=r"ad\.dat: line 6: key Buoyancy is True: v5 computes buoyancy only"):
        up.aerodyn_buoyancy(tf)


def test_a_tower_table_with_a_missing_row_names_its_line(tmp_path):
    tf = _file(tmp_path, "ad.dat", AERO_V4.replace("2                      NumTwrNds", "3   NumTwrNds"))
    with pytest.raises(UpgradeError, match=r"ad\.dat: line 14: 3 columns where the tower table has 5"):
        up.aerodyn_tower_columns(tf)


AERO_BLADE_V4 = """\
------- AERODYN v15.00.* BLADE DEFINITION INPUT FILE -------------------------------------
snippet
======  Blade Properties =================================================================
2           NumBlNds    - Number of blade nodes used in the analysis (-)
    BlSpn        BlCrvAC        BlSwpAC        BlCrvAng       BlTwist        BlChord          BlAFID
     (m)           (m)            (m)            (deg)         (deg)           (m)              (-)
 0.000000000000000e+00  0.000000000000000e+00  0.000000000000000e+00  5.902824036218502e-03  1.200000000000000e+01  5.800000000000002e+00        1
 1.378000000000000e+02 -6.999999999999999e+00  0.000000000000000e+00 -1.157623147041632e+01 -4.952606299546630e+00  4.000000000000000e-01        2
"""


def test_aerodyn_blade_is_widened_to_16_columns_by_openfast_io(tmp_path):
    require_openfast_io()
    src = tmp_path / "blade.dat"
    src.write_text(AERO_BLADE_V4)
    dest = tmp_path / "out" / "blade.dat"
    dest.parent.mkdir()
    assert up.aerodyn_blade_to_v5(src, dest) is True
    rows = [l.split() for l in dest.read_text().splitlines()[6:]]
    assert [len(r) for r in rows] == [16, 16]
    assert [float(v) for v in rows[1][:6]] == [137.8, -6.999999999999999, 0.0, -11.57623147041632,
                                               -4.95260629954663, 0.4]
    assert rows[1][6] == "2" and all(float(v) == 0.0 for v in rows[1][7:])
    again = tmp_path / "again.dat"
    assert up.aerodyn_blade_to_v5(dest, again) is False and not again.exists()  # v5 already


# ------------------------------------------------------------ HydroDyn, SeaState
HYDRO_V4 = """\
------- HydroDyn Input File ----------------------------------------------------
snippet
---------------------- FLOATING PLATFORM --------------------------------------- [unused with WaveMod=6]
1                      PotMod      - Potential-flow model {0: none; 1: WAMIT} (switch)
1                      NBody       - Number of WAMIT bodies (-)
0.0                    PtfmCOByt   - The yt offset of the center of buoyancy (meters)
---------------------- 2ND-ORDER FLOATING PLATFORM FORCES ----------------------
0                      MnDrift     - Mean-drift 2nd-order forces computed (switch)
             0   AMMod          - Method of computing distributed added-mass force.
---------------------- AXIAL COEFFICIENTS --------------------------------------
-------------------- MEMBERS -------------------------------------------------
2           NMembers    - Number of members (-)
 MemberID    MJointID1   MJointID2  MPropSetID1 MPropSetID2  MSecGeom    MSpinOrient   MDivSize    MCoefMod   MHstLMod   PropPot   !  [comment]
    (-)         (-)         (-)         (-)         (-)     (switch)       (deg)        (m)      (switch)   (switch)   (flag)
     1           1           2           1           1          1            0         0.5          1         1        True     ! Center col
     2           3           4           2           2          1            0         0.5          1         1        True     ! Upwind col
---------------------- FILLED MEMBERS ------------------------------------------
"""


def test_hydrodyn_steps_and_the_member_division(tmp_path):
    tf = _file(tmp_path, "hd.dat", HYDRO_V4.replace("1                      NBody", "2                      NBody"))
    _twice(up.hydrodyn_added_dofs_and_hydrostatics, tf)
    assert _keys(tf) == ["PotMod", "NBody", "PtfmCOByt", "NAddDOF", "MnDrift", "AMMod", "HstMod", "NMembers"]
    naddof = next(l for l in tf.lines if line_key(l) == "NAddDOF")
    assert naddof.split("NAddDOF")[0].split() == ["0,", "0"]  # one per body
    assert next(l for l in tf.lines if line_key(l) == "HstMod").split()[0] == "1"
    before = tf.text
    _twice(lambda t: up.set_member_division(t, 5.0), tf)
    rows = [l for l in tf.lines if l.strip().startswith(("1 ", "2 ")) and "col" in l]
    assert [r.split()[7] for r in rows] == ["5.0", "5.0"]
    assert [len(r) for r in rows] == [len(l) for l in before.splitlines(keepends=True) if l in rows
                                      or ("col" in l and l.strip()[:2] in ("1 ", "2 "))]  # columns stay aligned
    _twice(lambda t: up.set_member_division(t, 12.25), tf)
    assert [r.split()[7] for r in tf.lines if "col" in r and r.strip()[:1] in "12"] == ["12.25", "12.25"]


def test_hydrodyn_errors_name_file_and_key(tmp_path):
    tf = _file(tmp_path, "hd.dat", HYDRO_V4.replace("0.5          1         1        True     ! Upwind",
                                                    "half         1         1        True     ! Upwind"))
    with pytest.raises(UpgradeError, match=r"hd\.dat: line 16: MDivSize 'half' is not a number"):
        up.set_member_division(tf, 5.0)
    tf = _file(tmp_path, "hd2.dat", HYDRO_V4.replace("2           NMembers", "ten         NMembers"))
    with pytest.raises(UpgradeError, match=r"hd2\.dat: line 12: key NMembers: 'ten' is not an integer"):
        up.set_member_division(tf, 5.0)
    with pytest.raises(UpgradeError, match="member division must be a positive number of metres, found -1.0"):
        up.set_member_division(_file(tmp_path, "hd3.dat", HYDRO_V4), -1.0)


def test_seastate_gets_its_current_model(tmp_path):
    tf = _file(tmp_path, "ss.dat", "---- SeaState ----\nsnippet\n"
                                   "1                      WaveStMod   - Stretching (switch)\n"
                                   "3600                   WaveTMax    - Analysis time (s)\n")
    _twice(up.seastate_current_model, tf)
    assert _keys(tf) == ["WaveStMod", "WvCrntMod", "WaveTMax"]


def test_a_last_line_without_newline_and_windows_newlines_are_kept(tmp_path):
    tf = _file(tmp_path, "ss.dat", "---- SeaState ----\nsnippet file\n1   WaveStMod - Stretching (switch)")
    up.seastate_current_model(tf)
    assert tf.text.splitlines()[2:] == ["1   WaveStMod - Stretching (switch)", tf.text.splitlines()[3]]
    assert line_key(tf.text.splitlines()[3]) == "WvCrntMod" and tf.text.endswith("\n")
    path = tmp_path / "crlf.dat"
    path.write_bytes(b"---- SeaState ----\r\nsnippet file\r\n1   WaveStMod - s\r\n3600   WaveTMax - t\r\n")
    tf = TextFile.read(path)
    up.seastate_current_model(tf)
    tf.write(path)
    data = path.read_bytes()
    assert data.count(b"\r\n") == 5 and data.count(b"\n") == 5 and b"WvCrntMod" in data


def test_every_step_is_named_documented_and_registered():
    names = [s.name for s in up.STEPS]
    assert len(set(names)) == len(names) == 12
    for step in up.STEPS:
        assert step.apply.__name__ == step.name and step.apply.__doc__ and step.kind in (
            "fst", "elastodyn", "elastodyn_blade", "servodyn", "aerodyn", "hydrodyn", "seastate")


# ------------------------------------------------------------- the real deck
@pytest.fixture(scope="module")
def iea22_source() -> Path:
    from discon_py.openfast.iea22 import IEA22NotFound, source_model
    require_openfast_io()
    try:
        return source_model()
    except IEA22NotFound as e:
        pytest.skip(f"the IEA 22 MW model is not available: {e} (.ci/run sets it to tests/data/iea22)")


@pytest.fixture(scope="module")
def iea22_upgraded(iea22_source, tmp_path_factory) -> tuple[Path, up.UpgradeReport]:
    dest = tmp_path_factory.mktemp("iea22") / "v5"
    return dest, up.upgrade_deck_report(iea22_source, dest, member_division=5.0)


def test_the_upgraded_iea22_deck_reads_with_openfast_io(iea22_source, iea22_upgraded):
    from discon_py.openfast.deck import Deck
    dest, report = iea22_upgraded
    assert report.fst == dest / "IEA-22-280-RWT-Semi" / "IEA-22-280-RWT-Semi.fst"
    assert (dest / "IEA-22-280-RWT" / "IEA-22-280-RWT_Cp_Ct_Cq.txt").is_file()  # the shared sibling folder
    changed = {rel: steps for rel, steps in report.changes.items() if steps}
    assert sorted(Path(rel).name for rel in changed) == [
        "IEA-22-280-RWT-Semi.fst", "IEA-22-280-RWT-Semi_AeroDyn15.dat", "IEA-22-280-RWT-Semi_ElastoDyn.dat",
        "IEA-22-280-RWT-Semi_HydroDyn_PotMod.dat", "IEA-22-280-RWT-Semi_SeaState_PotMod.dat",
        "IEA-22-280-RWT-Semi_ServoDyn.dat", "IEA-22-280-RWT_AeroDyn15_blade.dat", "IEA-22-280-RWT_ElastoDyn_blade.dat"]
    for rel, steps in report.changes.items():
        if not steps:  # MoorDyn, InflowWind, tower, polars, WAMIT, DISCON.IN: copied byte for byte
            assert filecmp.cmp(iea22_source.parents[1] / rel, dest / rel, shallow=False), rel
    vt = Deck.read(report.fst).fst_vt
    assert (vt["Fst"]["ModCoupling"], vt["Fst"]["NRotors"], vt["Fst"]["CompElast"]) == (1, 1, 1)
    assert vt["ElastoDyn"]["PitchDOF"] is False and vt["ElastoDyn"]["TipRad"] == 142.0
    assert vt["ElastoDyn"]["BldNd_BladesOut"] == 0 and vt["AeroDyn"]["BldNd_BladesOut"] == 0
    blade = vt["ElastoDynBlade"]
    blade = blade[0] if isinstance(blade, list) else blade
    assert blade["StrcTwst"][0] == 12.0 and blade["BMassDen"][0] == pytest.approx(3685.585372948352)
    ad_blade = vt["AeroDynBlade"]
    ad_blade = ad_blade[0] if isinstance(ad_blade, list) else ad_blade
    assert ad_blade["NumBlNds"] == 59 and ad_blade["BlChord"][0] == pytest.approx(5.8)
    assert set(ad_blade["BlCb"]) == {0.0} and set(ad_blade["t_c"]) == {0.0}
    assert vt["HydroDyn"]["NMembers"] == 10 and list(vt["HydroDyn"]["MDivSize"]) == [5.0] * 10
    assert vt["SeaState"]["WvCrntMod"] == 0 and vt["HydroDyn"]["HstMod"] == 1
    assert vt["ServoDyn"]["DLL_InFile"].endswith("IEA-22-280-RWT-Semi_DISCON.IN")


def test_a_second_upgrade_changes_nothing(iea22_upgraded, tmp_path):
    dest, report = iea22_upgraded
    again = up.upgrade_deck_report(report.fst, tmp_path / "again", member_division=5.0)
    assert again.changes and not any(again.changes.values())
    for rel in again.changes:
        assert filecmp.cmp(dest / rel, tmp_path / "again" / rel, shallow=False), rel


def test_rosco_v5_deck_passes_unchanged(tmp_path):
    from discon_py.openfast import rosco_files
    require_openfast_io()
    try:
        model = rosco_files.umaine_semi_model()
    except rosco_files.RoscoNotFound as e:
        missing("rosco", f"ROSCO's IEA 15 MW example is not installed: {e}")
    report = up.upgrade_deck_report(model, tmp_path / "v5")
    assert len(report.changes) > 50 and not any(report.changes.values())
    for rel in report.changes:
        assert filecmp.cmp(model.parents[1] / rel, tmp_path / "v5" / rel, shallow=False), rel


def test_command_upgrades_and_reports(iea22_source, tmp_path, capsys):
    from discon_py.cli import main
    assert main(["upgrade", str(iea22_source), "-o", str(tmp_path / "v5"), "--member-division", "5"]) == 0
    out = capsys.readouterr().out
    assert "IEA-22-280-RWT-Semi_HydroDyn_PotMod.dat: hydrodyn_added_dofs_and_hydrostatics, member_division 5 m" in out
    assert "file(s) copied unchanged" in out and f"wrote {tmp_path / 'v5'}" in out
    assert main(["upgrade", str(iea22_source), "-o", str(tmp_path / "v5")]) == 2  # not over an existing model
    assert "the destination exists and is not an empty folder" in capsys.readouterr().err


def test_command_error_names_file_and_key_and_writes_nothing(iea22_source, tmp_path, capsys):
    import shutil
    from discon_py.cli import main
    model = tmp_path / "model"
    shutil.copytree(iea22_source.parents[1], model)
    hydro = model / "IEA-22-280-RWT-Semi" / "IEA-22-280-RWT-Semi_HydroDyn_PotMod.dat"
    hydro.write_text(hydro.read_text().replace("10          NMembers", "ten         NMembers"))
    out_parent = tmp_path / "out"
    out_parent.mkdir()
    fst = model / "IEA-22-280-RWT-Semi" / iea22_source.name
    assert main(["upgrade", str(fst), "-o", str(out_parent / "v5"), "--member-division", "5"]) == 2
    err = capsys.readouterr().err
    assert f"discon-py upgrade: error: {hydro}: line" in err and "key NMembers: 'ten' is not an integer" in err
    assert list(out_parent.iterdir()) == []  # neither the model nor its temporary folder
    assert main(["upgrade", str(fst), "-o", str(out_parent / "v5"), "--member-division", "-2"]) == 2
    assert "member division must be a positive number of metres, found -2.0" in capsys.readouterr().err
    assert main(["upgrade", str(tmp_path / "nope.fst"), "-o", str(out_parent / "v5")]) == 2
    assert "nope.fst: the OpenFAST model does not exist" in capsys.readouterr().err


def test_iea22_semi_model_is_made_once_per_member_division(iea22_source, tmp_path, monkeypatch):
    from discon_py.openfast import iea22
    monkeypatch.setenv(iea22.REPO_ENV, str(iea22_source.parents[2]))
    fst = iea22.iea22_semi_model(tmp_path)
    assert fst.name == "IEA-22-280-RWT-Semi.fst" and fst.is_file()
    stamp = fst.stat().st_mtime_ns
    assert iea22.iea22_semi_model(tmp_path) == fst and fst.stat().st_mtime_ns == stamp
    own = iea22.iea22_semi_model(tmp_path, member_division=None)
    member = next(l for l in (own.parent / "IEA-22-280-RWT-Semi_HydroDyn_PotMod.dat").read_text().splitlines()
                  if "Center col" in l and len(l.split()) > 10)
    assert own != fst and member.split()[7] == "0.5"
    monkeypatch.delenv(iea22.REPO_ENV)
    with pytest.raises(iea22.IEA22NotFound, match=r"\$DISCON_PY_IEA22_REPO is not set"):
        iea22.iea22_semi_model(tmp_path)
    with pytest.raises(iea22.IEA22NotFound, match="IEA 22 MW floating model is not at"):
        iea22.iea22_semi_model(tmp_path, repo=tmp_path)


# ------------------------------------------------------------------ OpenFAST
#: the 16 m/s operating point measured with ROSCO 2.10.6 (shared/tools/openfast/README.md): the run starts
#: there and must stay there
STEADY_WIND = 16.0
ROTOR_RPM = 7.05
PITCH_DEG = 14.1


def test_iea22_flies_with_rosco_in_openfast(iea22_upgraded, tmp_path):
    """10 s of steady 16 m/s from the operating point, ROSCO's library and the model's DISCON.IN; over
    the last 5 s (the first seconds swing about +-0.3 rpm as the platform settles) the mean rotor speed
    is within 0.25 rpm of 7.05, the blade pitch within 1 deg of 14.1 and the power within 1.5 MW of 22
    (measured: 6.95 rpm, 14.08 deg, 21.7 MW).  About 30 s of one core with MDivSize 5 m."""
    from discon_py.openfast import case
    from discon_py.openfast.controllers import rosco_controller
    from discon_py.openfast.deck import Deck
    from discon_py.openfast.initial_conditions import RPM, InitialConditions
    from discon_py.openfast.rosco_files import RoscoNotFound
    openfast = openfast_executable()
    _, report = iea22_upgraded
    deck = Deck.read(report.fst)
    try:
        setup = rosco_controller(deck.model_discon_in)
    except RoscoNotFound as e:
        missing("rosco", f"ROSCO's library is not installed: {e}")
    initial = InitialConditions(math.radians(PITCH_DEG), 7.06 * RPM, math.radians(1.8), 11.0)
    result = case.run_case(report.fst, setup, case.WindSpec("steady", STEADY_WIND), 10.0, tmp_path / "case",
                           transient=5.0, initial=initial, progress=False, openfast=openfast, deck=deck)
    out = result.output
    t = out.time
    last = t >= 5.0
    assert t[-1] == pytest.approx(10.0)
    assert setup.library.name == "libdiscon.so" and deck.fst_vt["ServoDyn"]["DLL_FileName"] == str(setup.library)
    rotor = float(out["RotSpeed"][last].mean())
    pitch = float(out["BldPitch1"][last].mean())
    power = float(out.si("GenPwr")[last].mean())
    assert rotor == pytest.approx(ROTOR_RPM, abs=0.25), rotor
    assert pitch == pytest.approx(PITCH_DEG, abs=1.0), pitch
    assert power == pytest.approx(22e6, abs=1.5e6), power
    # and as recorded (tests/data/openfast_reference.json): each mean within 0.5 %
    check_reference("IEA 22 MW semi steady 16 m/s 10 s, the model's ROSCO", {
        "speed_mean": (rotor, "mean"), "pitch_mean": (pitch, "mean"), "power_mean": (power, "mean")})
