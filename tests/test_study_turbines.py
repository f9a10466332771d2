"""The study on several turbines (issue 16): each turbine's own grid, skipped controllers with
their reasons, findings per turbine and the cross-turbine report; tiny grids, short cases."""
from __future__ import annotations

import json
import math
import re
from types import SimpleNamespace

import pytest
from conftest import PARAMS

from discon_py import cli
from discon_py.errors import StudyError
from discon_py.params.parameter_file import load
from discon_py.quantities import Quantity
from discon_py.sim import metrics as sim_metrics
from discon_py.sim.metrics import METRIC_NAMES
from discon_py.study import cross_turbine, grid, report, runner as study
from discon_py.study.grid import PAPER_BANDS, Bands, turbine_grid
from discon_py.study.report import evaluate_findings, read_cases_csv
from discon_py.study.runner import StudySpec
from discon_py.tuning import variants

FILES = ("usflowt", "iea15mw_volturnus", "nrel5mw_oc3")
#: a tiny, fast grid: 60 s kept of 120 s cases
TINY = dict(seeds=(1,), duration=120.0, discard=60.0, speed_step=12)


@pytest.fixture(scope="module")
def turbines():
    return {f: load(PARAMS / f"{f}.yaml") for f in FILES}


# -------------------------------------------------------------- the grid
def test_each_turbine_gets_its_own_grid_from_its_rated_and_cut_out_speeds(turbines):
    g = turbine_grid(turbines["usflowt"])
    assert g.speeds == tuple(float(v) for v in range(12, 25)) == study.SPEEDS  # the paper's grid
    assert g.reference_speed == 12.0 and g.bands == PAPER_BANDS == Bands(14.0, 20.0)
    g = turbine_grid(turbines["iea15mw_volturnus"])  # rated 10.74 m/s
    assert g.speeds == tuple(float(v) for v in range(11, 25))
    assert g.reference_speed == 11.0 and g.bands == Bands(13.0, 20.0)
    assert g.bands.low(g.speeds) == [11.0, 12.0, 13.0] and g.bands.high(g.speeds)[0] == 20.0
    assert "rated 10.74 m/s" in g.describe() and "tower normaliser at 11 m/s" in g.describe()
    assert turbine_grid(turbines["nrel5mw_oc3"]).speeds == study.SPEEDS
    # a turbine of another class: rated 9.2 m/s, cut-out 21 m/s
    g = turbine_grid(turbines["usflowt"].replace(rated_wind_speed=9.2, cut_out_wind_speed=21.0))
    assert g.speeds == tuple(float(v) for v in range(10, 21)) and g.reference_speed == 10.0
    assert g.bands == Bands(10.0 + grid.LOW_BAND_SPAN, 21.0 - grid.HIGH_BAND_DEPTH) == Bands(12.0, 16.0)
    with pytest.raises(ValueError, match=r"usflowt.yaml: turbine.rated_wind_speed \(24.5 m/s\) and "
                                         r"turbine.cut_out_wind_speed \(25 m/s\) leave no integer"):
        turbine_grid(turbines["usflowt"].replace(rated_wind_speed=24.5))


def test_a_spec_takes_the_turbine_grid_where_it_leaves_it_open(turbines):
    iea = turbine_grid(turbines["iea15mw_volturnus"])
    spec = StudySpec().on_turbine(turbine_grid(turbines["usflowt"]))
    assert spec.n_cases == 780 and spec.reference_speed == 12.0 and spec.bands == PAPER_BANDS
    spec = StudySpec().on_turbine(iea)
    assert spec.speeds[0] == 11.0 and spec.n_cases == 10 * 14 * 6 and spec.reference_speed == 11.0
    assert StudySpec(speed_step=12).on_turbine(iea).speeds == (11.0, 23.0)
    assert StudySpec(speed_step=4).on_turbine(iea).speeds == (11.0, 15.0, 19.0, 23.0)
    # given speeds, reference speed and bands are kept
    spec = StudySpec(speeds=(14.0, 18.0), reference_speed=14.0, bands=Bands(15.0, 18.0)).on_turbine(iea)
    assert spec.speeds == (14.0, 18.0) and spec.reference_speed == 14.0 and spec.bands == Bands(15.0, 18.0)
    assert "the turbine's own wind speeds (every 4 m/s)" in StudySpec(speed_step=4).describe()
    with pytest.raises(ValueError, match="either wind speeds or a speed step"):
        StudySpec(speeds=(12.0,), speed_step=2)
    with pytest.raises(ValueError, match="speed step must be a whole number"):
        StudySpec(speed_step=0)


def test_the_reference_baseline_runs_at_the_turbines_reference_speed(turbines):
    ps = turbines["iea15mw_volturnus"]
    resolved, _ = study.resolve_controllers(ps, ["baseline", "torque_comp"])
    tasks = study.plan_tasks(ps, StudySpec(speeds=(17.0,), seeds=(1,), controllers=("torque_comp",)), resolved)
    assert [(t.wind_speed, t.roles, [c for c, _ in t.controllers]) for t in tasks] == [
        (17.0, ("study",), ["torque_comp"]), (11.0, ("reference",), ["baseline"])]


# ------------------------------------------------------ skipped controllers
def test_controllers_without_their_actuator_are_skipped_with_the_reason(turbines):
    ps = turbines["usflowt"].replace(ballast_moment_max=0.0)
    names = ["baseline", "ballast", "cable", "detune_comp_ptfm"]
    c = study.tune_controllers(ps, names)
    assert list(c.resolved) == ["baseline", "cable"] and list(c.skipped) == ["ballast", "detune_comp_ptfm"]
    assert c.skipped["ballast"] == f"{ps.source}: no ballast actuator (actuators.ballast_moment_max = 0; > 0 needed)"
    assert c.skipped["detune_comp_ptfm"] == c.skipped["ballast"]
    assert c.resolved["cable"]["cable_control"] and not c.resolved["baseline"]["cable_control"]
    ps = turbines["usflowt"].replace(cable_moment_max=0.0, cable_length_rate_max=0.0)
    c = study.tune_controllers(ps, names)
    assert list(c.skipped) == ["cable", "detune_comp_ptfm"]
    assert "controller.cable.moment_max = 0 (> 0 needed)" in c.skipped["cable"]
    assert "actuators.cable_length_rate_max = 0 (> 0 needed)" in c.skipped["cable"]
    with pytest.raises(StudyError, match="Cable: " + re.escape(f"{ps.source}: no cable actuator")):
        study.resolve_controllers(ps, names)
    # a turbine on which no requested controller can run is refused before any case runs
    with pytest.raises(StudyError, match=re.escape(f"{ps.source}: none of the requested controllers can run on "
                                                   f"this turbine: Cable: {ps.source}: no cable actuator")):
        study.run_studies([(turbines["usflowt"], StudySpec(controllers=("baseline",), **TINY)),
                           (ps, StudySpec(controllers=("cable",), **TINY))], engine="serial", progress=False)


def test_a_shared_tuning_gives_the_variants_own_parameters(turbines):
    """Baseline, Ballast and Cable share one tuning: each is still exactly variants.resolve."""
    ps = turbines["usflowt"]
    c = study.tune_controllers(ps, ["baseline", "ballast", "cable"])
    for name in ("baseline", "ballast", "cable"):
        assert c.resolved[name].values == variants.resolve(ps, name).values


def test_a_refusing_tuning_skips_its_controllers_and_the_report_says_why(turbines, monkeypatch, tmp_path):
    from discon_py.errors import TuningError
    from discon_py.tuning import gains

    real = gains.tune_parameters

    def refuse_scheduled(ps, **kw):
        if kw.get("pi_mode") == "scheduled":
            raise TuningError("omega_pi_low > omega_pi_high (synthetic refusal)")
        return real(ps, **kw)

    monkeypatch.setattr(gains, "tune_parameters", refuse_scheduled)
    spec = StudySpec(controllers=("baseline", "scheduled_detuned", "detune_comp"), **TINY)
    ps = turbines["nrel5mw_oc3"]
    result = study.run_study(ps, spec, engine="serial", progress=False)
    assert list(result.skipped) == ["scheduled_detuned", "detune_comp"]
    assert result.skipped["detune_comp"] == (f"{ps.source}: the tuning refuses Detune + Comp (pi_mode scheduled, "
                                             f"compensation dual): omega_pi_low > omega_pi_high (synthetic refusal)")
    assert result.spec.controllers == ("baseline",) and {r["controller"] for r in result.rows} == {"baseline"}
    report.write_report(result, tmp_path)
    text = (tmp_path / "report.md").read_text()
    assert "## Skipped controllers" in text and "(synthetic refusal)" in text
    assert "| Detune + Comp | scheduled | dual | none | skipped (see below) |" in text
    facts = json.loads((tmp_path / "study.json").read_text())
    assert facts["skipped"] == result.skipped
    f3 = facts["findings"][2]
    assert f3["verdict"] == "not tested" and f3["checks"][0]["passed"] is None
    assert f3["checks"][0]["evidence"].startswith(f"skipped on this turbine: Detune + Comp ({ps.source}: "
                                                  f"the tuning refuses")


# --------------------------------------------------------- per-turbine findings
def _rows(speeds, values):
    out = []
    for c, f in values.items():
        for v in speeds:
            r = dict.fromkeys(METRIC_NAMES, 0.0)
            r.update(controller=c, label=variants.label(c), wind_speed=v, seed=1, status="ok", role="study")
            r.update(f(v))
            out.append(r)
    return out


def test_findings_use_the_turbines_bands():
    """The same metrics on 11-24 m/s: Detuned is better at 11-13 m/s and much worse at 14 m/s, so the
    IEA 15 MW's band (up to 13 m/s) confirms its check and the paper's band (up to 14 m/s) does not;
    the PI-only overspeed at 19 m/s counts with a high band from 19 m/s only."""
    speeds = tuple(float(v) for v in range(11, 25))

    def m(std, peak):
        return lambda v: dict(speed_std=std(v), speed_max=peak(v), overspeed=peak(v), tower_std=1.0, tower_max=3.0,
                              power_mean=1e7)

    values = {"baseline": m(lambda v: 0.10, lambda v: 0.50 if v == 19.0 else 0.30),
              "detuned": m(lambda v: 0.09 if v <= 13 else (0.20 if v == 14 else 0.10), lambda v: 0.30),
              "scheduled_detuned": m(lambda v: 0.09, lambda v: 0.30)}
    rows = _rows(speeds, values)
    paper = evaluate_findings(rows)[0]
    iea = evaluate_findings(rows, Bands(13.0, 20.0))[0]
    early_high = evaluate_findings(rows, Bands(13.0, 19.0))[0]
    assert [c.passed for c in paper.checks] == [False, True, True] and paper.verdict == "partly confirmed"
    assert [c.passed for c in iea.checks] == [True, True, True] and iea.verdict == "confirmed"
    assert [c.passed for c in early_high.checks] == [True, True, False]
    assert "at 11-13 m/s" in iea.checks[0].criterion and "at 11-14 m/s" in paper.checks[0].criterion
    assert "Baseline 50.0 %" in early_high.checks[2].evidence
    assert [c.name for c in iea.checks] == list(report.CHECK_NAMES[1])
    # a study result's findings use its turbine's bands (the spec's, from turbine_grid)
    result = SimpleNamespace(rows=rows, spec=StudySpec(speeds=speeds, bands=Bands(13.0, 20.0)), skipped={})
    assert [c.passed for c in report.result_findings(result)[0].checks] == [True, True, True]
    assert report.findings_digest(result)[0] == "finding 1: confirmed"
    # a controller the turbine skipped: its criteria are not tested, with the reason
    f4 = evaluate_findings(rows, Bands(13.0, 20.0), skipped={"ballast": "no ballast actuator (x = 0)"})[3]
    assert f4.checks[0].passed is None
    assert f4.checks[0].evidence == "skipped on this turbine: Ballast (no ballast actuator (x = 0))"
    assert f4.checks[1].evidence == "not run: Cable"


def test_the_report_keeps_metrics_added_later_and_tolerates_missing_ones(monkeypatch, tmp_path):
    extra = Quantity("cable_tension_max", "N", "max cable tension (a metric the simulator adds later)")
    monkeypatch.setattr(sim_metrics, "METRICS", sim_metrics.METRICS + (extra,))
    rows = _rows((12.0, 13.0), {"baseline": lambda v: {"cable_tension_max": 1e6 * v, "surge_std": 0.5 * v}})
    del rows[0]["speed_std"]
    a = report.aggregate(rows, "baseline")
    assert a["cable_tension_max"] == 13e6  # a *_max metric: the maximum over the cases
    assert math.isnan(report.aggregate(rows, "baseline", 12.0)["speed_std"])
    assert a["speed_std"] == 0.0
    path = report.write_cases_csv(rows, tmp_path / "cases.csv")
    header = path.read_text().splitlines()[0]
    assert header.endswith("cable_tension_max [N]")
    back = read_cases_csv(path)
    assert back[1]["cable_tension_max"] == 13e6 and math.isnan(back[0]["speed_std"])


# ------------------------------------------------------------- several files
def _same(a: list[dict], b: list[dict]) -> bool:
    """Rows equal bit for bit (NaN equal to NaN)."""
    def key(r):
        return {k: ("nan" if isinstance(v, float) and math.isnan(v) else v) for k, v in r.items()}
    return len(a) == len(b) and all(key(x) == key(y) for x, y in zip(a, b))


def test_run_studies_gives_each_turbine_what_it_gives_alone(turbines):
    spec = StudySpec(controllers=("baseline", "torque_comp"), **TINY)
    both = study.run_studies([(turbines["usflowt"], spec), (turbines["iea15mw_volturnus"], spec)],
                             engine="process", workers=2, progress=False)
    alone = study.run_study(turbines["iea15mw_volturnus"], spec, engine="serial", progress=False)
    assert [r.params_source for r in both] == [str(turbines[f].source) for f in FILES[:2]]
    assert [[(r["controller"], r["wind_speed"]) for r in res.rows] for res in both] == [
        [("baseline", 12.0), ("baseline", 24.0), ("torque_comp", 12.0), ("torque_comp", 24.0)],
        [("baseline", 11.0), ("baseline", 23.0), ("torque_comp", 11.0), ("torque_comp", 23.0)]]
    assert _same(both[1].rows, alone.rows) and both[1].tower_normaliser == alone.tower_normaliser
    assert both[0].turbines_in_run == 2 and both[0].wall_seconds == both[1].wall_seconds
    iea = both[1]
    base11 = next(r for r in iea.rows if r["controller"] == "baseline" and r["wind_speed"] == 11.0)
    assert iea.tower_normaliser == base11["tower_mean_moment"] and iea.reference_speed == 11.0


def _table(text: str, heading: str) -> list[list[str]]:
    block = text.split(heading, 1)[1].split("\n\n", 2)[1]
    return [[c.strip() for c in line.strip("|").split("|")] for line in block.splitlines()[2:]]


def test_cli_study_on_three_files_writes_one_section_per_turbine(turbines, tmp_path, capsys):
    """The three shipped turbines, one of them (the NREL 5 MW, as a copy) without a ballast: the
    cross-turbine report's verdicts are those computed from each turbine's cases on its bands."""
    nrel = tmp_path / "files" / "nrel5mw_oc3.yaml"
    nrel.parent.mkdir()
    turbines["nrel5mw_oc3"].replace(ballast_moment_max=0.0).write(nrel)
    files = [str(PARAMS / "usflowt.yaml"), str(PARAMS / "iea15mw_volturnus.yaml"), str(nrel)]
    out = tmp_path / "all"
    code = cli.main(["study", *files, "-o", str(out), "--speed-step", "12", "--seeds", "1", "--duration", "120",
                     "--transient", "60", "--controllers", "baseline,detuned,ballast,cable", "--engine", "serial",
                     "--no-progress"])
    assert code == 0
    printed = capsys.readouterr().out
    assert "nrel5mw_oc3: skipped Ballast: " in printed and "actuators.ballast_moment_max = 0" in printed
    assert "iea15mw_volturnus: finding 4:" in printed and "ran 22 cases in" in printed
    for stem in FILES:
        assert (out / stem / "report.md").is_file() and (out / stem / "fig4_detuning.png").is_file()
    rows = read_cases_csv(out / "cases.csv")
    got = {}
    for r in rows:
        got.setdefault(r["turbine"], set()).add((r["controller"], r["wind_speed"]))
    assert got["usflowt"] == {(c, v) for c in ("baseline", "detuned", "ballast", "cable") for v in (12.0, 24.0)}
    assert got["iea15mw_volturnus"] == {(c, v) for c in ("baseline", "detuned", "ballast", "cable")
                                        for v in (11.0, 23.0)}
    assert got["nrel5mw_oc3"] == {(c, v) for c in ("baseline", "detuned", "cable") for v in (12.0, 24.0)}
    # the IEA 15 MW's tower metrics are normalised at its own reference speed, 11 m/s
    iea = [r for r in rows if r["turbine"] == "iea15mw_volturnus"]
    ref = next(r for r in iea if r["controller"] == "baseline" and r["wind_speed"] == 11.0)["tower_mean_moment"]
    assert all(r["tower_std"] == pytest.approx(r["tower_std_moment"] / ref, rel=1e-12) for r in iea)
    # every verdict in the report is the one computed here from that turbine's cases on its bands
    facts = json.loads((out / "verdicts.json").read_text())
    bands = {t["key"]: Bands(**t["bands"]) for t in facts["turbines"]}
    assert bands == {"usflowt": Bands(14.0, 20.0), "iea15mw_volturnus": Bands(13.0, 20.0),
                     "nrel5mw_oc3": Bands(14.0, 20.0)}
    skipped = {t["key"]: t["skipped"] for t in facts["turbines"]}
    assert list(skipped["nrel5mw_oc3"]) == ["ballast"] and skipped["usflowt"] == skipped["iea15mw_volturnus"] == {}
    expected = {k: evaluate_findings([r for r in rows if r["turbine"] == k], bands[k], skipped[k]) for k in bands}
    text = (out / "report.md").read_text()
    table = _table(text, "## Verdicts across turbines")
    assert [row[0] for row in table] == ["1", "2", "3", "4", "5"]
    for j, row in enumerate(table):
        assert row[2:] == [expected[k][j].verdict for k in FILES]
    checks = _table(text, "## Criteria across turbines")
    assert len(checks) == sum(len(v) for v in report.CHECK_NAMES.values())
    ballast_row = next(row for row in checks if row[1] == "Ballast: lower tower STD and max")
    assert ballast_row[4] == "not tested" and ballast_row[2] in ("yes", "no")
    # one section per turbine, each with its own grid and the skipped controller's reason
    for name in ("## USFLOWT (DTU 10 MW on SpiderFLOAT, assumed platform) (`usflowt`)",
                 "## IEA 15 MW on VolturnUS-S (`iea15mw_volturnus`)", "## NREL 5 MW on OC3-Hywind spar (`nrel5mw_oc3`)"):
        assert name in text
    iea_section = text.split("(`iea15mw_volturnus`)", 1)[1].split("\n## ", 1)[0]
    assert "grid 11-24 m/s (14 speeds), tower normaliser at 11 m/s, just above rated = up to 13 m/s" in iea_section
    assert "Baseline mean at 11 m/s" in iea_section and "at 11 m/s below the Baseline's" in iea_section
    nrel_section = text.split("(`nrel5mw_oc3`)", 1)[1]
    assert re.search(r"- Ballast: \S*nrel5mw_oc3.yaml: no ballast actuator \(actuators.ballast_moment_max = 0",
                     nrel_section)
    own = json.loads((out / "iea15mw_volturnus" / "study.json").read_text())
    assert own["reference_speed"] == 11.0 and own["speeds"] == [11.0, 23.0]
    assert [f["verdict"] for f in own["findings"]] == [f.verdict for f in expected["iea15mw_volturnus"]]


def test_cli_study_refuses_files_whose_reports_would_collide(tmp_path, capsys):
    code = cli.main(["study", str(PARAMS / "usflowt.yaml"), str(PARAMS / "usflowt.yaml"), "-o", str(tmp_path / "x"),
                     "--engine", "serial"])
    assert code == 2 and "share a stem" in capsys.readouterr().err
    assert not (tmp_path / "x").exists()
    assert cross_turbine.turbine_key(type("R", (), {"params_source": "a/b/iea.yaml"})()) == "iea"
