"""The controller study (discon_py.study.runner, report, engines): end to end on tiny grids."""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from conftest import PARAMS

from discon_py import cli
from discon_py.sim.metrics import METRIC_NAMES
from discon_py.study import executors, runner as study
from discon_py.cli_values import parse_seeds, parse_speeds
from discon_py.study.command import parse_controllers, study_seeds
from discon_py.study.executors import EngineError
from discon_py.study.report import evaluate_findings, read_cases_csv
from discon_py.study.runner import StudySpec, run_study
from discon_py.tuning import variants

USFLOWT = str(PARAMS / "usflowt.yaml")


def _same(a: list[dict], b: list[dict]) -> bool:
    """Rows equal bit for bit (NaN equal to NaN)."""
    if len(a) != len(b):
        return False
    for x, y in zip(a, b):
        if x.keys() != y.keys():
            return False
        for k in x:
            u, v = x[k], y[k]
            if isinstance(u, float) and math.isnan(u):
                if not (isinstance(v, float) and math.isnan(v)):
                    return False
            elif u != v:
                return False
    return True


# ----------------------------------------------------------------- end to end
def test_cli_study_writes_the_report(tmp_path, capsys):
    out = tmp_path / "report"
    code = cli.main(["study", USFLOWT, "-o", str(out), "--speeds", "12,20", "--seeds", "1", "--duration", "300",
                     "--controllers", "Baseline,Detune + Comp", "--engine", "serial", "--no-progress"])
    assert code == 0
    printed = capsys.readouterr().out
    assert "ran 4 cases" in printed and "finding 3:" in printed
    for name in ("cases.csv", "summary.md", "report.md", "study.json", "fig4_detuning.png",
                 "fig6_parallel_compensation.png", "fig7_platform_control.png", "fig8_mean_power.png"):
        assert (out / name).is_file(), name
    for png in out.glob("*.png"):
        data = png.read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000
    rows = read_cases_csv(out / "cases.csv")
    assert [(r["controller"], r["wind_speed"], r["seed"]) for r in rows] == [
        ("baseline", 12.0, 1), ("baseline", 20.0, 1), ("detune_comp", 12.0, 1), ("detune_comp", 20.0, 1)]
    header = (out / "cases.csv").read_text().splitlines()[0]
    assert "speed_std [-]" in header and "tower_del [N m]" in header and "power_mean [W]" in header
    for r in rows:
        assert r["status"] == "ok" and r["kept_seconds"] == pytest.approx(100.0)
        assert 0.0 < r["speed_std"] < 0.5 and 0.0 < r["speed_max"] < 1.0
        assert 5e6 < r["power_mean"] < 1.2e7 and r["pitch_travel"] > 0.0 and r["tower_del"] > 0.0
    # the tower metrics are normalised by the Baseline's mean moment at 12 m/s (seed 1 here)
    base12 = rows[0]
    for r in rows:
        assert r["tower_std"] == pytest.approx(r["tower_std_moment"] / base12["tower_mean_moment"], rel=1e-12)
        assert r["tower_max"] == pytest.approx(r["tower_max_moment"] / base12["tower_mean_moment"], rel=1e-12)
    # the summary table holds the aggregates of the CSV
    summary = (out / "summary.md").read_text()
    assert "| Baseline |" in summary and "| Detune + Comp |" in summary and "N_eq = 1 per second" in summary
    line = next(x for x in summary.splitlines() if x.startswith("| Detune + Comp |"))
    cells = [c.strip() for c in line.strip("|").split("|")]
    dc = [r for r in rows if r["controller"] == "detune_comp"]
    assert float(cells[1]) == pytest.approx(np.mean([r["speed_std"] for r in dc]), abs=6e-5)
    assert float(cells[2]) == pytest.approx(max(r["speed_max"] for r in dc), abs=6e-5)
    assert float(cells[7]) == pytest.approx(np.mean([r["power_mean"] for r in dc]) / 1e6, abs=6e-4)
    # the report: set-up, findings computed from the metrics, figures
    text = (out / "report.md").read_text()
    for k in range(1, 6):
        assert f"### Finding {k}:" in text
    assert "![fig7_platform_control](fig7_platform_control.png)" in text
    assert "simulated platform pitch mode: 0.233 rad/s (27.0 s), linear damping 3.0 % of critical" in text
    facts = json.loads((out / "study.json").read_text())
    assert facts["cases"] == 4 and facts["speeds"] == [12.0, 20.0] and facts["seeds"] == [1]
    verdicts = [f.verdict for f in evaluate_findings(rows)]
    assert [f["verdict"] for f in facts["findings"]] == verdicts
    assert verdicts[0] == "not tested" and verdicts[2] in ("confirmed", "not confirmed")
    f3 = facts["findings"][2]["checks"][0]
    assert f3["passed"] == all(r["overspeed"] <= 0.2 for r in dc)


def test_engines_give_bit_identical_results():
    """serial, local process pool and a local Dask cluster: the same rows, bit for bit."""
    from discon_py.params.parameter_file import load
    ps = load(USFLOWT)
    spec = StudySpec(speeds=(14.0,), seeds=(1, 2), duration=260.0, controllers=("baseline", "torque_comp"))
    serial = run_study(ps, spec, engine="serial", progress=False)
    process = run_study(ps, spec, engine="process", workers=2, progress=False)
    assert _same(serial.rows, process.rows)
    assert _same(serial.reference_rows, process.reference_rows) and len(serial.reference_rows) == 2
    pytest.importorskip("distributed")
    dask = run_study(ps, spec, engine="dask", workers=2, progress=False)
    assert _same(serial.rows, dask.rows)
    assert serial.tower_normaliser == process.tower_normaliser == dask.tower_normaliser
    assert "Dask" in dask.engine and "process pool" in process.engine
    assert all(r["status"] == "ok" for r in serial.rows) and len(serial.rows) == 4


def test_the_mpi_engine_runs_the_study_under_mpiexec(tmp_path):
    """`mpiexec -n 3 python -m mpi4py.futures -m discon_py.cli study ... --engine mpi` (how a cluster runs the
    study) writes the same cases as the serial engine on the same grid."""
    import shutil
    import subprocess
    import sys
    pytest.importorskip("mpi4py", reason="the MPI engine needs mpi4py and an MPI: pip install mpi4py mpich "
                                         "(make test does)")
    mpiexec = shutil.which("mpiexec", path=str(Path(sys.executable).parent)) or shutil.which("mpiexec")
    if mpiexec is None:
        pytest.skip("no mpiexec: pip install mpich (make test does), or put an MPI's mpiexec on PATH")
    grid = ["--speeds", "14", "--n-seeds", "2", "--duration", "260", "--controllers", "baseline,torque_comp",
            "--no-progress"]
    proc = subprocess.run([mpiexec, "-n", "3", sys.executable, "-m", "mpi4py.futures", "-m", "discon_py.cli",
                           "study", str(USFLOWT), "-o", str(tmp_path / "mpi"), "--engine", "mpi", *grid],
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    assert cli.main(["study", str(USFLOWT), "-o", str(tmp_path / "serial"), "--engine", "serial", *grid]) == 0
    mpi, serial = (read_cases_csv(tmp_path / d / "cases.csv") for d in ("mpi", "serial"))
    assert len(mpi) == 4 and all(r["status"] == "ok" for r in mpi)
    assert _same(mpi, serial)
    assert json.loads((tmp_path / "mpi" / "study.json").read_text())["engine"].startswith("MPI pool")


def test_engine_errors_are_clear():
    with pytest.raises(EngineError, match="unknown engine 'gpu'"):
        with executors.open_executor("gpu"):
            pass
    with pytest.raises(EngineError, match="needs --engine dask"):
        with executors.open_executor("process", scheduler="tcp://localhost:8786"):
            pass
    with pytest.raises(EngineError, match="--workers must be >= 1"):
        with executors.open_executor("serial", workers=0):
            pass
    try:
        import mpi4py.futures  # noqa: F401
    except ImportError:
        with pytest.raises(EngineError, match="needs mpi4py"):
            with executors.open_executor("mpi"):
                pass
    with executors.open_executor("serial") as ex:
        assert ex.submit(pow, 2, 10).result() == 1024
        with pytest.raises(ZeroDivisionError):
            ex.submit(divmod, 1, 0).result()


# ------------------------------------------------------------------ the grid
def test_grid_options_and_their_errors():
    assert parse_speeds(None) is None  # each turbine's own grid (tests/test_study_turbines.py)
    assert parse_speeds("12,16") == (12.0, 16.0)
    assert parse_speeds("12:16:2,23") == (12.0, 14.0, 16.0, 23.0)
    assert parse_speeds(["14", "17,20"]) == parse_speeds("14 17 20") == (14.0, 17.0, 20.0)
    # --seeds is a list of seed values in every command; a count is --n-seeds
    assert parse_seeds("2") == (2,) and parse_seeds("3,5") == (3, 5) and parse_seeds(None) is None
    assert parse_seeds(["1001", "1002"]) == parse_seeds("1001,1002") == parse_seeds("1001:1002") == (1001, 1002)
    assert parse_seeds("1001,") == (1001,) and parse_seeds(["1001"]) == (1001,)
    assert study_seeds(None, None) == (1, 2, 3, 4, 5, 6) and study_seeds(None, 3) == (1, 2, 3)
    assert study_seeds(["1001"], None) == (1001,)
    with pytest.raises(ValueError, match="not both"):
        study_seeds(["1001"], 2)
    with pytest.raises(ValueError, match="--n-seeds must be >= 1"):
        study_seeds(None, 0)
    with pytest.raises(ValueError, match="--seeds: 'x' is not a seed"):
        parse_seeds("1,x")
    with pytest.raises(ValueError, match="--speeds: 'fast' is not a wind speed"):
        parse_speeds("12 fast")
    assert parse_controllers("Detune + Comp + Ptfm, cable") == ("detune_comp_ptfm", "cable")
    assert len(parse_controllers(None)) == 10
    assert StudySpec(speeds=study.SPEEDS).n_cases == 780 and len(study.SPEEDS) == 13
    with pytest.raises(ValueError, match="the wind speeds are the turbine's"):
        StudySpec().n_cases  # noqa: B018
    with pytest.raises(ValueError, match="unknown controller"):
        parse_controllers("fuzzy")
    with pytest.raises(ValueError, match="end is below its start"):
        parse_seeds("5:3")
    with pytest.raises(ValueError, match="must exceed the discarded transient"):
        StudySpec(duration=150.0)
    with pytest.raises(ValueError, match="ballast mode must be one of"):
        StudySpec(ballast_mode="sometimes")
    with pytest.raises(ValueError, match="wind speeds must be positive"):
        StudySpec(speeds=(-3.0,))


def test_cli_study_rejects_a_bad_grid(tmp_path, capsys):
    code = cli.main(["study", USFLOWT, "-o", str(tmp_path / "x"), "--controllers", "nonsense", "--engine", "serial"])
    assert code == 2 and "unknown controller 'nonsense'" in capsys.readouterr().err
    assert not (tmp_path / "x").exists()


# ------------------------------------------------- platform actuators in the loop
def test_cable_controllers_are_stable_and_the_ballast_levels_the_platform(usflowt):
    """With the lag-aware cable tuning the Cable and Detune + Comp + Ptfm controllers run healthy
    800 s cases (24 m/s, where the Baseline runs healthy too) and hold the platform level; the closed-loop ballast takes over a large share of
    the thrust moment within the case; the a-priori ballast holds the levelling moment fixed."""
    names = ("baseline", "ballast", "cable", "detune_comp_ptfm")
    resolved, _ = study.resolve_controllers(usflowt, names)
    spec = StudySpec(speeds=(24.0,), seeds=(3,), controllers=names)
    tasks = study.plan_tasks(usflowt, spec, resolved)
    assert [(t.wind_speed, t.roles) for t in tasks] == [(24.0, ("study",) * 4), (12.0, ("reference",))]
    task = tasks[0]
    rows, _ = study.run_task(task)
    by = {r["controller"]: r for r in rows}
    assert all(r["status"] == "ok" and r["fault_steps"] == 0 for r in rows)
    base = by["baseline"]
    for c in ("cable", "detune_comp_ptfm"):
        r = by[c]
        assert abs(r["platform_pitch_mean"]) < math.radians(0.1) < base["platform_pitch_mean"]
        assert r["platform_pitch_std"] < math.radians(0.1)
        assert r["cable_max"] < 0.9 * usflowt["cable_moment_max"]  # not saturated
        assert r["tower_std_moment"] < base["tower_std_moment"]
        # the physical lines: taut and below the brake's slip load throughout
        assert 0.0 < r["cable_tension_min"] < usflowt["cable_pretension"] < r["cable_tension_max"]
        assert r["cable_tension_max"] < usflowt["cable_tension_max"]
    thrust_moment = usflowt["pitch_stiffness"] * base["platform_pitch_mean"]
    ballast = by["ballast"]
    assert ballast["ballast_effort"] > 0.5 * thrust_moment
    assert ballast["platform_pitch_mean"] < 0.5 * base["platform_pitch_mean"] and ballast["ballast_mode"] == "closed_loop"
    assert by["detune_comp_ptfm"]["ballast_effort"] > 0.1 * thrust_moment  # shares the mean moment with the cable
    # the water the pumps moved: at least the water now held (M_b / (g l_b)), at most the pump rate x the window
    lever = 9.80665 * 1.5 * usflowt["ballast_column_radius"]
    assert ballast["ballast_mass_moved"] > 0.5 * thrust_moment / lever
    assert ballast["ballast_mass_moved"] < usflowt["ballast_pump_rate_max"] * ballast["kept_seconds"]
    assert base["ballast_mass_moved"] == 0.0 and by["cable"]["ballast_mass_moved"] == 0.0
    spec = StudySpec(speeds=(24.0,), seeds=(3,), controllers=("ballast",), ballast_mode="a_priori")
    task = study.plan_tasks(usflowt, spec, resolved)[0]
    (prior, *_), _ = study.run_task(task)
    assert prior["ballast_mode"] == "a_priori" and prior["ballast_travel"] == 0.0 and prior["ballast_mass_moved"] == 0.0
    from discon_py.plant.model import Plant
    steady = Plant.from_parameters(usflowt).equilibrium(24.0)
    assert prior["ballast_effort"] == pytest.approx(usflowt["thrust_lever"] * steady.thrust, rel=1e-12)


# ------------------------------------------------------------------ findings
def _rows(speeds, values):
    """Synthetic rows: values[controller](speed) -> dict of metrics."""
    out = []
    for c, f in values.items():
        for v in speeds:
            r = dict.fromkeys(METRIC_NAMES, 0.0)
            r.update(controller=c, label=variants.label(c), wind_speed=v, seed=1, status="ok", role="study")
            r.update(f(v))
            out.append(r)
    return out


def test_findings_follow_the_metrics_not_fixed_text():
    speeds = (12.0, 13.0, 14.0, 20.0, 22.0, 24.0)
    low = lambda v: v <= 14  # noqa: E731

    def m(std_low, std_high, peak_low, peak_high, tower=1.0, power=1.0e7):
        return lambda v: dict(speed_std=std_low if low(v) else std_high, speed_max=peak_low if low(v) else peak_high,
                              overspeed=peak_low if low(v) else peak_high, tower_std=tower, tower_max=3 * tower,
                              power_mean=power)

    paper_like = {
        "baseline": m(0.10, 0.06, 0.25, 0.30, tower=1.0, power=9.5e6),
        "detuned": m(0.09, 0.07, 0.24, 0.31),
        "scheduled_detuned": m(0.095, 0.06, 0.24, 0.29),
        "pitch_comp": m(0.098, 0.05, 0.27, 0.25),
        "torque_comp": m(0.07, 0.055, 0.20, 0.28),
        "dual_comp": m(0.072, 0.045, 0.20, 0.22),
        "detune_comp": m(0.06, 0.03, 0.15, 0.12, power=9.9e6),
        "ballast": m(0.10, 0.06, 0.25, 0.30, tower=0.8),
        "cable": m(0.10, 0.06, 0.25, 0.30, tower=0.6),
        "detune_comp_ptfm": m(0.06, 0.03, 0.15, 0.12, tower=0.5, power=9.9e6),
    }
    verdicts = [f.verdict for f in evaluate_findings(_rows(speeds, paper_like))]
    assert verdicts == ["confirmed"] * 5
    # Detune + Comp overspeeds once at 24 m/s: finding 3 flips, the others stay
    broken = dict(paper_like, detune_comp=lambda v: dict(m(0.06, 0.03, 0.15, 0.12)(v),
                                                         **({"overspeed": 0.25} if v == 24.0 else {})))
    f = evaluate_findings(_rows(speeds, broken))
    assert [x.verdict for x in f] == ["confirmed", "confirmed", "not confirmed", "confirmed", "confirmed"]
    assert "1 of 6 cases above the threshold" in f[2].checks[0].evidence
    # equal power everywhere: finding 5 not confirmed; a heavier cable tower load: finding 4 partly
    flat = {c: (lambda g: (lambda v: dict(g(v), power_mean=1.0e7)))(g) for c, g in paper_like.items()}
    flat["cable"] = m(0.10, 0.06, 0.25, 0.30, tower=1.2)
    f = evaluate_findings(_rows(speeds, flat))
    assert f[4].verdict == "not confirmed" and f[3].verdict == "partly confirmed"
    # a grid without high winds cannot test the high-wind criteria
    f = evaluate_findings(_rows((12.0, 13.0), paper_like))
    assert f[0].verdict == "confirmed where tested" and f[0].checks[2].passed is None


def test_figures_are_titled_with_the_turbine(tmp_path, monkeypatch):
    """Each figure's title names the turbine above the figure's name and what it shows (the loop over
    the figures once reused the turbine's name for its own, so the name never reached a figure)."""
    import matplotlib.figure

    from discon_py.study.report import FIGURES, plot_figures
    titles = {}
    save = matplotlib.figure.Figure.savefig

    def recording_savefig(fig, path, *args, **kwargs):
        titles[Path(path).name] = fig.axes[0].get_title()
        return save(fig, path, *args, **kwargs)

    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", recording_savefig)
    controllers = sorted({c for _, group, _ in FIGURES.values() for c in group})
    rows = [{"controller": c, "label": c, "wind_speed": v, "seed": 1, "status": "ok",
             **{m: 0.1 for m in METRIC_NAMES}} for c in controllers for v in (14.0, 20.0)]
    written = plot_figures(rows, tmp_path, 12.0, "USFLOWT 10 MW")
    assert [p.name for p in written] == list(FIGURES)
    for name, (figure, _, kind) in FIGURES.items():
        assert titles[name].splitlines() == [
            "USFLOWT 10 MW", figure + {"speed": ": speed STD (solid), max (dashed)",
                                       "tower": ": tower-base moment STD (solid), max (dashed)",
                                       "power": ""}[kind]], titles[name]
    titles.clear()
    plot_figures(rows, tmp_path, 12.0)
    assert titles["fig4_detuning.png"] == "Fig. 4: detuning: speed STD (solid), max (dashed)"
    assert titles["fig8_mean_power.png"] == "Fig. 8: mean power"


def test_the_report_names_what_the_plant_simulates():
    """The report's set-up says what the built-in plant of the turbine simulates (USFLOWT: pitch only, a
    rigid tower, still water; the IEA 15 MW file: surge, the tower mode and its sea too)."""
    from discon_py.params.parameter_file import load
    from discon_py.study.report.markdown import simulated_plant
    from discon_py.study.runner import plant_facts
    usflowt = simulated_plant(plant_facts(load(USFLOWT)))
    assert usflowt.startswith("platform pitch of eq:ptfm, rigid tower,") and usflowt.endswith("; no waves"), usflowt
    iea = simulated_plant(plant_facts(load(PARAMS / "iea15mw_volturnus.yaml")))
    assert iea.startswith("platform pitch of eq:ptfm and surge, the tower's first fore-aft mode,") and \
        iea.endswith("; first-order waves on surge and pitch"), iea
