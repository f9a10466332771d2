"""discon-py select: the designed candidate of the lowest J in OpenFAST, from a dlc report."""
from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np
import pytest

from discon_py.cli import main
from discon_py.design import objective as obj
from discon_py.design import selection
from discon_py.params import parameter_file
from discon_py.params.declarations import PARAMETERS

ROOT = Path(__file__).resolve().parents[1]
DESIGNED = ROOT / "params" / "designed" / "candidates" / "iea15mw_volturnus_pitch.yaml"
PLANT = ROOT / "params" / "designed" / "iea15mw_volturnus.plant.yaml"
RATED = 0.79168


def _metrics(power, tower, shaft=1.5e6, blade=3e7, travel=0.5, speed_max=0.85):
    return {"power_mean": power, "del_tower": tower, "del_shaft": shaft, "del_blade_root": blade,
            "pitch_travel": travel, "kept_seconds": 300.0, "generator_speed_max": speed_max,
            "platform_pitch_peak": 0.08, "generator_speed_std": 0.04}


def _candidate(tmp_path: Path, name: str) -> Path:
    """A copy of the designed IEA 15 MW file, its plant reference kept, under another name."""
    ps = parameter_file.load(DESIGNED)
    raw = dict(ps.provenance.raw)
    raw["plant"] = os.path.relpath(DESIGNED.parent / raw["plant"], tmp_path)
    path = tmp_path / f"{name}.yaml"
    ps.with_provenance(raw).write(path)
    return path


def _report(tmp_path: Path, metrics: dict[str, dict[float, dict]], failed: tuple = ()) -> Path:
    tmp_path.mkdir(parents=True, exist_ok=True)
    """A dlc.json with ROSCO and the candidates ``metrics`` (label -> speed -> metrics) at seed 7."""
    controllers = [{"label": "ROSCO", "kind": "rosco", "path": "DISCON.IN", "training_cases": []}]
    controllers += [{"label": k, "kind": "discon_py", "path": str(_candidate(tmp_path, k)), "training_cases": []}
                    for k in metrics if k != "ROSCO"]
    cases = [{"controller": k, "wind_speed": v, "seed": 7, "rated_generator_speed": RATED,
              "status": "failed" if (k, v) in failed else "ok", "metrics": m}
             for k, by_speed in metrics.items() for v, m in by_speed.items()]
    report = {"speeds": [6.0, 12.0], "seeds": [7], "controllers": controllers, "cases": cases,
              "summary": {"reference": "ROSCO", "rated_generator_speed": RATED,
                          "distribution": {"mean": 10.0}}}
    path = tmp_path / "dlc.json"
    path.write_text(json.dumps(report))
    return path


def _grid(**changes):
    base = {6.0: _metrics(3e6, 5e7), 12.0: _metrics(1.4e7, 8e7)}
    return {v: {**m, **changes} for v, m in base.items()}


def test_case_figures_map_openfast_metrics_onto_the_objective():
    record = {"wind_speed": 12.0, "seed": 3, "status": "ok", "metrics": _metrics(1.4e7, 8e7, speed_max=0.87)}
    f = selection.case_figures(record, RATED)
    assert f["thrust_del"] == 3e7  # the blade-root DEL where the simulator has the thrust's
    assert f["overspeed"] == pytest.approx(0.87 / RATED - 1.0)
    assert f["tower_del"] == 8e7 and f["shaft_del"] == 1.5e6 and f["seconds"] == 300.0 and f["failed"] == 0.0
    assert selection.case_figures({**record, "status": "failed"}, RATED)["failed"] == 1.0
    assert selection.case_figures({**record, "metrics": _metrics(float("nan"), 8e7)}, RATED)["failed"] == 1.0


def test_select_writes_the_candidate_of_the_lowest_j(tmp_path):
    rosco = _grid()
    calmer = {v: {**m, "del_tower": 0.9 * m["del_tower"]} for v, m in rosco.items()}  # 10 % less tower DEL
    rougher = {v: {**m, "del_blade_root": 1.1 * m["del_blade_root"]} for v, m in rosco.items()}
    report = _report(tmp_path, {"ROSCO": rosco, "calmer": calmer, "rougher": rougher})
    out = tmp_path / "chosen" / "turbine.yaml"
    path, record = selection.choose(report, out)
    assert path == out.resolve() and record["chosen"] == "calmer"
    merits = {c["label"]: c["merit"] for c in record["candidates"]}
    o = obj.Objective(mean_wind=10.0)
    # the bounds held 2 % inside: the reference's own figures pay 2 % steeply on shaft, blade root and travel
    # and mildly on the speed STD; 10 % less tower DEL is worth tower_del_weight x 10
    inside = (o.constraint_weight * 3 + o.soft_constraint_weight) * 100 * o.margin
    assert merits["calmer"] == pytest.approx(inside - o.tower_del_weight * 10.0)
    assert merits["rougher"] == pytest.approx(inside + o.constraint_weight * 100 * 0.1)
    written = parameter_file.load(out)
    chosen = parameter_file.load(tmp_path / "calmer.yaml")
    for p in PARAMETERS:  # the same controller; its file paths made relative to the new folder
        if p.kind == "path":
            assert (written.path_of(p.name) if written.values[p.name] is not None else None) == \
                (chosen.path_of(p.name) if chosen.values[p.name] is not None else None)
        else:
            assert np.array_equal(np.asarray(written.values[p.name]), np.asarray(chosen.values[p.name])), p.name
    prov = written.provenance.raw
    assert prov["selection"]["chosen"] == "calmer" and prov["selection"]["reference"] == "ROSCO"
    assert prov["selection"]["cases"] == [[6.0, 7], [12.0, 7]]
    assert {"blade_root_del", "tower_del"} <= set(record["candidates"][0]["figures"])
    source_cases = parameter_file.load(tmp_path / "calmer.yaml").provenance.raw["training_cases"]
    assert prov["training_cases"][:len(source_cases)] == source_cases
    added = prov["training_cases"][len(source_cases):]
    assert [(c["wind_speed"], c["seed"], c["use"]) for c in added] == [(6.0, 7, selection.SELECTION_USE),
                                                                       (12.0, 7, selection.SELECTION_USE)]
    assert (out.parent / prov["plant"]).resolve() == PLANT.resolve()
    # the winds of the selection are training for the written file: a dlc of them does not count them
    assert (6.0, 7) in {(c.wind_speed, c.seed) for c in written.provenance.training_cases}


def test_a_candidate_that_failed_a_case_is_not_chosen(tmp_path):
    rosco = _grid()
    better = {v: {**m, "del_tower": 0.8 * m["del_tower"]} for v, m in rosco.items()}
    report = _report(tmp_path, {"ROSCO": rosco, "better": better, "same": rosco}, failed=(("better", 12.0),))
    _, record = selection.choose(report, tmp_path / "out.yaml")
    assert record["chosen"] == "same"
    assert {c["label"]: c["merit"] for c in record["candidates"]}["better"] == obj.FAILED


def test_select_refuses_reports_that_cannot_support_a_choice(tmp_path):
    rosco = _grid()
    report = _report(tmp_path, {"ROSCO": rosco, "a": rosco})
    data = json.loads(report.read_text())
    no_reference = {**data, "summary": {**data["summary"], "reference": None}}
    (tmp_path / "no_ref.json").write_text(json.dumps(no_reference))
    with pytest.raises(selection.SelectionError, match=r"no_ref\.json: .*no reference controller.*--rosco"):
        selection.choose(tmp_path / "no_ref.json", tmp_path / "x.yaml")
    short = {**data, "cases": [c for c in data["cases"] if not (c["controller"] == "a" and c["wind_speed"] == 6.0)]}
    (tmp_path / "short.json").write_text(json.dumps(short))
    with pytest.raises(selection.SelectionError, match="'a' was not flown on every case"):
        selection.choose(tmp_path / "short.json", tmp_path / "x.yaml")
    failed_reference = _report(tmp_path, {"ROSCO": rosco, "a": rosco}, failed=(("ROSCO", 6.0),))
    with pytest.raises(selection.SelectionError, match="the reference ROSCO failed at 6 m/s, seed 7"):
        selection.choose(failed_reference, tmp_path / "x.yaml")
    (tmp_path / "garbage.json").write_text(json.dumps({"cases": []}))
    with pytest.raises(selection.SelectionError, match="garbage.json: not a discon-py dlc report|no reference"):
        selection.choose(tmp_path / "garbage.json", tmp_path / "x.yaml")
    assert not (tmp_path / "x.yaml").exists()


def test_select_command(tmp_path, capsys):
    rosco = _grid()
    calmer = {v: {**m, "del_tower": 0.9 * m["del_tower"]} for v, m in rosco.items()}
    report = _report(tmp_path, {"ROSCO": rosco, "calmer": calmer})
    assert main(["select", str(report), "-o", str(tmp_path / "t.yaml")]) == 0
    assert "calmer, the lowest J in OpenFAST against ROSCO on 2 cases" in capsys.readouterr().out
    assert main(["select", str(tmp_path / "absent.json"), "-o", str(tmp_path / "u.yaml")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("discon-py select: error:") and "absent.json" in err


def test_select_pools_the_candidates_of_reports_on_the_same_runs(tmp_path):
    rosco = _grid()
    first = _report(tmp_path / "a", {"ROSCO": rosco, "same": rosco})
    calmer = {v: {**m, "del_tower": 0.9 * m["del_tower"]} for v, m in rosco.items()}
    second = _report(tmp_path / "b", {"ROSCO": rosco, "calmer": calmer})
    _, record = selection.choose([first, second], tmp_path / "out.yaml")
    assert record["chosen"] == "calmer" and [c["label"] for c in record["candidates"]] == ["same", "calmer"]
    assert len(record["reports"]) == 2
    other = {v: {**m, "power_mean": 1.01 * m["power_mean"]} for v, m in rosco.items()}
    third = _report(tmp_path / "c", {"ROSCO": other, "calmer2": calmer})
    with pytest.raises(selection.SelectionError, match="its cases or its reference's runs differ"):
        selection.choose([first, third], tmp_path / "out2.yaml")
    again = _report(tmp_path / "d", {"ROSCO": rosco, "same": calmer})
    with pytest.raises(selection.SelectionError, match="a second candidate named 'same'"):
        selection.choose([first, again], tmp_path / "out3.yaml")
