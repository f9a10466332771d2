"""Active wake control: periodic individual pitch that forces a wake's structure (Numba; ROSCO AWC_Mode 1,
the complex number method).

Each forcing mode m (``controller.wake_control``: azimuthal number n_m ``modes``, frequency f_m
``frequencies`` [Hz], amplitude A_m ``amplitudes`` [rad], clock angle c_m ``clock_angles`` [rad]) adds to
blade k's command::

    beta_k += sum_m A_m cos(2 pi f_m t - n_m (psi + 2 pi (k - 1) / 3 + c_m))

with psi the azimuth (record 60): n = 0 pulses the collective pitch, n = +-1 gives the helix (a rotating
thrust vector).  The pitch enters after each blade's first rate limit, before the shutdown procedure and
the final limits, where ROSCO adds it.
"""
import math

from ...params.record import P
from ..jit import per_step
from ..record_arrays import array_item, array_length
from ..signals import I

_PHASES = (0.0, 2.0 / 3.0 * math.pi, 4.0 / 3.0 * math.pi)


@per_step
def pitch(params, inputs, blade):
    """Blade ``blade``'s (from 0) wake-control pitch this call (rad)."""
    if blade == 0:
        phase = _PHASES[0]
    elif blade == 1:
        phase = _PHASES[1]
    else:
        phase = _PHASES[2]
    time = inputs[I.time]
    azimuth = inputs[I.azimuth]
    total = 0.0
    for m in range(array_length(params, P.wake_control_modes)):
        omega = array_item(params, P.wake_control_frequencies, m) * math.pi * 2.0
        angle = omega * time - array_item(params, P.wake_control_modes, m) * (
            azimuth + phase + array_item(params, P.wake_control_clock_angles, m))
        total += array_item(params, P.wake_control_amplitudes, m) * math.cos(angle)
    return total
