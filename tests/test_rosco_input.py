"""The ROSCO DISCON.IN reader: ROSCO's shipped files, the mapping onto discon_py parameters, every
unsupported setting rejected by key and value, the companion file, and convert round trips."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import PARAMS, SHIPPED, require_rosco
from hypothesis import HealthCheck, given, settings, strategies as st

from discon_py import cli
from discon_py.discon import controller_input as input_files
from discon_py.errors import ParameterError
from discon_py.params import parameter_file
from discon_py.rosco import convert, discon_in
from discon_py.rosco.mapping import UNSUPPORTED_FLAGS

rosco = require_rosco()
EXAMPLES = Path(rosco.__file__).resolve().parent.parent / "Examples" / "Test_Cases"
NREL = EXAMPLES / "NREL-5MW" / "DISCON.IN"
IEA_SEMI = EXAMPLES / "IEA-15-240-RWT" / "IEA-15-240-RWT-UMaineSemi" / "IEA-15-240-RWT-UMaineSemi_DISCON.IN"
IEA_MONOPILE = EXAMPLES / "IEA-15-240-RWT" / "IEA-15-240-RWT-Monopile" / "IEA-15-240-RWT-Monopile_DISCON.IN"
SUPPORTED = {"VS_ControlMode": "1", "WE_Mode": "0", "PS_Mode": "0", "PA_Mode": "0"}


def write(tmp_path: Path, changes: dict[str, str] | None = None, source: Path = NREL, name: str = "DISCON.IN",
          extra: str = "") -> Path:
    """A copy of a ROSCO file with values replaced by key (and the performance table path kept valid)."""
    from rosco_reference import write_discon_in
    path = write_discon_in(source, tmp_path / name, {**SUPPORTED, **(changes or {})})
    if extra:
        path.write_text(path.read_text() + extra)
    return path


def rejected(tmp_path, changes, source=NREL) -> ParameterError:
    path = write(tmp_path, changes, source)
    with pytest.raises(ParameterError) as e:
        convert.read(path)
    assert str(path) in str(e.value)
    return e.value


# ------------------------------------------------------------ shipped files
def test_shipped_nrel5mw_and_iea15mw_semi_are_accepted():
    nrel, iea = convert.read(NREL), convert.read(IEA_SEMI)
    for ps in (nrel, iea):
        assert (ps["torque_law"], ps["tsr_reference"], ps["wind_estimator"], ps["peak_shaving"]) == \
            ("tsr_tracking", "wind_estimate", "extended_kalman", True)
    assert nrel["tsr_optimal"] == 7.5 and nrel["region3_mode"] == "constant_power"
    assert nrel["pitch_actuator_model"] == "none" and len(nrel["poles"]) == 60
    assert iea["pitch_actuator_model"] == "second_order" and iea["pitch_actuator_model_frequency"] == 1.5708
    assert iea["rate_notch_frequency"] == [3.355] and iea["rate_notch_beta_den"] == [0.25]
    assert iea["platform_rate_source"] == "nacelle_acceleration" and iea["kc_pitch"][0] == -9.1984
    assert iea["wind_estimate_frequency"] == 0.20944 and iea["hub_wind_frequency"] == pytest.approx(0.020944)
    assert iea["peak_shaving_pitch_min"][-1] == 0.3013 and iea["peak_shaving_wind_speeds"][0] == 3.0


def test_parse_reads_values_keys_strings_and_arrays():
    d = discon_in.parse(NREL)
    assert d.title == "NREL-5MW"
    assert d.integer("PC_GS_n") == 30
    angles = d.array("PC_GS_angles", 30)
    assert angles[0] == 0.057 and angles[-1] == 0.402 and len(angles) == 30
    assert d.string("PerfFileName") == "Cp_Ct_Cq.NREL5MW.txt"
    assert d.array("F_FlCornerFreq", 2) == [0.0, 1.0]
    assert d.number("vs_rtpwr") == 5.0e6                    # keys match without regard to case
    assert d.entries["PC_GS_N"].line == 57
    with pytest.raises(ParameterError, match="PC_GS_angles: expected 29 numbers, found '30 values' \\(line 58\\)"):
        d.array("PC_GS_angles", 29)


def test_nrel5mw_maps_onto_discon_py(tmp_path):
    path = write(tmp_path)
    ps = convert.read(path)
    d = discon_in.parse(path)
    v = ps.values
    assert v["name"] == "NREL-5MW"
    assert v["rated_rotor_speed"] * v["gearbox_ratio"] == pytest.approx(122.90967, rel=1e-15)
    assert v["gearbox_ratio"] == 97.0 and v["rotor_radius"] == 63.0
    assert v["schedule_pitch"] == d.array("PC_GS_angles", 30)
    assert v["kp"] == d.array("PC_GS_KP", 30) and v["ki"] == d.array("PC_GS_KI", 30)
    assert v["pitch_min"] == 0.0 and v["pitch_max"] == 1.57 and v["pitch_rate_max"] == 0.1745
    assert v["rated_generator_torque"] == 43093.5 and v["rated_power"] == 5.0e6
    assert v["generator_efficiency"] == pytest.approx(0.944)
    assert v["torque_max_ratio"] * v["rated_generator_torque"] == pytest.approx(47402.9)
    assert v["torque_rate_max"] == 4.0e4 and v["torque_min"] == 0.0
    assert v["min_rotor_speed"] * 97.0 == pytest.approx(34.64286)
    assert v["k_omega2"] == 2.31055
    assert v["torque_law"] == "k_omega2_pi_transitions"
    assert v["torque_transition_kp"] == -697.771 and v["torque_transition_ki"] == -104.507
    assert v["transition_torque_max_ratio"] == 1.0
    assert v["region3_mode"] == "constant_power"
    assert v["region3_pitch_margin"] == 0.01745 and v["region3_hysteresis"] == 0.0
    assert v["speed_filter_order"] == 1 and v["speed_filter_frequency"] == 1.5708 and not v["notch_enabled"]
    assert (v["schedule_filter_order"], v["schedule_filter_frequency"], v["schedule_filter_damping"]) == \
        (2, pytest.approx(1.5708 / 4), 0.7)
    assert v["setpoint_smoother"] and v["setpoint_smoother_torque_gain"] == 1.0
    assert v["setpoint_smoother_pitch_gain"] == 0.05 and v["setpoint_smoother_frequency"] == 0.6283
    assert v["setpoint_smoother_first_call_power"] == "rosco" and v["first_call"] == "hold"
    assert not v["pitch_compensation"] and not v["overspeed_protection"]
    assert v["air_density"] == 1.225
    assert ps.performance_table_path == (NREL.parent / "Cp_Ct_Cq.NREL5MW.txt").resolve()
    # the rated wind speed estimated from the performance table: within 1 % of the NREL report's 11.4 m/s
    assert v["rated_wind_speed"] == pytest.approx(11.4, rel=0.01)
    assert v["rotor_inertia"] == 43702538.057                # WE_Jtot, no generator inertia given
    assert v["hub_height"] == pytest.approx(1.33 * 63.0)


def test_iea15mw_floating_feedback_notch_and_second_order_filter(tmp_path):
    path = write(tmp_path, {"F_TwrTopNotch_N": "0", "F_GenSpdNotch_N": "1", "F_GenSpdNotch_Ind": "1"}, IEA_SEMI)
    v = convert.read(path).values
    assert v["gearbox_ratio"] == 1.0 and v["rated_rotor_speed"] == 0.79168
    assert v["speed_filter_order"] == 2 and v["speed_filter_damping"] == 0.7 and v["speed_filter_frequency"] == 1.0081
    assert v["notch_enabled"] and (v["notch_frequency"], v["notch_beta_num"], v["notch_beta_den"]) == \
        (3.355, 0.0, 0.25)
    assert v["pitch_compensation"] and v["platform_rate_source"] == "nacelle_acceleration"
    assert v["kc_pitch"] == [-9.1984] * len(v["schedule_pitch"])           # Fl_Mode 2: rad per rad/s
    assert (v["platform_rate_lpf_frequency"], v["platform_rate_lpf_damping"]) == (0.213, 1.0)
    assert v["platform_rate_hpf_frequency"] == 0.01042 and v["platform_rate_integration"] == "backward_euler"
    assert v["region3_mode"] == "constant_torque"
    assert v["rated_wind_speed"] == pytest.approx(10.74, rel=0.02)


def test_fl_mode1_gain_is_scaled_by_the_thrust_lever(tmp_path):
    path = write(tmp_path, {"Fl_Mode": "1", "Fl_Kp": "-0.1", "F_FlCornerFreq": "0.25 1.0"})
    v = convert.read(path).values
    assert v["platform_rate_source"] == "tower_top_acceleration"
    assert v["kc_pitch"][0] == pytest.approx(-0.1 * v["thrust_lever"], rel=1e-15)


def test_vs_control_mode_0_means_no_torque_control(tmp_path):
    v = convert.read(write(tmp_path, {"VS_ControlMode": "0", "VS_Rgn2K": "0"})).values
    assert v["torque_law"] == "none"
    # the region-2 gain the law does not use is estimated from the table for tuning and simulation
    assert v["k_omega2"] == pytest.approx(2.31055, rel=0.1)


# ------------------------------------------------------ unsupported settings
@pytest.mark.parametrize("key", list(UNSUPPORTED_FLAGS))
def test_every_unsupported_mode_names_key_and_value(tmp_path, key):
    e = rejected(tmp_path, {key: "1"})
    assert e.key == key and e.found == 1
    assert f"{key}: expected 0 (" in str(e) and "not implemented by discon_py" in str(e) and "found 1" in str(e)


@pytest.mark.parametrize("key,value", [("VS_ControlMode", "5"), ("PS_Mode", "2"), ("PA_Mode", "3"),
                                       ("F_LPFType", "0"), ("F_LPFType", "3"), ("PC_ControlMode", "0"),
                                       ("Fl_Mode", "3"), ("SS_Mode", "2"), ("VS_ConstPower", "2"),
                                       ("WE_Mode", "3")])
def test_unsupported_choices_name_key_and_value(tmp_path, key, value):
    e = rejected(tmp_path, {key: value})
    assert e.key == key and e.found == int(value) and f"{key}: expected" in str(e)


@pytest.mark.parametrize("changes,key,found", [
    ({"PC_GS_KD": " ".join(["0.001"] * 30)}, "PC_GS_KD", "0.001"),
    ({"PC_GS_TF": " ".join(["0"] * 29 + ["0.5"])}, "PC_GS_TF", "0.5"),
    ({"PC_MinRat": "-0.1"}, "PC_MinRat", "-0.1"),
    ({"PC_MinPit": "0.01"}, "PC_FinePit", "0.0"),
    ({"VS_MaxTq": "40000"}, "VS_MaxTq", "40000.0"),
    ({"VS_MaxRat": "0"}, "VS_MaxRat", "0.0"),
    ({"VS_n": "2", "VS_KP": "-697 -600", "VS_KI": "-104 -100"}, "VS_n", "2"),
    ({"F_NumNotchFilts": "2", "F_NotchFreqs": "3 4", "F_NotchBetaNum": "0 0", "F_NotchBetaDen": "0.25 0.25",
      "F_GenSpdNotch_N": "5", "F_GenSpdNotch_Ind": "1 2 1 2 1"}, "F_GenSpdNotch_N", "5"),
    ({"F_NumNotchFilts": "1", "F_NotchFreqs": "3", "F_NotchBetaNum": "0", "F_NotchBetaDen": "0.25",
      "F_GenSpdNotch_N": "1", "F_GenSpdNotch_Ind": "2"}, "F_GenSpdNotch_Ind", "2.0"),
    ({"Fl_Mode": "2", "F_FlCornerFreq": "0.2 1.0", "F_NumNotchFilts": "1", "F_NotchFreqs": "3",
      "F_NotchBetaNum": "0", "F_NotchBetaDen": "0.25", "F_TwrTopNotch_N": "1", "F_TwrTopNotch_Ind": "2"},
     "F_TwrTopNotch_Ind", "2.0"),
    ({"Fl_Mode": "2", "F_FlCornerFreq": "0.0 1.0", "Fl_Kp": "-9"}, "F_FlCornerFreq", "[0.0, 1.0]"),
    ({"Fl_Mode": "2", "F_FlCornerFreq": "0.2 1.0", "Fl_n": "2", "Fl_Kp": "-9 -8", "Fl_U": "11 13"}, "Fl_Kp",
     "[-9.0, -8.0]"),
    ({"PerfFileName": '"unused"'}, "PerfFileName", "'unused'"),
    ({"PC_GS_KP": "-0.02 abc"}, "PC_GS_KP", "30 numbers"),
    ({"VS_RtPwr": "five"}, "VS_RtPwr", "'five'"),
])
def test_other_unsupported_or_bad_values_name_key_and_value(tmp_path, changes, key, found):
    e = rejected(tmp_path, changes)
    assert e.key == key, str(e)
    assert found in str(e), str(e)


@pytest.mark.parametrize("changes,key,mapped", [
    ({"PC_MaxRat": "6.0", "PC_MinRat": "-6.0"}, "PC_MaxRat", "actuators.pitch_rate_max"),
    ({"PC_Switch": "0.9"}, "PC_Switch", "controller.torque.region3_pitch_margin"),
    ({"PC_GS_angles": " ".join(["0.1"] * 30)}, "PC_GS_angles", "controller.schedule.pitch"),
    ({"VS_GenEff": "30"}, "VS_GenEff", "turbine.generator_efficiency"),
    ({"F_LPFCornerFreq": "-1"}, "F_LPFCornerFreq", "controller.speed_filter.frequency"),
])
def test_range_errors_are_reported_by_rosco_key(tmp_path, changes, key, mapped):
    e = rejected(tmp_path, changes)
    assert e.key == key and f"as discon_py {mapped}" in str(e)


def test_missing_required_key_is_named(tmp_path):
    path = write(tmp_path)
    path.write_text("\n".join(line for line in path.read_text().splitlines() if "! VS_RtTq" not in line))
    with pytest.raises(ParameterError, match="VS_RtTq: expected the rated generator torque .* found missing key"):
        convert.read(path)


def test_all_unsupported_settings_are_listed(tmp_path):
    e = rejected(tmp_path, {"IPC_ControlMode": "3", "OL_Mode": "1", "VS_ControlMode": "5"})
    assert e.key == "IPC_ControlMode"                       # the first in file order
    assert "also not supported: VS_ControlMode 5, OL_Mode 1" in str(e)


FLAG_VALUES = {"IPC_ControlMode": [0, 1, 2, 3], "VS_ControlMode": [0, 1, 2, 3, 5], "PC_ControlMode": [0, 1],
               "SS_Mode": [0, 1, 2], "PS_Mode": [0, 1], "SD_Mode": [0, 1], "Fl_Mode": [0, 1, 2],
               "TD_Mode": [0, 1, 2], "F_LPFType": [1, 2, 3], "VS_ConstPower": [0, 1], "WE_Mode": [0, 1, 2],
               "PA_Mode": [0, 1, 2, 3], "PF_Mode": [0, 1, 3], "SU_Mode": [0, 1, 2], "TRA_Mode": [0, 1, 3],
               "Y_ControlMode": [0, 1, 2], "AWC_Mode": [0, 1, 2], "PRC_Mode": [0, 1, 2, 3], "OL_Mode": [0, 1]}
SUPPORTED_VALUES = {"IPC_ControlMode": {0, 1, 2}, "VS_ControlMode": {0, 1, 2, 3}, "PC_ControlMode": {1},
                    "SS_Mode": {0, 1}, "PS_Mode": {0, 1}, "SD_Mode": {0, 1}, "Fl_Mode": {0, 1, 2}, "TD_Mode": {0, 1},
                    "F_LPFType": {1, 2}, "VS_ConstPower": {0, 1}, "WE_Mode": {0, 1, 2}, "PA_Mode": {0, 1, 2},
                    "PF_Mode": {0, 1, 2}, "SU_Mode": {0, 1}, "TRA_Mode": {0, 1}, "Y_ControlMode": {0, 1},
                    "AWC_Mode": {0, 1}, "PRC_Mode": {0, 1, 2}, "OL_Mode": {0}}
TORQUE_LAWS = {0: "none", 1: "k_omega2_pi_transitions", 2: "tsr_tracking", 3: "tsr_tracking"}


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(flags=st.fixed_dictionaries({k: st.sampled_from(v) for k, v in FLAG_VALUES.items()}))
def test_any_flag_combination_is_read_or_rejected_by_key(tmp_path_factory, flags):
    """Either every flag is supported and the file reads, or the error names an unsupported flag."""
    tmp = tmp_path_factory.mktemp("flags")
    changes = {k: str(v) for k, v in flags.items()}
    changes.update({"F_LPFDamping": "0.7", "F_FlCornerFreq": "0.2 1.0"})
    path = write(tmp, changes, extra="0.0  0.02  0.0   ! PF_Offsets - pitch offsets of blades 1-3 [rad]\n")
    bad = {k for k, v in flags.items() if v not in SUPPORTED_VALUES[k]}
    per_blade = flags["IPC_ControlMode"] in (1, 2) or flags["TD_Mode"] == 1 or flags["PF_Mode"] == 1 or \
        flags["AWC_Mode"] == 1
    if not bad and flags["AWC_Mode"] == 1 and flags["IPC_ControlMode"] in (1, 2):
        bad.add("AWC_Mode")         # ROSCO refuses wake control with IPC
    elif not bad and per_blade and flags["PA_Mode"] in (1, 2):
        bad.add("PA_Mode")          # no per-blade actuator model with IPC, TD, PF or AWC (checked after the flags)
    if not bad:
        ps = convert.read(path)
        assert ps["pitch_compensation"] == (flags["Fl_Mode"] > 0)
        assert ps["setpoint_smoother"] == (flags["SS_Mode"] == 1)
        assert ps["torque_law"] == TORQUE_LAWS[flags["VS_ControlMode"]]
        assert ps["wind_estimator"] == ("hub_wind", "immersion_invariance", "extended_kalman")[flags["WE_Mode"]]
        assert ps["peak_shaving"] == (flags["PS_Mode"] == 1)
        assert ps["ipc_mode"] == ("none", "1p", "1p_2p")[flags["IPC_ControlMode"]]
        assert ps["tower_damping_mode"] == ("none", "pitch")[flags["TD_Mode"]]
        assert ps["pitch_fault_mode"] == ("none", "offsets")[flags["PF_Mode"]]
        assert ps["shutdown_enabled"] == (flags["SD_Mode"] == 1)
        assert ps["startup_enabled"] == (flags["SU_Mode"] == 1)
        assert ps["resonance_avoidance"] == (flags["TRA_Mode"] == 1)
        assert ps["yaw_mode"] == ("none", "rate")[flags["Y_ControlMode"]]
        assert ps["wake_control_mode"] == ("none", "complex")[flags["AWC_Mode"]]
        assert ps["power_reference_mode"] == ("none", "speed_table", "ratings")[flags["PRC_Mode"]]
    else:
        with pytest.raises(ParameterError) as e:
            convert.read(path)
        assert e.value.key in bad
        for k in bad:
            assert k in str(e.value)


def test_settings_without_effect_are_accepted_and_reported(tmp_path):
    path = write(tmp_path, {"LoggingLevel": "2", "Echo": "1"})
    out = tmp_path / "converted.yaml"
    convert.convert(path, out)
    header = out.read_text().split("turbine:")[0]
    assert "LoggingLevel 2: accepted, no effect" in header
    assert "Echo 1: accepted, no effect" in header
    assert "turbine.hub_height: 1.33 x rotor radius" in header


# ------------------------------------------------------------ companion file
def test_companion_file_supplies_turbine_and_platform_data(tmp_path):
    path = write(tmp_path)
    shipped = yaml.load((PARAMS / "nrel5mw_oc3.yaml").read_text(), Loader=parameter_file._Loader)
    companion = {"platform": shipped["platform"],
                 "turbine": {"hub_height": 90.0, "generator_inertia": 534.116, "rated_wind_speed": 11.4},
                 "controller": {"safety": {"overspeed_protection": True}}}
    convert.default_companion_path(path).write_text(yaml.safe_dump(companion))
    v = convert.read(path).values
    assert v["hub_height"] == 90.0 and v["rated_wind_speed"] == 11.4 and v["overspeed_protection"]
    assert v["pitch_stiffness"] == shipped["platform"]["pitch_stiffness"]
    assert v["rotor_inertia"] == pytest.approx(43702538.057 - 534.116 * 97.0 ** 2)
    # an explicit companion path is used instead of the default one
    other = tmp_path / "other.yaml"
    other.write_text(yaml.safe_dump({"turbine": {"hub_height": 100.0}}))
    assert convert.read(path, companion=other)["hub_height"] == 100.0


def test_companion_cannot_override_the_discon_in(tmp_path):
    path = write(tmp_path)
    comp = convert.default_companion_path(path)
    comp.write_text(yaml.safe_dump({"actuators": {"pitch_rate_max": 0.2}}))
    with pytest.raises(ParameterError) as e:
        convert.read(path)
    assert str(comp) in str(e.value) and e.value.key == "actuators.pitch_rate_max" and "PC_MaxRat" in str(e.value)
    comp.write_text(yaml.safe_dump({"turbine": {"hub_hieght": 90.0}}))
    with pytest.raises(ParameterError, match="turbine.hub_hieght: expected a known discon_py key"):
        convert.read(path)
    comp.write_text(yaml.safe_dump({"turbine": {"hub_height": -5.0}}))
    with pytest.raises(ParameterError) as e:
        convert.read(path)
    assert str(comp) in str(e.value) and e.value.key == "turbine.hub_height"


# ------------------------------------------------------------ convert, dispatch
def test_convert_round_trip_gives_the_same_record(tmp_path):
    path = write(tmp_path, {"F_TwrTopNotch_N": "0", "F_GenSpdNotch_N": "1", "F_GenSpdNotch_Ind": "1"}, IEA_SEMI)
    direct = convert.read(path)
    out = tmp_path / "sub" / "params.yaml"
    out.parent.mkdir()
    assert cli.main(["convert", str(path), "-o", str(out)]) == 0
    loaded = parameter_file.load(out)
    assert np.array_equal(loaded.record(), direct.record())
    assert loaded.performance_table_path == direct.performance_table_path
    for name, value in direct.values.items():
        if name != "performance_table":
            assert loaded.values[name] == value, name


def test_convert_cli_reports_errors(tmp_path, capsys):
    bad = write(tmp_path, {"VS_ControlMode": "5"}, name="bad.IN")
    assert cli.main(["convert", str(bad), "-o", str(tmp_path / "x.yaml")]) == 2
    assert "VS_ControlMode: expected 0, 1, 2, 3 or 4" in capsys.readouterr().err
    assert not (tmp_path / "x.yaml").exists()


def test_load_controller_input_dispatches_on_content(tmp_path):
    discon = write(tmp_path, name="looks_like.yaml")        # a DISCON.IN with a YAML-looking name
    assert input_files.is_rosco_input(discon)
    assert np.array_equal(input_files.load_controller_input(discon).record(), convert.read(discon).record())
    for name in SHIPPED:
        yaml_path = PARAMS / f"{name}.yaml"
        copy = tmp_path / "DISCON.IN"                       # a YAML file with a DISCON-looking name
        copy.write_text(yaml_path.read_text().replace("../src/", str(PARAMS.parent / "src") + "/"))
        assert not input_files.is_rosco_input(copy)
        assert np.array_equal(input_files.load_controller_input(copy).record(),
                              parameter_file.load(yaml_path).record())
    with pytest.raises(ParameterError, match="a readable controller input file"):
        input_files.load_controller_input(tmp_path / "missing.IN")


def test_library_entry_reads_rosco_input(tmp_path):
    from discon_py.discon.entry import load_parameters
    path = write(tmp_path)
    assert np.array_equal(load_parameters(path).record(), convert.read(path).record())
