"""ROSCO's features in closed loop in OpenFAST: the IEA-15-240-RWT-UMaineSemi's own DISCON.IN with one of
ROSCO's features switched on, flown by ROSCO's library and by discon_py's on the same wind (issue 29).

Apart from tests/test_openfast.py (whose fixtures it shares) so that the two pytest workers can run these
runs beside that file's; they skip with the reason when OpenFAST, TurbSim or ROSCO's wheel is missing.
"""
from __future__ import annotations

import math

import numpy as np
from openfast_reference import check as check_reference, speed_figures
from test_openfast import openfast_exe, relative_rms, turbsim_exe, umaine_model  # noqa: F401 (fixtures)

from discon_py.openfast.case import WindSpec


def _fly_both(umaine_model, openfast_exe, tmp_path, folder, changes, wind, tmax, **compare_options):
    """The model's own DISCON.IN with ``changes``, flown by discon_py's and ROSCO's libraries on ``wind`` for
    ``tmax`` s: (discon_py setup, ROSCO setup, discon_py output, ROSCO output)."""
    from rosco_reference import write_discon_in

    from discon_py.openfast.case import compare
    from discon_py.openfast.controllers import discon_py_controller, rosco_controller
    source = umaine_model.parent / "IEA-15-240-RWT-UMaineSemi_DISCON.IN"
    discon_in = write_discon_in(source, tmp_path / folder / "DISCON.IN", changes)
    ours = discon_py_controller(discon_in, tmp_path / "discon_py")
    theirs = rosco_controller(discon_in)
    results = compare(umaine_model, [ours, theirs], wind, tmax, tmp_path, transient=0.0, progress=False,
                      openfast=openfast_exe, **compare_options)
    return ours, theirs, results[0].output, results[1].output


def _assert_same_speed_and_pitch(a, b):
    speed = relative_rms(a["GenSpeed"], b["GenSpeed"])
    pitch = relative_rms(a["BldPitch1"], b["BldPitch1"])
    assert speed <= 1e-3 and pitch <= 1e-3, (speed, pitch)


def test_derated_rosco_model_flies_the_same_with_either_library(umaine_model, openfast_exe, turbsim_exe, library,
                                                               tmp_path):
    """ROSCO's power reference (PRC_Mode 2, PRC_R_Torque 0.8: 80 % of rated torque above rated) on the
    IEA-15-240-RWT-UMaineSemi's own DISCON.IN, flown by both libraries on the same 80 s of TurbSim turbulence
    at 16 m/s: generator speed and pitch agree to 1e-3 relative RMS, the mean powers within 1 %, and after
    the first 40 s the torque is 80 % of rated within 1 % (the file's constant torque above rated)."""
    ours, theirs, a, b = _fly_both(umaine_model, openfast_exe, tmp_path, "derated",
                                   {"PRC_Mode": "2", "PRC_R_Torque": "0.8"}, WindSpec("turbulent", 16.0, 1, "B"),
                                   80.0, turbsim_cache=tmp_path / "turbsim")
    assert ours.parameters["power_reference_torque_rating"] == 0.8
    _assert_same_speed_and_pitch(a, b)
    late = a["Time"] >= 40.0
    rated_kw = ours.parameters["rated_power"] / 1e3
    power_ours, power_rosco = float(a["GenPwr"][late].mean()), float(b["GenPwr"][late].mean())
    assert abs(power_ours / power_rosco - 1.0) <= 0.01, (power_ours, power_rosco)
    torque = float(a["GenTq"][late].mean()) * 1e3 / ours.parameters["rated_generator_torque"]
    assert abs(torque / 0.8 - 1.0) <= 0.01, torque          # constant torque above rated: 80 % of it
    assert 0.78 < power_ours / rated_kw < 0.86, power_ours    # at the speed the pitch loop holds
    rated_rpm = theirs.rated_generator_speed * 60.0 / (2.0 * math.pi)
    check_reference("turbulent 16 m/s seed 1 80 s, ROSCO's DISCON.IN derated (PRC_R_Torque 0.8), discon_py library",
                    {**speed_figures(a["GenSpeed"], rated_rpm), "power_mean": (power_ours, "mean"),
                     "pitch_std": (float(np.std(a["BldPitch1"])), "std")})


def test_shutdown_rosco_model_flies_the_same_with_either_library(umaine_model, openfast_exe, turbsim_exe, library,
                                                                tmp_path):
    """ROSCO's shutdown procedure (SD_Mode 1, timed trigger at 30 s, pitch at 0.0349 rad/s and torque down at
    1 MN m/s) on the IEA-15-240-RWT-UMaineSemi's own DISCON.IN, flown by both libraries on the same 70 s of
    TurbSim turbulence at 14 m/s: generator speed and pitch agree to 1e-3 relative RMS, and by the end the
    blades are past 40 deg and the rotor below 80 % of rated speed."""
    ours, theirs, a, b = _fly_both(umaine_model, openfast_exe, tmp_path, "shutdown", {
        "SD_Mode": "1", "SD_EnableTime": "1", "SD_Time": "30.0", "SD_MaxPitchRate": "0.0349",
        "SD_MaxTorqueRate": "1.0e6"}, WindSpec("turbulent", 14.0, 1, "B"), 70.0, turbsim_cache=tmp_path / "turbsim")
    assert ours.parameters["shutdown_enabled"] and ours.parameters["shutdown_time"] == 30.0
    _assert_same_speed_and_pitch(a, b)
    rated_rpm = theirs.rated_generator_speed * 60.0 / (2.0 * math.pi)
    assert a["BldPitch1"][-1] > 40.0 and a["GenSpeed"][-1] < 0.8 * rated_rpm, (a["BldPitch1"][-1], a["GenSpeed"][-1])
    check_reference("turbulent 14 m/s seed 1 70 s, ROSCO's DISCON.IN with a timed shutdown at 30 s, discon_py library",
                    {"speed_mean": (float(a["GenSpeed"].mean()), "mean"),
                     "pitch_mean": (float(a["BldPitch1"].mean()), "mean")})


def test_yawing_rosco_model_flies_the_same_with_either_library(umaine_model, openfast_exe, library, tmp_path):
    """ROSCO's yaw rate control (Y_ControlMode 1) on the IEA-15-240-RWT-UMaineSemi's own DISCON.IN, a steady
    10 m/s wind from 20 deg off the nacelle (a uniform wind file), 90 s: the runner frees the nacelle
    (YawDOF, ServoDyn YCMode 5); both libraries yaw it the same way (nacelle yaw within 1e-3 of its swing,
    generator speed within 1e-3 relative RMS) and it ends within the deadband of the wind."""
    wind = tmp_path / "misaligned.wnd"
    wind.write_text("! time, speed, direction (deg), vertical speed, shears, exponent, gust\n"
                    "0.0 10.0 20.0 0.0 0.0 0.0 0.0 0.0\n1000.0 10.0 20.0 0.0 0.0 0.0 0.0 0.0\n")
    ours, theirs, a, b = _fly_both(umaine_model, openfast_exe, tmp_path, "yaw", {"Y_ControlMode": "1"},
                                   WindSpec("file", 10.0, path=wind), 90.0)
    assert ours.parameters["yaw_mode"] == "rate"
    yaw_a, yaw_b = np.asarray(a["NacYaw"]), np.asarray(b["NacYaw"])
    swing = np.ptp(yaw_b)
    assert swing > 8.0, swing                                 # it yawed beyond the 8 deg deadband
    assert np.sqrt(np.mean((yaw_a - yaw_b) ** 2)) <= 1e-3 * swing
    assert relative_rms(a["GenSpeed"], b["GenSpeed"]) <= 1e-3
    assert abs(abs(yaw_a[-1]) - 20.0) < 8.0, yaw_a[-1]         # facing the wind within the deadband
    check_reference("steady 10 m/s from 20 deg, 90 s, ROSCO's DISCON.IN with Y_ControlMode 1, discon_py library",
                    {"yaw_final": (float(yaw_a[-1]), "mean"), "speed_mean": (float(np.mean(a["GenSpeed"])), "mean")})
