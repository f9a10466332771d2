"""First-order wave excitation (discon_py.plant.waves) and the tower drag, in the plant and the simulator."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from discon_py.errors import ParameterError
from discon_py.params.parameter_file import load
from discon_py.plant import tower_mode, waves
from discon_py.plant.frame import GRAVITY
from discon_py.plant.model import Plant
from discon_py.sim import simulator, wind

ROOT = Path(__file__).resolve().parents[1]
IEA = ROOT / "params" / "iea15mw_volturnus.yaml"
TABLE = ROOT / "src" / "discon_py" / "data" / "IEA-15-240-RWT-UMaineSemi.heading0.3"


@pytest.fixture(scope="module")
def table():
    return waves.ExcitationTable.from_wamit(TABLE)


def test_peak_shape_follows_iec_61400_3():
    assert waves.peak_shape(4.0, 7.0) == 5.0  # Tp / sqrt(Hs) = 3.5
    assert waves.peak_shape(1.1, 8.52) == 1.0  # 8.1: Pierson-Moskowitz
    assert waves.peak_shape(4.0, 9.0) == pytest.approx(math.exp(5.75 - 1.15 * 4.5))


@pytest.mark.parametrize("hs, tp, gamma", [(1.1, 8.52, 0.0), (4.0, 7.0, 0.0), (2.5, 10.0, 3.3)])
def test_jonswap_holds_the_significant_wave_height(hs, tp, gamma):
    omega = np.linspace(1e-3, 10.0, 200_001)
    m0 = np.trapezoid(waves.jonswap(omega, hs, tp, gamma), omega)
    assert 4.0 * math.sqrt(m0) == pytest.approx(hs, rel=0.03)  # IEC's normalisation is approximate
    peak = omega[np.argmax(waves.jonswap(omega, hs, tp, gamma))]
    assert peak == pytest.approx(2.0 * math.pi / tp, rel=1e-3)


def test_wamit_table_is_dimensional_surge_and_pitch_at_heading_zero(table):
    rows = np.loadtxt(TABLE)
    assert table.omega.size == 100 and np.all(np.diff(table.omega) > 0.0)
    period = 2.0 * math.pi / table.omega[40]
    raw = rows[(np.isclose(rows[:, 0], period, rtol=1e-6)) & (rows[:, 2] == 5)][0]
    assert table.pitch[40] == pytest.approx(1025.0 * GRAVITY * complex(raw[5], raw[6]), rel=1e-9)
    surge, pitch = table.at(np.array([0.0, table.omega[40], 100.0]))
    assert surge[0] == 0.0 and pitch[2] == 0.0  # outside the table: no excitation
    assert pitch[1] == table.pitch[40]


def test_a_file_that_is_not_a_wamit_table_names_the_key(tmp_path):
    bad = tmp_path / "bad.3"
    bad.write_text("1 2 3\n4 5 6\n")
    with pytest.raises(ParameterError, match="platform.wave_excitation_file.*7 columns"):
        waves.ExcitationTable.from_wamit(bad)
    with pytest.raises(ParameterError, match="platform.wave_excitation_file"):
        waves.ExcitationTable.from_wamit(tmp_path / "missing.3")


def test_waves_need_an_excitation_file_that_exists(tmp_path):
    ps = load(IEA)
    with pytest.raises(ParameterError, match="platform.wave_excitation_file.*wave_height > 0"):
        ps.replace(wave_excitation_file=None)
    text = IEA.read_text().replace("../src/discon_py/data/", f"{IEA.parent}/../src/discon_py/data/")
    missing = tmp_path / "missing.yaml"
    missing.write_text(text.replace("IEA-15-240-RWT-UMaineSemi.heading0.3", "nothing.3"))
    with pytest.raises(ParameterError, match="platform.wave_excitation_file.*no such file"):
        load(missing)


def test_written_parameter_file_keeps_the_excitation_file_reachable(tmp_path):
    ps = load(IEA)
    (tmp_path / "deeper").mkdir()
    ps.write(tmp_path / "deeper" / "copy.yaml")
    again = load(tmp_path / "deeper" / "copy.yaml")
    assert again.path_of("wave_excitation_file") == ps.path_of("wave_excitation_file")


def test_realisation_is_seeded_and_has_the_spectrum_variance(table):
    a = waves.realise(table, 2.0, 9.0, 0.0, 7, 600.0, -6.0)
    b = waves.realise(table, 2.0, 9.0, 0.0, 7, 600.0, -6.0)
    c = waves.realise(table, 2.0, 9.0, 0.0, 8, 600.0, -6.0)
    np.testing.assert_array_equal(a.elevation, b.elevation)
    assert not np.array_equal(a.elevation, c.elevation)
    assert a.time[-1] >= 600.0 and a.time[1] == pytest.approx(0.05)
    variances = [waves.realise(table, 2.0, 9.0, 0.0, s, 600.0, -6.0).elevation.var() for s in range(24)]
    assert float(np.mean(variances)) == pytest.approx((2.0 / 4.0) ** 2, rel=0.08)


@settings(max_examples=15, deadline=None)
@given(seed=st.integers(0, 2 ** 31 - 1), z_rc=st.floats(-20.0, 20.0), hs=st.floats(0.5, 8.0))
def test_loads_of_the_realised_elevation_are_the_realised_loads(table, seed, z_rc, hs):
    sea = waves.realise(table, hs, 10.0, 0.0, seed, 200.0, z_rc)
    again = waves.from_elevation(table, sea.time, sea.elevation, z_rc)
    scale = np.abs(sea.surge_force).max()
    np.testing.assert_allclose(again.surge_force, sea.surge_force, atol=1e-9 * scale)
    np.testing.assert_allclose(again.pitch_moment, sea.pitch_moment, atol=1e-9 * np.abs(sea.pitch_moment).max())
    # the pitch moment is taken about the pitch centre: M_rc = M_0 - z_rc F_x
    at_swl = waves.realise(table, hs, 10.0, 0.0, seed, 200.0, 0.0)
    np.testing.assert_allclose(sea.pitch_moment, at_swl.pitch_moment - z_rc * at_swl.surge_force,
                               atol=1e-9 * np.abs(at_swl.pitch_moment).max())


def test_simulator_takes_the_parameters_sea_state_by_default():
    ps = load(IEA)
    w = wind.for_turbine(ps, 14.0, 3, 120.0)
    sea = waves.for_turbine(ps, 3, 120.0)
    ts = simulator.simulate(ps, w, 120.0, 0.01)
    assert ts.meta["waves"] == sea.description
    # each row records the excitation at its own time (the plant evaluates it at the step ends)
    np.testing.assert_allclose(ts["wave_pitch_moment"], np.interp(ts.time, sea.time, sea.pitch_moment),
                               rtol=1e-12, atol=1e-6)
    np.testing.assert_allclose(ts["wave_surge_force"], np.interp(ts.time, sea.time, sea.surge_force),
                               rtol=1e-12, atol=1e-6)
    calm = simulator.simulate(ps, w, 120.0, 0.01, waves=None)
    assert calm.meta["waves"] == "still water" and np.all(calm["wave_surge_force"] == 0.0)
    kept = ts.time >= 20.0
    # the waves reach the structure: the tower-base moment moves more, the means stay
    assert ts["tower_base_moment"][kept].std() > 1.02 * calm["tower_base_moment"][kept].std()
    assert ts["platform_pitch"][kept].mean() == pytest.approx(calm["platform_pitch"][kept].mean(), rel=0.02)
    rough = simulator.simulate(ps.replace(wave_height=6.0), w, 120.0, 0.01)
    # a rough sea shakes the platform at the wave periods: its pitch acceleration
    acc = [t["platform_pitch_acceleration"][kept].std() for t in (calm, ts, rough)]
    assert acc[0] < acc[1] < acc[2] and acc[2] > 2.0 * acc[0]


def test_still_water_file_runs_as_before_waves_existed():
    ps = load(ROOT / "params" / "usflowt.yaml")
    assert ps["wave_height"] == 0.0 and waves.for_turbine(ps, 1, 10.0) is None
    w = wind.for_turbine(ps, 16.0, 1, 30.0)
    a = simulator.simulate(ps, w, 30.0, 0.01)
    b = simulator.simulate(ps, w, 30.0, 0.01, waves=None)
    np.testing.assert_array_equal(a.data, b.data)
    with pytest.raises(ValueError, match="waves must be"):
        simulator.simulate(ps, w, 30.0, 0.01, waves="rough")


def test_tower_drag_heels_the_platform_and_loads_the_tower_base():
    ps = load(IEA)
    bare = Plant.from_parameters(ps.replace(tower_drag_area=0.0))
    plant = Plant.from_parameters(ps)
    v = 20.0
    drag = 0.5 * ps["air_density"] * ps["tower_drag_area"] * v * v
    z_rc = ps["hub_height"] - ps["thrust_lever"]
    heel = plant.equilibrium(v).platform_pitch - bare.equilibrium(v).platform_pitch
    # the drag's moment about the pitch centre over the static pitch stiffness, less what the mooring's
    # surge-pitch coupling takes back as the drag also pushes the platform downwind
    assert heel == pytest.approx(drag * (ps["tower_drag_height"] - z_rc) / ps["pitch_stiffness"], rel=0.25)
    assert heel < drag * (ps["tower_drag_height"] - z_rc) / ps["pitch_stiffness"]
    x = plant.equilibrium(v).state()
    at_rest = np.zeros_like(x)  # the same accelerations in both: only the drag's own moment differs
    moments = [tower_mode.tower_base_moment(p.q, x, 1.0e6, at_rest, v) for p in (plant, bare)]
    assert moments[0] - moments[1] == pytest.approx(drag * (ps["tower_drag_height"] - ps["tower_base_height"]),
                                                    rel=1e-9)


def test_sim_command_flies_the_files_sea_unless_still_water(tmp_path):
    import json

    from discon_py import cli
    for flags, expected in (([], "JONSWAP Hs 1.1 m"), (["--still-water"], "still water")):
        out = tmp_path / f"case{len(flags)}.csv"
        assert cli.main(["sim", str(IEA), "--wind", "14", "--seed", "4", "--duration", "20", *flags,
                         "-o", str(out)]) == 0
        meta = json.loads(out.with_suffix(".json").read_text())
        assert meta["meta"]["waves"].startswith(expected)
