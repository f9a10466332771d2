# Controller designed by `discon-py init` on the plant ../iea15mw_volturnus.plant.yaml
# (provenance.design: the objective, the training winds, every derived and chosen value, the optimizer's trace; do not edit by hand)
turbine: {name: IEA-15-240-RWT-UMaineSemi, rotor_radius: 120.97, hub_height: 150.00008534861206, gearbox_ratio: 1.0,
  rotor_inertia: 352383195.64544725, generator_inertia: 1836784.0, generator_efficiency: 0.95756, rated_rotor_speed: 0.79168,
  min_rotor_speed: 0.5236, rated_generator_torque: 19786800.0, rated_power: 15000000.0, rated_wind_speed: 10.575344362052814,
  cut_in_wind_speed: 3.0, cut_out_wind_speed: 25.0, air_density: 1.225, shaft_tilt: 0.10471975511965978,
  rotor_overhang: 12.03172589016537, performance_table: ../data/Cp_Ct_Cq.IEA15MW.txt}
platform: {pitch_inertia: 55611101962.84381, pitch_damping: 0.0, pitch_stiffness: 2826759911.951564, pitch_stiffness_includes_lines: true,
  thrust_lever: 154.57711321003882, pitch_quadratic_damping: 36955281714.11714, tower_base_height: 15.0,
  rna_mass: 947784.9809066091, tower_mass: 1466657.2324532112, rna_weight_moment: -64998068.59647939,
  shear_moment_radius: 50.3860867695124, rotor_tilt_moment: -2677276.7155132606, tower_centre_height: 58.186875959990445,
  tower_second_moment: 4160344318.530978, pitch_moment_offset: 7966378.3743374115, surge_mass: 32894956.21335982,
  surge_pitch_mass: 0.0, surge_stiffness: 75716.94942799243, surge_cubic_stiffness: 62.283240119577485,
  surge_pitch_stiffness: 2201585.2471949817, surge_damping: 55732.10220612902, surge_quadratic_damping: 983819.2301227509,
  tower_modal_mass: 1245559.594510744, tower_participation_mass: 1259811.8842698012, tower_participation_moment: 183668679.10336542,
  tower_frequency: 2.2050406922241508, tower_damping_ratio: 0.01, tower_drag_area: 531.4270285704085,
  tower_drag_height: 83.4079590077065, wave_height: 1.1, wave_peak_period: 8.52, wave_peak_shape: 0.0,
  wave_excitation_file: ../data/IEA-15-240-RWT-UMaineSemi.heading0.3, wave_length_scale: 1.0, water_density: 1025.0}
actuators: {pitch_min: 0.0, pitch_max: 1.57, pitch_floor: 0.0, pitch_rate_max: 0.0349, pitch_actuator_frequency: 10.0,
  pitch_actuator_damping: 0.7, torque_max_ratio: 1.09999595690056, torque_min: 0.0, torque_rate_max: 4500000.0,
  torque_time_constant: 0.05, ballast_columns: 3, ballast_column_radius: 50.0, ballast_first_azimuth: 0.0,
  ballast_moment_max: 0.0, ballast_moment_rate_max: 0.0, ballast_time_constant: 60.0, ballast_water_max: null,
  ballast_pump_rate_max: null, cable_count: 3, cable_first_azimuth: 3.141592653589793, cable_moment_per_length: -1060000.3261526842,
  cable_length_min: -1.0, cable_length_max: 1.0, cable_length_rate_max: 0.5, cable_time_constant: 1.0,
  cable_fairlead_radius: 58.0, cable_fairlead_height: -14.0, cable_anchor_radius: 837.6, cable_anchor_depth: 200.0,
  cable_axial_stiffness: 100000000.0, cable_pretension: 2437555.3016519416, cable_tension_max: 10000000.0}
controller:
  features: {pitch_compensation: true, torque_compensation: true, ballast_control: false, cable_control: false}
  speed_filter:
    order: 2
    frequency: 1.1025203461120754
    damping: 0.7
    notch: false
    notch_frequency: 1.0
    notch_beta_num: 0.0
    notch_beta_den: 0.25
    extra_notch_frequencies: []
    extra_notch_beta_num: []
    extra_notch_beta_den: []
  platform_rate:
    source: nacelle_acceleration
    highpass_frequency: 0.011272849676263687
    lowpass_frequency: 0.22545699352527374
    lowpass_damping: 1.0
    integration: backward_euler
    notch_frequencies: [3.355]
    notch_beta_num: [0.0]
    notch_beta_den: [0.25]
  schedule:
    pitch: [0.04577081615298668, 0.0640600699881562, 0.07823978455384188, 0.09036186157775547, 0.10118276861204695,
      0.11108333841507942, 0.12028774435148415, 0.1289406041522753, 0.13714363466575985, 0.14497059533457368,
      0.15247692022605952, 0.15970602471461437, 0.16669283703368426, 0.17346524283149584, 0.18004603452437,
      0.18645450832489396, 0.19270729995548425, 0.19881870227502715, 0.20480026158088116, 0.21066204091524132,
      0.2164132968167371, 0.22206228852464774, 0.22761640085906767, 0.23308191005355686, 0.23846411286194433,
      0.24376783643767383, 0.24899761839322246, 0.2541577768194717, 0.25925230071207017, 0.2642847448668484,
      0.2692582702465871, 0.2741756764795312, 0.27903944753450194, 0.28385186339237445, 0.2886151696258151,
      0.2933314269576117, 0.29800254198743736, 0.302630430600785, 0.3072169905170317, 0.31176393551509796,
      0.3162727939353541, 0.3207450192333503, 0.32518193719748256, 0.3295846260452777, 0.33395396355256585,
      0.33829078935684265, 0.34259598450203105, 0.3468704431919042, 0.35111509504318567, 0.3553310143464179,
      0.3595192990485256, 0.36368087237615665, 0.36781648268446465, 0.3719268229587135, 0.3760125760722458,
      0.38007424535428885, 0.3841121618031296, 0.38812662353865424, 0.39211806351064327, 0.3960869422024479]
    kp: [-2.001252615310094, -1.4836157445186888, -1.2490695607930937, -1.101602831806399, -0.9943501590371946,
      -0.9103814253578054, -0.840860911472868, -0.7817035388921693, -0.7299558465204292, -0.6840217882268957,
      -0.6426705457178395, -0.6050664106251569, -0.5705181994242271, -0.538592631620778, -0.5089332387780158,
      -0.48120068824731055, -0.4551486768990816, -0.43057790962404274, -0.40736094495031516, -0.385350703885875,
      -0.36440462410046764, -0.3444067578640795, -0.3252779950406917, -0.3069746907199524, -0.28942074533395634,
      -0.2725493984607159, -0.2563047066282, -0.24063718003463788, -0.22550412328548766, -0.21088361878222017,
      -0.19673775417749273, -0.18303272114208102, -0.16974017741473035, -0.1568403124551863, -0.1443150632086806,
      -0.13214197608703426, -0.12029843352309925, -0.10876161833018719, -0.09751047192290359, -0.08652765362658581,
      -0.07580031682322666, -0.06532176135769166, -0.05508504870648638, -0.045084746457115736, -0.03531784554317536,
      -0.025781949714567532, -0.016458878568679298, -0.007329756977420521, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
      0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    ki: [-0.11053765507778743, -0.08122998278918862, -0.06850741410837381, -0.06080666840858135, -0.05539415724061382,
      -0.051297177598566945, -0.0480007386789201, -0.045273300173378446, -0.04294798160278299, -0.040932349686565214,
      -0.03915655733198943, -0.037575939066924094, -0.036152790513223045, -0.03486122712977028, -0.033682093411333845,
      -0.03259862277888858, -0.03159868976510165, -0.030670603835405305, -0.029805280128522793, -0.028996778140343855,
      -0.028238925482586597, -0.027526217740585897, -0.026854405321429402, -0.026219271811441184, -0.02561704771069777,
      -0.025045033350100263, -0.02450125201701484, -0.02398376398248596, -0.023490489762965888, -0.023019711706055684,
      -0.022569441584462602, -0.022137769656886234, -0.021723147258326123, -0.021324917446049103, -0.02094245015172367,
      -0.020574547635339044, -0.02022040104803784, -0.01987972447550578, -0.019551565349578307, -0.019234864393006246,
      -0.01892882899496364, -0.018633314913700877, -0.018347393569934978, -0.018070162400178173, -0.017801078211671054,
      -0.0175403759304531, -0.017287593511275318, -0.017042296668896794, -0.016804298167893725, -0.016573996411951196,
      -0.016350754526578214, -0.01613383047564631, -0.015922641322740936, -0.015717416667305372, -0.015517739891921714,
      -0.015322991772676887, -0.01513269827123839, -0.014946969059727984, -0.014765863350470134, -0.014589120203740974]
    kc_pitch: [-39.07006221084201, -22.16380894848887, -17.521562578229368, -16.487655160739745, -15.924500819131364,
      -15.013393582662198, -14.61502907112541, -14.073587938404577, -13.645058827445279, -13.300838116815097,
      -13.019917911219501, -12.790088602219502, -12.379711509218598, -12.228815319211233, -12.104013014376568,
      -11.79795671907399, -11.71961305994168, -11.462260240555192, -11.22490289959346, -11.192798324932104,
      -10.987095028658246, -10.796465285012326, -10.796634070671429, -10.627588581525227, -10.468410785954179,
      -10.48813766559888, -10.34456418119172, -10.20931290512514, -10.081640079446993, -9.960629236174757,
      -10.005159237237264, -9.893632883846347, -9.78688087070294, -9.684728714523763, -9.586991513164929,
      -9.493246382411856, -9.553544371641506, -9.490551118853148, -9.406779014853184, -9.326350920298081,
      -9.248947174908652, -9.174509113333377, -9.102552190966687, -9.032600223345609, -8.964348133953099,
      -8.897908620198576, -8.833302639594091, -8.907082197908421, -8.845457433271283, -8.78624213069621,
      -8.729157544460445, -8.6738226950909, -8.61991698116592, -8.567541553777259, -8.516426949664348,
      -8.466179070506255, -8.416510446567502, -8.367622864966098, -8.319705445594177, -8.272766651581374]
    kc_torque: [113365380.75893955, 113365380.75893956, 113365380.75893955, 113365380.75893955, 113365380.75893956,
      113365380.75893955, 113365380.75893955, 113365380.75893958, 113365380.75893956, 113365380.75893956,
      113365380.75893956, 113365380.75893955, 113365380.75893956, 113365380.75893955, 113365380.75893955,
      113365380.75893956, 113365380.75893955, 113365380.75893956, 113365380.75893955, 113365380.75893956,
      113365380.75893956, 113365380.75893956, 113365380.75893955, 113365380.75893955, 113365380.75893956,
      113365380.75893955, 113365380.75893956, 113365380.75893956, 113365380.75893958, 113365380.75893956,
      113365380.75893956, 113365380.75893956, 113365380.75893956, 113365380.75893956, 113365380.75893955,
      113365380.75893955, 113365380.75893955, 113365380.75893956, 113365380.75893955, 113365380.75893955,
      113365380.75893956, 113365380.75893956, 113365380.75893956, 113365380.75893956, 113365380.75893955,
      113365380.75893956, 113365380.75893956, 113365380.75893956, 113365380.75893956, 113365380.75893956,
      113365380.75893956, 113365380.75893955, 113365380.75893956, 113365380.75893956, 113365380.75893956,
      113365380.75893956, 113365380.75893956, 113365380.75893956, 113365380.75893956, 113365380.75893955]
    compensation_ramp_start: 8.887195423844494
    compensation_ramp_end: 11.182915257883842
    input_filter_frequency: 0.27563008652801885
    input_filter_order: 2
    input_filter_damping: 0.7
  torque: {k_omega2: 35593496.55943754, region3_mode: constant_torque, region3_pitch_margin: 0.01745,
    region3_hysteresis: 0.0, region3_min_speed_ratio: 0.8, law: tsr_tracking, transition_kp: -51456392.00350962,
    transition_ki: -3274572.4719549306, reference_speed: null, tsr_reference: wind_estimate, tsr_optimal: 8.7,
    tsr_reference_frequency: 0.09614811547752898, transition_torque_max_ratio: 1.0}
  setpoint_smoother: {enabled: true, torque_gain: 1.0, pitch_gain: 0.05, frequency: 0.6283, first_call_power: rosco}
  wind_estimator:
    mode: extended_kalman
    frequency: 0.20944
    hub_wind_frequency: 0.020943999999999997
    gamma: 0.0
    pole_wind_speeds: [3.0, 3.564102564102564, 4.128205128205128, 4.6923076923076925, 5.256410256410256,
      5.82051282051282, 6.384615384615385, 6.948717948717949, 7.512820512820513, 8.076923076923077, 8.64102564102564,
      9.205128205128204, 9.76923076923077, 10.333333333333332, 10.897435897435898, 11.461538461538462,
      12.025641025641026, 12.58974358974359, 13.153846153846153, 13.717948717948717, 14.282051282051281,
      14.846153846153847, 15.41025641025641, 15.974358974358974, 16.53846153846154, 17.102564102564102,
      17.666666666666664, 18.23076923076923, 18.794871794871796, 19.358974358974358, 19.923076923076923,
      20.487179487179485, 21.05128205128205, 21.615384615384617, 22.17948717948718, 22.743589743589745,
      23.307692307692307, 23.871794871794872, 24.435897435897434, 25.0]
    poles: [-0.0152865868338165, -0.01917032003079135, -0.0241370594076083, -0.03035821619527716, -0.03833063231346402,
      -0.04813104653176569, -0.053092642827413106, -0.05341751009725143, -0.054071862048794224, -0.05813186534256037,
      -0.0621918686363265, -0.06625187193009256, -0.07031187522385875, -0.07437187851762483, -0.05360137151320109,
      -0.0542374249863464, -0.06147660018804205, -0.07139164019340845, -0.0829634064420592, -0.09572170013929124,
      -0.10940058906511413, -0.12390665878677758, -0.13907510089741343, -0.1549124302317524, -0.1713403575472432,
      -0.18829677821526497, -0.20581811004134143, -0.22384564633613996, -0.2423499577613374, -0.26130742539838653,
      -0.28073822937063087, -0.30066403222011984, -0.3210400340019941, -0.34177670019621276, -0.36286208040237616,
      -0.38439005967690054, -0.40636470198801694, -0.42871973491327653, -0.45135942554388175, -0.47429527368869845]
    turbulence_length_ratio: 6.0
    turbulence_intensity: 0.18
    speed_process_noise: 1.0e-05
    mean_wind_process_noise: 0.006666666666666667
    measurement_noise: 0.02
  peak_shaving:
    enabled: true
    wind_speeds: [3.0, 3.564102564102564, 4.128205128205128, 4.6923076923076925, 5.256410256410256, 5.82051282051282,
      6.384615384615385, 6.948717948717949, 7.512820512820513, 8.076923076923077, 8.64102564102564, 9.205128205128204,
      9.76923076923077, 10.333333333333332, 10.897435897435898, 11.461538461538462, 12.025641025641026,
      12.58974358974359, 13.153846153846153, 13.717948717948717, 14.282051282051281, 14.846153846153847,
      15.41025641025641, 15.974358974358974, 16.53846153846154, 17.102564102564102, 17.666666666666664,
      18.23076923076923, 18.794871794871796, 19.358974358974358, 19.923076923076923, 20.487179487179485,
      21.05128205128205, 21.615384615384617, 22.17948717948718, 22.743589743589745, 23.307692307692307,
      23.871794871794872, 24.435897435897434, 25.0]
    pitch_min: [0.06, 0.06, 0.06, 0.055, 0.045, 0.0325, 0.0175, 0.0025, 0.0, 0.0, 0.0, 0.0, 0.01094272273907139,
      0.038623673576672235, 0.061545637571731204, 0.07387268938339014, 0.08561248540067914, 0.09692238868306594,
      0.10789585642193827, 0.11859413837760346, 0.12906169715576576, 0.13932879846310264, 0.14942181863503673,
      0.15936114335273655, 0.16916161131345325, 0.17883697486390543, 0.18840065433191988, 0.1978612626805265,
      0.2072249925359626, 0.2165016851644746, 0.22569701104790663, 0.23481310403767142, 0.24385493251959223,
      0.2528292219311613, 0.2617380394250566, 0.27058091991018096, 0.27935921102354766, 0.28807790126295596,
      0.29674067008893434, 0.30534746459778317]
  pitch_actuator: {model: second_order, frequency: 1.5708, damping: 0.707}
  ipc: {mode: none, ramp_start_wind_speed: 0.0, ramp_end_wind_speed: 0.0, kp_1p: 0.0, kp_2p: 0.0, ki_1p: 0.0,
    ki_2p: 0.0, azimuth_offset_1p: 0.0, azimuth_offset_2p: 0.0, integral_limit: 0.0, saturation: none,
    actuator_frequency: 0.0, moment_filter_damping: 0.7}
  flaps: {mode: none, kp: 0.0, ki: 0.0, return_gain: 2.864788975654116, max_angle: 0.1745, lowpass_frequency: 0.0,
    lowpass_damping: 1.0, highpass_frequency: 0.1, moment_notch: false}
  initialisation: {first_call: hold}
  ballast: {average_time_constant: 120.0, integral_gain: 9212408.217256071, target_pitch: 0.0}
  cable: {kp: 18980621577.66861, ki: 12443680463.070255, kd: 60011353982.61676, derivative_time_constant: 0.15033539289680645,
    moment_max: 0.0}
  safety: {overspeed_protection: false, overspeed_ratio: 1.5, stall_speed_ratio: 0.1}
tuning: {pi_mode: baseline, omega_pi: 0.13141821076868515, zeta_pi: 1.399582273180788, omega_pi_detuned: 0.2,
  zeta_pi_detuned: 1.0, omega_pi_low: 0.2, zeta_pi_low: 1.0, omega_pi_high: 0.5, zeta_pi_high: 0.7, compensation: dual,
  m_beta: -0.12342917413455323, stability_rule: platform_damping, platform_damping_min: 0.05, m_beta_min: -4.0,
  rate_lowpass_frequency: null, omega_pi_floor: 0.03, phi_dot_max: 0.0174533, wind_speed_min: null, wind_speed_max: null,
  operating_points: 60, cable_bandwidth: 1.0, cable_damping: 0.7, ballast_settling_time: 720.0, speed_filter_frequency_ratio: 10.0,
  peak_shaving_thrust_ratio: 0.8011687428562855, peak_shaving_points: 40}
interface: {stc_group_size: 25, ballast_first_stc_group: 1, cable_first_channel: 1, log: false, log_decimation: 1}
provenance:
  generated_by: discon-py init
  model: ../../.venv/lib/python3.11/site-packages/Examples/Test_Cases/IEA-15-240-RWT/IEA-15-240-RWT-UMaineSemi/IEA-15-240-RWT-UMaineSemi.fst
  openfast: This program is licensed under Apache License Version 2.0 and comes with ABSOLUTELY NO WARRANTY.
  training_cases:
  - {wind_speed: 15.863017, wind: steady}
  - {wind_speed: 4.0, seed: 101, use: design (built-in simulator wind)}
  - {wind_speed: 4.0, seed: 102, use: design (built-in simulator wind)}
  - {wind_speed: 6.0, seed: 101, use: design (built-in simulator wind)}
  - {wind_speed: 6.0, seed: 102, use: design (built-in simulator wind)}
  - {wind_speed: 8.0, seed: 101, use: design (built-in simulator wind)}
  - {wind_speed: 8.0, seed: 102, use: design (built-in simulator wind)}
  - {wind_speed: 10.0, seed: 101, use: design (built-in simulator wind)}
  - {wind_speed: 10.0, seed: 102, use: design (built-in simulator wind)}
  - {wind_speed: 12.0, seed: 101, use: design (built-in simulator wind)}
  - {wind_speed: 12.0, seed: 102, use: design (built-in simulator wind)}
  - {wind_speed: 14.0, seed: 101, use: design (built-in simulator wind)}
  - {wind_speed: 14.0, seed: 102, use: design (built-in simulator wind)}
  - {wind_speed: 16.0, seed: 101, use: design (built-in simulator wind)}
  - {wind_speed: 16.0, seed: 102, use: design (built-in simulator wind)}
  - {wind_speed: 18.0, seed: 101, use: design (built-in simulator wind)}
  - {wind_speed: 18.0, seed: 102, use: design (built-in simulator wind)}
  - {wind_speed: 20.0, seed: 101, use: design (built-in simulator wind)}
  - {wind_speed: 20.0, seed: 102, use: design (built-in simulator wind)}
  - {wind_speed: 22.0, seed: 101, use: design (built-in simulator wind)}
  - {wind_speed: 22.0, seed: 102, use: design (built-in simulator wind)}
  - {wind_speed: 24.0, seed: 101, use: design (built-in simulator wind)}
  - {wind_speed: 24.0, seed: 102, use: design (built-in simulator wind)}
  not_identified: []
  runs:
  - {run: held_sp0_000_pp0_000, key: a6676bf3674818361a355aae7716b81e798919a6f8d008ef7c016ebe45665e80,
    tmax: 1.0}
  - {run: held_sp5_000_pp0_000, key: 86ab7eb9e7bd915edbd3295197e799f3fa4a98ff97e44e9a219364157ffa8190,
    tmax: 1.0}
  - {run: held_sp10_000_pp0_000, key: d3f9f43bc37e75e14ac68b8aad87ba1b7f3d43964640db151f2dad277add9e1d,
    tmax: 1.0}
  - {run: held_sp15_000_pp0_000, key: 96c3508eb0645e3b60807eb6297737258bebf4ceba839a43f096d9cf28c003a2,
    tmax: 1.0}
  - {run: held_sp20_000_pp0_000, key: fc9f680461bdc1f757c8885afb21e2ebee29bad71c0bb8577ae1eedeadee7e33,
    tmax: 1.0}
  - {run: held_sp25_000_pp0_000, key: 9bb1af9512a93c14dc6df2b8fd24132dfc03a2e122dcd9e84458f2b74f6bc156,
    tmax: 1.0}
  - {run: held_sp15_032_pp2_021, key: 8103cf6e664d1370f6b8bfc05f5137d9620478a50c8d8d798e787c10ea563696,
    tmax: 1.0}
  - {run: held_sp13_032_pp2_021, key: 523f7da4150bfbde11180cb3f67288f0b6d5fe6d04b3345d740ed2929bbf64fc,
    tmax: 1.0}
  - {run: held_sp14_032_pp2_521, key: 7778101498364e2eabbc474f1213c36ad047d86253781c0f68b8fa7144a0c28d,
    tmax: 1.0}
  - {run: held_sp14_032_pp1_521, key: 2e0357dda8c17ef2ad5fd4c96e20c6a7c91a43ef6982caee817f973e8d241fb9,
    tmax: 1.0}
  - {run: decay_pitch, key: 75417d42f9e3c8bf4f4b1fe3966d5c2bc6af09a7c23f9052c68d74184da4fc0d, tmax: 200.0}
  - {run: decay_surge, key: c53e3f1bbfb5a3b5f88418c7bdc4cfc861007d5d18e5a3ac115e82fc67d85701, tmax: 600.0}
  - {run: held_sp14_032_pp2_021_L1p1_000, key: 6d2b1f23eafa81e40c6de75ee864114e2ed5336f87e3b8ff3eb2806421fd9b6e,
    tmax: 1.0}
  - {run: held_sp14_032_pp2_021_L1m1_000, key: a9d8d68d0dafd1e968614760a4ad77ffecd68a58ce63d985ea6145ed0b3cbe58,
    tmax: 1.0}
  - {run: held_sp14_032_pp2_021_L2p1_000, key: 3909d676b33798609c8db8fcf935c5eda223120f09cd581d800e4485b4b6b7c3,
    tmax: 1.0}
  - {run: held_sp14_032_pp2_021_L2m1_000, key: 814842c65ae81d268b6c8efbc05832cc806ee2e3043e7b6189224f1f4d3ae4db,
    tmax: 1.0}
  - {run: held_sp14_032_pp2_021_L3p1_000, key: 44ffda7f06a92639fe0fc29f5e28652d3324d6e845a7deb1e2967904a0771e77,
    tmax: 1.0}
  - {run: held_sp14_032_pp2_021_L3m1_000, key: 03f8c94f5e07877be0e27e116aa3af3837fac0458dafe1e3cd99e687ca69e052,
    tmax: 1.0}
  - {run: steady_15_863ms_shear0_000, key: 09428ce78daad0e2a8f38cc80bec8c5df7a7198a9e3622003ca7c4a81be32f52,
    tmax: 200.0}
  - {run: steady_15_863ms_shear0_200, key: 1a0ec338da97b1682ecb476997f32992b454e0de7e0ea01e1dc53d739064b871,
    tmax: 200.0}
  cache: 'discon_py.openfast.result_cache (the key: SHA-256 of the deck, its files, the controller and
    OpenFAST)'
  values:
    turbine.rotor_radius: {source: IEA-15-240-RWT-UMaineSemi.fst (ElastoDyn) TipRad}
    turbine.hub_height: {source: IEA-15-240-RWT-UMaineSemi.fst (ElastoDyn) TowerHt + Twr2Shft + |OverHang|
        sin(tilt)}
    turbine.gearbox_ratio: {source: IEA-15-240-RWT-UMaineSemi.fst (ElastoDyn) GBRatio}
    turbine.rotor_inertia: {source: IEA-15-240-RWT-UMaineSemi.fst (ElastoDyn) HubIner + NumBl int mu (r
        cos(PreCone))^2 dr of the blade file}
    turbine.generator_inertia: {source: IEA-15-240-RWT-UMaineSemi.fst (ElastoDyn) GenIner}
    turbine.generator_efficiency: {source: IEA-15-240-RWT-UMaineSemi.fst (ServoDyn) GenEff}
    turbine.shaft_tilt: {source: IEA-15-240-RWT-UMaineSemi.fst (ElastoDyn) -ShftTilt}
    turbine.rotor_overhang: {source: IEA-15-240-RWT-UMaineSemi.fst (ElastoDyn) |OverHang| cos(tilt)}
    platform.pitch_inertia: {source: 'IEA-15-240-RWT-UMaineSemi.1 (period -1) and ElastoDyn''s masses,
        about z_rc'}
    platform.pitch_damping: {run: decay_pitch, fit: 'equivalent linear damping per cycle, (8/(3 pi)) B
        omega A, least squares (D = 0)', residual: 0.037747, observed: 'from 0.125 rad: period 28.91 s,
        damping ratios per half cycle 0.0396, 0.0323, 0.0304, 0.0280, 0.0250, 0.0242, 0.0207, 0.0206,
        0.0196, 0.0177, 0.0182, 0.0152'}
    platform.pitch_stiffness:
      run: [held_sp15_032_pp2_021, held_sp13_032_pp2_021, held_sp14_032_pp2_521, held_sp14_032_pp1_521]
      fit: 'WAMIT .hst + weight -M g z_G + MoorDyn''s central differences at the operating offset 14.03
        m, 2.02 deg (OpenFAST''s mean offset in steady_15_863ms_shear0_000 (steady 15.86 m/s, the model''s
        ROSCO)), about z_rc; residual: the mooring matrix''s asymmetry'
      residual: 0.410333
    platform.pitch_stiffness_includes_lines: {source: the mooring's stiffness is in pitch_stiffness}
    platform.thrust_lever: {source: 'hub height minus z_rc = m_x,phi / m_x,x = -4.577 m (structure + IEA-15-240-RWT-UMaineSemi.1
        (period -1) and ElastoDyn''s masses)'}
    platform.pitch_quadratic_damping: {run: decay_pitch, fit: 'equivalent linear damping per cycle, (8/(3
        pi)) B omega A, least squares (D = 0)', residual: 0.037747}
    platform.tower_base_height: {source: IEA-15-240-RWT-UMaineSemi.fst (ElastoDyn) TowerBsHt}
    platform.rna_mass: {source: IEA-15-240-RWT-UMaineSemi.fst (ElastoDyn) NacMass + YawBrMass + HubMass
        + blades}
    platform.tower_mass: {source: IEA-15-240-RWT-UMaineSemi.fst (ElastoDyn tower) TMassDen x AdjTwMa integrated}
    platform.tower_centre_height: {source: IEA-15-240-RWT-UMaineSemi.fst (ElastoDyn tower) mass distribution}
    platform.tower_second_moment: {source: IEA-15-240-RWT-UMaineSemi.fst (ElastoDyn tower) about the base}
    platform.rna_weight_moment: {source: IEA-15-240-RWT-UMaineSemi.fst (ElastoDyn) g sum m_i x_i of the
        parts}
    platform.surge_mass: {source: IEA-15-240-RWT-UMaineSemi.1 (period -1) and ElastoDyn's masses}
    platform.surge_pitch_mass: {source: zero by the choice of z_rc}
    platform.surge_stiffness:
      run: [held_sp0_000_pp0_000, held_sp5_000_pp0_000, held_sp10_000_pp0_000, held_sp15_000_pp0_000,
        held_sp20_000_pp0_000, held_sp25_000_pp0_000]
      fit: least squares of F(s) - F(0) = -(k1 s + k3 s^3)
      residual: 0.003609
    platform.surge_cubic_stiffness:
      run: [held_sp0_000_pp0_000, held_sp5_000_pp0_000, held_sp10_000_pp0_000, held_sp15_000_pp0_000,
        held_sp20_000_pp0_000, held_sp25_000_pp0_000]
      fit: least squares of F(s) - F(0) = -(k1 s + k3 s^3)
      residual: 0.003609
    platform.surge_pitch_stiffness:
      run: [held_sp15_032_pp2_021, held_sp13_032_pp2_021, held_sp14_032_pp2_521, held_sp14_032_pp1_521]
      fit: the symmetrised coupling at the operating offset 14.03 m, 2.02 deg (OpenFAST's mean offset
        in steady_15_863ms_shear0_000 (steady 15.86 m/s, the model's ROSCO))
      residual: 0.410333
    platform.surge_damping: {run: decay_surge, fit: 'equivalent linear damping per cycle, D + (8/(3 pi))
        B omega A, least squares', residual: 0.154164, observed: 'from 20 m: period 137.43 s, damping
        ratios per half cycle 0.1707, 0.1214, 0.0845, 0.0684, 0.0496, 0.0446, 0.0392, 0.0790'}
    platform.surge_quadratic_damping: {run: decay_surge, fit: 'equivalent linear damping per cycle, D
        + (8/(3 pi)) B omega A, least squares', residual: 0.154164}
    platform.tower_modal_mass: {source: 'IEA-15-240-RWT-UMaineSemi.fst (ElastoDyn tower) TwFAM1Sh, TwFAStif
        with the RNA rigid above the top (Rayleigh quotient with gravity softening)'}
    platform.tower_participation_mass: {source: 'IEA-15-240-RWT-UMaineSemi.fst (ElastoDyn tower) TwFAM1Sh,
        TwFAStif with the RNA rigid above the top (Rayleigh quotient with gravity softening)'}
    platform.tower_participation_moment: {source: 'IEA-15-240-RWT-UMaineSemi.fst (ElastoDyn tower) TwFAM1Sh,
        TwFAStif with the RNA rigid above the top (Rayleigh quotient with gravity softening)'}
    platform.tower_frequency: {source: 'IEA-15-240-RWT-UMaineSemi.fst (ElastoDyn tower) TwFAM1Sh, TwFAStif
        with the RNA rigid above the top (Rayleigh quotient with gravity softening)'}
    platform.tower_damping_ratio: {source: IEA-15-240-RWT-UMaineSemi.fst (ElastoDyn tower) TwrFADmp(1)}
    platform.tower_drag_area: {source: 'IEA-15-240-RWT-UMaineSemi.fst (AeroDyn) TwrDiam, TwrCd under PLExp
        0.12'}
    platform.tower_drag_height: {source: its centre of pressure}
    platform.wave_height: {source: SeaState WaveHs}
    platform.wave_peak_period: {source: SeaState WaveTp}
    platform.wave_peak_shape: {source: 'SeaState WavePkShp (DEFAULT: 0, the spectrum''s own)'}
    platform.wave_excitation_file: {source: HydroDyn PotFile .3}
    platform.wave_length_scale: {source: HydroDyn WAMITULEN}
    platform.water_density: {source: SeaState WtrDens}
    actuators.cable_count: {source: MoorDyn's lines}
    actuators.cable_first_azimuth: {source: line 1's fairlead}
    actuators.cable_moment_per_length:
      run: [held_sp14_032_pp2_021_L1p1_000, held_sp14_032_pp2_021_L1m1_000, held_sp14_032_pp2_021_L2p1_000,
        held_sp14_032_pp2_021_L2m1_000, held_sp14_032_pp2_021_L3p1_000, held_sp14_032_pp2_021_L3m1_000]
      fit: least squares of g_i = c cos(a_i) over the lines
      residual: 0.311388
    actuators.cable_fairlead_radius: {source: MoorDyn line 1's fairlead}
    actuators.cable_fairlead_height: {source: MoorDyn line 1's fairlead}
    actuators.cable_anchor_radius: {source: MoorDyn line 1's anchor}
    actuators.cable_anchor_depth: {source: MoorDyn line 1's anchor}
    actuators.cable_pretension: {run: held_sp0_000_pp0_000, fit: '|(F_x, F_z)| of line 1''s fairlead force
        at rest (its vertical plane)', residual: 0.0}
    platform.pitch_moment_offset: {run: steady_15_863ms_shear0_000, fit: k_t (OpenFAST's mean pitch 2.0208
        deg - the built-in static pitch 1.8593 deg under OpenFAST's mean thrust and tilt moment), residual: 0.001913}
    platform.shear_moment_radius:
      run: [steady_15_863ms_shear0_000, steady_15_863ms_shear0_200]
      fit: M_y = (dF_a/dv) r_s^2 s_z + M_0 from LSSTipMys at shear exponents 0 and 0.2, 15.86 m/s
      residual: 0.0
    platform.rotor_tilt_moment: {run: steady_15_863ms_shear0_000, fit: 'M_y = (dF_a/dv) r_s^2 s_z + M_0
        from LSSTipMys at shear exponents 0 and 0.2, 15.86 m/s', residual: 0.0}
  kept: {}
  copied:
    turbine.performance_table: {from: ../../.venv/lib/python3.11/site-packages/Examples/Test_Cases/IEA-15-240-RWT/IEA-15-240-RWT/Cp_Ct_Cq.IEA15MW.txt,
      sha256: 536345ba152428c42aac6bcee87d11f23685a31d2c9c1d264adb8df61fff25e1}
    platform.wave_excitation_file: {from: ../../.venv/lib/python3.11/site-packages/Examples/Test_Cases/IEA-15-240-RWT/IEA-15-240-RWT-UMaineSemi/HydroData/IEA-15-240-RWT-UMaineSemi.3,
      rows: 'heading 0, modes 1 and 5', sha256: a6fd78f6cb35dcbb79ab82982cee5c5abd11ca6ddc44b6f6f8d657032fb1ed35}
  plant: ../iea15mw_volturnus.plant.yaml
  design:
    objective: {mean_wind: 10.0, tower_del_weight: 0.2, shaft_del_weight: 0.05, pitch_travel_weight: 0.02,
      constraint_weight: 10.0, soft_constraint_weight: 3.0, bin_power_ratio_min: 1.0, pitch_travel_ratio_max: 1.0,
      margin: 0.02, woehler_exponent: 4.0, definition: 'J = -100 (E/E_R - 1) + tower_del_weight 100 (D/D_R
        - 1) + shaft_del_weight 100 (S/S_R - 1) + pitch_travel_weight 100 (T/T_R - 1) + constraint_weight
        100 [per-bin power, peaks, shaft DEL, pitch travel] + soft_constraint_weight 100 mean over bins
        [peaks, speed STD], each bound held margin inside, R the reference (discon_py.design.objective)'}
    training:
      speeds: [4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0, 22.0, 24.0]
      seeds: [101, 102]
      duration: 500.0
      discard: 100.0
      turbulence_class: B
    derived:
      tsr_optimal: {value: 8.7, rule: lambda at the largest Cp of the rotor's smooth Cp surface at pitch
          >= actuators.pitch_min}
      k_omega2: {value: 35593496.55943754, rule: rho pi R^5 Cp_max / (2 lambda*^3 N_g^3) (steady lambda*
          tracking)}
      speed_filter_frequency: {value: 1.1025203461120754, rule: half the tower's first fore-aft frequency
          (platform.tower_frequency / 2)}
      speed_filter_order: {value: 2, rule: second-order low-pass}
      speed_filter_damping: {value: 0.7, rule: damping 0.7}
      schedule_filter_frequency: {value: 0.27563008652801885, rule: a quarter of the speed low-pass corner}
      platform_rate_hpf_frequency: {value: 0.011272849676263687, rule: a twentieth of the platform pitch
          frequency sqrt(k_t / J_t)}
      rate_lowpass_frequency: {value: null, rule: 'null: the tuner''s platform_damping rule puts the rate
          low-pass at sqrt(k_t / J_t)'}
      stability_rule: {value: platform_damping, rule: 'platform_damping: every loop closed on eq:ss_model,
          platform mode damping >= tuning.platform_damping_min'}
      pi_mode: {value: baseline, rule: 'one (omega_pi, zeta_pi): the optimizer''s'}
      compensation: {value: dual, rule: --compensation}
      m_beta_min: {value: -4.0, rule: the m_beta bound of the optimizer}
      peak_shaving: {value: true, rule: 'on: the thrust peak is shaved'}
      torque_transition_kp: {value: -51456392.00350962, rule: 'pole placement of the region-2 drivetrain
          at omega_vs, zeta_vs (0.75 v_rated)'}
      torque_transition_ki: {value: -3274572.4719549306, rule: pole placement of the region-2 drivetrain
          at omega_vs (0.75 v_rated)}
      tsr_reference_frequency: {value: 0.09614811547752898, rule: 'omega_vs: the torque loop''s bandwidth'}
      compensation_ramp_start: {value: 8.887195423844494, rule: ramp_start_ratio x turbine.rated_wind_speed
          (chosen)}
      compensation_ramp_end: {value: 11.182915257883842, rule: compensation_ramp_start + ramp_width_ratio
          x turbine.rated_wind_speed (chosen)}
    chosen:
      omega_pi:
        value: 0.13141821076868515
        bounds: [0.08, 0.4]
        start: 0.2
        meaning: pitch PI closed-loop natural frequency, rad/s
      zeta_pi:
        value: 1.399582273180788
        bounds: [0.5, 1.5]
        start: 1.0
        meaning: pitch PI closed-loop damping ratio
      m_beta:
        value: -0.12342917413455323
        bounds: [-4.0, 0.0]
        start: -2.0
        meaning: blade pitch compensation share (negative damps the platform)
      peak_shaving_thrust_ratio:
        value: 0.8011687428562855
        bounds: [0.7, 1.0]
        start: 0.85
        meaning: thrust limit / the steady curve's peak thrust
      ramp_start_ratio:
        value: 0.8403693647777699
        bounds: [0.7, 1.1]
        start: 0.9
        meaning: pitch compensation ramp start / rated wind speed
      ramp_width_ratio:
        value: 0.21708227698731117
        bounds: [0.02, 0.4]
        start: 0.15
        meaning: pitch compensation ramp width / rated wind speed
      omega_vs:
        value: 0.09614811547752898
        bounds: [0.05, 0.4]
        start: 0.15
        meaning: TSR tracking torque PI natural frequency, rad/s
      zeta_vs:
        value: 1.0522933424284
        bounds: [0.5, 1.5]
        start: 1.0
        meaning: TSR tracking torque PI damping ratio
    optimizer: {method: CMA-ES (cma), seed: 20261225, sigma0: 0.25, evaluations: 301, merit: 76.64898524454549}
    compensation:
      chosen: dual
      rule: '--compensation: searched with this mode alone'
      alternatives: []
    reference:
      name: rosco
      what: the model's ROSCO DISCON.IN with ROSCO's libdiscon.so on the built-in simulator, on the training
        winds (discon_py.design.rosco_reference)
      figures: {energy: 8792911.268744383, tower_del: 70110475.08690917, shaft_del: 1536354.591710218,
        pitch_travel_rate: 0.001344142007742593, peak_overspeed: 0.24377983374570134, peak_platform_pitch: 0.09796180977436722}
      bins:
        wind_speed: [4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0, 22.0, 24.0]
        weight: [0.11002961306549928, 0.14116891190601594, 0.15124154958466562, 0.1427017638569864, 0.12142648970435777,
          0.09436640682892139, 0.0674870630963268, 0.04463111873326242, 0.0273850208144919, 0.015627019040915235,
          0.008307820030590052]
        power_mean: [693792.0040321567, 2905458.245143097, 6704070.65131978, 11829871.973210007, 14463505.761689566,
          14861961.07848841, 14981094.966230927, 14967122.472442131, 14917255.397923304, 14984081.604616543,
          14915777.482919024]
        tower_del: [34649182.88954631, 48103695.02594958, 60976026.830910675, 68625039.73459223, 88552352.6953303,
          84821688.58169284, 70837838.06757341, 69528705.95223413, 66493884.57004607, 70995425.69506462,
          63901954.132773966]
        shaft_del: [605194.7671511556, 1665195.912604486, 1927763.526575538, 1869661.710612602, 1066618.1820038264,
          893228.8543351417, 148315.6125897231, 231183.13147662402, 0.0, 0.0, 0.0]
        travel_rate: [0.00018167047744933174, 0.00041251407399864456, 0.0003420554430446964, 0.001477132549810917,
          0.0026945551669342476, 0.0024515061581881718, 0.0019645177754971568, 0.0022034981284449616,
          0.002159684394649081, 0.0021692965164336617, 0.0023165649406926086]
        speed_std: [0.005933066686890746, 0.019145641481241572, 0.07566047307768273, 0.0822112079972804,
          0.0522708935003566, 0.045366245133681427, 0.05516009510275183, 0.06608333109631492, 0.07684154337741254,
          0.08020916433331343, 0.08094217881656665]
        overspeed: [-0.32352448961312386, -0.2766206980577197, -0.06318174162180779, 0.07655382071856298,
          0.11349993294944061, 0.11127834261095981, 0.15708476989044984, 0.16662434095014111, 0.23643415643307164,
          0.24377983374570134, 0.16621144856780057]
        platform_pitch_max: [0.01551129347094779, 0.04197504250375644, 0.08453361544798958, 0.09796180977436722,
          0.0978522658806169, 0.09719331800725041, 0.0817303217834512, 0.08568867454222269, 0.06438432548979113,
          0.06743844075787492, 0.06295081716740974]
    start_figures: {energy: 8822099.594597483, tower_del: 61896010.06921595, shaft_del: 1665500.2224385643,
      pitch_travel_rate: 0.0015528668127808012, peak_overspeed: 0.21776968549759035, peak_platform_pitch: 0.0985661823942817}
    result_figures: {energy: 8819891.624564143, tower_del: 55459182.97983786, shaft_del: 1574879.6917423888,
      pitch_travel_rate: 0.0011221524062087066, peak_overspeed: 0.2557158850853758, peak_platform_pitch: 0.09840933428189022}
    result_bins:
      wind_speed: [4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0, 22.0, 24.0]
      weight: [0.11002961306549928, 0.14116891190601594, 0.15124154958466562, 0.1427017638569864, 0.12142648970435777,
        0.09436640682892139, 0.0674870630963268, 0.04463111873326242, 0.0273850208144919, 0.015627019040915235,
        0.008307820030590052]
      power_mean: [690905.2080973382, 2911800.874501815, 6719732.156810947, 11856447.01181842, 14541484.308080886,
        14916036.239757918, 15026736.615484387, 14985494.177558191, 14966047.746091163, 15038707.548181463,
        14865234.85663892]
      tower_del: [34761618.005373575, 48773994.94501519, 58845641.02624504, 56850022.18551258, 63560488.278717645,
        57080960.307306916, 55084997.22106617, 53469763.21272759, 55489566.336826, 57340550.34696072,
        56148889.90464894]
      shaft_del: [615655.4062892359, 1777772.1165423654, 2011239.1772857867, 1812948.8303563385, 1120721.5423539695,
        863935.764556563, 118605.02909620557, 134113.52472029303, 144968.03083357893, 161586.84948767806,
        149769.25855197976]
      travel_rate: [6.471644320597817e-05, 0.00032191627205832053, 0.00010851811723369654, 0.0014962193002317388,
        0.0023399706912700675, 0.002047708264576136, 0.0016980112640502898, 0.0017256497730657322, 0.0017267845566292538,
        0.001596475593765847, 0.0016345204903380458]
      speed_std: [0.0065201038429378196, 0.01848733491670407, 0.06902985173083398, 0.08511723580392072,
        0.05071537419578794, 0.04587892730570674, 0.055182408148925166, 0.06754044813509541, 0.08087516911004472,
        0.08319189775695351, 0.07980888958037385]
      overspeed: [-0.3231805282177491, -0.28621243088150206, -0.09526963822851042, 0.05109547929887781,
        0.13480080082127532, 0.11619140650554738, 0.14165485613384066, 0.1547375621875995, 0.2557158850853758,
        0.2396197115717047, 0.21699855500220133]
      platform_pitch_max: [0.015606280801763761, 0.04348142198489304, 0.08196656006742715, 0.09840933428189022,
        0.08762498840692849, 0.07685869888815228, 0.06580043329574889, 0.06970736477246793, 0.05714304956665558,
        0.05815302514778772, 0.05874928688386024]
    trace:
    - {generation: 1, evaluations: 11, best_merit: 261.75778886683094, median_merit: 506.8083948278562,
      sigma: 0.24221909289933916, best_so_far: 261.75778886683094}
    - {generation: 2, evaluations: 21, best_merit: 126.47687751339126, median_merit: 559.5209671749647,
      sigma: 0.23843096225531515, best_so_far: 126.47687751339126}
    - {generation: 3, evaluations: 31, best_merit: 215.4863059465826, median_merit: 324.74681625192994,
      sigma: 0.23412909881913888, best_so_far: 126.47687751339126}
    - {generation: 4, evaluations: 41, best_merit: 82.1695592874539, median_merit: 285.3927927424966,
      sigma: 0.2403031254041655, best_so_far: 82.1695592874539}
    - {generation: 5, evaluations: 51, best_merit: 175.8705295200008, median_merit: 321.59618088998116,
      sigma: 0.23691928761447362, best_so_far: 82.1695592874539}
    - {generation: 6, evaluations: 61, best_merit: 191.2170871714725, median_merit: 414.4079506634131,
      sigma: 0.23687409635557458, best_so_far: 82.1695592874539}
    - {generation: 7, evaluations: 71, best_merit: 167.0551738814027, median_merit: 325.81118746189924,
      sigma: 0.2403422735083794, best_so_far: 82.1695592874539}
    - {generation: 8, evaluations: 81, best_merit: 193.5126797518035, median_merit: 318.4849886993915,
      sigma: 0.26216140478895295, best_so_far: 82.1695592874539}
    - {generation: 9, evaluations: 91, best_merit: 186.99766973116945, median_merit: 393.12008827421647,
      sigma: 0.269031526993129, best_so_far: 82.1695592874539}
    - {generation: 10, evaluations: 101, best_merit: 104.12061863104154, median_merit: 300.179643853353,
      sigma: 0.3085775712398376, best_so_far: 82.1695592874539}
    - {generation: 11, evaluations: 111, best_merit: 209.33824215034517, median_merit: 293.1792503994004,
      sigma: 0.2980700030667847, best_so_far: 82.1695592874539}
    - {generation: 12, evaluations: 121, best_merit: 156.23410543500586, median_merit: 299.14512401171277,
      sigma: 0.29112817373885974, best_so_far: 82.1695592874539}
    - {generation: 13, evaluations: 131, best_merit: 188.86053701097902, median_merit: 507.1211487336551,
      sigma: 0.2812715587890136, best_so_far: 82.1695592874539}
    - {generation: 14, evaluations: 141, best_merit: 121.2051991836378, median_merit: 363.14872006045795,
      sigma: 0.2614631771597437, best_so_far: 82.1695592874539}
    - {generation: 15, evaluations: 151, best_merit: 114.69275599988134, median_merit: 367.1029416774917,
      sigma: 0.27504976741388765, best_so_far: 82.1695592874539}
    - {generation: 16, evaluations: 161, best_merit: 90.53892187188133, median_merit: 396.6649464149766,
      sigma: 0.2723720045458999, best_so_far: 82.1695592874539}
    - {generation: 17, evaluations: 171, best_merit: 176.81846291979335, median_merit: 398.0868109413427,
      sigma: 0.28837489875116984, best_so_far: 82.1695592874539}
    - {generation: 18, evaluations: 181, best_merit: 224.60078030652585, median_merit: 499.6735374269297,
      sigma: 0.26204751871836995, best_so_far: 82.1695592874539}
    - {generation: 19, evaluations: 191, best_merit: 186.65368300117555, median_merit: 313.59745926260257,
      sigma: 0.24297132733811236, best_so_far: 82.1695592874539}
    - {generation: 20, evaluations: 201, best_merit: 108.53307196955632, median_merit: 351.5338573041763,
      sigma: 0.2528059102170202, best_so_far: 82.1695592874539}
    - {generation: 21, evaluations: 211, best_merit: 161.02112980796264, median_merit: 295.8501248542999,
      sigma: 0.25771914061961004, best_so_far: 82.1695592874539}
    - {generation: 22, evaluations: 221, best_merit: 124.30967826007323, median_merit: 226.01758709521653,
      sigma: 0.2566121917988034, best_so_far: 82.1695592874539}
    - {generation: 23, evaluations: 231, best_merit: 167.49264436740833, median_merit: 305.059352855257,
      sigma: 0.25324429114811386, best_so_far: 82.1695592874539}
    - {generation: 24, evaluations: 241, best_merit: 139.93283093698497, median_merit: 282.8427227289591,
      sigma: 0.2592533499236136, best_so_far: 82.1695592874539}
    - {generation: 25, evaluations: 251, best_merit: 111.56046143401163, median_merit: 234.32682364988506,
      sigma: 0.27914853114593974, best_so_far: 82.1695592874539}
    - {generation: 26, evaluations: 261, best_merit: 168.5459790911221, median_merit: 429.39935760632585,
      sigma: 0.2945780236614065, best_so_far: 82.1695592874539}
    - {generation: 27, evaluations: 271, best_merit: 261.25938202665134, median_merit: 463.7595497006928,
      sigma: 0.3180132219049231, best_so_far: 82.1695592874539}
    - {generation: 28, evaluations: 281, best_merit: 173.71512535865156, median_merit: 401.40928318271904,
      sigma: 0.3083592493194567, best_so_far: 82.1695592874539}
    - {generation: 29, evaluations: 291, best_merit: 76.64898524454549, median_merit: 272.67423533397107,
      sigma: 0.30087764048048027, best_so_far: 76.64898524454549}
    - {generation: 30, evaluations: 301, best_merit: 261.9749843930929, median_merit: 317.8470634164278,
      sigma: 0.28222073794367314, best_so_far: 76.64898524454549}
