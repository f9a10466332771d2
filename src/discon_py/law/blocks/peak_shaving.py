"""Peak shaving: a minimum blade pitch scheduled on the estimated wind (Numba), ROSCO's ``PS_Mode 1``.

Near rated wind the thrust peaks; raising the lowest pitch the pitch loop
may command there shaves the peak (Abbas et al. 2022, WES 7, sect. 2.5,
"minimum pitch saturation"):

    beta_min = max( beta_PS(v_hat_f), pitch_min )

with beta_PS the piecewise-linear table ``peak_shaving_pitch_min`` over
``peak_shaving_wind_speeds`` (ends held) and v_hat_f the low-passed wind
speed estimate (:mod:`discon_py.law.blocks.wind_estimator`).  The pitch PI's
own limits use the previous call's beta_min, the command's saturation this
call's (ROSCO's order of operations).

State: ``S.min_pitch`` (beta_min of the last call; pitch_min without peak shaving).
"""
from ...params.record import P
from ..jit import per_step
from ..state import S
from .wind_estimator import lookup


@per_step
def update(params, state, wind_filtered, rating_min_pitch):
    """This call's minimum pitch (rad), remembered in ``state[S.min_pitch]``; ``rating_min_pitch`` is the
    power reference's fine pitch (:func:`discon_py.law.blocks.power_reference.min_pitch`), which the
    table's value may not undercut."""
    floor = params[P.pitch_min]
    value = lookup(params, P.peak_shaving_wind_speeds, P.peak_shaving_pitch_min, wind_filtered)
    if rating_min_pitch > value:
        value = rating_min_pitch
    beta_min = value if value > floor else floor
    state[S.min_pitch] = beta_min
    return beta_min
