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
  pitch_stiffness: 2.2e9           # ASSUMPTION N m/rad: the total at rest, the cable lines' 1.35e9 included
  pitch_stiffness_includes_lines: true   # hydrostatic part 0.85e9 N m/rad (the lines are the taut mooring)
  thrust_lever: 129.0              # ASSUMPTION m: hub height 119 m above a pitch centre at -10 m
  pitch_quadratic_damping: 3.0e10   # ASSUMPTION N m s^2/rad^2: viscous drag of a semi, between OC4 (3.7e10) and VolturnUS-S (1.68e10) [REF]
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
  ballast_moment_max: 1.5e8        # ASSUMPTION N m: the water below moved over the ballast lever 1.5 x 50 m
  ballast_moment_rate_max: 5.0e5   # ASSUMPTION N m/s: full authority in 5 minutes
  ballast_time_constant: 60.0      # ASSUMPTION s (simulator): pumps settle in minutes
  ballast_water_max: 2.04e5        # ASSUMPTION kg: 204 t out of one column into the other two (ballast_moment_max / (g 75 m))
  ballast_pump_rate_max: 680.0     # ASSUMPTION kg/s (0.66 m^3/s): ballast_moment_rate_max / (g 75 m)
  cable_count: 3                   # ASSUMPTION: one taut mooring line per leg, length-controlled by a winch
  cable_first_azimuth: 0.0         # ASSUMPTION: cable 1 downwind
  # ASSUMPTION taut polyester lines at 41 deg: fairleads at the column bases, anchors in 150 m of water.
  cable_fairlead_radius: 50.0      # ASSUMPTION m (the columns, as ballast_column_radius)
  cable_fairlead_height: -20.0     # ASSUMPTION m (10 m below the pitch centre)
  cable_anchor_radius: 200.0       # ASSUMPTION m
  cable_anchor_depth: 150.0        # ASSUMPTION m
  cable_axial_stiffness: 2.0e8     # ASSUMPTION N (a 0.25 m polyester rope)
  cable_pretension: 4.0e6          # ASSUMPTION N (400 t)
  cable_tension_max: 1.5e7         # ASSUMPTION N (1500 t, the winch brake slips beyond)
  cable_moment_per_length: -2.64e7 # N m per metre of DeltaL of a cable at azimuth 0: the line model at rest, -EA g_0 / L_0^2
  cable_length_min: -2.0           # ASSUMPTION m
  cable_length_max: 2.0            # ASSUMPTION m
  cable_length_rate_max: 2.0       # ASSUMPTION m/s
  cable_time_constant: 0.5         # ASSUMPTION s: the paper asks for actuation faster than 15 s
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
    # generated by discon-py tune: pi_mode baseline, compensation none, 60 operating points
    pitch: [0.0977682413140081, 0.10855784740607895, 0.1183825094142613, 0.12748900879253927,
      0.13603435597739738, 0.14412737781980256, 0.15184459454629834, 0.15924432177712397,
      0.16637123272492105, 0.17326039890555373, 0.17993977247269563, 0.18643328507768303,
      0.19275958375095692, 0.19893462123849864, 0.20497274879687694, 0.2108853947755011,
      0.21668285486233463, 0.22237349863877987, 0.2279662657273556, 0.23346730141560018,
      0.23888281551855733, 0.2442185277756637, 0.2494786837598269, 0.25466854764501823,
      0.25979152660633653, 0.2648512362078247, 0.2698511566608992, 0.27479443223959954,
      0.27968342664479307, 0.2845209595106203, 0.2893089704796973, 0.2940502668671018,
      0.29874575986408103, 0.3033983797721094, 0.3080093505814111, 0.3125803495200604,
      0.3171128800679843, 0.3216082822724665, 0.32606755701758705, 0.33049274544071694,
      0.3348841243024048, 0.33924217927031775, 0.3435691616489688, 0.3478661879382824,
      0.35213329152290773, 0.3563709366682707, 0.360581292252518, 0.3647635683702606,
      0.36891935966681844, 0.3730496132062918, 0.37715429576778514, 0.38123424286987684,
      0.3852898666083624, 0.3893212697206057, 0.3933304253701564, 0.3973158787720038,
      0.4012791114176173, 0.4052212583465822, 0.40914159884485246, 0.413041557853275]
    kp: [-0.02583846226143204, -0.022991559657336014, -0.02082530815027743, -0.019091246458186627,
      -0.01765104154403606, -0.01642301308725147, -0.01535419450240756, -0.014408335164512317,
      -0.013562254747306997, -0.012797307357976165, -0.012098585074804016, -0.011457138450773865,
      -0.010863277146376223, -0.010310564971126082, -0.009795546401111433, -0.009313504030961203,
      -0.008857949487634863, -0.00842864620458314, -0.00802481539954188, -0.007637791191733342,
      -0.007272226456640812, -0.006922710199062337, -0.006588907649205892, -0.006270518083075346,
      -0.005963082464704885, -0.00567002266910781, -0.005387346695807733, -0.00511547042139412,
      -0.004853453291865748, -0.004599868877949166, -0.004355540703319598, -0.004118978119145969,
      -0.003889574284050368, -0.003668391228019035, -0.003452726649519495, -0.003244161675669968,
      -0.003040636089555971, -0.0028434173930559957, -0.002651540706431765, -0.002464733704305761,
      -0.00228181210739303, -0.0021041780838119872, -0.0019311792589506056, -0.001761828545578601,
      -0.001596582344636041, -0.0014350744683520186, -0.0012775191551990745,
      -0.0011231008602046978, -0.0009723234095511169, -0.0008240332505874273,
      -0.0006787334632778293, -0.0005369250499694201, -0.0003978960033383122,
      -0.00026177259419968985, -0.00012801137765400123, 3.33142135216988e-06,
      0.00013237287017461163, 0.000259188574659392, 0.0003837591275730842, 0.0005058501598788318]
    ki: [-0.006321303289203809, -0.005680213904924859, -0.005202442353021753, -0.00482739779276852,
      -0.004521534604391663, -0.004265225586547999, -0.0040458349559946314, -0.003854668718726879,
      -0.003686157181332429, -0.00353619906159081, -0.00340089794411731, -0.003278523568450974,
      -0.003166577560336548, -0.003063561750963789, -0.002968923988766066, -0.002881475793715019,
      -0.0027995185138971258, -0.002723209785416621, -0.002652583898692462, -0.0025850529714257745,
      -0.0025225144626904094, -0.0024629401242895243, -0.002406750558448879,
      -0.0023539631450000833, -0.0023030009605108253, -0.0022552824911528475,
      -0.002209681127346328, -0.002166082455927862, -0.0021245918023936965, -0.002084728730538944,
      -0.002046798960594146, -0.0020103153715301334, -0.001975125253842241, -0.0019419766444033122,
      -0.001909386134462123, -0.0018786441051520477, -0.0018485506717654924, -0.001819806947348756,
      -0.0017920033177939536, -0.0017654533366614313, -0.0017391089778162473,
      -0.0017139159437492937, -0.00169004345067109, -0.0016665976766530562, -0.001643619238864105,
      -0.0016216111430833269, -0.001600439424100202, -0.001579297699118157, -0.001559546438204488,
      -0.0015398609623555333, -0.0015206208935417455, -0.0015023343305518694,
      -0.001483878604954434, -0.0014667481922353523, -0.001449508684080337, -0.0014325822566904325,
      -0.0014165354378661624, -0.0014007047602000026, -0.0013851092432822431,
      -0.0013702052747314583]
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
    moment_max: 1.05e8             # the cable lines' authority at rest (+-2 m of DeltaL each, 2100 kN of tension change)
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
  ballast_settling_time: 720.0     # 2 % settling; >= 674 s attainable with the 120 s heel average
interface:
  stc_group_size: 25               # OpenFAST v5
  ballast_first_stc_group: 1
  cable_first_channel: 1
  log: false
  log_decimation: 1
