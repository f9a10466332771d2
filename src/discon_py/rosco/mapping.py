"""Map the settings of a parsed ROSCO ``DISCON.IN`` onto discon_py parameters: which
settings are supported, which have no effect, which are refused, and the defaults for
what a DISCON.IN lacks.

Mapping (ROSCO key -> discon_py parameter)
------------------------------------------
* ``PC_GS_angles / PC_GS_KP / PC_GS_KI`` -> ``controller.schedule.pitch / kp / ki``
  (``PC_GS_KD``, ``PC_GS_TF`` must be zero); the schedule input is ROSCO's:
  a second-order low-pass (damping 0.7) at ``F_LPFCornerFreq / 4`` of the
  previous pitch command;
* ``PC_RefSpd / WE_GearboxRatio`` -> ``turbine.rated_rotor_speed``
  (``VS_RefSpd`` must equal ``PC_RefSpd``); ``PC_FinePit`` ->
  ``actuators.pitch_min`` (``PC_MinPit`` must not exceed it); ``PC_MaxPit``,
  ``PC_MaxRat`` -> ``pitch_max``, ``pitch_rate_max`` (``PC_MinRat`` must be
  ``-PC_MaxRat``); ``PC_Switch`` -> ``controller.torque.region3_pitch_margin``;
* ``VS_ControlMode`` 1 -> ``torque_law = k_omega2_pi_transitions`` with
  ``VS_Rgn2K``, ``VS_KP``, ``VS_KI``, ``VS_ArSatTq / VS_RtTq``, ``VS_MinOMSpd``;
  0 -> ``torque_law = none``; ``VS_ConstPower`` -> ``region3_mode``;
  ``VS_RtTq``, ``VS_RtPwr``, ``VS_GenEff / 100``, ``VS_MaxTq / VS_RtTq``,
  ``VS_MinTq``, ``VS_MaxRat`` -> rated torque, rated power, efficiency,
  ``torque_max_ratio``, ``torque_min``, ``torque_rate_max``;
* ``F_LPFType / F_LPFCornerFreq / F_LPFDamping`` -> ``controller.speed_filter``;
  one notch listed in ``F_GenSpdNotch_Ind`` -> the speed notch;
* ``Fl_Mode`` 1 / 2 -> pitch compensation on the tower-top fore-aft
  acceleration (record 53) / the nacelle pitch acceleration (record 83),
  integrated backward Euler after ``F_FlCornerFreq`` (second-order low-pass)
  and ``F_FlHighPassFreq``; ``Fl_Kp`` (a single value, or ``Fl_n`` equal
  values: ROSCO schedules it on the estimated wind speed, discon_py on pitch)
  -> ``kc_pitch`` (times ``thrust_lever`` for ``Fl_Mode`` 1, whose signal is a
  velocity in m/s);
* ``SS_Mode / SS_VSGain / SS_PCGain / F_SSCornerFreq`` -> ``controller.setpoint_smoother``;
* ``IPC_ControlMode`` 1 / 2 -> ``controller.ipc.mode`` 1p / 1p_2p with
  ``IPC_Vramp``, ``IPC_KP``, ``IPC_KI``, ``IPC_aziOffset``, ``IPC_IntSat``,
  ``IPC_SatMode``, ``IPC_CornerFreqAct`` (refused with ``PA_Mode`` > 0);
* ``Flp_Mode`` 2 -> ``controller.flaps`` with ``Flp_Kp``, ``Flp_Ki``,
  ``Flp_MaxPit``, ``F_FlpCornerFreq`` and, with one generator speed notch,
  that notch on the moments (ROSCO's behaviour); ``Flp_Mode`` 1 / 3, a
  non-zero ``Flp_Angle`` and ``F_GenSpdNotch_N`` > 1 are refused;
* ``TD_Mode`` 1 -> ``controller.tower_damping`` with ``FA_KI``,
  ``FA_HPFCornerFreq``, ``FA_IntSat``; ``PF_Mode`` 1 / 2 ->
  ``controller.pitch_faults`` with ``PF_Offsets`` / ``PF_TimeStuck``
  (both refused with ``PA_Mode`` > 0, as IPC);
* ``PRC_Mode`` 2 with ``PRC_Comm`` 0 -> ``controller.power_reference`` with
  ``PRC_R_Speed``, ``PRC_R_Torque``, ``PRC_R_Pitch`` and (``PRC_R_Pitch`` not
  1) ``PRC_R_Table`` / ``PRC_Pitch_Table``; ``PRC_Mode`` 1 -> the speed table
  ``PRC_WindSpeeds`` / ``PRC_GenSpeeds`` with ``PRC_LPF_Freq``; ``PRC_Comm`` 1 / 2
  are refused;
* ``Y_ControlMode`` 1 -> ``controller.yaw`` with ``F_YawErr``, ``Y_uSwitch``,
  ``Y_ErrThresh``, ``Y_Rate``, ``Y_MErrSet`` (degrees to rad); 2 is refused;
* ``AWC_Mode`` 1 -> ``controller.wake_control`` with ``AWC_n``, ``AWC_freq``,
  ``AWC_amp`` and ``AWC_clockangle`` (degrees to rad); 2 is refused;
* ``TRA_Mode`` 1 -> ``controller.resonance_avoidance`` with ``TRA_ExclSpeed``,
  ``TRA_ExclBand``, ``TRA_RateLimit``;
* ``SU_Mode`` 1 -> ``controller.startup`` with the ``SU_*`` times, threshold,
  filter and load stages;
* ``SD_Mode`` 1 -> ``controller.shutdown`` with the ``SD_*`` triggers,
  filters, ``SD_Method``, stages and rates (``SD_MaxYawError`` from degrees);
* ``WE_BladeRadius``, ``WE_GearboxRatio``, ``WE_Jtot``, ``WE_RhoAir``,
  ``PerfFileName`` (relative to the DISCON.IN) -> rotor radius, gearbox
  ratio, rotor inertia (``WE_Jtot`` minus the generator's share), air density,
  performance table.

ROSCO behaviour reproduced by the mapping: ``first_call = hold``, the gain
schedule, the torque state machine, the setpoint smoother's start-up
(``first_call_power = rosco``), no region-3 hysteresis, and no overspeed
shutdown (a companion file may switch discon_py's on; ROSCO's shutdown
procedure, ``SD_Mode 1``, maps to ``controller.shutdown``).

Companion file and defaults
---------------------------
Quantities a DISCON.IN lacks come from an optional companion YAML file (a
partial discon_py parameter file), by default ``<DISCON.IN name>.discon_py.yaml``
next to it.  It may set any discon_py key that the DISCON.IN does not
determine (platform model, hub height, rated wind speed, generator inertia,
the overspeed protection, discon_py's torque compensation and platform
actuators...); setting a key that comes from the DISCON.IN is an error.
Without it the defaults of :data:`DEFAULT_NOTES` apply; none of them is read
by the per-step law except ``thrust_lever`` where ``Fl_Mode`` 1 cancels it.

``discon-py convert DISCON.IN -o PARAMS.yaml`` (:func:`cli_convert`) writes
the complete equivalent discon_py file, listing the assumptions and the
accepted settings without effect in its header.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import ParameterError
from ..params.declarations import BY_KEY, NOTCH_CAPACITY
from .discon_in import DisconIn

#: mode flags that must be 0: key -> the ROSCO feature discon_py does not implement
UNSUPPORTED_FLAGS = {
    "VS_FBP": "fixed-blade-pitch region-3 torque control",
    "Ext_Mode": "an external controller library: an outside program",
    "ZMQ_Mode": "the ZeroMQ interface: an outside program",
    "CC_Mode": "ROSCO cable control, user code built into ROSCO's library (1) or an open-loop input file (2) "
               "(discon_py has its own, set in the companion file)",
    "StC_Mode": "ROSCO structural control, user code built into ROSCO's library (1) or an open-loop input file "
                "(2) (discon_py's ballast control is set in the companion file)",
    "OL_Mode": "open-loop control from the input file OL_Filename",
}


#: settings accepted although they change no command (reported in the converted file's header)
NO_EFFECT = {
    "LoggingLevel": "ROSCO's debug files are not written",
    "DT_Out": "ROSCO's debug files are not written",
    "Echo": "no echo file is written",
    "Ext_Interface": "the extended records are read as the enabled features need them",
}


#: documented defaults for quantities a DISCON.IN lacks (overridable in the companion file)
DEFAULT_NOTES = {
    "turbine.name": "the turbine named in the DISCON.IN's title line, else the file name",
    "turbine.hub_height": "1.33 x rotor radius (ASSUMPTION; NREL 5 MW 1.43, DTU 10 MW 1.33, IEA 15 MW 1.24)",
    "turbine.generator_inertia": "0: WE_Jtot is taken as the rotor inertia",
    "turbine.rated_wind_speed": "(2 P_rated / (eta rho pi R^2 Cp_max))^(1/3) from the performance table",
    "turbine.cut_in_wind_speed": "3 m/s (ASSUMPTION)",
    "turbine.cut_out_wind_speed": "25 m/s (ASSUMPTION)",
    "platform": "a generic floating platform scaled to the rotor (ASSUMPTION): thrust lever = hub height, "
                "rated thrust heels it 5 deg, pitch period 30 s, 5 % of critical damping",
    "controller.safety.overspeed_protection": "false, as ROSCO with SD_Mode 0",
    "platform.pitch_stiffness_includes_lines": "false: a DISCON.IN knows no cable lines, so the generic "
                                               "platform's k_t is its own and the simulator's default lines "
                                               "(ASSUMPTION) add to it",
}


_DEFAULT_CUT_IN = 3.0


_DEFAULT_CUT_OUT = 25.0


_HUB_HEIGHT_PER_RADIUS = 1.33


_PLATFORM_HEEL_AT_RATED = math.radians(5.0)


_PLATFORM_PERIOD = 30.0


_PLATFORM_DAMPING_RATIO = 0.05


#: ROSCO fixes the damping of the schedule's input filter and its corner at a quarter of F_LPFCornerFreq
_SCHEDULE_FILTER_DAMPING = 0.7


_SCHEDULE_FILTER_FRACTION = 0.25


# ----------------------------------------------------------------- mapping
@dataclass
class Mapping:
    """The discon_py data derived from a DISCON.IN, before the companion file."""

    mapped: dict[str, Any]       # dotted discon_py key -> value fixed by the DISCON.IN
    origin: dict[str, str]       # dotted discon_py key -> the ROSCO key(s) it comes from
    notes: list[str]             # accepted settings without effect

    def put(self, key: str, value: Any, rosco: str) -> None:
        """Record the discon_py ``key``'s ``value`` and the ROSCO key(s) it comes from."""
        assert key in BY_KEY, key
        self.mapped[key] = value
        self.origin[key] = rosco


@dataclass
class _Notches:
    """ROSCO's list of notch filters (F_NotchFreqs, F_NotchBetaNum, F_NotchBetaDen, of
    F_NumNotchFilts entries) and how many of them filter the generator speed
    (F_GenSpdNotch_N) and the floating feedback signal (F_TwrTopNotch_N)."""

    count: int
    frequencies: list[float]
    beta_num: list[float]
    beta_den: list[float]
    generator_speed: int
    tower_top: int


def _check_flags(d: DisconIn) -> dict[str, int]:
    """Every mode flag; all unsupported settings are collected and the first (in file order) raised,
    the others named in the error's detail."""
    flags: dict[str, int] = {}
    problems: list[tuple[int, str, str, int]] = []
    for key, feature in UNSUPPORTED_FLAGS.items():
        v = d.integer(key, 0)
        flags[key] = v
        if v != 0:
            problems.append((_line(d, key), key, f"0 ({feature} is not implemented by discon_py)", v))
    for key, (allowed, why) in _FLAG_CHOICES.items():
        v = d.integer(key, 0)
        flags[key] = v
        if v not in allowed:
            problems.append((_line(d, key), key, why, v))
    if problems:
        problems.sort()
        _, key, expected, v = problems[0]
        e = d.error(key, expected, v)
        if len(problems) > 1:
            others = ", ".join(f"{k} {x}" for _, k, _, x in problems[1:])
            e = ParameterError(e.source, e.key, e.expected, e.found,
                               detail=f"{e.detail}; also not supported: {others}")
        raise e
    return flags


def _line(d: DisconIn, key: str) -> int:
    e = d.entries.get(key.upper())
    return e.line if e else 10 ** 9


def _close(a: float, b: float, rel: float = 1e-6) -> bool:
    return abs(a - b) <= rel * max(abs(a), abs(b), 1e-12)


def map_settings(d: DisconIn) -> Mapping:
    """Check every setting and derive the discon_py values fixed by the DISCON.IN, one ROSCO
    module after another (the order of the keys in the converted file)."""
    flags = _check_flags(d)
    mp = Mapping({}, {}, [])
    _note_settings_without_effect(d, mp)
    rated_torque = _map_turbine(d, mp)
    _map_blade_pitch(d, mp)
    notches = _map_speed_filter(d, flags, mp)
    _map_generator_torque(d, flags, mp, rated_torque)
    _map_wind_estimator(d, flags, mp)
    _map_peak_shaving(d, flags, mp)
    _map_pitch_actuator(d, flags, mp)
    _map_setpoint_smoother(d, flags, mp)
    _map_floating_feedback(d, flags, mp, notches)
    _map_ipc(d, flags, mp)
    _map_flaps(d, flags, mp, notches)
    _map_tower_damping(d, flags, mp)
    _map_pitch_faults(d, flags, mp)
    _map_power_reference(d, flags, mp)
    _map_shutdown(d, flags, mp)
    _map_startup(d, flags, mp)
    _map_resonance_avoidance(d, flags, mp)
    _map_yaw(d, flags, mp)
    _map_wake_control(d, flags, mp)
    mp.put("controller.initialisation.first_call", "hold", "ROSCO's first call")
    mp.mapped["_jtot"] = d.number("WE_Jtot", 0.0)
    return mp


def _note_settings_without_effect(d: DisconIn, mp: Mapping) -> None:
    """A note for each setting of :data:`NO_EFFECT` the file switches on."""
    for key, why in NO_EFFECT.items():
        if d.entry(key) is not None and d.number(key, 0.0) != 0.0:
            mp.notes.append(f"{key} {' '.join(d.entries[key.upper()].values)}: accepted, no effect ({why})")


def _map_turbine(d: DisconIn, mp: Mapping) -> float:
    """The turbine: gearbox, rotor, generator, rated speed and power, air density and the
    performance table (which must exist).  Returns the rated generator torque (N m)."""
    put = mp.put
    gearbox = d.number("WE_GearboxRatio", expected="a gearbox ratio >= 1")
    if gearbox < 1.0:
        raise d.error("WE_GearboxRatio", "a gearbox ratio >= 1", gearbox)
    put("turbine.gearbox_ratio", gearbox, "WE_GearboxRatio")
    put("turbine.rotor_radius", d.number("WE_BladeRadius", expected="the blade radius (m)"), "WE_BladeRadius")
    mp.mapped["_name"] = d.title or d.path.name
    eff_percent = d.number("VS_GenEff", expected="the generator efficiency in %")
    put("turbine.generator_efficiency", eff_percent / 100.0, "VS_GenEff")
    pc_ref = d.number("PC_RefSpd", expected="the rated generator speed (rad/s)")
    vs_ref = d.number("VS_RefSpd", expected="the rated generator speed (rad/s)")
    if not _close(pc_ref, vs_ref):
        put("controller.torque.reference_speed", vs_ref, "VS_RefSpd")
    put("turbine.rated_rotor_speed", pc_ref / gearbox, "PC_RefSpd / WE_GearboxRatio")
    put("turbine.min_rotor_speed", d.number("VS_MinOMSpd", 0.0) / gearbox, "VS_MinOMSpd / WE_GearboxRatio")
    rated_torque = d.number("VS_RtTq", expected="the rated generator torque (N m)")
    if rated_torque <= 0.0:
        raise d.error("VS_RtTq", "a positive rated generator torque (N m)", rated_torque)
    put("turbine.rated_generator_torque", rated_torque, "VS_RtTq")
    put("turbine.rated_power", d.number("VS_RtPwr", expected="the rated power (W)"), "VS_RtPwr")
    put("turbine.air_density", d.number("WE_RhoAir", 1.225), "WE_RhoAir")
    table = d.string("PerfFileName")
    if not table or table.lower() == "unused":
        raise d.error("PerfFileName", "the rotor performance file (discon_py needs it for tuning and simulation)",
                      table if table else "missing key")
    table_path = Path(table) if Path(table).is_absolute() else d.path.resolve().parent / table
    try:
        exists = table_path.is_file()
    except OSError as e:  # a name too long for the file system, a loop of links
        raise d.error("PerfFileName", "an existing rotor performance file",
                      f"a name of {len(table)} characters ({e.strerror or type(e).__name__})") from None
    if not exists:
        raise d.error("PerfFileName", "an existing rotor performance file (an input file not supplied with this "
                      "DISCON.IN)", f"{table} ({table_path} does not exist)")
    put("turbine.performance_table", table, "PerfFileName")
    return rated_torque


def _map_blade_pitch(d: DisconIn, mp: Mapping) -> None:
    """Blade pitch control: the PI gain schedule (no derivative term), the pitch limits and rate
    limit (symmetric), and the region-3 switch."""
    put = mp.put
    n = d.integer("PC_GS_n", None)
    if n < 1:
        raise d.error("PC_GS_n", "at least 1 gain-schedule entry", n)
    put("controller.schedule.pitch", d.array("PC_GS_angles", n), "PC_GS_angles")
    put("controller.schedule.kp", d.array("PC_GS_KP", n), "PC_GS_KP")
    put("controller.schedule.ki", d.array("PC_GS_KI", n), "PC_GS_KI")
    for key in ("PC_GS_KD", "PC_GS_TF"):
        vals = d.array(key, n, 0.0)
        if any(v != 0.0 for v in vals):
            raise d.error(key, "zeros (the derivative term is not implemented by discon_py)",
                          vals if n > 1 else vals[0])
    min_pit = d.number("PC_MinPit", expected="the minimum pitch (rad)")
    fine_pit = d.number("PC_FinePit", expected="the fine pitch (rad)")
    if fine_pit < min_pit:
        raise d.error("PC_FinePit", f"a value >= PC_MinPit ({min_pit!r}): discon_py has one lower pitch limit",
                      fine_pit)
    put("actuators.pitch_min", fine_pit, "PC_FinePit")
    put("actuators.pitch_floor", min_pit, "PC_MinPit")
    put("actuators.pitch_max", d.number("PC_MaxPit", expected="the maximum pitch (rad)"), "PC_MaxPit")
    max_rat = d.number("PC_MaxRat", expected="the pitch rate limit (rad/s)")
    min_rat = d.number("PC_MinRat", -max_rat)
    if not _close(min_rat, -max_rat):
        raise d.error("PC_MinRat", f"-PC_MaxRat ({-max_rat!r}): discon_py has one symmetric pitch rate limit",
                      min_rat)
    put("actuators.pitch_rate_max", max_rat, "PC_MaxRat")
    put("controller.torque.region3_pitch_margin", d.number("PC_Switch", 0.0), "PC_Switch")
    put("controller.torque.region3_hysteresis", 0.0, "PC_Switch (ROSCO switches without hysteresis)")


def _map_speed_filter(d: DisconIn, flags: dict[str, int], mp: Mapping) -> _Notches:
    """The generator speed low-pass and notches, and ROSCO's fixed input filter of the gain
    schedule.  Returns the file's notch list, which the floating feedback and the flaps read."""
    put = mp.put
    lpf = d.number("F_LPFCornerFreq", expected="the speed low-pass corner (rad/s)")
    put("controller.speed_filter.order", flags["F_LPFType"], "F_LPFType")
    put("controller.speed_filter.frequency", lpf, "F_LPFCornerFreq")
    if flags["F_LPFType"] == 2:
        put("controller.speed_filter.damping", d.number("F_LPFDamping", expected="the low-pass damping"),
            "F_LPFDamping")
    put("controller.schedule.input_filter_frequency", _SCHEDULE_FILTER_FRACTION * lpf, "F_LPFCornerFreq / 4")
    put("controller.schedule.input_filter_order", 2, "ROSCO's schedule input filter")
    put("controller.schedule.input_filter_damping", _SCHEDULE_FILTER_DAMPING, "ROSCO's schedule input filter")
    n_notch = d.integer("F_NumNotchFilts", 0)
    freqs = d.array("F_NotchFreqs", n_notch)
    beta_num = d.array("F_NotchBetaNum", n_notch)
    beta_den = d.array("F_NotchBetaDen", n_notch)
    n_gen = d.integer("F_GenSpdNotch_N", 0)
    if n_gen > NOTCH_CAPACITY:
        raise d.error("F_GenSpdNotch_N", f"at most {NOTCH_CAPACITY} notches on generator speed", n_gen)
    put("controller.speed_filter.notch", n_gen >= 1, "F_GenSpdNotch_N")
    if n_gen >= 1:
        idx = _notch_indices(d, "F_GenSpdNotch_Ind", n_gen, n_notch)
        i = idx[0]
        put("controller.speed_filter.notch_frequency", freqs[i], "F_NotchFreqs")
        put("controller.speed_filter.notch_beta_num", beta_num[i], "F_NotchBetaNum")
        put("controller.speed_filter.notch_beta_den", beta_den[i], "F_NotchBetaDen")
        if n_gen > 1:
            put("controller.speed_filter.extra_notch_frequencies", [freqs[i] for i in idx[1:]], "F_NotchFreqs")
            put("controller.speed_filter.extra_notch_beta_num", [beta_num[i] for i in idx[1:]], "F_NotchBetaNum")
            put("controller.speed_filter.extra_notch_beta_den", [beta_den[i] for i in idx[1:]], "F_NotchBetaDen")
    n_twr = d.integer("F_TwrTopNotch_N", 0)
    return _Notches(n_notch, freqs, beta_num, beta_den, n_gen, n_twr)


def _map_generator_torque(d: DisconIn, flags: dict[str, int], mp: Mapping, rated_torque: float) -> None:
    """Generator torque control: the torque law of VS_ControlMode (k omega^2 with PI transitions
    or TSR tracking), the region-3 mode, and the torque limits and rate limit."""
    put = mp.put
    mode = flags["VS_ControlMode"]
    put("controller.torque.law", {0: "none", 1: "k_omega2_pi_transitions"}.get(mode, "tsr_tracking"),
        "VS_ControlMode")
    put("controller.torque.region3_mode", "constant_power" if flags["VS_ConstPower"] == 1 else "constant_torque",
        "VS_ConstPower")
    k = d.number("VS_Rgn2K", 0.0)
    if mode in (1, 3, 4) and k <= 0.0:
        raise d.error("VS_Rgn2K", "a positive region-2 gain (N m s^2/rad^2)", k)
    if k > 0.0:
        put("controller.torque.k_omega2", k, "VS_Rgn2K")
    max_tq = d.number("VS_MaxTq", expected="the maximum generator torque (N m)")
    if max_tq < rated_torque:
        raise d.error("VS_MaxTq", f"a value >= VS_RtTq ({rated_torque!r})", max_tq)
    put("actuators.torque_max_ratio", max_tq / rated_torque, "VS_MaxTq / VS_RtTq")
    put("actuators.torque_min", d.number("VS_MinTq", 0.0), "VS_MinTq")
    max_rate = d.number("VS_MaxRat", expected="the torque rate limit (N m/s)")
    if max_rate <= 0.0:
        raise d.error("VS_MaxRat", "a positive torque rate limit (N m/s)", max_rate)
    put("actuators.torque_rate_max", max_rate, "VS_MaxRat")
    if mode >= 2:
        put("controller.torque.tsr_reference", {2: "wind_estimate", 3: "power", 4: "torque"}[mode],
            "VS_ControlMode")
        if mode == 2:
            put("controller.torque.tsr_optimal", d.number("VS_TSRopt", expected="the optimal tip-speed ratio"),
                "VS_TSRopt")
        put("controller.torque.tsr_reference_frequency",
            d.number("F_VSRefSpdCornerFreq", expected="the speed reference low-pass corner (rad/s)"),
            "F_VSRefSpdCornerFreq")
    if mode >= 1:
        vs_n = d.integer("VS_n", 1)
        if vs_n != 1:
            raise d.error("VS_n", "1 (one torque PI gain pair)", vs_n)
        put("controller.torque.transition_kp", d.array("VS_KP", 1)[0], "VS_KP")
        put("controller.torque.transition_ki", d.array("VS_KI", 1)[0], "VS_KI")
    if mode == 1:
        ar_sat = d.number("VS_ArSatTq", expected="the region 2.5 torque limit (N m)")
        put("controller.torque.transition_torque_max_ratio", ar_sat / rated_torque, "VS_ArSatTq / VS_RtTq")


def _map_wind_estimator(d: DisconIn, flags: dict[str, int], mp: Mapping) -> None:
    """The wind speed estimator of WE_Mode (hub wind, immersion and invariance, extended Kalman)."""
    put = mp.put
    we = flags["WE_Mode"]
    put("controller.wind_estimator.mode", ("hub_wind", "immersion_invariance", "extended_kalman")[we], "WE_Mode")
    we_corner = d.number("F_WECornerFreq", 0.20944)
    put("controller.wind_estimator.frequency", we_corner, "F_WECornerFreq")
    put("controller.wind_estimator.hub_wind_frequency", we_corner / 10.0, "F_WECornerFreq / 10")
    put("controller.wind_estimator.vane_projection", True, "ROSCO's cos(NacVaneF) on the hub wind")
    yaw_on = d.integer("Y_ControlMode", 0) != 0  # ROSCO reads F_YawErr only then; unread it is 0
    put("controller.wind_estimator.vane_filter_frequency", d.number("F_YawErr", 0.0) if yaw_on else 0.0,
        "F_YawErr (0 unless Y_ControlMode > 0)")
    if we == 1:
        put("controller.wind_estimator.gamma", d.number("WE_Gamma", expected="the estimator's adaptation gain"),
            "WE_Gamma")
    if we == 2:
        n_poles = d.integer("WE_FOPoles_N", None)
        if n_poles < 1:
            raise d.error("WE_FOPoles_N", "at least 1 pole", n_poles)
        put("controller.wind_estimator.pole_wind_speeds", d.array("WE_FOPoles_v", n_poles), "WE_FOPoles_v")
        put("controller.wind_estimator.poles", d.array("WE_FOPoles", n_poles), "WE_FOPoles")


def _map_peak_shaving(d: DisconIn, flags: dict[str, int], mp: Mapping) -> None:
    """Peak shaving: the minimum pitch table on the estimated wind (PS_Mode 1)."""
    mp.put("controller.peak_shaving.enabled", flags["PS_Mode"] == 1, "PS_Mode")
    if flags["PS_Mode"] == 1:
        n_ps = d.integer("PS_BldPitchMin_N", None)
        if n_ps < 1:
            raise d.error("PS_BldPitchMin_N", "at least 1 table entry", n_ps)
        mp.put("controller.peak_shaving.wind_speeds", d.array("PS_WindSpeeds", n_ps), "PS_WindSpeeds")
        mp.put("controller.peak_shaving.pitch_min", d.array("PS_BldPitchMin", n_ps), "PS_BldPitchMin")


def _map_pitch_actuator(d: DisconIn, flags: dict[str, int], mp: Mapping) -> None:
    """The pitch actuator model of PA_Mode (none, first or second order)."""
    pa = flags["PA_Mode"]
    mp.put("controller.pitch_actuator.model", ("none", "first_order", "second_order")[pa], "PA_Mode")
    if pa > 0:
        mp.put("controller.pitch_actuator.frequency", d.number("PA_CornerFreq", expected="the actuator bandwidth"),
               "PA_CornerFreq")
    if pa == 2:
        mp.put("controller.pitch_actuator.damping", d.number("PA_Damping", expected="the actuator damping"),
               "PA_Damping")


def _map_setpoint_smoother(d: DisconIn, flags: dict[str, int], mp: Mapping) -> None:
    """The setpoint smoother (SS_Mode 1), started as ROSCO's."""
    mp.put("controller.setpoint_smoother.enabled", flags["SS_Mode"] == 1, "SS_Mode")
    if flags["SS_Mode"] == 1:
        mp.put("controller.setpoint_smoother.torque_gain", d.number("SS_VSGain"), "SS_VSGain")
        mp.put("controller.setpoint_smoother.pitch_gain", d.number("SS_PCGain"), "SS_PCGain")
        mp.put("controller.setpoint_smoother.frequency", d.number("F_SSCornerFreq"), "F_SSCornerFreq")
        mp.put("controller.setpoint_smoother.first_call_power", "rosco", "ROSCO's setpoint smoother start")


def _map_floating_feedback(d: DisconIn, flags: dict[str, int], mp: Mapping, notches: _Notches) -> None:
    """Floating feedback (Fl_Mode 1 / 2) as pitch compensation on the platform rate derived from
    the tower-top or nacelle acceleration, its notches and filters, and its one gain (scaled by
    the thrust lever in :func:`mapping_to_data` for Fl_Mode 1)."""
    put = mp.put
    fl = flags["Fl_Mode"]
    n_twr = notches.tower_top
    put("controller.features.pitch_compensation", fl > 0, "Fl_Mode")
    if fl > 0:
        if n_twr > NOTCH_CAPACITY:
            raise d.error("F_TwrTopNotch_N", f"at most {NOTCH_CAPACITY} notches on the floating feedback signal", n_twr)
        if n_twr > 0:
            idx = _notch_indices(d, "F_TwrTopNotch_Ind", n_twr, notches.count)
            put("controller.platform_rate.notch_frequencies", [notches.frequencies[i] for i in idx], "F_NotchFreqs")
            put("controller.platform_rate.notch_beta_num", [notches.beta_num[i] for i in idx], "F_NotchBetaNum")
            put("controller.platform_rate.notch_beta_den", [notches.beta_den[i] for i in idx], "F_NotchBetaDen")
        corner = d.array("F_FlCornerFreq", 2)
        if corner[0] <= 0.0:
            raise d.error("F_FlCornerFreq", "a positive low-pass frequency with Fl_Mode > 0 (at 0 ROSCO's filter "
                          "blocks the feedback)", corner)
        put("controller.platform_rate.source", "tower_top_acceleration" if fl == 1 else "nacelle_acceleration",
            "Fl_Mode")
        put("controller.platform_rate.lowpass_frequency", corner[0], "F_FlCornerFreq")
        put("controller.platform_rate.lowpass_damping", corner[1], "F_FlCornerFreq")
        put("controller.platform_rate.highpass_frequency", d.number("F_FlHighPassFreq"), "F_FlHighPassFreq")
        put("controller.platform_rate.integration", "backward_euler", "ROSCO's Fl_Mode integrator")
        fl_n = d.integer("Fl_n", 1) or 1
        gains = d.array("Fl_Kp", fl_n)
        if any(g != gains[0] for g in gains):
            raise d.error("Fl_Kp", "one gain (ROSCO schedules Fl_Kp on the estimated wind speed Fl_U, discon_py "
                          "on pitch: give Fl_n 1)", gains)
        mp.mapped["_fl_kp"] = gains[0]  # scaled by the thrust lever once it is known (Fl_Mode 1)
        mp.mapped["_fl_mode"] = fl
    elif n_twr > 0:
        mp.notes.append(f"F_TwrTopNotch_N {n_twr}: accepted, no effect (it filters the Fl_Mode signal, Fl_Mode 0)")


def _map_ipc(d: DisconIn, flags: dict[str, int], mp: Mapping) -> None:
    """Individual pitch control (IPC_ControlMode 1 / 2: 1P, 1P and 2P), refused with a pitch
    actuator model."""
    put = mp.put
    ipc_mode = flags["IPC_ControlMode"]
    put("controller.ipc.mode", ("none", "1p", "1p_2p")[ipc_mode], "IPC_ControlMode")
    if ipc_mode > 0:
        _refuse_actuator_model(d, flags, "IPC_ControlMode")
        ramp = d.array("IPC_Vramp", 2)
        if ramp[1] < ramp[0]:
            raise d.error("IPC_Vramp", "an increasing pair of wind speeds (m/s)", ramp)
        put("controller.ipc.ramp_start_wind_speed", ramp[0], "IPC_Vramp")
        put("controller.ipc.ramp_end_wind_speed", ramp[1], "IPC_Vramp")
        sat = d.integer("IPC_SatMode", 0)
        if sat not in (0, 1, 2, 3):
            raise d.error("IPC_SatMode", "0, 1, 2 or 3", sat)
        put("controller.ipc.saturation", ("none", "minimum_pitch", "soft_pitch_floor", "soft_minimum_pitch")[sat],
            "IPC_SatMode")
        put("controller.ipc.integral_limit", d.number("IPC_IntSat", expected="the IPC limit (rad)"), "IPC_IntSat")
        kp = d.array("IPC_KP", 2)
        ki = d.array("IPC_KI", 2)
        offset = d.array("IPC_aziOffset", 2, 0.0)
        put("controller.ipc.kp_1p", kp[0], "IPC_KP")
        put("controller.ipc.kp_2p", kp[1], "IPC_KP")
        put("controller.ipc.ki_1p", ki[0], "IPC_KI")
        put("controller.ipc.ki_2p", ki[1], "IPC_KI")
        put("controller.ipc.azimuth_offset_1p", offset[0], "IPC_aziOffset")
        put("controller.ipc.azimuth_offset_2p", offset[1], "IPC_aziOffset")
        put("controller.ipc.actuator_frequency", d.number("IPC_CornerFreqAct", 0.0), "IPC_CornerFreqAct")


def _map_flaps(d: DisconIn, flags: dict[str, int], mp: Mapping, notches: _Notches) -> None:
    """Trailing-edge flap control (Flp_Mode 2, proportional-integral on the root moments), refused
    with IPC and with more than one generator speed notch."""
    put = mp.put
    flp = flags["Flp_Mode"]
    put("controller.flaps.mode", "proportional" if flp == 2 else "none", "Flp_Mode")
    if flp == 2:
        if flags["IPC_ControlMode"] > 0:
            raise d.error("Flp_Mode", "0 with IPC_ControlMode > 0 (ROSCO refuses the combination)", flp)
        n_gen = notches.generator_speed
        if n_gen > 1:
            raise d.error("F_GenSpdNotch_N", "0 or 1 with Flp_Mode 2 (ROSCO filters the root moments with the notch "
                          "of F_GenSpdNotch_Ind(F_GenSpdNotch_N + 1), past the list: undefined)", n_gen)
        # with one generator speed notch ROSCO 2.10.6's library applies it to the moments too; with none it
        # reads past the empty list (its library crashes on BAR_10's own file), discon_py applies none
        put("controller.flaps.moment_notch", n_gen == 1, "F_GenSpdNotch_N (ROSCO's flap moment filter)")
        angle = d.number("Flp_Angle", 0.0)
        if angle != 0.0:
            raise d.error("Flp_Angle", "0 with Flp_Mode 2 (ROSCO sends it in radians on the first call and "
                          "degrees after)", angle)
        put("controller.flaps.kp", d.number("Flp_Kp", expected="the flap gain (rad/(N m))"), "Flp_Kp")
        put("controller.flaps.ki", d.number("Flp_Ki", expected="the flap integral gain (rad/(N m s))"), "Flp_Ki")
        put("controller.flaps.max_angle", d.number("Flp_MaxPit", expected="the flap limit (rad)"), "Flp_MaxPit")
        corner = d.array("F_FlpCornerFreq", 2)
        put("controller.flaps.lowpass_frequency", corner[0], "F_FlpCornerFreq")
        put("controller.flaps.lowpass_damping", corner[1], "F_FlpCornerFreq")


def _refuse_actuator_model(d: DisconIn, flags: dict[str, int], key: str) -> None:
    """A per-blade pitch feature (IPC, the tower damper, the pitch faults) with a pitch actuator model:
    ROSCO runs one model per blade, discon_py one on the collective command."""
    if flags["PA_Mode"] > 0:
        raise d.error("PA_Mode", f"0 with {key} > 0 (the pitch actuator model per blade is not "
                      "implemented by discon_py)", flags["PA_Mode"])


def _map_tower_damping(d: DisconIn, flags: dict[str, int], mp: Mapping) -> None:
    """The tower fore-aft damper (TD_Mode 1: FA_KI, FA_HPFCornerFreq, FA_IntSat)."""
    mode = flags["TD_Mode"]
    mp.put("controller.tower_damping.mode", ("none", "pitch")[mode], "TD_Mode")
    if mode > 0:
        _refuse_actuator_model(d, flags, "TD_Mode")
        mp.put("controller.tower_damping.integral_gain", d.number("FA_KI", expected="the damper gain (rad s/m)"),
               "FA_KI")
        mp.put("controller.tower_damping.highpass_frequency",
               d.number("FA_HPFCornerFreq", expected="the high-pass corner (rad/s)"), "FA_HPFCornerFreq")
        mp.put("controller.tower_damping.integral_limit", d.number("FA_IntSat", expected="the damper limit (rad)"),
               "FA_IntSat")


def _map_pitch_faults(d: DisconIn, flags: dict[str, int], mp: Mapping) -> None:
    """Pitch actuator faults (PF_Mode 1: PF_Offsets; 2: PF_TimeStuck; three values each)."""
    mode = flags["PF_Mode"]
    mp.put("controller.pitch_faults.mode", ("none", "offsets", "stuck")[mode], "PF_Mode")
    if mode > 0:
        _refuse_actuator_model(d, flags, "PF_Mode")
    if mode == 1:
        mp.put("controller.pitch_faults.offsets", d.array("PF_Offsets", 3), "PF_Offsets")
    elif mode == 2:
        mp.put("controller.pitch_faults.stuck_times", d.array("PF_TimeStuck", 3), "PF_TimeStuck")


def _map_power_reference(d: DisconIn, flags: dict[str, int], mp: Mapping) -> None:
    """Power reference tracking: PRC_Mode 1, the generator speed table (PRC_n, PRC_WindSpeeds, PRC_GenSpeeds,
    PRC_LPF_Freq); PRC_Mode 2 with constant ratings, PRC_Comm 0 (PRC_R_Speed, PRC_R_Torque, PRC_R_Pitch and,
    when PRC_R_Pitch is not 1, the fine pitch table PRC_R_Table / PRC_Pitch_Table)."""
    mode = flags["PRC_Mode"]
    mp.put("controller.power_reference.mode", ("none", "speed_table", "ratings")[mode], "PRC_Mode")
    if mode == 1:
        n = d.integer("PRC_n", None)
        mp.put("controller.power_reference.wind_speeds", d.array("PRC_WindSpeeds", n), "PRC_WindSpeeds")
        mp.put("controller.power_reference.generator_speeds", d.array("PRC_GenSpeeds", n), "PRC_GenSpeeds")
        mp.put("controller.power_reference.lowpass_frequency",
               d.number("PRC_LPF_Freq", expected="the corner of the wind estimate's low-pass (rad/s)"), "PRC_LPF_Freq")
    if mode != 2:
        return
    comm = d.integer("PRC_Comm", 0)
    if comm != 0:
        raise d.error("PRC_Comm", "0 with PRC_Mode 2 (constant ratings; ratings from open-loop input files (1) or "
                      "ZeroMQ (2) are not implemented by discon_py)", comm)
    for key, field in (("PRC_R_Speed", "speed_rating"), ("PRC_R_Torque", "torque_rating"),
                       ("PRC_R_Pitch", "pitch_rating")):
        mp.put(f"controller.power_reference.{field}", d.number(key, expected="a rating (-)"), key)
    if d.number("PRC_R_Pitch") != 1.0:
        n = d.integer("PRC_Table_n", None)
        mp.put("controller.power_reference.rating_table", d.array("PRC_R_Table", n), "PRC_R_Table")
        mp.put("controller.power_reference.min_pitch_table", d.array("PRC_Pitch_Table", n), "PRC_Pitch_Table")


def _map_wake_control(d: DisconIn, flags: dict[str, int], mp: Mapping) -> None:
    """Active wake control (AWC_Mode 1: AWC_NumModes of AWC_n, AWC_freq, and AWC_amp, AWC_clockangle in degrees),
    refused with IPC as ROSCO refuses it."""
    mp.put("controller.wake_control.mode", "complex" if flags["AWC_Mode"] == 1 else "none", "AWC_Mode")
    if flags["AWC_Mode"] != 1:
        return
    if flags["IPC_ControlMode"] > 0:
        raise d.error("AWC_Mode", "0 with IPC_ControlMode > 0 (ROSCO refuses the combination)", flags["AWC_Mode"])
    _refuse_actuator_model(d, flags, "AWC_Mode")
    n = d.integer("AWC_NumModes", None)
    if n < 1:
        raise d.error("AWC_NumModes", "at least 1 forcing mode", n)
    mp.put("controller.wake_control.modes", d.array("AWC_n", n), "AWC_n")
    mp.put("controller.wake_control.frequencies", d.array("AWC_freq", n), "AWC_freq")
    mp.put("controller.wake_control.amplitudes", [x * math.pi / 180.0 for x in d.array("AWC_amp", n)], "AWC_amp")
    mp.put("controller.wake_control.clock_angles", [x * math.pi / 180.0 for x in d.array("AWC_clockangle", n)],
           "AWC_clockangle")


def _map_yaw(d: DisconIn, flags: dict[str, int], mp: Mapping) -> None:
    """Yaw rate control (Y_ControlMode 1: F_YawErr, Y_uSwitch, Y_ErrThresh and Y_MErrSet in degrees, Y_Rate)."""
    mp.put("controller.yaw.mode", "rate" if flags["Y_ControlMode"] == 1 else "none", "Y_ControlMode")
    if flags["Y_ControlMode"] != 1:
        return
    mp.put("controller.yaw.filter_frequency", d.number("F_YawErr", expected="a corner (rad/s)"), "F_YawErr")
    mp.put("controller.yaw.switch_wind_speed", d.number("Y_uSwitch", expected="a wind speed (m/s)"), "Y_uSwitch")
    low, high = d.array("Y_ErrThresh", 2)
    mp.put("controller.yaw.deadband_low", math.radians(low), "Y_ErrThresh")
    mp.put("controller.yaw.deadband_high", math.radians(high), "Y_ErrThresh")
    mp.put("controller.yaw.rate", d.number("Y_Rate", expected="the yaw rate (rad/s)"), "Y_Rate")
    mp.put("controller.yaw.misalignment", math.radians(d.number("Y_MErrSet", 0.0)), "Y_MErrSet")


def _map_resonance_avoidance(d: DisconIn, flags: dict[str, int], mp: Mapping) -> None:
    """Tower resonance avoidance (TRA_Mode 1: TRA_ExclSpeed, TRA_ExclBand, TRA_RateLimit)."""
    mp.put("controller.resonance_avoidance.enabled", flags["TRA_Mode"] == 1, "TRA_Mode")
    if flags["TRA_Mode"] == 1:
        for key, field, what in (("TRA_ExclSpeed", "exclusion_speed", "the rotor speed to avoid (rad/s)"),
                                 ("TRA_ExclBand", "exclusion_band", "the band's width (rad/s)"),
                                 ("TRA_RateLimit", "rate_limit", "the reference's rate limit (rad/s^2)")):
            mp.put(f"controller.resonance_avoidance.{field}", d.number(key, expected=what), key)


def _map_startup(d: DisconIn, flags: dict[str, int], mp: Mapping) -> None:
    """The start-up procedure (SU_Mode 1: SU_StartTime, SU_FW_MinDuration, SU_RotorSpeedThresh,
    SU_RotorSpeedCornerFreq and the SU_LoadStages_N load stages)."""
    put = mp.put
    put("controller.startup.enabled", flags["SU_Mode"] == 1, "SU_Mode")
    if flags["SU_Mode"] != 1:
        return
    put("controller.startup.start_time", d.number("SU_StartTime", expected="a time (s)"), "SU_StartTime")
    put("controller.startup.freewheel_min_duration", d.number("SU_FW_MinDuration", expected="a duration (s)"),
        "SU_FW_MinDuration")
    put("controller.startup.rotor_speed_threshold", d.number("SU_RotorSpeedThresh", expected="a rotor speed (rad/s)"),
        "SU_RotorSpeedThresh")
    put("controller.startup.rotor_speed_filter_frequency",
        d.number("SU_RotorSpeedCornerFreq", expected="a corner (rad/s)"), "SU_RotorSpeedCornerFreq")
    n = d.integer("SU_LoadStages_N", None)
    if n < 1:
        raise d.error("SU_LoadStages_N", "at least 1 load stage", n)
    put("controller.startup.load_stages", d.array("SU_LoadStages", n), "SU_LoadStages")
    put("controller.startup.ramp_durations", d.array("SU_LoadRampDuration", n), "SU_LoadRampDuration")
    put("controller.startup.hold_durations", d.array("SU_LoadHoldDuration", n), "SU_LoadHoldDuration")


def _map_shutdown(d: DisconIn, flags: dict[str, int], mp: Mapping) -> None:
    """The shutdown procedure (SD_Mode 1: the SD_* triggers, filters, stages and rates)."""
    put = mp.put
    put("controller.shutdown.enabled", flags["SD_Mode"] == 1, "SD_Mode")
    if flags["SD_Mode"] != 1:
        return
    put("controller.shutdown.activation_time", d.number("SD_TimeActivate", 0.0), "SD_TimeActivate")
    for key, field in (("SD_EnablePitch", "pitch_trigger"), ("SD_EnableYawError", "yaw_error_trigger"),
                       ("SD_EnableGenSpeed", "generator_speed_trigger"), ("SD_EnableTime", "time_trigger")):
        flag = d.integer(key, 0)
        if flag not in (0, 1):
            raise d.error(key, "0 or 1", flag)
        put(f"controller.shutdown.{field}", flag == 1, key)
    put("controller.shutdown.max_pitch", d.number("SD_MaxPit", expected="the pitch threshold (rad)"), "SD_MaxPit")
    put("controller.shutdown.pitch_filter_frequency", d.number("SD_PitchCornerFreq", expected="a corner (rad/s)"),
        "SD_PitchCornerFreq")
    put("controller.shutdown.max_yaw_error",
        math.radians(d.number("SD_MaxYawError", expected="the yaw error threshold (deg)")), "SD_MaxYawError")
    put("controller.shutdown.yaw_error_filter_frequency",
        d.number("SD_YawErrorCornerFreq", expected="a corner (rad/s)"), "SD_YawErrorCornerFreq")
    put("controller.shutdown.max_generator_speed", d.number("SD_MaxGenSpd", expected="the speed threshold (rad/s)"),
        "SD_MaxGenSpd")
    put("controller.shutdown.generator_speed_filter_frequency",
        d.number("SD_GenSpdCornerFreq", expected="a corner (rad/s)"), "SD_GenSpdCornerFreq")
    put("controller.shutdown.time", d.number("SD_Time", expected="the shutdown time (s)"), "SD_Time")
    method = d.integer("SD_Method", 1)
    if method not in (1, 2):
        raise d.error("SD_Method", "1 or 2 (stages by time, or by pitch)", method)
    put("controller.shutdown.method", ("timed", "pitch")[method - 1], "SD_Method")
    n = d.integer("SD_Stage_N", 1)
    if n < 1:
        raise d.error("SD_Stage_N", "at least 1 stage", n)
    if method == 1:
        put("controller.shutdown.stage_times", d.array("SD_StageTime", n), "SD_StageTime")
    else:
        put("controller.shutdown.stage_pitches", d.array("SD_StagePitch", n), "SD_StagePitch")
    put("controller.shutdown.pitch_rates", d.array("SD_MaxPitchRate", n), "SD_MaxPitchRate")
    put("controller.shutdown.torque_rates", d.array("SD_MaxTorqueRate", n), "SD_MaxTorqueRate")


def _notch_indices(d: DisconIn, key: str, n: int, n_notch: int) -> list[int]:
    """The 0-based notch indices listed in ``key`` (1-based in the file)."""
    out = []
    for ind in d.array(key, n):
        if not (ind.is_integer() and 1 <= ind <= n_notch):
            raise d.error(key, f"indices in 1..F_NumNotchFilts ({n_notch})", ind)
        out.append(int(ind) - 1)
    return out


def _set(data: dict, dotted: str, value: Any) -> None:
    parts = dotted.split(".")
    node = data
    for part in parts[:-1]:
        node = node.setdefault(part, {})
    node[parts[-1]] = value


def flatten(data: Any, prefix: str = "") -> dict[str, Any]:
    out = {}
    if isinstance(data, dict):
        for k, v in data.items():
            key = f"{prefix}{k}"
            if key in BY_KEY:
                out[key] = v
            elif isinstance(v, dict):
                out.update(flatten(v, key + "."))
            else:
                out[key] = v
    return out


def _rotor_estimates(d: DisconIn, table_path: Path):
    """(Cp_max, Ct at Cp_max, optimal TSR) from the performance table; a table that cannot be read, or
    whose power coefficients have no positive finite maximum, is refused naming PerfFileName and the
    table's fault (an empty, truncated, NaN-laden file or one that is not a table)."""
    from ..aero.performance_table import read_performance_table
    expected = "a rotor performance table in ROSCO's Cp_Ct_Cq format"
    try:
        t = read_performance_table(table_path)
    except ParameterError as e:
        raise d.error("PerfFileName", expected, f"a table refused: {e}") from None
    except OSError as e:
        raise d.error("PerfFileName", expected, f"a file that cannot be read: {table_path}: "
                      f"{e.strerror or type(e).__name__}") from None
    cp = np.where(np.isfinite(t.cp), t.cp, -np.inf)
    i, j = np.unravel_index(int(np.argmax(cp)), cp.shape)
    if not (cp[i, j] > 0.0 and np.isfinite(cp[i, j]) and np.isfinite(t.ct[i, j])):
        raise d.error("PerfFileName", f"{expected} with a positive finite largest power coefficient",
                      f"a table whose largest Cp is {cp[i, j]!r} ({table_path})")
    return float(t.cp[i, j]), float(t.ct[i, j]), float(t.tsr[i])


def mapping_to_data(d: DisconIn, mp: Mapping, companion: dict[str, Any], companion_source: str) -> tuple[dict, dict]:
    """Nested discon_py data (mapped + companion + defaults) and the provenance of each key."""
    m = dict(mp.mapped)
    fl_kp = m.pop("_fl_kp", None)
    fl_mode = m.pop("_fl_mode", 0)
    jtot = m.pop("_jtot")
    name = m.pop("_name")
    origin = dict(mp.origin)
    for key, v in companion.items():
        if key in m:
            raise ParameterError(companion_source, key, f"a key the DISCON.IN does not set (this one comes from "
                                 f"{origin[key]} in {d.source})", v)
        if key not in BY_KEY:
            raise ParameterError(companion_source, key, "a known discon_py key", "unknown key")
        m[key] = v
        origin[key] = f"the companion file {companion_source}"

    def have(key):
        return key in m

    def default(key, value):
        if not have(key):
            m[key] = value
            origin[key] = f"discon_py's default for DISCON.IN input ({DEFAULT_NOTES.get(key, key)})"

    default("turbine.name", name)
    radius = float(m["turbine.rotor_radius"])
    default("turbine.hub_height", _HUB_HEIGHT_PER_RADIUS * radius)
    default("turbine.generator_inertia", 0.0)
    gen_inertia = m["turbine.generator_inertia"]
    gearbox = float(m["turbine.gearbox_ratio"])
    if not have("turbine.rotor_inertia"):
        if jtot <= 0.0:
            raise d.error("WE_Jtot", "the total drivetrain inertia (kg m^2), or turbine.rotor_inertia in the "
                          f"companion file {companion_source}", jtot if d.entry("WE_Jtot") else "missing key")
        g = float(gen_inertia) if isinstance(gen_inertia, (int, float)) else 0.0
        m["turbine.rotor_inertia"] = jtot - g * gearbox * gearbox
        origin["turbine.rotor_inertia"] = "WE_Jtot minus generator_inertia x WE_GearboxRatio^2"
    table_path = Path(m["turbine.performance_table"])
    if not table_path.is_absolute():
        table_path = d.path.resolve().parent / table_path
    est = _rotor_estimates(d, table_path)
    area = math.pi * radius * radius
    rho = float(m["turbine.air_density"])
    if not have("turbine.rated_wind_speed") and est is not None:
        cp_max = est[0]
        v = (2.0 * float(m["turbine.rated_power"]) / (float(m["turbine.generator_efficiency"]) * rho * area
                                                       * cp_max)) ** (1.0 / 3.0)
        default("turbine.rated_wind_speed", v)
    default("turbine.cut_in_wind_speed", _DEFAULT_CUT_IN)
    default("turbine.cut_out_wind_speed", max(_DEFAULT_CUT_OUT, float(m.get("turbine.rated_wind_speed", 0)) + 1.0))
    if not have("controller.torque.k_omega2") and est is not None:
        # VS_ControlMode 0: not used by the law, but tuning and the simulator want a region-2 gain
        cp_max, _, tsr = est
        default("controller.torque.k_omega2", 0.5 * rho * area * radius ** 3 * cp_max / (tsr ** 3 * gearbox ** 3))
    # platform placeholders (ASSUMPTION, see DEFAULT_NOTES)
    default("platform.thrust_lever", float(m["turbine.hub_height"]))
    default("platform.pitch_stiffness_includes_lines", False)
    if est is not None and "turbine.rated_wind_speed" in m:
        v = float(m["turbine.rated_wind_speed"])
        thrust = 0.5 * rho * area * v * v * est[1]
        lever = float(m["platform.thrust_lever"])
        stiffness = thrust * lever / _PLATFORM_HEEL_AT_RATED
        inertia = stiffness * (_PLATFORM_PERIOD / (2.0 * math.pi)) ** 2
        default("platform.pitch_stiffness", stiffness)
        default("platform.pitch_inertia", inertia)
        default("platform.pitch_damping", 2.0 * _PLATFORM_DAMPING_RATIO * math.sqrt(stiffness * inertia))
    default("controller.safety.overspeed_protection", False)
    if fl_kp is not None:
        lever = float(m["platform.thrust_lever"]) if fl_mode == 1 else 1.0
        m["controller.schedule.kc_pitch"] = [fl_kp * lever] * len(m["controller.schedule.pitch"])
        origin["controller.schedule.kc_pitch"] = "Fl_Kp" + (" x platform.thrust_lever" if fl_mode == 1 else "")
    data: dict = {}
    for key, v in m.items():
        _set(data, key, v)
    return data, origin


_FLAG_CHOICES = {
    "F_LPFType": ((1, 2), "1 or 2 (first- or second-order speed low-pass)"),
    "VS_ControlMode": ((0, 1, 2, 3, 4), "0, 1, 2, 3 or 4 (no torque control, k omega^2 with PI transitions, "
                                        "TSR tracking of the estimated wind, of the power, of the torque)"),
    "PS_Mode": ((0, 1), "0 or 1 (no peak shaving, or the minimum pitch table on the estimated wind)"),
    "PA_Mode": ((0, 1, 2), "0, 1 or 2 (no pitch actuator model, first order, second order)"),
    "VS_ConstPower": ((0, 1), "0 or 1"),
    "PC_ControlMode": ((1,), "1 (PI blade pitch control; fixed fine pitch is not implemented by discon_py)"),
    "SS_Mode": ((0, 1), "0 or 1"),
    "Fl_Mode": ((0, 1, 2), "0, 1 or 2 (no floating feedback, nacelle velocity, nacelle pitch rate)"),
    "WE_Mode": ((0, 1, 2), "0, 1 or 2"),
    "IPC_ControlMode": ((0, 1, 2), "0, 1 or 2 (no individual pitch control, 1P, 1P and 2P)"),
    "PRC_Mode": ((0, 1, 2), "0, 1 or 2 (no power reference, the wind speed to generator speed table, or the "
                            "speed, torque and pitch ratings)"),
    "SU_Mode": ((0, 1), "0 or 1 (no start-up procedure, or ROSCO's freewheeling and load stages)"),
    "SD_Mode": ((0, 1), "0 or 1 (no shutdown procedure, or ROSCO's triggers and stages)"),
    "AWC_Mode": ((0, 1), "0 or 1 (no active wake control, or the complex number method; the Coleman transform "
                         "method (2) and closed-loop modes are not implemented by discon_py)"),
    "Y_ControlMode": ((0, 1), "0 or 1 (no yaw control, or yaw rate control; yaw-by-IPC (2) is not implemented "
                              "by discon_py)"),
    "TRA_Mode": ((0, 1), "0 or 1 (no tower resonance avoidance, or the torque reference kept out of a band)"),
    "TD_Mode": ((0, 1), "0 or 1 (no tower damper, or the integrated fore-aft acceleration on pitch)"),
    "PF_Mode": ((0, 1, 2), "0, 1 or 2 (no pitch faults, constant offsets, blades stuck from a time on)"),
    "Flp_Mode": ((0, 2), "0 or 2 (no flap control, or proportional-integral flap control on the root moments; "
                         "the steady (1) and cyclic (3) flap modes are not implemented by discon_py)"),
}
