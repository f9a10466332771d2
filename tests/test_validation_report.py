"""The validation report of ``discon-py validate``: training and held-out cases, what is counted,
the tower-base DEL and the bias target (no OpenFAST needed: the tables are built from series made here),
and the ``provenance`` section of a parameter file that says which cases are training."""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from discon_py.errors import ParameterError
from discon_py.openfast.validation import (QUANTITIES, TARGETS, ValidationCase, comparisons, parse_case, read_cases,
                                           summary, write_tables)
from discon_py.params.parameter_file import from_dict, load
from discon_py.params.provenance import parse

ROOT = Path(__file__).resolve().parents[1]
PARAMS = ROOT / "params" / "iea15mw_volturnus.yaml"


def _series(speed_rpm: float, wiggle: float, moment_amplitude: float = 1e7, pitch_deg: float = 5.0):
    from discon_py.sim.timeseries import COLUMNS, TimeSeries
    t = np.arange(0.0, 50.0, 0.5)
    data = np.zeros((t.size, len(COLUMNS)))
    names = [c.name for c in COLUMNS]
    data[:, names.index("time")] = t
    alternating = np.where(np.arange(t.size) % 2 == 0, 1.0, -1.0)  # mean exactly 0 over an even count
    data[:, names.index("generator_speed")] = (speed_rpm + wiggle * alternating) * 2 * math.pi / 60
    data[:, names.index("electrical_power")] = 1.5e7 * (1.0 + 0.01 * alternating)
    data[:, names.index("blade_pitch")] = math.radians(pitch_deg) * (1.0 + 0.1 * alternating)
    data[:, names.index("platform_pitch")] = math.radians(2.0) * (1.0 + 0.1 * alternating)
    data[:, names.index("tower_base_moment")] = 5e7 + moment_amplitude * np.sin(2 * math.pi * t / 10.0)
    return TimeSeries(data, COLUMNS, {})


def test_a_held_out_case_counts_and_a_missed_std_is_marked(tmp_path):
    case = ValidationCase(14.0, 1, openfast=_series(7.5, 0.40), builtin=_series(7.5, 0.50), transient=10.0)
    st = case.statistics()["generator_speed"]
    assert st["mean_builtin"] == pytest.approx(st["mean_openfast"], rel=1e-12)
    assert st["std_builtin"] / st["std_openfast"] == pytest.approx(1.25, rel=1e-6)
    text = write_tables([case], tmp_path, "m.fst", "p.yaml", 50.0, 10.0).read_text()
    assert "| 14 m/s, seed 1 | held-out | 7.5 | 7.5 | 1.000 |" in text
    assert "1.250 (missed)" in text  # a 25 % STD difference misses the 10 % target
    # power is shown, not counted: a fixed function of the speed under the shared torque law
    assert "## electrical power [MW] (shown, not counted)" in text and "fixed function of the generator speed" in text
    # counted: speed, pitch, platform pitch, tower-base moment (mean + STD each) and the tower-base DEL = 9
    verdict = json.loads((tmp_path / "validation.json").read_text())["summary"]
    assert verdict["counted"] == 9 and verdict["met"] == 8
    assert verdict["by_statistic"] == {"mean": {"met": 4, "of": 4}, "std": {"met": 3, "of": 4},
                                       "del": {"met": 1, "of": 1}}
    assert verdict["std_ratio_average"] == pytest.approx((1.25 + 3.0) / 4, rel=1e-9)
    assert "Targets met on 1 held-out case(s): 8 of 9 counted comparisons" in text


def test_the_tower_base_del_is_compared_with_m_4():
    from discon_py.sim.metrics import damage_equivalent_load
    case = ValidationCase(16.0, 3, openfast=_series(7.5, 0.4, 1e7), builtin=_series(7.5, 0.4, 1.2e7), transient=10.0)
    st = case.statistics()["tower_base_moment"]
    assert st["del_builtin"] / st["del_openfast"] == pytest.approx(1.2, rel=1e-6)  # DEL is linear in the range
    kept = case.series("openfast", "tower_base_moment") * 1e-6
    assert st["del_openfast"] == pytest.approx(damage_equivalent_load(kept, 49.5 - 10.0), rel=1e-12)  # as metrics: t[-1] - t[0]
    row = next(r for r in comparisons([case]) if r["statistic"] == "del")
    assert row["quantity"] == "tower_base_moment" and row["counted"] and not row["within"]  # 20 % > 10 %
    assert TARGETS["del"] == 0.10


def test_training_cases_are_shown_and_never_counted(tmp_path):
    held = ValidationCase(16.0, 7, openfast=_series(7.5, 0.40), builtin=_series(7.5, 0.40), transient=10.0)
    trained = ValidationCase(14.0, 1001, openfast=_series(7.5, 0.40), builtin=_series(7.5, 0.80), transient=10.0,
                             split="training")
    text = write_tables([trained, held], tmp_path, "m.fst", "p.yaml", 50.0, 10.0).read_text()
    assert "| 14 m/s, seed 1001 | training |" in text and "| 16 m/s, seed 7 | held-out |" in text
    assert "2.000 (beyond)" in text  # the training case's miss is shown, not counted
    verdict = summary(comparisons([trained, held]))
    assert verdict["met"] == verdict["counted"] == 9 and verdict["training_cases"] == 1
    assert verdict["std_ratio_average"] == pytest.approx(1.0) and verdict["std_bias_met"]


def test_the_split_round_trips_through_validation_json(tmp_path):
    cases = [ValidationCase(v, s, openfast=_series(7.5, 0.4), builtin=_series(7.5, 0.41), transient=10.0, split=sp)
             for v, s, sp in ((8.0, 11, "held-out"), (14.0, 1001, "training"), (24.0, 12, "held-out"))]
    write_tables(cases, tmp_path, "m.fst", "p.yaml", 50.0, 10.0)
    back = read_cases(tmp_path / "validation.json")
    assert [(c["wind_speed"], c["seed"], c["split"]) for c in back] == [
        (8.0, 11, "held-out"), (14.0, 1001, "training"), (24.0, 12, "held-out")]
    assert set(back[0]["statistics"]) == {q.column for q in QUANTITIES}
    bad = json.loads((tmp_path / "validation.json").read_text())
    bad["cases"][1]["split"] = "test"
    (tmp_path / "bad.json").write_text(json.dumps(bad))
    with pytest.raises(ParameterError, match=r"bad.json: cases\[1\].split: expected training or held-out"):
        read_cases(tmp_path / "bad.json")
    with pytest.raises(ValueError, match="split is one of training, held-out"):
        ValidationCase(1.0, 1, None, None, 0.0, split="test")


def test_parse_case_reads_speed_and_seed():
    assert parse_case("14:1001") == (14.0, 1001)
    with pytest.raises(ValueError, match="expected SPEED:SEED such as 14:1001, found '14'"):
        parse_case("14")


# ----------------------------------------------------------------- the provenance section
def _data():
    from discon_py.params.parameter_file import read_yaml
    data = read_yaml(PARAMS, "YAML parameter file")
    data["turbine"]["performance_table"] = str(PARAMS.parent / data["turbine"]["performance_table"])
    data["platform"]["wave_excitation_file"] = str(PARAMS.parent / data["platform"]["wave_excitation_file"])
    return data


def test_the_shipped_file_lists_the_cases_its_hand_fits_used():
    ps = load(PARAMS)
    for speed in (14.0, 17.0, 20.0):
        for seed in (1001, 1002):
            assert ps.provenance.is_training(speed, seed)
    assert not ps.provenance.is_training(16.0, 1001) and not ps.provenance.is_training(14.0, 1003)


def test_provenance_is_metadata_and_round_trips(tmp_path):
    data = _data()
    data["provenance"] = {"generated_by": "test", "training_cases": [{"wind_speed": 14, "seed": 5},
                                                                     {"wind_speed": 16, "wind": "steady"}],
                          "values": {"platform.pitch_damping": {"run": "decay_pitch", "residual": 0.01}}}
    ps = from_dict(data, source="x.yaml")
    assert ps.provenance.is_training(14.0, 5) and not ps.provenance.is_training(16.0, 5)
    assert ps.provenance.values["platform.pitch_damping"]["run"] == "decay_pitch"
    assert ps.replace(pitch_damping=1e8).provenance.is_training(14.0, 5)
    ps.write(tmp_path / "again.yaml")
    assert load(tmp_path / "again.yaml").provenance.raw == ps.provenance.raw
    # the record the law reads does not see it
    del data["provenance"]
    assert np.array_equal(from_dict(data, source="y.yaml").record(), ps.record())


@pytest.mark.parametrize("raw, key, expected", [
    ([1], "provenance", "a mapping"),
    ({"training_cases": {"a": 1}}, "provenance.training_cases", "a list"),
    ({"training_cases": [{"wind_speed": 14}]}, r"provenance.training_cases\[0\].seed", "an integer TurbSim seed"),
    ({"training_cases": [{"wind_speed": -1, "seed": 1}]}, r"provenance.training_cases\[0\].wind_speed", "> 0"),
    ({"training_cases": [{"wind_speed": 9, "seed": 1, "colour": 1}]}, r"provenance.training_cases\[0\].colour", "one of"),
    ({"training_cases": [{"wind_speed": 9, "wind": "gusty"}]}, r"provenance.training_cases\[0\].wind", "'steady'"),
    ({"values": {"a": 1}}, "provenance.values", "a mapping of parameter keys"),
])
def test_a_bad_provenance_section_names_its_key(raw, key, expected):
    with pytest.raises(ParameterError, match=rf"f.yaml: {key}: expected .*{expected}"):
        parse(raw, "f.yaml")
