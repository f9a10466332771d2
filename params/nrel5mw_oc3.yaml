# NREL 5 MW reference turbine on the OC3-Hywind spar.
# Sources: [NREL] NREL/TP-500-38060 (2009); [ROSCO] rosco 2.10.6 Examples/Test_Cases/NREL-5MW/DISCON.IN
# (Apache-2.0); [REF] shared/reference/reference_turbines.md (RAFT one-DOF pitch equivalent).
# The cable and ballast actuators do not exist on the OC3 spar: their features stay off and
# their numbers are placeholders (ASSUMPTION) kept only so the file is complete.
# The controller.schedule block is produced by `discon-py tune` from the tuning block.
turbine:
  name: NREL 5 MW on OC3-Hywind spar
  rotor_radius: 63.0   # [NREL] m
  hub_height: 90.0   # [NREL] m
  gearbox_ratio: 97.0   # [NREL]
  rotor_inertia: 3.8759e7   # [NREL] kg m^2 (hub + blades, low-speed shaft)
  generator_inertia: 534.116   # [NREL] kg m^2 on the high-speed shaft
  generator_efficiency: 0.944   # [NREL]/[ROSCO] VS_GenEff 94.4 %
  rated_rotor_speed: 1.26711   # [NREL] rad/s (12.1 rpm)
  min_rotor_speed: 0.35714   # [ROSCO] VS_MinOMSpd 34.64 rad/s / 97
  rated_generator_torque: 43093.55   # [NREL] N m on the high-speed shaft
  rated_power: 5.0e6   # [NREL] W electrical
  rated_wind_speed: 11.4   # [NREL] m/s
  cut_in_wind_speed: 3.0   # [NREL] m/s
  cut_out_wind_speed: 25.0   # [NREL] m/s
  air_density: 1.225               # standard air, kg/m^3
  performance_table: ../src/discon_py/data/Cp_Ct_Cq.NREL5MW.txt   # [ROSCO] surfaces
platform:
  # [REF] the spar's one-DOF pitch equivalent (RAFT); damping an ASSUMPTION (3 % of critical).
  pitch_inertia: 2.88e10   # [REF] I_eff incl. added mass, kg m^2
  pitch_damping: 3.67e8   # ASSUMPTION 3 % of critical: 2 (0.03) sqrt(k_t J_t), N m s/rad
  pitch_stiffness: 1.30e9   # [REF] C_eff, N m/rad (hydrostatic and mooring)
  pitch_stiffness_includes_lines: true   # the OC3 mooring lines are the cable line model: C_eff holds them
  thrust_lever: 160.1   # [REF] hub 90 m minus z_rc -70.1 m
  pitch_quadratic_damping: 0.0     # ASSUMPTION: none (linear damping only for the spar)
  tower_base_height: 10.0   # [NREL] OC3 tower base 10 m above still water
  rna_mass: 3.5e5   # [NREL] rotor 110 t + nacelle 240 t
  tower_mass: 2.49718e5   # [NREL] OC3 tower
actuators:
  pitch_min: 0.0                   # [ROSCO] rad
  pitch_max: 1.5708                # [DTU] rad (90 deg)
  pitch_rate_max: 0.1396   # [NREL] 8 deg/s
  pitch_actuator_frequency: 10.0   # ASSUMPTION rad/s (simulator)
  pitch_actuator_damping: 0.7      # ASSUMPTION (simulator)
  torque_max_ratio: 1.2            # paper: tau_g,max = 1.2 tau_g,rated
  torque_min: 0.0                  # N m
  torque_rate_max: 4.0e4   # [ROSCO] VS_MaxRat, N m/s
  torque_time_constant: 0.05       # ASSUMPTION s (simulator)
  ballast_columns: 3               # ASSUMPTION: three buoyancy cans (SpiderFLOAT legs)
  ballast_column_radius: 50.0      # ASSUMPTION m
  ballast_first_azimuth: 0.0       # ASSUMPTION: column 1 downwind
  ballast_moment_max: 1.5e8        # ASSUMPTION N m (about 300 t of water moved over 50 m)
  ballast_moment_rate_max: 5.0e5   # ASSUMPTION N m/s: full authority in 5 minutes
  ballast_time_constant: 60.0      # ASSUMPTION s (simulator): pumps settle in minutes
  ballast_water_max: 2.04e5        # ASSUMPTION kg: ballast_moment_max / (g 75 m)
  ballast_pump_rate_max: 680.0     # ASSUMPTION kg/s: ballast_moment_rate_max / (g 75 m)
  cable_count: 3                   # [NREL] the three OC3 catenary mooring lines (as if length-controlled)
  cable_first_azimuth: 3.141592653589793   # [NREL] line 1 upwind
  # The simulator's line model: an equivalent straight line along each catenary's fairlead-anchor chord.
  cable_fairlead_radius: 5.2       # [NREL] m
  cable_fairlead_height: -70.0     # [NREL] m (0.1 m above the pitch centre: the lines hardly pitch a spar)
  cable_anchor_radius: 853.87      # [NREL] m
  cable_anchor_depth: 320.0        # [NREL] m
  cable_axial_stiffness: 2.99e7    # N: the OC3 catenary's chord stiffness at rest (3.48e4 N/m) x l_0 - T_0 (static catenary, 698 N/m wet)
  cable_pretension: 9.7e5          # [NREL] N: fairlead tension at rest (static catenary)
  cable_tension_max: 1.0e7         # ASSUMPTION N
  cable_moment_per_length: -5.64e4 # N m per metre of DeltaL of a cable at azimuth 0: the line model at rest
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
    frequency: 1.5708   # [ROSCO] F_LPFCornerFreq, rad/s
    damping: 0.7
    notch: false
    notch_frequency: 3.35   # ASSUMPTION rad/s, unused (notch off)
    notch_beta_num: 0.0
    notch_beta_den: 0.25
  platform_rate:
    source: platform_motion        # the paper feeds back tower-top pitch rate, rigid tower here
    highpass_frequency: 0.01042    # [ROSCO] F_FlHighPassFreq, rad/s
    lowpass_frequency: 1.0         # rad/s, well above the 0.23 rad/s platform mode
  schedule:
    # generated by discon-py tune: pi_mode baseline, compensation none, 60 operating points
    pitch: [0.06347434643241176, 0.07695507891181459, 0.08868710772208657, 0.09924318967741329,
      0.10894351325368537, 0.11798938001560355, 0.1265145285906678, 0.13461376684935816,
      0.14235615558401868, 0.14979427980379056, 0.15697092865589987, 0.16392178275172276,
      0.17067702187276718, 0.17725774755975088, 0.18367756458568507, 0.18994870616993983,
      0.19608459893939295, 0.2020982229722391, 0.20799952750370448, 0.2137966195239833,
      0.2194988513246027, 0.2251142220268027, 0.23064753857341247, 0.23610215641200866,
      0.24148126006022702, 0.24678794006996285, 0.2520256265171841, 0.257198527912461,
      0.2623117529628197, 0.2673704494398349, 0.2723788528987615, 0.27733999430928025,
      0.2822556683819266, 0.28712689008549674, 0.2919543922488592, 0.29673875577803044,
      0.30148051405814846, 0.3061799516157214, 0.3108370039400453, 0.3154523977593321,
      0.32002778537735876, 0.3245655377792246, 0.3290685010387242, 0.33353965449428724,
      0.33798155672389707, 0.34239610876865045, 0.34678476638206457, 0.35114850995315505,
      0.3554877080196872, 0.3598024998760329, 0.3640928453351441, 0.3683572507514049,
      0.37259411838136625, 0.37680219354873956, 0.3809807356591417, 0.38512950440982086,
      0.3892484337013926, 0.39333739747191543, 0.3973967268554027, 0.40142728418409945]
    kp: [-0.004705739696348789, -0.004265534131351432, -0.003836016163923133, -0.0035265443386224165,
      -0.003290745722752368, -0.0031054145266708054, -0.002956682207543034, -0.0026857952073982014,
      -0.0025929146066598014, -0.002373556110468931, -0.002314284577552356, -0.002126766718814354,
      -0.002089295454726111, -0.0019247804495026606, -0.0017722373816375862,
      -0.0017587017947749393, -0.0016213782738236527, -0.0014916169650150736, -0.00149205856370582,
      -0.0013708536769919996, -0.0012554652714933836, -0.0011454358994508744,
      -0.0010406021729846974, -0.0010558987382479098, -0.0009584401625644948,
      -0.0008654514887862674, -0.0007763779632473662, -0.0006904420165407746,
      -0.0007156796502805635, -0.000632037607257495, -0.0005503674818557951,
      -0.0004707420618561685, -0.0003933180204615415, -0.00031822334287313285,
      -0.000348304979491766, -0.00027622459586945116, -0.00020648559023746032,
      -0.0001393262954460711, -7.482519208201422e-05, -1.2331491144632588e-05,
      4.873085403726266e-05, 1.2157404458728015e-05, 7.304844522190266e-05, 0.00013348104542642097,
      0.00019352595819622682, 0.0002531556309928008, 0.00031228043181470114, 0.0003707708978758648,
      0.00033605051046562665, 0.0003942924235622314, 0.00045077405684834865, 0.0005044123139461684,
      0.0005554616159782162, 0.0006042034961788218, 0.0006509451864581273, 0.00069599754136441,
      0.0007395675818858282, 0.0006952627797739277, 0.0007378206052101557, 0.000779857453447935]
    ki: [-0.00012133934195884329, -0.00012673493715068215, -0.00012417754445627995,
      -0.00012453861622039003, -0.0001268439471980731, -0.00013063668403928054,
      -0.00013564652651210131, -0.00012799164614718783, -0.0001345433882458938,
      -0.0001282197189266858, -0.00013590798076197513, -0.0001304475535424486,
      -0.00013912354823238294, -0.00013418868969078878, -0.0001296442581297015,
      -0.00013902267928670014, -0.0001347846182745161, -0.00013086850033291062,
      -0.00014094480219404163, -0.0001371422925795797, -0.00013362307202492436,
      -0.00013032597465971503, -0.00012720222481116505, -0.00013767066810534197,
      -0.00013457136328305392, -0.00013163575789644982, -0.00012886127399959317,
      -0.00012624581364078743, -0.00013715473575773112, -0.00013457172026453063,
      -0.00013210950715391662, -0.00012974426994238328, -0.00012745704709456955,
      -0.00012524300651753175, -0.00013639803922291228, -0.00013409895330381705,
      -0.00013187097347079437, -0.0001297111562263206, -0.00012762660078267961,
      -0.000125623061638313, -0.00012370296346239467, -0.00013503432807907803,
      -0.0001330948527422057, -0.0001312408530784081, -0.0001294497822298062,
      -0.00012770950839901028, -0.00012601067326215907, -0.0001243427885549799,
      -0.0001359466176433899, -0.00013414004362764673, -0.00013236377892748616,
      -0.00013062600660049967, -0.0001289248745960792, -0.0001272641458731314,
      -0.00012564902702523654, -0.00012408285209159362, -0.00012255095500423915,
      -0.00013412899033702686, -0.00013250956410765943, -0.0001309385795396131]
    kc_pitch: [0.0]
    kc_torque: [0.0]
    input_filter_frequency: 0.0
  torque:
    k_omega2: 2.31055   # [ROSCO] VS_Rgn2K, N m/(rad/s)^2 on the high-speed shaft
    region3_mode: constant_power   # [ROSCO] VS_ConstPower 1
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
    moment_max: 2.2e5              # the cable lines' authority at rest (a spar's lines meet it at its pitch centre)
  safety:
    overspeed_protection: true
    overspeed_ratio: 1.5           # above the study's 20 % threshold so the study sees the peaks
tuning:
  pi_mode: baseline
  omega_pi: 0.2   # [ROSCO] NREL 5 MW spar tuning omega_pc 0.2 rad/s
  zeta_pi: 1.0   # [ROSCO] zeta_pc 1.0
  omega_pi_detuned: 0.12           # rad/s, below omega_pi: the detuned controller
  zeta_pi_detuned: 1.0
  omega_pi_low: 0.2                # paper, scheduled detuning
  zeta_pi_low: 1.0
  omega_pi_high: 0.5
  zeta_pi_high: 0.7
  compensation: none
  m_beta: 0.5                      # paper, pitch compensation alone
  stability_rule: platform_damping # close all loops on eq:ss_model, keep the platform mode's damping >= platform_damping_min
  platform_damping_min: 0.05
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
