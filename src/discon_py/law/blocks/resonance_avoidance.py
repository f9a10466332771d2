"""Tower resonance avoidance: the torque loops' speed reference kept out of a band (Numba; ROSCO TRA_Mode 1).

A rotor speed whose 3P (or 1P) excitation meets the tower's frequency is avoided by the torque
controller's speed reference, before its limits and the setpoint smoother's shift::

    omega_r = omega_ref / N_g                       (the low-speed shaft's reference)
    inside  = |omega_r - omega_x| < b / 2           (omega_x ``exclusion_speed``, b ``exclusion_band``)
    omega_h = omega_h,last if inside else omega_r    (held while the reference crosses the band)
    omega_ref <- N_g rate_limit(omega_h, r)         (r ``rate_limit``, rad/s^2 on the low-speed shaft)

so the reference jumps the band at the rate limit instead of dwelling in it.  First call: a reference
inside the band starts held at the band's edge on its side, and the rate limit starts at the held value.
"""
from ...params.record import P
from ..jit import per_step
from ..state import S
from .limits import rate_limit


@per_step
def step(params, state, dt, reference, first_call):
    """The generator speed reference after the exclusion (rad/s), given the one before it."""
    gearbox = params[P.gearbox_ratio]
    rotor = reference / gearbox
    centre = params[P.resonance_exclusion_speed]
    half = params[P.resonance_exclusion_band] / 2
    inside = centre - half < rotor < centre + half
    if first_call:
        if inside:
            state[S.resonance_last_reference] = centre + half if rotor > centre else centre - half
        else:
            state[S.resonance_last_reference] = rotor
    held = state[S.resonance_last_reference] if inside else rotor
    state[S.resonance_last_reference] = held
    if first_call:
        limited = held
    else:
        limited = rate_limit(held, state[S.resonance_rate_limited], params[P.resonance_rate_limit], dt)
    state[S.resonance_rate_limited] = limited
    return limited * gearbox
