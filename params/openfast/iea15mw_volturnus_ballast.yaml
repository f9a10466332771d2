# IEA 15 MW on VolturnUS-S with the ballast loop on, for flying in OpenFAST (discon-py openfast).
# Base controller: params/iea15mw_volturnus.yaml with controller.features.pitch_compensation true and
# controller.schedule.kc_pitch [-9.1984] s = ROSCO's Fl_Kp for this model (as discon-py convert maps it) (Fl_Mode 2, rotational platform
# velocity), its platform-rate low-pass controller.platform_rate.lowpass_frequency 0.213 rad/s
# (F_FlCornerFreq) and constant torque above rated (controller.torque.region3_mode constant_torque,
# ROSCO's VS_ConstPower 0).
# Ballast: controller.features.ballast_control true; controller.ballast.average_time_constant 20 s and
# actuators.ballast_moment_rate_max 2e6 N m/s (ASSUMPTION: a short settling time so a steady OpenFAST case settles
# in a few hundred seconds); controller.ballast.integral_gain = 5.06179e+07 N m/(rad s) from
# tune_ballast(platform.pitch_stiffness, 20 s, 150 s settling).
turbine: {name: IEA 15 MW on VolturnUS-S, rotor_radius: 120.0, hub_height: 150.0, gearbox_ratio: 1.0,
  rotor_inertia: 310600000.0, generator_inertia: 0.0, generator_efficiency: 0.95756, rated_rotor_speed: 0.79168,
  min_rotor_speed: 0.5236, rated_generator_torque: 19786800.0, rated_power: 15000000.0, rated_wind_speed: 10.74,
  cut_in_wind_speed: 3.0, cut_out_wind_speed: 25.0, air_density: 1.225, performance_table: ../../src/discon_py/data/Cp_Ct_Cq.IEA15MW.txt}
platform: {pitch_inertia: 54300000000.0, pitch_damping: 770000000.0, pitch_stiffness: 3030000000.0, thrust_lever: 156.0, pitch_stiffness_includes_lines: true,
  pitch_quadratic_damping: 16800000000.0, tower_base_height: 15.0, rna_mass: 1017000.0, tower_mass: 1263000.0}
actuators: {pitch_min: 0.0, pitch_max: 1.5708, pitch_rate_max: 0.0349, pitch_actuator_frequency: 10.0,
  pitch_actuator_damping: 0.7, torque_max_ratio: 1.2, torque_min: 0.0, torque_rate_max: 4500000.0, torque_time_constant: 0.05,
  ballast_columns: 3, ballast_column_radius: 51.75, ballast_first_azimuth: 3.141592653589793, ballast_moment_max: 150000000.0,
  ballast_moment_rate_max: 2000000.0, ballast_time_constant: 60.0, cable_count: 3, cable_first_azimuth: 3.141592653589793,
  cable_moment_per_length: -850000.0, cable_length_min: -8.0, cable_length_max: 8.0, cable_length_rate_max: 0.5,
  cable_time_constant: 2.0, cable_fairlead_radius: 58.0, cable_fairlead_height: -14.0, cable_anchor_radius: 837.6,
  cable_anchor_depth: 200.0, cable_axial_stiffness: null, cable_pretension: 2460000.0, cable_tension_max: 13000000.0}
controller:
  features: {pitch_compensation: true, torque_compensation: false, ballast_control: true, cable_control: false}
  speed_filter: {order: 1, frequency: 1.0081, damping: 0.7, notch: false, notch_frequency: 2.0, notch_beta_num: 0.0,
    notch_beta_den: 0.25}
  platform_rate: {source: platform_motion, highpass_frequency: 0.01042, lowpass_frequency: 0.213, lowpass_damping: 1.0,
    integration: trapezoidal}
  schedule:
    pitch: [0.05503885087368212, 0.07066589444553677, 0.0836176046278737, 0.09500293243201526, 0.10532321779168427,
      0.11486048072120073, 0.12378596139387547, 0.13221938217065599, 0.14024453107149992, 0.14792403993031855,
      0.15530620520229854, 0.1624296957352, 0.1693252186495749, 0.17601743885937138, 0.1825274332529762,
      0.18887312097309605, 0.19506990622992842, 0.20113032570992068, 0.2070650651893458, 0.21288396639928953,
      0.2185959090445494, 0.22420871325671904, 0.22972904193899205, 0.2351626247499098, 0.24051458199551834,
      0.24578966068628388, 0.2509923518189554, 0.25612685664194834, 0.2611969044723821, 0.26620585553367404,
      0.27115673415074093, 0.2760522023538866, 0.28089464036569745, 0.2856863096057851, 0.2904293959852088,
      0.29512589754879487, 0.29977775177742716, 0.3043869278594785, 0.3089552667497638, 0.3134844040108892,
      0.3179758079515881, 0.3224308853184621, 0.3268508384490263, 0.33123663726499797, 0.33558908774316376,
      0.3399090836789197, 0.34419756671386603, 0.34845549098156325, 0.3526838588805835, 0.3568838020364874,
      0.3610563504740659, 0.3652023471056038, 0.3693224791401334, 0.37341743844867276, 0.3774878281389322,
      0.3815340604990891, 0.38555644132118033, 0.38955534768631916, 0.3935312627051817, 0.39748467774137186]
    kp: [-1.9894564612285275, -1.614407527712121, -1.4029320311908209, -1.2584032275601684, -1.1489408116472826,
      -1.0607917888904281, -0.9869264147517983, -0.9232179288952268, -0.8671643791612834, -0.8171504554795701,
      -0.7719244088563164, -0.7306516567964305, -0.6926789831936079, -0.6575551365759683, -0.624847237036237,
      -0.5942215836712426, -0.565445774396875, -0.5383277082271949, -0.5126827709735632, -0.4883526805546618,
      -0.46518054739665854, -0.4430642036429777, -0.42195027392877443, -0.4017385074456773, -0.3823466790080701,
      -0.3637063551911271, -0.3457609439762084, -0.3284598728282032, -0.31177369559400875, -0.29565755621514006,
      -0.2800658263295248, -0.2649625380019686, -0.25031819805156064, -0.23611626687505805, -0.22233275479969428,
      -0.20894262198799413, -0.19591831738856863, -0.18323684046935157, -0.1708753659429758, -0.15881564514031415,
      -0.14704637700301404, -0.13556064596512737, -0.12434879666379334, -0.1134043039244104, -0.1027267510464327,
      -0.09230069969937237, -0.0821051604225305, -0.0721213615860061, -0.06233500050976393, -0.05273708591356455,
      -0.04331987233094162, -0.03407866818521845, -0.025011220662009198, -0.016117556811934122, -0.007397978730126256,
      0.0011451035360848633, 0.009519971660444779, 0.017737497254858042, 0.025808499870041825, 0.03374357549671295]
    ki: [-0.18877105362043411, -0.15295847788606654, -0.13341044845902397, -0.12044293834152756, -0.11089770606139361,
      -0.10340592132321763, -0.09727711693602566, -0.09211362415597599, -0.08766290170648135, -0.08376837829344824,
      -0.08031232736661918, -0.07721586733507553, -0.07441146739070394, -0.07185725226243361, -0.06951557532666006,
      -0.0673568652017547, -0.06535789952684212, -0.06349626916602452, -0.06175771782642265, -0.060130708197866964,
      -0.058601861772617204, -0.05716131255668552, -0.055801131465645866, -0.05451249565294766, -0.05328894816847663,
      -0.052125668655180396, -0.051018898794158406, -0.04996430955955175, -0.048958117719047525, -0.04799670165862593,
      -0.04707562595086918, -0.04619136433768745, -0.045341241979346934, -0.04452466932788958, -0.043739552381880924,
      -0.04298390376361204, -0.04225658690008073, -0.04155649990986597, -0.04088133725310912, -0.04022902839539923,
      -0.03959853389500448, -0.03898905452491801, -0.038398538999640595, -0.03782533519677098, -0.037269251306363105,
      -0.03673044170433439, -0.036207843657666196, -0.035700655074658076, -0.035209024239197494, -0.03473300845442403,
      -0.03427096638611006, -0.03382143589106318, -0.033383733629065174, -0.032958245679284216, -0.03254370094222327,
      -0.03213898808425027, -0.03174346472913098, -0.03135774324585976, -0.030981509095277616, -0.030614299379441684]
    kc_pitch: [-9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984,
      -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984,
      -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984,
      -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984,
      -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984,
      -9.1984]
    kc_torque: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
      0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
      0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
      0.0, 0.0]
    input_filter_frequency: 0.0
    input_filter_order: 1
    input_filter_damping: 0.7
  torque: {k_omega2: 32805200.0, region3_mode: constant_torque, region3_pitch_margin: 0.0174533, region3_hysteresis: 0.0087266,
    law: k_omega2, transition_kp: 0.0, transition_ki: 0.0, transition_torque_max_ratio: 1.0}
  setpoint_smoother: {enabled: false, torque_gain: 1.0, pitch_gain: 0.001, frequency: 0.6283, first_call_power: measured}
  initialisation: {first_call: step}
  ballast: {average_time_constant: 20.0, integral_gain: 50617863.27334273, target_pitch: 0.0}
  cable: {kp: 0.0, ki: 0.0, kd: 0.0, derivative_time_constant: 0.5, moment_max: 10000000.0}
  safety: {overspeed_protection: true, overspeed_ratio: 1.5}
tuning: {pi_mode: baseline, omega_pi: 0.2, zeta_pi: 1.0, omega_pi_detuned: 0.2, zeta_pi_detuned: 1.0,
  omega_pi_low: 0.2, zeta_pi_low: 1.0, omega_pi_high: 0.5, zeta_pi_high: 0.7, compensation: none, m_beta: 0.5,
  phi_dot_max: 0.0174533, wind_speed_min: 11.0, wind_speed_max: 25.0, operating_points: 60, cable_bandwidth: 1.0,
  cable_damping: 0.7, ballast_settling_time: 720.0, speed_filter_frequency_ratio: 10.0}
interface: {stc_group_size: 25, ballast_first_stc_group: 1, cable_first_channel: 1, log: false, log_decimation: 1}
