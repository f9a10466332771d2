"""Bringing an OpenFAST v4 model to v5: :func:`upgrade_deck` and ``discon-py upgrade``.

OpenFAST v5 reads its input files by position and stops at the first line a
v4 file lacks.  :func:`upgrade_deck` copies a model (the .fst and every file
it names, with their relative layout, so that shared sibling folders such as
``../IEA-22-280-RWT/`` still resolve) into a new folder and applies the v5
changes as named steps (:data:`STEPS`), each one documented, each inserting
the v5 lines with their v5 defaults (no physical change), and each detecting
whether its file already has what it adds: a step is idempotent and a v5 model
passes through byte for byte.  The changes are the ones that brought the IEA
22 MW semi-submersible (IEAWindSystems/IEA-22-280-RWT, written for v4) to v5,
listed in the team's OpenFAST notes (``shared/tools/openfast/README.md``,
"A second floating model"):

=================  =======================================================
file               v5 change (v5 default)
=================  =======================================================
.fst               ModCoupling 1, RhoInf 0, ConvTol 1e-4, MaxConvIter 6,
                   NRotors 1, CompSoil 0, MirrorRotor F, SoilFile "unused";
                   with CompElast 1 the BeamDyn names "unused" (below)
ElastoDyn          PitchDOF False, PtfmRefxt/PtfmRefyt 0, PBrIner(1-3) 0,
                   BlPIner(1-3) 0, HubIner_Teeter 0, an empty nodal-output
                   section
ElastoDyn blade    the PitchAxis column dropped
ServoDyn           PitNeut(1-3), PitSpr(1-3), PitDamp(1-3) 0
AeroDyn            Buoyancy removed, tower columns TwrCp/TwrCa 0, an
                   empty nodal-output section
AeroDyn blade      the table widened to v5's 16 columns (the new ones, 0,
                   are used by MHK turbines only)
HydroDyn           NAddDOF 0 (one per body), HstMod 1
SeaState           WvCrntMod 0
=================  =======================================================

A v4 .fst that does not use BeamDyn (CompElast 1) still names BeamDyn files;
OpenFAST does not read them but openfast-io does, and the IEA 22 MW's BeamDyn
blade file is v4 (it lacks v5's modal-damping lines), so those names become
``"unused"`` and the files are not copied (:func:`fst_unused_beamdyn`).  A
model that flies BeamDyn (CompElast 2) keeps them; v4 BeamDyn files are not
upgraded and the read-back below then reports them.

Other files (MoorDyn, InflowWind, the tower, airfoil polars and shapes,
WAMIT data, the controller's DISCON.IN and rotor table) are copied unchanged.
Optionally (``member_division``) every HydroDyn strip-theory member is divided
every ``member_division`` metres (``MDivSize``) instead of the model's own:
the IEA 22 MW semi ships 0.5 m (about 1,000 nodes) and OpenFAST v5 then spends
nearly all its time in dense linear algebra; 5.0 m made a 20 s run about 15
times faster with outputs agreeing to 4 digits (docs/howto/iea22.md).

Why text edits and not openfast-io for most files: openfast-io 5.0's reader
(``InputReader_OpenFAST``) is v5-only and positional too.  On the v4 IEA 22 MW
deck it stops on the .fst (``int('99999.0')``: DT_UJac read where NumCrctn's
successors moved), it would misread ElastoDyn, ServoDyn, AeroDyn, HydroDyn and
SeaState the same way, and it reads the v4 ElastoDyn blade table *silently
wrong* (its second column, PitchAxis, taken for StrcTwst).  Those files get a
minimal edit of their text keyed on the parameter names (a line's key is the
first word after its value), which also keeps the user's comments and number
formats so the upgraded file differs from the shipped one only where v5
differs.  The AeroDyn blade file, which openfast-io does read correctly in its
v4 form, is read and rewritten with openfast-io (``read_AeroDynBlade``,
``write_AeroDynBlade``, whose table is v5's).  The member division edits one
table column in place (openfast-io's HydroDyn writer would rewrite the whole
file in its own layout).  Last, the upgraded model is read with openfast-io
(:meth:`.deck.Deck.read`): a model it cannot read is an error, not an output.

Errors (:class:`UpgradeError`) name the file, the line or key and the reason;
nothing is written half-way: the model is built in a temporary folder beside
the destination and renamed at the end.
"""
from __future__ import annotations

import argparse
import math
import os
import re
import shutil
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Callable


class UpgradeError(ValueError):
    """A model cannot be upgraded: the message names the file, the line or key and the reason."""


# --------------------------------------------------------------- text files
_KEY = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(\(\d+\))?$")
_LITERALS = ("true", "false", "t", "f", "default", "none", "unused")  # values, never keys


def line_key(line: str) -> str | None:
    """The parameter name of an OpenFAST input line ``VALUE(S)  Key  - description``: the first word
    after the first that looks like a name and is followed by a description (``-``, ``!``), or the
    second of a line of two words (``VALUE Key``); None for section headers, titles and table rows."""
    tokens = line.split()
    if not tokens or tokens[0][:3] in ("---", "===", "!--"):
        return None  # a section header
    if len(tokens) >= 2 and _KEY.match(tokens[0]) and tokens[1][0] in "-!\u2013":
        return tokens[0]  # a line without a value: OutList
    for i in range(1, len(tokens)):
        if i >= 2 and all(_KEY.match(t) for t in tokens[:i]):
            return None  # a table's header: names, not a value and a name
        if not _KEY.match(tokens[i]) or tokens[i].lower() in _LITERALS:
            continue
        if tokens[i + 1][0] in "-!\u2013" if i + 1 < len(tokens) else i == 1:
            return tokens[i]
    return None


class TextFile:
    """An input file's lines (newlines kept) and its path, with key-based look-ups and edits."""

    def __init__(self, path: Path, text: str):
        self.path = Path(path)
        self.lines = text.splitlines(keepends=True)
        self.newline = "\r\n" if text.count("\r\n") * 2 > text.count("\n") else "\n"

    @classmethod
    def read(cls, path: Path) -> "TextFile":
        with open(path, encoding="utf-8", errors="surrogateescape", newline="") as f:
            return cls(path, f.read())

    def write(self, path: Path) -> None:
        with open(path, "w", encoding="utf-8", errors="surrogateescape", newline="") as f:
            f.write(self.text)

    @property
    def text(self) -> str:
        return "".join(self.lines)

    def find(self, key: str) -> int | None:
        """Index of the first line whose key is ``key`` (case-insensitive, as OpenFAST), or None."""
        low = key.lower()
        for i, line in enumerate(self.lines):
            k = line_key(line)
            if k is not None and k.lower() == low:
                return i
        return None

    def has(self, key: str) -> bool:
        return self.find(key) is not None

    def require(self, key: str, purpose: str) -> int:
        i = self.find(key)
        if i is None:
            raise UpgradeError(f"{self.path}: key {key} not found ({purpose})")
        return i

    def value(self, index: int) -> str:
        """The first word of line ``index`` (its value)."""
        words = self.lines[index].split()
        if not words:
            raise UpgradeError(f"{self.path}: line {index + 1}: empty where a value was expected")
        return words[0]

    def int_value(self, key: str, purpose: str) -> tuple[int, int]:
        """(line index, integer value) of ``key``."""
        i = self.require(key, purpose)
        text = self.value(i)
        try:
            return i, int(text)
        except ValueError:
            raise UpgradeError(f"{self.path}: line {i + 1}: key {key}: {text!r} is not an integer") from None

    def insert(self, index: int, entries: list[tuple[str, str, str]]) -> None:
        """Insert ``(value, key, description)`` lines before line ``index``."""
        self.insert_lines(index, [v5_line(v, k, d) for v, k, d in entries])

    def insert_lines(self, index: int, lines: list[str]) -> None:
        """Insert ``lines`` (without newlines) before line ``index``; a last line that had no newline
        gets one."""
        if index > 0 and not self.lines[index - 1].endswith(("\n", "\r")):
            self.lines[index - 1] += self.newline
        self.lines[index:index] = [line + self.newline for line in lines]

    def end_of_outlist(self, after: int) -> int:
        """Index of the ``END`` line that closes the output list starting after line ``after``."""
        for i in range(after + 1, len(self.lines)):
            if self.lines[i].lstrip().upper().startswith("END"):
                return i
        raise UpgradeError(f"{self.path}: line {after + 1}: no END line closes the output list")


def v5_line(value: str, key: str, description: str) -> str:
    """An input line in the layout OpenFAST's own v5 files use."""
    return f"{value:>12}   {key:<14} - {description}"


# -------------------------------------------------------------------- steps
@dataclass(frozen=True)
class Step:
    """One v5 change to one kind of file: ``apply`` edits the file and returns whether it changed
    anything (False when the file already has it)."""

    kind: str
    name: str
    apply: Callable[[TextFile], bool]


def _insert_missing(tf: TextFile, anchor: str, before: bool, entries: list[tuple[str, str, str]]) -> bool:
    """Insert the ``entries`` whose keys ``tf`` lacks next to the line of key ``anchor``."""
    missing = [e for e in entries if not tf.has(e[1])]
    if not missing:
        return False
    i = tf.require(anchor, f"the v5 line(s) {', '.join(e[1] for e in missing)} go "
                           f"{'before' if before else 'after'} it: is this an OpenFAST input file of this kind?")
    tf.insert(i if before else i + 1, missing)
    return True


def fst_unused_beamdyn(tf: TextFile) -> bool:
    """v4 .fst whose CompElast is not 2: OpenFAST reads no BeamDyn file, so the BeamDyn names
    (BDBldFile(1-3)) become "unused" and the files are not copied.  v4 BeamDyn files are not
    upgraded (the IEA 22 MW's blade file lacks v5's modal-damping lines) and openfast-io would read
    them whatever CompElast says.  Applies to a v4 .fst only (one without ModCoupling): a v5 model
    passes unchanged."""
    if tf.has("ModCoupling"):
        return False
    i, comp = tf.int_value("CompElast", "which structural model the .fst uses")
    if comp == 2:
        return False
    changed = False
    for k in (1, 2, 3):
        j = tf.find(f"BDBldFile({k})")
        if j is None or _candidate(tf.value(j)).lower() in ("unused", "none"):
            continue
        line = tf.lines[j]
        start = len(line) - len(line.lstrip())
        end = start + len(line.split()[0])
        tf.lines[j] = line[:start] + '"unused"'.ljust(end - start) + line[end:]
        changed = True
    return changed


def fst_coupling(tf: TextFile) -> bool:
    """.fst: v5's module coupling (ModCoupling 1, loose, as v4) after DT, and the tight-coupling
    integrator's settings (RhoInf 0, ConvTol 1e-4, MaxConvIter 6; unused when loose) after NumCrctn."""
    changed = _insert_missing(tf, "DT", False, [
        ("1", "ModCoupling", "Module coupling method (switch) {1=loose; 2=tight with fixed Jacobian updates "
                             "(DT_UJac); 3=tight with automatic Jacobian updates}")])
    changed |= _insert_missing(tf, "NumCrctn", False, [
        ("0.0", "RhoInf", "Numerical damping parameter for tight coupling (-) [0.0 to 1.0]"),
        ("1e-4", "ConvTol", "Convergence iteration error tolerance for tight coupling (-)"),
        ("6", "MaxConvIter", "Maximum number of convergence iterations for tight coupling (-)")])
    return changed


def fst_rotors_and_soil(tf: TextFile) -> bool:
    """.fst: one rotor (NRotors 1 before CompElast, MirrorRotor F after MHK) and no soil model
    (CompSoil 0 after CompIce, SoilFile "unused" after IceFile)."""
    changed = _insert_missing(tf, "CompElast", True, [("1", "NRotors", "Number of rotors in turbine (-)")])
    changed |= _insert_missing(tf, "CompIce", False, [
        ("0", "CompSoil", "Compute soil-structural dynamics (switch) {0=None; 1=SoilDyn}")])
    changed |= _insert_missing(tf, "MHK", False, [
        ("F", "MirrorRotor", "Flag to reverse rotor rotation direction [1 to NRotors] {F=Normal, T=Mirror}")])
    changed |= _insert_missing(tf, "IceFile", False, [
        ('"unused"', "SoilFile", "Name of the file containing the SoilDyn input parameters (quoted string)")])
    return changed


def elastodyn_pitch_and_platform(tf: TextFile) -> bool:
    """ElastoDyn: no blade-pitch DOF (PitchDOF False after EdgeDOF; with it off the pitch inertias
    below are unused), the platform reference point at (0, 0) horizontally (PtfmRefxt, PtfmRefyt 0
    before PtfmRefzt), pitch bearing and blade pitch inertias 0 (PBrIner(1-3), BlPIner(1-3) after
    TipMass(3)) and no teeter inertia (HubIner_Teeter 0 after HubIner)."""
    changed = _insert_missing(tf, "EdgeDOF", False, [("False", "PitchDOF", "Blade pitch DOF (flag)")])
    changed |= _insert_missing(tf, "PtfmRefzt", True, [
        ("0", "PtfmRefxt", "Downwind distance to the platform reference point (meters)"),
        ("0", "PtfmRefyt", "Lateral distance to the platform reference point (meters)")])
    inertias = ([("0", f"PBrIner({k})", f"Pitch bearing inertia, blade {k} (kg m^2)") for k in (1, 2, 3)]
                + [("0", f"BlPIner({k})", f"Blade pitch inertia, blade {k} (kg m^2)") for k in (1, 2, 3)])
    changed |= _insert_missing(tf, "TipMass(3)", False, inertias)
    changed |= _insert_missing(tf, "HubIner", False, [
        ("0", "HubIner_Teeter", "Hub inertia about teeter axis (2 blades) (kg m^2)")])
    return changed


def _append_nodal_section(tf: TextFile, header: str, blades_out: tuple[str, str], nodes: tuple[str, str],
                          end: str) -> bool:
    """After the output list's END: a nodal-output section with no blade output and no channels."""
    if tf.has("BldNd_BladesOut"):
        return False
    outlist = tf.require("OutList", "the nodal-output section goes after its END line")
    end_index = tf.end_of_outlist(outlist)
    tf.insert_lines(end_index + 1, [header, v5_line(*blades_out, "Blades whose nodes are output (-)"),
                                    v5_line(*nodes, "Blade nodes on each blade (-)"),
                                    v5_line("", "OutList", "Nodal output channels (none)"), end])
    return True


def elastodyn_nodal_outputs(tf: TextFile) -> bool:
    """ElastoDyn: an empty nodal-output section after the output list (BldNd_BladesOut 0)."""
    return _append_nodal_section(
        tf, "---------------------- NODE OUTPUTS --------------------------------------------",
        ("0", "BldNd_BladesOut"), ("99", "BldNd_BlOutNd"),
        "END of input file (the word \"END\" must appear in the first 3 columns of this last OutList line)")


def _table(tf: TextFile, count_key: str, first_column: str, purpose: str) -> tuple[int, int]:
    """(index of the header line, number of rows) of the table that follows key ``count_key`` and
    whose header starts with ``first_column``."""
    i, rows = tf.int_value(count_key, purpose)
    for j in range(i + 1, len(tf.lines)):
        words = tf.lines[j].split()
        if words and words[0].lower() == first_column.lower():
            if j + 2 + rows > len(tf.lines):
                raise UpgradeError(f"{tf.path}: line {j + 1}: the table after {count_key} has fewer than {rows} rows")
            return j, rows
    raise UpgradeError(f"{tf.path}: line {i + 2}: no table header starting {first_column} after {count_key} "
                       f"({purpose})")


def _drop_column(line: str, index: int) -> str:
    """``line`` without its ``index``-th word (and the blanks before it), other spacing kept."""
    spans = [m.span() for m in re.finditer(r"\S+", line)]
    start = spans[index - 1][1] if index > 0 else spans[index][0]
    end = spans[index][1] if index > 0 else spans[index + 1][0] if len(spans) > 1 else spans[index][1]
    return line[:start] + line[end:]


def elastodyn_blade_pitch_axis(tf: TextFile) -> bool:
    """ElastoDyn blade: v5's distributed properties have no PitchAxis column (v4's second); drop it
    from the header, the units and every row."""
    header, rows = _table(tf, "NBlInpSt", "BlFract", "the distributed blade properties")
    names = [w.lower() for w in tf.lines[header].split()]
    if "pitchaxis" not in names:
        return False
    col = names.index("pitchaxis")
    for j in range(header, header + 2 + rows):
        if len(tf.lines[j].split()) < len(names):
            raise UpgradeError(f"{tf.path}: line {j + 1}: {len(tf.lines[j].split())} columns where the "
                               f"header has {len(names)}")
        tf.lines[j] = _drop_column(tf.lines[j], col)
    return True


def servodyn_pitch_actuator(tf: TextFile) -> bool:
    """ServoDyn: no pitch actuator model (PitNeut(1-3), PitSpr(1-3), PitDamp(1-3) 0, after TPCOn)."""
    entries = ([("0", f"PitNeut({k})", f"Blade {k} neutral pitch position (deg)") for k in (1, 2, 3)]
               + [("0", f"PitSpr({k})", f"Blade {k} pitch spring constant (N-m/rad)") for k in (1, 2, 3)]
               + [("0", f"PitDamp({k})", f"Blade {k} pitch damping constant (N-m/(rad/s))") for k in (1, 2, 3)])
    return _insert_missing(tf, "TPCOn", False, entries)


def aerodyn_buoyancy(tf: TextFile) -> bool:
    """AeroDyn: v5 has no Buoyancy switch (it follows MHK in the .fst); remove the line, which must
    be False (a wind turbine's)."""
    i = tf.find("Buoyancy")
    if i is None:
        return False
    value = tf.value(i).strip('"').lower()
    if value not in ("false", "f"):
        raise UpgradeError(f"{tf.path}: line {i + 1}: key Buoyancy is {tf.value(i)}: v5 computes buoyancy only "
                           "for MHK turbines (MHK in the .fst); this upgrade handles Buoyancy False only")
    del tf.lines[i]
    return True


def aerodyn_tower_columns(tf: TextFile) -> bool:
    """AeroDyn: the tower table gets v5's TwrCp and TwrCa columns (0; used by MHK turbines only)."""
    header, rows = _table(tf, "NumTwrNds", "TwrElev", "the tower table")
    names = [w.lower() for w in tf.lines[header].split("!")[0].split()]
    if "twrcp" in names:
        return False
    if names[-1] != "twrcb":
        raise UpgradeError(f"{tf.path}: line {header + 1}: the tower table's last column is {names[-1]}, "
                           "not TwrCb: not a v4 tower table")
    nl = tf.newline

    def widen(line: str, extra: str) -> str:
        body = line.rstrip("\r\n")
        note = ""
        if "!" in body:
            body, note = body.split("!", 1)
            note = " !" + note
        return body.rstrip() + extra + note + nl

    tf.lines[header] = widen(tf.lines[header], "          TwrCp          TwrCa")
    tf.lines[header + 1] = widen(tf.lines[header + 1], "            (-)            (-)")
    for j in range(header + 2, header + 2 + rows):
        if len(tf.lines[j].split()) != len(names):
            raise UpgradeError(f"{tf.path}: line {j + 1}: {len(tf.lines[j].split())} columns where the tower "
                               f"table has {len(names)}")
        tf.lines[j] = widen(tf.lines[j], "  0.000000000000000e+00  0.000000000000000e+00")
    return True


def aerodyn_nodal_outputs(tf: TextFile) -> bool:
    """AeroDyn: an empty nodal-output section after the output list (BldNd_BladesOut 0)."""
    return _append_nodal_section(
        tf, "====== Outputs for all blade stations (same ending as above for B1N1.... "
            "=========================== [optional section]",
        ("0", "BldNd_BladesOut"), ('"All"', "BldNd_BlOutNd"),
        "END (the word \"END\" must appear in the first 3 columns of this last OutList line in the optional "
        "nodal output section)")


def hydrodyn_added_dofs_and_hydrostatics(tf: TextFile) -> bool:
    """HydroDyn: no additional generalised DOFs (NAddDOF 0 for each of the NBody bodies, after
    PtfmCOByt) and hydrostatics up to the instantaneous free surface (HstMod 1, after AMMod)."""
    changed = False
    if not tf.has("NAddDOF"):
        _, bodies = tf.int_value("NBody", "NAddDOF takes one value per body")
        if bodies < 1:
            raise UpgradeError(f"{tf.path}: key NBody is {bodies}; at least 1 body expected")
        changed |= _insert_missing(tf, "PtfmCOByt", False, [
            (", ".join(["0"] * bodies), "NAddDOF", "Number of additional generalized DOF of each body (-) "
                                                   "[1 to NBody]")])
    changed |= _insert_missing(tf, "AMMod", False, [
        ("1", "HstMod", "Method of computing hydrostatic loads (0: up to the still water level; "
                        "1: up to the instantaneous free surface)")])
    return changed


def seastate_current_model(tf: TextFile) -> bool:
    """SeaState: waves and current not coupled (WvCrntMod 0, after WaveStMod)."""
    return _insert_missing(tf, "WaveStMod", False, [
        ("0", "WvCrntMod", "Combined wave-current modeling option (switch) {0: simple superposition}")])


#: the v5 changes, in the order applied, by file kind (the key that names the file)
STEPS: tuple[Step, ...] = (
    Step("fst", "fst_unused_beamdyn", fst_unused_beamdyn),
    Step("fst", "fst_coupling", fst_coupling),
    Step("fst", "fst_rotors_and_soil", fst_rotors_and_soil),
    Step("elastodyn", "elastodyn_pitch_and_platform", elastodyn_pitch_and_platform),
    Step("elastodyn", "elastodyn_nodal_outputs", elastodyn_nodal_outputs),
    Step("elastodyn_blade", "elastodyn_blade_pitch_axis", elastodyn_blade_pitch_axis),
    Step("servodyn", "servodyn_pitch_actuator", servodyn_pitch_actuator),
    Step("aerodyn", "aerodyn_buoyancy", aerodyn_buoyancy),
    Step("aerodyn", "aerodyn_tower_columns", aerodyn_tower_columns),
    Step("aerodyn", "aerodyn_nodal_outputs", aerodyn_nodal_outputs),
    Step("hydrodyn", "hydrodyn_added_dofs_and_hydrostatics", hydrodyn_added_dofs_and_hydrostatics),
    Step("seastate", "seastate_current_model", seastate_current_model),
)


def set_member_division(tf: TextFile, size: float) -> bool:
    """HydroDyn: every strip-theory member divided every ``size`` metres (the MDivSize column of the
    member table), each value written in place of the old one."""
    if not (size > 0.0 and math.isfinite(size)):
        raise UpgradeError(f"member division must be a positive number of metres, found {size!r}")
    header, rows = _table(tf, "NMembers", "MemberID", "the member table")
    names = [w.lower() for w in tf.lines[header].split("!")[0].split()]
    if "mdivsize" not in names:
        raise UpgradeError(f"{tf.path}: line {header + 1}: the member table has no MDivSize column")
    col = names.index("mdivsize")
    text = repr(float(size))
    changed = False
    for j in range(header + 2, header + 2 + rows):
        spans = [m.span() for m in re.finditer(r"\S+", tf.lines[j])]
        if len(spans) <= col:
            raise UpgradeError(f"{tf.path}: line {j + 1}: member row has {len(spans)} columns, MDivSize is "
                               f"column {col + 1}")
        a, b = spans[col]
        old = tf.lines[j][a:b]
        try:
            float(old)
        except ValueError:
            raise UpgradeError(f"{tf.path}: line {j + 1}: MDivSize {old!r} is not a number") from None
        if float(old) == size:
            continue
        new = text.rjust(b - a)
        line = tf.lines[j]
        extra = len(new) - (b - a)
        if extra > 0:  # a longer number takes blanks after it, keeping one
            blanks = len(line[b:]) - len(line[b:].lstrip(" "))
            b += min(extra, max(blanks - 1, 0))
        tf.lines[j] = line[:a] + new + line[b:]
        changed = True
    return changed


def aerodyn_blade_to_v5(source: Path, dest: Path) -> bool:
    """AeroDyn blade: v5's 16-column table, read and written with openfast-io (which reads the v4
    7-column table correctly and writes the new columns as 0); False (nothing written) when the
    file already has more than the 7 v4 columns."""
    tf = TextFile.read(source)
    header, _ = _table(tf, "NumBlNds", "BlSpn", "the blade table")
    if len(tf.lines[header].split()) > 7:
        return False
    from .deck import _openfast_io
    reader_cls, writer_cls = _openfast_io()
    reader = reader_cls()
    try:
        reader.read_AeroDynBlade(str(source), 0)
    except (ValueError, IndexError) as e:
        raise UpgradeError(f"{source}: openfast-io could not read the blade table: {type(e).__name__}: {e}") from None
    writer = writer_cls()
    writer.FAST_runDirectory = str(dest.parent)
    writer.fst_vt = {"AeroDyn": {"ADBlFile1": dest.name}, "AeroDynBlade": reader.fst_vt["AeroDynBlade"][0]}
    writer.write_AeroDynBlade()
    return True


# ------------------------------------------------------------ file references
#: keys that name a module's input file, and the kind of file they name
FILE_KINDS: dict[str, str] = {
    "edfile": "elastodyn", "aerofile": "aerodyn", "servofile": "servodyn", "hydrofile": "hydrodyn",
    "seastfile": "seastate", "bldfile1": "elastodyn_blade", "bldfile2": "elastodyn_blade",
    "bldfile3": "elastodyn_blade", "bldfile(1)": "elastodyn_blade", "bldfile(2)": "elastodyn_blade",
    "bldfile(3)": "elastodyn_blade", "adblfile(1)": "aerodyn_blade", "adblfile(2)": "aerodyn_blade",
    "adblfile(3)": "aerodyn_blade",
}
#: files named in a deck that are not copied (the controller's library: it is set per run)
NOT_COPIED_SUFFIXES = (".so", ".dll", ".dylib")
#: files scanned for further references (text input files, not data)
SCANNED_MAX_BYTES = 1_000_000


def _candidate(word: str) -> str:
    return word.lstrip("@").strip('"').strip("'")


def references(fst: Path, fst_text: TextFile | None = None) -> dict[Path, str]:
    """Every file the model at ``fst`` names by a relative path, found by following the first word
    of each line (quoted or not, ``@`` for airfoil shapes) from the .fst through the files it names,
    with WAMIT's root names (HydroDyn ``PotFile``) expanded to their files: {absolute path: kind},
    kind "fst", a :data:`FILE_KINDS` value or "" (copied unchanged).  ``fst_text``: the .fst's
    lines to follow instead of the file's (the upgraded .fst)."""
    fst = Path(fst).resolve()
    found: dict[Path, str] = {fst: "fst"}
    queue = [fst]
    while queue:
        path = queue.pop()
        if path.stat().st_size > SCANNED_MAX_BYTES:
            continue
        lines = fst_text.lines if fst_text is not None and path == fst else TextFile.read(path).lines
        for line in lines:
            words = line.split()
            if not words:
                continue
            name = _candidate(words[0])
            if not name or name.lower() in ("none", "unused", "default") or os.path.isabs(name):
                continue
            target = (path.parent / name)
            key = (line_key(line) or "").lower()
            targets: list[Path] = []
            if target.is_file():
                targets = [target]
            elif key == "potfile" and target.parent.is_dir():
                targets = sorted(p for p in target.parent.glob(target.name + ".*") if p.is_file())
            for t in targets:
                t = t.resolve()
                if t.suffix.lower() in NOT_COPIED_SUFFIXES or t in found:
                    continue
                found[t] = FILE_KINDS.get(key, "")
                if key != "potfile":
                    queue.append(t)
    return found


# --------------------------------------------------------------------- deck
@dataclass(frozen=True)
class UpgradeReport:
    """What :func:`upgrade_deck` did: the upgraded .fst, and per copied file (relative to the
    destination) the steps that changed it."""

    fst: Path
    changes: dict[str, list[str]]


def upgrade_files(src_fst: Path, dest_dir: Path, member_division: float | None = None) -> UpgradeReport:
    """Copy and upgrade into the existing, empty folder ``dest_dir`` (no temporary folder, no
    verification: :func:`upgrade_deck` is the public entry)."""
    src_fst = Path(src_fst).resolve()
    fst_text = TextFile.read(src_fst)
    fst_changes = [s.name for s in STEPS if s.kind == "fst" and s.apply(fst_text)]
    refs = references(src_fst, fst_text)
    root = Path(os.path.commonpath([p.parent for p in refs]))
    changes: dict[str, list[str]] = {}
    for path, kind in refs.items():
        rel = path.relative_to(root)
        dest = dest_dir / rel
        dest.parent.mkdir(parents=True, exist_ok=True)
        applied: list[str] = []
        if kind == "fst":
            applied = fst_changes
            if applied:
                fst_text.write(dest)
        elif kind == "aerodyn_blade":
            if aerodyn_blade_to_v5(path, dest):
                applied.append("aerodyn_blade_to_v5")
        elif kind:
            tf = TextFile.read(path)
            applied = [s.name for s in STEPS if s.kind == kind and s.apply(tf)]
            if kind == "hydrodyn" and member_division is not None and set_member_division(tf, member_division):
                applied.append(f"member_division {member_division:g} m")
            if applied:
                tf.write(dest)
        if not applied:
            shutil.copy2(path, dest)
        changes[str(rel)] = applied
    return UpgradeReport(dest_dir / src_fst.relative_to(root), changes)


def upgrade_deck(src_fst: str | os.PathLike, dest_dir: str | os.PathLike,
                 member_division: float | None = None) -> Path:
    """Copy the OpenFAST model ``src_fst`` (v4 or v5) with every file it names into ``dest_dir`` (which
    must not exist or be empty), upgraded to v5 (:data:`STEPS`), with HydroDyn's members divided every
    ``member_division`` metres when given; returns the upgraded .fst.  The model keeps its layout
    relative to the common folder of its files (``dest_dir/IEA-22-280-RWT-Semi/...`` beside
    ``dest_dir/IEA-22-280-RWT/``) and is read back with openfast-io before it is moved into place."""
    return upgrade_deck_report(src_fst, dest_dir, member_division).fst


def upgrade_deck_report(src_fst: str | os.PathLike, dest_dir: str | os.PathLike,
                        member_division: float | None = None) -> UpgradeReport:
    """:func:`upgrade_deck` returning the :class:`UpgradeReport`."""
    src_fst = Path(src_fst)
    if not src_fst.is_file():
        raise UpgradeError(f"{src_fst}: the OpenFAST model does not exist")
    if member_division is not None and not (member_division > 0.0 and math.isfinite(member_division)):
        raise UpgradeError(f"member division must be a positive number of metres, found {member_division!r}")
    dest_dir = Path(dest_dir).resolve()
    if dest_dir.exists() and (not dest_dir.is_dir() or any(dest_dir.iterdir())):
        raise UpgradeError(f"{dest_dir}: the destination exists and is not an empty folder")
    dest_dir.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{dest_dir.name}.", dir=dest_dir.parent))
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o777 & ~umask)  # mkdtemp's folder is private; the result is an ordinary folder
    try:
        report = upgrade_files(src_fst, tmp, member_division)
        from .deck import Deck, DeckError
        try:
            Deck.read(report.fst)
        except DeckError as e:
            raise UpgradeError(f"the upgraded model is not readable as v5: {e}") from None
        if dest_dir.exists():
            dest_dir.rmdir()
        os.rename(tmp, dest_dir)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return UpgradeReport(dest_dir / report.fst.relative_to(tmp), report.changes)


# ------------------------------------------------------------------ command
def cli_upgrade(args: argparse.Namespace) -> int:
    """``discon-py upgrade MODEL.fst -o DIR [--member-division M]``: exit 0, or 2 with the error."""
    from .deck import DeckError
    try:
        report = upgrade_deck_report(args.model, args.output, args.member_division)
    except (UpgradeError, DeckError, OSError) as e:
        print(f"discon-py upgrade: error: {e}", file=sys.stderr)
        return 2
    for rel, applied in sorted(report.changes.items()):
        if applied:
            print(f"  {rel}: {', '.join(applied)}")
    unchanged = sum(1 for a in report.changes.values() if not a)
    print(f"  {unchanged} file(s) copied unchanged")
    print(f"wrote {report.fst}")
    return 0
