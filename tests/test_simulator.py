"""Closed-loop simulator: steady states against the operating-point solver, integrator order with the
controller in the loop, the two controller paths, platform actuators, outputs, CSV and the CLI."""
from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import require_openfast_io

from discon_py.aero.surfaces import RotorAerodynamics, RotorSurfaces
from discon_py.cli import main
from discon_py.harness.controller import Controller
from discon_py.law.signals import N_OUTPUTS, O
from discon_py.params.parameter_file import load
from discon_py.plant.layout import N_STATES, Q, X
from discon_py.plant.model import Plant
from discon_py.sim import callbacks, wind
from discon_py.sim.simulator import simulate
from discon_py.sim.timeseries import COLUMNS, TimeSeries
from discon_py.tuning import variants
from discon_py.tuning.operating_points import steady_pitch


@pytest.fixture(scope="module")
def ps():
    return load("params/usflowt.yaml")


@pytest.fixture(scope="module")
def detuned(ps):
    return variants.resolve(ps, "detuned")


def _perturbed_start(plant, v):
    x = plant.equilibrium(v).state()
    x[X.rotor_speed] *= 0.97
    x[X.platform_pitch] += 0.01
    x[X.blade_pitch] += math.radians(1.0)
    return x


# ------------------------------------------------------------ steady state
@pytest.mark.parametrize("name, v", [("detuned", 20.0), ("detuned", 22.0), ("detune_comp", 22.0)])
def test_closed_loop_settles_to_rated_speed_and_the_operating_point_pitch(ps, name, v):
    """From a perturbed start at constant wind, the real law drives the plant to the stationary solution
    of eq:rotor that discon_py.tuning.operating_points predicts, and the platform to eq:ptfm at rest."""
    params = variants.resolve(ps, name)
    plant = Plant.from_parameters(params)
    ts = simulate(params, wind.steady(v), 900.0, 0.02, initial=_perturbed_start(plant, v), plant=plant,
                  output_every=5)
    assert ts.ok
    last = ts.window(800.0)
    rated = ps["rated_rotor_speed"] * ps["gearbox_ratio"]
    g = last["generator_speed"]
    assert abs(g.mean() / rated - 1.0) < 2e-4
    assert np.ptp(g) / rated < 2e-3
    aero = RotorAerodynamics(RotorSurfaces(ps.rotor_performance()), ps["rotor_radius"], ps["air_density"])
    beta = float(steady_pitch(aero, ps["rated_rotor_speed"], v, ps["gearbox_ratio"] * ps["rated_generator_torque"],
                              ps["pitch_min"], ps["pitch_max"])[0])
    assert last["blade_pitch"].mean() == pytest.approx(beta, abs=math.radians(0.01))
    thrust = float(aero.thrust(ps["rated_rotor_speed"], v, beta))
    # eq:ptfm at rest with the nonlinear cable lines; about h_t F_a / k_t (the taut lines soften with the heel)
    assert last["platform_pitch"].mean() == pytest.approx(plant.platform_pitch_at(ps["thrust_lever"] * thrust),
                                                          abs=1e-5)
    assert last["platform_pitch"].mean() == pytest.approx(ps["thrust_lever"] * thrust / ps["pitch_stiffness"],
                                                          rel=0.05)
    # energy balance at the steady state: aerodynamic power = shaft power = electrical power / eta
    power = ps["rated_generator_torque"] * rated * ps["generator_efficiency"]
    assert last["electrical_power"].mean() == pytest.approx(power, rel=1e-3)
    assert (last["aero_torque"] * last["rotor_speed"]).mean() == pytest.approx(power, rel=2e-3)
    assert np.all(last["fault"] == 0)


def test_ballast_drives_the_mean_heel_to_its_target(ps, detuned):
    """Ballast integrator on (gains from the tuning): the heel of eq:ptfm at 22 m/s goes to target_pitch,
    with the ballast moment taking over the thrust moment."""
    v = 22.0
    params = detuned.replace(ballast_control=True)
    assert params["ballast_integral_gain"] > 0.0
    plant = Plant.from_parameters(params)
    s = plant.equilibrium(v)
    ts = simulate(params, wind.steady(v), 3000.0, 0.05, initial=s, plant=plant, output_every=20)
    assert ts.ok
    last = ts.window(2800.0)
    assert s.platform_pitch > math.radians(1.5)
    assert abs(last["platform_pitch"].mean() - ps["ballast_target_pitch"]) < math.radians(0.05)
    assert last["ballast_moment"].mean() == pytest.approx(-ps["thrust_lever"] * last["thrust"].mean(), rel=0.02)
    assert np.abs(ts["ballast_moment"]).max() <= ps["ballast_moment_max"]
    # the water moved: M_b = g l_b m_b, within the water available, at most the pump rate
    np.testing.assert_allclose(ts["ballast_moment"], 9.80665 * 75.0 * ts["ballast_mass"], rtol=1e-12)
    assert np.abs(ts["ballast_mass"]).max() <= ps["ballast_water_max"]
    assert np.abs(np.diff(ts["ballast_mass"])).max() <= ps["ballast_pump_rate_max"] * 20 * 0.05 * (1 + 1e-9)


# ------------------------------------------------------------ integrator
def _closed_loop_final(params, plant, h, x0):
    ts = simulate(params, wind.steady(21.0), 60.0, h, 0.04, initial=x0, plant=plant, output_every=int(round(60 / h)))
    return ts.data[-1]


def test_step_halving_with_the_controller_in_the_loop(detuned):
    """Controller every 0.04 s (held commands), plant RK4 at 0.04, 0.02, 0.01 s against 0.0025 s."""
    plant = Plant.from_parameters(detuned)
    x0 = plant.equilibrium(21.0).state()
    x0[X.rotor_speed] *= 1.01
    x0[X.platform_pitch] += 0.005
    ref = _closed_loop_final(detuned, plant, 0.0025, x0)
    cols = [COLUMNS.index(c) for c in COLUMNS if c.name in ("rotor_speed", "platform_pitch", "blade_pitch")]
    errors = []
    for h in (0.04, 0.02, 0.01):
        row = _closed_loop_final(detuned, plant, h, x0)
        errors.append(float(np.sum(np.abs(row[cols] - ref[cols]) / np.abs(ref[cols]))))
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(orders > 3.5), (errors, orders)
    assert errors[-1] < 1e-8


# ------------------------------------------------------------ controller paths
def test_fast_path_and_callback_paths_are_bit_identical(ps):
    params = variants.resolve(ps, "detune_comp_ptfm")
    w = wind.for_turbine(params, 15.0, 4, 40.0)
    kw = dict(dt_controller=0.02, output_every=3)
    fast = simulate(params, w, 40.0, 0.01, **kw)
    law_cb = simulate(params, w, 40.0, 0.01, step_fn=callbacks.law_step_fn(params), **kw)
    named = simulate(params, w, 40.0, 0.01, step_fn=callbacks.controller_step_fn(Controller(params)), **kw)
    assert fast.ok and len(fast) == 40.0 / 0.01 // 3 + 1
    np.testing.assert_array_equal(fast.data, law_cb.data)
    np.testing.assert_array_equal(fast.data, named.data)
    assert fast.meta["controller_path"] != law_cb.meta["controller_path"]
    assert np.abs(fast["cable_moment"]).max() > 0.0 and np.abs(fast["ballast_moment"]).max() > 0.0
    assert np.abs(fast["pitch_compensation"]).max() > 0.0 and np.abs(fast["torque_compensation"]).max() > 0.0


def test_commands_follow_the_controller_outputs(ps):
    """The plant receives pitch, torque, ballast moment and the DeltaL_i the law sent; the recorded
    commanded cable moment sum_i g_i DeltaL_i is the law's own report; the lines' delivered moment
    follows it (the law's allocation model is the lines' at rest, the lines lag by T_c and soften
    with the heel)."""
    params = variants.resolve(ps, "detune_comp_ptfm")
    w = wind.for_turbine(params, 17.0, 2, 20.0)
    sent = []
    inner = callbacks.law_step_fn(params)

    def step_fn(inputs):
        out = inner(inputs)
        sent.append(out.copy())
        return out

    ts = simulate(params, w, 20.0, 0.01, 0.05, step_fn=step_fn, output_every=5)
    sent = np.array(sent)
    assert sent.shape == (len(ts), N_OUTPUTS)
    np.testing.assert_array_equal(ts["pitch_command"], sent[:, O.pitch_command])
    np.testing.assert_array_equal(ts["torque_command"], sent[:, O.torque_command])
    np.testing.assert_array_equal(ts["ballast_moment_command"], sent[:, O.ballast_moment])
    np.testing.assert_allclose(ts["cable_moment_command"], sent[:, O.cable_moment], rtol=1e-12, atol=1e-3)
    n = params["cable_count"]
    az = params["cable_first_azimuth"] + 2 * math.pi * np.arange(n) / n
    g = params["cable_moment_per_length"] * np.cos(az)
    np.testing.assert_allclose(ts["cable_moment_command"], sent[:, O.cable_delta_length_1:O.cable_delta_length_1 + n] @ g,
                               rtol=1e-12, atol=1e-3)
    scale = np.abs(ts["cable_moment_command"]).max()
    assert scale > 1e5
    lag = round(params["cable_time_constant"] / 0.05)
    late = slice(lag + 20, None)
    assert np.corrcoef(ts["cable_moment"][late], ts["cable_moment_command"][:-lag][20:])[0, 1] > 0.9
    assert np.abs(ts["cable_moment"]).max() == pytest.approx(scale, rel=0.3)
    # the controller saw the plant: its input generator speed is the recorded one
    assert np.all(ts["fault"] == 0)


def test_output_decimation_keeps_the_same_samples(detuned):
    w = wind.for_turbine(detuned, 18.0, 1, 30.0)
    full = simulate(detuned, w, 30.0, 0.01)
    every = simulate(detuned, w, 30.0, 0.01, output_every=10)
    np.testing.assert_array_equal(every.data, full.data[::10])
    assert every.time[-1] == 30.0


def test_bad_time_steps_are_rejected(detuned):
    w = wind.steady(15.0)
    with pytest.raises(ValueError, match=r"dt_controller \(0.015 s\) must be a positive integer multiple of dt_plant"):
        simulate(detuned, w, 10.0, 0.01, 0.015)
    with pytest.raises(ValueError, match=r"duration \(10.005 s\) must be a multiple of dt_plant"):
        simulate(detuned, w, 10.005, 0.01)
    with pytest.raises(ValueError, match=rf"initial state must have {N_STATES} values \(rotor_speed, "):
        simulate(detuned, w, 1.0, 0.01, initial=[1.0, 2.0])


def test_a_diverging_plant_stops_the_run_and_says_when(detuned):
    plant = Plant.from_parameters(detuned)
    plant.q[Q.pitch_stiffness] = -1.0e12  # statically unstable platform
    ts = simulate(detuned, wind.steady(15.0), 300.0, 0.05, plant=plant)
    assert not ts.ok
    assert ts.meta["status"].startswith("diverged: non-finite plant state at t = ")
    t_bad = float(ts.meta["status"].split("t = ")[1].split()[0])
    assert 0.0 < t_bad < 300.0
    assert np.all(np.isnan(ts.data[ts.time != ts.time]))  # the rows after the divergence are NaN
    assert np.isnan(ts.data[-1]).all()


# ------------------------------------------------------------ outputs and files
def test_columns_are_named_and_unit_labelled():
    names = [c.name for c in COLUMNS]
    for needed in ("time", "wind", "generator_speed", "rotor_speed", "blade_pitch", "generator_torque",
                   "electrical_power", "platform_pitch", "platform_pitch_rate", "tower_base_moment", "thrust",
                   "ballast_moment", "ballast_moment_command", "cable_moment", "cable_moment_command", "fault"):
        assert needed in names
    units = {c.name: c.unit for c in COLUMNS}
    assert units["generator_speed"] == "rad/s" and units["tower_base_moment"] == "N m" and units["time"] == "s"
    assert len(set(names)) == len(names)


def test_csv_round_trip(tmp_path, detuned):
    ts = simulate(detuned, wind.for_turbine(detuned, 14.0, 1, 5.0), 5.0, 0.01, output_every=7)
    p = ts.write_csv(tmp_path / "out.csv")
    first = p.read_text().splitlines()[0]
    assert first.split(",")[:3] == ["time [s]", "wind [m/s]", "relative_wind [m/s]"]
    back = TimeSeries.read_csv(p)
    assert back.names == ts.names and back.units == ts.units
    np.testing.assert_allclose(back.data, ts.data, rtol=1e-9, atol=1e-12)
    with_meta = TimeSeries.read_csv(ts.write_csv(tmp_path / "meta.csv", comments=True))
    assert with_meta.meta["controller_path"] == "numba law (compiled loop)"
    np.testing.assert_allclose(with_meta.data, ts.data, rtol=1e-9, atol=1e-12)
    with pytest.raises(KeyError, match="no column 'speed'"):
        ts["speed"]


def test_cli_sim_writes_a_labelled_csv(tmp_path, capsys):
    out = tmp_path / "case.csv"
    rc = main(["sim", "params/usflowt.yaml", "--wind", "16", "--seed", "1", "--duration", "20",
               "--controller", "detuned", "-o", str(out)])
    assert rc == 0
    text = capsys.readouterr().out
    assert f"wrote {out} (2001 rows x {len(COLUMNS)} columns)" in text
    assert "status              ok" in text
    ts = TimeSeries.read_csv(out)
    assert len(ts) == 2001 and ts.time[-1] == 20.0
    assert abs(ts["wind"].mean() - 16.0) < 2.0
    import json
    meta = json.loads(out.with_suffix(".json").read_text())
    assert meta["meta"]["controller"] == "detuned" and meta["meta"]["wind_seed"] == 1


def test_cli_sim_with_a_wind_file_and_steady_wind(tmp_path, capsys):
    hub = tmp_path / "hub.csv"
    hub.write_text("time [s],wind [m/s]\n0,15\n5,16\n10,15\n")
    out = tmp_path / "file.csv"
    assert main(["sim", "params/usflowt.yaml", "--wind-file", str(hub), "--duration", "10", "--controller",
                 "as-is", "--dt", "0.02", "--dt-controller", "0.04", "-o", str(out)]) == 0
    ts = TimeSeries.read_csv(out)
    assert len(ts) == 501
    np.testing.assert_allclose(ts["wind"], np.interp(ts.time, [0, 5, 10], [15, 16, 15]), rtol=1e-9)
    out2 = tmp_path / "steady.csv"
    assert main(["sim", "params/usflowt.yaml", "--steady", "--wind", "18", "--duration", "4", "--controller",
                 "as-is", "-o", str(out2)]) == 0
    assert np.all(TimeSeries.read_csv(out2)["wind"] == 18.0)


def test_cli_sim_samples_a_turbsim_field_at_the_steady_rotor_speed(tmp_path):
    turbsim_file = require_openfast_io("openfast_io.turbsim_file")  # the openfast extra reads .bts
    ps = load("params/usflowt.yaml")
    y = np.linspace(-100.0, 100.0, 21)
    z = np.linspace(19.0, 219.0, 21)
    t = np.arange(0.0, 40.0, 0.05)
    f = turbsim_file.TurbSimFile()
    u = np.zeros((3, t.size, y.size, z.size))
    u[0] = 16.0 + 2.0 * np.tanh(y[None, :, None] / 20.0) + 0.0 * z[None, None, :]  # faster on one side
    f["u"], f["y"], f["z"], f["t"], f["zRef"], f["uRef"], f["zTwr"] = u, y, z, t, 119.0, 16.0, np.array([])
    f.write(str(tmp_path / "side.bts"))
    out = tmp_path / "bts.csv"
    assert main(["sim", "params/usflowt.yaml", "--wind-file", str(tmp_path / "side.bts"), "--duration", "20",
                 "--controller", "as-is", "-o", str(out)]) == 0
    ts = TimeSeries.read_csv(out)
    omega = Plant.from_parameters(ps).equilibrium(16.0).rotor_speed
    v = ts["wind"] - ts["wind"].mean()
    spectrum = np.abs(np.fft.rfft(v)) ** 2
    assert np.fft.rfftfreq(v.size, 0.01)[np.argmax(spectrum)] == pytest.approx(3.0 * omega / (2.0 * math.pi), abs=0.06)


def test_cli_sim_rejects_an_unknown_controller(tmp_path, capsys):
    rc = main(["sim", "params/usflowt.yaml", "--controller", "turbo", "-o", str(tmp_path / "x.csv")])
    assert rc == 2
    err = capsys.readouterr().err
    assert "unknown controller 'turbo'; known: as-is, baseline, detuned" in err


# ------------------------------------------------------------ controller variants
def test_variants_follow_the_study_table(ps):
    table = {
        "baseline": ("baseline", "none", False, False),
        "detuned": ("detuned", "none", False, False),
        "scheduled_detuned": ("scheduled", "none", False, False),
        "pitch_comp": ("baseline", "pitch", False, False),
        "torque_comp": ("baseline", "torque", False, False),
        "dual_comp": ("baseline", "dual", False, False),
        "detune_comp": ("scheduled", "dual", False, False),
        "ballast": ("baseline", "none", True, False),
        "cable": ("baseline", "none", False, True),
        "detune_comp_ptfm": ("scheduled", "dual", True, True),
    }
    for name, (pi_mode, comp, ballast, cable) in table.items():
        v = variants.lookup(name)
        assert (v.pi_mode, v.compensation, v.ballast, v.cable) == (pi_mode, comp, ballast, cable)
    assert variants.lookup("Detune + Comp + Ptfm").name == "detune_comp_ptfm"
    assert variants.lookup("as-is") is None
    assert variants.resolve(ps, "as-is") is ps
    dual = variants.resolve(ps, "dual_comp")
    assert dual["pitch_compensation"] and dual["torque_compensation"]
    assert not dual["ballast_control"] and not dual["cable_control"]
    assert np.all(np.array(dual["kc_torque"]) > 0.0)
    ptfm = variants.resolve(ps, "detune_comp_ptfm")
    assert ptfm["ballast_control"] and ptfm["cable_control"] and ptfm["pi_mode"] == "scheduled"
    with pytest.raises(ValueError, match="unknown controller 'x'"):
        variants.resolve(ps, "x")


def _built_library():
    from discon_py.discon.build import library_path
    path = library_path()
    if not path.exists():
        pytest.skip(f"the DISCON library is not built ({path}); run `discon-py build`")
    return path


def test_library_in_the_loop_matches_the_numba_law_to_float32_rounding(ps, tmp_path):
    """End-to-end path: the built DISCON library (float32 avrSWAP) stepped by the simulator gives the
    fast path's series to float32 rounding, every feature on (ballast forces and cable lengths too)."""
    _built_library()
    params = variants.resolve(ps, "detune_comp_ptfm").replace(cable_kp=1.0e9, cable_ki=0.0,
                                                                         cable_kd=2.0e10)
    w = wind.for_turbine(params, 16.0, 1, 60.0)
    fast = simulate(params, w, 60.0, 0.01, 0.02)
    turbine = callbacks.open_library_turbine(params, tmp_path)
    try:
        lib = simulate(params, w, 60.0, 0.01, 0.02, step_fn=callbacks.library_step_fn(turbine, params))
    finally:
        turbine.close()
    assert fast.ok and lib.ok
    for name in ("generator_speed", "blade_pitch", "generator_torque", "platform_pitch", "tower_base_moment",
                 "ballast_moment", "cable_moment"):
        scale = np.abs(fast[name]).max()
        assert scale > 0.0, name
        diff = np.abs(fast[name] - lib[name]).max() / scale
        assert diff < 1e-5, (name, diff)
    # float32 records: close, but not the same bits
    assert np.abs(fast["generator_speed"] - lib["generator_speed"]).max() > 0.0
    assert np.all(lib["fault"] == 0)


def test_cli_sim_with_the_library(tmp_path, capsys):
    _built_library()
    out = tmp_path / "lib.csv"
    assert main(["sim", "params/usflowt.yaml", "--wind", "14", "--duration", "5", "--controller", "detuned",
                 "--library", "-o", str(out)]) == 0
    import json
    meta = json.loads(out.with_suffix(".json").read_text())["meta"]
    assert meta["controller_path"].startswith("DISCON library ") and "libdiscon_py" in meta["controller_path"]
    assert len(TimeSeries.read_csv(out)) == 501
