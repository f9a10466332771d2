"""Tuning of peak shaving and of the Kalman filter's poles from the steady curve (issue 14)."""
from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import rosco_root

from discon_py.aero.surfaces import RotorAerodynamics, RotorSurfaces
from discon_py.errors import TuningError
from discon_py.params.parameter_file import load
from discon_py.tuning.gains import tune_parameters
from discon_py.tuning.operating_points import find_operating_points
from discon_py.tuning.peak_shaving import estimator_poles, peak_shaving_table, steady_curve


@pytest.fixture(scope="module")
def iea():
    ps = load("params/iea15mw_volturnus.yaml")
    return ps, RotorSurfaces(ps.rotor_performance())


def test_steady_curve_peaks_at_rated_and_matches_the_operating_points(iea):
    ps, surfaces = iea
    v = ps.values
    speeds = np.linspace(5.0, 25.0, 81)
    curve = steady_curve(v, surfaces, speeds)
    peak = speeds[np.argmax(curve.thrust)]
    assert abs(peak - v["rated_wind_speed"]) < 0.6
    assert np.all(curve.rotor_speed <= v["rated_rotor_speed"] + 1e-12)
    above = speeds[curve.above_rated & (speeds >= 11.0)]
    points = find_operating_points(v, surfaces, wind_speeds=above)
    np.testing.assert_allclose(curve.pitch[curve.above_rated & (speeds >= 11.0)], points.pitch, atol=1e-10)
    below = ~curve.above_rated
    aero = RotorAerodynamics(surfaces, v["rotor_radius"], v["air_density"])
    n_g, k = v["gearbox_ratio"], v["k_omega2"]
    om = curve.rotor_speed[below & (curve.rotor_speed > v["min_rotor_speed"] + 1e-6)]
    w = speeds[below & (curve.rotor_speed > v["min_rotor_speed"] + 1e-6)]
    np.testing.assert_allclose(aero.torque(om, w, v["pitch_min"]), n_g * k * (n_g * om) ** 2, rtol=1e-8)


def test_peak_shaving_holds_the_thrust_at_the_limit(iea):
    ps, surfaces = iea
    v = ps.values
    speeds = np.linspace(7.0, 25.0, 37)
    winds, pitch_min, limit = peak_shaving_table(v, surfaces, 0.8, speeds)
    curve = steady_curve(v, surfaces, np.linspace(7.0, 25.0, 400))
    assert limit == pytest.approx(0.8 * curve.thrust.max(), rel=1e-3)
    aero = RotorAerodynamics(surfaces, v["rotor_radius"], v["air_density"])
    steady = steady_curve(v, surfaces, winds)
    thrust = aero.thrust(steady.rotor_speed, winds, pitch_min)
    lifted = pitch_min > v["pitch_min"]
    np.testing.assert_allclose(thrust[lifted], limit, rtol=1e-9)
    assert np.all(thrust[~lifted] <= limit)
    assert lifted.sum() > 25 and not lifted[0]  # from just below rated to cut-out
    over = steady.thrust > limit
    assert 0 < over.sum() < 6 and np.all(np.abs(winds[over] - v["rated_wind_speed"]) < 2.0)
    assert np.all(pitch_min[over] > steady.pitch[over])  # the steady peak near rated is shaved
    assert np.all(pitch_min[lifted & ~over] < steady.pitch[lifted & ~over])  # elsewhere only lulls are limited
    assert np.all(np.diff(pitch_min[lifted]) > 0.0)


def test_peak_shaving_ratio_outside_its_range_is_refused(iea):
    ps, surfaces = iea
    with pytest.raises(TuningError, match="peak_shaving_thrust_ratio"):
        peak_shaving_table(ps.values, surfaces, 1.5, [12.0])


def test_tuned_tables_agree_with_roscos_for_the_iea_15mw(iea):
    """ROSCO's own toolbox tuned PS_BldPitchMin (ps_percent 0.8) and WE_FOPoles for this rotor."""
    root = rosco_root()
    din = root / "Examples" / "Test_Cases" / "IEA-15-240-RWT" / "IEA-15-240-RWT-UMaineSemi" / \
        "IEA-15-240-RWT-UMaineSemi_DISCON.IN"
    from discon_py.rosco.discon_in import parse
    d = parse(din)
    n_ps, n_we = d.integer("PS_BldPitchMin_N"), d.integer("WE_FOPoles_N")
    ps, surfaces = iea
    speeds = np.linspace(11.5, 24.5, 27)
    _, pitch_min, _ = peak_shaving_table(ps.values, surfaces, 0.8, speeds)
    theirs = np.interp(speeds, d.array("PS_WindSpeeds", n_ps), d.array("PS_BldPitchMin", n_ps))
    assert np.max(np.abs(pitch_min - theirs)) < math.radians(0.5)
    _, poles = estimator_poles(ps.values, surfaces, speeds)
    np.testing.assert_allclose(poles, np.interp(speeds, d.array("WE_FOPoles_v", n_we), d.array("WE_FOPoles", n_we)), rtol=0.05)


def test_tuning_writes_the_tables_only_when_the_file_uses_them(iea):
    ps, _ = iea
    tuned, result = tune_parameters(ps)
    assert tuned["peak_shaving"] and len(tuned["peak_shaving_wind_speeds"]) == ps["peak_shaving_points"]
    assert result.peak_shaving_thrust_limit > 1e6
    assert max(tuned["peak_shaving_pitch_min"]) > 0.2
    off = ps.replace(peak_shaving=False, wind_estimator="hub_wind", peak_shaving_wind_speeds=[10.0],
                     peak_shaving_pitch_min=[0.0], pole_wind_speeds=[10.0], poles=[-0.05])
    tuned_off, result_off = tune_parameters(off)
    assert list(tuned_off["peak_shaving_pitch_min"]) == [0.0] and list(tuned_off["poles"]) == [-0.05]
    assert result_off.peak_shaving_thrust_limit is None


def test_steady_curve_in_light_wind_beyond_the_tables_tip_speed_ratios():
    """A wind so light that a rated rotor's tip-speed ratio is beyond the table is below rated (the
    extrapolated surface must not make it look above rated and fail on the rated point)."""
    from discon_py.aero.surfaces import RotorSurfaces
    from discon_py.params.parameter_file import load
    from discon_py.tuning.peak_shaving import steady_curve
    from conftest import PARAMS
    ps = load(PARAMS / "identified" / "iea22mw_semi.yaml")
    surfaces = RotorSurfaces(ps.rotor_performance())
    v = ps.values
    light = 0.9 * v["rated_rotor_speed"] * v["rotor_radius"] / float(surfaces.tsr[-1])
    curve = steady_curve(v, surfaces, [light, 8.0, 16.0])
    assert not curve.above_rated[0] and not curve.above_rated[1] and curve.above_rated[2]
    assert curve.pitch[0] == v["pitch_min"] and curve.rotor_speed[0] < v["rated_rotor_speed"]
