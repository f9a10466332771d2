"""Generator torque law (Numba): k omega^2 below rated, rated above.

Region 2: tau = k omega_f^2, limited to [torque_min, tau_g,rated].  Region 3:
tau_g,rated (constant torque, the paper's baseline) or P_rated / max(omega_f,
omega_rated) (constant power, never above rated torque: P/omega on a rotor
below rated speed would brake it harder the slower it turns).  A rotor below
region3_min_speed_ratio x rated speed is in region 2 whatever the pitch.  The region switches on the previous blade pitch command
with hysteresis: region 3 is entered when the command reaches
pitch_min + region3_pitch_margin and left only when it falls below that
threshold minus region3_hysteresis, so pitch noise near fine pitch does not
make the torque chatter between the two laws; the torque rate limit smooths
the remaining step.
"""
from ...params.record import P, enum_index
from ..jit import per_step

CONSTANT_POWER = enum_index("region3_mode", "constant_power")


@per_step
def update_region(params, in_region3, pitch_command, generator_speed):
    """Return 1.0 in region 3, 0.0 in region 2, given the last pitch command and the filtered speed.

    A rotor slower than region3_min_speed_ratio x rated is in region 2 whatever
    the pitch command says (the compensated pitch command can sit above the
    threshold while the rotor is far below rated)."""
    threshold = params[P.pitch_min] + params[P.region3_pitch_margin]
    slow = generator_speed < params[P.region3_min_speed_ratio] * params[P.rated_generator_speed]
    if slow:
        return 0.0
    if in_region3 > 0.5:
        return 0.0 if pitch_command < threshold - params[P.region3_hysteresis] else 1.0
    return 1.0 if pitch_command >= threshold else 0.0


@per_step
def base_torque(params, in_region3, generator_speed, torque_rating):
    """Torque before compensation and limits (N m, high-speed shaft); ``torque_rating`` scales the
    rated torque and power (:mod:`discon_py.law.blocks.power_reference`; 1 unless derated)."""
    rated = params[P.rated_generator_torque] * torque_rating
    if in_region3 > 0.5:
        if int(params[P.region3_mode]) == CONSTANT_POWER:
            # constant power only at or above rated speed: below it P/omega would
            # rise as the rotor slows (a brake); hold rated torque there instead
            w = params[P.rated_generator_speed]
            if generator_speed > w:
                w = generator_speed
            return params[P.rated_mechanical_power] / w * torque_rating
        return rated
    t = params[P.k_omega2] * generator_speed * generator_speed
    if t > rated:
        t = rated
    if t < params[P.torque_min]:
        t = params[P.torque_min]
    return t
