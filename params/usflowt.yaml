# USFLOWT: the DTU 10 MW RWT rotor on an assumed SpiderFLOAT-like semi-submersible.
# The paper (shared/reference/paper_usflowt_control.tex) gives no platform numbers;
# every platform and actuator value below is an ASSUMPTION, labelled as such.
# Sources: [DTU] DTU Wind Energy report I-0092 (2013); [ROSCO] NREL ROSCO Tune_Cases
# DTU10MW.yaml (Apache-2.0); [REF] shared/reference/reference_turbines.md.
# The controller.schedule block is produced by `discon-py tune` from the tuning block.
turbine:
  name: USFLOWT (DTU 10 MW on SpiderFLOAT, assumed platform)
  rotor_radius: 89.15              # [DTU] m
  hub_height: 119.0                # [DTU] m
  gearbox_ratio: 50.0              # [DTU]/[ROSCO] 50:1 high-speed shaft
  rotor_inertia: 1.5635e8          # [REF] kg m^2, rotor about the low-speed shaft
  generator_inertia: 1500.5        # [REF] kg m^2 on the high-speed shaft
  generator_efficiency: 1.0        # [ROSCO] 100 % in the ROSCO files
  rated_rotor_speed: 1.005         # [DTU] rad/s (9.6 rpm)
  min_rotor_speed: 0.628           # [DTU] rad/s (6 rpm)
  rated_generator_torque: 198946.0 # [REF] N m on the high-speed shaft
  rated_power: 1.0e7               # [DTU] W
  rated_wind_speed: 11.4           # [DTU] m/s
  cut_in_wind_speed: 4.0           # [DTU] m/s
  cut_out_wind_speed: 25.0         # [DTU] m/s
  air_density: 1.225               # standard air, kg/m^3
  performance_table: ../src/discon_py/data/Cp_Ct_Cq.DTU10MW.txt   # [ROSCO] CCBlade surfaces
platform:
  # ASSUMPTION: a NAUTILUS-class semi-submersible ([REF]): restoring 2.2e9 N m/rad keeps the
  # rated-thrust heel near 5 deg; inertia chosen for a 27 s pitch period; 3 % critical damping.
  pitch_inertia: 4.06e10           # ASSUMPTION kg m^2 incl. added mass: k_t (27 s / 2 pi)^2
  pitch_damping: 5.67e8            # ASSUMPTION N m s/rad: 2 (0.03) sqrt(k_t J_t)
  pitch_stiffness: 2.2e9           # ASSUMPTION N m/rad
  thrust_lever: 129.0              # ASSUMPTION m: hub height 119 m above a pitch centre at -10 m
  pitch_quadratic_damping: 0.0     # ASSUMPTION: none
  tower_base_height: 15.0          # ASSUMPTION m above still water
  rna_mass: 6.74e5                 # [DTU] kg (rotor 2.28e5 + nacelle 4.46e5)
  tower_mass: 6.28e5               # [DTU] kg (onshore tower, used as an approximation)
actuators:
  pitch_min: 0.0                   # [ROSCO] rad
  pitch_max: 1.5708                # [DTU] rad (90 deg)
  pitch_rate_max: 0.1745           # [DTU] rad/s (10 deg/s)
  pitch_actuator_frequency: 10.0   # ASSUMPTION rad/s (simulator)
  pitch_actuator_damping: 0.7      # ASSUMPTION (simulator)
  torque_max_ratio: 1.2            # paper: tau_g,max = 1.2 tau_g,rated
  torque_min: 0.0                  # N m
  torque_rate_max: 4.0e4           # ASSUMPTION N m/s (20 % of rated torque per second)
  torque_time_constant: 0.05       # ASSUMPTION s (simulator)
  ballast_columns: 3               # ASSUMPTION: three buoyancy cans (SpiderFLOAT legs)
  ballast_column_radius: 50.0      # ASSUMPTION m
  ballast_first_azimuth: 0.0       # ASSUMPTION: column 1 downwind
  ballast_moment_max: 1.5e8        # ASSUMPTION N m (about 300 t of water moved over 50 m)
  ballast_moment_rate_max: 5.0e5   # ASSUMPTION N m/s: full authority in 5 minutes
  ballast_time_constant: 60.0      # ASSUMPTION s (simulator): pumps settle in minutes
  cable_count: 3                   # ASSUMPTION: one stay cable per leg
  cable_first_azimuth: 0.0         # ASSUMPTION: cable 1 downwind
  cable_moment_per_length: 5.0e7   # ASSUMPTION N m per metre of shortening at azimuth 0
  cable_length_min: -2.0           # ASSUMPTION m
  cable_length_max: 2.0            # ASSUMPTION m
  cable_length_rate_max: 0.5       # ASSUMPTION m/s
  cable_time_constant: 2.0         # ASSUMPTION s: the paper asks for actuation faster than 15 s
controller:
  features:
    pitch_compensation: false
    torque_compensation: false
    ballast_control: false
    cable_control: false
  speed_filter:
    order: 2
    frequency: 2.0                 # rad/s, below the 4.52 rad/s edgewise mode [REF]
    damping: 0.7
    notch: false
    notch_frequency: 4.52          # [REF] blade edgewise frequency, rad/s
    notch_beta_num: 0.0
    notch_beta_den: 0.25
  platform_rate:
    source: platform_motion        # the paper feeds back tower-top pitch rate, rigid tower here
    highpass_frequency: 0.01042    # [ROSCO] F_FlHighPassFreq, rad/s
    lowpass_frequency: 1.0         # rad/s, well above the 0.23 rad/s platform mode
  schedule:
    pitch: [0.0]
    kp: [-0.01]
    ki: [-0.001]
    kc_pitch: [0.0]
    kc_torque: [0.0]
    input_filter_frequency: 0.0
  torque:
    k_omega2: 104.1                # [REF] K = 13.0131e6 N m/(rad/s)^2 on the rotor shaft / N_g^3
    region3_mode: constant_torque  # the paper's baseline: rated torque above rated
    region3_pitch_margin: 0.0174533
    region3_hysteresis: 0.0087266
  ballast:
    average_time_constant: 120.0
    integral_gain: 0.0
    target_pitch: 0.0
  cable:
    kp: 0.0
    ki: 0.0
    kd: 0.0
    derivative_time_constant: 0.5
    moment_max: 1.0e8              # ASSUMPTION N m
  safety:
    overspeed_protection: true
    overspeed_ratio: 1.5           # above the study's 20 % threshold so the study sees the peaks
tuning:
  pi_mode: baseline
  omega_pi: 0.3                    # paper, baseline
  zeta_pi: 0.7
  omega_pi_detuned: 0.2            # paper, detuned
  zeta_pi_detuned: 1.0
  omega_pi_low: 0.2                # paper, scheduled detuning
  zeta_pi_low: 1.0
  omega_pi_high: 0.5
  zeta_pi_high: 0.7
  compensation: none
  m_beta: 0.5                      # paper, pitch compensation alone
  phi_dot_max: 0.0174533           # paper: 1 deg/s
  wind_speed_min: 12.0
  wind_speed_max: 25.0
  operating_points: 60
  cable_bandwidth: 1.0             # paper: 1 rad/s
  cable_damping: 0.7
  ballast_settling_time: 600.0     # minutes-scale settling
interface:
  stc_group_size: 25               # OpenFAST v5
  ballast_first_stc_group: 1
  cable_first_channel: 1
  log: false
  log_decimation: 1
