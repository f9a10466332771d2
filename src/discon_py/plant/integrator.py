"""The plant's integrator (:func:`step_rest`, :func:`rk4_step`).

Fixed step ``h`` with the commands held over each step (zero-order hold), the wind
interpolated linearly and the wave loads sampled at the evaluation times, each step
followed by the limit projection (:func:`discon_py.plant.actuators.project`).  The rotor and the structure
(:data:`BODY_STATES`) by the fourth-order Adams-Bashforth-Moulton predictor-corrector
(PECE, the integrator of OpenFAST's ElastoDyn): two aerodynamic evaluations a step, one
at the predicted state and one at the new state, which serves the next step and the
controller's measurement.  The actuators (:data:`ACTUATOR_STATES`, whose rates depend on
themselves and the commands only) by classical RK4 under the held commands, so a command
change between steps is integrated exactly as RK4 would.  Every state by RK4 for the first
:data:`ABM4_START` steps, and for every step where ``h`` is too coarse for ABM4's stability
region (:meth:`discon_py.plant.model.Plant.multistep_from`).  With smooth inputs the global error is
O(h^4) (tests/test_plant.py checks the step-halving ratios); limits and the kinks of a sampled
wind lower the order locally (to two for ABM4, whose four-step history spans a kink).
"""
from __future__ import annotations

import numpy as np
from numba import njit

from .actuators import command_rates, project
from .dynamics import body_rates, derivatives
from .layout import ACTUATOR_CAPACITY, N_STATES, X
from .rotor_aerodynamics import aero, relative_wind
from .sampling import wind_at

#: the states whose rates depend on the commands (the actuators, :func:`command_rates`, which read
#: only these) and the rotor's and the structure's (:func:`body_rates`)
ACTUATOR_STATES = tuple(int(i) for i in (X.blade_pitch, X.blade_pitch_rate, X.generator_torque, X.ballast_mass)
                        + tuple(X.cable_length_1 + i for i in range(ACTUATOR_CAPACITY)))
BODY_STATES = tuple(int(i) for i in (X.rotor_speed, X.platform_pitch, X.platform_pitch_rate, X.platform_surge,
                                     X.platform_surge_rate, X.tower_deflection, X.tower_deflection_rate))
assert sorted(ACTUATOR_STATES + BODY_STATES) == list(range(N_STATES))
#: rows of the integrator's scratch array (:func:`new_work`): the derivative at the current state, the
#: derivatives of RK4's stages 2-4, the trial state, ABM4's predicted derivative, and the ring of the
#: last four derivatives at the step starts (step k's in row WORK_HISTORY + k % 4)
WORK_TRIAL = 4
WORK_PREDICTED = 5
WORK_HISTORY = 6
WORK_ROWS = WORK_HISTORY + 4
#: the first steps, before ABM4 has the derivatives of three earlier steps, are classical RK4
ABM4_START = 3
#: ABM4 is used where h times the plant's fastest body rate (:meth:`discon_py.plant.model.Plant.fastest_rate`)
#: is at most this (its stability region holds a real eigenvalue to h |lambda| 1.3 and a damping-0.7 pair
#: to about 0.9); beyond it every step is RK4 (stable to 2.8)
ABM4_STEP_LIMIT = 0.75


def new_work() -> np.ndarray:
    """The integrator's scratch array (:data:`WORK_ROWS` x N_STATES), allocated once per run."""
    return np.zeros((WORK_ROWS, N_STATES))


@njit(cache=True, error_model="numpy")
def step_rest(q, tsr_grid, pitch_grid, coef, x, t, k, h, multistep_from, wind_time, wind_speed, inv_dt, u, work):
    """Finish plant step ``k`` of a run (from time t to t + h, commands held) whose derivative at the
    current state is already in ``work[0]``, then :func:`project`.

    The actuators' states (:data:`ACTUATOR_STATES`, whose rates depend on the commands and on
    themselves only) by classical RK4 under the held commands, exact for a zero-order hold whose
    changes fall between steps.  The rotor and the structure (:data:`BODY_STATES`, whose rates hold the
    aerodynamics) from step ``multistep_from`` on (at least :data:`ABM4_START`) by the fourth-order
    Adams-Bashforth-Moulton predictor-corrector, as OpenFAST's ElastoDyn integrates, with their rates
    f_k .. f_k-3 at the step starts::

        x_p     = x_k + h/24 (55 f_k - 59 f_k-1 + 37 f_k-2 - 9 f_k-3)
        x_k+1   = x_k + h/24 (9 f(t + h, x_p) + 19 f_k - 5 f_k-1 + f_k-2)

    (one aerodynamic evaluation here, at x_p with the actuators' RK4 state at t + h; the caller's at
    x_k+1 is the next step's f_k+1); before it, classical RK4 for every state (three more evaluations,
    the wind at t + h/2 and t + h, the waves at t + h).  The wave loads in ``u`` are those of t + h
    (the caller's).
    ``work``: :func:`new_work` (no allocation per step); the history ring must hold steps
    k-3 .. k-1 of this run."""
    n = x.size
    f0 = work[0]
    ring = work[WORK_HISTORY + k % 4]
    for i in range(n):
        ring[i] = f0[i]
    xt = work[WORK_TRIAL]
    fp = work[WORK_PREDICTED]
    multistep = k >= multistep_from and k >= ABM4_START
    f1 = work[WORK_HISTORY + (k + 3) % 4]
    f2 = work[WORK_HISTORY + (k + 2) % 4]
    f3 = work[WORK_HISTORY + (k + 1) % 4]
    v1 = wind_at(wind_time, wind_speed, inv_dt, t + h)
    vm = v1 if multistep else wind_at(wind_time, wind_speed, inv_dt, t + 0.5 * h)
    k2 = work[1]
    k3 = work[2]
    k4 = work[3]
    sixth = h / 6.0
    c = h / 24.0
    for stage in range(1, 5):  # one (inlined) call site of each of the rates
        if stage < 4:  # RK4 stage `stage + 1`: the actuators always, the body unless multistep
            previous = work[stage - 1]
            fraction = 0.5 * h if stage < 3 else h
            for i in ACTUATOR_STATES:
                xt[i] = x[i] + fraction * previous[i]
            command_rates(q, xt, u, work[stage])
            if multistep:
                continue
            for i in BODY_STATES:
                xt[i] = x[i] + fraction * previous[i]
            target = work[stage]
            v = vm if stage < 3 else v1
        else:  # ABM4's prediction at t + h: the actuators' RK4 state and the body's AB4 one
            if not multistep:
                break
            for i in ACTUATOR_STATES:
                xt[i] = x[i] + sixth * (f0[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
            for i in BODY_STATES:
                xt[i] = x[i] + c * (55.0 * f0[i] - 59.0 * f1[i] + 37.0 * f2[i] - 9.0 * f3[i])
            target = fp
            v = v1
        tau_a, thrust, _ = aero(q, tsr_grid, pitch_grid, coef, xt[X.rotor_speed], relative_wind(q, xt, v),
                                xt[X.blade_pitch])
        body_rates(q, xt, u, v, tau_a, thrust, target)
    if multistep:
        for i in ACTUATOR_STATES:
            x[i] = xt[i]
        for i in BODY_STATES:
            x[i] += c * (9.0 * fp[i] + 19.0 * f0[i] - 5.0 * f1[i] + f2[i])
    else:
        for i in range(n):
            x[i] += sixth * (f0[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
    project(q, x)


@njit(cache=True, error_model="numpy")
def rk4_step(q, tsr_grid, pitch_grid, coef, x, t, h, wind_time, wind_speed, inv_dt, u, work):
    """Advance ``x`` in place from t to t + h by one classical RK4 step (commands held, then
    :func:`project`); ``work``: :func:`new_work`."""
    derivatives(q, tsr_grid, pitch_grid, coef, x, wind_at(wind_time, wind_speed, inv_dt, t), u,
                work[0])
    step_rest(q, tsr_grid, pitch_grid, coef, x, t, 0, h, ABM4_START, wind_time, wind_speed, inv_dt, u, work)
