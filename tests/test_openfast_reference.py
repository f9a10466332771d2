"""The comparison of OpenFAST figures with the recorded ones (tests/openfast_reference.py): each kind's
tolerance holds at its edge and fails beyond it, a case or figure without a record fails naming how to
record it, and the recorded file says how and when it was recorded."""
from __future__ import annotations

import json

import pytest

import openfast_reference as ref


@pytest.fixture
def recorded(tmp_path, monkeypatch):
    path = tmp_path / "reference.json"
    path.write_text(json.dumps({"cases": {"case": {
        "figures": {"speed_mean": {"value": 7.56, "kind": "mean"}, "speed_std": {"value": 0.2, "kind": "std"},
                    "overspeed": {"value": 0.05, "kind": "overspeed"}},
        "recorded": {"commit": "abc", "utc": "2026-12-25 04:00", "command": "x", "openfast": "OpenFAST-v5.0.0"}}}}))
    monkeypatch.setattr(ref, "REFERENCE", path)
    monkeypatch.delenv(ref.RECORD_VARIABLE, raising=False)
    return path


def test_figures_within_their_tolerances_pass(recorded):
    ref.check("case", {"speed_mean": (7.56 * 1.0049, "mean"), "speed_std": (0.2 * 0.901, "std"),
                       "overspeed": (0.0699, "overspeed")})
    ref.check("case", {"overspeed": (-0.5, "overspeed")})  # less overspeed is never a regression


@pytest.mark.parametrize("figures, named", [
    ({"speed_mean": (7.56 * 1.0051, "mean")}, "speed_mean = 7.59856, recorded 7.56 (must be within 0.5 %"),
    ({"speed_mean": (7.56 * 0.9949, "mean")}, "speed_mean"),
    ({"speed_std": (0.2 * 1.101, "std")}, "speed_std = 0.2202, recorded 0.2 (must be within 10 %"),
    ({"speed_std": (0.2 * 0.899, "std")}, "speed_std"),
    ({"overspeed": (0.0701, "overspeed")}, "overspeed = 0.0701, recorded 0.05 (must be at most the recorded value + 2"),
    ({"power_mean": (1.0, "mean")}, "power_mean: nothing recorded"),
])
def test_a_figure_beyond_its_tolerance_fails_naming_it(recorded, figures, named):
    with pytest.raises(AssertionError, match="recorded at abc") as e:
        ref.check("case", figures)
    assert named in str(e.value)


def test_a_case_without_a_record_fails_saying_how_to_record(recorded):
    with pytest.raises(pytest.fail.Exception, match=r"no recorded OpenFAST figures for 'other'.*"
                                                    + ref.RECORD_VARIABLE):
        ref.check("other", {"speed_mean": (1.0, "mean")})


def test_the_shipped_record_says_how_and_when():
    doc = json.loads(ref.REFERENCE.read_text())
    assert "mean within 0.5 %" in doc["how"] and len(doc["cases"]) >= 9
    for case, entry in doc["cases"].items():
        rec = entry["recorded"]
        assert len(rec["commit"].split()[0]) == 40 and rec["command"].startswith(ref.RECORD_VARIABLE), case
        assert rec["openfast"].startswith("OpenFAST-v") and rec["utc"].startswith("20"), case
        assert all(f["kind"] in ref.TOLERANCES for f in entry["figures"].values()), case
