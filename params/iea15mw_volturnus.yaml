# IEA 15 MW reference turbine on the UMaine VolturnUS-S semi-submersible.
# Sources: [IEA] IEA Wind TCP Task 37, NREL/TP-5000-75698 (2020); [ROSCO] rosco 2.10.6
# Examples/Test_Cases/IEA-15-240-RWT/IEA-15-240-RWT-UMaineSemi_DISCON.IN (Apache-2.0);
# [REF] shared/reference/reference_turbines.md (RAFT one-DOF pitch equivalent).
# The cable and ballast actuators do not exist on VolturnUS-S: their features stay off here.
# Their geometry is the real platform's ([MODEL]: ROSCO 2.10.6's IEA-15-240-RWT-UMaineSemi
# OpenFAST model, HydroDyn columns and MoorDyn lines); their authority is an ASSUMPTION.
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
  pitch_quadratic_damping: 1.68e10  # [REF] HydroDyn AddBQuad of VolturnUS-S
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
  ballast_columns: 3               # [MODEL] the three outer columns (ballast water in them: ASSUMPTION)
  ballast_column_radius: 51.75     # [MODEL] column centres 51.75 m from the tower axis
  ballast_first_azimuth: 3.141592653589793   # [MODEL] column 1 upwind at (-51.75, 0); 2 and 3 at +-60 deg
  ballast_moment_max: 1.5e8        # ASSUMPTION N m (1.9 MN, about 200 t of water, in the upwind column)
  ballast_moment_rate_max: 5.0e5   # ASSUMPTION N m/s: full authority in 5 minutes
  ballast_time_constant: 60.0      # ASSUMPTION s (simulator): pumps settle in minutes
  cable_count: 3                   # [MODEL] the three catenary mooring lines, length-controlled at the fairlead
  cable_first_azimuth: 3.141592653589793   # [MODEL] line 1's fairlead upwind at (-58, 0, -14); lines 2, 3 at +-60 deg
  # Quasi-static MoorDyn perturbation in OpenFAST v5 (platform held at the 14 m/s mean offset, surge 15 m,
  # pitch 2.6 deg; each line +-1 m; moment of the fairlead forces about the platform reference point):
  # line 1 +9.84e5, lines 2 and 3 -2.91e5 N m per metre of lengthening; least-squares fit of c cos(a):
  cable_moment_per_length: -8.5e5  # [MODEL] N m/m (negative: lengthening a downwind catenary line pitches upwind)
  cable_length_min: -8.0           # ASSUMPTION m (a fairlead chain jack); MoorDyn allows -L/(2N) = -8.5 m at N = 50
  cable_length_max: 8.0            # ASSUMPTION m; MoorDyn allows L/N = 17 m at N = 50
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
    # generated by discon-py tune: pi_mode baseline, compensation none, 60 operating points
    pitch: [0.05503885087368212, 0.07066589444553677, 0.0836176046278737, 0.09500293243201526,
      0.10532321779168427, 0.11486048072120073, 0.12378596139387547, 0.13221938217065599,
      0.14024453107149992, 0.14792403993031855, 0.15530620520229854, 0.1624296957352,
      0.1693252186495749, 0.17601743885937138, 0.1825274332529762, 0.18887312097309605,
      0.19506990622992842, 0.20113032570992068, 0.2070650651893458, 0.21288396639928953,
      0.2185959090445494, 0.22420871325671904, 0.22972904193899205, 0.2351626247499098,
      0.24051458199551834, 0.24578966068628388, 0.2509923518189554, 0.25612685664194834,
      0.2611969044723821, 0.26620585553367404, 0.27115673415074093, 0.2760522023538866,
      0.28089464036569745, 0.2856863096057851, 0.2904293959852088, 0.29512589754879487,
      0.29977775177742716, 0.3043869278594785, 0.3089552667497638, 0.3134844040108892,
      0.3179758079515881, 0.3224308853184621, 0.3268508384490263, 0.33123663726499797,
      0.33558908774316376, 0.3399090836789197, 0.34419756671386603, 0.34845549098156325,
      0.3526838588805835, 0.3568838020364874, 0.3610563504740659, 0.3652023471056038,
      0.3693224791401334, 0.37341743844867276, 0.3774878281389322, 0.3815340604990891,
      0.38555644132118033, 0.38955534768631916, 0.3935312627051817, 0.39748467774137186]
    kp: [-1.9894564612285275, -1.614407527712121, -1.4029320311908209, -1.2584032275601684,
      -1.1489408116472826, -1.0607917888904281, -0.9869264147517983, -0.9232179288952268,
      -0.8671643791612834, -0.8171504554795701, -0.7719244088563164, -0.7306516567964305,
      -0.6926789831936079, -0.6575551365759683, -0.624847237036237, -0.5942215836712426,
      -0.565445774396875, -0.5383277082271949, -0.5126827709735632, -0.4883526805546618,
      -0.46518054739665854, -0.4430642036429777, -0.42195027392877443, -0.4017385074456773,
      -0.3823466790080701, -0.3637063551911271, -0.3457609439762084, -0.3284598728282032,
      -0.31177369559400875, -0.29565755621514006, -0.2800658263295248, -0.2649625380019686,
      -0.25031819805156064, -0.23611626687505805, -0.22233275479969428, -0.20894262198799413,
      -0.19591831738856863, -0.18323684046935157, -0.1708753659429758, -0.15881564514031415,
      -0.14704637700301404, -0.13556064596512737, -0.12434879666379334, -0.1134043039244104,
      -0.1027267510464327, -0.09230069969937237, -0.0821051604225305, -0.0721213615860061,
      -0.06233500050976393, -0.05273708591356455, -0.04331987233094162, -0.03407866818521845,
      -0.025011220662009198, -0.016117556811934122, -0.007397978730126256, 0.0011451035360848633,
      0.009519971660444779, 0.017737497254858042, 0.025808499870041825, 0.03374357549671295]
    ki: [-0.18877105362043411, -0.15295847788606654, -0.13341044845902397, -0.12044293834152756,
      -0.11089770606139361, -0.10340592132321763, -0.09727711693602566, -0.09211362415597599,
      -0.08766290170648135, -0.08376837829344824, -0.08031232736661918, -0.07721586733507553,
      -0.07441146739070394, -0.07185725226243361, -0.06951557532666006, -0.0673568652017547,
      -0.06535789952684212, -0.06349626916602452, -0.06175771782642265, -0.060130708197866964,
      -0.058601861772617204, -0.05716131255668552, -0.055801131465645866, -0.05451249565294766,
      -0.05328894816847663, -0.052125668655180396, -0.051018898794158406, -0.04996430955955175,
      -0.048958117719047525, -0.04799670165862593, -0.04707562595086918, -0.04619136433768745,
      -0.045341241979346934, -0.04452466932788958, -0.043739552381880924, -0.04298390376361204,
      -0.04225658690008073, -0.04155649990986597, -0.04088133725310912, -0.04022902839539923,
      -0.03959853389500448, -0.03898905452491801, -0.038398538999640595, -0.03782533519677098,
      -0.037269251306363105, -0.03673044170433439, -0.036207843657666196, -0.035700655074658076,
      -0.035209024239197494, -0.03473300845442403, -0.03427096638611006, -0.03382143589106318,
      -0.033383733629065174, -0.032958245679284216, -0.03254370094222327, -0.03213898808425027,
      -0.03174346472913098, -0.03135774324585976, -0.030981509095277616, -0.030614299379441684]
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
    moment_max: 1.0e7              # the cables' authority: 8 m x 1.5 x 8.5e5 N m/m (least-norm allocation)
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
  ballast_settling_time: 720.0     # 2 % settling; >= 674 s attainable with the 120 s heel average
interface:
  stc_group_size: 25               # OpenFAST v5
  ballast_first_stc_group: 1
  cable_first_channel: 1
  log: false
  log_decimation: 1
