"""``discon-py dlc``: the site's wind weights and the AEP arithmetic on hand-made inputs, a case's statistics
(pCrunch) on made series, the report and verdict on made per-case metrics, the command line's refusals, and
one short real OpenFAST run of the shipped IEA 15 MW file against the model's own ROSCO."""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from conftest import missing
from discon_py.dlc import report, wind_distribution as wd
from discon_py.dlc.cases import Campaign, Controller, controllers_from, is_training, reference

try:  # the openfast extra's: the statistics, DELs and the Weibull CDF are pCrunch's
    import pCrunch  # noqa: F401
except ImportError as e:
    missing("openfast", f"pCrunch is not installed: pip install 'discon_py[openfast]' ({e})")

ROOT = Path(__file__).resolve().parents[1]
PARAMS = ROOT / "params" / "iea15mw_volturnus.yaml"


# ----------------------------------------------------------------------------------------- the site's wind
def _rayleigh_cdf(v, mean):
    return 1.0 - np.exp(-math.pi * (np.asarray(v, dtype=float) / (2.0 * mean)) ** 2)


def test_bins_reach_half_a_spacing_beyond_the_ends():
    assert wd.bin_edges([4, 6, 8]).tolist() == [3.0, 5.0, 7.0, 9.0]
    assert wd.bin_edges(np.arange(4, 25, 2)).tolist() == list(np.arange(3.0, 26.0, 2.0))
    assert wd.bin_edges([14]).tolist() == [13.0, 15.0]
    assert wd.bin_edges([1, 5]).tolist() == [0.0, 3.0, 7.0]  # never below 0 m/s
    with pytest.raises(ValueError, match="distinct and increasing"):
        wd.bin_edges([6, 4])


@pytest.mark.parametrize("wind_class,mean", [("I", 10.0), ("II", 8.5), ("III", 7.5)])
def test_iec_class_weights_are_the_rayleigh_probabilities_of_the_bins(wind_class, mean):
    dist = wd.WindDistribution.iec(wind_class)
    assert dist.mean == mean and dist.shape == 2.0
    speeds = np.arange(4.0, 25.0, 2.0)
    w = wd.bin_weights(speeds, dist)
    edges = np.arange(3.0, 26.0, 2.0)
    assert w == pytest.approx(np.diff(_rayleigh_cdf(edges, mean)), rel=1e-12)
    # the bins hold every hour between cut-in and cut-out: F(25) - F(3)
    assert w.sum() == pytest.approx(math.exp(-math.pi / 4 * (3 / mean) ** 2) - math.exp(-math.pi / 4 * (25 / mean) ** 2))


def test_class_i_weights_by_hand():
    w = wd.bin_weights([4.0, 6.0], wd.WindDistribution.iec("I"))
    f = lambda v: 1 - math.exp(-math.pi / 4 * (v / 10.0) ** 2)  # noqa: E731
    assert w[0] == pytest.approx(f(5) - f(3), rel=1e-12) and w[0] == pytest.approx(0.1100, abs=1e-4)
    assert w[1] == pytest.approx(f(7) - f(5), rel=1e-12)


def test_a_weibull_of_another_shape_and_a_given_mean():
    dist = wd.WindDistribution.iec("I", mean=9.0, shape=3.0)
    assert dist.mean == 9.0 and dist.describe().startswith("Weibull k = 3, mean 9 m/s")
    scale = 9.0 / math.gamma(1 + 1 / 3)
    assert dist.scale == pytest.approx(scale)
    assert dist.cdf(12.0) == pytest.approx(1 - math.exp(-(12.0 / scale) ** 3), rel=1e-12)
    # over the whole axis the weights are the whole year
    assert wd.bin_weights(np.arange(0.5, 60.0, 1.0), dist).sum() == pytest.approx(1.0, abs=1e-9)


def test_the_distribution_refuses_bad_inputs():
    with pytest.raises(ValueError, match="--iec-class: 'IV' is not an IEC wind turbine class"):
        wd.WindDistribution.iec("IV")
    with pytest.raises(ValueError, match="--mean-wind"):
        wd.WindDistribution.iec("I", mean=-1.0)
    with pytest.raises(ValueError, match="--weibull-shape"):
        wd.WindDistribution(10.0, 0.0)


def test_annual_energy_by_hand():
    # a quarter of the year at 2 MW and half at 4 MW: 8760 h x (0.5 + 2) MW = 21.9 GWh
    assert wd.annual_energy([0.25, 0.5], [2e6, 4e6]) == pytest.approx(8760 * 2.5e6)
    # rated power all year
    assert wd.annual_energy([1.0], [15e6]) == pytest.approx(131.4e9)


def test_lifetime_dels_by_hand():
    # weights 1:3, DELs 2 and 1, m = 4: ((1 x 16 + 3 x 1) / 4)^(1/4)
    assert wd.lifetime_del([0.1, 0.3], [2.0, 1.0], 4.0) == pytest.approx((19 / 4) ** 0.25, rel=1e-12)
    # one DEL everywhere is that DEL, whatever the weights
    assert wd.lifetime_del([0.2, 0.05, 0.7], [3.0, 3.0, 3.0], 10.0) == pytest.approx(3.0, rel=1e-12)
    shares = wd.bin_lifetime_dels([0.1, 0.3], [2.0, 1.0], 4.0)
    assert np.sum(shares ** 4) == pytest.approx(19 / 4)
    assert wd.seed_mean_del([1.0, 2.0], 4.0) == pytest.approx((17 / 2) ** 0.25)
    with pytest.raises(ValueError, match="no weight"):
        wd.lifetime_del([0.0], [1.0], 4.0)
    # a year at 0.1 deg/s
    assert wd.annual_travel([1.0], [0.1]) == pytest.approx(0.1 * 8760 * 3600)


def test_initial_conditions_beyond_the_model_table_follow_the_plant():
    import math as m

    from discon_py.openfast.initial_conditions import for_case, for_range_case
    from discon_py.params.parameter_file import load
    from discon_py.plant.frame import pitch_centre_height
    from discon_py.plant.model import Plant
    ps = load(PARAMS)
    fst = Path("/nowhere/IEA-15-240-RWT-UMaineSemi.fst")  # the table is found by the model's name
    for v in (14.0, 17.0, 20.0):  # inside the table: as every other command starts
        assert for_range_case(fst, v, ps) == for_case(fst, v, ps)
    plant, z = Plant.from_parameters(ps), pitch_centre_height(ps.values)
    for v, edge in ((4.0, 14.0), (10.0, 14.0), (24.0, 20.0)):
        ic, table = for_range_case(fst, v, ps), for_case(fst, edge, ps)
        here, there = plant.equilibrium(v), plant.equilibrium(edge)
        assert ic.platform_pitch == pytest.approx(table.platform_pitch + here.platform_pitch - there.platform_pitch)
        surge = lambda s: s.platform_surge - z * m.sin(s.platform_pitch)  # noqa: E731
        assert ic.platform_surge == pytest.approx(table.platform_surge + surge(here) - surge(there))
        assert ic.blade_pitch == for_case(fst, v, ps).blade_pitch and f"moved from {edge:g} m/s" in ic.source
    # at 4 m/s the platform starts near upright, not at the 14 m/s table row's 2.6 deg and 15 m
    low = for_range_case(fst, 4.0, ps)
    assert abs(m.degrees(low.platform_pitch)) < 1.0 and low.platform_surge < 8.0
    assert for_range_case(Path("/x/other.fst"), 4.0, ps) == for_case(Path("/x/other.fst"), 4.0, ps)


# ----------------------------------------------------------------------------------------- a case's statistics
def _output(channels: dict, units: dict | None = None, path="made.outb"):
    from discon_py.openfast.output import OpenFASTOutput
    units = units or {}
    return OpenFASTOutput({k: np.asarray(v, dtype=float) for k, v in channels.items()},
                          {k: units.get(k, "-") for k in channels}, Path(path))


def _case_channels(t, amplitude=10.0, shaft="RotTorq"):
    n = 30.0  # cycles over 100 s of the window
    return {"Time": t, "GenPwr": np.full_like(t, 15000.0), "GenSpeed": 7.5 + 0.1 * np.sin(t),
            "BldPitch1": np.where(t < 50, t * 0.1, 5.0), "PtfmPitch": 2.0 + np.sin(t / 5.0),
            "TwrBsMyt": 5e4 + amplitude * 1e3 * np.sin(2 * math.pi * n * (t - 20.0) / 100.0),
            "Wind1VelX": np.full_like(t, 14.0), "RootMyc1": 2e4 + 1e3 * np.sin(t), shaft: 1.9e4 + 10 * np.sin(3 * t)}


UNITS = {"GenPwr": "kW", "GenSpeed": "rpm", "BldPitch1": "deg", "PtfmPitch": "deg", "TwrBsMyt": "kN-m",
         "RootMyc1": "kN-m", "RotTorq": "kN-m", "LSShftMxa": "kN-m", "Time": "s", "Wind1VelX": "m/s"}


def test_case_statistics_of_made_series():
    from discon_py.dlc.statistics import case_statistics
    t = np.arange(0.0, 120.0 + 1e-9, 0.0125)
    s = case_statistics(_output(_case_channels(t), UNITS), transient=20.0)
    assert s["kept_seconds"] == pytest.approx(100.0)
    assert s["power_mean"] == pytest.approx(15e6)
    assert s["generator_speed_mean"] == pytest.approx(7.5 * math.pi / 30, rel=1e-3)
    assert s["generator_speed_max"] == pytest.approx(7.6 * math.pi / 30, rel=1e-5)
    # the pitch ramps from 2 to 5 deg inside the window: 3 deg of travel
    assert s["pitch_travel"] == pytest.approx(math.radians(3.0), rel=1e-3)
    assert s["platform_pitch_peak"] == pytest.approx(math.radians(3.0), rel=1e-4)
    assert s["tower_moment_max"] == pytest.approx(6e7, rel=1e-6) and s["tower_moment_min"] == pytest.approx(4e7, rel=1e-6)
    # a sine of amplitude A with 30 cycles in 100 s: DEL = 2 A (30 / 100)^(1/4) (binning: within 1 %)
    assert s["del_tower"] == pytest.approx(2 * 1e7 * 0.3 ** 0.25, rel=0.01)
    assert s["del_channels"] == {"del_tower": "TwrBsMyt", "del_blade_root": "RootMyc1", "del_shaft": "RotTorq"}
    assert s["del_blade_root"] > 0 and s["del_shaft"] > 0


def test_the_shaft_load_is_read_under_its_first_name_present_and_a_missing_load_is_nan():
    from discon_py.dlc.statistics import case_statistics
    t = np.arange(0.0, 60.0, 0.05)
    ch = _case_channels(t, shaft="LSShftMxa")
    ch["RotTorq"] = ch["LSShftMxa"] * 0.0
    del ch["RootMyc1"]
    s = case_statistics(_output(ch, UNITS), transient=10.0)
    assert s["del_channels"]["del_shaft"] == "LSShftMxa" and s["del_shaft"] > 0
    assert s["del_channels"]["del_blade_root"] is None and math.isnan(s["del_blade_root"])


def test_case_statistics_refuse_an_output_without_a_channel_or_a_window():
    from discon_py.dlc.statistics import case_statistics
    from discon_py.openfast.output import OutputError
    t = np.arange(0.0, 60.0, 0.05)
    ch = _case_channels(t)
    del ch["GenPwr"]
    with pytest.raises(OutputError, match="made.outb: the DLC statistics need channel.*GenPwr"):
        case_statistics(_output(ch, UNITS), 10.0)
    with pytest.raises(ValueError, match="before the transient of 100 s ends"):
        case_statistics(_output(_case_channels(t), UNITS), 100.0)


def test_request_channels_turns_on_only_what_the_deck_lacks():
    from types import SimpleNamespace

    from discon_py.dlc.statistics import request_channels
    deck = SimpleNamespace(fst_vt={"outlist": {"ElastoDyn": {"TwrBsMyt": True, "RootMyc1": False, "RotTorq": True,
                                                             "LSShftMxa": False}}})
    assert request_channels(deck) == {"del_tower": "TwrBsMyt", "del_blade_root": "RootMyc1", "del_shaft": "RotTorq"}
    assert deck.fst_vt["outlist"]["ElastoDyn"] == {"TwrBsMyt": True, "RootMyc1": True, "RotTorq": True,
                                                   "LSShftMxa": False}


# ----------------------------------------------------------------------------------------- report and verdict
METRICS_REF = {"power_mean": 10e6, "generator_speed_mean": 0.75, "generator_speed_std": 0.02,
               "generator_speed_max": 0.80, "blade_pitch_mean": 0.1, "pitch_travel": 1.0,
               "platform_pitch_mean": 0.05, "platform_pitch_std": 0.01, "platform_pitch_peak": 0.08,
               "tower_moment_max": 3e8, "tower_moment_min": 1e8, "del_tower": 8e7, "del_blade_root": 3e7,
               "del_shaft": 2e5, "wind_mean": 10.0, "kept_seconds": 300.0}


def _record(label, speed, seed, scale=None, split="held-out", status="ok"):
    m = dict(METRICS_REF)
    m["power_mean"] *= speed / 10.0
    for k, f in (scale or {}).items():
        m[k] *= f
    return {"controller": label, "kind": "rosco" if label == "ROSCO" else "discon_py", "wind_speed": float(speed),
            "seed": seed, "status": status, "rated_generator_speed": 0.7916, "split": split, "reused": False,
            "metrics": m, "outb": None}


BETTER = {"power_mean": 1.01, "generator_speed_std": 0.9, "generator_speed_max": 0.99, "platform_pitch_peak": 0.95,
          "del_tower": 0.9, "del_blade_root": 0.98, "del_shaft": 1.0, "pitch_travel": 1.04}
CONTROLLERS = [Controller("ours", "discon_py", "/x/ours.yaml"), Controller("ROSCO", "rosco", "/x/D.IN", model_own=True)]
SPEEDS = [6.0, 10.0, 14.0]


def _records(ours_scale=BETTER, override=None):
    out = []
    for v in SPEEDS:
        for s in (1, 2):
            scale = dict(ours_scale)
            scale.update((override or {}).get((v, s), {}))
            out.append(_record("ours", v, s, scale))
    out += [_record("ROSCO", v, s) for v in SPEEDS for s in (1, 2)]
    return out


def test_the_reference_is_rosco_when_present_else_the_first():
    assert reference(CONTROLLERS).label == "ROSCO"
    other = [Controller("a", "discon_py", "/a"), Controller("R b", "rosco", "/b"), Controller("c", "discon_py", "/c")]
    assert reference(other).label == "R b"
    assert reference(other[::2]).label == "a"


def test_a_better_controller_meets_every_target_with_the_ratios_by_hand():
    dist = wd.WindDistribution.iec("I")
    s = report.summarise(_records(), CONTROLLERS, "ROSCO", SPEEDS, dist)
    w = wd.bin_weights(SPEEDS, dist)
    assert s["weights"] == pytest.approx(w.tolist())
    # energy: 8760 h x sum w_i P_i, P_i = 1 MW per m/s
    assert s["over_range"]["ROSCO"]["energy"] == pytest.approx(8760 * np.sum(w * np.array(SPEEDS) * 1e6))
    assert s["ratios"]["ours"]["energy"] == pytest.approx(1.01)
    assert s["ratios"]["ours"]["del_tower"] == pytest.approx(0.9)
    assert s["ratios"]["ours"]["pitch_travel"] == pytest.approx(1.04)
    v = s["verdicts"]["ours"]
    assert v["met"] and v["bins_met"] == 3 and v["bins_judged"] == 3 and v["range_met"]
    assert v["bins"]["10"]["checks"]["power_mean"]["ratio"] == pytest.approx(1.01)
    assert v["bins"]["10"]["checks"]["overspeed_peak"]["ratio"] == pytest.approx(0.99)
    # the peak overspeed against the reference's rated speed
    assert s["per_bin"]["ROSCO"]["10"]["overspeed_peak"] == pytest.approx(0.80 / 0.7916 - 1)
    assert "ours" not in s["verdicts"]["ours"] and "ROSCO" not in s["verdicts"]


@pytest.mark.parametrize("scale,failing", [
    ({"power_mean": 0.99}, "bin"), ({"generator_speed_std": 1.01}, "bin"), ({"platform_pitch_peak": 1.02}, "bin"),
    ({"generator_speed_max": 1.001}, "bin"), ({"del_tower": 0.96}, "range"), ({"del_blade_root": 1.01}, "range"),
    ({"del_shaft": 1.02}, "range"), ({"pitch_travel": 1.06}, "range")])
def test_each_target_can_fail(scale, failing):
    ours = dict(BETTER, **scale)
    v = report.summarise(_records(ours), CONTROLLERS, "ROSCO", SPEEDS, wd.WindDistribution.iec("I"))["verdicts"]["ours"]
    assert not v["met"]
    if failing == "bin":
        assert v["bins_met"] == 0 and v["range_met"] == ("power_mean" not in scale)
    else:
        assert v["bins_met"] == 3 and not v["range_met"]
        assert [k for k, c in v["range"].items() if not c["met"]] == [next(iter(scale))]


def test_one_bad_seed_fails_its_bin_and_a_training_case_is_not_counted():
    bad = {(14.0, 2): {"power_mean": 0.95}}
    records = _records(override=bad)
    v = report.summarise(records, CONTROLLERS, "ROSCO", SPEEDS, wd.WindDistribution.iec("I"))["verdicts"]["ours"]
    assert not v["met"] and not v["bins"]["14"]["met"] and v["bins"]["10"]["met"]
    for r in records:  # the bad seed was used in design: shown, not counted
        if r["controller"] == "ours" and (r["wind_speed"], r["seed"]) == (14.0, 2):
            r["split"] = "training"
    v = report.summarise(records, CONTROLLERS, "ROSCO", SPEEDS, wd.WindDistribution.iec("I"))["verdicts"]["ours"]
    assert v["met"] and v["bins"]["14"]["seeds"] == [1]
    for r in records:  # no held-out seed at 14 m/s: the bin is not judged and leaves the range
        if r["controller"] == "ours" and r["wind_speed"] == 14.0:
            r["split"] = "training"
    v = report.summarise(records, CONTROLLERS, "ROSCO", SPEEDS, wd.WindDistribution.iec("I"))["verdicts"]["ours"]
    assert v["bins_without_held_out_seed"] == [14.0] and v["bins_used"] == [6.0, 10.0] and v["bins_judged"] == 2


def test_a_failed_run_fails_its_bin(tmp_path):
    records = _records()
    records[0] = _record("ours", 6.0, 1, BETTER, status="failed")
    records[0]["error"] = "OpenFASTError: blew up"
    records[0]["metrics"] = {k: float("nan") for k in records[0]["metrics"]}
    s = report.summarise(records, CONTROLLERS, "ROSCO", SPEEDS, wd.WindDistribution.iec("I"))
    assert not s["verdicts"]["ours"]["met"] and not s["verdicts"]["ours"]["bins"]["6"]["met"]
    campaign = Campaign("/x/m.fst", CONTROLLERS, tuple(SPEEDS), (1, 2), output=str(tmp_path))
    text = report.write_report(s, records, campaign, tmp_path, "serial").read_text()
    assert "**Failed runs**" in text and "ours, 6 m/s, seed 1: OpenFASTError: blew up" in text
    assert "### ours against ROSCO: **not met**" in text


def test_the_report_files(tmp_path):
    records = _records(dict(BETTER, power_mean=0.99))
    records[0]["split"] = "training"
    s = report.summarise(records, CONTROLLERS, "ROSCO", SPEEDS, wd.WindDistribution.iec("II"))
    campaign = Campaign("/x/m.fst", CONTROLLERS, tuple(SPEEDS), (1, 2), output=str(tmp_path), training=((6.0, 1),))
    text = report.write_report(s, records, campaign, tmp_path, "serial").read_text()
    assert "Rayleigh, mean 8.5 m/s (IEC class II)" in text
    assert "### ours against ROSCO: **not met**" in text and "0.990 **x**" in text
    assert "| ours | 6 | 1 | training |" in text
    doc = json.loads((tmp_path / "dlc.json").read_text())
    assert doc["summary"]["verdicts"]["ours"]["met"] is False
    assert doc["targets"]["range"]["del_tower"] == ["max", 0.95]
    assert len(doc["cases"]) == 12 and doc["training"] == [[6.0, 1]]
    paths = report.write_figures(s, records, tmp_path, 100.0)
    assert [p.name for p in paths] == ["curves.png"] and paths[0].stat().st_size > 10_000


def test_training_cases_come_from_the_file_and_the_option():
    c = Controller("ours", "discon_py", "/x", training_cases=((14.0, 1001),))
    assert is_training(c, 14.0, 1001, ()) and not is_training(c, 14.0, 1002, ())
    assert is_training(c, 8.0, 3, ((8.0, 3),))


# ----------------------------------------------------------------------------------------- the command line
def _main(argv, capsys):
    from discon_py.cli import main
    code = main(["dlc"] + [str(a) for a in argv])
    return code, capsys.readouterr().err


@pytest.fixture
def fake_model(tmp_path):
    path = tmp_path / "m.fst"
    path.write_text("not read by these tests\n")
    return path


@pytest.mark.parametrize("extra,message", [
    (["--speeds", "4:x"], "--speeds: bad range '4:x'"),
    (["--speeds", "-4"], "--speeds: wind speeds must be positive"),
    (["--seeds", "1", "--n-seeds", "2"], "give --seeds (seed values) or --n-seeds (a number of seeds), not both"),
    (["--seeds", "a"], "--seeds: 'a' is not a seed"),
    (["--n-seeds", "0"], "--n-seeds must be >= 1"),
    (["--training", "14-1"], "--training: expected SPEED:SEED such as 14:1001, found '14-1'"),
    (["--jobs", "0"], "--jobs must be >= 1"),
    (["--mean-wind", "0"], "--mean-wind: the mean wind speed must be positive"),
    (["--tmax", "50", "--transient", "60"], "--transient (60 s) must be at least 0 and below --tmax (50 s)"),
    (["--initial-conditions", "nowhere.yaml"], "--initial-conditions nowhere.yaml: no such file"),
])
def test_the_command_refuses_bad_options(fake_model, tmp_path, capsys, extra, message):
    code, err = _main([fake_model, PARAMS, "-o", tmp_path / "o"] + extra, capsys)
    assert code == 2 and message in err and err.startswith("discon-py dlc")
    assert not (tmp_path / "o").exists()


def test_the_command_refuses_bad_controllers(fake_model, tmp_path, capsys):
    code, err = _main([fake_model, "-o", tmp_path / "o"], capsys)
    assert code == 2 and "no controller: give one or more CONTROLLER files, or --rosco" in err
    code, err = _main([fake_model, tmp_path / "none.yaml", "-o", tmp_path / "o"], capsys)
    assert code == 2 and "none.yaml: no such file (a discon_py YAML or a ROSCO DISCON.IN)" in err
    code, err = _main([fake_model, PARAMS, PARAMS, "-o", tmp_path / "o"], capsys)
    assert code == 2 and "is given twice" in err
    other = tmp_path / "b" / "params" / PARAMS.name  # one name, one folder name: no label tells them apart
    other.parent.mkdir(parents=True)
    other.write_text(PARAMS.read_text().replace("../src/", str(ROOT / "src") + "/"))
    code, err = _main([fake_model, PARAMS, other, "-o", tmp_path / "o"], capsys)
    assert code == 2 and "two controllers would be named 'params/iea15mw_volturnus'" in err
    broken = tmp_path / "broken.yaml"
    broken.write_text("turbine:\n  rated_power: fast\n")
    code, err = _main([fake_model, broken, "-o", tmp_path / "o"], capsys)
    assert code == 2 and "broken.yaml" in err
    code, err = _main([tmp_path / "missing.fst", PARAMS, "-o", tmp_path / "o"], capsys)
    assert code == 2 and "missing.fst: no such OpenFAST model" in err


def test_argparse_refuses_unknown_classes_and_engines(fake_model, tmp_path):
    from discon_py.cli import main
    for extra in (["--iec-class", "IV"], ["--engine", "threads"], ["--turbulence-class", "D"]):
        with pytest.raises(SystemExit) as e:
            main(["dlc", str(fake_model), str(PARAMS), "-o", str(tmp_path)] + extra)
        assert e.value.code == 2


def test_controllers_are_recognised_by_content(tmp_path):
    from discon_py.openfast import rosco_files
    try:
        discon_in = rosco_files.umaine_semi_model().with_name("IEA-15-240-RWT-UMaineSemi_DISCON.IN")
    except rosco_files.RoscoNotFound as e:
        missing("rosco", str(e))
    cs = controllers_from([str(PARAMS), str(discon_in)], None, rosco=False)
    assert [(c.label, c.kind) for c in cs] == [("iea15mw_volturnus", "discon_py"),
                                                ("ROSCO IEA-15-240-RWT-UMaineSemi_DISCON", "rosco")]
    assert (14.0, 1001) in cs[0].training_cases
    # one file name in two folders: each labelled with its folder
    designed = tmp_path / "designed" / PARAMS.name
    designed.parent.mkdir()
    designed.write_text(PARAMS.read_text().replace("../src/", str(ROOT / "src") + "/"))
    cs = controllers_from([str(designed), str(PARAMS)], discon_in, rosco=True)
    assert [c.label for c in cs] == ["designed/iea15mw_volturnus", "params/iea15mw_volturnus", "ROSCO"]
    assert cs[0].folder_name == "designed_iea15mw_volturnus"
    with pytest.raises(ValueError, match="is given twice.*model's own DISCON.IN"):
        controllers_from([str(discon_in)], discon_in, rosco=True)


# ----------------------------------------------------------------------------------------- one real OpenFAST run
def test_one_short_case_against_the_models_own_rosco(tmp_path, capsys):
    """The shipped IEA 15 MW file against --rosco at 14 m/s, one seed, 40 s (25 s kept), in a worker of the
    process pool; then the same report again, every run from the result cache."""
    from conftest import openfast_executable, require_openfast_io, rosco_root, turbsim_executable
    require_openfast_io()
    rosco_root()
    openfast_executable()
    turbsim_executable()
    from discon_py.cli import main
    from discon_py.openfast import rosco_files
    model = rosco_files.umaine_semi_model()
    argv = ["dlc", str(model), str(PARAMS), "--rosco", "--speeds", "14", "--seeds", "3", "--tmax", "40",
            "--transient", "15", "--jobs", "1", "--no-progress", "-o", str(tmp_path / "dlc")]
    assert main(argv) == 0
    out = capsys.readouterr().out
    doc = json.loads((tmp_path / "dlc" / "dlc.json").read_text())
    cases = {c["controller"]: c for c in doc["cases"]}
    assert set(cases) == {"iea15mw_volturnus", "ROSCO"}
    for c in cases.values():
        m = c["metrics"]
        assert c["status"] == "ok" and c["split"] == "held-out"
        assert m["kept_seconds"] == pytest.approx(25.0, abs=0.1)
        assert 12e6 < m["power_mean"] < 16e6  # above rated at 14 m/s: about 15 MW
        assert 7.0 < m["generator_speed_mean"] * 30 / math.pi < 8.2  # rated 7.56 rpm
        assert 0.0 < m["generator_speed_std"] * 30 / math.pi < 1.0
        assert 0.5 < math.degrees(m["platform_pitch_peak"]) < 8.0
        assert 10e6 < m["del_tower"] < 300e6 and 3e6 < m["del_blade_root"] < 100e6 and 0 < m["del_shaft"] < 20e6
        assert m["tower_moment_min"] < m["tower_moment_max"]
        assert 0.0 < math.degrees(m["pitch_travel"]) < 100.0
        assert c["del_channels"]["del_shaft"] in ("LSShftMxa", "LSShftTq", "RotTorq")
    assert cases["ROSCO"]["rated_generator_speed"] == pytest.approx(7.56 * math.pi / 30, rel=0.01)
    verdict = doc["summary"]["verdicts"]["iea15mw_volturnus"]
    assert verdict["bins_judged"] == 1 and set(verdict["range"]) == {k for k, *_ in report.RANGE_TARGETS}
    assert doc["summary"]["ratios"]["ROSCO"]["energy"] == pytest.approx(1.0)
    assert 0.9 < doc["summary"]["ratios"]["iea15mw_volturnus"]["energy"] < 1.1
    assert "### iea15mw_volturnus against ROSCO" in out
    assert (tmp_path / "dlc" / "curves.png").is_file() and (tmp_path / "dlc" / "speed_14ms.png").is_file()
    # again: nothing changed, so nothing runs, and the numbers are the same
    assert main(argv) == 0
    again = json.loads((tmp_path / "dlc" / "dlc.json").read_text())
    assert all(c["reused"] for c in again["cases"])
    assert again["summary"]["over_range"] == doc["summary"]["over_range"]
