"""The paper's fourth-order linear model of a floating turbine (eq:ss_model) at each operating point.

State ``x = [theta, omega_g, phi, phi_dot]`` (integral of generator speed,
generator speed, platform pitch, platform pitch rate) and input
``u = [v, beta, tau_g, tau_p]`` (wind speed, blade pitch, generator torque,
platform actuator moment), all perturbations about a steady operating point
from :mod:`discon_py.tuning.operating_points`.  Indices below are 0-based, so the
paper's ``A(2,4)`` is ``A[1, 3]``.

Rows 1 (eq:rotor_lin) and 3 (eq:ptfm_lin), with ``J_r`` the drivetrain inertia
on the rotor side and partials per unit GENERATOR speed:

    A[1,1] = N_g/J_r dtau_a/domega_g  (+ N_g^2 tau_g,rated / (J_r omega_g,rated) for constant power)
    A[1,3] = -h_t N_g/J_r dtau_a/dv
    A[3,1] = h_t/J_t dF_a/domega_g
    A[3,2] = -k_t/J_t
    A[3,3] = -(D_t + h_t^2 dF_a/dv)/J_t
    B[1,:] = N_g/J_r [dtau_a/dv, dtau_a/dbeta, -N_g, 0]
    B[3,:] = 1/J_t [h_t dF_a/dv, h_t dF_a/dbeta, 0, 1]

Modelling decisions (documented deviations or readings of the paper):

* ``J_r`` is the whole drivetrain inertia referred to the rotor,
  ``rotor_inertia + N_g^2 generator_inertia``: eq:rotor calls it the rotor
  inertia, but the generator spins N_g times faster and its inertia adds
  ``N_g^2 J_gen`` on the low-speed shaft (ROSCO's tuning does the same).
* The aerodynamic damping term of ``A[3,3]`` is ``h_t^2 dF_a/dv``.  The paper
  prints ``h_t dF_a/dv`` in eq:ptfm_lin and eq:ss_model; with the relative wind
  ``v_r = v - h_t phi_dot`` of eq:ptfm the thrust moment ``h_t F_a`` changes by
  ``-h_t^2 dF_a/dv phi_dot``, which is also what makes eq:nmpz (with its
  ``h_t^2``) the condition for a right-half-plane zero of this model (see
  :func:`pitch_to_speed_zeros`).  The ``A[1,3]`` term has one ``h_t`` as printed.
* ``k_t`` is the platform's whole linear pitch restoring at rest: hydrostatic plus the
  passive stiffness of the cable lines at DeltaL = 0
  (:func:`discon_py.plant.mooring.total_pitch_stiffness`, whatever
  platform.pitch_stiffness_includes_lines says about the file's number), which is the
  simulator's nonlinear restoring linearised at phi = 0.  At a heeled operating point the
  lines' geometry changes it slightly (tests/test_plant.py bounds the difference).
* With ``controller.torque.region3_mode = constant_power`` the generator
  torque above rated is ``tau_g = P / omega_g``, whose slope
  ``-tau_g,rated / omega_g,rated`` feeds back into ``A[1,1]``; the paper's
  baseline (constant torque) has no such term.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np

from ..errors import TuningError
from ..plant.mooring import total_pitch_stiffness
from .operating_points import OperatingPoints

#: indices of the state and input vectors of eq:ss_model
THETA, OMEGA_G, PHI, PHI_DOT = 0, 1, 2, 3
WIND, PITCH, GEN_TORQUE, PTFM_MOMENT = 0, 1, 2, 3


def drivetrain_inertia(values: Mapping[str, Any]) -> float:
    """J_r = rotor inertia + N_g^2 generator inertia, on the low-speed shaft [kg m^2]."""
    n = float(values["gearbox_ratio"])
    return float(values["rotor_inertia"]) + n * n * float(values["generator_inertia"])


@dataclass(frozen=True)
class PlatformModel:
    """The second-order platform pitch model of eq:ptfm: J_t phi'' + D_t phi' + k_t phi = h_t F_a + tau_p."""

    pitch_inertia: float  # J_t [kg m^2]
    pitch_damping: float  # D_t [N m s/rad]
    pitch_stiffness: float  # k_t [N m/rad]
    thrust_lever: float  # h_t [m]

    @classmethod
    def from_values(cls, values: Mapping[str, Any]) -> "PlatformModel":
        """``k_t`` = hydrostatic + the cable lines' passive stiffness at rest and DeltaL = 0
        (:func:`discon_py.plant.mooring.total_pitch_stiffness`): the simulator's
        restoring linearised at rest."""
        return cls(float(values["pitch_inertia"]), float(values["pitch_damping"]),
                   total_pitch_stiffness(values), float(values["thrust_lever"]))

    @property
    def natural_frequency(self) -> float:
        return float(np.sqrt(self.pitch_stiffness / self.pitch_inertia))


@dataclass(frozen=True)
class LinearModel:
    """``A`` and ``B`` of eq:ss_model at every operating point, shaped (n, 4, 4)."""

    points: OperatingPoints
    platform: PlatformModel
    drivetrain_inertia: float  # J_r [kg m^2]
    gearbox_ratio: float  # N_g
    constant_power: bool
    A: np.ndarray
    B: np.ndarray

    def __len__(self) -> int:
        return int(self.A.shape[0])

    @property
    def rotor_a(self) -> np.ndarray:
        """A[1,1]: the rotor pole term (N_g/J_r) dtau_a/domega_g (+ constant-power term) [1/s]."""
        return self.A[:, OMEGA_G, OMEGA_G]

    @property
    def rotor_b_pitch(self) -> np.ndarray:
        """B[1,1] = (N_g/J_r) dtau_a/dbeta [rad/s^2 of generator speed per rad of pitch]."""
        return self.B[:, OMEGA_G, PITCH]

    def compensated_A(self, kc_pitch, kc_torque) -> np.ndarray:
        """``A`` with the parallel compensation loops closed.

        ``beta_c = -kc_pitch phi_dot`` (eq:beta_c) and ``tau_g,c = -kc_torque phi_dot``
        add ``-B[:, 1] kc_pitch - B[:, 2] kc_torque`` to the ``phi_dot`` column.
        """
        kc_pitch = np.broadcast_to(np.asarray(kc_pitch, dtype=float), (len(self),))
        kc_torque = np.broadcast_to(np.asarray(kc_torque, dtype=float), (len(self),))
        A = self.A.copy()
        A[:, :, PHI_DOT] -= self.B[:, :, PITCH] * kc_pitch[:, None] + self.B[:, :, GEN_TORQUE] * kc_torque[:, None]
        return A


def build_linear_model(points: OperatingPoints, values: Mapping[str, Any]) -> LinearModel:
    """Assemble eq:ss_model at every operating point (see the module docstring for each entry)."""
    J_r = drivetrain_inertia(values)
    if not J_r > 0.0:
        raise TuningError(f"drivetrain inertia J_r must be > 0, found {J_r!r}")
    ptfm = PlatformModel.from_values(values)
    n_g = float(values["gearbox_ratio"])
    h = ptfm.thrust_lever
    J_t = ptfm.pitch_inertia
    n = len(points)
    A = np.zeros((n, 4, 4))
    B = np.zeros((n, 4, 4))
    g = n_g / J_r
    constant_power = values.get("region3_mode", "constant_torque") == "constant_power"
    A[:, THETA, OMEGA_G] = 1.0
    A[:, OMEGA_G, OMEGA_G] = g * points.dtorque_domega_g
    if constant_power:
        A[:, OMEGA_G, OMEGA_G] += n_g * n_g / J_r * points.generator_torque / points.generator_speed
    A[:, OMEGA_G, PHI_DOT] = -h * g * points.dtorque_dv
    A[:, PHI, PHI_DOT] = 1.0
    A[:, PHI_DOT, OMEGA_G] = h / J_t * points.dthrust_domega_g
    A[:, PHI_DOT, PHI] = -ptfm.pitch_stiffness / J_t
    A[:, PHI_DOT, PHI_DOT] = -(ptfm.pitch_damping + h * h * points.dthrust_dv) / J_t
    B[:, OMEGA_G, WIND] = g * points.dtorque_dv
    B[:, OMEGA_G, PITCH] = g * points.dtorque_dbeta
    B[:, OMEGA_G, GEN_TORQUE] = -n_g * g
    B[:, PHI_DOT, WIND] = h / J_t * points.dthrust_dv
    B[:, PHI_DOT, PITCH] = h / J_t * points.dthrust_dbeta
    B[:, PHI_DOT, PTFM_MOMENT] = 1.0 / J_t
    return LinearModel(points=points, platform=ptfm, drivetrain_inertia=J_r, gearbox_ratio=n_g,
                       constant_power=constant_power, A=A, B=B)


def nmpz_margin(points: OperatingPoints, platform: PlatformModel, m_tau=0.0) -> np.ndarray:
    """Left side of eq:nmpz_comp plus D_t:

        h_t^2 (dF/dv - (1 - m_tau) dtau/dv (dF/dbeta) / (dtau/dbeta)) + D_t

    The system is non-minimum phase where this is negative (eq:nmpz for
    ``m_tau = 0``, eq:nmpz_comp otherwise).  Units N m s/rad.
    """
    m_tau = np.asarray(m_tau, dtype=float)
    h2 = platform.thrust_lever ** 2
    coupling = points.dtorque_dv * points.dthrust_dbeta / points.dtorque_dbeta
    return h2 * (points.dthrust_dv - (1.0 - m_tau) * coupling) + platform.pitch_damping


def is_non_minimum_phase(points: OperatingPoints, platform: PlatformModel, m_tau=0.0) -> np.ndarray:
    """eq:nmpz (``m_tau = 0``) / eq:nmpz_comp: True where NMPZs are present."""
    return nmpz_margin(points, platform, m_tau) < 0.0


def pitch_to_speed_zeros(A: np.ndarray, B: np.ndarray) -> list[np.ndarray]:
    """Zeros of the transfer function from blade pitch to generator speed, per operating point.

    An independent check of eq:nmpz: for a single-input single-output pair
    ``(A, b, c)`` the numerator of ``c (sI - A)^-1 b`` is
    ``det(sI - A + b c) - det(sI - A)`` (matrix determinant lemma).  The output
    is ``theta`` (its zeros are those of ``omega_g``, with the integrator's
    pole and the cancelling zero at 0 removed).
    """
    out = []
    for Ak, Bk in zip(np.atleast_3d(A).reshape(-1, 4, 4), np.atleast_3d(B).reshape(-1, 4, 4)):
        b = Bk[:, PITCH:PITCH + 1]
        c = np.zeros((1, 4))
        c[0, THETA] = 1.0
        num = np.poly(Ak - b @ c) - np.poly(Ak)
        num = num[np.argmax(np.abs(num) > 1e-12 * np.max(np.abs(num))):]
        out.append(np.roots(num))
    return out


# ------------------------------------------------------------- closed loop with the law's filters
def closed_loop_matrix(model: LinearModel, i: int, kp: float, ki: float, kc_pitch: float = 0.0,
                       kc_torque: float = 0.0, *, speed_filter=(1, 0.0, 0.7), rate_highpass: float = 0.0,
                       rate_lowpass=(0.0, 1.0)) -> np.ndarray:
    """System matrix of eq:ss_model at operating point ``i`` with the law's loops closed.

    The paper tunes the PI on the rotor alone (eq:pi_gains) and the compensation
    on A(2,4) alone; this closes everything the law does around the
    platform mode, so the tuning can check (and :mod:`discon_py.tuning` place)
    its damping:

    * generator speed low-pass (``speed_filter = (order, frequency, damping)``,
      frequency 0 = none) feeding the PI ``beta = k_p e + k_i integral(e)``,
      ``e = -omega_f`` (perturbations);
    * the constant-power torque slope ``tau_g = -(tau_g,rated / omega_g,rated) omega_f``
      when the model is constant power (its ``A[1,1]`` term is replaced by
      this filtered feedback, as in the law);
    * the platform pitch rate through the first-order high-pass and the
      second-order low-pass (``rate_lowpass = (frequency, damping)``, 0 = none)
      of :mod:`discon_py.platform_rate`, then ``beta_c = -k_c,beta r_f`` and
      ``tau_g,c = -k_c,tau r_f``.

    State: ``[omega_g, phi, phi_dot, speed filter (1 or 2), theta, high-pass, low-pass (2)]``.
    """
    A = model.A[i]
    B = model.B[i]
    order, wf, zf = int(speed_filter[0]), float(speed_filter[1]), float(speed_filter[2])
    wl, zl = float(rate_lowpass[0]), float(rate_lowpass[1])
    nf = 0 if wf <= 0.0 else (1 if order == 1 else 2)
    n = 3 + nf + 1 + 1 + 2
    M = np.zeros((n, n))
    p = [OMEGA_G, PHI, PHI_DOT]
    M[:3, :3] = A[np.ix_(p, p)]
    slope = 0.0
    if model.constant_power:
        slope = model.points.generator_torque / model.points.generator_speed
        M[0, 0] -= model.gearbox_ratio ** 2 / model.drivetrain_inertia * slope  # moved onto omega_f below
    b_pitch = B[p, PITCH]
    b_torque = B[p, GEN_TORQUE]
    iw = 3  # filtered speed
    if nf == 0:
        w_row = np.zeros(n)
        w_row[0] = 1.0
    else:
        if nf == 1:
            M[iw, 0] = wf
            M[iw, iw] = -wf
        else:  # x'' + 2 z w x' + w^2 x = w^2 omega ; states x, x'
            M[iw, iw + 1] = 1.0
            M[iw + 1, 0] = wf * wf
            M[iw + 1, iw] = -wf * wf
            M[iw + 1, iw + 1] = -2.0 * zf * wf
        w_row = np.zeros(n)
        w_row[iw] = 1.0
    it = 3 + nf
    M[it, :] += w_row  # theta' = omega_f
    ih = it + 1
    # high-pass s/(s + a): y_h = phi_dot - x_h, x_h' = a (phi_dot - x_h)
    yh = np.zeros(n)
    yh[2] = 1.0
    if rate_highpass > 0.0:
        M[ih, 2] = rate_highpass
        M[ih, ih] = -rate_highpass
        yh[ih] = -1.0
    il = ih + 1
    rf = np.zeros(n)
    if wl > 0.0:
        M[il, il + 1] = 1.0
        M[il + 1, :] += wl * wl * yh
        M[il + 1, il] -= wl * wl
        M[il + 1, il + 1] -= 2.0 * zl * wl
        rf[il] = 1.0
    else:
        rf = yh.copy()
    beta = -kp * w_row - ki * np.eye(n)[it] - kc_pitch * rf
    tau = -slope * w_row - kc_torque * rf
    M[:3, :] += np.outer(b_pitch, beta) + np.outer(b_torque, tau)
    return M


def smallest_damping(M: np.ndarray) -> float:
    """The smallest damping ratio -Re/|s| over the eigenvalues of ``M`` (real poles count as
    +-1; poles within 1e-9 of the origin are skipped)."""
    ev = np.linalg.eigvals(M)
    ev = ev[np.abs(ev) > 1e-9]
    return float(np.min(-ev.real / np.abs(ev))) if ev.size else 1.0
