"""Parameter files: the shipped ones load; every class of bad input is rejected
with a message naming the file, the key and what was expected."""
from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from conftest import PARAMS, ROOT, SHIPPED

from discon_py.aero.performance_table import read_performance_table
from discon_py.errors import ParameterError
from discon_py.params import parameter_file
from discon_py.params.declarations import PARAMETERS
from discon_py.params.record import RECORD_SIZE, P, unpack
from discon_py.params.reference import reference_markdown


def raw(name="usflowt"):
    return yaml.load((PARAMS / f"{name}.yaml").read_text(), Loader=parameter_file._Loader)


def write(tmp_path, data, name="bad.yaml"):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data))
    return path


def table_path():
    return str(ROOT / "src" / "discon_py" / "data" / "Cp_Ct_Cq.DTU10MW.txt")


def bad(tmp_path, mutate):
    data = raw()
    data["turbine"]["performance_table"] = table_path()
    mutate(data)
    path = write(tmp_path, data)
    with pytest.raises(ParameterError) as e:
        parameter_file.load(path)
    assert str(path) in str(e.value)
    return e.value


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_files_load_and_pack(name):
    ps = parameter_file.load(PARAMS / f"{name}.yaml")
    rec = ps.record()
    assert rec.shape == (RECORD_SIZE,)
    assert rec[P.rated_generator_speed] == pytest.approx(ps["rated_rotor_speed"] * ps["gearbox_ratio"])
    assert rec[P.torque_max] == pytest.approx(1.2 * ps["rated_generator_torque"])
    back = unpack(rec)
    for p in PARAMETERS:
        if p.packed:
            assert back[p.name] == pytest.approx(ps[p.name]) if p.kind != "enum" else back[p.name] == ps[p.name]
    # rated torque and power agree within 1 % (rated power is electrical)
    mech = ps["rated_generator_torque"] * ps["rated_rotor_speed"] * ps["gearbox_ratio"]
    assert mech * ps["generator_efficiency"] == pytest.approx(ps["rated_power"], rel=0.01)


def test_unknown_key(tmp_path):
    e = bad(tmp_path, lambda d: d["turbine"].update(rotor_radiu=89.0))
    assert e.key == "turbine.rotor_radiu" and "unknown key" in str(e) and "rotor_radius" in str(e)


def test_unknown_section(tmp_path):
    e = bad(tmp_path, lambda d: d.update(turbin={}))
    assert e.key == "turbin"


def test_wrong_type(tmp_path):
    e = bad(tmp_path, lambda d: d["turbine"].update(hub_height="tall"))
    assert e.key == "turbine.hub_height" and "expected a finite number" in str(e) and "'tall'" in str(e)


def test_wrong_type_bool(tmp_path):
    e = bad(tmp_path, lambda d: d["controller"]["features"].update(cable_control="yes"))
    assert e.key == "controller.features.cable_control" and "true or false" in str(e)


def test_wrong_enum(tmp_path):
    e = bad(tmp_path, lambda d: d["controller"]["platform_rate"].update(source="gps"))
    assert "platform_motion" in str(e) and e.key == "controller.platform_rate.source"


def test_missing_key(tmp_path):
    e = bad(tmp_path, lambda d: d["turbine"].pop("gearbox_ratio"))
    assert e.key == "turbine.gearbox_ratio" and "missing key" in str(e)


@pytest.mark.parametrize("value", [float("nan"), float("inf"), -float("inf")])
def test_non_finite(tmp_path, value):
    e = bad(tmp_path, lambda d: d["platform"].update(pitch_inertia=value))
    assert e.key == "platform.pitch_inertia" and "finite" in str(e)


def test_out_of_range(tmp_path):
    e = bad(tmp_path, lambda d: d["actuators"].update(torque_max_ratio=0.5))
    assert e.key == "actuators.torque_max_ratio" and "[1, 3]" in str(e) and "0.5" in str(e)


def test_exclusive_minimum(tmp_path):
    e = bad(tmp_path, lambda d: d["turbine"].update(rotor_radius=0.0))
    assert e.key == "turbine.rotor_radius" and "(0, 300]" in str(e)


def test_schedule_not_increasing(tmp_path):
    def m(d):
        s = d["controller"]["schedule"]
        s.update(pitch=[0.0, 0.1, 0.1], kp=[-1, -1, -1], ki=[-1, -1, -1], kc_pitch=[0] * 3, kc_torque=[0] * 3)
    e = bad(tmp_path, m)
    assert e.key == "controller.schedule.pitch[2]" and "strictly increasing" in str(e)


def test_schedule_length_mismatch(tmp_path):
    def m(d):
        d["controller"]["schedule"].update(pitch=[0.0, 0.1, 0.2], kp=[-1, -1], ki=[-1, -1, -1])
    e = bad(tmp_path, m)
    assert e.key == "controller.schedule.kp" and "3 values" in str(e) and "2 values" in str(e)


def test_schedule_element_type(tmp_path):
    e = bad(tmp_path, lambda d: d["controller"]["schedule"].update(ki=["x"]))
    assert e.key == "controller.schedule.ki[0]"


def test_schedule_too_long(tmp_path):
    n = 200
    def m(d):
        d["controller"]["schedule"].update(pitch=[i * 0.001 for i in range(n)], kp=[-1.0] * n, ki=[-1.0] * n,
                                           kc_pitch=[0.0], kc_torque=[0.0])
    e = bad(tmp_path, m)
    assert e.key == "controller.schedule.pitch" and "at most 128" in str(e)


def test_relation_pitch_limits(tmp_path):
    e = bad(tmp_path, lambda d: d["actuators"].update(pitch_min=0.5, pitch_max=0.4))
    assert e.key == "actuators.pitch_max"


@pytest.mark.parametrize("section,mode", [("ipc", "1p"), ("tower_damping", "pitch"), ("pitch_faults", "stuck")])
def test_relation_per_blade_features_refuse_the_collective_actuator_model(tmp_path, section, mode):
    def m(d):
        d["controller"].setdefault(section, {})["mode"] = mode
        d["controller"].setdefault("pitch_actuator", {})["model"] = "first_order"
    e = bad(tmp_path, m)
    assert e.key == "controller.pitch_actuator.model" and f"none with controller.{section}.mode on" in str(e)


@pytest.mark.parametrize("values", [[0.1, 0.2, 0.3, 0.4], [2.0]])
def test_pitch_fault_offsets_are_three_at_most_and_physical(tmp_path, values):
    e = bad(tmp_path, lambda d: d["controller"].setdefault("pitch_faults", {}).update(mode="offsets", offsets=values))
    assert e.key.startswith("controller.pitch_faults.offsets")


def test_relation_cable_tension_range(tmp_path):
    e = bad(tmp_path, lambda d: d["actuators"].update(cable_pretension=2.0e7, cable_tension_max=1.5e7))
    assert e.key == "actuators.cable_tension_max" and "above actuators.cable_pretension (2e+07 N)" in str(e)


def test_relation_cable_lines_stiffer_than_the_platform(tmp_path):
    """With pitch_stiffness_includes_lines the file's k_t must exceed the lines' own stiffness (1.35e9 for
    USFLOWT): the hydrostatic rest must stay positive."""
    e = bad(tmp_path, lambda d: d["platform"].update(pitch_stiffness=1.0e9))
    assert e.key == "platform.pitch_stiffness" and "1.346e+09 N m/rad" in str(e) and "includes_lines" in str(e)
    ok = raw()
    ok["turbine"]["performance_table"] = table_path()
    ok["platform"].update(pitch_stiffness=1.0e9, pitch_stiffness_includes_lines=False)
    parameter_file.load(write(tmp_path, ok, "ok.yaml"))


def test_relation_derived_cable_axial_stiffness(tmp_path):
    """EA null: derived from cable_moment_per_length, which must have the line geometry's sign (negative
    for anchors below and beyond the fairleads) and at least the magnitude a pretensioned line gives."""
    e = bad(tmp_path, lambda d: d["actuators"].update(cable_axial_stiffness=None, cable_moment_per_length=2.64e7))
    assert e.key == "actuators.cable_moment_per_length" and "a negative value of magnitude >=" in str(e)
    e = bad(tmp_path, lambda d: d["actuators"].update(cable_axial_stiffness=None, cable_moment_per_length=-1.0e5))
    assert e.key == "actuators.cable_moment_per_length"
    ok = raw()
    ok["turbine"]["performance_table"] = table_path()
    ok["actuators"].update(cable_axial_stiffness=None)
    from discon_py.plant.mooring import CableLines
    lines = CableLines.from_values(parameter_file.load(write(tmp_path, ok, "ok.yaml")).values)
    assert lines.axial_stiffness_derived and lines.axial_stiffness == pytest.approx(2.0e8, rel=0.01)


def test_ballast_water_and_pump_rate_default_to_the_moment_limits(tmp_path):
    data = raw()
    data["turbine"]["performance_table"] = table_path()
    for key in ("ballast_water_max", "ballast_pump_rate_max"):
        del data["actuators"][key]
    from discon_py.plant.actuators import ballast_pump_rate_max, ballast_water_max
    v = parameter_file.load(write(tmp_path, data, "defaults.yaml")).values
    assert v["ballast_water_max"] is None
    assert ballast_water_max(v) == pytest.approx(1.5e8 / (9.80665 * 75.0), rel=1e-12)
    assert ballast_pump_rate_max(v) == pytest.approx(5.0e5 / (9.80665 * 75.0), rel=1e-12)
    e = bad(tmp_path, lambda d: d["actuators"].update(ballast_pump_rate_max=-1.0))
    assert e.key == "actuators.ballast_pump_rate_max" and "[0, inf) or null" in str(e)


def test_missing_performance_table(tmp_path):
    e = bad(tmp_path, lambda d: d["turbine"].update(performance_table="nowhere.txt"))
    assert e.key == "turbine.performance_table" and "nowhere.txt" in str(e)


def test_malformed_performance_table(tmp_path):
    text = Path(table_path()).read_text().splitlines()
    # drop one value from the first Cp row
    for i, line in enumerate(text):
        if "Power coefficient" in line:
            text[i + 2] = " ".join(text[i + 2].split()[:-1])
            break
    tab = tmp_path / "Cp_bad.txt"
    tab.write_text("\n".join(text))
    e = bad(tmp_path, lambda d: d["turbine"].update(performance_table=str(tab)))
    assert e.key == "turbine.performance_table" and "cp" in str(e) and "Cp_bad.txt" in str(e)
    with pytest.raises(ParameterError, match="cp: expected 48 rows"):
        read_performance_table(tab)


def test_performance_table_non_numeric(tmp_path):
    tab = tmp_path / "t.txt"
    tab.write_text("# Pitch angle vector\n0 1 x\n")
    with pytest.raises(ParameterError, match="pitch .line 2.: expected numbers"):
        read_performance_table(tab)


def test_performance_table_reader_values():
    t = read_performance_table(table_path())
    assert t.cp.shape == (t.tsr.size, t.pitch.size) == (48, 104)
    k = t.cp.argmax()
    i, j = divmod(k, t.pitch.size)
    assert t.cp.max() == pytest.approx(0.470, abs=0.002)
    assert t.tsr[i] == pytest.approx(8.0) and math.degrees(t.pitch[j]) == pytest.approx(0.75)


def test_yaml_syntax_error(tmp_path):
    p = tmp_path / "x.yaml"
    p.write_text("turbine: [1, 2\n")
    with pytest.raises(ParameterError, match="x.yaml: <file>: expected valid YAML, found a syntax error at line"):
        parameter_file.load(p)


@pytest.mark.parametrize("text, reason", [
    ("turbine: [1, 2\nb: 3\n", "found a syntax error at line 2, column 2 (while parsing a flow sequence, did not "
                                "find expected ',' or ']')"),
    ("--- a\n--- b\n", "found a syntax error at line 2, column 1 (expected a single document in the stream, but "
                       "found another document)"),
    ('!!python/object:os.system "ls"\n', "expected plain YAML values (no tags beyond YAML's own), found a value it "
                                         "may not construct at line 1, column 1: could not determine a constructor "
                                         "for the tag 'tag:yaml.org,2002:python/object:os.system'"),
    ("turbine: " + "[" * 2000 + "]" * 2000 + "\n", "found a document nested too deeply to read"),
])
def test_a_yaml_error_names_the_line_and_the_parsers_reason(tmp_path, text, reason):
    p = tmp_path / "x.yaml"
    p.write_text(text)
    with pytest.raises(ParameterError) as e:
        parameter_file.load(p)
    assert str(e.value).startswith(f"{p}: <file>: expected ") and reason in str(e.value), str(e.value)


def test_a_key_given_twice_in_a_section_is_refused_naming_both_lines(tmp_path):
    """PyYAML keeps the last of two equal keys silently; a parameter file's second rotor_radius (or
    second turbine section) would override the first unseen."""
    text = (PARAMS / "usflowt.yaml").read_text()
    lines = text.splitlines()
    first = next(k for k, line in enumerate(lines) if line.startswith("turbine:"))
    p = tmp_path / "twice.yaml"
    p.write_text("\n".join(lines[:first + 1] + ["  rotor_radius: 1.0"] + lines[first + 1:]) + "\n")
    radius = next(k for k, line in enumerate(lines) if line.strip().startswith("rotor_radius:"))
    with pytest.raises(ParameterError) as e:
        parameter_file.load(p)
    assert str(e.value) == (f"{p}: rotor_radius: expected each key once in its section, found a second one at "
                            f"line {radius + 2} (the first at line {first + 2})"), str(e.value)
    p.write_text("turbine:\n  name: a\nturbine:\n  name: b\n")
    with pytest.raises(ParameterError, match=r"turbine: expected each key once in its section, found a second "
                                             r"one at line 3 \(the first at line 1\)"):
        parameter_file.load(p)


def test_yaml_12_floats_are_numbers():
    assert parameter_file.load(PARAMS / "usflowt.yaml")["rotor_inertia"] == 1.5635e8


def test_write_round_trip(tmp_path, usflowt):
    out = tmp_path / "sub" / "copy.yaml"
    out.parent.mkdir()
    usflowt.write(out, header="copy")
    again = parameter_file.load(out)
    assert again.values == usflowt.values | {"performance_table": again["performance_table"]}
    assert again.performance_table_path == usflowt.performance_table_path


def test_replace_validates(usflowt):
    assert usflowt.replace(cable_kp=5.0)["cable_kp"] == 5.0
    with pytest.raises(ParameterError, match="controller.cable.kp"):
        usflowt.replace(cable_kp=-1.0)


def test_parameter_reference_is_current():
    """docs/parameters.md is generated from the declarations (`make docs`)."""
    assert (ROOT / "docs" / "parameters.md").read_text() == reference_markdown()
    for p in PARAMETERS:
        assert p.description and p.unit


def test_check_command_ok_and_error(tmp_path):
    exe = [sys.executable, "-m", "discon_py.cli", "check"]
    ok = subprocess.run(exe + [str(PARAMS / "usflowt.yaml")], capture_output=True, text=True)
    assert ok.returncode == 0 and "OK" in ok.stdout and "period 27.0 s" in ok.stdout
    data = raw()
    data["turbine"]["performance_table"] = table_path()
    data["turbine"]["rated_power"] = -1
    path = write(tmp_path, data)
    err = subprocess.run(exe + [str(path)], capture_output=True, text=True)
    assert err.returncode == 2 and "turbine.rated_power" in err.stderr and str(path) in err.stderr
