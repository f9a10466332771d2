"""Rotor-effective wind speed estimation (Numba): ROSCO's ``WE_Mode`` 0, 1 and 2.

The estimate v_hat feeds the TSR-tracking torque reference
(:mod:`discon_py.law.blocks.tsr_tracking`), and, low-passed to v_hat_f
(first order at ``wind_estimate_frequency``, on the previous call's
estimate, as ROSCO filters it with the measurements), the peak-shaving
minimum pitch (:mod:`discon_py.law.blocks.peak_shaving`).

Measurements (ROSCO's pre-filtering): the rotor speed low-passed like the
generator speed (``speed_filter_order``, ``speed_filter_frequency``), the
last torque command low-passed (second order, damping 0.7, at the speed
filter's corner), the hub-height wind low-passed (first order at
``hub_wind_frequency``).

Operating range: the estimator's inputs are the filtered rotor speed
(at least a quarter of the minimum rotor speed), the last pitch command
(within [pitch_floor, the table's largest pitch]) and the filtered torque
(at least 1e-4 of rated torque); while an input lies outside its range the
estimate is the filtered hub-height wind, and every entry into or exit from
the range restarts the estimator and the hub-wind filter (from the last
estimate).

Modes (``wind_estimator``; Abbas et al. 2022, WES 7, sect. 2.3, and ROSCO's
documentation):

* ``hub_wind``: v_hat = the filtered hub-height wind;
* ``immersion_invariance`` (Ortega et al.): with the rotor equation
  J dω/dt = τ_a(ω, β, v) - N τ_g and the aerodynamic torque
  τ_a = ½ ρ π R² v³ C_p(β, λ) / ω, λ = ω R / v,
  the integral state ξ obeys dξ/dt = γ / J (N τ_g - τ_a(ω, β, v_hat)) and
  v_hat = ξ + γ ω (γ = ``wind_estimator_gamma``);
* ``extended_kalman``: the state x = (ω_r, v_t, v_m) of rotor speed,
  turbulent and mean wind with v = v_m + v_t, the model
  dω_r/dt = (τ_a - N τ_g) / J, dv_t/dt = -π v_m v_t / (2 L), dv_m/dt = 0
  (turbulence length L = ``turbulence_length_ratio`` R), measured rotor
  speed y = ω_r; explicit-Euler prediction x += dt f(x),
  P += dt (F P + P Fᵀ + Q - K R_m Kᵀ), then the update with
  S = P_11 + R_m, K = P H ᵀ / S, x += K (y - ω_r,prev), P = (I - K H) P.
  The Jacobian F has F_11 = A(v) (the first-order pole tabulated by
  ``poles`` over ``pole_wind_speeds``), F_12 = F_13 = 3 ρ π R² C_p v² /
  (2 J ω_r), F_22 = -π v_m / (2 L), F_23 = -π v_t / (2 L);
  Q = diag(``speed_process_noise``, π v_m³ Ti² / L, ``mean_wind_process_noise``)
  (Ti = ``turbulence_intensity``), R_m = ``measurement_noise``.  The filter
  starts at x = (ω, 0, max(v_hub,f, 3 m/s)), P = diag(0.01, 0.01, 1).

C_p(β, λ) is the rotor table (record block ``cp_*``) interpolated
bilinearly, its ends held.

State: ``S.rotor_speed_lpf``, ``S.estimator_torque_lpf``, ``S.hub_wind_lpf``,
``S.wind_estimate_lpf`` (biquads), ``S.wind_estimate`` (v_hat of the last
call), ``S.wind_estimate_filtered`` (v_hat_f of this call),
``S.estimator_operating``, ``S.ii_integral`` (ξ), ``S.ekf_x_*`` (x: rotor
speed, turbulent and mean wind), ``S.ekf_rotor_speed``, ``S.ekf_turbulent_wind``,
``S.ekf_mean_wind``, ``S.ekf_wind``, ``S.ekf_covariance_<i><j>`` (P),
``S.ekf_gain_*`` (K).
"""
import math

from ...params.record import P, enum_index
from ..jit import per_step, per_step_inline
from ..record_arrays import array_item, array_length
from ..signals import I
from ..state import S
from . import filters
from .gain_schedule import bracket, value
from .limits import saturate

HUB_WIND = enum_index("wind_estimator", "hub_wind")
IMMERSION_INVARIANCE = enum_index("wind_estimator", "immersion_invariance")
EXTENDED_KALMAN = enum_index("wind_estimator", "extended_kalman")

#: smallest positive increment used to keep divisions finite (float64 machine epsilon)
_EPS = 2.220446049250313e-16
#: the operating range's lower limits: a quarter of the minimum rotor speed, 1e-4 of rated torque
_SPEED_FRACTION = 0.25
_TORQUE_FRACTION = 0.0001
#: the Kalman filter starts from at least this mean wind (m/s)
_START_WIND_MIN = 3.0
#: the Kalman filter's initial covariance: rotor speed, turbulent wind, mean wind
_P0_SPEED = 0.01
_P0_TURBULENT = 0.01
_P0_MEAN = 1.0
#: the speed filter's order code for a first-order low-pass
_FIRST_ORDER = 1
#: damping of the estimator's torque filter
_TORQUE_FILTER_DAMPING = 0.7


@per_step
def lookup(params, x_base, y_base, x):
    """Piecewise-linear lookup of the array at ``y_base`` over the breakpoints at ``x_base``."""
    k, w = bracket(params, x_base, x, 0)
    return value(params, y_base, k, w)


@per_step
def power_coefficient(params, pitch, tsr):
    """C_p(β, λ) from the record's rotor table, bilinear, ends held."""
    n_pitch = array_length(params, P.cp_pitch)
    i, wi = bracket(params, P.cp_pitch, pitch, 0)
    j, wj = bracket(params, P.cp_tsr, tsr, 0)
    i1 = i + 1 if n_pitch > 1 else i
    j1 = j + 1 if array_length(params, P.cp_tsr) > 1 else j
    row0 = P.cp_table + j * n_pitch
    row1 = P.cp_table + j1 * n_pitch
    low = (1.0 - wi) * params[row0 + i] + wi * params[row0 + i1]
    high = (1.0 - wi) * params[row1 + i] + wi * params[row1 + i1]
    return (1.0 - wj) * low + wj * high


@per_step
def aerodynamic_torque(params, rotor_speed, pitch, wind):
    """τ_a = ½ ρ π R² v³ C_p(β, ω R / v) / ω, not below 0 (N m, low-speed shaft)."""
    radius = params[P.rotor_radius]
    area = math.pi * radius * radius
    lam = rotor_speed * radius / max(wind, _EPS)
    cp = power_coefficient(params, pitch, lam)
    torque = 0.5 * (params[P.air_density] * area) * (wind * wind * wind / rotor_speed) * cp
    return max(torque, 0.0)


@per_step
def initialise(params, state, dt, inputs):
    """Set the filters and start the estimate at the hub-height wind (first call)."""
    omega = params[P.speed_filter_frequency]
    if int(params[P.speed_filter_order]) == _FIRST_ORDER:
        filters.set_lowpass1(state, S.rotor_speed_lpf, omega, dt)
    else:
        filters.set_lowpass2(state, S.rotor_speed_lpf, omega, params[P.speed_filter_damping], dt)
    filters.set_lowpass2(state, S.estimator_torque_lpf, omega, _TORQUE_FILTER_DAMPING, dt)
    filters.set_lowpass1(state, S.hub_wind_lpf, params[P.hub_wind_frequency], dt)
    filters.set_lowpass1(state, S.wind_estimate_lpf, params[P.wind_estimate_frequency], dt)
    for base in (S.estimator_vane_cos_lpf, S.estimator_vane_sin_lpf):
        if params[P.wind_estimator_vane_filter_frequency] > 0.0:
            filters.set_lowpass1(state, base, params[P.wind_estimator_vane_filter_frequency], dt)
        else:  # ROSCO's low-pass at a zero corner: y[k] = y[k-1], the first sample held
            filters.set_coefficients(state, base, 0.0, 0.0, 0.0, -1.0, 0.0)
    wind = inputs[I.hub_wind_speed]
    state[S.wind_estimate] = wind
    state[S.wind_estimate_filtered] = wind
    state[S.ii_integral] = wind - params[P.wind_estimator_gamma] * inputs[I.rotor_speed]
    state[S.estimator_operating] = 1.0
    _set_covariance(state, 0.0, 0.0, 0.0)
    _set_gain(state, 0.0, 0.0, 0.0)
    state[S.ekf_x_rotor_speed] = 0.0
    state[S.ekf_x_turbulent_wind] = 0.0
    state[S.ekf_x_mean_wind] = 0.0


@per_step_inline
def _set_covariance(state, p00, p11, p22):
    """P = diag(p00, p11, p22)."""
    state[S.ekf_covariance_00], state[S.ekf_covariance_01], state[S.ekf_covariance_02] = p00, 0.0, 0.0
    state[S.ekf_covariance_10], state[S.ekf_covariance_11], state[S.ekf_covariance_12] = 0.0, p11, 0.0
    state[S.ekf_covariance_20], state[S.ekf_covariance_21], state[S.ekf_covariance_22] = 0.0, 0.0, p22


@per_step_inline
def _set_gain(state, k0, k1, k2):
    state[S.ekf_gain_rotor_speed], state[S.ekf_gain_turbulent_wind], state[S.ekf_gain_mean_wind] = k0, k1, k2


@per_step
def _kalman_start(state, speed_in, hub_wind_f):
    v_m = max(hub_wind_f, _START_WIND_MIN)
    state[S.ekf_rotor_speed] = speed_in
    state[S.ekf_turbulent_wind] = 0.0
    state[S.ekf_mean_wind] = v_m
    state[S.ekf_wind] = v_m
    state[S.ekf_x_rotor_speed] = speed_in
    state[S.ekf_x_turbulent_wind] = 0.0
    state[S.ekf_x_mean_wind] = v_m
    _set_covariance(state, _P0_SPEED, _P0_TURBULENT, _P0_MEAN)
    _set_gain(state, 0.0, 0.0, 0.0)
    return v_m


@per_step
def _kalman_update(params, state, dt, speed_in, pitch_in, torque_in, hub_wind):
    """One prediction and measurement update; returns the new estimate v_m + v_t."""
    radius = params[P.rotor_radius]
    inertia = params[P.drivetrain_inertia]
    length = params[P.turbulence_length_ratio] * radius
    r_m = params[P.measurement_noise]
    om_r = state[S.ekf_rotor_speed]
    v_t = state[S.ekf_turbulent_wind]
    v_m = state[S.ekf_mean_wind]
    v_h = state[S.ekf_wind]

    # linearisation at the last estimate
    pole = lookup(params, P.pole_wind_speeds, P.poles, v_h)
    lam = max(speed_in, _EPS) * radius / v_h
    cp = max(0.0, power_coefficient(params, pitch_in, lam))
    dtau_dv = 1.0 / (2.0 * inertia) * params[P.air_density] * math.pi * radius * radius / om_r * 3.0 * cp * v_h * v_h
    f11 = pole
    f12 = dtau_dv
    f13 = dtau_dv
    f22 = -math.pi * v_m / (2.0 * length)
    f23 = -math.pi * v_t / (2.0 * length)
    q1 = params[P.speed_process_noise]
    q2 = math.pi * v_m * v_m * v_m * params[P.turbulence_intensity] ** 2 / length
    q3 = params[P.mean_wind_process_noise]

    # prediction (explicit Euler on the model)
    tau = aerodynamic_torque(params, speed_in, pitch_in, state[S.wind_estimate])
    decay = math.pi * v_m / (2.0 * length)
    x0 = state[S.ekf_x_rotor_speed] + dt * ((tau - params[P.gearbox_ratio] * torque_in) / inertia)
    x1 = state[S.ekf_x_turbulent_wind] + dt * (-decay * v_t)
    x2 = state[S.ekf_x_mean_wind]

    p00, p01, p02 = state[S.ekf_covariance_00], state[S.ekf_covariance_01], state[S.ekf_covariance_02]
    p10, p11, p12 = state[S.ekf_covariance_10], state[S.ekf_covariance_11], state[S.ekf_covariance_12]
    p20, p21, p22 = state[S.ekf_covariance_20], state[S.ekf_covariance_21], state[S.ekf_covariance_22]
    k0, k1, k2 = state[S.ekf_gain_rotor_speed], state[S.ekf_gain_turbulent_wind], state[S.ekf_gain_mean_wind]
    # F P (row 3 of F is zero)
    fp00 = f11 * p00 + f12 * p10 + f13 * p20
    fp01 = f11 * p01 + f12 * p11 + f13 * p21
    fp02 = f11 * p02 + f12 * p12 + f13 * p22
    fp10 = f22 * p10 + f23 * p20
    fp11 = f22 * p11 + f23 * p21
    fp12 = f22 * p12 + f23 * p22
    # P Fᵀ is (F P)ᵀ for a symmetric P; written out as the product to keep rounding symmetric
    pf00 = p00 * f11 + p01 * f12 + p02 * f13
    pf01 = p01 * f22 + p02 * f23
    pf10 = p10 * f11 + p11 * f12 + p12 * f13
    pf11 = p11 * f22 + p12 * f23
    pf20 = p20 * f11 + p21 * f12 + p22 * f13
    pf21 = p21 * f22 + p22 * f23
    n00 = p00 + dt * (fp00 + pf00 + q1 - k0 * r_m * k0)
    n01 = p01 + dt * (fp01 + pf01 - k0 * r_m * k1)
    n02 = p02 + dt * (fp02 - k0 * r_m * k2)
    n10 = p10 + dt * (fp10 + pf10 - k1 * r_m * k0)
    n11 = p11 + dt * (fp11 + pf11 + q2 - k1 * r_m * k1)
    n12 = p12 + dt * (fp12 - k1 * r_m * k2)
    n20 = p20 + dt * (pf20 - k2 * r_m * k0)
    n21 = p21 + dt * (pf21 - k2 * r_m * k1)
    n22 = p22 + dt * (q3 - k2 * r_m * k2)

    # measurement update on the rotor speed
    s = n00 + r_m
    k0, k1, k2 = n00 / s, n10 / s, n20 / s
    innovation = speed_in - om_r
    x0 += k0 * innovation
    x1 += k1 * innovation
    x2 += k2 * innovation
    state[S.ekf_covariance_00] = n00 - k0 * n00
    state[S.ekf_covariance_01] = n01 - k0 * n01
    state[S.ekf_covariance_02] = n02 - k0 * n02
    state[S.ekf_covariance_10] = n10 - k1 * n00
    state[S.ekf_covariance_11] = n11 - k1 * n01
    state[S.ekf_covariance_12] = n12 - k1 * n02
    state[S.ekf_covariance_20] = n20 - k2 * n00
    state[S.ekf_covariance_21] = n21 - k2 * n01
    state[S.ekf_covariance_22] = n22 - k2 * n02
    _set_gain(state, k0, k1, k2)
    state[S.ekf_x_rotor_speed], state[S.ekf_x_turbulent_wind], state[S.ekf_x_mean_wind] = x0, x1, x2

    om_r = max(x0, _EPS)
    v_h = x1 + x2
    if v_h != v_h:  # a diverged filter: restart its outputs from the measurements
        state[S.ekf_rotor_speed] = speed_in
        state[S.ekf_turbulent_wind] = 0.0
        state[S.ekf_mean_wind] = hub_wind
        state[S.ekf_wind] = hub_wind
        return hub_wind
    state[S.ekf_rotor_speed] = om_r
    state[S.ekf_turbulent_wind] = x1
    state[S.ekf_mean_wind] = x2
    state[S.ekf_wind] = v_h
    return x2 + x1


@per_step
def _vane(state, vane, first_call):
    """The filtered nacelle vane angle (rad): atan2 of the low-passed sine and cosine."""
    c, s = math.cos(vane), math.sin(vane)
    if first_call:
        filters.restart(state, S.estimator_vane_cos_lpf, c)
        filters.restart(state, S.estimator_vane_sin_lpf, s)
    return math.atan2(filters.step(state, S.estimator_vane_sin_lpf, s), filters.step(state, S.estimator_vane_cos_lpf, c))


@per_step
def step(params, state, dt, inputs, last_torque, last_pitch, first_call):
    """Update the estimate (``state[S.wind_estimate]``) and return v_hat_f, the low-passed
    estimate of the previous call, for this call's peak shaving.

    ``last_torque``: the last generator torque command (on the first call, the
    torque the law starts from); ``last_pitch``: the last pitch command (on the
    first call, the measured pitch)."""
    if first_call:
        speed_f = filters.reset(state, S.rotor_speed_lpf, inputs[I.rotor_speed])
        torque_f = filters.reset(state, S.estimator_torque_lpf, last_torque)
        wind_f = filters.reset(state, S.wind_estimate_lpf, state[S.wind_estimate])
    else:
        speed_f = filters.step(state, S.rotor_speed_lpf, inputs[I.rotor_speed])
        torque_f = filters.step(state, S.estimator_torque_lpf, last_torque)
        wind_f = filters.step(state, S.wind_estimate_lpf, state[S.wind_estimate])
    state[S.wind_estimate_filtered] = wind_f
    mode = int(params[P.wind_estimator])

    # the estimator's inputs, limited to its operating range
    speed_low = _SPEED_FRACTION * params[P.min_rotor_speed]
    speed_in = speed_low + _EPS if speed_f < speed_low else speed_f
    n_pitch = array_length(params, P.cp_pitch)
    pitch_top = array_item(params, P.cp_pitch, n_pitch - 1) if (mode != HUB_WIND and n_pitch > 0) else 0.0
    pitch_in = saturate(last_pitch, params[P.pitch_floor_value], pitch_top)
    torque_low = _TORQUE_FRACTION * params[P.rated_generator_torque]
    torque_in = torque_low if torque_f < torque_low else torque_f
    operating = 1.0 if (pitch_in == last_pitch and torque_in == torque_f and speed_in == speed_f) else 0.0
    restart = first_call
    if mode != HUB_WIND and operating != state[S.estimator_operating]:
        restart = True
    state[S.estimator_operating] = operating

    # hub-height wind, restarted from the last estimate
    if restart:
        filters.reset(state, S.hub_wind_lpf, state[S.wind_estimate])
    hub_f = filters.step(state, S.hub_wind_lpf, inputs[I.hub_wind_speed])
    if params[P.wind_estimator_vane_projection] != 0.0:
        hub_f *= math.cos(_vane(state, inputs[I.nacelle_vane], first_call))

    if mode == IMMERSION_INVARIANCE and operating != 0.0:
        gamma = params[P.wind_estimator_gamma]
        tau = aerodynamic_torque(params, speed_f, last_pitch, state[S.wind_estimate])
        rate = gamma / params[P.drivetrain_inertia] * (last_torque * params[P.gearbox_ratio] - tau)
        state[S.ii_integral] += rate * dt
        estimate = state[S.ii_integral] + gamma * speed_f
    elif mode == EXTENDED_KALMAN and operating != 0.0:
        if restart:
            estimate = _kalman_start(state, speed_in, hub_f)
        else:
            estimate = _kalman_update(params, state, dt, speed_in, pitch_in, torque_in, inputs[I.hub_wind_speed])
    else:
        estimate = hub_f
    state[S.wind_estimate] = estimate
    return wind_f
