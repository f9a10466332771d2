"""The mooring and cable lines (eq:line), derived from the declared parameters.

One implementation serves everyone: the plant compiles :func:`line_geometry` and
:func:`line_tension` with Numba (:mod:`discon_py.plant.line_loads`), the tuning takes the lines'
passive pitch stiffness into k_t and the cables' moment authority from here, and the parameter-file
checks (:func:`check`) reject geometries the model cannot use.  Frame and heights:
:mod:`discon_py.plant.frame` (surge s is 0 in a pitch-only plant: the argument is there so that a
surge state can be plugged in).  The mooring's own surge restoring is the platform's
``surge_stiffness`` (:mod:`discon_py.plant.rigid_platform`), which takes the lines' surge force.

Cable line i (eq:line), all SI
------------------------------
A straight, massless, elastic line from the fairlead F_i to the anchor A_i.  In the platform
frame the fairlead sits at radius r_f and height z_f (actuators.cable_fairlead_radius,
cable_fairlead_height - z_rc); the anchor is fixed on the sea bed at radius r_a and height
z_a (actuators.cable_anchor_radius, -cable_anchor_depth - z_rc); a_i = cable_first_azimuth +
2 pi (i - 1) / n.  With the platform pitched by phi and surged by s::

    r_i   = (r_f cos a_i cos phi + z_f sin phi,  r_f sin a_i,  -r_f cos a_i sin phi + z_f cos phi)
    d_i   = A_i - (r_i + s e_x),      l_i = |d_i|                       (fairlead -> anchor)
    L_i   = L_0 + DeltaL_i                                              (unstretched length)
    T_i   = min(max(EA (l_i - L_i) / L_i, 0), T_max)                     (no compression, cap)
    f_i   = T_i d_i / l_i                                                (force on the platform)
    M_i   = r_i,z f_i,x - r_i,x f_i,z  = -T_i dl_i/dphi                  (pitch moment, N m)

``L_0 = l_0 EA / (EA + T_0)`` makes the line carry its pretension T_0
(actuators.cable_pretension) at rest (phi = s = DeltaL = 0, length l_0).  The moment is exact
in the geometry (no small-angle approximation); only the line's own weight, drag and
dynamics are left out.  For a catenary mooring (VolturnUS-S) the line is an *equivalent*
taut line along the fairlead-anchor chord whose EA reproduces the measured moment per metre
(see :attr:`CableLines.axial_stiffness`).

**Tension cap (decision).**  ``cable_tension_max`` is a slipping winch brake: while the
elastic tension would exceed it, the brake pays out just enough line to hold T_max (the
platform feels T_max) and takes it back as soon as the load drops; the slipped length is not
remembered.  A line at the cap or slack (T = 0) is what the simulator's recorded tension
range shows.

Linearised at rest (for line i; ``g_i = z_f r_a cos a_i - r_f z_a cos a_i`` is l_0 times the
moment per newton of tension, ``g_i / l_0``)::

    dM/dDeltaL_i = -EA g_i / L_0^2                                       (moment per metre)
    k_i = -dM_i/dphi = (EA / L_0) (g_i / l_0)^2                          (elastic)
          + T_0 ((r_f r_a cos^2 a_i + z_f z_a) / l_0 - g_i^2 / l_0^3)     (pretension)

so every cable's moment per metre is ``cos a_i`` times that of a cable at azimuth 0,
``-EA (z_f r_a - r_f z_a) / L_0^2``: the form the law's allocation assumes
(actuators.cable_moment_per_length).  The lines' passive stiffness ``k_lines = sum_i k_i`` is
part of every controller's plant; whether platform.pitch_stiffness already holds it is
platform.pitch_stiffness_includes_lines (:func:`total_pitch_stiffness`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping

from ..errors import ParameterError
from .frame import pitch_centre_height


def line_geometry(fairlead_radius, fairlead_height, anchor_radius, anchor_height, cos_azimuth, sin_azimuth,
                  cos_pitch, sin_pitch, surge):
    """(l [m], r_z d_x - r_x d_z [m^2], d_x [m]) of one line at the platform pitch phi given by
    ``cos_pitch``, ``sin_pitch`` and surge ``surge`` [m] (eq:line; heights from the pitch centre): the
    fairlead-anchor distance and what, divided by l and times T, gives the pitch moment and surge force."""
    bx = fairlead_radius * cos_azimuth
    rx = bx * cos_pitch + fairlead_height * sin_pitch
    rz = -bx * sin_pitch + fairlead_height * cos_pitch
    dx = anchor_radius * cos_azimuth - rx - surge
    dy = (anchor_radius - fairlead_radius) * sin_azimuth
    dz = anchor_height - rz
    return math.sqrt(dx * dx + dy * dy + dz * dz), rz * dx - rx * dz, dx


def line_tension(axial_stiffness, unstretched_length, tension_max, length):
    """T = min(max(EA (l - L) / L, 0), T_max) [N] (eq:line: slack lines do not push; the brake slips at T_max)."""
    tension = axial_stiffness * (length / unstretched_length - 1.0)
    if tension < 0.0:
        return 0.0
    if tension > tension_max:
        return tension_max
    return tension


def line_load(fairlead_radius, fairlead_height, anchor_radius, anchor_height, axial_stiffness,
              unstretched_length, tension_max, cos_azimuth, sin_azimuth, cos_pitch, sin_pitch, surge):
    """(T [N], pitch moment M [N m], surge force f_x [N]) of one line at the platform pitch phi given by
    ``cos_pitch``, ``sin_pitch`` and surge ``surge`` [m] (eq:line in the module docstring; heights from
    the pitch centre).

    Plain ``math`` only: :mod:`discon_py.plant.line_loads` compiles line_geometry and line_tension with Numba."""
    length, arm, dx = line_geometry(fairlead_radius, fairlead_height, anchor_radius, anchor_height, cos_azimuth,
                                    sin_azimuth, cos_pitch, sin_pitch, surge)
    tension = line_tension(axial_stiffness, unstretched_length, tension_max, length)
    per_length = tension / length
    return tension, per_length * arm, per_length * dx


def cos_sin(angle):
    """(cos, sin) of ``angle`` [rad]: their Taylor series to the 14th / 13th power for |angle| <= 0.5 rad
    (truncation below 3e-17, so to rounding), ``math.cos`` / ``math.sin`` beyond; a few multiplications
    instead of two library calls for the plant's per-step line geometry."""
    if abs(angle) > 0.5:
        return math.cos(angle), math.sin(angle)
    a2 = angle * angle
    c = 1.0 + a2 * (-1.0 / 2 + a2 * (1.0 / 24 + a2 * (-1.0 / 720 + a2 * (1.0 / 40320 + a2 * (
        -1.0 / 3628800 + a2 * (1.0 / 479001600 + a2 * (-1.0 / 87178291200)))))))
    s = angle * (1.0 + a2 * (-1.0 / 6 + a2 * (1.0 / 120 + a2 * (-1.0 / 5040 + a2 * (1.0 / 362880 + a2 * (
        -1.0 / 39916800 + a2 * (1.0 / 6227020800)))))))
    return c, s


def cable_azimuths(values: Mapping[str, Any]) -> tuple[float, ...]:
    n = int(values["cable_count"])
    return tuple(float(values["cable_first_azimuth"]) + 2.0 * math.pi * i / n for i in range(n))


@dataclass(frozen=True)
class CableLines:
    """The cable lines of eq:line (module docstring) for one parameter set."""

    azimuths: tuple[float, ...]  # a_i [rad]
    fairlead_radius: float  # r_f [m]
    fairlead_height: float  # z_f [m], from the pitch centre
    anchor_radius: float  # r_a [m]
    anchor_height: float  # z_a [m], from the pitch centre (negative: below it)
    axial_stiffness: float  # EA [N] (declared, or derived from cable_moment_per_length)
    axial_stiffness_derived: bool
    pretension: float  # T_0 [N]
    tension_max: float  # T_max [N]
    length_min: float  # DeltaL range of the winch [m]
    length_max: float
    declared_moment_per_length: float  # actuators.cable_moment_per_length [N m/m]

    # ---------------------------------------------------------------- construction
    @classmethod
    def from_values(cls, values: Mapping[str, Any], source: str = "<values>") -> "CableLines":
        """Build (and check) the lines; a :class:`ParameterError` names ``source`` and the key."""
        z_rc = pitch_centre_height(values)
        r_f = float(values["cable_fairlead_radius"])
        z_f = float(values["cable_fairlead_height"]) - z_rc
        r_a = float(values["cable_anchor_radius"])
        z_a = -float(values["cable_anchor_depth"]) - z_rc
        t0 = float(values["cable_pretension"])
        t_max = float(values["cable_tension_max"])
        c = float(values["cable_moment_per_length"])
        if not t_max > t0:
            raise ParameterError(source, "actuators.cable_tension_max",
                                 f"a tension above actuators.cable_pretension ({t0:g} N)", t_max)
        l0 = math.hypot(r_a - r_f, z_a - z_f)
        if not l0 > 1.0:
            raise ParameterError(source, "actuators.cable_anchor_radius",
                                 "an anchor at least 1 m from the fairlead (actuators.cable_anchor_radius, "
                                 "cable_anchor_depth against cable_fairlead_radius, cable_fairlead_height)",
                                 values["cable_anchor_radius"])
        g0 = z_f * r_a - r_f * z_a
        ea = values.get("cable_axial_stiffness")
        derived = ea is None
        if derived:
            # c = -EA g0 / L0^2 with L0 = l0 EA / (EA + T0):  (EA + T0)^2 / EA = K = -c l0^2 / g0
            big_k = -c * l0 * l0 / g0 if g0 != 0.0 else -1.0
            least = 4.0 * t0 * abs(g0) / (l0 * l0)
            if not big_k >= 4.0 * t0:
                sign = "negative" if g0 > 0.0 else "positive"
                raise ParameterError(
                    source, "actuators.cable_moment_per_length",
                    f"a {sign} value of magnitude >= {least:.4g} N m/m for the line model to derive "
                    f"actuators.cable_axial_stiffness from (with this geometry a line of pretension {t0:g} N gives at "
                    f"least that), or declare actuators.cable_axial_stiffness", c)
            ea = 0.5 * ((big_k - 2.0 * t0) + math.sqrt(big_k * (big_k - 4.0 * t0)))
        return cls(cable_azimuths(values), r_f, z_f, r_a, z_a, float(ea), derived, t0, t_max,
                   float(values["cable_length_min"]), float(values["cable_length_max"]), c)

    # ---------------------------------------------------------------- geometry at rest
    @property
    def count(self) -> int:
        return len(self.azimuths)

    @property
    def rest_length(self) -> float:
        """l_0: fairlead-anchor distance at rest [m]."""
        return math.hypot(self.anchor_radius - self.fairlead_radius, self.anchor_height - self.fairlead_height)

    @property
    def unstretched_length(self) -> float:
        """L_0 = l_0 EA / (EA + T_0) [m]."""
        ea = self.axial_stiffness
        return self.rest_length * ea / (ea + self.pretension)

    @property
    def lever(self) -> float:
        """g_0 / l_0: pitch moment per newton of tension of a line at azimuth 0, at rest [m]."""
        return (self.fairlead_height * self.anchor_radius - self.fairlead_radius * self.anchor_height) / self.rest_length

    @property
    def tension_per_length(self) -> float:
        """-dT/dDeltaL at rest = EA l_0 / L_0^2 [N/m] (shortening by 1 m adds this tension)."""
        return self.axial_stiffness * self.rest_length / self.unstretched_length ** 2

    @property
    def moment_per_length(self) -> float:
        """dM/dDeltaL of a cable at azimuth 0, at rest: -EA g_0 / L_0^2 [N m/m] (the model's
        cable_moment_per_length)."""
        return -self.tension_per_length * self.lever

    @property
    def pitch_stiffness(self) -> float:
        """k_lines = -dM/dphi summed over the lines at rest [N m/rad] (module docstring)."""
        l0 = self.rest_length
        ea_l = self.axial_stiffness / self.unstretched_length
        g0 = self.fairlead_height * self.anchor_radius - self.fairlead_radius * self.anchor_height
        zz = self.fairlead_height * self.anchor_height
        k = 0.0
        for a in self.azimuths:
            c2 = math.cos(a) ** 2
            k += ea_l * g0 * g0 * c2 / (l0 * l0)
            k += self.pretension * ((self.fairlead_radius * self.anchor_radius * c2 + zz) / l0
                                    - g0 * g0 * c2 / l0 ** 3)
        return k

    # ---------------------------------------------------------------- the nonlinear line model
    def load(self, i: int, pitch: float, surge: float = 0.0, delta_length: float = 0.0) -> tuple[float, float, float]:
        """(T, M, f_x) of line ``i`` (eq:line)."""
        a = self.azimuths[i]
        return line_load(self.fairlead_radius, self.fairlead_height, self.anchor_radius, self.anchor_height,
                         self.axial_stiffness, self.unstretched_length + delta_length, self.tension_max,
                         math.cos(a), math.sin(a), math.cos(pitch), math.sin(pitch), surge)

    def pitch_moment(self, pitch: float, delta_lengths=None, surge: float = 0.0) -> float:
        """sum_i M_i [N m] at ``pitch`` with the length changes ``delta_lengths`` (default 0)."""
        return sum(self.load(i, pitch, surge, 0.0 if delta_lengths is None else float(delta_lengths[i]))[1]
                   for i in range(self.count))

    @property
    def rest_moment(self) -> float:
        """sum_i M_i at rest (0 for two or more equally spaced lines)."""
        return self.pitch_moment(0.0)

    def stiffness_at(self, pitch: float, step: float = 1e-6) -> float:
        """-d(sum M_i)/dphi at ``pitch`` with DeltaL = 0 (central difference) [N m/rad]."""
        return -(self.pitch_moment(pitch + step) - self.pitch_moment(pitch - step)) / (2.0 * step)

    def moment_per_length_at(self, i: int, pitch: float, step: float = 1e-4) -> float:
        """dM/dDeltaL_i at ``pitch`` (central difference) [N m/m]."""
        return (self.load(i, pitch, 0.0, step)[1] - self.load(i, pitch, 0.0, -step)[1]) / (2.0 * step)

    # ---------------------------------------------------------------- authority
    def length_range(self) -> tuple[float, float]:
        """The DeltaL a line can take at rest without going slack or slipping, within the winch's
        [cable_length_min, cable_length_max]: slack at ``l_0 - L_0`` (lengthening), T_max at
        ``l_0 EA / (EA + T_max) - L_0`` (shortening)."""
        l0, ea, L0 = self.rest_length, self.axial_stiffness, self.unstretched_length
        slack = l0 - L0
        slip = l0 * ea / (ea + self.tension_max) - L0
        return max(self.length_min, slip), min(self.length_max, slack)

    def moment_authority(self) -> float:
        """The largest pitch moment (either sign) the lines deliver at rest, to first order, with every
        DeltaL_i within :meth:`length_range` (the winch's length limits and the tension range [0, T_max]
        together): ``min over the sign of sum_i |dM/dDeltaL_i| x (the limit on the side that helps)``
        [N m].  The law's least-norm allocation reaches it with its per-cable length clamps (the
        cables nearest the wind axis saturate first); beyond it a command only winds up."""
        lo, hi = self.length_range()
        plus = minus = 0.0
        for a in self.azimuths:
            g = self.moment_per_length * math.cos(a)
            plus += max(g * hi, g * lo)
            minus += min(g * hi, g * lo)
        return min(plus, -minus)


# -------------------------------------------------------------------- platform stiffness
def total_pitch_stiffness(values: Mapping[str, Any]) -> float:
    """k_t of eq:ptfm at DeltaL = 0 and rest, hydrostatic + the lines' [N m/rad]: platform.pitch_stiffness
    itself when platform.pitch_stiffness_includes_lines, else pitch_stiffness + k_lines."""
    k = float(values["pitch_stiffness"])
    if values.get("pitch_stiffness_includes_lines", True):
        return k
    return k + CableLines.from_values(values).pitch_stiffness


def hydrostatic_pitch_stiffness(values: Mapping[str, Any]) -> float:
    """The restoring the plant applies besides the line model: k_t - k_lines [N m/rad]."""
    k = float(values["pitch_stiffness"])
    if values.get("pitch_stiffness_includes_lines", True):
        return k - CableLines.from_values(values).pitch_stiffness
    return k


# -------------------------------------------------------------------- checks at load
def check(values: Mapping[str, Any], source: str) -> None:
    """The parameter-file checks of the line model (called by
    :func:`discon_py.params.parameter_file.from_dict`)."""
    lines = CableLines.from_values(values, source)
    if values.get("pitch_stiffness_includes_lines", True):
        k_lines = lines.pitch_stiffness
        if not float(values["pitch_stiffness"]) > k_lines:
            raise ParameterError(
                source, "platform.pitch_stiffness",
                f"a value above the cable lines' own pitch stiffness {k_lines:.4g} N m/rad (with "
                f"platform.pitch_stiffness_includes_lines true it holds them; the rest is hydrostatic and must be "
                f"positive), or platform.pitch_stiffness_includes_lines false", values["pitch_stiffness"])
