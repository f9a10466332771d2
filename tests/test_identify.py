"""``discon-py identify``: the deck's properties on small hand-made decks, the fits on made-up runs, and
short identification runs (cached in the shared result cache) on ROSCO's IEA 15 MW VolturnUS-S model in OpenFAST (they skip,
with the reason, when OpenFAST or the model is absent)."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from conftest import missing
from openfast_reference import check as check_reference

from discon_py.errors import ParameterError
from discon_py.identify import deck_properties as dp, fits
from discon_py.identify.experiments import IdentificationError

ROOT = Path(__file__).resolve().parents[1]


# ------------------------------------------------------------------ a hand-made deck
def _elastodyn(**changes):
    ed = {"TipRad": 60.0, "HubRad": 2.0, "TowerHt": 100.0, "TowerBsHt": 10.0, "Twr2Shft": 2.0, "OverHang": -5.0,
          "ShftTilt": -5.0, "GBRatio": 1.0, "NumBl": 3, "PreCone": [0.0, 0.0, 0.0], "HubIner": 1e5, "GenIner": 0.0,
          "PtfmMass": 1e7, "PtfmCMxt": 0.0, "PtfmCMzt": -10.0, "PtfmPIner": 1e10, "NacMass": 3e5, "NacCMxn": 2.0,
          "NacCMzn": 3.0, "NacYIner": 1e6, "YawBrMass": 0.0, "HubMass": 1e5, "BladeMass": None}
    ed.update(changes)
    return ed


def _tower(**changes):
    t = {"HtFract": [0.0, 1.0], "TMassDen": [5000.0, 5000.0], "TwFAStif": [1e11, 1e11], "AdjTwMa": 1.0,
         "AdjFASt": 1.0, "TwFAM1Sh": [1.0, 0.0, 0.0, 0.0, 0.0]}  # psi = eta^2
    t.update(changes)
    return t


def _blade():
    return {"BlFract": [0.0, 1.0], "BMassDen": [500.0, 500.0], "AdjBlMs": 1.0}


def test_a_uniform_blade_and_tower_give_their_closed_forms():
    ed, blade = _elastodyn(), _blade()
    assert dp.blade_mass(ed, blade) == pytest.approx(500.0 * 58.0)
    shaft, transverse = dp.rotor_inertias(ed, blade)
    polar = 3 * 500.0 * (60.0 ** 3 - 2.0 ** 3) / 3.0  # 3 int_2^60 mu r^2 dr
    assert shaft == pytest.approx(polar + 1e5, rel=1e-6)
    assert transverse == pytest.approx(0.5 * (polar + 1e5), rel=1e-6)
    tm = dp.tower_mode(ed, _tower(), top_mass=0.0)
    assert tm["tower_mass"] == pytest.approx(5000.0 * 90.0, rel=1e-9)
    assert tm["tower_centre_height"] == pytest.approx(55.0, rel=1e-9)
    # psi = eta^2 on a uniform beam: int mu psi^2 = mu L / 5, int EI psi''^2 = EI 4 / L^3
    assert tm["tower_modal_mass"] == pytest.approx(5000.0 * 90.0 / 5.0, rel=1e-5)
    assert tm["tower_frequency_no_gravity"] == pytest.approx(math.sqrt(1e11 * 4 / 90.0 ** 3 / (5000.0 * 18.0)),
                                                             rel=1e-5)
    assert tm["tower_frequency"] < tm["tower_frequency_no_gravity"]  # gravity softens the tower


def test_the_rigid_body_sums_the_deck_parts():
    ed = _elastodyn(BladeMass=1000.0)
    tm = {"tower_mass": 4.5e5, "tower_centre_height": 55.0, "tower_second_moment_about_base": 4.5e5 * 90.0 ** 2 / 3}
    rb = dp.rigid_body(ed, tm)
    assert rb["mass"] == pytest.approx(1e7 + 4.5e5 + 3e5 + 1e5 + 3000.0)
    assert rb["hub_height"] == pytest.approx(102.0 + 5.0 * math.sin(math.radians(5.0)))
    # the nacelle 2 m downwind and the hub 5 m upwind: their weight's moment about the tower axis
    assert rb["overhang_moment"] == pytest.approx(dp.GRAVITY * (3e5 * 2.0 - (1e5 + 3000.0) * 5.0))
    z_g = (1e7 * -10.0 + 4.5e5 * 55.0 + 3e5 * 103.0 + 1.03e5 * rb["hub_height"]) / rb["mass"]
    assert rb["z_g"] == pytest.approx(z_g)


def test_tower_drag_is_off_without_twraero_and_sheared_with_it():
    assert dp.tower_drag({"TwrAero": False}, 100.0, 0.14) == (0.0, 0.0)
    aero = {"TwrAero": True, "TwrElev": [10.0, 100.0], "TwrDiam": [6.0, 6.0], "TwrCd": [1.0, 1.0]}
    area, height = dp.tower_drag(aero, 100.0, 0.0)
    assert area == pytest.approx(6.0 * 90.0, rel=1e-6) and height == pytest.approx(55.0, rel=1e-6)
    sheared, high = dp.tower_drag(aero, 100.0, 0.14)
    assert sheared < area and high > 55.0  # less wind low down


def test_wamit_files_are_read_and_their_faults_named(tmp_path):
    root = tmp_path / "body"
    (tmp_path / "body.1").write_text("-1 1 1 1.0e4\n-1 1 5 -2.0e5\n-1 5 5 3.0e7\n 0 1 1 9.0e3\n")
    (tmp_path / "body.hst").write_text("3 3 1.0e3\n5 5 2.0e5\n")
    added, hst = dp.wamit_matrices(root, 1025.0)
    assert added[0, 0] == pytest.approx(1.025e7) and added[0, 4] == pytest.approx(-2.05e8)
    assert hst[4, 4] == pytest.approx(2.0e5 * 1025.0 * dp.GRAVITY)
    (tmp_path / "body.hst").write_text("3 3 x\n")
    with pytest.raises(ParameterError, match=r"body.hst: line 1: expected WAMIT .hst columns"):
        dp.wamit_matrices(root, 1025.0)
    (tmp_path / "body.1").unlink()
    with pytest.raises(ParameterError, match=r"body.1: HydroDyn PotFile: expected a readable WAMIT .1 file"):
        dp.wamit_matrices(root, 1025.0)


def test_a_deck_number_names_its_key():
    with pytest.raises(ParameterError, match="m.fst \\(ElastoDyn\\): TipRad: expected a number, found 'abc'"):
        dp._float({"TipRad": "abc"}, "TipRad", "m.fst (ElastoDyn)")
    with pytest.raises(ParameterError, match="TipRad: expected a number, found missing key"):
        dp._float({}, "TipRad", "m.fst (ElastoDyn)")


# ------------------------------------------------------------------ the fits
def _decay_series(period=30.0, zeta=0.02, quadratic=0.0, amplitude=0.1, seconds=400.0, dt=0.05):
    """A one-degree-of-freedom decay x'' + 2 zeta w x' + q x'|x'| + w^2 x = 0 (RK4)."""
    w = 2 * math.pi / period
    n = int(seconds / dt)
    x, v = amplitude, 0.0
    out = np.empty(n)

    def f(x, v):
        return v, -2 * zeta * w * v - quadratic * v * abs(v) - w * w * x

    for i in range(n):
        out[i] = x
        k1 = f(x, v)
        k2 = f(x + 0.5 * dt * k1[0], v + 0.5 * dt * k1[1])
        k3 = f(x + 0.5 * dt * k2[0], v + 0.5 * dt * k2[1])
        k4 = f(x + dt * k3[0], v + dt * k3[1])
        x += dt / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
        v += dt / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
    return np.arange(n) * dt, out + 0.3  # about a rest of 0.3


def test_a_linear_decay_gives_its_damping_and_period():
    t, y = _decay_series(zeta=0.02)
    d = fits.decay(t, y)
    assert d.rest == pytest.approx(0.3, abs=2e-3)
    assert d.period == pytest.approx(30.0 / math.sqrt(1 - 0.02 ** 2), rel=2e-3)
    inertia = 5e10
    linear, quadratic = fits.damping_from_decay(d, inertia, "pitch")
    w = 2 * math.pi / 30.0
    assert linear.value == pytest.approx(2 * 0.02 * inertia * w, rel=0.03)
    assert quadratic.value < 0.05 * linear.value / (w * 0.1)  # no quadratic part to speak of
    assert linear.residual < 0.05


def test_a_quadratic_decay_is_split_into_its_parts():
    inertia, w = 1.0, 2 * math.pi / 30.0
    t, y = _decay_series(zeta=0.01, quadratic=2.0, amplitude=0.2, seconds=600.0)
    linear, quadratic = fits.damping_from_decay(fits.decay(t, y), inertia, "pitch")
    assert linear.value == pytest.approx(2 * 0.01 * w, rel=0.25)
    assert quadratic.value == pytest.approx(2.0, rel=0.2)


def test_a_run_without_a_decay_is_refused():
    t = np.arange(0.0, 100.0, 0.1)
    with pytest.raises(IdentificationError, match="up-crossings of its rest"):
        fits.decay(t, np.exp(-t))


def test_restoring_and_cosine_fits_and_their_residual_check():
    s = np.array([0.0, 5.0, 10.0, 15.0, 20.0, 25.0])
    k1, k3 = fits.restoring(s, -(7e4 * s + 60.0 * s ** 3))
    assert k1.value == pytest.approx(7e4) and k3.value == pytest.approx(60.0) and k1.residual < 1e-9
    az = np.radians([180.0, 60.0, -60.0])
    c = fits.cosine_moment(az, -8.5e5 * np.cos(az))
    assert c.value == pytest.approx(-8.5e5) and c.residual < 1e-9
    with pytest.raises(IdentificationError, match="relative residual of .* above 0.5"):
        fits.cosine_moment(az, np.array([1.0, 1.0, 1.0]))


# ------------------------------------------------------------------ OpenFAST
def _openfast():
    from discon_py.openfast import discovery
    try:
        return discovery.find_openfast()
    except discovery.ExecutableNotFound as e:  # pragma: no cover - depends on the machine
        missing("openfast", f"OpenFAST is not available: {e}")


def _model():
    from discon_py.openfast import rosco_files
    try:
        return rosco_files.umaine_semi_model()
    except rosco_files.RoscoNotFound as e:  # pragma: no cover
        missing("rosco", f"ROSCO's IEA 15 MW VolturnUS-S model is not available: {e}")


def test_held_platform_runs_are_cached_and_rerun_when_their_deck_changes(tmp_path):
    from discon_py.identify.experiments import Runner, held_mooring_loads
    from discon_py.openfast.deck import Deck
    exe, model = _openfast(), _model()
    seen = []
    runner = Runner(Deck.read(model), tmp_path, exe, lambda name, reused: seen.append((name, reused)))
    loads, record = held_mooring_loads(runner, 10.0, 0.0)
    again, record2 = held_mooring_loads(runner, 10.0, 0.0)
    assert seen == [(record["run"], False), (record["run"], True)] and again == loads
    # VolturnUS-S: three lines, the upwind fairlead at x = -58 m, 14 m below still water, before the offset
    assert len(loads) == 3
    upwind = min(loads.values(), key=lambda f: f[2])
    assert upwind[2] == pytest.approx(10.0 - 58.0, abs=0.01) and upwind[3] == pytest.approx(-14.0, abs=0.01)
    force = sum(f[0] for f in loads.values())
    assert -1.2e6 < force < -0.6e6  # restoring, about k1 s + k3 s^3 = 0.76 + 0.06 MN at 10 m
    runner.deck.fst_vt["MoorDyn"]["UnstrLen"][0] += 1.0  # another model: not the cached run
    _, record3 = held_mooring_loads(runner, 10.0, 0.0)
    assert record3["key"] != record["key"] and not record3["reused"]


def test_identify_refuses_a_model_without_a_floating_platform(tmp_path, capsys):
    from discon_py import cli
    fst = tmp_path / "none.fst"
    assert cli.main(["identify", str(fst), "-o", str(tmp_path / "p.yaml"), "--no-progress"]) == 2
    assert "none.fst does not exist" in capsys.readouterr().err
    assert not (tmp_path / "p.yaml").exists()


def test_a_short_pitch_decay_of_the_model_gives_its_period_and_damping(tmp_path):
    from discon_py.identify.experiments import Runner, free_decay
    from discon_py.openfast.deck import Deck
    exe, model = _openfast(), _model()
    runner = Runner(Deck.read(model), tmp_path, exe)
    t, y, record = free_decay(runner, "pitch", math.radians(4.0), 100.0)
    assert record["channel"] == "PtfmPitch" and y[0] == pytest.approx(math.radians(4.0), rel=1e-3)
    d = fits.decay(t, y, rest_window=30.0)
    # VolturnUS-S pitches with a period of about 28-29 s (its parked free decay), lightly damped
    assert 26.0 < d.period < 31.0
    assert np.all((d.damping_ratios > 0.005) & (d.damping_ratios < 0.1))
    # and as recorded (tests/data/openfast_reference.json): the deterministic run's period within 0.5 %
    check_reference("identify pitch free decay 4 deg 100 s, IEA 15 MW VolturnUS-S", {
        "pitch_period": (float(d.period), "mean")})


def test_a_steady_wind_run_with_the_models_own_rosco(tmp_path):
    from discon_py.identify.experiments import Runner, steady_wind
    from discon_py.openfast import rosco_files
    from discon_py.openfast.controllers import rosco_controller
    from discon_py.openfast.deck import Deck
    from discon_py.openfast.initial_conditions import for_case
    exe, model = _openfast(), _model()
    deck = Deck.read(model)
    try:
        setup = rosco_controller(deck.model_discon_in)
    except rosco_files.RoscoNotFound as e:  # pragma: no cover
        missing("rosco", f"ROSCO is not installed: {e}")
    runner = Runner(deck, tmp_path, exe)
    means, record = steady_wind(runner, setup, 16.0, 0.2, 30.0, 20.0, for_case(model, 16.0))
    assert record["shear_exponent"] == 0.2 and not record["reused"]
    # ROSCO holds rated speed (7.56 rpm); 20 s after the start it is still within 5 % of it (7.31 rpm measured)
    assert means["RotSpeed"] == pytest.approx(0.7917, rel=0.05)
    assert math.radians(8.0) < means["BldPitch1"] < math.radians(16.0)
    assert 0.8e6 < means["RtFldFxh"] < 2.0e6 and means["LSSTipMys"] != 0.0
    # and as recorded (tests/data/openfast_reference.json): each mean within 0.5 %
    check_reference("identify steady 16 m/s shear 0.2 30 s, the model's ROSCO", {
        "speed_mean": (float(means["RotSpeed"]), "mean"), "pitch_mean": (float(means["BldPitch1"]), "mean"),
        "thrust_mean": (float(means["RtFldFxh"]), "mean")})
    assert steady_wind(runner, setup, 16.0, 0.2, 30.0, 20.0, for_case(model, 16.0))[1]["reused"]


# ------------------------------------------------------------------ the written file
def _identified(tmp_path, **values):
    from discon_py.identify.plant_file import Identified
    ident = Identified(tmp_path / "model.fst")
    ident.put("platform.pitch_damping", values.get("pitch_damping", 2.0e8), run="decay_pitch",
              fit="equivalent linear damping per cycle", residual=0.031)
    ident.put("platform.pitch_stiffness", values.get("pitch_stiffness", 2.9e9), source="test")
    ident.runs.append({"run": "decay_pitch", "key": "0" * 64, "tmax": 200.0})
    ident.training_cases.append({"wind_speed": 16.11, "wind": "steady"})
    return ident


def test_identified_values_merge_into_a_file_with_their_provenance(tmp_path):
    from discon_py.identify.plant_file import write
    from discon_py.params.parameter_file import load
    base = ROOT / "params" / "iea15mw_volturnus.yaml"
    out = write(_identified(tmp_path), None, tmp_path / "merged.yaml", base, "OpenFAST-v5.0.0")
    ps, old = load(out), load(base)
    assert ps["pitch_damping"] == 2.0e8 and ps["pitch_stiffness"] == 2.9e9
    assert ps.record().size == old.record().size
    # everything not identified is the base file's, the controller included
    for name in ("kp", "rated_rotor_speed", "surge_stiffness", "tower_frequency"):
        assert ps[name] == old[name]
    prov = ps.provenance
    assert prov.values["platform.pitch_damping"] == {"run": "decay_pitch", "fit": "equivalent linear damping per cycle",
                                                     "residual": 0.031}
    assert prov.raw["openfast"] == "OpenFAST-v5.0.0" and prov.raw["runs"][0]["run"] == "decay_pitch"
    # the base's training cases stay training, and the identification's steady wind is added
    assert prov.is_training(14.0, 1001) and prov.is_training(20.0, 1002)
    assert {"wind_speed": 16.11, "wind": "steady"} in prov.raw["training_cases"]
    assert prov.raw["kept"]["platform.pitch_moment_offset"]["value"] == old["pitch_moment_offset"]


def test_an_invalid_identified_value_writes_nothing(tmp_path):
    from discon_py.identify.plant_file import write
    base = ROOT / "params" / "iea15mw_volturnus.yaml"
    target = tmp_path / "merged.yaml"
    with pytest.raises(ParameterError, match=r"merged.yaml: platform.pitch_stiffness: expected a finite number in"):
        write(_identified(tmp_path, pitch_stiffness=-1.0), None, target, base, "OpenFAST-v5.0.0")
    assert list(tmp_path.iterdir()) == []


def test_the_plants_data_files_are_copied_beside_the_file(tmp_path):
    from discon_py.identify.plant_file import write
    from discon_py.params.parameter_file import load
    base = ROOT / "params" / "iea15mw_volturnus.yaml"
    out = write(_identified(tmp_path), None, tmp_path / "plants" / "p.yaml", base, "OpenFAST-v5.0.0",
                tmp_path / "plants" / "data")
    ps = load(out)
    assert ps.path_of("performance_table") == (tmp_path / "plants" / "data" / "Cp_Ct_Cq.IEA15MW.txt").resolve()
    assert "data/Cp_Ct_Cq.IEA15MW.txt" in out.read_text()  # relative to the file
    waves = ps.path_of("wave_excitation_file").read_text().splitlines()
    assert waves and all(abs(float(r.split()[1])) < 1e-6 and r.split()[2] in ("1", "5") for r in waves)
    assert ps.provenance.raw["copied"]["turbine.performance_table"]["from"].endswith("Cp_Ct_Cq.IEA15MW.txt")
