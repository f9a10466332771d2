"""The single declaration of every discon_py parameter.

Each :class:`Parameter` states its YAML location, type, SI unit, admissible
range, default and a one-line description.  Everything else derives from this
table:

* :mod:`discon_py.params.parameter_file` validates YAML files against it and fills
  defaults;
* :mod:`discon_py.params.record` packs the parameters the per-step law reads into one
  float64 record and exposes their offsets as the ``P`` enumeration;
* ``discon-py docs`` writes ``docs/parameters.md`` from it (a test keeps the
  committed reference up to date).

Units are SI with angles in radians; the paper's symbols are spelled out in
the names (``kc_pitch`` is k_c,beta, ``omega_pi`` is omega_pi).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from ..plant.layout import ACTUATOR_CAPACITY

REQUIRED = object()  # marker: the file must give this key

#: capacity of every gain-schedule array packed into the record
SCHEDULE_CAPACITY = 128
# capacity of per-actuator arrays (ballast columns, cables): ACTUATOR_CAPACITY, imported above from the
# plant's layout (one state per cable there, one gain per cable here)
#: most notch filters in one chain (generator speed, platform rate)
NOTCH_CAPACITY = 4


@dataclass(frozen=True)
class Parameter:
    section: str
    field: str
    kind: str  # float | int | bool | enum | str | path | array
    unit: str
    description: str
    default: Any = REQUIRED
    minimum: float | None = None
    maximum: float | None = None
    exclusive_minimum: bool = False
    choices: tuple = ()
    capacity: int = 0  # arrays only
    increasing: bool = False  # arrays only: strictly increasing
    same_length_as: str | None = None  # arrays only: key of a sibling array
    packed: bool = True  # read by the per-step law
    name_: str | None = None  # identifier when it differs from `field`
    nullable: bool = False  # None allowed (means "derive it")

    @property
    def key(self) -> str:
        return f"{self.section}.{self.field}"

    @property
    def name(self) -> str:
        return self.name_ or self.field

    @property
    def size(self) -> int:
        """Slots taken in the packed record."""
        return 1 + self.capacity if self.kind == "array" else 1

    def range_text(self) -> str:
        if self.kind == "enum":
            return " | ".join(self.choices)
        if self.kind in ("bool", "str", "path"):
            return ""
        lo = "-inf" if self.minimum is None else f"{self.minimum:g}"
        hi = "inf" if self.maximum is None else f"{self.maximum:g}"
        left = "(" if (self.exclusive_minimum or self.minimum is None) else "["
        text = f"{left}{lo}, {hi}]" if self.maximum is not None else f"{left}{lo}, inf)"
        if self.kind == "array":
            text += f", at most {self.capacity} values"
            if self.increasing:
                text += ", strictly increasing"
            if self.same_length_as:
                text += f", as many as {self.same_length_as}"
        return text


def _p(section, fld, kind, unit, description, default=REQUIRED, **kw):
    return Parameter(section, fld, kind, unit, description, default, **kw)


def _pos(section, fld, unit, description, default=REQUIRED, maximum=None, **kw):
    """A strictly positive float."""
    return _p(section, fld, "float", unit, description, default, minimum=0.0,
              exclusive_minimum=True, maximum=maximum, **kw)


def _nonneg(section, fld, unit, description, default=REQUIRED, maximum=None, **kw):
    return _p(section, fld, "float", unit, description, default, minimum=0.0,
              maximum=maximum, **kw)


_S = SCHEDULE_CAPACITY
#: physical ranges (issue 30): the shipped files and ROSCO's examples are orders of magnitude inside them
#: (feather limits 1.57 rad; |pitch gains| <= 47 s; torque gains <= 4e7 N m s/rad); a value beyond one is a
#: typing error or an attack (PC_MaxPit 1e-320 held the pitch at 0; Fl_Kp 1e38 overflowed float32)
PITCH_MAX_MIN = 0.0873  # rad (5 deg)
PITCH_GAIN_MAX = 1.0e4  # s (or - for k_i): pitch per generator speed
TORQUE_GAIN_MAX = 1.0e12  # N m s/rad, N m s^2/rad^2
_A = ACTUATOR_CAPACITY
PI = 3.141592653589793

PARAMETERS: tuple[Parameter, ...] = (
    # ---------------------------------------------------------------- turbine
    _p("turbine", "name", "str", "-", "turbine name used in reports", packed=False),
    _pos("turbine", "rotor_radius", "m", "rotor radius R", maximum=300.0),
    _pos("turbine", "hub_height", "m", "hub height above still water level", maximum=400.0),
    _p("turbine", "gearbox_ratio", "float", "-", "gearbox ratio N_g (1 for direct drive)",
       minimum=1.0, maximum=500.0),
    _pos("turbine", "rotor_inertia", "kg m^2", "rotor inertia about the low-speed shaft"),
    _nonneg("turbine", "generator_inertia", "kg m^2", "generator inertia on the high-speed shaft"),
    _p("turbine", "generator_efficiency", "float", "-", "generator efficiency (electrical / mechanical power)",
       1.0, minimum=0.5, maximum=1.0),
    _pos("turbine", "rated_rotor_speed", "rad/s", "rated rotor speed", maximum=10.0),
    _nonneg("turbine", "min_rotor_speed", "rad/s", "minimum rotor speed in region 1.5", 0.0, maximum=10.0),
    _pos("turbine", "rated_generator_torque", "N m", "rated generator torque tau_g,rated on the high-speed shaft"),
    _pos("turbine", "rated_power", "W", "rated electrical power"),
    _pos("turbine", "rated_wind_speed", "m/s", "rated wind speed", maximum=30.0),
    _pos("turbine", "cut_in_wind_speed", "m/s", "cut-in wind speed", maximum=30.0),
    _pos("turbine", "cut_out_wind_speed", "m/s", "cut-out wind speed", maximum=60.0),
    _pos("turbine", "air_density", "kg/m^3", "density of the air (or, for a marine turbine, the water)", 1.225,
         maximum=1100.0),
    _p("turbine", "shaft_tilt", "float", "rad",
       "tau: the rotor shaft's tilt, positive raising the rotor (OpenFAST's -ShftTilt): the thrust acts along the "
       "shaft, F_a cos tau downwind and F_a sin tau down at the rotor (simulator)", 0.0, minimum=-0.5, maximum=0.5,
       packed=False),
    _p("turbine", "rotor_overhang", "float", "m",
       "o: horizontal distance of the rotor apex upwind of the tower axis (OpenFAST's -OverHang cos ShftTilt); with "
       "shaft_tilt the thrust's moment about a point Delta z below the hub is F_a (Delta z cos tau - o sin tau) "
       "(simulator)", 0.0, minimum=-100.0, maximum=100.0, packed=False),
    _p("turbine", "performance_table", "path", "-",
       "rotor performance table (ROSCO Cp_Ct_Cq text format), relative to the parameter file", packed=False),
    # --------------------------------------------------------------- platform
    _pos("platform", "pitch_inertia", "kg m^2", "J_t: total pitch inertia incl. added mass (eq:ptfm)"),
    _nonneg("platform", "pitch_damping", "N m s/rad", "D_t: linear pitch damping, aerodynamics excluded (eq:ptfm)"),
    _pos("platform", "pitch_stiffness", "N m/rad",
         "k_t: linear pitch restoring of eq:ptfm at rest; with pitch_stiffness_includes_lines true the total "
         "(hydrostatic and the cable lines' at DeltaL = 0), else the hydrostatic part only"),
    _p("platform", "pitch_stiffness_includes_lines", "bool", "-",
       "true: platform.pitch_stiffness already holds the passive pitch stiffness of the cable line model "
       "(actuators.cable_*, at rest and DeltaL = 0; e.g. an OpenFAST or RAFT k_t with the mooring), and the "
       "simulator applies pitch_stiffness minus that as hydrostatic restoring beside the nonlinear lines (it must "
       "stay positive); false: pitch_stiffness is the hydrostatic part and the lines add theirs (tuning and "
       "simulator use k_t = hydrostatic + lines either way)", True, packed=False),
    _pos("platform", "thrust_lever", "m", "h_t: height of the rotor above the pitch centre (eq:ptfm)", maximum=500.0),
    _nonneg("platform", "pitch_quadratic_damping", "N m s^2/rad^2",
            "quadratic pitch damping used by the simulator", 0.0, packed=False),
    _p("platform", "tower_base_height", "float", "m", "tower base height above still water level",
       10.0, minimum=-200.0, maximum=200.0, packed=False),
    _nonneg("platform", "rna_mass", "kg", "rotor-nacelle assembly mass (tower-base moment)", 0.0, packed=False),
    _nonneg("platform", "tower_mass", "kg", "tower mass (tower-base moment)", 0.0, packed=False),
    _p("platform", "rna_weight_moment", "float", "N m",
       "static pitch moment of the rotor-nacelle assembly's weight about the tower axis (overhang; negative when "
       "its centre of mass is upwind), on the platform and the tower base (simulator)", 0.0,
       minimum=-1e12, maximum=1e12, packed=False),
    _nonneg("platform", "shear_moment_radius", "m",
            "r_s: the rotor's tilt moment per vertical shear is (dF_a/dv) r_s^2, dF_a/dv the thrust's slope in the "
            "wind at the rotor speed and pitch held (simulator; R / 2 for a thrust sensitivity spread evenly over the "
            "disc's area, more if it grows towards the tips, less if it falls); 0: no tilt moment from shear", 0.0, maximum=1000.0,
            packed=False),
    _p("platform", "rotor_tilt_moment", "float", "N m",
       "M_0: the rotor's tilt moment in a wind without shear (simulator): its weight about the shaft tip "
       "(precone, prebend) and the tilted rotor's skewed inflow, positive tilting downwind; on the platform and "
       "the tower base", 0.0, minimum=-1e12, maximum=1e12, packed=False),
    _p("platform", "tower_centre_height", "float", "m",
       "height above still water of the tower's centre of mass (tower-base moment, simulator); null: a uniform tower "
       "from tower_base_height to the hub", None, minimum=-200.0, maximum=400.0, nullable=True, packed=False),
    _p("platform", "tower_second_moment", "float", "kg m^2",
       "the tower's second moment of mass about its base, int mu (z - z_b)^2 dz (tower-base moment, simulator); "
       "null: a uniform tower", None, minimum=0.0, nullable=True, packed=False),
    _p("platform", "pitch_moment_offset", "float", "N m",
       "a static pitch moment on the platform alone besides the RNA's weight (simulator): what the plant's surge-"
       "pitch model misses of the model's static balance (heave, the mooring's vertical pull), fitted; 0: none",
       0.0, minimum=-1e12, maximum=1e12, packed=False),
    _nonneg("platform", "surge_mass", "kg",
            "surge inertia incl. added mass (simulator); 0: surge is not modelled (eq:ptfm alone)", 0.0, packed=False),
    _p("platform", "surge_pitch_mass", "float", "kg m",
       "surge-pitch coupling of the mass matrix about the pitch centre, incl. added mass (simulator)", 0.0,
       minimum=-1e14, maximum=1e14, packed=False),
    _nonneg("platform", "surge_stiffness", "N/m", "linear surge restoring k1 (mooring; simulator)", 0.0,
            packed=False),
    _nonneg("platform", "surge_cubic_stiffness", "N/m^3", "cubic surge restoring k3: F = -(k1 x + k3 x^3) (simulator)",
            0.0, packed=False),
    _p("platform", "surge_pitch_stiffness", "float", "N/rad",
       "surge-pitch coupling of the restoring about the pitch centre (mooring; simulator)", 0.0,
       minimum=-1e12, maximum=1e12, packed=False),
    _nonneg("platform", "surge_damping", "N s/m", "linear surge damping (simulator)", 0.0, packed=False),
    _nonneg("platform", "surge_quadratic_damping", "N s^2/m^2", "quadratic surge damping (simulator)", 0.0,
            packed=False),
    _nonneg("platform", "tower_modal_mass", "kg",
            "modal mass of the tower's first fore-aft mode (tower-top deflection coordinate; simulator); "
            "0: rigid tower", 0.0, packed=False),
    _nonneg("platform", "tower_participation_mass", "kg",
            "mass coupling of that mode to the rigid-body motion, m_top + int mu psi dz (simulator); 0: the modal mass",
            0.0, packed=False),
    _nonneg("platform", "tower_participation_moment", "kg m",
            "first moment of that coupling about the pitch centre, the pitch-tower entry of the mass matrix: "
            "int mu psi (z - z_rc) dz and the RNA's (simulator); 0: tower_participation_mass x thrust_lever "
            "(all of it at the hub)", 0.0, maximum=1e12, packed=False),
    _nonneg("platform", "tower_frequency", "rad/s",
            "fixed-base natural frequency of that mode, gravity included (simulator)", 0.0, maximum=100.0,
            packed=False),
    _nonneg("platform", "tower_damping_ratio", "-", "structural damping ratio of that mode (simulator)", 0.01,
            maximum=1.0, packed=False),
    _nonneg("platform", "tower_drag_area", "m^2",
            "the tower's drag area int C_d D (z / z_hub)^(2 alpha) dz (alpha the wind shear exponent): tower drag "
            "0.5 rho A w|w| on the platform and the tower base (simulator; discon_py.plant.tower_mode.tower_drag); 0: none",
            0.0, maximum=1e4, packed=False),
    _p("platform", "tower_drag_height", "float", "m",
       "height above still water of the centre of pressure of that drag (simulator)", 0.0, minimum=-200.0,
       maximum=400.0, packed=False),
    _nonneg("platform", "wave_height", "m",
            "significant wave height Hs of the simulator's JONSWAP sea state (first-order excitation of surge and "
            "pitch, waves travelling downwind; discon_py.plant.waves); 0: still water", 0.0, maximum=30.0, packed=False),
    _pos("platform", "wave_peak_period", "s", "peak spectral period Tp of that sea state (simulator)", 10.0,
         maximum=40.0, packed=False),
    _nonneg("platform", "wave_peak_shape", "-",
            "JONSWAP peak-shape factor gamma (simulator); 0: the IEC 61400-3 value from Hs and Tp", 0.0,
            maximum=10.0, packed=False),
    _p("platform", "wave_excitation_file", "path", "-",
       "WAMIT .3 file of the first-order wave excitation per unit amplitude (heading 0 deg, modes 1 and 5, moments "
       "about still-water level), relative to the parameter file; needed with wave_height > 0 (simulator)", None,
       nullable=True, packed=False),
    _pos("platform", "wave_length_scale", "m", "WAMIT length scale ULEN of that file (simulator)", 1.0,
         packed=False),
    _pos("platform", "water_density", "kg/m^3", "sea water density of the wave excitation (simulator)", 1025.0,
         maximum=1100.0, packed=False),
    # -------------------------------------------------------------- actuators
    _p("actuators", "pitch_min", "float", "rad", "minimum (fine) blade pitch", 0.0, minimum=-0.35, maximum=1.0),
    _p("actuators", "pitch_max", "float", "rad", "maximum blade pitch (feather); at least 5 deg (a smaller limit holds "
       "the blades near fine pitch and cannot shed the rotor's power)", 1.5708, minimum=PITCH_MAX_MIN, maximum=1.6),
    _p("actuators", "pitch_floor", "float", "rad",
       "lowest physical blade pitch (ROSCO PC_MinPit): bounds the wind speed estimator's pitch input and the "
       "output of the pitch actuator model; null = pitch_min (the law reads the derived pitch_floor_value)", None,
       minimum=-0.35, maximum=1.0, nullable=True, packed=False),
    _pos("actuators", "pitch_rate_max", "rad/s", "blade pitch rate limit", maximum=5.0),
    _pos("actuators", "pitch_actuator_frequency", "rad/s", "pitch actuator natural frequency (simulator)",
         10.0, packed=False),
    _pos("actuators", "pitch_actuator_damping", "-", "pitch actuator damping ratio (simulator)", 0.7,
         maximum=5.0, packed=False),
    _p("actuators", "torque_max_ratio", "float", "-", "tau_g,max / tau_g,rated: generator torque saturation",
       1.2, minimum=1.0, maximum=3.0),
    _nonneg("actuators", "torque_min", "N m", "minimum generator torque", 0.0),
    _pos("actuators", "torque_rate_max", "N m/s", "generator torque rate limit"),
    _pos("actuators", "torque_time_constant", "s", "generator torque lag (simulator)", 0.05, packed=False),
    _p("actuators", "ballast_columns", "int", "-", "number of ballast columns (equally spaced in azimuth)",
       3, minimum=1, maximum=_A),
    _pos("actuators", "ballast_column_radius", "m", "column centre distance from the platform axis", 50.0),
    _p("actuators", "ballast_first_azimuth", "float", "rad",
       "azimuth of column 1, 0 = downwind, counter-clockwise seen from above", 0.0, minimum=-PI, maximum=PI),
    _nonneg("actuators", "ballast_moment_max", "N m", "largest restoring moment the law asks of the ballast "
            "(its command limit; the simulator's water limit is ballast_water_max)", 0.0),
    _nonneg("actuators", "ballast_moment_rate_max", "N m/s", "ballast moment rate limit of the law's command "
            "(the simulator's pump limit is ballast_pump_rate_max)", 0.0),
    _pos("actuators", "ballast_time_constant", "s", "ballast actuator lag (simulator)", 60.0, packed=False),
    _nonneg("actuators", "ballast_water_max", "kg",
            "water the ballast can move (simulator: the largest |m_b| of M_b = g l_b m_b, l_b the columns' "
            "ballast lever, see discon_py.plant.actuators); null = ballast_moment_max / (g l_b)", None,
            nullable=True, packed=False),
    _nonneg("actuators", "ballast_pump_rate_max", "kg/s",
            "pump rate limit |dm_b/dt| of the water moved (simulator); null = ballast_moment_rate_max / (g l_b)",
            None, nullable=True, packed=False),
    _p("actuators", "cable_count", "int", "-", "number of controlled cables (equally spaced in azimuth)",
       3, minimum=1, maximum=_A),
    _p("actuators", "cable_first_azimuth", "float", "rad",
       "azimuth of cable 1, 0 = downwind, counter-clockwise seen from above", 0.0, minimum=-PI, maximum=PI),
    _p("actuators", "cable_moment_per_length", "float", "N m/m",
       "platform pitch moment per metre of length change DeltaL (lengthening > 0) of a cable at azimuth 0; "
       "a cable at azimuth a contributes cos(a) times this; negative where lengthening a downwind line "
       "pitches the platform upwind (a catenary mooring); the law's allocation model, which should be the "
       "simulator's line model at rest, -EA (z_f r_a - r_f z_a) / L_0^2 (discon_py.plant.mooring)",
       1.0e8, minimum=-1.0e12, maximum=1.0e12),
    _p("actuators", "cable_length_min", "float", "m", "smallest cable length change DeltaL", -1.0,
       minimum=-100.0, maximum=0.0),
    _p("actuators", "cable_length_max", "float", "m", "largest cable length change DeltaL", 1.0,
       minimum=0.0, maximum=100.0),
    _nonneg("actuators", "cable_length_rate_max", "m/s", "cable length rate limit |DeltaLdot|", 0.5),
    _pos("actuators", "cable_time_constant", "s", "cable actuator lag (simulator); the paper asks < 15 s",
         1.0, maximum=15.0, packed=False),
    _pos("actuators", "cable_fairlead_radius", "m", "line model: fairlead distance from the platform axis",
         58.0, maximum=1000.0, packed=False),
    _p("actuators", "cable_fairlead_height", "float", "m", "line model: fairlead height above still water "
       "(negative below)", -14.0, minimum=-500.0, maximum=200.0, packed=False),
    _pos("actuators", "cable_anchor_radius", "m", "line model: anchor distance from the platform axis (at rest)",
         837.6, maximum=10000.0, packed=False),
    _pos("actuators", "cable_anchor_depth", "m", "line model: anchor depth below still water", 200.0,
         maximum=5000.0, packed=False),
    _pos("actuators", "cable_axial_stiffness", "N",
         "line model: axial stiffness EA of each (straight, elastic) cable line; null = derived so that the "
         "model's moment per metre at rest equals cable_moment_per_length (an equivalent taut line, e.g. for "
         "a catenary)", 1.0e8, nullable=True, packed=False),
    _pos("actuators", "cable_pretension", "N", "line model: tension of each line at rest (DeltaL = 0), which "
         "fixes the unstretched length", 1.0e6, packed=False),
    _pos("actuators", "cable_tension_max", "N", "line model: largest line tension, held by a slipping winch "
         "brake beyond (the tension range is [0, this]: lines go slack, never push)", 1.0e7, packed=False),
    # ------------------------------------------------------ controller features
    _p("controller.features", "pitch_compensation", "bool", "-",
       "blade pitch parallel compensation beta_c = -kc_pitch phi_dot (eq:beta_c)", False),
    _p("controller.features", "torque_compensation", "bool", "-",
       "generator torque parallel compensation tau_g,c = -kc_torque phi_dot", False),
    _p("controller.features", "ballast_control", "bool", "-", "low-bandwidth ballast integrator", False),
    _p("controller.features", "cable_control", "bool", "-", "high-bandwidth cable PID", False),
    # ---------------------------------------------------------- speed filter
    _p("controller.speed_filter", "order", "int", "-", "generator speed low-pass order (1 or 2)", 1,
       minimum=1, maximum=2, name_="speed_filter_order"),
    _pos("controller.speed_filter", "frequency", "rad/s", "generator speed low-pass corner frequency",
         name_="speed_filter_frequency"),
    _pos("controller.speed_filter", "damping", "-", "second-order low-pass damping ratio", 0.7,
         maximum=5.0, name_="speed_filter_damping"),
    _p("controller.speed_filter", "notch", "bool", "-", "apply a notch after the low-pass", False,
       name_="notch_enabled"),
    _pos("controller.speed_filter", "notch_frequency", "rad/s", "notch centre frequency", 1.0),
    _nonneg("controller.speed_filter", "notch_beta_num", "-", "notch numerator damping", 0.0, maximum=5.0),
    _pos("controller.speed_filter", "notch_beta_den", "-", "notch denominator damping", 0.25, maximum=5.0),
    _p("controller.speed_filter", "extra_notch_frequencies", "array", "rad/s",
       "further notches on generator speed after the first (ROSCO F_GenSpdNotch_N > 1): centre frequencies",
       [], capacity=NOTCH_CAPACITY - 1, minimum=0.0, exclusive_minimum=True, name_="speed_notch_frequency"),
    _p("controller.speed_filter", "extra_notch_beta_num", "array", "-", "numerator damping of each further notch",
       [], capacity=NOTCH_CAPACITY - 1, minimum=0.0, maximum=5.0,
       same_length_as="controller.speed_filter.extra_notch_frequencies", name_="speed_notch_beta_num"),
    _p("controller.speed_filter", "extra_notch_beta_den", "array", "-", "denominator damping of each further notch",
       [], capacity=NOTCH_CAPACITY - 1, minimum=0.0, exclusive_minimum=True, maximum=5.0,
       same_length_as="controller.speed_filter.extra_notch_frequencies", name_="speed_notch_beta_den"),
    # ---------------------------------------------------- platform pitch rate
    _p("controller.platform_rate", "source", "enum", "-",
       "signal the platform pitch rate phi_dot is taken from",
       "platform_motion", choices=("platform_motion", "nacelle_acceleration", "tower_top_acceleration"),
       name_="platform_rate_source"),
    _nonneg("controller.platform_rate", "highpass_frequency", "rad/s",
            "high-pass corner removing drift (0 = off)", 0.0, name_="platform_rate_hpf_frequency"),
    _nonneg("controller.platform_rate", "lowpass_frequency", "rad/s",
            "second-order low-pass natural frequency (0 = off)", 0.0, name_="platform_rate_lpf_frequency"),
    _pos("controller.platform_rate", "lowpass_damping", "-", "second-order low-pass damping ratio", 1.0,
         maximum=5.0, name_="platform_rate_lpf_damping"),
    _p("controller.platform_rate", "integration", "enum", "-",
       "integration of an acceleration source: trapezoidal, or backward Euler without integrating the "
       "first sample (as ROSCO's Fl_Mode integrator, whose first input is zero)",
       "trapezoidal", choices=("trapezoidal", "backward_euler"), name_="platform_rate_integration"),
    _p("controller.platform_rate", "notch_frequencies", "array", "rad/s",
       "notch filters on the platform-rate signal after its low- and high-pass (ROSCO F_TwrTopNotch): "
       "centre frequencies (none by default)", [], capacity=NOTCH_CAPACITY, minimum=0.0,
       exclusive_minimum=True, name_="rate_notch_frequency"),
    _p("controller.platform_rate", "notch_beta_num", "array", "-", "numerator damping of each platform-rate notch",
       [], capacity=NOTCH_CAPACITY, minimum=0.0, maximum=5.0,
       same_length_as="controller.platform_rate.notch_frequencies", name_="rate_notch_beta_num"),
    _p("controller.platform_rate", "notch_beta_den", "array", "-", "denominator damping of each platform-rate notch",
       [], capacity=NOTCH_CAPACITY, minimum=0.0, exclusive_minimum=True, maximum=5.0,
       same_length_as="controller.platform_rate.notch_frequencies", name_="rate_notch_beta_den"),
    # --------------------------------------------------------- gain schedule
    _p("controller.schedule", "pitch", "array", "rad",
       "steady blade pitch of each operating point: the schedule's breakpoints",
       capacity=_S, increasing=True, minimum=-0.35, maximum=1.6, name_="schedule_pitch"),
    _p("controller.schedule", "kp", "array", "s",
       "pitch PI proportional gain k_p per operating point (eq:pi_gains), on generator speed",
       capacity=_S, same_length_as="controller.schedule.pitch", minimum=-PITCH_GAIN_MAX, maximum=PITCH_GAIN_MAX),
    _p("controller.schedule", "ki", "array", "-",
       "pitch PI integral gain k_i per operating point (eq:pi_gains), on generator speed",
       capacity=_S, same_length_as="controller.schedule.pitch", minimum=-PITCH_GAIN_MAX, maximum=PITCH_GAIN_MAX),
    _p("controller.schedule", "kc_pitch", "array", "s",
       "blade pitch compensation gain k_c,beta = m_beta gamma_c,beta per operating point (rad per rad/s)",
       [0.0], capacity=_S, same_length_as="controller.schedule.pitch", minimum=-PITCH_GAIN_MAX,
       maximum=PITCH_GAIN_MAX),
    _p("controller.schedule", "kc_torque", "array", "N m s/rad",
       "generator torque compensation gain k_c,tau = m_tau gamma_c,tau per operating point",
       [0.0], capacity=_S, same_length_as="controller.schedule.pitch", minimum=-TORQUE_GAIN_MAX,
       maximum=TORQUE_GAIN_MAX),
    _nonneg("controller.schedule", "compensation_ramp_start", "m/s",
            "filtered estimated wind speed below which the blade pitch compensation gain k_c,beta is zero (below "
            "rated a pitch-up only costs energy; the torque compensation is not ramped); from there to "
            "compensation_ramp_end it rises on ROSCO's cubic ramp to its scheduled value (0 with "
            "compensation_ramp_end 0: no ramp, the gain applies at every wind speed)", 0.0, maximum=100.0),
    _nonneg("controller.schedule", "compensation_ramp_end", "m/s",
            "filtered estimated wind speed above which the pitch compensation gain has its full scheduled value "
            "(0 = no ramp)", 0.0, maximum=100.0),
    _nonneg("controller.schedule", "input_filter_frequency", "rad/s",
            "low-pass on the previous pitch command that indexes the schedule (0 = off)", 0.0,
            name_="schedule_filter_frequency"),
    _p("controller.schedule", "input_filter_order", "int", "-",
       "order of the schedule's input low-pass (ROSCO: 2, at F_LPFCornerFreq / 4, damping 0.7)", 1,
       minimum=1, maximum=2, name_="schedule_filter_order"),
    _pos("controller.schedule", "input_filter_damping", "-", "damping ratio of the second-order schedule input "
         "low-pass", 0.7, maximum=5.0, name_="schedule_filter_damping"),
    # ---------------------------------------------------------------- torque
    _pos("controller.torque", "k_omega2", "N m s^2/rad^2",
         "region-2 gain k in tau_g = k omega_g^2 (high-speed shaft)", maximum=TORQUE_GAIN_MAX),
    _p("controller.torque", "region3_mode", "enum", "-", "generator torque above rated",
       "constant_torque", choices=("constant_torque", "constant_power")),
    _nonneg("controller.torque", "region3_pitch_margin", "rad",
            "pitch above pitch_min at which region 3 (rated torque) is entered", 0.0174533, maximum=0.5),
    _nonneg("controller.torque", "region3_hysteresis", "rad",
            "region 3 is left when the pitch command falls this far below the entry threshold",
            0.0087266, maximum=0.5),
    _p("controller.torque", "region3_min_speed_ratio", "float", "-",
       "region 3 is left (and not entered) while the filtered generator speed is below this fraction of rated "
       "speed, whatever the pitch command: a slow rotor gets the region-2 torque (0 = pitch alone decides)",
       0.8, minimum=0.0, maximum=1.0),
    _p("controller.torque", "law", "enum", "-",
       "below-rated torque law: k omega^2 with the pitch-hysteresis region switch; k omega^2 with "
       "ROSCO's region 1.5 / 2.5 PI transitions and state machine (VS_ControlMode 1); or none "
       "(torque_min, VS_ControlMode 0)",
       "k_omega2", choices=("k_omega2", "k_omega2_pi_transitions", "none", "tsr_tracking"), name_="torque_law"),
    _p("controller.torque", "transition_kp", "float", "N m s/rad",
       "proportional gain of the torque PI on e = omega_ref - omega_f: the region 1.5 / 2.5 transitions, or "
       "the TSR tracking loop (negative; ROSCO VS_KP)",
       0.0, name_="torque_transition_kp", minimum=-TORQUE_GAIN_MAX, maximum=TORQUE_GAIN_MAX),
    _p("controller.torque", "transition_ki", "float", "N m/rad",
       "integral gain of the torque PI: region 1.5 / 2.5 transitions or TSR tracking (negative; ROSCO VS_KI)", 0.0,
       name_="torque_transition_ki", minimum=-TORQUE_GAIN_MAX, maximum=TORQUE_GAIN_MAX),
    _pos("controller.torque", "reference_speed", "rad/s",
         "generator speed the torque loop regulates to near rated (ROSCO VS_RefSpd): the TSR reference's upper "
         "limit and the region 2.5 reference; null = the rated generator speed (the pitch loop's)", None,
         nullable=True, packed=False, name_="torque_reference_speed"),
    _p("controller.torque", "tsr_reference", "enum", "-",
       "speed reference of torque_law tsr_tracking: tip-speed ratio x estimated wind (ROSCO VS_ControlMode 2), "
       "(P / eta k)^(1/3) from the measured power (3), or (tau / k)^(1/2) from the last torque command (4)",
       "wind_estimate", choices=("wind_estimate", "power", "torque")),
    _pos("controller.torque", "tsr_optimal", "-",
         "power-maximising tip-speed ratio lambda_opt of the TSR tracking reference (ROSCO VS_TSRopt)", 8.0,
         maximum=30.0),
    _nonneg("controller.torque", "tsr_reference_frequency", "rad/s",
            "corner of the first-order low-pass on the TSR tracking speed reference (ROSCO F_VSRefSpdCornerFreq; "
            "0 = off)", 0.2094),
    _p("controller.torque", "transition_torque_max_ratio", "float", "-",
       "upper limit of the region 2.5 torque PI as a multiple of tau_g,rated (ROSCO VS_ArSatTq / VS_RtTq)",
       1.0, minimum=0.1, maximum=3.0),
    # ------------------------------------------------------ setpoint smoother
    _p("controller.setpoint_smoother", "enabled", "bool", "-",
       "shift the pitch and torque speed references apart near rated (ROSCO SS_Mode 1)", False,
       name_="setpoint_smoother"),
    _nonneg("controller.setpoint_smoother", "torque_gain", "-",
            "weight of the pitch above fine pitch (per 0.524 rad) in the reference shift (ROSCO SS_VSGain)", 1.0,
            name_="setpoint_smoother_torque_gain"),
    _nonneg("controller.setpoint_smoother", "pitch_gain", "-",
            "weight of the power deficit (per rated power) in the reference shift (ROSCO SS_PCGain)", 0.001,
            name_="setpoint_smoother_pitch_gain"),
    _pos("controller.setpoint_smoother", "frequency", "rad/s",
         "corner of the first-order low-pass on the reference shift (ROSCO F_SSCornerFreq)", 0.6283,
         name_="setpoint_smoother_frequency"),
    _p("controller.setpoint_smoother", "first_call_power", "enum", "-",
       "generator power assumed before the first call: the measured power, or as ROSCO 2.10 (zero on the "
       "first call, then the initial torque x speed x efficiency)",
       "measured", choices=("measured", "rosco"), name_="setpoint_smoother_first_call_power"),
    # ------------------------------------------------- wind speed estimator
    _p("controller.wind_estimator", "mode", "enum", "-",
       "rotor-effective wind speed estimate: the low-passed hub-height wind (ROSCO WE_Mode 0), the immersion "
       "and invariance estimator (1) or the extended Kalman filter on the Cp surface (2)",
       "hub_wind", choices=("hub_wind", "immersion_invariance", "extended_kalman"), name_="wind_estimator"),
    _nonneg("controller.wind_estimator", "frequency", "rad/s",
            "corner of the first-order low-pass on the estimate read by peak shaving and the floating gain "
            "(ROSCO F_WECornerFreq)", 0.20944, name_="wind_estimate_frequency"),
    _nonneg("controller.wind_estimator", "hub_wind_frequency", "rad/s",
            "corner of the first-order low-pass on the hub-height wind (ROSCO F_WECornerFreq / 10)", 0.020944),
    _p("controller.wind_estimator", "vane_projection", "bool", "-",
       "the hub-height wind the estimator reads times the cosine of the filtered nacelle vane angle (record 24), "
       "as ROSCO", False, name_="wind_estimator_vane_projection"),
    _nonneg("controller.wind_estimator", "vane_filter_frequency", "rad/s",
            "corner of the first-order low-pass on the vane's cosine and sine; 0 holds the first call's vane, as "
            "ROSCO does when yaw control is off (ROSCO F_YawErr)", 0.0, name_="wind_estimator_vane_filter_frequency"),
    _p("controller.wind_estimator", "gamma", "float", "m/rad",
       "adaptation gain of the immersion and invariance estimator (ROSCO WE_Gamma)", 0.0,
       name_="wind_estimator_gamma"),
    _p("controller.wind_estimator", "pole_wind_speeds", "array", "m/s",
       "wind speeds of the first-order rotor-speed poles A(v) of the Kalman filter model (ROSCO WE_FOPoles_v)",
       [10.0], capacity=_S, increasing=True, minimum=0.0, maximum=100.0),
    _p("controller.wind_estimator", "poles", "array", "1/s",
       "first-order pole A(v) = d(domega_r/dt)/d(omega_r) per wind speed (ROSCO WE_FOPoles)",
       [-0.05], capacity=_S, same_length_as="controller.wind_estimator.pole_wind_speeds"),
    _pos("controller.wind_estimator", "turbulence_length_ratio", "-",
         "Kalman filter: turbulence length scale L as a multiple of the rotor radius (ROSCO: 6)", 6.0),
    _nonneg("controller.wind_estimator", "turbulence_intensity", "-",
            "Kalman filter: turbulence intensity Ti of the turbulent wind state's process noise "
            "q_t = pi v_m^3 Ti^2 / L (ROSCO: 0.18)", 0.18, maximum=1.0),
    _nonneg("controller.wind_estimator", "speed_process_noise", "rad^2/s^3",
            "Kalman filter: process noise of the rotor speed state (ROSCO: 1e-5)", 1e-5),
    _nonneg("controller.wind_estimator", "mean_wind_process_noise", "m^2/s^3",
            "Kalman filter: process noise of the mean wind state (ROSCO: 2^2 / 600)", 4.0 / 600.0),
    _pos("controller.wind_estimator", "measurement_noise", "rad^2/s^2",
         "Kalman filter: rotor speed measurement noise covariance R_m (ROSCO: 0.02)", 0.02),
    # ----------------------------------------------------------- peak shaving
    _p("controller.peak_shaving", "enabled", "bool", "-",
       "raise the minimum blade pitch with the filtered estimated wind (ROSCO PS_Mode 1)", False,
       name_="peak_shaving"),
    _p("controller.peak_shaving", "wind_speeds", "array", "m/s",
       "wind speeds of the minimum pitch table (ROSCO PS_WindSpeeds)", [10.0], capacity=_S, increasing=True,
       minimum=0.0, maximum=100.0, name_="peak_shaving_wind_speeds"),
    _p("controller.peak_shaving", "pitch_min", "array", "rad",
       "minimum blade pitch per wind speed (ROSCO PS_BldPitchMin); never below actuators.pitch_min",
       [0.0], capacity=_S, same_length_as="controller.peak_shaving.wind_speeds", minimum=-0.35, maximum=1.6,
       name_="peak_shaving_pitch_min"),
    # ------------------------------------------------- pitch actuator model
    _p("controller.pitch_actuator", "model", "enum", "-",
       "model of the pitch actuator applied to the command before it is sent (ROSCO PA_Mode 0, 1, 2)",
       "none", choices=("none", "first_order", "second_order"), name_="pitch_actuator_model"),
    _pos("controller.pitch_actuator", "frequency", "rad/s", "actuator model bandwidth (ROSCO PA_CornerFreq)",
         3.14, name_="pitch_actuator_model_frequency"),
    _pos("controller.pitch_actuator", "damping", "-", "second-order actuator model damping (ROSCO PA_Damping)",
         0.707, maximum=5.0, name_="pitch_actuator_model_damping"),
    # ------------------------------------------------ individual pitch control
    _p("controller.ipc", "mode", "enum", "-",
       "individual pitch control on the Coleman-transformed blade root moments: off, the 1P harmonic, or 1P "
       "and 2P (ROSCO IPC_ControlMode 0, 1, 2)", "none", choices=("none", "1p", "1p_2p"), name_="ipc_mode"),
    _nonneg("controller.ipc", "ramp_start_wind_speed", "m/s",
            "estimated wind speed below which the IPC gains are zero (ROSCO IPC_Vramp(1))", 0.0,
            name_="ipc_ramp_start"),
    _nonneg("controller.ipc", "ramp_end_wind_speed", "m/s",
            "estimated wind speed above which the IPC gains are at their full value; between, a cubic "
            "sigma ramp (ROSCO IPC_Vramp(2))", 0.0, name_="ipc_ramp_end"),
    _p("controller.ipc", "kp_1p", "float", "rad/(N m)", "proportional gain on the 1P d/q moments (ROSCO IPC_KP(1))",
       0.0, name_="ipc_kp_1p"),
    _p("controller.ipc", "kp_2p", "float", "rad/(N m)", "proportional gain on the 2P d/q moments (ROSCO IPC_KP(2))",
       0.0, name_="ipc_kp_2p"),
    _p("controller.ipc", "ki_1p", "float", "rad/(N m s)", "integral gain on the 1P d/q moments (ROSCO IPC_KI(1))",
       0.0, name_="ipc_ki_1p"),
    _p("controller.ipc", "ki_2p", "float", "rad/(N m s)", "integral gain on the 2P d/q moments (ROSCO IPC_KI(2))",
       0.0, name_="ipc_ki_2p"),
    _p("controller.ipc", "azimuth_offset_1p", "float", "rad",
       "phase added to the azimuth in the inverse 1P transform (ROSCO IPC_aziOffset(1))", 0.0,
       minimum=-2 * PI, maximum=2 * PI, name_="ipc_azimuth_offset_1p"),
    _p("controller.ipc", "azimuth_offset_2p", "float", "rad",
       "phase added to the azimuth in the inverse 2P transform (ROSCO IPC_aziOffset(2))", 0.0,
       minimum=-2 * PI, maximum=2 * PI, name_="ipc_azimuth_offset_2p"),
    _nonneg("controller.ipc", "integral_limit", "rad",
            "limit of each d/q axis command and its integral (ROSCO IPC_IntSat)", 0.0, maximum=1.0,
            name_="ipc_integral_limit"),
    _p("controller.ipc", "saturation", "enum", "-",
       "how the blade commands with IPC are limited (ROSCO IPC_SatMode 0-3): by the physical pitch limits only; "
       "hard, by the minimum pitch (peak shaving); softly, the axis limit shrunk to the last mean pitch above "
       "the pitch floor; softly, to the last mean pitch above the last minimum pitch",
       "none", choices=("none", "minimum_pitch", "soft_pitch_floor", "soft_minimum_pitch"),
       name_="ipc_saturation"),
    _nonneg("controller.ipc", "actuator_frequency", "rad/s",
            "corner of a first-order low-pass on each blade's IPC contribution (ROSCO IPC_CornerFreqAct; 0 = off)",
            0.0, name_="ipc_actuator_frequency"),
    _pos("controller.ipc", "moment_filter_damping", "-",
         "damping of the moving band-pass on the blade root moments, centred on the filtered rotor speed "
         "(ROSCO: 0.7)", 0.7, maximum=5.0, name_="ipc_moment_filter_damping"),
    # ------------------------------------------------------- trailing-edge flaps
    _p("controller.flaps", "mode", "enum", "-",
       "trailing-edge flap control: off, or proportional-integral on each blade's filtered root moment "
       "(ROSCO Flp_Mode 0, 2)", "none", choices=("none", "proportional"), name_="flap_mode"),
    _p("controller.flaps", "kp", "float", "rad/(N m)", "flap gain on the negated filtered root moment (ROSCO Flp_Kp)",
       0.0, name_="flap_kp"),
    _p("controller.flaps", "ki", "float", "rad/(N m s)", "flap integral gain on the negated filtered root moment "
       "(ROSCO Flp_Ki)", 0.0, name_="flap_ki"),
    _nonneg("controller.flaps", "return_gain", "1/s",
            "integral gain driving the flap back to zero, on the negated last flap command (ROSCO: 0.05 on the "
            "angle in degrees, 0.05 x 180/pi on radians)", 0.05 * 180.0 / PI, name_="flap_return_gain"),
    _nonneg("controller.flaps", "max_angle", "rad", "largest flap deflection either way (ROSCO Flp_MaxPit)", 0.1745,
            maximum=1.6, name_="flap_max_angle"),
    _nonneg("controller.flaps", "lowpass_frequency", "rad/s",
            "natural frequency of the second-order low-pass on the root moments (ROSCO F_FlpCornerFreq(1); 0 = off)",
            0.0, name_="flap_lowpass_frequency"),
    _pos("controller.flaps", "lowpass_damping", "-", "damping of that low-pass (ROSCO F_FlpCornerFreq(2))", 1.0,
         maximum=5.0, name_="flap_lowpass_damping"),
    _nonneg("controller.flaps", "highpass_frequency", "rad/s",
            "corner of the first-order high-pass on the root moments after the low-pass (ROSCO: 0.1; 0 = off)", 0.1,
            name_="flap_highpass_frequency"),
    _p("controller.flaps", "moment_notch", "bool", "-",
       "also pass the root moments through the generator speed notch (controller.speed_filter.notch_*), after "
       "the high-pass, as ROSCO 2.10 does with one generator speed notch", False, name_="flap_moment_notch"),
    # --------------------------------------------------- tower fore-aft damping
    _p("controller.tower_damping", "mode", "enum", "-",
       "tower fore-aft damping: off, or the integral of the high-passed tower-top fore-aft acceleration added "
       "to every blade's pitch (ROSCO TD_Mode 0, 1)", "none", choices=("none", "pitch"),
       name_="tower_damping_mode"),
    _p("controller.tower_damping", "integral_gain", "float", "rad s/m",
       "gain on the integrated acceleration, pitch per tower-top fore-aft velocity (ROSCO FA_KI)", 0.0,
       minimum=-PITCH_GAIN_MAX, maximum=PITCH_GAIN_MAX, name_="tower_damping_integral_gain"),
    _nonneg("controller.tower_damping", "highpass_frequency", "rad/s",
            "corner of the first-order high-pass on the acceleration (ROSCO FA_HPFCornerFreq; 0 = off)", 0.0,
            name_="tower_damping_highpass_frequency"),
    _nonneg("controller.tower_damping", "integral_limit", "rad",
            "largest pitch the damping adds either way (ROSCO FA_IntSat)", 0.0, maximum=1.6,
            name_="tower_damping_integral_limit"),
    # ------------------------------------------------------ pitch actuator faults
    _p("controller.pitch_faults", "mode", "enum", "-",
       "pitch actuator faults injected into the sent commands: none, a constant offset on each blade, or "
       "each blade stuck from a time on (ROSCO PF_Mode 0, 1, 2)", "none", choices=("none", "offsets", "stuck"),
       name_="pitch_fault_mode"),
    _p("controller.pitch_faults", "offsets", "array", "rad",
       "offset added to blade 1, 2, 3's sent command, unseen by the controller (ROSCO PF_Offsets); blades "
       "not listed have none", [], capacity=3, minimum=-1.6, maximum=1.6, name_="pitch_fault_offsets"),
    _p("controller.pitch_faults", "stuck_times", "array", "s",
       "time after which blade 1, 2, 3 stays at its last command (ROSCO PF_TimeStuck); blades not listed "
       "never stick", [], capacity=3, minimum=0.0, maximum=1e9, name_="pitch_fault_stuck_times"),
    # --------------------------------------------------------- power reference
    _p("controller.power_reference", "mode", "enum", "-",
       "power reference tracking: off, constant speed, torque and pitch ratings that derate (below 1) or "
       "up-rate the turbine, or the generator speed scheduled on the filtered estimated wind (ROSCO PRC_Mode 0, "
       "2 with PRC_Comm 0, 1)", "none", choices=("none", "ratings", "speed_table"), name_="power_reference_mode"),
    _p("controller.power_reference", "wind_speeds", "array", "m/s",
       "estimated wind speeds of the generator speed table, mode speed_table (ROSCO PRC_WindSpeeds)", [10.0],
       capacity=_S, increasing=True, minimum=0.0, maximum=100.0, name_="power_reference_wind_speeds"),
    _p("controller.power_reference", "generator_speeds", "array", "rad/s",
       "generator speed reference at each of wind_speeds, for the pitch and the torque loops (ROSCO "
       "PRC_GenSpeeds)", [100.0], capacity=_S, same_length_as="controller.power_reference.wind_speeds",
       minimum=0.0, exclusive_minimum=True, maximum=1e4, name_="power_reference_generator_speeds"),
    _pos("controller.power_reference", "lowpass_frequency", "rad/s",
            "corner of the first-order low-pass on the wind estimate the table reads (ROSCO PRC_LPF_Freq)",
            0.07854, name_="power_reference_lowpass_frequency"),
    _p("controller.power_reference", "speed_rating", "float", "-",
       "rated generator speed as a fraction of turbine.rated_rotor_speed x gearbox_ratio (ROSCO PRC_R_Speed)",
       1.0, minimum=0.0, maximum=2.0, name_="power_reference_speed_rating"),
    _p("controller.power_reference", "torque_rating", "float", "-",
       "rated generator torque (or power, in constant power) as a fraction of the turbine's (ROSCO PRC_R_Torque)",
       1.0, minimum=0.0, maximum=2.0, name_="power_reference_torque_rating"),
    _p("controller.power_reference", "pitch_rating", "float", "-",
       "rating that sets the fine pitch from min_pitch_table, with peak shaving on (ROSCO PRC_R_Pitch)", 1.0,
       minimum=0.0, maximum=2.0, name_="power_reference_pitch_rating"),
    _p("controller.power_reference", "rating_table", "array", "-",
       "ratings of the fine pitch table (ROSCO PRC_R_Table)", [1.0], capacity=_S, increasing=True,
       minimum=0.0, maximum=2.0, name_="power_reference_rating_table"),
    _p("controller.power_reference", "min_pitch_table", "array", "rad",
       "fine pitch at each rating of rating_table (ROSCO PRC_Pitch_Table); the default, the lowest admissible "
       "pitch, leaves the minimum pitch alone", [-0.35], capacity=_S,
       same_length_as="controller.power_reference.rating_table", minimum=-0.35, maximum=1.6,
       name_="power_reference_min_pitch_table"),
    # ------------------------------------------------------- active wake control
    _p("controller.wake_control", "mode", "enum", "-",
       "active wake control: off, or periodic individual pitch forcing modes (ROSCO AWC_Mode 0, 1)", "none",
       choices=("none", "complex"), name_="wake_control_mode"),
    _p("controller.wake_control", "modes", "array", "-",
       "azimuthal mode number of each forcing mode: 0 pulses the collective pitch, +-1 a helix (ROSCO AWC_n)",
       [0.0], capacity=8, minimum=-10.0, maximum=10.0, name_="wake_control_modes"),
    _p("controller.wake_control", "frequencies", "array", "Hz", "frequency of each forcing mode (ROSCO AWC_freq)",
       [0.0], capacity=8, same_length_as="controller.wake_control.modes", minimum=0.0, maximum=10.0,
       name_="wake_control_frequencies"),
    _p("controller.wake_control", "amplitudes", "array", "rad",
       "pitch amplitude of each forcing mode (ROSCO AWC_amp, degrees there)", [0.0], capacity=8,
       same_length_as="controller.wake_control.modes", minimum=0.0, maximum=0.5, name_="wake_control_amplitudes"),
    _p("controller.wake_control", "clock_angles", "array", "rad",
       "initial angle of each forcing mode (ROSCO AWC_clockangle, degrees there)", [0.0], capacity=8,
       same_length_as="controller.wake_control.modes", minimum=0.0, maximum=2 * PI,
       name_="wake_control_clock_angles"),
    # ------------------------------------------------------------ yaw control
    _p("controller.yaw", "mode", "enum", "-",
       "yaw control: off, or yaw at a fixed rate once the filtered yaw error leaves a deadband (ROSCO "
       "Y_ControlMode 0, 1)", "none", choices=("none", "rate"), name_="yaw_mode"),
    _pos("controller.yaw", "filter_frequency", "rad/s",
            "corner of the low-pass on the wind direction's cosine and sine (ROSCO F_YawErr)", 0.17952,
            name_="yaw_filter_frequency"),
    _nonneg("controller.yaw", "switch_wind_speed", "m/s",
            "filtered estimated wind speed at and below which deadband_low applies (ROSCO Y_uSwitch)", 0.0,
            maximum=100.0, name_="yaw_switch_wind_speed"),
    _pos("controller.yaw", "deadband_low", "rad", "yaw error that starts yawing in low winds (ROSCO "
         "Y_ErrThresh(1), degrees there)", 0.0698, maximum=PI, name_="yaw_deadband_low"),
    _pos("controller.yaw", "deadband_high", "rad", "yaw error that starts yawing above switch_wind_speed (ROSCO "
         "Y_ErrThresh(2))", 0.1396, maximum=PI, name_="yaw_deadband_high"),
    _pos("controller.yaw", "rate", "rad/s", "yaw rate while yawing (ROSCO Y_Rate)", 0.0087, maximum=1.0,
         name_="yaw_rate"),
    _p("controller.yaw", "misalignment", "float", "rad",
       "yaw misalignment to hold: added to the measured wind direction (ROSCO Y_MErrSet, degrees there)", 0.0,
       minimum=-PI, maximum=PI, name_="yaw_misalignment"),
    # ------------------------------------------------ tower resonance avoidance
    _p("controller.resonance_avoidance", "enabled", "bool", "-",
       "keep the speed reference of the ROSCO torque laws (transitions, TSR tracking) out of a band of rotor "
       "speeds (ROSCO TRA_Mode 1)", False, name_="resonance_avoidance"),
    _nonneg("controller.resonance_avoidance", "exclusion_speed", "rad/s",
            "rotor speed at the band's centre (ROSCO TRA_ExclSpeed)", 0.0, maximum=10.0,
            name_="resonance_exclusion_speed"),
    _nonneg("controller.resonance_avoidance", "exclusion_band", "rad/s", "width of the band of rotor speeds "
            "(ROSCO TRA_ExclBand)", 0.0, maximum=10.0, name_="resonance_exclusion_band"),
    _nonneg("controller.resonance_avoidance", "rate_limit", "rad/s^2",
            "rate limit of the rotor speed reference (ROSCO TRA_RateLimit)", 0.0, maximum=10.0,
            name_="resonance_rate_limit"),
    # ------------------------------------------------------- start-up procedure
    _p("controller.startup", "enabled", "bool", "-",
       "the start-up procedure: wait, freewheel, then load the generator in stages (ROSCO SU_Mode 1)", False,
       name_="startup_enabled"),
    _nonneg("controller.startup", "start_time", "s", "time the rotor is released to freewheel (ROSCO SU_StartTime)",
            0.0, maximum=1e9, name_="startup_start_time"),
    _nonneg("controller.startup", "freewheel_min_duration", "s",
            "time the filtered rotor speed must stay near the threshold before loading (ROSCO SU_FW_MinDuration)",
            0.0, maximum=1e9, name_="startup_freewheel_min_duration"),
    _nonneg("controller.startup", "rotor_speed_threshold", "rad/s",
            "rotor speed the freewheeling pitch loop regulates to and must reach, within 5 %, before loading "
            "(ROSCO SU_RotorSpeedThresh)", 0.0, maximum=10.0,
            name_="startup_rotor_speed_threshold"),
    _pos("controller.startup", "rotor_speed_filter_frequency", "rad/s",
            "corner of the first-order low-pass on the rotor speed (ROSCO SU_RotorSpeedCornerFreq)", 0.41888,
            name_="startup_rotor_speed_filter_frequency"),
    _p("controller.startup", "load_stages", "array", "-",
       "generator torque rating reached in each load stage (ROSCO SU_LoadStages)", [1.0], capacity=8,
       minimum=0.0, maximum=2.0, name_="startup_load_stages"),
    _p("controller.startup", "ramp_durations", "array", "s", "duration of each load stage's ramp (ROSCO "
       "SU_LoadRampDuration)", [60.0], capacity=8, same_length_as="controller.startup.load_stages", minimum=0.0,
       maximum=1e9, name_="startup_ramp_durations"),
    _p("controller.startup", "hold_durations", "array", "s", "time each load stage holds its load (ROSCO "
       "SU_LoadHoldDuration)", [0.0], capacity=8, same_length_as="controller.startup.load_stages", minimum=0.0,
       maximum=1e9, name_="startup_hold_durations"),
    # ---------------------------------------------------- shutdown procedure
    _p("controller.shutdown", "enabled", "bool", "-",
       "the shutdown procedure: once a trigger fires, every blade pitches towards feather and the torque falls at "
       "the rates of the current stage (ROSCO SD_Mode 1)", False, name_="shutdown_enabled"),
    _nonneg("controller.shutdown", "activation_time", "s", "no trigger fires before this time (ROSCO SD_TimeActivate)",
            0.0, maximum=1e9, name_="shutdown_activation_time"),
    _p("controller.shutdown", "pitch_trigger", "bool", "-",
       "fire when the low-passed mean blade pitch exceeds max_pitch (ROSCO SD_EnablePitch)", False,
       name_="shutdown_pitch_trigger"),
    _p("controller.shutdown", "max_pitch", "float", "rad", "pitch threshold (ROSCO SD_MaxPit)", 0.4,
       minimum=-0.35, maximum=1.6, name_="shutdown_max_pitch"),
    _pos("controller.shutdown", "pitch_filter_frequency", "rad/s",
            "corner of the first-order low-pass on the mean pitch (ROSCO SD_PitchCornerFreq)", 0.41888,
            name_="shutdown_pitch_filter_frequency"),
    _p("controller.shutdown", "yaw_error_trigger", "bool", "-",
       "fire when the low-passed yaw error (record 24) exceeds max_yaw_error either way (ROSCO SD_EnableYawError)",
       False, name_="shutdown_yaw_error_trigger"),
    _nonneg("controller.shutdown", "max_yaw_error", "rad", "yaw error threshold (ROSCO SD_MaxYawError, in degrees "
            "there)", 0.5236, maximum=PI, name_="shutdown_max_yaw_error"),
    _pos("controller.shutdown", "yaw_error_filter_frequency", "rad/s",
            "corner of the first-order low-pass on the yaw error's cosine and sine (ROSCO SD_YawErrorCornerFreq)",
            0.41888, name_="shutdown_yaw_error_filter_frequency"),
    _p("controller.shutdown", "generator_speed_trigger", "bool", "-",
       "fire when the low-passed measured generator speed exceeds max_generator_speed (ROSCO SD_EnableGenSpeed)",
       False, name_="shutdown_generator_speed_trigger"),
    _pos("controller.shutdown", "max_generator_speed", "rad/s", "generator speed threshold (ROSCO SD_MaxGenSpd)",
         1.0e4, name_="shutdown_max_generator_speed"),
    _pos("controller.shutdown", "generator_speed_filter_frequency", "rad/s",
            "corner of the first-order low-pass on the generator speed (ROSCO SD_GenSpdCornerFreq)", 0.41888,
            name_="shutdown_generator_speed_filter_frequency"),
    _p("controller.shutdown", "time_trigger", "bool", "-", "fire after a given time (ROSCO SD_EnableTime)", False,
       name_="shutdown_time_trigger"),
    _nonneg("controller.shutdown", "time", "s", "time of the timed trigger (ROSCO SD_Time)", 1.0e9, maximum=1e9,
            name_="shutdown_time"),
    _p("controller.shutdown", "method", "enum", "-",
       "how the stages advance: each after its duration, or each when the mean pitch passes its angle "
       "(ROSCO SD_Method 1, 2)", "timed", choices=("timed", "pitch"), name_="shutdown_method"),
    _p("controller.shutdown", "stage_times", "array", "s", "duration of each stage, method timed (ROSCO "
       "SD_StageTime)", [1000.0], capacity=8, minimum=0.0, maximum=1e9, name_="shutdown_stage_times"),
    _p("controller.shutdown", "stage_pitches", "array", "rad",
       "non-decreasing pitch that ends each stage, method pitch (ROSCO SD_StagePitch)", [1.5708], capacity=8,
       minimum=-0.35, maximum=1.6, name_="shutdown_stage_pitches"),
    _p("controller.shutdown", "pitch_rates", "array", "rad/s",
       "pitch rate towards feather in each stage; after the last stage actuators.pitch_rate_max (ROSCO "
       "SD_MaxPitchRate)", [0.0349], capacity=8, minimum=0.0, maximum=10.0, name_="shutdown_pitch_rates"),
    _p("controller.shutdown", "torque_rates", "array", "N m/s",
       "rate the torque falls at in each stage; after the last stage actuators.torque_rate_max (ROSCO "
       "SD_MaxTorqueRate)", [2000.0], capacity=8, minimum=0.0, maximum=1e9, name_="shutdown_torque_rates"),
    # -------------------------------------------------------- initialisation
    _p("controller.initialisation", "first_call", "enum", "-",
       "first call: initialise to steady state and run a full step, or hold: return the measured blade pitch "
       "and the region's torque without advancing integrators or rate limits (as ROSCO)",
       "step", choices=("step", "hold")),
    # -------------------------------------------------------------- ballast
    _pos("controller.ballast", "average_time_constant", "s",
         "time constant of the exponential moving average of the heel angle", 120.0,
         name_="ballast_average_time_constant"),
    _nonneg("controller.ballast", "integral_gain", "N m/(rad s)",
            "ballast integrator gain on the averaged heel angle", 0.0, name_="ballast_integral_gain"),
    _p("controller.ballast", "target_pitch", "float", "rad", "heel angle the ballast drives towards", 0.0,
       minimum=-0.2, maximum=0.2, name_="ballast_target_pitch"),
    # ----------------------------------------------------------------- cable
    _nonneg("controller.cable", "kp", "N m/rad", "cable PID proportional gain on platform pitch", 0.0,
            name_="cable_kp"),
    _nonneg("controller.cable", "ki", "N m/(rad s)", "cable PID integral gain", 0.0, name_="cable_ki"),
    _nonneg("controller.cable", "kd", "N m s/rad", "cable PID derivative gain", 0.0, name_="cable_kd"),
    _pos("controller.cable", "derivative_time_constant", "s", "first-order filter on the derivative term",
         0.5, name_="cable_derivative_time_constant"),
    _nonneg("controller.cable", "moment_max", "N m", "largest platform moment the cables are asked for",
            0.0, name_="cable_moment_max"),
    # ---------------------------------------------------------------- safety
    _p("controller.safety", "overspeed_protection", "bool", "-",
       "latch a feathering shutdown when filtered generator speed exceeds the threshold", True),
    _p("controller.safety", "overspeed_ratio", "float", "-",
       "overspeed threshold as a multiple of rated generator speed", 1.5, minimum=1.0, maximum=3.0),
    _p("controller.safety", "stall_speed_ratio", "float", "-",
       "rotor-stall threshold as a fraction of rated generator speed: once the rotor has run above twice "
       "this speed, a filtered speed below it (stopped or reversing) latches the ROTOR_STALLED warning and "
       "releases the generator torque to torque_min until the speed is back above twice the threshold "
       "(0 = off)", 0.1, minimum=0.0, maximum=0.5),
    # ---------------------------------------------------------------- tuning
    _p("tuning", "pi_mode", "enum", "-", "pitch PI tuning: one (omega, zeta) or a wind-speed schedule",
       "baseline", choices=("baseline", "detuned", "scheduled"), packed=False),
    _pos("tuning", "omega_pi", "rad/s", "baseline closed-loop natural frequency omega_pi", 0.3, packed=False),
    _pos("tuning", "zeta_pi", "-", "baseline closed-loop damping zeta_pi", 0.7, packed=False),
    _pos("tuning", "omega_pi_detuned", "rad/s", "detuned omega_pi", 0.2, packed=False),
    _pos("tuning", "zeta_pi_detuned", "-", "detuned zeta_pi", 1.0, packed=False),
    _pos("tuning", "omega_pi_low", "rad/s", "scheduled detuning: omega_pi just above rated", 0.2, packed=False),
    _pos("tuning", "zeta_pi_low", "-", "scheduled detuning: zeta_pi just above rated", 1.0, packed=False),
    _pos("tuning", "omega_pi_high", "rad/s", "scheduled detuning: omega_pi at the highest wind", 0.5,
         packed=False),
    _pos("tuning", "zeta_pi_high", "-", "scheduled detuning: zeta_pi at the highest wind", 0.7, packed=False),
    _p("tuning", "compensation", "enum", "-", "parallel compensation tuned", "none",
       choices=("none", "pitch", "torque", "dual"), packed=False),
    _p("tuning", "m_beta", "float", "-", "blade pitch share of full compensation (pitch-only mode); negative: the pitch "
       "term damps the platform (ROSCO's Fl_Kp sign) instead of cancelling its effect on rotor speed", 0.5,
       minimum=-4.0, maximum=1.0, packed=False),
    _p("tuning", "stability_rule", "enum", "-",
       "addition to the paper's rules (issue 14): none, or platform_damping: close every loop of the law "
       "(speed filter, PI, constant-power slope, rate filters, compensation) on eq:ss_model at each operating "
       "point and, where the platform mode's damping ratio is below tuning.platform_damping_min, (1) with pitch "
       "compensation re-choose m_beta in [tuning.m_beta_min, the rule's m_beta] for the largest damping, with "
       "the rate low-pass at the platform's natural frequency (damping 1), then (2) lower omega_pi there until "
       "the damping is reached (not below tuning.omega_pi_floor)", "none",
       choices=("none", "platform_damping"), packed=False),
    _p("tuning", "platform_damping_min", "float", "-",
       "smallest closed-loop damping ratio the platform_damping rule accepts", 0.05, minimum=-1.0, maximum=1.0,
       packed=False),
    _p("tuning", "m_beta_min", "float", "-", "most negative m_beta the platform_damping rule may choose", -3.0,
       minimum=-8.0, maximum=0.0, packed=False),
    _pos("tuning", "rate_lowpass_frequency", "rad/s",
         "platform_damping rule: natural frequency of the rate low-pass it designs with (damping 1); null: "
         "the platform model's sqrt(k_t / J_t)", None, nullable=True, packed=False),
    _pos("tuning", "omega_pi_floor", "rad/s", "lowest omega_pi the platform_damping rule may detune to", 0.03,
         packed=False),
    _pos("tuning", "phi_dot_max", "rad/s", "largest expected platform pitch rate (eq:m_tau)", 0.0174533,
         packed=False),
    _pos("tuning", "wind_speed_min", "m/s", "first operating point (default: just above rated)", None,
         nullable=True, packed=False),
    _pos("tuning", "wind_speed_max", "m/s", "last operating point (default: cut-out)", None,
         nullable=True, packed=False),
    _p("tuning", "operating_points", "int", "-", "number of operating points", 60, minimum=2,
       maximum=_S, packed=False),
    _pos("tuning", "cable_bandwidth", "rad/s", "requested closed-loop bandwidth of the cable PID", 1.0,
         packed=False),
    _pos("tuning", "cable_damping", "-", "requested closed-loop damping of the cable loop", 0.7, packed=False),
    _pos("tuning", "ballast_settling_time", "s", "requested 2 % settling time of the ballast loop", 720.0,
         packed=False),
    _pos("tuning", "speed_filter_frequency_ratio", "-",
         "speed low-pass corner as a multiple of the fastest omega_pi (used when tuning)", 10.0,
         packed=False),
    _pos("tuning", "peak_shaving_thrust_ratio", "-",
         "peak shaving's thrust limit as a fraction of the steady curve's largest thrust (ROSCO ps_percent); "
         "the tuner writes controller.peak_shaving's table when peak shaving is enabled", 0.8, maximum=1.0,
         packed=False),
    _p("tuning", "peak_shaving_points", "int", "-",
       "wind speeds of the tuned peak-shaving table and of the Kalman filter's poles", 40, minimum=2,
       maximum=_S, packed=False),
    # ------------------------------------------------------------- interface
    _p("interface", "stc_group_size", "int", "-",
       "records per structural-control group: 25 for OpenFAST v5, 20 for v4", 25, minimum=20, maximum=25),
    _p("interface", "ballast_first_stc_group", "int", "-",
       "structural-control group receiving column 1's vertical force", 1, minimum=1, maximum=8),
    _p("interface", "cable_first_channel", "int", "-", "cable control channel of cable 1", 1,
       minimum=1, maximum=100),
    _p("interface", "log", "bool", "-", "write <root>.discon_py.tsv", False, name_="log_enabled",
       packed=False),
    _p("interface", "log_decimation", "int", "-", "log every n-th call", 1, minimum=1, maximum=1000000,
       packed=False),
)


def _check_unique() -> dict[str, Parameter]:
    by_name: dict[str, Parameter] = {}
    by_key: set[str] = set()
    for p in PARAMETERS:
        assert p.name not in by_name, f"duplicate parameter name {p.name}"
        assert p.key not in by_key, f"duplicate parameter key {p.key}"
        by_name[p.name] = p
        by_key.add(p.key)
    return by_name


BY_NAME: dict[str, Parameter] = _check_unique()
BY_KEY: dict[str, Parameter] = {p.key: p for p in PARAMETERS}
SECTIONS: tuple[str, ...] = tuple(dict.fromkeys(p.section for p in PARAMETERS))
