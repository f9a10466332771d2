"""The design inputs derived from the turbine and its identified plant, each by a stated rule.

Every function returns ``{parameter name: value}`` and :data:`RULES` says, for each name, the rule in
words (``discon-py init`` writes it into the file's provenance next to the value).

* Region-2 torque (from the rotor table): the power-maximising point (lambda*, beta*) of the Cp surface
  gives ``tsr_optimal`` = lambda* and ``k_omega2`` = rho pi R^5 Cp_max / (2 lambda*^3 N_g^3), the gain that
  holds lambda* in steady wind (tau_g = k omega_g^2).
* The generator speed low-pass: half the tower's first fore-aft frequency (an octave below the mode the
  pitch loop must not feed), second order with damping 0.7; the gain schedule's input low-pass a quarter of
  that.
* The platform-rate filters: the high-pass a twentieth of the platform's pitch frequency
  omega_p = sqrt(k_t / J_t) (drift removed, the mode passed with under 3 degrees of phase), the low-pass at
  omega_p (``tuning.rate_lowpass_frequency`` null: the tuner's platform_damping rule places it there).
* The minimum pitch below rated (merged into peak shaving's table, the larger of the two): where a
  speed limit holds the rotor off lambda* (at its minimum speed in light wind, at rated near rated), the
  pitch that maximises Cp at the tip-speed ratio the limit imposes, lambda = clip(lambda* v / R,
  omega_min, omega_rated) R / v, searched on the smooth Cp surface between actuators.pitch_min and 0.35
  rad; above rated wind the pitch loop decides and this floor is pitch_min.
* TSR tracking's torque PI (``controller.torque.transition_kp/ki``), by pole placement on the drivetrain
  linearised at the region-2 operating point v = 0.75 v_rated (lambda*, beta*):
  J_r d(delta omega_r)/dt = Q_omega delta omega_r - N_g delta tau_g with tau_g = k_p e + k_i int e and
  e = omega_ref - omega_g = -N_g delta omega_r gives s^2 - (Q_omega + N_g^2 k_p) / J_r s - N_g^2 k_i / J_r,
  so k_p = -(2 zeta_vs omega_vs J_r + Q_omega) / N_g^2 and k_i = -omega_vs^2 J_r / N_g^2; the reference's
  low-pass corner is omega_vs (a faster reference is not tracked).
"""
from __future__ import annotations

import math
from typing import Any

import numpy as np

from ..aero.surfaces import RotorAerodynamics, RotorSurfaces
from ..errors import TuningError
from ..tuning.linear_model import PlatformModel, drivetrain_inertia

#: the rule behind each derived parameter, in words (written into the file's provenance)
RULES = {
    "tsr_optimal": "lambda at the largest Cp of the rotor's smooth Cp surface at pitch >= actuators.pitch_min",
    "k_omega2": "rho pi R^5 Cp_max / (2 lambda*^3 N_g^3) (steady lambda* tracking)",
    "speed_filter_frequency": "half the tower's first fore-aft frequency (platform.tower_frequency / 2)",
    "speed_filter_order": "second-order low-pass",
    "speed_filter_damping": "damping 0.7",
    "schedule_filter_frequency": "a quarter of the speed low-pass corner",
    "platform_rate_hpf_frequency": "a twentieth of the platform pitch frequency sqrt(k_t / J_t)",
    "rate_lowpass_frequency": "null: the tuner's platform_damping rule puts the rate low-pass at sqrt(k_t / J_t)",
    "stability_rule": "platform_damping: every loop closed on eq:ss_model, platform mode damping >= "
                      "tuning.platform_damping_min",
    "torque_transition_kp": "pole placement of the region-2 drivetrain at omega_vs, zeta_vs (0.75 v_rated)",
    "torque_transition_ki": "pole placement of the region-2 drivetrain at omega_vs (0.75 v_rated)",
    "tsr_reference_frequency": "omega_vs: the torque loop's bandwidth",
    "peak_shaving_pitch_min": "the larger of peak shaving's table and the Cp-maximising pitch at the tip-speed "
                              "ratio the rotor speed limits impose below rated",
}

#: the region-2 operating point of the torque PI's pole placement, as a fraction of rated wind speed
REGION2_WIND_RATIO = 0.75


def optimal_point(surfaces: RotorSurfaces, pitch_min: float) -> tuple[float, float, float]:
    """(Cp_max, lambda*, beta*): the largest power coefficient of the rotor's smooth Cp surface at a pitch
    the actuators allow (>= ``pitch_min``), searched on a grid 20 times finer than the table's around its
    best tabulated point."""
    perf = surfaces.performance
    cp = np.where(np.isfinite(perf.cp) & (perf.pitch[None, :] >= pitch_min - 1e-12), perf.cp, -np.inf)
    i, j = np.unravel_index(int(np.argmax(cp)), cp.shape)
    if not cp[i, j] > 0.0:
        raise TuningError(f"{perf.source}: the rotor table has no positive power coefficient")
    tsr = np.linspace(perf.tsr[max(i - 1, 0)], perf.tsr[min(i + 1, perf.tsr.size - 1)], 41)
    pitch = np.linspace(max(perf.pitch[max(j - 1, 0)], pitch_min), perf.pitch[min(j + 1, perf.pitch.size - 1)], 41)
    lam, beta = np.meshgrid(tsr, pitch, indexing="ij")
    fine = np.asarray(surfaces.cp(lam.ravel(), beta.ravel()), dtype=float).reshape(lam.shape)
    a, b = np.unravel_index(int(np.nanargmax(fine)), fine.shape)
    if not fine[a, b] >= cp[i, j]:
        return float(perf.cp[i, j]), float(perf.tsr[i]), float(perf.pitch[j])
    return float(fine[a, b]), float(tsr[a]), float(pitch[b])


def region2_torque(values: dict[str, Any], surfaces: RotorSurfaces) -> dict[str, float]:
    """``tsr_optimal`` and ``k_omega2`` from the rotor table (module docstring)."""
    cp_max, tsr, _ = optimal_point(surfaces, float(values["pitch_min"]))
    radius, rho, gear = float(values["rotor_radius"]), float(values["air_density"]), float(values["gearbox_ratio"])
    k = 0.5 * rho * math.pi * radius ** 5 * cp_max / (tsr ** 3 * gear ** 3)
    return {"tsr_optimal": tsr, "k_omega2": k}


def filters(values: dict[str, Any]) -> dict[str, Any]:
    """The speed, schedule-input and platform-rate filter corners (module docstring)."""
    tower = float(values["tower_frequency"])
    if not tower > 0.0:
        raise TuningError("platform.tower_frequency must be > 0 to place the speed low-pass below the tower mode "
                          "(identify the model with discon-py identify)")
    omega_p = PlatformModel.from_values(values).natural_frequency
    speed = 0.5 * tower
    return {"speed_filter_frequency": speed, "speed_filter_order": 2, "speed_filter_damping": 0.7,
            "schedule_filter_frequency": 0.25 * speed, "platform_rate_hpf_frequency": omega_p / 20.0,
            "rate_lowpass_frequency": None, "stability_rule": "platform_damping"}


def speed_limited_pitch(values: dict[str, Any], surfaces: RotorSurfaces, wind_speeds) -> np.ndarray:
    """The Cp-maximising pitch at the tip-speed ratio the rotor speed limits impose (module docstring)."""
    radius = float(values["rotor_radius"])
    pitch_min = float(values["pitch_min"])
    _, tsr_opt, _ = optimal_point(surfaces, pitch_min)
    omega_min, omega_rated = float(values["min_rotor_speed"]), float(values["rated_rotor_speed"])
    pitches = np.linspace(pitch_min, max(pitch_min, 0.35), 141)
    out = []
    for v in np.asarray(wind_speeds, dtype=float):
        if not v > 0.0 or v >= float(values["rated_wind_speed"]):
            out.append(pitch_min)
            continue
        omega = min(max(tsr_opt * v / radius, omega_min), omega_rated)
        lam = np.clip(omega * radius / v, surfaces.tsr[0], surfaces.tsr[-1])
        cp = np.asarray(surfaces.cp(np.full_like(pitches, lam), pitches), dtype=float)
        out.append(float(pitches[int(np.nanargmax(cp))]))
    return np.asarray(out)


def torque_pi(values: dict[str, Any], surfaces: RotorSurfaces, omega_vs: float, zeta_vs: float) -> dict[str, float]:
    """TSR tracking's torque PI gains and reference corner by pole placement (module docstring)."""
    if not (omega_vs > 0.0 and zeta_vs > 0.0):
        raise TuningError(f"omega_vs and zeta_vs must be > 0, found {omega_vs!r}, {zeta_vs!r}")
    _, tsr, beta = optimal_point(surfaces, float(values["pitch_min"]))
    aero = RotorAerodynamics(surfaces, float(values["rotor_radius"]), float(values["air_density"]))
    v = REGION2_WIND_RATIO * float(values["rated_wind_speed"])
    omega_r = tsr * v / float(values["rotor_radius"])
    q_omega = float(aero.partials(omega_r, v, beta).dtorque_domega)
    gear = float(values["gearbox_ratio"])
    j_r = drivetrain_inertia(values)
    return {"torque_transition_kp": -(2.0 * zeta_vs * omega_vs * j_r + q_omega) / gear ** 2,
            "torque_transition_ki": -omega_vs ** 2 * j_r / gear ** 2,
            "tsr_reference_frequency": omega_vs}
