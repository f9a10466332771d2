"""discon-py init's design: the site's weights, the derived inputs' rules, the objective, the pitch
compensation's wind ramp in the law, and a small deterministic design on the identified IEA 15 MW plant."""
from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import PARAMS

from discon_py.aero.surfaces import RotorAerodynamics, RotorSurfaces
from discon_py.design import objective as obj, rules, space
from discon_py.dlc import wind_distribution as wd
from discon_py.design.command import design_file
from discon_py.harness.controller import Controller
from discon_py.law.blocks.parallel_compensation import ramp
from discon_py.params.parameter_file import load
from discon_py.params.record import P
from discon_py.tuning.linear_model import drivetrain_inertia

PLANT = PARAMS / "identified" / "iea15mw_volturnus.yaml"


@pytest.fixture(scope="module")
def plant():
    return load(PLANT)


# ------------------------------------------------------------------ site
def test_the_design_weighs_the_bins_as_the_dlc_does():
    """init's objective and discon-py dlc weigh the same speeds the same way; 4:24:2 spans cut-in to cut-out."""
    speeds = [4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0, 22.0, 24.0]
    cases = [_case(v, 1e6 * v, 1e7 * v, 0.1 * v) for v in speeds]
    ev = obj.aggregate(cases, speeds, obj.Objective(mean_wind=10.0))
    expected = math.exp(-math.pi / 4 * 0.3 ** 2) - math.exp(-math.pi / 4 * 2.5 ** 2)
    assert sum(ev.bins["weight"]) == pytest.approx(expected, rel=1e-12)
    # the bin of 10 m/s spans 9-11 m/s
    assert ev.bins["weight"][3] == pytest.approx(math.exp(-math.pi / 4 * 0.81) - math.exp(-math.pi / 4 * 1.21),
                                                 rel=1e-12)
    assert np.argmax(ev.bins["weight"]) in (2, 3)  # the mode of a Rayleigh with mean 10 m/s is 8 m/s


def test_wind_class_option():
    from discon_py.design.command import _mean_wind
    assert _mean_wind("ii") == 8.5 and _mean_wind("9.2") == 9.2
    with pytest.raises(ValueError, match="I, II, III"):
        _mean_wind("IV")
    with pytest.raises(ValueError, match="I, II, III"):
        _mean_wind("-3")


# ------------------------------------------------------------------ rules
def test_region2_torque_holds_the_optimal_tip_speed_ratio(plant):
    v = plant.values
    surfaces = RotorSurfaces(plant.rotor_performance())
    cp_max, tsr, beta = rules.optimal_point(surfaces, float(v["pitch_min"]))
    assert beta >= v["pitch_min"] and 0.4 < cp_max < 0.6 and 7.0 < tsr < 11.0
    # no tabulated point at an allowed pitch beats the smooth optimum
    perf = surfaces.performance
    allowed = perf.cp[:, perf.pitch >= v["pitch_min"]]
    assert cp_max >= np.nanmax(allowed) - 1e-12
    derived = rules.region2_torque(v, surfaces)
    # in steady wind at lambda*: the aerodynamic torque equals k omega_g^2 N_g (low-speed shaft)
    aero = RotorAerodynamics(surfaces, v["rotor_radius"], v["air_density"])
    wind = 8.0
    omega_r = tsr * wind / v["rotor_radius"]
    tau_a = float(aero.torque(omega_r, wind, beta))
    g = v["gearbox_ratio"]
    assert derived["k_omega2"] * (g * omega_r) ** 2 * g == pytest.approx(tau_a, rel=1e-3)


def test_filter_rules_follow_the_tower_and_platform(plant):
    v = plant.values
    f = rules.filters(v)
    assert f["speed_filter_frequency"] == pytest.approx(v["tower_frequency"] / 2)
    assert f["schedule_filter_frequency"] == pytest.approx(v["tower_frequency"] / 8)
    omega_p = math.sqrt(rules.PlatformModel.from_values(v).pitch_stiffness / v["pitch_inertia"])
    assert f["platform_rate_hpf_frequency"] == pytest.approx(omega_p / 20)
    with pytest.raises(rules.TuningError, match="tower_frequency"):
        rules.filters({**v, "tower_frequency": 0.0})


def test_torque_pi_places_the_drivetrain_poles(plant):
    v = plant.values
    surfaces = RotorSurfaces(plant.rotor_performance())
    omega, zeta = 0.15, 0.9
    g = rules.torque_pi(v, surfaces, omega, zeta)
    _, tsr, beta = rules.optimal_point(surfaces, float(v["pitch_min"]))
    aero = RotorAerodynamics(surfaces, v["rotor_radius"], v["air_density"])
    wind = rules.REGION2_WIND_RATIO * v["rated_wind_speed"]
    q_omega = float(aero.partials(tsr * wind / v["rotor_radius"], wind, beta).dtorque_domega)
    j, n = drivetrain_inertia(v), v["gearbox_ratio"]
    # the closed loop s^2 - (Q_omega + N^2 kp)/J s - N^2 ki / J has the requested poles
    poles = np.roots([1.0, -(q_omega + n * n * g["torque_transition_kp"]) / j, -n * n * g["torque_transition_ki"] / j])
    assert np.abs(poles) == pytest.approx([omega, omega], rel=1e-9)
    assert -poles.real == pytest.approx([zeta * omega, zeta * omega], rel=1e-9)
    assert g["torque_transition_kp"] < 0 and g["torque_transition_ki"] < 0
    with pytest.raises(rules.TuningError, match="omega_vs"):
        rules.torque_pi(v, surfaces, 0.0, zeta)


# -------------------------------------------------------------- objective
def _case(v, power, tower, travel, overspeed=0.1, tilt=0.05, failed=0.0, speed_std=0.05, shaft=2e6, thrust=5e5):
    return {"wind_speed": v, "seed": 1, "power_mean": power, "tower_del": tower, "pitch_travel": travel,
            "seconds": 100.0, "overspeed": overspeed, "platform_pitch_max": tilt, "failed": failed,
            "speed_std": speed_std, "shaft_del": shaft, "thrust_del": thrust}


def test_aggregate_weights_bins_and_merit_counts_each_term():
    o = obj.Objective(mean_wind=10.0, margin=0.0)
    speeds = [6.0, 12.0]
    ref = obj.aggregate([_case(6.0, 2e6, 4e7, 1.0), _case(12.0, 1.5e7, 6e7, 3.0, shaft=1e6)], speeds, o)
    w = wd.bin_weights(speeds, wd.WindDistribution(10.0))
    assert ref.energy == pytest.approx(w[0] * 2e6 + w[1] * 1.5e7)
    assert ref.tower_del == pytest.approx(((w[0] * 4e7 ** 4 + w[1] * 6e7 ** 4) / w.sum()) ** 0.25)
    assert ref.shaft_del == pytest.approx(((w[0] * 2e6 ** 4 + w[1] * 1e6 ** 4) / w.sum()) ** 0.25)
    assert ref.pitch_travel_rate == pytest.approx((w[0] * 0.01 + w[1] * 0.03) / w.sum())
    assert obj.merit(ref, ref, o) == 0.0
    richer = obj.aggregate([_case(6.0, 2.02e6, 4e7, 1.0), _case(12.0, 1.515e7, 6e7, 3.0, shaft=1e6)], speeds, o)
    assert obj.merit(richer, ref, o) == pytest.approx(-1.0)  # 1 % more energy
    calmer = obj.aggregate([_case(6.0, 2e6, 3.6e7, 1.0), _case(12.0, 1.5e7, 5.4e7, 3.0, shaft=1e6)], speeds, o)
    assert obj.merit(calmer, ref, o) == pytest.approx(-o.tower_del_weight * 10.0)  # 10 % less DEL
    assert obj.merit(calmer, ref, o) == pytest.approx(-2.0)
    smoother = obj.aggregate([_case(6.0, 2e6, 4e7, 1.0, shaft=1.8e6), _case(12.0, 1.5e7, 6e7, 3.0, shaft=0.9e6)],
                             speeds, o)
    assert obj.merit(smoother, ref, o) == pytest.approx(-o.shaft_del_weight * 10.0)  # 10 % less shaft DEL
    rougher = obj.aggregate([_case(6.0, 2e6, 4e7, 1.0, shaft=2.2e6), _case(12.0, 1.5e7, 6e7, 3.0, shaft=1.1e6)],
                            speeds, o)
    assert obj.merit(rougher, ref, o) == pytest.approx((o.shaft_del_weight + o.constraint_weight) * 10.0)
    # the thrust DEL (m = 10, the blade-root bound's stand-in) is a bound alone: below the reference's it buys
    # nothing, above it costs steeply
    assert ref.thrust_del == pytest.approx(5e5)
    lighter = obj.aggregate([_case(6.0, 2e6, 4e7, 1.0, thrust=4e5),
                             _case(12.0, 1.5e7, 6e7, 3.0, shaft=1e6, thrust=4e5)], speeds, o)
    assert lighter.thrust_del == pytest.approx(4e5) and obj.merit(lighter, ref, o) == 0.0
    heavier = obj.aggregate([_case(6.0, 2e6, 4e7, 1.0), _case(12.0, 1.5e7, 6e7, 3.0, shaft=1e6, thrust=6e5)],
                            speeds, o)
    w10 = (w[0] * 5e5 ** 10 + w[1] * 6e5 ** 10) / w.sum()
    assert heavier.thrust_del == pytest.approx(w10 ** 0.1)  # lifetime DEL with the blades' exponent
    assert obj.merit(heavier, ref, o) == pytest.approx(o.constraint_weight * 100 * (w10 ** 0.1 / 5e5 - 1))
    # the peaks over the range are held steeply; each bin's peaks (and speed STD) mildly, averaged over the bins
    faster = obj.aggregate([_case(6.0, 2e6, 4e7, 1.0, overspeed=0.21), _case(12.0, 1.5e7, 6e7, 3.0, shaft=1e6)],
                           speeds, o)
    assert obj.merit(faster, ref, o) == pytest.approx(
        (o.constraint_weight + o.soft_constraint_weight / 2) * 100 * (1.21 / 1.1 - 1))
    tilted = obj.aggregate([_case(6.0, 2e6, 4e7, 1.0), _case(12.0, 1.5e7, 6e7, 3.0, tilt=0.0525, shaft=1e6)],
                           speeds, o)
    assert obj.merit(tilted, ref, o) == pytest.approx((o.constraint_weight + o.soft_constraint_weight / 2) * 100 * 0.05)
    # a bin short of the reference's power costs steeply even when the range's energy is up
    shifted = obj.aggregate([_case(6.0, 1.98e6, 4e7, 1.0), _case(12.0, 1.6e7, 6e7, 3.0, shaft=1e6)], speeds, o)
    energy = shifted.energy / ref.energy - 1.0
    assert energy > 0 and obj.merit(shifted, ref, o) == pytest.approx(-100 * energy + o.constraint_weight * 100 * 0.01)
    # more pitch travel over the range (steep) and a bin's speed STD above the reference's (mild)
    busier = obj.aggregate([_case(6.0, 2e6, 4e7, 1.1, speed_std=0.06), _case(12.0, 1.5e7, 6e7, 3.3, shaft=1e6)],
                           speeds, o)
    assert obj.merit(busier, ref, o) == pytest.approx(
        o.pitch_travel_weight * 10.0 + o.constraint_weight * 100 * 0.1 + o.soft_constraint_weight * 100 * 0.2 / 2)
    broken = obj.aggregate([_case(6.0, 2e6, 4e7, 1.0, failed=1.0), _case(12.0, 1.5e7, 6e7, 3.0)], speeds, o)
    assert broken.failed and obj.merit(broken, ref, o) == obj.FAILED


def test_the_bounds_are_held_a_margin_inside():
    """With the default 2 % margin the reference itself pays for every bound on an average it only touches:
    steeply the shaft and thrust DELs and the travel over the range, mildly each bin's speed STD; the peaks
    get none."""
    o = obj.Objective(mean_wind=10.0)
    assert o.margin == 0.02
    speeds = [6.0, 12.0]
    ref = obj.aggregate([_case(6.0, 2e6, 4e7, 1.0), _case(12.0, 1.5e7, 6e7, 3.0)], speeds, o)
    assert obj.merit(ref, ref, o) == pytest.approx((o.constraint_weight * 3 + o.soft_constraint_weight) * 100 * 0.02)
    inside = obj.aggregate([_case(6.0, 2e6, 4e7, 0.97, speed_std=0.049, shaft=1.96e6, thrust=4.9e5),
                            _case(12.0, 1.5e7, 6e7, 2.91, speed_std=0.049, shaft=1.96e6, thrust=4.9e5)], speeds, o)
    j = obj.merit(inside, ref, o)
    assert j == pytest.approx(o.tower_del_weight * 0 + o.shaft_del_weight * 100 * (0.98 - 1)
                              + o.pitch_travel_weight * 100 * (0.97 - 1))


def test_training_cases_span_cut_in_to_cut_out():
    t = obj.TrainingCases.spanning(3.0, 25.0, seeds=(7,))
    assert t.speeds == (4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0, 22.0, 24.0)
    assert t.cases()[0] == (4.0, 7)


# ------------------------------------------------------- the law's ramp
def test_pitch_compensation_ramp_fades_in_with_the_estimated_wind(plant):
    ps = plant.replace(compensation_ramp_start=9.0, compensation_ramp_end=11.0)
    rec = ps.record()
    assert ramp(rec, 8.0) == 0.0 and ramp(rec, 12.0) == 1.0 and ramp(rec, 10.0) == pytest.approx(0.5)
    assert ramp(plant.record(), 3.0) == 1.0  # no ramp: the gain applies everywhere
    with pytest.raises(Exception, match="compensation_ramp_end"):
        plant.replace(compensation_ramp_start=9.0, compensation_ramp_end=8.0)


def test_ramp_removes_the_pitch_compensation_below_rated(plant):
    """Below rated (the speed under its reference, the PI on its minimum) a platform rate pitches the
    blades only without the ramp."""
    v = plant.values
    dt = 0.0125
    wr = v["rated_rotor_speed"] * v["gearbox_ratio"]

    def pitches(ps):
        c = Controller(ps)
        out = []
        for k in range(1600):
            rate = 0.01 * math.sin(2 * math.pi * k * dt / 25.0)
            w = 0.75 * wr  # region 2: the rotor on k omega^2, the estimated wind near 7.5 m/s
            out.append(c.step(time=k * dt, dt=dt, generator_speed=w, rotor_speed=w / v["gearbox_ratio"],
                              blade_pitch=0.0, generator_power=0.95 * v["k_omega2"] * w ** 3,
                              generator_torque=v["k_omega2"] * w ** 2, platform_pitch_rate=rate, hub_wind_speed=7.5))
        return np.array([o["pitch_command"] for o in out]), np.array([o["pitch_compensation"] for o in out])
    free, free_c = pitches(plant.replace(compensation_ramp_start=0.0, compensation_ramp_end=0.0))
    ramped, ramped_c = pitches(plant.replace(compensation_ramp_start=9.0, compensation_ramp_end=11.0))
    assert np.max(free) > 0.01 and np.max(np.abs(free_c)) > 0.01  # without the ramp the blades pitch up
    assert np.all(ramped_c == 0.0)                                 # with it the compensation is off below rated
    assert np.max(ramped) < 1e-3 < np.max(free)


# -------------------------------------------------------- a small design
def test_design_is_deterministic_and_records_its_provenance(tmp_path, plant):
    training = obj.TrainingCases((8.0, 14.0), seeds=(3,), duration=160.0, discard=60.0)
    files = []
    for name in ("a", "b"):
        path, result = design_file(PLANT, tmp_path / name / "t.yaml", training, obj.Objective(), evaluations=7,
                                   workers=2)
        files.append(path.read_text())
    assert files[0] == files[1]
    data = yaml.safe_load(files[0])
    design = data["provenance"]["design"]
    assert set(design["chosen"]) == {var.name for var in space.variables(plant)}
    for name, entry in design["chosen"].items():
        assert entry["bounds"][0] <= entry["value"] <= entry["bounds"][1], name
    assert design["derived"]["k_omega2"]["rule"].startswith("rho pi R^5")
    assert design["optimizer"]["evaluations"] >= 7 and design["trace"]
    assert design["optimizer"]["merit"] <= 0.0  # never worse than the start it is measured against
    cases = data["provenance"]["training_cases"]
    assert {"wind_speed": 8.0, "seed": 3, "use": "design (built-in simulator wind)"} in cases
    ps = load(tmp_path / "a" / "t.yaml")
    assert ps.values["compensation_ramp_end"] > ps.values["compensation_ramp_start"] > 0.0
    assert ps.provenance.is_training(14.0, 3) and not ps.provenance.is_training(14.0, 2001)
    # the compensation mode: searched with pitch, the others flown at the best point, the lowest J kept
    choice = design["compensation"]
    flown = {a["compensation"]: a["merit"] for a in choice["alternatives"]}
    assert set(flown) == {"torque", "dual"} and choice["chosen"] in space.COMPENSATION_ALTERNATIVES
    assert design["optimizer"]["merit"] == min([design["optimizer"]["merit"], *flown.values()])
    assert ps.values["compensation"] == choice["chosen"] == design["derived"]["compensation"]["value"]
    assert ps.values["torque_compensation"] == (choice["chosen"] in ("torque", "dual"))


def test_a_given_compensation_mode_is_searched_alone(tmp_path):
    """--compensation dual: the search flies dual compensation (torque compensation on) and no other mode."""
    training = obj.TrainingCases((14.0,), seeds=(3,), duration=120.0, discard=60.0)
    path, result = design_file(PLANT, tmp_path / "t.yaml", training, obj.Objective(), evaluations=2, workers=1,
                               compensation="dual")
    design = yaml.safe_load(path.read_text())["provenance"]["design"]
    assert result.compensation == "dual" and result.alternatives == []
    assert design["compensation"]["chosen"] == "dual" and design["derived"]["compensation"]["rule"] == "--compensation"
    ps = load(path)
    assert ps.values["torque_compensation"] and ps.values["pitch_compensation"]
    with pytest.raises(ValueError, match="--compensation: one of auto, pitch, torque, dual"):
        design_file(PLANT, tmp_path / "u.yaml", training, obj.Objective(), evaluations=2, workers=1,
                    compensation="ballast")
    assert not (tmp_path / "u.yaml").exists()


# ------------------------------------------------------ ROSCO as the reference
def _umaine_discon_in():
    from conftest import missing, rosco_root
    root = rosco_root()
    found = sorted((root / "Examples" / "Test_Cases" / "IEA-15-240-RWT" / "IEA-15-240-RWT-UMaineSemi").glob(
        "*DISCON.IN"))
    if not found:
        missing("rosco", f"the ROSCO wheel at {root} has no IEA-15-240-RWT-UMaineSemi DISCON.IN")
    return found[0], root / "rosco" / "lib" / "libdiscon.so"


def test_write_copy_changes_settings_and_anchors_the_table(tmp_path):
    from discon_py.errors import ParameterError
    from discon_py.rosco.discon_in import parse, write_copy
    source, _ = _umaine_discon_in()
    copy = write_copy(source, tmp_path / "sub" / "DISCON.IN", {"loggingLevel": "0", "PC_MaxPit": "1.5"})
    d, original = parse(copy), parse(source)
    assert d.integer("LoggingLevel") == 0 and d.number("PC_MaxPit") == 1.5
    table = Path(d.string("PerfFileName"))
    assert table.is_absolute() and table.is_file()
    assert d.number("VS_Rgn2K") == original.number("VS_Rgn2K")  # the rest kept
    assert len(copy.read_text().splitlines()) == len(source.read_text().splitlines())
    with pytest.raises(ParameterError, match="NoSuchKey"):
        write_copy(source, tmp_path / "x.IN", {"NoSuchKey": "1"})


def test_rosco_flies_the_built_in_simulator(plant):
    from discon_py.design import rosco_reference
    discon_in, library = _umaine_discon_in()
    training = obj.TrainingCases((16.0, 6.0), seeds=(5,), duration=220.0, discard=100.0)
    # a plant path relative to the caller's folder (each case runs in a temporary one)
    cases = rosco_reference.evaluate(Path(os.path.relpath(PLANT)), discon_in, library, training)
    above, below = cases
    assert above["failed"] == 0.0 and below["failed"] == 0.0, cases
    rated = plant.values["rated_power"]
    assert 0.95 * rated < above["power_mean"] < 1.05 * rated      # ROSCO holds rated power above rated
    assert above["pitch_travel"] > 0.05 and -0.1 < above["overspeed"] < 0.3
    assert 0.05 * rated < below["power_mean"] < 0.35 * rated       # and tracks below
    bad = rosco_reference.case(PLANT, discon_in, library.with_name("no_such_library.so"), 16.0, 5, training)
    assert bad["failed"] == 1.0 and "ROSCO on the built-in simulator failed" in bad["error"]


def test_design_never_keeps_a_damping_removing_proportional_gain(plant):
    assert space.proportional_gains([-1.0, 0.2, -0.0, 0.0]) == [-1.0, 0.0, 0.0, 0.0]
    ruled, _ = space.with_rules(plant)
    # a slow, lightly damped PI near rated: the pole placement asks for k_p > 0 at the first points
    point = {var.name: var.start for var in space.variables(ruled)}
    point.update(omega_pi=0.08, zeta_pi=0.5)
    from discon_py.tuning.gains import tune_parameters
    raw, _ = tune_parameters(ruled, omega_pi=0.08, zeta_pi=0.5, m_beta=point["m_beta"],
                             peak_shaving_thrust_ratio=point["peak_shaving_thrust_ratio"])
    assert max(raw.values["kp"]) > 0.0
    ps = space.controller(ruled, point)
    assert max(ps.values["kp"]) <= 0.0
    assert ps.values["kp"] == [min(k, 0.0) for k in raw.values["kp"]]
