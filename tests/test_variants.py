"""discon-py vary: a designed file made again at its chosen point with design variables moved."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from discon_py.cli import main
from discon_py.design import variants
from discon_py.errors import ParameterError
from discon_py.params import parameter_file
from discon_py.params.declarations import PARAMETERS

ROOT = Path(__file__).resolve().parents[1]
PITCH = ROOT / "params" / "designed" / "candidates" / "iea15mw_volturnus_pitch.yaml"


def _differing(a, b) -> list[str]:
    return [p.name for p in PARAMETERS if p.kind != "path"
            and not np.array_equal(np.asarray(a.values[p.name]), np.asarray(b.values[p.name]))]


@pytest.fixture(scope="module")
def source():
    return parameter_file.load(PITCH)


def test_no_change_is_the_designed_controller_itself(source, tmp_path):
    """The same steps as init's from the file's plant: with nothing moved, every law value is the file's."""
    again = variants.vary(PITCH, tmp_path / "same.yaml", {})
    assert _differing(again, source) == []
    written = parameter_file.load(tmp_path / "same.yaml")
    plant = (PITCH.parent / "../iea15mw_volturnus.plant.yaml").resolve()
    assert (tmp_path / written.provenance.raw["plant"]).resolve() == plant


def test_a_moved_ramp_moves_the_ramp_alone(source, tmp_path):
    rated = float(source.values["rated_wind_speed"])
    chosen = source.provenance.raw["design"]["chosen"]
    width = float(chosen["ramp_width_ratio"]["value"])
    moved = variants.vary(PITCH, tmp_path / "late.yaml", {"ramp_start_ratio": 1.05})
    assert moved.values["compensation_ramp_start"] == pytest.approx(1.05 * rated)
    assert moved.values["compensation_ramp_end"] == pytest.approx((1.05 + width) * rated)
    assert set(_differing(moved, source)) == {"compensation_ramp_start", "compensation_ramp_end"}
    design = parameter_file.load(tmp_path / "late.yaml").provenance.raw["design"]
    assert design["chosen"]["ramp_start_ratio"]["value"] == 1.05
    assert design["variant"]["changes"]["ramp_start_ratio"] == {"from": chosen["ramp_start_ratio"]["value"], "to": 1.05}
    assert design["derived"]["compensation_ramp_start"]["value"] == pytest.approx(1.05 * rated)


def test_vary_refuses_what_is_not_a_design_variable_or_out_of_bounds(tmp_path, capsys):
    with pytest.raises(ParameterError, match="a value in \\[0.7, 1.1\\]"):
        variants.vary(PITCH, tmp_path / "x.yaml", {"ramp_start_ratio": 1.5})
    with pytest.raises(ParameterError, match="one of the design variables omega_pi"):
        variants.vary(PITCH, tmp_path / "x.yaml", {"kp": 1.0})
    with pytest.raises(ParameterError, match="provenance.design: expected a file written by discon-py init"):
        variants.vary(ROOT / "params" / "iea15mw_volturnus.yaml", tmp_path / "x.yaml", {})
    assert not (tmp_path / "x.yaml").exists()
    with pytest.raises(ValueError, match="expected NAME=VALUE"):
        variants.parse_changes(["ramp_start_ratio:1"])
    assert main(["vary", str(PITCH), "ramp_start_ratio=2", "-o", str(tmp_path / "y.yaml")]) == 2
    assert capsys.readouterr().err.startswith("discon-py vary: error:")
    assert main(["vary", str(PITCH), "ramp_start_ratio=1.0", "-o", str(tmp_path / "y.yaml")]) == 0
    assert parameter_file.load(tmp_path / "y.yaml").values["compensation_ramp_start"] == pytest.approx(
        1.0 * float(parameter_file.load(PITCH).values["rated_wind_speed"]))
