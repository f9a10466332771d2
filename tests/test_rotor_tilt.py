"""The rotor's tilt moment from the wind's vertical shear: M_y = (dF_a/dv) r_s^2 s_z + M_0 on the platform
and the tower base (discon_py.plant.rotor_aerodynamics, "The rotor's tilt moment"; issue 16)."""
from __future__ import annotations

import numpy as np
import pytest

from discon_py.params.parameter_file import load
from discon_py.plant import layout, rigid_platform, tower_mode
from discon_py.plant.layout import N_COMMANDS, Q, U, X
from discon_py.plant.model import Plant
from discon_py.plant.waves import WaveSeries
from discon_py.sim import simulator, wind


@pytest.fixture(scope="module")
def iea():
    return load("params/iea15mw_volturnus.yaml")


@pytest.fixture(scope="module")
def plant(iea):
    return Plant.from_parameters(iea)


def test_the_shipped_file_models_the_tilt_moment(iea):
    """the values discon-py identify measures in steady wind: r_s between R/4 and R, M_0 a few MN m tilting upwind."""
    assert 0.25 * iea["rotor_radius"] < iea["shear_moment_radius"] < iea["rotor_radius"]
    assert -1e7 < iea["rotor_tilt_moment"] < 0.0
    usflowt = load("params/usflowt.yaml")
    assert usflowt["shear_moment_radius"] == 0.0 and usflowt["rotor_tilt_moment"] == 0.0


def test_tilt_moment_per_shear_is_the_thrust_slope_times_r_s_squared(iea, plant):
    omega, v, beta = 0.79, 16.0, 0.2
    h = 1e-3
    slope = (plant.aero(omega, v + h, beta)[1] - plant.aero(omega, v - h, beta)[1]) / (2.0 * h)
    assert slope > 1e5  # N/(m/s): the thrust grows with the wind at held rotor speed and pitch
    expected = slope * iea["shear_moment_radius"] ** 2
    assert plant.tilt_moment_per_shear(omega, v, beta) == pytest.approx(expected, rel=1e-5)
    bare = Plant.from_parameters(iea.replace(shear_moment_radius=0.0))
    assert bare.tilt_moment_per_shear(omega, v, beta) == 0.0


def test_the_tilt_moment_loads_the_platform_and_the_tower_base(plant):
    x = plant.equilibrium(16.0).state()
    x[X.platform_pitch_rate] = 0.003
    moment = 7.5e6
    without = np.array(rigid_platform.structure_accelerations(plant.q, x, 1.2e6, 1e5, 2e6, 16.0))
    with_tilt = np.array(rigid_platform.structure_accelerations(plant.q, x, 1.2e6, 1e5, 2e6, 16.0, moment))
    minv = plant.inverse_mass_matrix()
    np.testing.assert_allclose(with_tilt - without, minv[:, 1] * moment, rtol=1e-9, atol=1e-15)
    assert with_tilt[1] > without[1]  # a positive M_y heels the platform downwind
    dx = np.zeros(layout.N_STATES)
    assert (tower_mode.tower_base_moment(plant.q, x, 1.2e6, dx, 16.0, moment)
            - tower_mode.tower_base_moment(plant.q, x, 1.2e6, dx, 16.0)) == pytest.approx(moment, rel=1e-9)
    # and through the commands vector, as the simulator passes it
    u = np.zeros(N_COMMANDS)
    u[U.rotor_tilt_moment] = moment
    d_with = plant.derivatives(x, 16.0, u)
    d_without = plant.derivatives(x, 16.0, np.zeros(N_COMMANDS))
    assert d_with[X.platform_pitch_rate] - d_without[X.platform_pitch_rate] == pytest.approx(minv[1, 1] * moment,
                                                                                           rel=1e-9)
    y_with, y_without = plant.outputs(x, 16.0, u), plant.outputs(x, 16.0, np.zeros(N_COMMANDS))
    assert y_with["tower_base_moment"] - y_without["tower_base_moment"] == pytest.approx(
        moment - (d_with[X.platform_pitch_rate] - d_without[X.platform_pitch_rate]) * plant.q[Q.tower_inertia_moment]
        - (d_with[X.platform_surge_rate] - d_without[X.platform_surge_rate]) * plant.q[Q.tower_surge_inertia]
        - (d_with[X.tower_deflection_rate] - d_without[X.tower_deflection_rate]) * plant.q[Q.tower_modal_arm],
        rel=1e-6)


def test_equilibrium_rests_under_the_tilt_moment_of_the_shear(iea, plant):
    shear = 0.02
    steady = plant.equilibrium(16.0, shear)
    flat = plant.equilibrium(16.0)
    expected = (plant.tilt_moment_per_shear(steady.rotor_speed, 16.0, steady.blade_pitch) * shear
                + iea["rotor_tilt_moment"])
    assert steady.tilt_moment == pytest.approx(expected, rel=1e-12)
    assert flat.tilt_moment == pytest.approx(iea["rotor_tilt_moment"], rel=1e-12)
    assert expected > 2e6  # a 0.02 1/s shear outweighs M_0
    assert steady.platform_pitch > flat.platform_pitch
    # the rates vanish at the steady state with its tilt moment in the commands
    dx = plant.derivatives(steady.state(), 16.0, steady.commands())
    assert abs(dx[X.platform_pitch_rate]) < 1e-9 and abs(dx[X.platform_surge_rate]) < 1e-9
    assert steady.commands()[U.rotor_tilt_moment] == steady.tilt_moment


def test_simulation_in_steady_sheared_wind_stays_at_rest(iea, plant):
    shear = wind.power_law_shear(16.0, iea["hub_height"], 0.14, iea["rotor_radius"])
    w = wind.WindSeries(np.array([0.0, 1e4]), np.array([16.0, 16.0]), vertical_shear=shear)
    ts = simulator.simulate(iea, w, 60.0, 0.01, waves=None)
    steady = plant.equilibrium(16.0, shear)
    np.testing.assert_allclose(ts["rotor_tilt_moment"], steady.tilt_moment, rtol=1e-12)
    assert np.ptp(ts["platform_pitch"]) < 1e-6 and ts["platform_pitch"][0] == pytest.approx(steady.platform_pitch)
    # the same wind without shear heels less, by M_y / k at first order
    flat = simulator.simulate(iea, wind.steady(16.0), 60.0, 0.01, waves=None)
    assert ts["platform_pitch"][-1] > flat["platform_pitch"][-1]
    assert np.all(ts["tower_base_moment"] > flat["tower_base_moment"])


def test_simulation_follows_the_shear_in_time_on_the_wind_or_the_wave_times(iea, plant):
    t = np.arange(0.0, 40.05, 0.05)
    shear = 0.02 + 0.01 * np.sin(0.3 * t)
    w = wind.WindSeries(t, np.full(t.size, 16.0), vertical_shear=shear, mean_speed=16.0)
    steady = plant.equilibrium(16.0)
    per_shear = plant.tilt_moment_per_shear(steady.rotor_speed, 16.0, steady.blade_pitch)
    expected = simulator.rotor_tilt_moment(plant, w)
    np.testing.assert_allclose(expected, per_shear * shear + iea["rotor_tilt_moment"], rtol=1e-12)
    ts = simulator.simulate(iea, w, 30.0, 0.01, waves=None)
    np.testing.assert_allclose(ts["rotor_tilt_moment"], np.interp(ts["time"], t, expected), rtol=1e-9)
    # with waves each load keeps its own time axis: the loads are on the union of the two, here
    # interleaved (the waves' samples fall between the wind's), so neither is resampled
    wt = 0.025 + np.arange(0.0, 40.0, 0.1)
    waves = WaveSeries(wt, np.zeros(wt.size), 1e5 * np.sin(wt), 1e6 * np.cos(wt), "test sea")
    load_t, loads, inv = simulator.load_series(waves, t, expected)
    np.testing.assert_array_equal(load_t, np.union1d(wt, t))
    assert inv == 0.0  # not uniform: looked up by bisection
    np.testing.assert_allclose(loads[:, 2], np.interp(load_t, t, expected), rtol=1e-12)
    np.testing.assert_allclose(loads[:, 1], np.interp(load_t, wt, waves.loads[:, 1]), rtol=1e-12)
    ts = simulator.simulate(iea, w, 30.0, 0.01, waves=waves)
    np.testing.assert_allclose(ts["rotor_tilt_moment"], np.interp(ts["time"], t, expected), rtol=1e-9)
    np.testing.assert_allclose(ts["wave_pitch_moment"], np.interp(ts["time"], wt, waves.loads[:, 1]), rtol=1e-9,
                               atol=1e-6)
    # a constant tilt moment leaves the waves' own (uniform) axis
    load_t, loads, inv = simulator.load_series(waves, t, np.full(t.size, 3e6))
    np.testing.assert_array_equal(load_t, wt)
    assert inv > 0.0 and np.all(loads[:, 2] == 3e6)


def test_an_initial_state_sets_the_tilt_moments_operating_point(iea, plant):
    """With ``initial`` given, dF_a/dv is taken at its rotor speed and pitch: no steady state is solved
    (there is none at 45 m/s, above cut-out)."""
    x0 = plant.equilibrium(20.0).state()
    t = np.array([0.0, 10.0])
    w = wind.WindSeries(t, np.full(2, 45.0), vertical_shear=0.02)
    ts = simulator.simulate(iea, w, 0.05, 0.01, initial=x0, waves=None)
    expected = (plant.tilt_moment_per_shear(x0[X.rotor_speed], 45.0, x0[X.blade_pitch]) * 0.02
                + iea["rotor_tilt_moment"])
    np.testing.assert_allclose(ts["rotor_tilt_moment"], expected, rtol=1e-12)
    with pytest.raises(ValueError):
        plant.equilibrium(45.0)


def test_a_turbine_without_the_parameters_has_no_tilt_load():
    ps = load("params/usflowt.yaml")
    p = Plant.from_parameters(ps)
    w = wind.for_turbine(ps, 16.0, 1, 40.0)
    assert simulator.rotor_tilt_moment(p, w) is None
    t, loads, inv = simulator.load_series(None, w.time, None)
    assert t.size == 1 and not loads.any() and inv == 0.0
    ts = simulator.simulate(ps, w, 20.0, 0.01)
    assert not np.any(ts["rotor_tilt_moment"])
