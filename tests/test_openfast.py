"""The OpenFAST runner (discon_py.openfast).

Pure tests (discovery errors, deck rewriting on a copied model, output and
log reading of small generated files, the error extraction, TurbSim inputs,
initial conditions, the command line) always run where their inputs exist.
Tests that fly OpenFAST skip, with the reason, when no OpenFAST executable is
found ($OPENFAST or ``openfast`` on PATH); tests that need the IEA 15 MW
VolturnUS-S model skip when neither the installed ``rosco`` package nor a
downloaded ROSCO 2.10.6 wheel provides it.  Under ``DISCON_PY_REQUIRE``
(conftest.missing, docs/explanation/reliability.md) a tool it names fails the test instead.  The OpenFAST tests share one
20 s steady comparison (discon_py and ROSCO, about 70 s) and one model that
OpenFAST rejects at once.
"""
from __future__ import annotations

import hashlib
import json
import math
import os
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from conftest import missing, openfast_executable, require_openfast_io, turbsim_executable
from openfast_reference import check as check_reference, speed_figures

from discon_py.openfast import discovery
from discon_py.openfast.run import OpenFASTError, first_error
from discon_py.params.parameter_file import load

ROOT = Path(__file__).resolve().parents[1]
PARAMS = ROOT / "params" / "iea15mw_volturnus.yaml"
ROSCO_VERSION = "2.10.6"
WHEEL_CACHE = Path(os.environ.get("DISCON_PY_ROSCO_WHEEL_CACHE", Path.home() / ".cache" / "discon_py" / "rosco"))


# ----------------------------------------------------------------- fixtures
def _model_from_wheel() -> Path:
    """The model from a ROSCO wheel downloaded (pip download --no-deps) into the cache and unzipped."""
    from discon_py.openfast import rosco_files
    root = WHEEL_CACHE / f"rosco-{ROSCO_VERSION}"
    try:
        return rosco_files.umaine_semi_model(root)
    except rosco_files.RoscoNotFound:
        pass
    WHEEL_CACHE.mkdir(parents=True, exist_ok=True)
    subprocess.run([sys.executable, "-m", "pip", "download", "-q", "--no-deps", f"rosco=={ROSCO_VERSION}",
                    "-d", str(WHEEL_CACHE)], check=True, capture_output=True, timeout=300)
    wheel = next(WHEEL_CACHE.glob(f"rosco-{ROSCO_VERSION}-*.whl"))
    with zipfile.ZipFile(wheel) as z:
        z.extractall(root)
    return rosco_files.umaine_semi_model(root)


@pytest.fixture(scope="session")
def umaine_model() -> Path:
    """The IEA-15-240-RWT-UMaineSemi .fst: the installed rosco package's, else a downloaded wheel's."""
    require_openfast_io()
    from discon_py.openfast import rosco_files
    try:
        return rosco_files.umaine_semi_model()
    except rosco_files.RoscoNotFound:
        pass
    try:
        return _model_from_wheel()
    except (OSError, subprocess.SubprocessError, StopIteration, rosco_files.RoscoNotFound) as e:
        missing("rosco", f"the ROSCO {ROSCO_VERSION} wheel's IEA-15-240-RWT-UMaineSemi model is not available ({e})")


@pytest.fixture(scope="session")
def openfast_exe() -> Path:
    return openfast_executable()


def _tree_digest(folder: Path) -> str:
    h = hashlib.sha1()
    for p in sorted(folder.rglob("*")):
        if p.is_file():
            h.update(str(p.relative_to(folder)).encode())
            h.update(p.read_bytes())
    return h.hexdigest()


@pytest.fixture(scope="session")
def copied_model(umaine_model, tmp_path_factory) -> Path:
    """A copy of the model and its shared sibling folder (without the large linearisation files)."""
    src = umaine_model.parents[1]
    dst = tmp_path_factory.mktemp("model") / src.name
    for sub in ("IEA-15-240-RWT", umaine_model.parent.name):
        shutil.copytree(src / sub, dst / sub, ignore=shutil.ignore_patterns("linearizations"))
    return dst / umaine_model.parent.name / umaine_model.name


# ----------------------------------------------------------------- discovery
def test_discovery_names_the_variable_when_missing(monkeypatch, tmp_path):
    monkeypatch.delenv("OPENFAST", raising=False)
    monkeypatch.delenv("TURBSIM", raising=False)
    monkeypatch.setenv("PATH", str(tmp_path))
    with pytest.raises(discovery.ExecutableNotFound, match=r"set \$OPENFAST .* put openfast on PATH"):
        discovery.find_openfast()
    with pytest.raises(discovery.ExecutableNotFound, match=r"set \$TURBSIM .* put turbsim on PATH"):
        discovery.find_turbsim()
    monkeypatch.setenv("OPENFAST", str(tmp_path / "nope"))
    with pytest.raises(discovery.ExecutableNotFound, match=r"\$OPENFAST is .*nope.*not an executable"):
        discovery.find_openfast()


def test_discovery_prefers_the_variable_then_path(monkeypatch, tmp_path):
    bindir = tmp_path / "bin"
    bindir.mkdir()
    for name in ("openfast", "turbsim"):
        exe = bindir / name
        exe.write_text("#!/bin/sh\n")
        exe.chmod(0o755)
    other = tmp_path / "my-openfast"
    other.write_text("#!/bin/sh\n")
    other.chmod(0o755)
    monkeypatch.setenv("PATH", str(bindir))
    monkeypatch.delenv("TURBSIM", raising=False)
    monkeypatch.setenv("OPENFAST", str(other))
    assert discovery.find_openfast() == other.resolve()
    assert discovery.find_turbsim() == (bindir / "turbsim").resolve()
    monkeypatch.delenv("OPENFAST")
    assert discovery.find_openfast() == (bindir / "openfast").resolve()


def test_command_without_openfast_exits_2_naming_the_variable(monkeypatch, tmp_path, capsys):
    from discon_py.cli import main
    monkeypatch.delenv("OPENFAST", raising=False)
    monkeypatch.setenv("PATH", str(tmp_path))
    code = main(["openfast", str(tmp_path / "m.fst"), str(PARAMS), "--steady", "14", "-o", str(tmp_path / "o")])
    assert code == 2
    assert "OpenFAST not found: set $OPENFAST" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()


def test_command_help_reaches_the_subcommand(capsys):
    from discon_py.cli import main
    with pytest.raises(SystemExit) as e:
        main(["openfast", "--help"])
    assert e.value.code == 0
    out = capsys.readouterr().out
    assert "--compare" in out and "--wind-file" in out and "--rosco" in out


# ----------------------------------------------------------------- errors
HYDRODYN_FAILURE = """
 FAST_Solution:FAST_UpdateStates:Solver_Step:FAST_CalcOutput:AD_CalcOutput:RotCalcOutput:BEMT_CalcO
 utput(node 5, blade 3):UA_CalcOutput:UA_BlendSteady:Temporarily turning off UA due to high angle
 of attack or low relative velocity. This warning will not be repeated though the condition may
 persist.

  Running HydroDyn.

 FAST_InitializeAll:HydroDyn_Init:ProcessComFile:ScanComFile:OpenFInpFile:The input file,
 "./missing_HydroDyn.dat", was not found.

 OpenFAST encountered an error during module initialization.
  Simulation error level: FATAL ERROR

  Aborting OpenFAST.
"""


def test_first_error_is_the_paragraph_before_the_failure_not_a_warning():
    msg = first_error(HYDRODYN_FAILURE)
    assert msg.startswith("FAST_InitializeAll:HydroDyn_Init:")
    assert msg.endswith('"./missing_HydroDyn.dat", was not found.')
    assert first_error("Time: 1 of 2 seconds.\r garbage\n\n ERROR: bad thing\n") == "ERROR: bad thing"


# ----------------------------------------------------------------- output
def _write_text_output(path: Path, names, units, rows) -> None:
    lines = ["", "", "Predictions were generated on 17-Dec-2026", "", " a generated test file", "",
             "\t".join(names), "\t".join(f"({u})" for u in units)]
    lines += ["\t".join(f"{x:.6E}" for x in row) for row in rows]
    path.write_text("\n".join(lines) + "\n")


def test_read_text_output_with_units_and_si(tmp_path):
    require_openfast_io()
    from discon_py.openfast.output import read_output, to_time_series
    from discon_py.sim.metrics import case_metrics

    t = np.arange(0.0, 10.0001, 0.5)
    names = ["Time", "Wind1VelX", "GenSpeed", "RotSpeed", "BldPitch1", "GenTq", "GenPwr", "PtfmPitch",
             "PtfmRVyt", "TwrBsMyt"]
    units = ["s", "m/s", "rpm", "rpm", "deg", "kN-m", "kW", "deg", "deg/s", "kN-m"]
    rows = np.column_stack([t, 14 + 0 * t, 7.56 + 0.1 * np.sin(t), 7.56 + 0 * t, 10 + t, 19786.8 + 0 * t,
                            15000 + 0 * t, 2.6 + 0 * t, 0 * t, 1e5 + 1e3 * np.sin(t)])
    path = tmp_path / "small.out"
    _write_text_output(path, names, units, rows)
    out = read_output(path)
    assert out.names == tuple(names) and len(out) == t.size
    assert out.units["GenSpeed"] == "rpm" and out.si_unit("GenSpeed") == "rad/s"
    np.testing.assert_allclose(out["BldPitch1"], 10 + t, rtol=1e-6)
    np.testing.assert_allclose(out.si("BldPitch1"), np.radians(10 + t), rtol=1e-6)
    np.testing.assert_allclose(out.si("GenTq"), 19786.8e3, rtol=1e-6)
    assert out.si_unit("TwrBsMyt") == "N m"
    ts = to_time_series(out)
    m = case_metrics(ts, 7.56 * 2 * math.pi / 60, discard=2.0)
    assert m["power_mean"] == pytest.approx(15e6, rel=1e-6)
    assert m["platform_pitch_mean"] == pytest.approx(math.radians(2.6), rel=1e-6)
    assert m["pitch_travel"] == pytest.approx(math.radians(8.0), rel=1e-5)
    assert m["wind_mean"] == pytest.approx(14.0)
    assert m["fault_steps"] == 0.0 and m["ballast_effort"] == 0.0
    assert math.isnan(ts["thrust"][0])  # not in this file


def test_read_library_log(tmp_path):
    from discon_py.openfast.output import read_library_log
    path = tmp_path / "x.discon_py.tsv"
    path.write_text("time\tpitch_command\tfault\ns\trad\t-\n0\t0.1\t0\n0.025\t0.2\t-1\n")
    log = read_library_log(path)
    np.testing.assert_array_equal(log["pitch_command"], [0.1, 0.2])
    assert log.units["pitch_command"] == "rad" and len(log) == 2
    np.testing.assert_array_equal(log.time, [0.0, 0.025])


# ----------------------------------------------------------------- TurbSim
def test_turbsim_input_round_trips_through_openfast_io(tmp_path):
    require_openfast_io()
    from openfast_io.turbsim_util import TurbsimReader

    from discon_py.openfast.turbsim import ANALYSIS_MARGIN, TurbulenceSpec, write_input

    spec = TurbulenceSpec.for_rotor(14.0, 7, "b", hub_height=150.0, rotor_diameter=241.94, duration=400.0)
    assert spec.grid_size == 280.0 and spec.turbulence_class == "B"
    path = write_input(spec, tmp_path / "ts.inp")
    r = TurbsimReader()
    r.read_input_file(str(path))
    assert int(r.RandSeed1) == 7
    assert int(r.NumGrid_Z) == int(r.NumGrid_Y) == 15
    assert float(r.AnalysisTime) == 400.0 + ANALYSIS_MARGIN and float(r.UsableTime) == 400.0
    assert float(r.HubHt) == 150.0 and float(r.GridWidth) == 280.0 and float(r.URef) == 14.0
    assert r.TurbModel.strip('"') == "IECKAI" and r.IEC_WindType.strip('"') == "NTM"
    assert r.IECturbc.strip('"') == "B" and float(r.PLExp) == 0.14


# ----------------------------------------------------------- initial conditions
def test_initial_conditions_near_the_measured_operating_point(umaine_model):
    from discon_py.openfast.initial_conditions import RPM, for_case
    from discon_py.params.parameter_file import load

    ic = for_case(umaine_model, 14.0, load(PARAMS))
    assert math.degrees(ic.blade_pitch) == pytest.approx(9.7, abs=0.5)  # tuning operating point vs OpenFAST
    assert ic.rotor_speed / RPM == pytest.approx(7.56, abs=0.01)
    assert math.degrees(ic.platform_pitch) == pytest.approx(2.6) and ic.platform_surge == pytest.approx(15.0)
    rosco = for_case(umaine_model, 20.0, None)
    assert math.degrees(rosco.blade_pitch) == pytest.approx(17.5) and rosco.platform_surge == pytest.approx(11.7)
    assert for_case(umaine_model, None, None).blade_pitch is None  # a wind file of unknown mean


# ----------------------------------------------------------------- the deck
def test_deck_rewrites_a_copy_and_leaves_the_model_alone(copied_model, tmp_path):
    from discon_py.openfast.controllers import ControllerSetup
    from discon_py.openfast.deck import Deck, DeckError
    from discon_py.openfast.initial_conditions import InitialConditions

    model_tree = copied_model.parents[1]
    before = _tree_digest(model_tree)
    lib, infile = tmp_path / "libfake.so", tmp_path / "controller.yaml"
    setup = ControllerSetup("discon_py", lib, infile, 0.79, infile)
    deck = Deck.read(copied_model)
    assert deck.hub_height == 150.0 and deck.rotor_diameter == pytest.approx(241.94)
    for channel in ("B1WvsF1xi", "B1WvsM1yi"):
        deck.fst_vt["outlist"]["HydroDyn"][channel] = False  # a model that does not output them
    deck.configure(setup, 123.0, InitialConditions(math.radians(9.7), 7.56 * 2 * math.pi / 60,
                                                   math.radians(2.6), 15.0))
    deck.set_steady_wind(14.0)
    with pytest.raises(DeckError, match="model's own folder"):
        deck.write(copied_model.parent, "case")
    fst = deck.write(tmp_path / "case", "case")
    assert _tree_digest(model_tree) == before

    back = Deck.read(fst).fst_vt
    assert back["Fst"]["TMax"] == 123.0 and back["Fst"]["OutFileFmt"] == 2
    sd = back["ServoDyn"]
    assert Path(sd["DLL_FileName"]) == lib and Path(sd["DLL_InFile"]) == infile
    assert sd["PCMode"] == 5 and sd["VSContrl"] == 5
    assert back["ElastoDyn"]["BldNd_BladesOut"] == 0 and back["AeroDyn"]["BldNd_BladesOut"] == 0
    assert back["ElastoDyn"]["BlPitch1"] == pytest.approx(9.7) and back["ElastoDyn"]["PtfmSurge"] == 15.0
    assert back["ElastoDyn"]["RotSpeed"] == pytest.approx(7.56) and back["ElastoDyn"]["PtfmPitch"] == pytest.approx(2.6)
    assert back["InflowWind"]["WindType"] == 1 and back["InflowWind"]["HWindSpeed"] == 14.0
    moordyn = back["outlist"]["MoorDyn"]
    assert not any(moordyn.get(k) for k in ("fx", "fy", "fz")) and moordyn.get("FairTen1")
    for module, channel in (("ElastoDyn", "TwrBsMyt"), ("ServoDyn", "GenTq"), ("InflowWind", "Wind1VelX"),
                            ("SeaState", "Wave1Elev"), ("HydroDyn", "B1WvsF1xi"), ("HydroDyn", "B1WvsM1yi")):
        assert back["outlist"][module][channel], channel
    # every file the case reads is in the case folder or an absolute path to a read-only input
    shared = [p for p in fst.parent.iterdir() if p.suffix == ".dat"]
    assert any("InflowWind" in p.name for p in shared) and (fst.parent / "Airfoils").is_dir()
    assert Path(back["HydroDyn"]["PotFile"][0]).is_absolute()


def test_wind_files_set_the_inflow_type(copied_model, tmp_path):
    from discon_py.openfast.deck import Deck, DeckError
    deck = Deck.read(copied_model)
    bts, uni = tmp_path / "w.bts", tmp_path / "w.wnd"
    bts.write_bytes(b"")
    uni.write_text("! uniform\n0 14 0 0 0 0 0 0\n")
    deck.set_wind_file(bts)
    assert deck.fst_vt["InflowWind"]["WindType"] == 3 and deck.fst_vt["InflowWind"]["FileName_BTS"] == str(bts)
    deck.set_wind_file(uni)
    assert deck.fst_vt["InflowWind"]["WindType"] == 2 and deck.fst_vt["InflowWind"]["FileName_Uni"] == str(uni)
    with pytest.raises(DeckError, match="does not exist"):
        deck.set_wind_file(tmp_path / "none.bts")


# ------------------------------------------------------------ flying OpenFAST
STEADY_TMAX, STEADY_TRANSIENT = 20.0, 5.0


@pytest.fixture(scope="module")
def steady_compare(umaine_model, openfast_exe, library, tmp_path_factory):
    """discon_py (shipped IEA 15 MW file, library log on) and ROSCO at a steady 14 m/s for 20 s."""
    from discon_py.cli import main
    out = tmp_path_factory.mktemp("compare")
    before = _tree_digest(umaine_model.parent)
    code = main(["openfast", str(umaine_model), str(PARAMS), "--compare", "--steady", "14", "--log",
                 "--tmax", str(STEADY_TMAX), "--transient", str(STEADY_TRANSIENT), "--no-progress", "-o", str(out)])
    assert code == 0
    assert _tree_digest(umaine_model.parent) == before  # the user's model is never written to
    return out


def test_openfast_received_the_library_commands(steady_compare):
    from discon_py.openfast.output import read_library_log, read_output
    from discon_py.params.parameter_file import load

    case = steady_compare / "discon_py"
    out = read_output(case / "discon_py.outb")
    log = read_library_log(case / "discon_py.discon_py.tsv")
    dt = float(json.loads((case / "metrics.json").read_text())["case"]["dt"])
    assert out.time[-1] == pytest.approx(STEADY_TMAX)
    # one library call per OpenFAST step; row k of both is t = k dt (the log's time is float32)
    rows = np.rint(log.time / dt).astype(int)
    np.testing.assert_array_equal(rows, np.arange(len(out)))
    pitch, torque = out.si("BldPitch1"), out.si("GenTq")
    ps = load(PARAMS)
    rated = ps["rated_generator_torque"]
    # OpenFAST applied exactly what the library commanded (float32 avrSWAP records)
    np.testing.assert_allclose(pitch, log["pitch_command"], rtol=0, atol=1e-6)
    np.testing.assert_allclose(torque, log["torque_command"], rtol=0, atol=1e-6 * rated)
    # and the library saw OpenFAST's speed: with InterpOrder 2, ServoDyn calls the library with its
    # inputs extrapolated quadratically from the three previous steps' outputs (measured behaviour)
    y = out.si("GenSpeed")
    np.testing.assert_allclose(log["generator_speed"][3:], 3 * y[2:-1] - 3 * y[1:-2] + y[:-3], rtol=1e-5)
    assert np.all((pitch >= ps["pitch_min"] - 1e-6) & (pitch <= ps["pitch_max"] + 1e-6))
    assert np.all(torque <= ps["torque_max_ratio"] * rated * (1 + 1e-6))
    assert np.count_nonzero(log["fault"]) == 0
    # steady 14 m/s, started near the operating point: on rated speed, pitch near its steady value
    kept = out.time >= STEADY_TRANSIENT
    rated = ps["rated_rotor_speed"] * ps["gearbox_ratio"]
    assert np.mean(out.si("GenSpeed")[kept]) == pytest.approx(rated, rel=0.02)
    assert math.degrees(np.mean(pitch[kept])) == pytest.approx(9.7, abs=1.5)
    # and as recorded (tests/data/openfast_reference.json): speed mean 0.5 %, STD 10 %, overspeed + 2 points
    check_reference("steady 14 m/s 20 s, discon_py (shipped IEA 15 MW file)",
                    {**speed_figures(out.si("GenSpeed")[kept], rated),
                     "pitch_mean": (float(np.mean(pitch[kept])), "mean")})


def test_wave_excitation_of_openfasts_elevation_is_hydrodyns(steady_compare):
    """The shipped WAMIT table through :func:`waves.from_elevation` gives HydroDyn's own first-order
    excitation of the same run (its Wave1Elev; the model's JONSWAP sea).  Over the whole 400 s runs of
    the README the agreement is 0.9999 in correlation; a 20 s record is cut by the transform's
    periodic ends, so only its middle half is compared, loosely."""
    from discon_py.openfast.output import read_output
    from discon_py.plant import waves
    out = read_output(steady_compare / "discon_py" / "discon_py.outb")
    table = waves.ExcitationTable.from_wamit(ROOT / "src" / "discon_py" / "data" / "IEA-15-240-RWT-UMaineSemi.heading0.3")
    sea = waves.from_elevation(table, out["Time"], out["Wave1Elev"], 0.0)  # moments about still-water level
    middle = (out.time >= 0.25 * STEADY_TMAX) & (out.time <= 0.75 * STEADY_TMAX)
    for ours, channel in ((sea.surge_force, "B1WvsF1xi"), (sea.pitch_moment, "B1WvsM1yi")):
        theirs = out.si(channel)[middle]
        assert np.corrcoef(ours[middle], theirs)[0, 1] > 0.85, channel
        assert 0.8 < ours[middle].std() / theirs.std() < 1.25, channel


def test_validation_replays_hydrodyns_own_excitation(steady_compare, umaine_model):
    """The built-in plant of ``validate`` flies HydroDyn's first-order excitation of the run, moved to
    the pitch centre, from its first sample: the transform of the run's Wave1Elev, which takes the
    record as periodic where SeaState's sea repeats only every WaveTMax, is wrong at the start."""
    from discon_py.openfast.deck import Deck
    from discon_py.openfast.output import read_output
    from discon_py.openfast.validation import openfast_waves
    from discon_py.plant import waves
    from discon_py.plant.frame import pitch_centre_height
    out = read_output(steady_compare / "discon_py" / "discon_py.outb")
    ps = load(PARAMS)
    z_rc = pitch_centre_height(ps.values)
    sea = openfast_waves(Deck.read(umaine_model), out, ps)
    assert sea.description.startswith("HydroDyn's first-order excitation in discon_py.outb (B1WvsF1xi, B1WvsM1yi")
    force, moment = out.si("B1WvsF1xi"), out.si("B1WvsM1yi")
    np.testing.assert_array_equal(sea.surge_force, force)
    np.testing.assert_allclose(sea.pitch_moment, moment - z_rc * force, rtol=1e-12)
    np.testing.assert_array_equal(sea.time, out.si("Time"))
    table = waves.ExcitationTable.from_wamit(ROOT / "src" / "discon_py" / "data" / "IEA-15-240-RWT-UMaineSemi.heading0.3")
    transformed = waves.from_elevation(table, out["Time"], out["Wave1Elev"], z_rc)
    start = out.time <= 1.0
    assert np.max(np.abs(transformed.surge_force[start] - force[start])) > 0.1 * force.std()


class _FakeOutput:
    def __init__(self, channels: dict):
        self.channels, self.path = channels, Path("case.outb")

    def __contains__(self, name):
        return name in self.channels

    def __getitem__(self, name):
        return self.channels[name]

    def si(self, name):
        return self.channels[name]


def test_validation_waves_fall_back_on_the_elevation_then_still_water():
    from discon_py.openfast.validation import openfast_waves
    ps = load(PARAMS)
    t = np.arange(0.0, 100.0, 0.05)
    eta = 0.5 * np.sin(2 * math.pi * t / 10.0)
    deck = SimpleNamespace(fst_vt={"Fst": {"CompSeaSt": 1}, "SeaState": {"WaveMod": 2, "WaveElevxi": [0.0],
                                                                        "WaveElevyi": [0.0]}})
    sea = openfast_waves(deck, _FakeOutput({"Time": t, "Wave1Elev": eta}), ps)  # no excitation channels
    assert "Wave1Elev of case.outb" in sea.description and "through IEA-15-240-RWT-UMaineSemi.heading0.3" in sea.description
    assert sea.surge_force.std() > 1e5  # a 1 m, 10 s wave pushes the semi by MN
    force = np.cos(t)
    sea = openfast_waves(deck, _FakeOutput({"Time": t, "B1WvsF1xi": force, "B1WvsM1yi": 0 * t}), ps)
    np.testing.assert_array_equal(sea.surge_force, force)
    np.testing.assert_array_equal(sea.elevation, 0 * t)  # no elevation output: zeros, for the record only
    assert openfast_waves(deck, _FakeOutput({"Time": t}), ps) is None
    deck.fst_vt["SeaState"]["WaveMod"] = 0
    assert openfast_waves(deck, _FakeOutput({"Time": t, "Wave1Elev": eta}), ps) is None


def test_validation_starts_the_plant_where_openfast_starts():
    """OpenFAST's initial surge is the reference point's at still-water level, the plant's the pitch
    centre's; the tower starts at ElastoDyn's TTDspFA."""
    from discon_py.openfast.initial_conditions import InitialConditions
    from discon_py.openfast.validation import initial_state
    from discon_py.plant.frame import pitch_centre_height
    from discon_py.plant.layout import X
    from discon_py.sim import wind
    ps = load(PARAMS)
    initial = InitialConditions(math.radians(17.5), 0.79, math.radians(1.55), 11.7)
    deck = SimpleNamespace(fst_vt={"ElastoDyn": {"TTDspFA": 0.0}})
    x0 = initial_state(ps, initial, wind.steady(20.0), deck)
    z_rc = pitch_centre_height(ps.values)
    assert z_rc == pytest.approx(-6.0)
    assert x0[X.platform_surge] == pytest.approx(11.7 + z_rc * math.sin(math.radians(1.55)), abs=1e-12)
    assert x0[X.tower_deflection] == 0.0 and x0[X.platform_pitch] == pytest.approx(math.radians(1.55))
    steady = initial_state(ps, initial, wind.steady(20.0))
    assert steady[X.tower_deflection] > 0.1  # the plant's own steady deflection under 20 m/s thrust


def test_compare_writes_one_table_with_both_controllers(steady_compare):
    text = (steady_compare / "compare.md").read_text()
    rows = [line for line in text.splitlines() if line.startswith("| ") and "---" not in line]
    assert [r.split("|")[1].strip() for r in rows] == ["controller", "discon_py", "ROSCO"]
    assert "n/a" not in rows[1] and "n/a" not in rows[2]
    doc = json.loads((steady_compare / "compare.json").read_text())
    assert set(doc["cases"]) == {"discon_py", "rosco"}
    for kind, case in doc["cases"].items():
        m = case["metrics"]
        assert m["kept_seconds"] == pytest.approx(STEADY_TMAX - STEADY_TRANSIENT)
        assert 0.0 <= m["speed_std"] < 0.05 and 10e6 < m["power_mean"] < 16e6, kind
        check_reference(f"steady 14 m/s 20 s compare, {kind}",
                        {"speed_mean": (m["speed_mean"], "mean"), "speed_std": (m["speed_std"], "std"),
                         "overspeed": (m["overspeed"], "overspeed"), "power_mean": (m["power_mean"], "mean")})
        assert (steady_compare / kind / "timeseries.png").stat().st_size > 10_000
        assert (steady_compare / kind / "metrics.md").is_file()
    assert doc["cases"]["rosco"]["case"]["library"].endswith("libdiscon.so")
    assert (steady_compare / "compare.png").stat().st_size > 10_000


def test_a_model_openfast_rejects_gives_its_first_error_and_the_log(umaine_model, openfast_exe, tmp_path):
    from discon_py.openfast.controllers import ControllerSetup
    from discon_py.openfast.deck import Deck
    from discon_py.openfast.initial_conditions import InitialConditions
    from discon_py.openfast.run import run_openfast

    deck = Deck.read(umaine_model)
    setup = ControllerSetup("discon_py", tmp_path / "lib.so", tmp_path / "in.yaml", 0.79, tmp_path / "in.yaml")
    deck.configure(setup, 10.0, InitialConditions())
    fst = deck.write(tmp_path / "case", "broken")
    ed = fst.parent / "broken_ElastoDyn.dat"
    lines = ed.read_text().splitlines()
    k = next(i for i, line in enumerate(lines) if line.split()[1:2] == ["NumBl"])
    lines[k] = "many   NumBl - Number of blades (-)"  # OpenFAST rejects this; openfast-io is not asked
    ed.write_text("\n".join(lines) + "\n")
    with pytest.raises(OpenFASTError) as e:
        run_openfast(fst, openfast_exe, progress=False)
    err = e.value
    assert err.log == fst.with_suffix(".log") and err.log.is_file()
    assert "NumBl" in err.first_error and "ElastoDyn" in err.first_error
    assert str(err.log) in str(err) and err.returncode not in (None, 0)


# ------------------------------------------------------------ the study in OpenFAST
@pytest.fixture(scope="session")
def turbsim_exe() -> Path:
    return turbsim_executable()


def test_the_study_in_openfast_on_dask_and_mpi(umaine_model, openfast_exe, turbsim_exe, library, tmp_path):
    """`discon-py study --simulator openfast` on a tiny grid through the Dask engine and under mpiexec
    (--engine mpi): the same TurbSim field and the same OpenFAST case give the same metrics on either, the
    case ran healthy, and the report says it was OpenFAST."""
    pytest.importorskip("distributed", reason="the Dask engine needs dask[distributed] (the test extra has it)")
    pytest.importorskip("mpi4py", reason="the MPI engine needs mpi4py and an MPI: pip install mpi4py mpich")
    mpiexec = shutil.which("mpiexec", path=str(Path(sys.executable).parent)) or shutil.which("mpiexec")
    if mpiexec is None:
        pytest.skip("no mpiexec: pip install mpich (make test does)")
    from discon_py import cli
    from discon_py.study.report import read_cases_csv
    grid = ["--simulator", "openfast", "--model", str(umaine_model), "--speeds", "12", "--seeds", "1",
            "--duration", "15", "--transient", "3", "--controllers", "baseline", "--no-progress"]
    assert cli.main(["study", str(PARAMS), "-o", str(tmp_path / "dask"),
                     "--engine", "dask", "--workers", "1", *grid]) == 0
    proc = subprocess.run([mpiexec, "-n", "2", sys.executable, "-m", "mpi4py.futures", "-m", "discon_py.cli", "study",
                           str(PARAMS), "-o", str(tmp_path / "mpi"), "--engine", "mpi",
                           *grid], capture_output=True, text=True, timeout=900,
                          env=dict(os.environ, DISCON_PY_RESULT_CACHE="off"))  # fly it again, not from the cache
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    dask, mpi = (read_cases_csv(tmp_path / d / "cases.csv") for d in ("dask", "mpi"))
    assert len(dask) == len(mpi) == 1
    row = dask[0]
    assert row["status"] == "ok" and row["fault_steps"] == 0.0
    assert 0.9 < row["speed_mean"] < 1.1 and row["overspeed"] < 0.2
    assert 5e6 < row["power_mean"] < 1.6e7
    check_reference("study in OpenFAST 12 m/s seed 1 15 s, baseline", {
        "speed_mean": (row["speed_mean"], "mean"), "speed_std": (row["speed_std"], "std"),
        "overspeed": (row["overspeed"], "overspeed"), "power_mean": (row["power_mean"], "mean")})
    assert row.keys() == mpi[0].keys()
    for k, v in row.items():  # OpenFAST is deterministic; a metric OpenFAST has no channel for is NaN in both
        other = mpi[0][k]
        assert v == other or (isinstance(v, float) and math.isnan(v) and math.isnan(other)), k
    facts = json.loads((tmp_path / "dask" / "study.json").read_text())
    assert "Dask" in facts["engine"]
    assert (tmp_path / "dask" / "report.md").read_text().startswith("# Controller study in OpenFAST")
    assert (tmp_path / "dask" / "openfast_cases" / "12ms_seed1" / "baseline").is_dir()


def test_the_study_in_openfast_refuses_what_it_cannot_fly(tmp_path, capsys):
    from discon_py import cli
    fst = tmp_path / "model.fst"
    fst.write_text("not read: the controllers are refused first\n")
    code = cli.main(["study", str(ROOT / "params" / "usflowt.yaml"), "-o", str(tmp_path / "o"), "--simulator", "openfast",
                     "--model", str(fst), "--speeds", "12", "--seeds", "1", "--duration", "20", "--transient", "5",
                     "--controllers", "cable", "--engine", "serial", "--no-progress"])
    assert code == 2
    assert "flies no platform actuators yet" in capsys.readouterr().err
    assert cli.main(["study", str(ROOT / "params" / "usflowt.yaml"), "-o", str(tmp_path / "o"), "--simulator", "openfast",
                     "--speeds", "12", "--no-progress"]) == 2
    assert "needs --model MODEL.fst" in capsys.readouterr().err


# ------------------------------------------------------- the built-in simulator against OpenFAST
def test_validate_runs_one_case_in_both_simulators(umaine_model, openfast_exe, turbsim_exe, library, tmp_path):
    from discon_py import cli
    code = cli.main(["validate", str(PARAMS), "--model", str(umaine_model), "-o", str(tmp_path), "--speeds", "14",
                     "--seeds", "1", "--tmax", "20", "--transient", "5", "--diagnostics", "--no-progress"])
    assert code == 0
    # --diagnostics: the rotor's thrust and tilt moment, the structure open loop on OpenFAST's loads
    diagnostics = (tmp_path / "diagnostics.md").read_text().splitlines()
    row = next(line for line in diagnostics if line.startswith("| 14 m/s, seed 1 |"))
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert len(cells) == 12 and 0.8 < float(cells[3]) < 1.2, row  # built-in thrust / RtFldFxh
    pitch_open_loop, pitch_openfast = (float(v) for v in cells[9].split("/"))
    assert 0.0 < pitch_openfast < 10.0 and abs(pitch_open_loop - pitch_openfast) < 2.0, row  # deg
    report = json.loads((tmp_path / "validation.json").read_text())
    assert [(c["wind_speed"], c["seed"], c["split"]) for c in report["cases"]] == [(14.0, 1, "held-out")]
    speed = report["cases"][0]["statistics"]["generator_speed"]
    # both loops ran the same controller near rated speed (7.56 rpm) on the same wind
    assert 6.5 < speed["mean_openfast"] < 8.5 and 6.5 < speed["mean_builtin"] < 8.5
    # each loop's figures as recorded (tests/data/openfast_reference.json): mean 0.5 %, STD 10 %
    check_reference("validate 14 m/s seed 1 20 s", {
        "speed_mean_openfast": (speed["mean_openfast"], "mean"), "speed_std_openfast": (speed["std_openfast"], "std"),
        "speed_mean_builtin": (speed["mean_builtin"], "mean"), "speed_std_builtin": (speed["std_builtin"], "std")})
    assert (tmp_path / "14ms_seed1" / "overlay.png").stat().st_size > 10_000
    # the built-in plant flew OpenFAST's own sea: HydroDyn's first-order excitation of the run
    assert "Waves in the built-in plant: HydroDyn's first-order excitation in discon_py.outb (B1WvsF1xi" in \
        (tmp_path / "validation.md").read_text()
    # the same controller on the same wind again: OpenFAST's run is reused, the built-in one is rerun
    outb = tmp_path / "14ms_seed1" / "openfast" / "discon_py.outb"
    before = outb.stat().st_mtime_ns
    rigid = tmp_path / "rigid.yaml"
    text, replaced = re.subn(r"tower_modal_mass: [0-9.e+]+", "tower_modal_mass: 0.0", PARAMS.read_text())
    assert replaced == 1
    rigid.write_text(text.replace("../src/discon_py/data/", f"{PARAMS.parent}/../src/discon_py/data/"))
    # the rigid plant with the shipped file's controller (--controller), the case marked training
    assert cli.main(["validate", str(rigid), "--controller", str(PARAMS), "--model", str(umaine_model), "-o",
                     str(tmp_path), "--speeds", "14", "--seeds", "1", "--tmax", "20", "--transient", "5",
                     "--training", "14:1", "--no-progress"]) == 0
    assert outb.stat().st_mtime_ns == before
    again = json.loads((tmp_path / "validation.json").read_text())
    assert again["cases"][0]["split"] == "training" and again["summary"]["counted"] == 0
    assert again["cases"][0]["statistics"]["generator_speed"]["mean_openfast"] == speed["mean_openfast"]
    tower = [r["cases"][0]["statistics"]["tower_base_moment"]["std_builtin"] for r in (report, again)]
    assert tower[0] != tower[1]  # the built-in plant did change (rigid tower)


# ------------------------------------------------ ROSCO's own model, closed loop, both libraries
def relative_rms(a: np.ndarray, b: np.ndarray) -> float:
    """sqrt(mean((a - b)^2)) / sqrt(mean(b^2))."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return float(np.sqrt(np.mean((a - b) ** 2)) / np.sqrt(np.mean(b ** 2)))


def test_relative_rms():
    assert relative_rms([1.0, 1.0], [1.0, 1.0]) == 0.0
    assert relative_rms([1.1, 0.9], [1.0, 1.0]) == pytest.approx(0.1)


def test_rosco_model_flies_the_same_with_either_library(umaine_model, openfast_exe, turbsim_exe, library, tmp_path):
    """The IEA-15-240-RWT-UMaineSemi model with its own DISCON.IN, flown once by the discon_py library
    (reading the DISCON.IN unchanged) and once by ROSCO's libdiscon.so, on the same 60 s of TurbSim
    turbulence from the same initial conditions: generator speed and blade pitch differ by at most 1e-3
    relative RMS."""
    from discon_py.openfast.case import WindSpec, compare
    from discon_py.openfast.controllers import discon_py_controller, rosco_controller
    discon_in = umaine_model.parent / "IEA-15-240-RWT-UMaineSemi_DISCON.IN"
    ours = discon_py_controller(discon_in, tmp_path / "discon_py")
    theirs = rosco_controller(discon_in)
    results = compare(umaine_model, [ours, theirs], WindSpec("turbulent", 14.0, 1, "B"), 60.0, tmp_path,
                      transient=0.0, progress=False, openfast=openfast_exe, turbsim_cache=tmp_path / "turbsim")
    a, b = results[0].output, results[1].output
    assert np.array_equal(a["Time"], b["Time"]) and a["Time"][-1] >= 59.9
    speed = relative_rms(a["GenSpeed"], b["GenSpeed"])
    pitch = relative_rms(a["BldPitch1"], b["BldPitch1"])
    assert speed <= 1e-3 and pitch <= 1e-3, (speed, pitch)
    assert np.ptp(b["BldPitch1"]) > 1.0, np.ptp(b["BldPitch1"])  # the case exercised the pitch loop (deg)
    rated_rpm = theirs.rated_generator_speed * 60.0 / (2.0 * math.pi)
    for label, out in (("discon_py library", a), ("ROSCO library", b)):
        check_reference(f"turbulent 14 m/s seed 1 60 s, ROSCO's DISCON.IN, {label}",
                        {**speed_figures(out["GenSpeed"], rated_rpm),
                         "pitch_std": (float(np.std(out["BldPitch1"])), "std")})

# ------------------------------------------------------- the platform actuators
BALLAST_PARAMS = ROOT / "params" / "openfast" / "iea15mw_volturnus_ballast.yaml"
CABLE_PARAMS = ROOT / "params" / "openfast" / "iea15mw_volturnus_cable.yaml"


def _setup_with(params: Path, tmp_path: Path):
    from discon_py.openfast.controllers import ControllerSetup
    from discon_py.params.parameter_file import load
    ps = load(params)
    return ControllerSetup("discon_py", tmp_path / "libfake.so", params, 0.79, params, ps), ps


def test_ballast_deck_has_one_dll_force_stc_per_column(copied_model, tmp_path):
    from discon_py.discon.record_map import ballast_force_record
    from discon_py.openfast.deck import Deck
    from discon_py.openfast.initial_conditions import InitialConditions

    setup, ps = _setup_with(BALLAST_PARAMS, tmp_path)
    deck = Deck.read(copied_model)
    info = deck.configure(setup, 10.0, InitialConditions())
    assert info["ballast_stc_channels"] == ["SStC1_Fzi", "SStC2_Fzi", "SStC3_Fzi"]
    fst = deck.write(tmp_path / "case", "case")
    back = Deck.read(fst).fst_vt
    sd = back["ServoDyn"]
    assert sd["NumSStC"] == 3 and sd["SStCfiles"] == [f"SStC_column{k}.dat" for k in (1, 2, 3)]
    assert back["Fst"]["ModCoupling"] == 2 and back["Fst"]["DT_UJac"] <= 0.5
    xs = []
    for k, stc in enumerate(back["SStC"]):
        assert stc["StC_DOF_MODE"] == 7 and stc["StC_CMODE"] == 5 and stc["PrescribedForcesCoord"] == 1
        assert stc["StC_CChan"] == ps["ballast_first_stc_group"] + k
        x, y = stc["StC_P_X"], stc["StC_P_Y"]
        assert math.hypot(x, y) == pytest.approx(51.75) and stc["StC_P_Z"] == 0.0
        xs.append(x)
        # the group the StC reads is the one whose z force the library writes (25 records a group)
        assert ballast_force_record(ps["ballast_first_stc_group"], 25, k) == 2800 + 25 * stc["StC_CChan"] - 7
    assert xs[0] == pytest.approx(-51.75) and xs[1] == pytest.approx(xs[2]) == pytest.approx(51.75 / 2)
    assert all(back["outlist"]["ServoDyn"][f"SStC{k}_Fzi"] for k in (1, 2, 3))


def test_cable_deck_maps_channels_to_lines_by_fairlead_azimuth(copied_model, tmp_path):
    from discon_py.openfast.deck import Deck, DeckError
    from discon_py.openfast.initial_conditions import InitialConditions

    setup, ps = _setup_with(CABLE_PARAMS, tmp_path)
    deck = Deck.read(copied_model)
    info = deck.configure(setup, 10.0, InitialConditions(), line_outputs=True)
    # cable 1 upwind (line 1), cable 2 at 300 deg (line 3's fairlead at y < 0), cable 3 at 60 deg (line 2)
    assert info["cable_lines"] == {"1": 1, "2": 3, "3": 2}
    fst = deck.write(tmp_path / "case", "case")
    back = Deck.read(fst).fst_vt
    assert back["ServoDyn"]["CCmode"] == 5
    md = back["MoorDyn"]
    assert md["ChannelID"] == [1, 2, 3] and md["Lines_Control"] == [["1"], ["3"], ["2"]]
    assert md["Outputs"] == ["ls"] * 3 and md["NumSegs"] == [50] * 3
    # MoorDyn stops a run whose DeltaL leaves [-L/(2N), L/N]: 8 m of shortening needs N <= 53
    with pytest.raises(DeckError, match=r"line 1 .*100 segments.*at most 53 segments"):
        Deck.read(copied_model).configure(setup, 10.0, InitialConditions(), cable_segments=100)
    deck = Deck.read(copied_model)
    deck.configure(setup, 10.0, InitialConditions(), cable_segments=25)
    assert deck.fst_vt["MoorDyn"]["NumSegs"] == [25] * 3


ACTUATOR_TMAX = 10.0


def ps_rated(params: Path) -> float:
    """The rated generator speed (rad/s) of a parameter file."""
    ps = load(params)
    return float(ps["rated_rotor_speed"]) * float(ps["gearbox_ratio"])


def _fly(model, params, wind, out_dir):
    from discon_py.cli import main
    code = main(["openfast", str(model), str(params), "--steady", str(wind), "--log", "--tmax", str(ACTUATOR_TMAX),
                 "--transient", "5", "--no-progress", "-o", str(out_dir)])
    assert code == 0
    from discon_py.openfast.output import read_library_log, read_output
    return read_output(out_dir / "discon_py.outb"), read_library_log(out_dir / "discon_py.discon_py.tsv")


def test_openfast_applies_the_library_ballast_forces(umaine_model, openfast_exe, library, tmp_path):
    """10 s at a steady 16 m/s with the ballast loop: ServoDyn's substructure StCs apply, step by
    step, the vertical forces the library wrote to their groups' z force records."""
    out, log = _fly(umaine_model, BALLAST_PARAMS, 16, tmp_path / "ballast")
    assert len(log.time) == len(out.time) and out.time[-1] == pytest.approx(ACTUATOR_TMAX)
    forces = [out.si(f"SStC{k}_Fzi") for k in (1, 2, 3)]
    scale = max(np.max(np.abs(f)) for f in forces)
    assert scale > 1e5  # the loop moved water: the rate-limited moment reaches 2e7 N m in 10 s
    # .outb stores each channel as 16-bit integers over its range: within one step of 2e-5 x range
    for k, f in enumerate(forces):
        np.testing.assert_allclose(f, log[f"ballast_force_{k + 1}"], rtol=0, atol=2e-5 * scale)
    np.testing.assert_allclose(sum(forces), 0.0, atol=5e-5 * scale)  # water moved, weight unchanged (16-bit .outb)
    # the pitch moment of the applied forces is the library's ballast moment (-sum x_k F_k)
    x = [-51.75, 51.75 / 2, 51.75 / 2]
    np.testing.assert_allclose(-sum(xk * f for xk, f in zip(x, forces)), log["ballast_moment"], rtol=0,
                               atol=4e-5 * np.max(np.abs(log["ballast_moment"])))
    assert np.all(log["ballast_moment"] <= 0.0)  # heeled downwind: the ballast pitches it back
    assert np.count_nonzero(log["fault"]) == 0
    assert abs(np.mean(out["PtfmHeave"])) < 1.0  # the platform floats (see actuators.JACOBIAN_INTERVAL)
    check_reference("ballast steady 16 m/s 10 s", {
        "ballast_moment_final": (float(log["ballast_moment"][-1]), "mean"),
        "ballast_force_peak": (float(scale), "mean"),
        **speed_figures(out.si("GenSpeed"), ps_rated(BALLAST_PARAMS))})


def test_moordyn_applies_the_library_cable_lengths(umaine_model, openfast_exe, library, tmp_path):
    """10 s at a steady 14 m/s with the cable loop: MoorDyn's fairlead segments take the length
    changes the library wrote to records 2601..2606 (read back from MoorDyn's own line files)."""
    from discon_py.openfast.actuators import line_delta_length, line_output_path
    out, log = _fly(umaine_model, CABLE_PARAMS, 14, tmp_path / "cable")
    fst = tmp_path / "cable" / "discon_py.fst"
    commanded = [log[f"cable_delta_length_{k}"] for k in (1, 2, 3)]
    assert max(np.max(np.abs(c)) for c in commanded) > 0.05  # the start-up transient moves the lines
    for k, line in ((1, 1), (2, 3), (3, 2)):
        t, applied = line_delta_length(line_output_path(fst, line), 850.0, 50)
        assert len(t) == len(log.time)
        # the same step's command, to float32 and MoorDyn's 8 printed digits (measured: 3.5e-6 m)
        np.testing.assert_allclose(applied, commanded[k - 1], rtol=0, atol=1e-5)
    tension = np.concatenate([out.si(c) for c in ("FAIRTEN1", "FAIRTEN2", "FAIRTEN3")])
    assert np.all(tension > 0.0)
    assert np.count_nonzero(log["fault"]) == 0
    check_reference("cable steady 14 m/s 10 s", {
        **{f"cable_delta_length_peak_{k}": (float(np.max(np.abs(c))), "mean") for k, c in enumerate(commanded, 1)},
        "fairlead_tension_mean": (float(np.mean(tension)), "mean"),
        **speed_figures(out.si("GenSpeed"), ps_rated(CABLE_PARAMS))})


# ------------------------------------------------ the shipped IEA 15 MW file in turbulence (issue 14)
def test_shipped_iea15mw_file_flies_turbulence_within_bounds(umaine_model, openfast_exe, turbsim_exe, library,
                                                             tmp_path):
    """params/iea15mw_volturnus.yaml as shipped, 60 s of TurbSim class B turbulence at 17 m/s in the
    VolturnUS-S model: no controller fault, the generator speed within 15 % of rated (the shipped file's
    400 s peak in OpenFAST is about 9-11 %; the earlier file reached 44 %), platform pitch between 0 and
    6 deg (its 400 s STD is about 0.6-0.8 deg around 2-3 deg; the earlier file swung +-10 deg); and the
    figures as recorded (tests/data/openfast_reference.json): speed mean within 0.5 %, STD within 10 %,
    peak overspeed at most the recorded one + 2 points, platform pitch mean 0.5 % and STD 10 %."""
    from discon_py import cli
    from discon_py.openfast.output import read_library_log, read_output
    code = cli.main(["openfast", str(umaine_model), str(PARAMS), "--wind", "17", "--seed", "7", "--tmax", "60",
                     "--transient", "20", "--log", "--no-progress", "-o", str(tmp_path)])
    assert code == 0
    out = read_output(tmp_path / "discon_py.outb")
    kept = out["Time"] >= 20.0
    rated_rpm = 7.56
    assert np.all(np.abs(out["GenSpeed"][kept] / rated_rpm - 1.0) < 0.15), out["GenSpeed"][kept].max()
    assert np.all((out["PtfmPitch"][kept] > 0.0) & (out["PtfmPitch"][kept] < 6.0))
    log = read_library_log(tmp_path / "discon_py.discon_py.tsv")
    assert np.all(log["fault"] == 0)
    metrics = json.loads((tmp_path / "metrics.json").read_text())["metrics"]
    assert metrics["power_mean"] > 0.97 * 15e6 and metrics["fault_steps"] == 0
    check_reference("turbulent 17 m/s seed 7 60 s, shipped IEA 15 MW file", {
        **speed_figures(out["GenSpeed"][kept], rated_rpm),
        "platform_pitch_mean": (float(np.mean(out["PtfmPitch"][kept])), "mean"),
        "platform_pitch_std": (float(np.std(out["PtfmPitch"][kept])), "std"),
        "power_mean": (metrics["power_mean"], "mean")})
