"""discon_py computes the same commands as NREL ROSCO 2.10 where the features overlap.

Both controllers read the same ROSCO ``DISCON.IN`` (copies of ROSCO's NREL 5 MW and IEA 15 MW
files restricted to the common feature set) and get identical avrSWAP input sequences:

* open loop: steps, ramps and a turbulence-like signal of generator speed through regions 1.5,
  2, 2.5 and 3, with platform accelerations for the floating feedback;
* closed loop: inputs recorded from discon_py's built-in simulator with discon_py in the loop,
  then replayed to both.

ROSCO runs as its compiled ``libdiscon.so`` through its DISCON entry point, each run in a fresh
subprocess (it refuses a second initialisation in one process and prints banners).  discon_py
runs as its per-step law (what :class:`~discon_py.harness.controller.Controller` and the library step)
and, where the library has been built, as the built DISCON library through its entry point.

Tolerances: ``TOL_PITCH`` = 1e-6 rad and ``TOL_TORQUE`` = 1e-6 of rated torque.  ROSCO's
commands come back through the float32 avrSWAP array: half a float32 ulp is 6e-8 relative,
i.e. <= 1e-7 rad for pitch up to 1.6 rad and 6e-8 of the torque.  Both compute internally in
float64 from the same float32 inputs; the remaining differences (rated speed stored as rotor
speed times gearbox ratio, algebraically equal filter-coefficient formulas, the platform
signal integrated before instead of after its linear filters) are ~1e-15 relative.  The
tolerances leave a factor of 10 over the float32 rounding; any logic difference (a region
decided one step apart, a filter initialised differently) is orders of magnitude larger.

ROSCO behaviour kept out of the comparison (and why):

* ``PC_FinePit`` is 0 in every case: on its first call ROSCO computes the region-3 threshold
  from its minimum-pitch variable before it has been set (it is still 0), not from
  ``PC_FinePit``; discon_py uses the fine pitch from the start.  We consider this a bug.
* Every run starts at t = 0: ROSCO forces the floating-feedback accelerations to zero on its
  first call only when the time is exactly 0; otherwise its high-pass filter starts from the
  raw acceleration and the integrated velocity starts with a jump.  We consider this a bug.
* The initial blade pitch lies within [PC_MinPit, PC_MaxPit]: ROSCO echoes an out-of-range
  measured pitch on its first call unsaturated (it bypasses its own limits); discon_py
  saturates it.  We consider this a bug.
* Nacelle heading (record 37) and tower-top side-side acceleration (54) are zero: for
  ``Fl_Mode`` 1 ROSCO rotates the tower-top acceleration by the nacelle heading; discon_py reads
  the fore-aft record only (a documented difference, not a bug).
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import require_rosco

require_rosco()

from conftest import PARAMS  # noqa: E402
from rosco_reference import (  # noqa: E402
    COLUMNS,
    N_RECORDS,
    C,
    as_float32,
    rosco_paths,
    run_discon_py,
    run_discon_py_library,
    run_rosco,
    write_discon_in,
)

from discon_py.law.signals import I  # noqa: E402
from discon_py.params import parameter_file
from discon_py.rosco import convert  # noqa: E402

TOL_PITCH = 1e-6      # rad
TOL_TORQUE = 1e-6     # fraction of rated generator torque
TOL_FLAP = 1e-6       # rad (ROSCO's flap records hold degrees, compared in rad)
DT = 0.0125

LIBDISCON, EXAMPLES = rosco_paths()
NREL = EXAMPLES / "NREL-5MW" / "DISCON.IN"
IEA = EXAMPLES / "IEA-15-240-RWT" / "IEA-15-240-RWT-UMaineSemi" / "IEA-15-240-RWT-UMaineSemi_DISCON.IN"

#: the common feature set: no debug files, no wind speed estimator, no peak shaving, no pitch
#: actuator model, k omega^2 torque with PI transitions
COMMON = {"LoggingLevel": "0", "Echo": "0", "WE_Mode": "0", "PS_Mode": "0", "PA_Mode": "0", "VS_ControlMode": "1"}

CASES = {
    # setpoint smoother on, constant power, first-order speed low-pass (the file's own settings)
    "nrel5mw": (NREL, {}),
    # second-order low-pass and a notch on generator speed, constant torque, no smoother
    "nrel5mw_notch_constant_torque": (NREL, {
        "F_LPFType": "2", "F_LPFDamping": "0.7", "F_NumNotchFilts": "1", "F_NotchFreqs": "4.0",
        "F_NotchBetaNum": "0.05", "F_NotchBetaDen": "0.25", "F_GenSpdNotch_N": "1", "F_GenSpdNotch_Ind": "1",
        "VS_ConstPower": "0", "SS_Mode": "0"}),
    # floating feedback of the nacelle fore-aft velocity
    "nrel5mw_fl_mode1": (NREL, {"Fl_Mode": "1", "Fl_Kp": "-0.1", "F_FlCornerFreq": "0.25   1.0"}),
    # no torque control (torque = VS_MinTq), pitch PI only
    "nrel5mw_no_torque_control": (NREL, {"VS_ControlMode": "0"}),
    # the file's floating feedback of nacelle pitch rate, its notch moved onto generator speed,
    # second-order low-pass, constant torque, setpoint smoother
    "iea15mw_fl_mode2": (IEA, {"F_TwrTopNotch_N": "0", "F_GenSpdNotch_N": "1", "F_GenSpdNotch_Ind": "1"}),
    # nacelle fore-aft velocity feedback, no smoother
    "iea15mw_fl_mode1": (IEA, {"F_TwrTopNotch_N": "0", "Fl_Mode": "1", "Fl_Kp": "-0.05", "SS_Mode": "0"}),
}


#: ROSCO 2.10.6's own files, run unchanged (TSR tracking on the extended Kalman filter's wind estimate,
#: peak shaving, setpoint smoother; the IEA 15 MW semi also floating feedback through a tower-top notch
#: and the second-order pitch actuator model)
SHIPPED = {"nrel5mw_shipped": NREL, "iea15mw_semi_shipped": IEA}


@pytest.fixture(scope="module")
def shipped_files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("shipped")
    return {name: write_discon_in(src, folder / name / "DISCON.IN") for name, src in SHIPPED.items()}


@pytest.fixture(scope="module")
def discon_files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("discon_in")
    return {name: write_discon_in(src, folder / name / "DISCON.IN", {**COMMON, **changes})
            for name, (src, changes) in CASES.items()}


# ---------------------------------------------------------------- sequences
def _frame(n: int) -> np.ndarray:
    seq = np.zeros((n, len(COLUMNS)))
    seq[:, C["time"]] = np.arange(n) * DT
    seq[:, C["dt"]] = DT
    return seq


def _fill(seq: np.ndarray, ps, speed_ratio: np.ndarray, initial_pitch: float, seed: int) -> np.ndarray:
    """Generator speed from ``speed_ratio`` x rated, and consistent-looking other inputs."""
    rng = np.random.default_rng(seed)
    n = seq.shape[0]
    t = seq[:, C["time"]]
    rated = ps["rated_rotor_speed"] * ps["gearbox_ratio"]
    speed = rated * speed_ratio
    seq[:, C["generator_speed"]] = speed
    seq[:, C["rotor_speed"]] = speed / ps["gearbox_ratio"]
    seq[:, C["blade_pitch"]] = initial_pitch          # read on the first call only (both controllers)
    power = ps["rated_power"] * np.minimum(np.clip(speed_ratio, 0.0, None) ** 3, 1.05)
    seq[:, C["generator_power"]] = power * (1.0 + 0.01 * rng.standard_normal(n))
    seq[:, C["generator_torque"]] = power / (ps["generator_efficiency"] * np.maximum(speed, 1e-3))
    seq[:, C["hub_wind_speed"]] = 11.0 + 2.0 * np.sin(2 * np.pi * t / 60.0)
    # platform motion at a 28 s period: nacelle pitch rate about 0.5 deg/s, fore-aft velocity about 0.3 m/s
    seq[:, C["nacelle_pitch_acceleration"]] = 0.002 * np.sin(2 * np.pi * t / 28.0) + 0.0005 * rng.standard_normal(n)
    seq[:, C["tower_top_acceleration"]] = 0.07 * np.sin(2 * np.pi * t / 28.0 + 0.3) + 0.01 * rng.standard_normal(n)
    return as_float32(seq)


def steps_sequence(ps) -> np.ndarray:
    levels = [0.25, 0.6, 0.9, 0.98, 1.03, 1.1, 1.0, 0.95, 0.7, 1.2, 0.85]
    hold = int(12.0 / DT)
    ratio = np.repeat(levels, hold)
    return _fill(_frame(ratio.size), ps, ratio, 0.0, 1)


def ramp_sequence(ps) -> np.ndarray:
    n = int(120.0 / DT)
    t = np.arange(n) * DT
    ratio = np.where(t < 60.0, 0.5 + 0.7 * t / 60.0, 1.2 - 0.7 * (t - 60.0) / 60.0)
    return _fill(_frame(n), ps, ratio, 0.0, 2)


def turbulence_sequence(ps, seed: int = 3) -> np.ndarray:
    """Rated +- 8 %: an AR(1) process (5 s time constant) plus a slow swing."""
    n = int(150.0 / DT)
    rng = np.random.default_rng(seed)
    a = math.exp(-DT / 5.0)
    x = np.zeros(n)
    w = rng.standard_normal(n) * 0.08 * math.sqrt(1 - a * a)
    for k in range(1, n):
        x[k] = a * x[k - 1] + w[k]
    t = np.arange(n) * DT
    ratio = 1.0 + x + 0.05 * np.sin(2 * np.pi * t / 70.0)
    return _fill(_frame(n), ps, ratio, 0.08, seed)


def near_rated_sequence(ps) -> np.ndarray:
    """Plateaus just above and below rated speed: the torque transition PI (region 2.5) acts for
    seconds before the pitch reaches the region-3 threshold."""
    levels = [0.95, 1.002, 0.99, 1.004, 0.97, 1.001, 0.9]
    ratio = np.repeat(levels, int(15.0 / DT))
    return _fill(_frame(ratio.size), ps, ratio, 0.0, 6)


SEQUENCES = {"steps": steps_sequence, "ramp": ramp_sequence, "turbulence": turbulence_sequence,
             "near_rated": near_rated_sequence}


def with_blade_loads(seq: np.ndarray, rotor_moment: float, seed: int = 3) -> np.ndarray:
    """Blade root out-of-plane moments (records 30-32) and the azimuth (60) added to a sequence: the azimuth
    integrates the rotor speed; each blade sees a mean moment swinging +-20 % over 40 s, a 1P tilt/yaw
    moment (0.35 of the mean, phase 0.4 rad), a 2P one (0.12) and noise (0.025), so IPC and flaps act."""
    rng = np.random.default_rng(seed)
    seq = seq.copy()
    n = seq.shape[0]
    t = seq[:, C["time"]]
    psi = np.mod(np.cumsum(seq[:, C["rotor_speed"]]) * DT, 2 * np.pi)
    for k in range(3):
        a = psi + 2 * np.pi * k / 3
        seq[:, C[f"blade_root_moment_{k + 1}"]] = rotor_moment * (
            1.0 + 0.2 * np.sin(2 * np.pi * t / 40.0) + 0.35 * np.cos(a - 0.4) + 0.12 * np.cos(2 * a + 0.3)
            + 0.025 * rng.standard_normal(n))
    seq[:, C["azimuth"]] = psi
    return as_float32(seq)


# ---------------------------------------------------------------- comparison
def assert_agree(ps, ours: dict, theirs: dict, label: str) -> None:
    assert np.all(theirs["fail"] == 0), f"{label}: ROSCO failed: {theirs['message']}"
    rated_torque = ps["rated_generator_torque"]
    d_pitch = np.abs(ours["pitch"] - theirs["pitch"])
    d_torque = np.abs(ours["torque"] - theirs["torque"]) / rated_torque
    k, j = int(np.argmax(d_pitch)), int(np.argmax(d_torque))
    assert d_pitch[k] <= TOL_PITCH, (f"{label}: pitch differs by {d_pitch[k]:.3g} rad at step {k} "
                                     f"(discon_py {ours['pitch'][k]!r}, ROSCO {theirs['pitch'][k]!r})")
    assert d_torque[j] <= TOL_TORQUE, (f"{label}: torque differs by {d_torque[j]:.3g} x rated at step {j} "
                                       f"(discon_py {ours['torque'][j]!r}, ROSCO {theirs['torque'][j]!r})")
    # every blade's command (records 42-44) and, with flap control, every flap (120-122)
    d_blades = np.abs(ours["blade_pitch"] - theirs["blade_pitch"])
    k, b = np.unravel_index(int(np.argmax(d_blades)), d_blades.shape)
    assert d_blades[k, b] <= TOL_PITCH, (f"{label}: pitch of blade {b + 1} differs by {d_blades[k, b]:.3g} rad at "
                                         f"step {k}")
    if ps["yaw_mode"] != "none":
        d_yaw = np.abs(ours["yaw_rate"] - theirs["yaw_rate"])
        k = int(np.argmax(d_yaw))
        assert d_yaw[k] <= TOL_PITCH, f"{label}: yaw rate differs by {d_yaw[k]:.3g} rad/s at step {k}"
    if ps["flap_mode"] != "none":
        d_flap = np.abs(ours["flap"] - theirs["flap"])
        k, b = np.unravel_index(int(np.argmax(d_flap)), d_flap.shape)
        assert d_flap[k, b] <= TOL_FLAP, f"{label}: flap of blade {b + 1} differs by {d_flap[k, b]:.3g} rad at step {k}"


@pytest.mark.parametrize("sequence", list(SEQUENCES))
@pytest.mark.parametrize("case", list(CASES))
def test_open_loop_agreement(discon_files, tmp_path, case, sequence):
    path = discon_files[case]
    ps = convert.read(path)
    seq = SEQUENCES[sequence](ps)
    theirs = run_rosco(path, seq, tmp_path / "rosco")
    ours = run_discon_py(ps, seq)
    assert set(ours["fault"]) == {0}
    assert_agree(ps, ours, theirs, f"{case}/{sequence}")
    # the sequence exercises the controller: pitch leaves fine pitch and comes back
    assert ours["pitch"].max() > ps["pitch_min"] + (0.005 if sequence == "near_rated" else 0.05)
    assert ours["pitch"][-1] < ours["pitch"].max()
    regions = set(np.unique(ours["region"]))
    if ps["torque_law"] == "k_omega2_pi_transitions":
        expected = {"steps": {1.5, 2.0, 3.0}, "ramp": {2.0, 3.0}, "turbulence": {3.0},
                    "near_rated": {2.0, 3.0}}[sequence]
        assert expected <= regions, f"{case}/{sequence} visits torque regions {sorted(regions)}"
        if sequence == "near_rated":     # the transition PI acts (2.5) or ROSCO's held state occurs (0)
            assert regions & {0.0, 2.5}, f"{case}/{sequence} visits torque regions {sorted(regions)}"


def test_region_2_5_and_the_held_state_are_compared(discon_files, tmp_path):
    """The torque PI transition (2.5) and ROSCO's held state (0) both occur, so their agreement is
    checked, not assumed."""
    path = discon_files["nrel5mw_notch_constant_torque"]
    ps = convert.read(path)
    seq = np.concatenate([near_rated_sequence(ps), ramp_sequence(ps)[:, :]])
    seq[:, C["time"]] = np.arange(seq.shape[0]) * DT
    ours = run_discon_py(ps, seq)
    counts = {r: int(np.count_nonzero(ours["region"] == r)) for r in (0.0, 2.5)}
    assert counts[2.5] > 100 and counts[0.0] > 0, counts
    assert_agree(ps, ours, run_rosco(path, seq, tmp_path / "rosco"), "held state")


def test_agreement_fails_beyond_tolerance(discon_files, tmp_path):
    """The comparison can fail: a 1 % change of one gain is far outside the tolerances."""
    path = discon_files["nrel5mw"]
    ps = convert.read(path)
    changed = ps.replace(kp=[1.01 * x for x in ps["kp"]])
    seq = turbulence_sequence(ps)
    theirs = run_rosco(path, seq, tmp_path / "rosco")
    with pytest.raises(AssertionError, match="pitch differs"):
        assert_agree(ps, run_discon_py(changed, seq), theirs, "changed gain")


def _estimator_trace(ps, seq):
    """(operating flags, wind estimates, minimum pitch) of discon_py's law through ``seq``."""
    from discon_py.law import step as law
    from discon_py.law.signals import N_INPUTS, N_OUTPUTS
    from discon_py.law.state import S, new_state
    record, state, outputs, inputs = ps.record(), new_state(), np.zeros(N_OUTPUTS), np.zeros(N_INPUTS)
    idx = [int(I[c.name]) for c in COLUMNS]
    trace = np.zeros((seq.shape[0], 3))
    for k, row in enumerate(seq):
        inputs[idx] = row
        law.step(record, state, inputs, outputs)
        trace[k] = state[S.estimator_operating], state[S.wind_estimate], state[S.min_pitch]
    return trace


@pytest.mark.parametrize("sequence", list(SEQUENCES))
@pytest.mark.parametrize("case", list(SHIPPED))
def test_shipped_files_open_loop_agreement(shipped_files, tmp_path, case, sequence):
    """ROSCO's own DISCON.IN, unchanged: the law agrees with libdiscon.so, and the sequence moves the
    estimate, the peak-shaving minimum pitch and the pitch."""
    path = shipped_files[case]
    ps = convert.read(path)
    assert ps["torque_law"] == "tsr_tracking" and ps["wind_estimator"] == "extended_kalman" and ps["peak_shaving"]
    seq = SEQUENCES[sequence](ps)
    ours = run_discon_py(ps, seq)
    assert set(ours["fault"]) == {0}
    assert_agree(ps, ours, run_rosco(path, seq, tmp_path / "rosco"), f"{case}/{sequence}")
    trace = _estimator_trace(ps, seq)
    assert trace[:, 0].mean() > 0.25                       # the Kalman filter runs (not the hub-wind fallback)
    assert np.ptp(trace[:, 1]) > 2.0 and np.ptp(trace[:, 2]) > 0.05
    assert ours["pitch"].max() > ps["pitch_min"] + 0.05


def estimator_sequence(ps, mean_speed: float, seed: int = 4) -> np.ndarray:
    """Closed-loop inputs from the built-in simulator with the file's own controller in the loop:
    rotor speed, pitch and torque move together as the Kalman filter's model expects."""
    return closed_loop_inputs(ps, mean_speed, 100.0, seed)


@pytest.mark.parametrize("mean_speed", [9.0, 11.5, 14.0])
@pytest.mark.parametrize("case", list(SHIPPED))
def test_shipped_files_estimator_agreement(shipped_files, tmp_path, case, mean_speed):
    """Region 2 (9 m/s), the transition (11.5 m/s) and region 3 (14 m/s) on turbulent wind."""
    path = shipped_files[case]
    ps = convert.read(path)
    seq = estimator_sequence(ps, mean_speed)
    ours = run_discon_py(ps, seq)
    assert_agree(ps, ours, run_rosco(path, seq, tmp_path / "rosco"), f"{case}/{mean_speed} m/s")
    trace = _estimator_trace(ps, seq)
    assert trace[:, 0].min() == 1.0                         # in range throughout: the estimate is the filter's
    hub = seq[:, C["hub_wind_speed"]]
    assert abs(trace[-2000:, 1].mean() - hub[-2000:].mean()) < 0.15 * mean_speed


@pytest.mark.parametrize("change", [{"kp": 1.01}, {"measurement_noise": 1.05}, {"tsr_optimal": 1.01},
                                    {"peak_shaving_pitch_min": 1.05}])
def test_shipped_agreement_fails_beyond_tolerance(shipped_files, tmp_path, change):
    """A small change of a pitch gain, of the Kalman filter's noise, of the TSR or of the peak-shaving
    table is far outside the tolerances."""
    path = shipped_files["iea15mw_semi_shipped"]
    ps = convert.read(path)
    (name, factor), = change.items()
    v = ps[name]
    changed = ps.replace(**{name: [factor * x for x in v] if isinstance(v, list) else factor * v})
    seq = estimator_sequence(ps, 11.5)
    theirs = run_rosco(path, seq, tmp_path / "rosco")
    assert_agree(ps, run_discon_py(ps, seq), theirs, "unchanged")
    with pytest.raises(AssertionError, match="differs"):
        assert_agree(ps, run_discon_py(changed, seq), theirs, f"changed {name}")


# ---------------------------------------------------------------- closed loop
def companion_from(shipped: str, path: Path) -> dict:
    """Write a companion file with the platform and turbine data of a shipped discon_py file."""
    data = yaml.load((PARAMS / shipped).read_text(), Loader=parameter_file._Loader)
    platform = dict(data["platform"])
    if platform.get("wave_excitation_file"):  # a path relative to the shipped file's folder
        platform["wave_excitation_file"] = str((PARAMS / platform["wave_excitation_file"]).resolve())
    keep = {"platform": platform,
            "turbine": {k: data["turbine"][k] for k in ("hub_height", "generator_inertia", "rated_wind_speed",
                                                         "cut_in_wind_speed", "cut_out_wind_speed")}}
    path.write_text(yaml.safe_dump(keep))
    return keep


def closed_loop_inputs(ps, mean_speed: float, duration: float, seed: int) -> np.ndarray:
    """Inputs seen by discon_py in the built-in simulator (discon_py in the loop), as a sequence."""
    from discon_py.law import step as law
    from discon_py.law.signals import N_OUTPUTS
    from discon_py.law.state import new_state
    from discon_py.sim import simulator, wind

    record, state, outputs = ps.record(), new_state(), np.zeros(N_OUTPUTS)
    rows = []
    efficiency = ps["generator_efficiency"]

    def step_fn(inputs):
        inputs[I.generator_power] = inputs[I.generator_torque] * inputs[I.generator_speed] * efficiency
        rows.append(inputs.copy())
        law.step(record, state, inputs, outputs)
        return outputs

    w = wind.for_turbine(ps, mean_speed=mean_speed, seed=seed, duration=duration)
    ts = simulator.simulate(ps, w, duration, dt_plant=DT, step_fn=step_fn)
    assert ts.ok, ts.meta["status"]
    seq = np.zeros((len(rows), len(COLUMNS)))
    for c, col in enumerate(COLUMNS):
        seq[:, c] = [r[I[col.name]] for r in rows]
    return as_float32(seq)


@pytest.mark.parametrize("case,shipped,mean_speed", [("nrel5mw", "nrel5mw_oc3.yaml", 12.0),
                                                      ("iea15mw_fl_mode2", "iea15mw_volturnus.yaml", 13.0)])
def test_closed_loop_agreement(tmp_path, case, shipped, mean_speed):
    source, changes = CASES[case]
    path = write_discon_in(source, tmp_path / "DISCON.IN", {**COMMON, **changes})
    companion = companion_from(shipped, convert.default_companion_path(path))
    ps = convert.read(path)                       # picks up the companion file
    assert ps["pitch_inertia"] == companion["platform"]["pitch_inertia"]
    seq = closed_loop_inputs(ps, mean_speed, 100.0, seed=4)
    ours = run_discon_py(ps, seq)
    theirs = run_rosco(path, seq, tmp_path / "rosco")
    assert_agree(ps, ours, theirs, f"closed loop {case}")
    rated = ps["rated_rotor_speed"] * ps["gearbox_ratio"]
    speed = seq[:, C["generator_speed"]]
    assert speed.min() < rated < speed.max()          # the trajectory crosses rated speed
    assert ours["pitch"].max() > ps["pitch_min"] + 0.02


# ---------------------------------------------------------------- the built library
def built_library():
    try:
        from discon_py.discon.build import library_path
    except ImportError:
        return None
    path = library_path()
    return path if path.exists() else None


@pytest.mark.parametrize("case", ["nrel5mw", "iea15mw_fl_mode2", "nrel5mw_shipped", "iea15mw_semi_shipped"])
def test_built_library_agrees_with_rosco(discon_files, shipped_files, tmp_path, case):
    """The built discon_py DISCON library, given the same DISCON.IN as accINFILE, agrees with ROSCO."""
    library = built_library()
    if library is None:
        pytest.skip("the discon_py DISCON library is not built (run `discon-py build`)")
    path = shipped_files[case] if case in SHIPPED else discon_files[case]
    ps = convert.read(path)
    seq = estimator_sequence(ps, 11.5) if case in SHIPPED else turbulence_sequence(ps, seed=5)
    ours = run_discon_py_library(library, path, seq, tmp_path / "discon_py")
    assert np.all(ours["fail"] == 0), ours["message"]
    theirs = run_rosco(path, seq, tmp_path / "rosco")
    assert_agree(ps, ours, theirs, f"library {case}")
    # and the library gives the law's commands (float32 output rounding only)
    law = run_discon_py(ps, seq)
    np.testing.assert_allclose(ours["pitch"], law["pitch"], rtol=0, atol=2e-7)
    np.testing.assert_allclose(ours["torque"], law["torque"], rtol=1e-7, atol=0)


# ---------------------------------------------------------------- the ten files ROSCO 2.10.6 ships
EXAMPLE_FILES = {
    "NREL-5MW": ("Test_Cases/NREL-5MW/DISCON.IN", None),
    "IEA-15-240-RWT-UMaineSemi": (
        "Test_Cases/IEA-15-240-RWT/IEA-15-240-RWT-UMaineSemi/IEA-15-240-RWT-UMaineSemi_DISCON.IN", None),
    "IEA-15-240-RWT-Monopile": (
        "Test_Cases/IEA-15-240-RWT/IEA-15-240-RWT-Monopile/IEA-15-240-RWT-Monopile_DISCON.IN", None),
    "IEA-15-240-RWT-Monopile_wDTUcontroller": (
        "Test_Cases/IEA-15-240-RWT/IEA-15-240-RWT-Monopile_wDTUcontroller/control/DISCON.IN",
        ("file", "DTU Wind Energy's basic controller")),
    "BAR_10": ("Test_Cases/BAR_10/BAR_10_DISCON.IN", None),
    "MHK_RM1": ("Test_Cases/MHK_RM1/MHK_RM1_DISCON.IN", None),
    "NREL-2p8-127": ("Test_Cases/NREL_2p8_127/NREL-2p8-127_DISCON.IN", None),
    "DISCON_v2.2.0": ("example_inputs/DISCON_v2.2.0.IN", ("PerfFileName", "an input file not supplied")),
    "minimal_DISCON": ("example_inputs/minimal_DISCON.IN", None),
    "minimal_DISCON_err": ("example_inputs/minimal_DISCON_err.IN", ("StC_Mode", "user code built into ROSCO")),
}


#: a generator speed notch added to BAR_10 so that ROSCO 2.10.6's library runs it (see below)
ROSCO_RUNNABLE = {"BAR_10": {"F_NumNotchFilts": "1", "F_NotchFreqs": "3.0", "F_NotchBetaNum": "0.1",
                             "F_NotchBetaDen": "0.25", "F_GenSpdNotch_N": "1", "F_GenSpdNotch_Ind": "1"}}
#: mean blade root moment of the example sequences (N m)
BLADE_MOMENT = 8e6


@pytest.mark.parametrize("name", list(EXAMPLE_FILES))
def test_rosco_example_files(tmp_path, name):
    """Each DISCON.IN ROSCO 2.10.6 ships is accepted, by `convert` and by the library's input reader,
    and agrees with libdiscon.so; or it is refused naming the key and the reason (an outside program, a
    missing file).  The sequences carry blade root moments and an azimuth, so IPC (NREL-2p8-127) and the
    flaps (BAR_10) act.  ROSCO 2.10.6's library crashes (SIGSEGV) on BAR_10's own file: with Flp_Mode 2
    it filters the root moments with the notch F_GenSpdNotch_Ind(F_GenSpdNotch_N + 1), past the end of
    the empty list; BAR_10 is compared with one generator speed notch added (:data:`ROSCO_RUNNABLE`),
    where its library applies that notch to the moments too, as discon_py does."""
    from discon_py.discon.controller_input import load_controller_input
    from discon_py.errors import ParameterError
    relative, refusal = EXAMPLE_FILES[name]
    source = EXAMPLES.parent / relative
    if refusal is not None:
        key, reason = refusal
        for reader in (convert.read, load_controller_input):
            with pytest.raises(ParameterError) as e:
                reader(source)
            assert e.value.key == key and reason in str(e.value), str(e.value)
        return
    assert load_controller_input(source).values == convert.read(source).values
    path = write_discon_in(source, tmp_path / "DISCON.IN", ROSCO_RUNNABLE.get(name))
    ps = convert.read(path)
    for sequence in ("steps", "turbulence"):
        seq = with_blade_loads(SEQUENCES[sequence](ps), BLADE_MOMENT)
        # start within the pitch limits (ROSCO echoes an out-of-range first pitch unsaturated, see above)
        seq[:, C["blade_pitch"]] = np.maximum(seq[:, C["blade_pitch"]], as_float32(np.array([ps["pitch_min"]]))[0])
        seq[:, C["blade_pitch"]] = np.where(seq[:, C["blade_pitch"]] < ps["pitch_min"],
                                            np.nextafter(np.float32(ps["pitch_min"]), np.float32(1)),
                                            seq[:, C["blade_pitch"]])
        ours = run_discon_py(ps, seq)
        assert set(ours["fault"]) == {0}
        assert_agree(ps, ours, run_rosco(path, seq, tmp_path / f"rosco_{sequence}"), f"{name}/{sequence}")


# ---------------------------------------------------------------- IPC and flaps
IPC_FILE = EXAMPLES / "NREL_2p8_127" / "NREL-2p8-127_DISCON.IN"
FLAP_FILE = EXAMPLES / "BAR_10" / "BAR_10_DISCON.IN"


@pytest.fixture(scope="module")
def blade_files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("blades")
    return {"ipc": write_discon_in(IPC_FILE, folder / "ipc" / "DISCON.IN", {"LoggingLevel": "0"}),
            "ipc_2p_offset": write_discon_in(IPC_FILE, folder / "ipc_2p" / "DISCON.IN", {
                "LoggingLevel": "0", "IPC_KP": "2.0e-9   0.0", "IPC_aziOffset": "0.1  0.0",
                "IPC_SatMode": "1", "IPC_CornerFreqAct": "3.0"}),
            "flaps": write_discon_in(FLAP_FILE, folder / "flaps" / "DISCON.IN",
                                     {"LoggingLevel": "0", **ROSCO_RUNNABLE["BAR_10"]})}


@pytest.mark.parametrize("case,mean_speed", [("ipc", 11.5), ("ipc", 14.0), ("ipc_2p_offset", 14.0),
                                             ("flaps", 9.0), ("flaps", 11.5)])
def test_ipc_and_flap_agreement(blade_files, tmp_path, case, mean_speed):
    """NREL-2p8-127's IPC (1P, integral, ramped in with the estimated wind, soft saturation) and, with a
    proportional term, an azimuth offset, the hard saturation and the actuator low-pass; BAR_10's flaps:
    every blade's pitch, the torque and every flap agree with libdiscon.so on closed-loop rotor inputs
    with 1P/2P blade root moments, and IPC and flaps move by tenths of a radian."""
    path = blade_files[case]
    ps = convert.read(path)
    seq = with_blade_loads(estimator_sequence(ps, mean_speed), BLADE_MOMENT)
    ours = run_discon_py(ps, seq)
    assert set(ours["fault"]) == {0}
    theirs = run_rosco(path, seq, tmp_path / "rosco")
    assert_agree(ps, ours, theirs, f"{case}/{mean_speed} m/s")
    if case.startswith("ipc"):
        spread = ours["blade_pitch"][:, 0] - ours["blade_pitch"][:, 1]
        assert np.ptp(spread) > (0.1 if mean_speed > 12 else 0.01)
    else:
        assert np.ptp(ours["flap"]) > 0.1 and np.abs(ours["flap"]).max() <= ps["flap_max_angle"] + 1e-12


@pytest.mark.parametrize("case,change,what", [("ipc", {"ipc_ki_1p": 1.01}, "pitch .*differs"),
                                              ("ipc", {"ipc_ramp_end": 1.01}, "pitch .*differs"),
                                              ("flaps", {"flap_kp": 1.01}, "flap of blade")])
def test_ipc_and_flap_agreement_fails_beyond_tolerance(blade_files, tmp_path, case, change, what):
    """A 1 % change of the IPC integral gain, of the end of its wind ramp or of the flap gain is far outside
    the tolerances."""
    path = blade_files[case]
    ps = convert.read(path)
    (name, factor), = change.items()
    seq = with_blade_loads(estimator_sequence(ps, 11.5), BLADE_MOMENT)
    theirs = run_rosco(path, seq, tmp_path / "rosco")
    assert_agree(ps, run_discon_py(ps, seq), theirs, "unchanged")
    with pytest.raises(AssertionError, match=what):
        assert_agree(ps, run_discon_py(ps.replace(**{name: factor * ps[name]}), seq), theirs, f"changed {name}")


@pytest.mark.parametrize("n_records", [N_RECORDS, 129])
@pytest.mark.parametrize("case", ["ipc", "flaps"])
def test_built_library_ipc_and_flaps_agree_with_rosco(blade_files, tmp_path, case, n_records):
    """The built library, given the DISCON.IN as accINFILE, writes ROSCO's blade pitch (42-45) and flap
    (120-122, degrees) records, also for a host whose avrSWAP ends at record 129 (the shortest the library
    accepts: every record IPC and the flaps read or write lies below it)."""
    library = built_library()
    if library is None:
        pytest.skip("the discon_py DISCON library is not built (run `discon-py build`)")
    path = blade_files[case]
    ps = convert.read(path)
    seq = with_blade_loads(estimator_sequence(ps, 11.5), BLADE_MOMENT)
    ours = run_discon_py_library(library, path, seq, tmp_path / "discon_py", n_records)
    assert np.all(ours["fail"] == 0), ours["message"]
    assert_agree(ps, ours, run_rosco(path, seq, tmp_path / "rosco"), f"library {case}, {n_records} records")
    law = run_discon_py(ps, seq)
    np.testing.assert_allclose(ours["blade_pitch"], law["blade_pitch"], rtol=0, atol=2e-7)
    np.testing.assert_allclose(ours["flap"], law["flap"], rtol=0, atol=2e-7)


# ------------------------------------------------- tower damping, pitch faults
#: ROSCO's NREL 5 MW file on the common feature set with its tower damper or a pitch actuator fault switched
#: on; PF_Offsets / PF_TimeStuck are not in the file (ROSCO reads them only with PF_Mode 1 / 2): appended
PER_BLADE_CASES = {
    "tower_damping": ({"TD_Mode": "1", "FA_KI": "0.1", "FA_HPFCornerFreq": "0.1", "FA_IntSat": "0.02"}, ""),
    "pitch_offsets": ({"PF_Mode": "1"}, "0.0  0.0349  -0.0175   ! PF_Offsets - pitch offsets of blades 1-3 [rad]\n"),
    "pitch_stuck": ({"PF_Mode": "2"}, "9999.0  30.0  70.0   ! PF_TimeStuck - time blades 1-3 stick [s]\n"),
}


@pytest.fixture(scope="module")
def per_blade_files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("per_blade")
    files = {}
    for name, (changes, extra) in PER_BLADE_CASES.items():
        path = write_discon_in(NREL, folder / name / "DISCON.IN", {**COMMON, **changes})
        path.write_text(path.read_text() + extra)
        files[name] = path
    return files


def _blade_spread(result) -> float:
    return float(np.ptp(result["blade_pitch"][:, 1] - result["blade_pitch"][:, 0]))


@pytest.mark.parametrize("sequence", ["steps", "turbulence"])
@pytest.mark.parametrize("case", list(PER_BLADE_CASES))
def test_tower_damping_and_pitch_fault_agreement(per_blade_files, tmp_path, case, sequence):
    """ROSCO's tower damper (TD_Mode 1) and pitch actuator faults (PF_Mode 1: offsets unseen by the
    controller; PF_Mode 2: blades stuck from a time on): every blade's command and the torque agree with
    libdiscon.so through region changes, and each feature moves the commands it should."""
    path = per_blade_files[case]
    ps = convert.read(path)
    seq = SEQUENCES[sequence](ps)
    ours = run_discon_py(ps, seq)
    assert set(ours["fault"]) == {0}
    assert_agree(ps, ours, run_rosco(path, seq, tmp_path / "rosco"), f"{case}/{sequence}")
    blades = ours["blade_pitch"]
    t = seq[:, C["time"]]
    if case == "tower_damping":
        plain = run_discon_py(ps.replace(tower_damping_mode="none"), seq)
        assert np.abs(blades[:, 0] - plain["blade_pitch"][:, 0]).max() > 0.005   # the damper acts
        assert _blade_spread(ours) < 1e-12                         # the same pitch on every blade
    elif case == "pitch_offsets":
        np.testing.assert_allclose(blades[:, 1] - blades[:, 0], 0.0349, atol=2e-6)
        np.testing.assert_allclose(blades[:, 2] - blades[:, 0], -0.0175, atol=2e-6)
    else:
        late = t > 70.0 + DT
        assert np.ptp(blades[t > 30.0 + DT, 1]) == 0.0 and np.ptp(blades[late, 2]) == 0.0
        assert np.ptp(blades[late, 0]) > 0.01                        # blade 1 still moves


@pytest.mark.parametrize("case,change", [("tower_damping", {"tower_damping_integral_gain": 1.01}),
                                         ("pitch_offsets", {"pitch_fault_offsets": [0.0, 0.0349 * 1.01, -0.0175]}),
                                         ("pitch_stuck", {"pitch_fault_stuck_times": [9999.0, 30.5, 70.0]})])
def test_tower_damping_and_pitch_fault_agreement_fails_beyond_tolerance(per_blade_files, tmp_path, case, change):
    """A 1 % change of the damper gain or of an offset, or a blade stuck half a second later, is far outside
    the tolerances."""
    path = per_blade_files[case]
    ps = convert.read(path)
    seq = turbulence_sequence(ps)
    theirs = run_rosco(path, seq, tmp_path / "rosco")
    assert_agree(ps, run_discon_py(ps, seq), theirs, "unchanged")
    with pytest.raises(AssertionError, match="pitch"):
        assert_agree(ps, run_discon_py(ps.replace(**change), seq), theirs, f"changed {change}")


def test_built_library_pitch_faults_agree_with_rosco(per_blade_files, tmp_path):
    """The built library, given the DISCON.IN as accINFILE, sends the faulted blade commands (42-45)."""
    library = built_library()
    if library is None:
        pytest.skip("the discon_py DISCON library is not built (run `discon-py build`)")
    path = per_blade_files["pitch_offsets"]
    ps = convert.read(path)
    seq = turbulence_sequence(ps)
    ours = run_discon_py_library(library, path, seq, tmp_path / "discon_py")
    assert np.all(ours["fail"] == 0), ours["message"]
    assert_agree(ps, ours, run_rosco(path, seq, tmp_path / "rosco"), "library pitch offsets")


# ---------------------------------------------------------------- power reference
#: ROSCO's PRC_Mode 2 with constant ratings (PRC_Comm 0): on the common feature set (k omega^2 with PI
#: transitions, constant power or constant torque above rated) and on the NREL 5 MW's own file (TSR tracking
#: on the Kalman filter's estimate, peak shaving, setpoint smoother), where the pitch rating moves the fine pitch
POWER_REFERENCE_CASES = {
    "derated_torque": (NREL, {**COMMON, "PRC_Mode": "2", "PRC_R_Torque": "0.8"}),
    "derated_speed_constant_torque": (NREL, {**COMMON, "PRC_Mode": "2", "PRC_R_Speed": "0.9", "VS_ConstPower": "0"}),
    "derated_shipped": (NREL, {"LoggingLevel": "0", "PRC_Mode": "2", "PRC_R_Speed": "0.95", "PRC_R_Torque": "0.85",
                               "PRC_R_Pitch": "0.8"}),
    # PRC_Mode 1: the generator speed scheduled on the filtered estimate, rated speed at 10 m/s falling to 90 %
    # of it at 13 m/s (the file's own TSR tracking, smoother and peak shaving around it)
    "speed_table": (NREL, {"LoggingLevel": "0", "PRC_Mode": "1", "PRC_n": "3", "PRC_WindSpeeds": "3.0  10.0  13.0",
                           "PRC_GenSpeeds": "122.91  122.91  110.6", "PRC_LPF_Freq": "0.2"}),
}


@pytest.fixture(scope="module")
def power_reference_files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("power_reference")
    return {name: write_discon_in(src, folder / name / "DISCON.IN", changes)
            for name, (src, changes) in POWER_REFERENCE_CASES.items()}


def _power_reference_sequences(case, ps):
    if case in ("derated_shipped", "speed_table"):
        return {"11.5 m/s": estimator_sequence(ps, 11.5), "14 m/s": estimator_sequence(ps, 14.0)}
    return {"steps": steps_sequence(ps), "turbulence": turbulence_sequence(ps)}


@pytest.mark.parametrize("case", list(POWER_REFERENCE_CASES))
def test_power_reference_agreement(power_reference_files, tmp_path, case):
    """Derated by torque, by speed, and by all three ratings with the fine pitch raised: the pitch and torque
    agree with libdiscon.so, and the derating lowers the torque or the pitch reference it names."""
    path = power_reference_files[case]
    ps = convert.read(path)
    assert ps["power_reference_mode"] == ("speed_table" if case == "speed_table" else "ratings")
    for label, seq in _power_reference_sequences(case, ps).items():
        ours = run_discon_py(ps, seq)
        assert set(ours["fault"]) == {0}
        assert_agree(ps, ours, run_rosco(path, seq, tmp_path / label.replace(" ", "_")), f"{case}/{label}")
        rated = run_discon_py(ps.replace(power_reference_mode="none"), seq)
        if case == "derated_torque":           # constant power: 0.8 of it above rated speed
            above = seq[:, C["generator_speed"]] > 1.02 * ps["rated_rotor_speed"] * ps["gearbox_ratio"]
            ratio = ours["torque"][above].mean() / rated["torque"][above].mean()
            assert 0.7 < ratio < 0.85, ratio
        elif case == "speed_table":             # at 14 m/s the reference is 0.9 of rated: more pitch
            if label == "14 m/s":
                assert ours["pitch"][-2000:].mean() > rated["pitch"][-2000:].mean() + 0.01
        elif case == "derated_speed_constant_torque":
            assert ours["pitch"].max() > rated["pitch"].max() + 0.01     # the lower speed reference pitches more
        else:
            assert ours["torque"].max() < rated["torque"].max() - 0.05 * ps["rated_generator_torque"]


@pytest.mark.parametrize("change", [{"power_reference_torque_rating": 0.8 * 1.01},
                                    {"power_reference_speed_rating": 0.99}])
def test_power_reference_agreement_fails_beyond_tolerance(power_reference_files, tmp_path, change):
    """A 1 % change of the torque or speed rating is far outside the tolerances."""
    path = power_reference_files["derated_torque"]
    ps = convert.read(path)
    seq = turbulence_sequence(ps)
    theirs = run_rosco(path, seq, tmp_path / "rosco")
    assert_agree(ps, run_discon_py(ps, seq), theirs, "unchanged")
    with pytest.raises(AssertionError, match="differs"):
        assert_agree(ps, run_discon_py(ps.replace(**change), seq), theirs, f"changed {change}")


def test_built_library_power_reference_agrees_with_rosco(power_reference_files, tmp_path):
    """The built library, given the derated DISCON.IN as accINFILE, writes ROSCO's pitch and torque."""
    library = built_library()
    if library is None:
        pytest.skip("the discon_py DISCON library is not built (run `discon-py build`)")
    path = power_reference_files["derated_torque"]
    ps = convert.read(path)
    seq = turbulence_sequence(ps)
    ours = run_discon_py_library(library, path, seq, tmp_path / "discon_py")
    assert np.all(ours["fail"] == 0), ours["message"]
    assert_agree(ps, ours, run_rosco(path, seq, tmp_path / "rosco"), "library derated torque")


# ---------------------------------------------------------------- shutdown procedure
SHUTDOWN_CASES = {
    # timed stages: a slow first stage, then a faster one, triggered at 60 s
    "time_trigger": {"SD_EnableTime": "1", "SD_Time": "60.0", "SD_Method": "1", "SD_Stage_N": "2",
                     "SD_StageTime": "8.0  1000.0", "SD_MaxPitchRate": "0.01  0.0218",
                     "SD_MaxTorqueRate": "1000.0  4000.0"},
    # stages by pitch, triggered by the filtered generator speed above 1.08 x rated
    "speed_trigger_pitch_stages": {"SD_EnableGenSpeed": "1", "SD_MaxGenSpd": "131.0", "SD_Method": "2",
                                   "SD_Stage_N": "2", "SD_StagePitch": "0.3  0.6", "SD_MaxPitchRate": "0.02  0.05",
                                   "SD_MaxTorqueRate": "2000.0  6000.0"},
    # the filtered pitch above 0.12 rad, from 20 s on
    "pitch_trigger": {"SD_EnablePitch": "1", "SD_MaxPit": "0.12", "SD_TimeActivate": "20.0"},
    # the yaw error (record 24) swinging past 30 deg
    "yaw_error_trigger": {"SD_EnableYawError": "1", "SD_MaxYawError": "30.0"},
}


@pytest.fixture(scope="module")
def shutdown_files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("shutdown")
    return {name: write_discon_in(NREL, folder / name / "DISCON.IN", {**COMMON, "SD_Mode": "1", **changes})
            for name, changes in SHUTDOWN_CASES.items()}


def _with_yaw_error(seq: np.ndarray) -> np.ndarray:
    """A yaw error that swings +-45 deg over 100 s, crossing 30 deg after about 25 s."""
    seq = seq.copy()
    seq[:, C["nacelle_vane"]] = np.radians(45.0) * np.sin(2 * np.pi * seq[:, C["time"]] / 100.0)
    return as_float32(seq)


@pytest.mark.parametrize("sequence", ["steps", "turbulence"])
@pytest.mark.parametrize("case", list(SHUTDOWN_CASES))
def test_shutdown_procedure_agreement(shutdown_files, tmp_path, case, sequence):
    """ROSCO's shutdown procedure (SD_Mode 1) by each trigger, with timed and pitch-angle stages: every blade's
    pitch and the torque agree with libdiscon.so, and after the trigger the pitch only rises and the torque
    only falls."""
    path = shutdown_files[case]
    ps = convert.read(path)
    assert ps["shutdown_enabled"]
    seq = SEQUENCES[sequence](ps)
    if case == "yaw_error_trigger":
        seq = _with_yaw_error(seq)
    ours = run_discon_py(ps, seq)
    assert set(ours["fault"]) == {0}
    assert_agree(ps, ours, run_rosco(path, seq, tmp_path / "rosco"), f"{case}/{sequence}")
    plain = run_discon_py(ps.replace(shutdown_enabled=False), seq)
    moved = np.flatnonzero(np.abs(ours["pitch"] - plain["pitch"]) > 1e-9)
    assert moved.size > 0, "the procedure never fired"
    k = int(moved[0])
    assert np.all(np.diff(ours["pitch"][k:]) >= -1e-12) and np.all(np.diff(ours["torque"][k:]) <= 1e-9)
    assert ours["pitch"][-1] > plain["pitch"][-1] + 0.05


def test_shutdown_procedure_agreement_fails_beyond_tolerance(shutdown_files, tmp_path):
    """A stage's pitch rate 1 % off, or the trigger time half a second late, is far outside the tolerances."""
    path = shutdown_files["time_trigger"]
    ps = convert.read(path)
    seq = turbulence_sequence(ps)
    theirs = run_rosco(path, seq, tmp_path / "rosco")
    assert_agree(ps, run_discon_py(ps, seq), theirs, "unchanged")
    for change in ({"shutdown_pitch_rates": [0.0101, 0.0218]}, {"shutdown_time": 60.5}):
        with pytest.raises(AssertionError, match="differs"):
            assert_agree(ps, run_discon_py(ps.replace(**change), seq), theirs, f"changed {change}")


# ---------------------------------------------------------------- tower resonance avoidance
RESONANCE_CASES = {
    # the NREL 5 MW's own file (TSR tracking on the Kalman filter's estimate): rotor speeds 1.0-1.1 rad/s
    # avoided, which its reference crosses at 9 m/s
    "tsr_tracking": (NREL, {"LoggingLevel": "0", "TRA_Mode": "1", "TRA_ExclSpeed": "1.05", "TRA_ExclBand": "0.1",
                            "TRA_RateLimit": "0.01"}),
    # k omega^2 with transitions: the band holds the region 2.5 reference below rated (1.2671 rad/s)
    "transitions": (NREL, {**COMMON, "TRA_Mode": "1", "TRA_ExclSpeed": "1.29", "TRA_ExclBand": "0.06",
                           "TRA_RateLimit": "0.01"}),
}


@pytest.mark.parametrize("case", list(RESONANCE_CASES))
def test_resonance_avoidance_agreement(tmp_path, case):
    """ROSCO's tower resonance avoidance (TRA_Mode 1) on TSR tracking and on the torque transitions: pitch and
    torque agree with libdiscon.so, and the avoidance changes the torque."""
    source, changes = RESONANCE_CASES[case]
    path = write_discon_in(source, tmp_path / "DISCON.IN", changes)
    ps = convert.read(path)
    assert ps["resonance_avoidance"]
    seq = estimator_sequence(ps, 9.0) if case == "tsr_tracking" else near_rated_sequence(ps)
    ours = run_discon_py(ps, seq)
    assert set(ours["fault"]) == {0}
    assert_agree(ps, ours, run_rosco(path, seq, tmp_path / "rosco"), case)
    plain = run_discon_py(ps.replace(resonance_avoidance=False), seq)
    assert np.abs(ours["torque"] - plain["torque"]).max() > 0.01 * ps["rated_generator_torque"]


def test_resonance_avoidance_agreement_fails_beyond_tolerance(tmp_path):
    source, changes = RESONANCE_CASES["tsr_tracking"]
    path = write_discon_in(source, tmp_path / "DISCON.IN", changes)
    ps = convert.read(path)
    seq = estimator_sequence(ps, 9.0)
    theirs = run_rosco(path, seq, tmp_path / "rosco")
    assert_agree(ps, run_discon_py(ps, seq), theirs, "unchanged")
    with pytest.raises(AssertionError, match="differs"):
        assert_agree(ps, run_discon_py(ps.replace(resonance_rate_limit=0.0101), seq), theirs, "rate limit 1 % off")


# ---------------------------------------------------------------- yaw control
def _with_wind_direction(seq: np.ndarray) -> np.ndarray:
    """A wind direction that swings +-20 deg over 120 s, seen by a nacelle held at a heading of 0.3 rad: the
    vane (record 24) is the direction minus the heading."""
    seq = seq.copy()
    t = seq[:, C["time"]]
    direction = 0.3 + np.radians(20.0) * np.sin(2 * np.pi * t / 120.0)
    seq[:, C["nacelle_heading"]] = 0.3
    seq[:, C["nacelle_vane"]] = direction - 0.3
    return as_float32(seq)


@pytest.mark.parametrize("switch", ["0.0", "11.0"])
def test_yaw_rate_control_agreement(tmp_path, switch):
    """ROSCO's yaw rate control (Y_ControlMode 1) on the NREL 5 MW's own file (the filtered Kalman estimate
    picks the deadband when Y_uSwitch is 11 m/s) with a misalignment setpoint: the yaw rate command
    (record 48), the pitch and the torque agree with libdiscon.so, and it yaws both ways."""
    path = write_discon_in(NREL, tmp_path / "DISCON.IN", {"LoggingLevel": "0", "Y_ControlMode": "1",
                                                          "Y_uSwitch": switch, "Y_MErrSet": "-3.0"})
    ps = convert.read(path)
    assert ps["yaw_mode"] == "rate"
    seq = _with_wind_direction(estimator_sequence(ps, 11.5))
    ours = run_discon_py(ps, seq)
    assert set(ours["fault"]) == {0}
    assert_agree(ps, ours, run_rosco(path, seq, tmp_path / "rosco"), f"yaw, Y_uSwitch {switch}")
    assert set(np.unique(np.sign(ours["yaw_rate"]))) == {-1.0, 0.0, 1.0}
    assert np.abs(ours["yaw_rate"]).max() == pytest.approx(ps["yaw_rate"])


def test_yaw_rate_control_agreement_fails_beyond_tolerance(tmp_path):
    path = write_discon_in(NREL, tmp_path / "DISCON.IN", {"LoggingLevel": "0", "Y_ControlMode": "1"})
    ps = convert.read(path)
    seq = _with_wind_direction(estimator_sequence(ps, 11.5))
    theirs = run_rosco(path, seq, tmp_path / "rosco")
    assert_agree(ps, run_discon_py(ps, seq), theirs, "unchanged")
    with pytest.raises(AssertionError, match="yaw rate differs"):
        assert_agree(ps, run_discon_py(ps.replace(yaw_deadband_high=1.05 * ps["yaw_deadband_high"]), seq), theirs,
                     "deadband 5 % wider")


def test_built_library_yaw_rate_agrees_with_rosco(tmp_path):
    """The built library writes the yaw rate command to record 48 as ROSCO does."""
    library = built_library()
    if library is None:
        pytest.skip("the discon_py DISCON library is not built (run `discon-py build`)")
    path = write_discon_in(NREL, tmp_path / "DISCON.IN", {"LoggingLevel": "0", "Y_ControlMode": "1"})
    ps = convert.read(path)
    seq = _with_wind_direction(estimator_sequence(ps, 11.5))
    ours = run_discon_py_library(library, path, seq, tmp_path / "discon_py")
    assert np.all(ours["fail"] == 0), ours["message"]
    assert_agree(ps, ours, run_rosco(path, seq, tmp_path / "rosco"), "library yaw")
    assert np.abs(ours["yaw_rate"]).max() > 0.0


# ---------------------------------------------------------------- start-up procedure
#: released at 10 s, freewheeling until the filtered rotor speed has stayed near 0.8 rad/s for 15 s, then two
#: load stages (30 % then full torque) of 10 s ramps and 5 s holds
STARTUP = {**COMMON, "SU_Mode": "1", "SU_StartTime": "10.0", "SU_FW_MinDuration": "15.0",
           "SU_RotorSpeedThresh": "0.8", "SU_LoadStages_N": "2", "SU_LoadStages": "0.3  1.0",
           "SU_LoadRampDuration": "10.0  10.0", "SU_LoadHoldDuration": "5.0  5.0"}


@pytest.mark.parametrize("sequence", ["ramp", "steps"])
def test_startup_procedure_agreement(tmp_path, sequence):
    """ROSCO's start-up (SU_Mode 1): waiting with the pitch held, freewheeling without torque, two load stages;
    pitch and torque agree with libdiscon.so, the torque is zero until loading, and full torque is reached."""
    path = write_discon_in(NREL, tmp_path / "DISCON.IN", STARTUP)
    ps = convert.read(path)
    assert ps["startup_enabled"] and ps["startup_rotor_speed_threshold"] == 0.8
    seq = SEQUENCES[sequence](ps)
    ours = run_discon_py(ps, seq)
    assert set(ours["fault"]) == {0}
    assert_agree(ps, ours, run_rosco(path, seq, tmp_path / "rosco"), f"start-up/{sequence}")
    t = seq[:, C["time"]]
    assert np.all(ours["torque"][t < 25.0] <= ps["torque_min"] + 1e-9)
    assert ours["torque"][t > 60.0].max() > 0.5 * ps["rated_generator_torque"]


def test_startup_procedure_agreement_fails_beyond_tolerance(tmp_path):
    path = write_discon_in(NREL, tmp_path / "DISCON.IN", STARTUP)
    ps = convert.read(path)
    seq = ramp_sequence(ps)
    theirs = run_rosco(path, seq, tmp_path / "rosco")
    assert_agree(ps, run_discon_py(ps, seq), theirs, "unchanged")
    with pytest.raises(AssertionError, match="differs"):
        assert_agree(ps, run_discon_py(ps.replace(startup_load_stages=[0.303, 1.0]), seq), theirs, "first load 1 % up")


# ---------------------------------------------------------------- active wake control
#: the helix (n = 1) at 0.05 Hz and 2 deg, and a collective pulse (n = 0) at 0.02 Hz and 1 deg from 30 deg
WAKE_CONTROL = {**COMMON, "AWC_Mode": "1", "AWC_NumModes": "2", "AWC_n": "1  0", "AWC_harmonic": "1  1",
                "AWC_freq": "0.05  0.02", "AWC_amp": "2.0  1.0", "AWC_clockangle": "0.0  30.0"}


def test_active_wake_control_agreement(tmp_path):
    """ROSCO's active wake control (AWC_Mode 1, the complex number method) with a helix and a pulse: every
    blade's pitch agrees with libdiscon.so, and the blades move apart by the helix's amplitude."""
    path = write_discon_in(NREL, tmp_path / "DISCON.IN", WAKE_CONTROL)
    ps = convert.read(path)
    assert ps["wake_control_mode"] == "complex"
    seq = with_blade_loads(turbulence_sequence(ps), 1.0e6)
    ours = run_discon_py(ps, seq)
    assert set(ours["fault"]) == {0}
    assert_agree(ps, ours, run_rosco(path, seq, tmp_path / "rosco"), "wake control")
    spread = ours["blade_pitch"][:, 0] - ours["blade_pitch"][:, 1]
    assert np.ptp(spread) > math.radians(4.0)                 # 2 deg of helix, 120 deg apart: up to 2 sqrt(3)


def test_active_wake_control_agreement_fails_beyond_tolerance(tmp_path):
    path = write_discon_in(NREL, tmp_path / "DISCON.IN", WAKE_CONTROL)
    ps = convert.read(path)
    seq = with_blade_loads(turbulence_sequence(ps), 1.0e6)
    theirs = run_rosco(path, seq, tmp_path / "rosco")
    assert_agree(ps, run_discon_py(ps, seq), theirs, "unchanged")
    with pytest.raises(AssertionError, match="differs"):
        assert_agree(ps, run_discon_py(ps.replace(wake_control_frequencies=[0.0505, 0.02]), seq), theirs,
                     "helix frequency 1 % up")


def test_shutdown_procedure_with_the_pitch_actuator_model_agrees(tmp_path):
    """The IEA 15 MW semi's own file (second-order pitch actuator model, PA_Mode 2, on the collective command)
    with a timed shutdown: the procedure acts before the actuator model, as ROSCO's, and agrees."""
    path = write_discon_in(IEA, tmp_path / "DISCON.IN", {"LoggingLevel": "0", "SD_Mode": "1", "SD_EnableTime": "1",
                                                         "SD_Time": "40.0", "SD_MaxPitchRate": "0.0349",
                                                         "SD_MaxTorqueRate": "1.0e6"})
    ps = convert.read(path)
    assert ps["shutdown_enabled"] and ps["pitch_actuator_model"] == "second_order"
    seq = estimator_sequence(ps, 14.0)
    ours = run_discon_py(ps, seq)
    assert set(ours["fault"]) == {0}
    assert_agree(ps, ours, run_rosco(path, seq, tmp_path / "rosco"), "shutdown with PA_Mode 2")
    assert ours["pitch"][-1] > 0.9


@pytest.mark.parametrize("yaw_control", ["0", "1"])
def test_the_estimators_hub_wind_is_projected_by_the_vane_as_rosco(tmp_path, yaw_control):
    """ROSCO multiplies the filtered hub-height wind by cos of the filtered vane angle (record 24), its low-pass
    at F_YawErr with yaw control on and holding the first sample without (F_YawErr unread): with a vane
    angle swinging around 15 deg, the NREL 5 MW's own file (Kalman filter, TSR tracking) agrees either way."""
    path = write_discon_in(NREL, tmp_path / "DISCON.IN", {"LoggingLevel": "0", "Y_ControlMode": yaw_control})
    ps = convert.read(path)
    assert ps["wind_estimator_vane_projection"]
    seq = estimator_sequence(ps, 9.0)
    seq[:, C["nacelle_vane"]] = np.radians(15.0 + 10.0 * np.sin(2 * np.pi * seq[:, C["time"]] / 50.0))
    seq = as_float32(seq)
    ours = run_discon_py(ps, seq)
    assert set(ours["fault"]) == {0}
    assert_agree(ps, ours, run_rosco(path, seq, tmp_path / "rosco"), f"vane projection, Y_ControlMode {yaw_control}")
    unprojected = run_discon_py(ps.replace(wind_estimator_vane_projection=False), seq)
    assert np.abs(unprojected["torque"] - ours["torque"]).max() > 1e-3 * ps["rated_generator_torque"]
