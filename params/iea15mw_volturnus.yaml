# IEA 15 MW reference turbine on the UMaine VolturnUS-S semi-submersible.
# Sources: [IEA] IEA Wind TCP Task 37, NREL/TP-5000-75698 (2020); [ROSCO] rosco 2.10.6
# Examples/Test_Cases/IEA-15-240-RWT/IEA-15-240-RWT-UMaineSemi_DISCON.IN (Apache-2.0);
# [REF] shared/reference/reference_turbines.md (RAFT one-DOF pitch equivalent).
# The cable and ballast actuators do not exist on VolturnUS-S: their features stay off and
# their numbers are placeholders (ASSUMPTION) kept only so the file is complete.
# The controller.schedule block is produced by `discon-py tune` from the tuning block.
turbine:
  name: IEA 15 MW on VolturnUS-S
  rotor_radius: 120.0   # [IEA] m (240 m diameter)
  hub_height: 150.0   # [IEA] m
  gearbox_ratio: 1.0   # [IEA] direct drive
  rotor_inertia: 3.106e8   # [REF]/[ROSCO] kg m^2
  generator_inertia: 0.0   # ASSUMPTION: generator inertia included in rotor_inertia (direct drive)
  generator_efficiency: 0.95756   # [ROSCO] VS_GenEff 95.756 %
  rated_rotor_speed: 0.79168   # [ROSCO] PC_RefSpd, rad/s
  min_rotor_speed: 0.5236   # [ROSCO] VS_MinOMSpd, rad/s
  rated_generator_torque: 1.97868e7   # [ROSCO] VS_RtTq, N m
  rated_power: 1.5e7   # [IEA] W
  rated_wind_speed: 10.74   # [IEA] m/s
  cut_in_wind_speed: 3.0   # [IEA] m/s
  cut_out_wind_speed: 25.0   # [IEA] m/s
  air_density: 1.225               # standard air, kg/m^3
  performance_table: ../src/discon_py/data/Cp_Ct_Cq.IEA15MW.txt   # [ROSCO] surfaces
platform:
  # ASSUMPTION: a NAUTILUS-class semi-submersible ([REF]): restoring 2.2e9 N m/rad keeps the
  # rated-thrust heel near 5 deg; inertia chosen for a 27 s pitch period; 3 % critical damping.
  pitch_inertia: 5.43e10   # [REF] I_eff incl. added mass, kg m^2
  pitch_damping: 7.70e8   # ASSUMPTION 3 % of critical: 2 (0.03) sqrt(k_t J_t), N m s/rad
  pitch_stiffness: 3.03e9   # [REF] C_eff, N m/rad
  thrust_lever: 156.0   # [REF] hub 150 m minus z_rc -6 m
  pitch_quadratic_damping: 0.0     # ASSUMPTION: none
  tower_base_height: 15.0   # [IEA] VolturnUS-S tower base 15 m above still water
  rna_mass: 1.017e6   # [IEA] rotor-nacelle assembly mass (check)
  tower_mass: 1.263e6   # [IEA] tower mass (check)
actuators:
  pitch_min: 0.0                   # [ROSCO] rad
  pitch_max: 1.5708                # [DTU] rad (90 deg)
  pitch_rate_max: 0.0349   # [IEA] 2 deg/s
  pitch_actuator_frequency: 10.0   # ASSUMPTION rad/s (simulator)
  pitch_actuator_damping: 0.7      # ASSUMPTION (simulator)
  torque_max_ratio: 1.2            # paper: tau_g,max = 1.2 tau_g,rated
  torque_min: 0.0                  # N m
  torque_rate_max: 4.5e6   # [ROSCO] VS_MaxRat, N m/s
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
    order: 1   # [ROSCO] F_LPFType 1
    frequency: 1.0081   # [ROSCO] F_LPFCornerFreq, rad/s
    damping: 0.7
    notch: false
    notch_frequency: 2.0   # ASSUMPTION rad/s, unused (notch off)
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
    k_omega2: 3.28052e7   # [ROSCO] VS_Rgn2K, N m/(rad/s)^2
    region3_mode: constant_power   # [ROSCO] VS_ConstPower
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
  omega_pi: 0.2   # [ROSCO] IEA 15 MW semi tuning omega_pc 0.2 rad/s
  zeta_pi: 1.0   # [ROSCO] zeta_pc 1.0
  omega_pi_detuned: 0.2            # paper, detuned
  zeta_pi_detuned: 1.0
  omega_pi_low: 0.2                # paper, scheduled detuning
  zeta_pi_low: 1.0
  omega_pi_high: 0.5
  zeta_pi_high: 0.7
  compensation: none
  m_beta: 0.5                      # paper, pitch compensation alone
  phi_dot_max: 0.0174533           # paper: 1 deg/s
  wind_speed_min: 11.0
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
