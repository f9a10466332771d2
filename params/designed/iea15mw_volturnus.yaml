# Controller chosen by `discon-py select` from ../../docs/results/dlc_iea15mw_selection/dlc.json, ../../docs/results/dlc_iea15mw_selection_ramp/dlc.json: iea15mw_volturnus_pitch_ramp10, the lowest J in OpenFAST
# (provenance.selection; provenance.design: how `discon-py init` designed it; do not edit by hand)
turbine: {name: IEA-15-240-RWT-UMaineSemi, rotor_radius: 120.97, hub_height: 150.00008534861206, gearbox_ratio: 1.0,
  rotor_inertia: 352383195.64544725, generator_inertia: 1836784.0, generator_efficiency: 0.95756, rated_rotor_speed: 0.79168,
  min_rotor_speed: 0.5236, rated_generator_torque: 19786800.0, rated_power: 15000000.0, rated_wind_speed: 10.575344362052814,
  cut_in_wind_speed: 3.0, cut_out_wind_speed: 25.0, air_density: 1.225, shaft_tilt: 0.10471975511965978,
  rotor_overhang: 12.03172589016537, performance_table: data/Cp_Ct_Cq.IEA15MW.txt}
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
  wave_excitation_file: data/IEA-15-240-RWT-UMaineSemi.heading0.3, wave_length_scale: 1.0, water_density: 1025.0}
actuators: {pitch_min: 0.0, pitch_max: 1.57, pitch_floor: 0.0, pitch_rate_max: 0.0349, pitch_actuator_frequency: 10.0,
  pitch_actuator_damping: 0.7, torque_max_ratio: 1.09999595690056, torque_min: 0.0, torque_rate_max: 4500000.0,
  torque_time_constant: 0.05, ballast_columns: 3, ballast_column_radius: 50.0, ballast_first_azimuth: 0.0,
  ballast_moment_max: 0.0, ballast_moment_rate_max: 0.0, ballast_time_constant: 60.0, ballast_water_max: null,
  ballast_pump_rate_max: null, cable_count: 3, cable_first_azimuth: 3.141592653589793, cable_moment_per_length: -1060000.3261526842,
  cable_length_min: -1.0, cable_length_max: 1.0, cable_length_rate_max: 0.5, cable_time_constant: 1.0,
  cable_fairlead_radius: 58.0, cable_fairlead_height: -14.0, cable_anchor_radius: 837.6, cable_anchor_depth: 200.0,
  cable_axial_stiffness: 100000000.0, cable_pretension: 2437555.3016519416, cable_tension_max: 10000000.0}
controller:
  features: {pitch_compensation: true, torque_compensation: false, ballast_control: false, cable_control: false}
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
    kp: [-2.2208769015893677, -1.6450094069950536, -1.385185094615502, -1.2224179616447988, -1.104411316381724,
      -1.0123024043246402, -0.9362322848371489, -0.8716558382338588, -0.8152880330953012, -0.7653491700979812,
      -0.7204696536430064, -0.6797250307400778, -0.6423492040523167, -0.6078574637886716, -0.5758552819555225,
      -0.545970012840477, -0.5179312615498682, -0.49151650536650704, -0.46658025235261286, -0.4429636204887278,
      -0.4205117836927554, -0.3990978576616081, -0.3786342888576975, -0.35906905489203267, -0.34031856667895316,
      -0.32231069989673405, -0.30498558359631317, -0.288289873980762, -0.27217674398574976, -0.2566208632555116,
      -0.24158036908750843, -0.22701765873902144, -0.21290131294806552, -0.1992102159125839, -0.18592505271202991,
      -0.17302099000089363, -0.16047380313204251, -0.14826010684334665, -0.13635694991741099, -0.12474488703016937,
      -0.1134094967465369, -0.10234379232133618, -0.09153899026193416, -0.08098786487677907, -0.0706863278444198,
      -0.06063244968297184, -0.0508071319645758, -0.04119063669150668, -0.03176573833334958, -0.022520702113061987,
      -0.013447119836342784, -0.004539890493425438, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    ki: [-0.11692292779105866, -0.08592228056082397, -0.07246478521105496, -0.06431920140289009, -0.05859403334124431,
      -0.054260389258498194, -0.050773529604217764, -0.047888539007903914, -0.04542889704128529, -0.04329683096093072,
      -0.04141845891567732, -0.039746535306103656, -0.03824117773846538, -0.03687500643589204, -0.035627759364116135,
      -0.034481701412805495, -0.033424006679869195, -0.03244230932012858, -0.03152699967994745, -0.030671794098498767,
      -0.029870163635858166, -0.02911628591160724, -0.02840566585259754, -0.027733843481535167, -0.027096831551114656,
      -0.026491774444262473, -0.025916581262375903, -0.025369200226914478, -0.024847431731739245, -0.024349458903249344,
      -0.023873178663032107, -0.023416570952456733, -0.022977997646977402, -0.02255676385517726, -0.022152203112456737,
      -0.0217630484906483, -0.021388444417264174, -0.02102808846198142, -0.02068097303097473, -0.020345977657221095,
      -0.020022263944263617, -0.019709679318143113, -0.019407241559647723, -0.01911399596817851, -0.018829367973126572,
      -0.018553606071172343, -0.018286221526751044, -0.01802675496787918, -0.017775008343368467, -0.017531403070927386,
      -0.017295265486635084, -0.017065810690209317, -0.016842422071570422, -0.016625342493108663, -0.016414131271255752,
      -0.016208133412264777, -0.01600684749469991, -0.015810389525957588, -0.015618822138797056, -0.015431869320157691]
    kc_pitch: [-54.01665152647012, -33.750659276204026, -25.017658584231096, -10.246232024622403, -9.277363938641045,
      -8.567883862745772, -8.0139560165589, -7.56908877277379, -7.200702282391081, -6.889666421409676,
      -6.6221333184105005, -6.389658483194009, -6.185147749363246, -6.0031069820869725, -5.839881479606129,
      -5.6926926297468325, -5.5594549109722, -5.437824560926588, -5.325662477056945, -5.22221321297609,
      -5.126643433150263, -5.038095533441826, -4.955764636440145, -4.8785319566308765, -4.805814583532715,
      -4.7372887171386315, -4.67275403358176, -4.611968275688716, -4.554595977591228, -4.500222451115915,
      -4.44853130391641, -4.399206012577314, -4.351994371510452, -4.306819184384379, -4.263598549113728,
      -4.222144795991448, -4.182381750035938, -4.1443725557419, -4.107993617851902, -4.073069034272951,
      -4.039459378021436, -4.007139059267605, -3.9758963702347336, -3.9455232425805047, -3.915886326810522,
      -3.887034837604266, -3.8589785994738337, -3.8317387223317594, -3.8053756870515305, -3.7800453917702477,
      -3.755628049857561, -3.7319597837715155, -3.708902636550849, -3.6865000781524477, -3.6646360667401363,
      -3.643140899708761, -3.6218908171929542, -3.6009729651320943, -3.5804690723214936, -3.5603831195110844]
    kc_torque: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
      0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
      0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
      0.0, 0.0]
    compensation_ramp_start: 10.575344362052814
    compensation_ramp_end: 11.977168004207234
    input_filter_frequency: 0.27563008652801885
    input_filter_order: 2
    input_filter_damping: 0.7
  torque: {k_omega2: 35593496.55943754, region3_mode: constant_torque, region3_pitch_margin: 0.01745,
    region3_hysteresis: 0.0, region3_min_speed_ratio: 0.8, law: tsr_tracking, transition_kp: -67617810.54121846,
    transition_ki: -2489996.696884225, reference_speed: null, tsr_reference: wind_estimate, tsr_optimal: 8.7,
    tsr_reference_frequency: 0.08384223726573181, transition_torque_max_ratio: 1.0}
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
    pitch_min: [0.06, 0.06, 0.06, 0.055, 0.045, 0.0325, 0.0175, 0.0025, 0.0, 0.0, 0.0, 0.0, 0.015849924171701467,
      0.04257761871098853, 0.0648489449170444, 0.07706165535844497, 0.08872132661462839, 0.09997163977714746,
      0.11089938849959419, 0.12156145064682197, 0.13199998529207863, 0.14224329485999443, 0.1523167126675085,
      0.16223938306803493, 0.17202524374999933, 0.1816881302611159, 0.19124060519443115, 0.20069094306968482,
      0.2100451729133665, 0.21931326742199075, 0.22850019030769436, 0.23760827967441422, 0.24664247559136016,
      0.2556092985695779, 0.26451072425015276, 0.2733461078146676, 0.28211724738050525, 0.2908288984834114,
      0.2994843356997895, 0.30808349376187505]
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
tuning: {pi_mode: baseline, omega_pi: 0.13516064862872984, zeta_pi: 1.4877702207778793, omega_pi_detuned: 0.2,
  zeta_pi_detuned: 1.0, omega_pi_low: 0.2, zeta_pi_low: 1.0, omega_pi_high: 0.5, zeta_pi_high: 0.7, compensation: pitch,
  m_beta: -1.3991262929073423, stability_rule: platform_damping, platform_damping_min: 0.05, m_beta_min: -4.0,
  rate_lowpass_frequency: null, omega_pi_floor: 0.03, phi_dot_max: 0.0174533, wind_speed_min: null, wind_speed_max: null,
  operating_points: 60, cable_bandwidth: 1.0, cable_damping: 0.7, ballast_settling_time: 720.0, speed_filter_frequency_ratio: 10.0,
  peak_shaving_thrust_ratio: 0.7867690439353573, peak_shaving_points: 40}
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
  - {wind_speed: 4.0, seed: 3001, use: selection (OpenFAST)}
  - {wind_speed: 6.0, seed: 3001, use: selection (OpenFAST)}
  - {wind_speed: 8.0, seed: 3001, use: selection (OpenFAST)}
  - {wind_speed: 10.0, seed: 3001, use: selection (OpenFAST)}
  - {wind_speed: 12.0, seed: 3001, use: selection (OpenFAST)}
  - {wind_speed: 14.0, seed: 3001, use: selection (OpenFAST)}
  - {wind_speed: 16.0, seed: 3001, use: selection (OpenFAST)}
  - {wind_speed: 18.0, seed: 3001, use: selection (OpenFAST)}
  - {wind_speed: 20.0, seed: 3001, use: selection (OpenFAST)}
  - {wind_speed: 22.0, seed: 3001, use: selection (OpenFAST)}
  - {wind_speed: 24.0, seed: 3001, use: selection (OpenFAST)}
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
  plant: iea15mw_volturnus.plant.yaml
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
      compensation: {value: pitch, rule: 'searched with pitch, then the mode of the lowest J (provenance.design.compensation)'}
      m_beta_min: {value: -4.0, rule: the m_beta bound of the optimizer}
      peak_shaving: {value: true, rule: 'on: the thrust peak is shaved'}
      torque_transition_kp: {value: -67617810.54121846, rule: 'pole placement of the region-2 drivetrain
          at omega_vs, zeta_vs (0.75 v_rated)'}
      torque_transition_ki: {value: -2489996.696884225, rule: pole placement of the region-2 drivetrain
          at omega_vs (0.75 v_rated)}
      tsr_reference_frequency: {value: 0.08384223726573181, rule: 'omega_vs: the torque loop''s bandwidth'}
      compensation_ramp_start: {value: 10.575344362052814, rule: ramp_start_ratio x turbine.rated_wind_speed
          (chosen)}
      compensation_ramp_end: {value: 11.977168004207234, rule: compensation_ramp_start + ramp_width_ratio
          x turbine.rated_wind_speed (chosen)}
    chosen:
      omega_pi:
        value: 0.13516064862872984
        bounds: [0.08, 0.4]
        start: 0.2
        meaning: pitch PI closed-loop natural frequency, rad/s
      zeta_pi:
        value: 1.4877702207778793
        bounds: [0.5, 1.5]
        start: 1.0
        meaning: pitch PI closed-loop damping ratio
      m_beta:
        value: -1.3991262929073423
        bounds: [-4.0, 0.0]
        start: -2.0
        meaning: blade pitch compensation share (negative damps the platform)
      peak_shaving_thrust_ratio:
        value: 0.7867690439353573
        bounds: [0.7, 1.0]
        start: 0.85
        meaning: thrust limit / the steady curve's peak thrust
      ramp_start_ratio:
        value: 1.0
        bounds: [0.7, 1.1]
        start: 0.9
        meaning: pitch compensation ramp start / rated wind speed
      ramp_width_ratio:
        value: 0.13255583876630456
        bounds: [0.02, 0.4]
        start: 0.15
        meaning: pitch compensation ramp width / rated wind speed
      omega_vs:
        value: 0.08384223726573181
        bounds: [0.05, 0.4]
        start: 0.15
        meaning: TSR tracking torque PI natural frequency, rad/s
      zeta_vs:
        value: 1.4788334868559425
        bounds: [0.5, 1.5]
        start: 1.0
        meaning: TSR tracking torque PI damping ratio
    optimizer: {method: CMA-ES (cma), seed: 20261225, sigma0: 0.25, evaluations: 301, merit: 36.565950732641184}
    compensation:
      chosen: pitch
      rule: the mode of the lowest J at the best point (searched with pitch compensation); the others
        flown on the training winds at the same point
      alternatives:
      - compensation: torque
        merit: 182.63473797902176
        figures: {energy: 8792701.193681143, tower_del: 69584070.46211861, shaft_del: 1586385.165560832,
          pitch_travel_rate: 0.0008614961203757296, peak_overspeed: 0.29927411926092407, peak_platform_pitch: 0.09771892536639398}
        bins:
          wind_speed: [4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0, 22.0, 24.0]
          weight: [0.11002961306549928, 0.14116891190601594, 0.15124154958466562, 0.1427017638569864,
            0.12142648970435777, 0.09436640682892139, 0.0674870630963268, 0.04463111873326242, 0.0273850208144919,
            0.015627019040915235, 0.008307820030590052]
          power_mean: [690408.5873286121, 2914481.9730084194, 6717073.877328339, 11864642.570842847, 14388718.875598025,
            14821120.56556794, 15036317.676518768, 14943801.178592796, 14963765.22995808, 15057371.867953295,
            14890501.876812782]
          tower_del: [34768257.98847306, 48767067.68101161, 58780424.99820313, 64890591.01959649, 78112487.23051114,
            82420559.63006282, 79418398.1412808, 77867140.6760863, 87937481.25003403, 93482480.5899601,
            80247758.73000583]
          shaft_del: [607511.9850220389, 1725154.4637620654, 1950283.9577776608, 1844154.206040576, 1483842.5472676142,
            1134028.1990698308, 346945.33095421357, 543825.304678377, 261260.08380175696, 451103.0122877804,
            237146.42521759513]
          travel_rate: [6.476020569256707e-05, 0.00032159621830244497, 0.00011695654126904826, 0.0012026609591376646,
            0.0018903108484426613, 0.0014834915907137427, 0.001241744717701443, 0.001138368101686105,
            0.0010711296687325907, 0.0009037288102578452, 0.0008327912935659715]
          speed_std: [0.0068392431524366935, 0.018701697103312417, 0.0717061062812187, 0.09035064830615633,
            0.0664896071567868, 0.06472854313224102, 0.07283822746345966, 0.08066252060722962, 0.08955730766755204,
            0.09080494507012568, 0.08298684600069553]
          overspeed: [-0.32308450041166925, -0.284555823017522, -0.09158272755593044, 0.0830675828716847,
            0.2078754196313637, 0.14077078303146262, 0.18711953838798112, 0.20977386185329627, 0.29927411926092407,
            0.23284437229672061, 0.2224365675657629]
          platform_pitch_max: [0.015607866277064791, 0.0435270986228335, 0.08252414325282022, 0.09757300225627459,
            0.09771892536639398, 0.09052470064705487, 0.07652732810054323, 0.07659183192401928, 0.07263449101339171,
            0.07325957765376079, 0.06537293178878963]
      - compensation: dual
        merit: 39.10652165501102
        figures: {energy: 8809705.02685153, tower_del: 55368450.797120765, shaft_del: 1544190.8170842687,
          pitch_travel_rate: 0.0011504471902386685, peak_overspeed: 0.24102204780193182, peak_platform_pitch: 0.09737003104432135}
        bins:
          wind_speed: [4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0, 22.0, 24.0]
          weight: [0.11002961306549928, 0.14116891190601594, 0.15124154958466562, 0.1427017638569864,
            0.12142648970435777, 0.09436640682892139, 0.0674870630963268, 0.04463111873326242, 0.0273850208144919,
            0.015627019040915235, 0.008307820030590052]
          power_mean: [690388.5958151598, 2914486.9083479163, 6717061.967640603, 11816640.841494992, 14503860.738712117,
            14911855.185265359, 15028168.494333537, 14989288.704382055, 14972703.217692528, 15041341.625930313,
            14871127.315499112]
          tower_del: [34768164.7241384, 48767971.668715484, 58785990.80402509, 59690290.15532938, 63482228.36207159,
            54924531.2917717, 53124631.545291394, 51226774.399442926, 52748955.45384179, 55461827.03272465,
            54799345.060806215]
          shaft_del: [608061.5676557283, 1725956.3753446508, 1951478.5403112068, 1792078.1900115984, 1205138.8498129512,
            916951.3060317715, 111847.14535765049, 152335.6547183555, 136163.37722764304, 166833.75318785754,
            145304.36091947346]
          travel_rate: [6.476196118637108e-05, 0.00032160715875881335, 0.0001169538355364559, 0.0013263752582690423,
            0.002456943152314542, 0.002181842195493784, 0.0018375548820982906, 0.0018492180811019979,
            0.0018659982882650345, 0.0017259341730140082, 0.0018181636554629565]
          speed_std: [0.006837686940219415, 0.018699179493594058, 0.07170073954638284, 0.08735562271390873,
            0.04835596743197512, 0.04296014102900408, 0.05152937490995572, 0.06270651031449204, 0.07506004637894954,
            0.07902424597781706, 0.07884224045354091]
          overspeed: [-0.3230945320999059, -0.2845695561333288, -0.09164243451931486, 0.04824755606043385,
            0.1289722253626644, 0.10992214808686662, 0.13325436495898524, 0.1457841016408159, 0.24102204780193182,
            0.22559092699787398, 0.2034029680313647]
          platform_pitch_max: [0.015607613273574506, 0.04353356837004945, 0.08253417736044515, 0.09737003104432135,
            0.09274379954052442, 0.07635422041686554, 0.06518359734166858, 0.06703304471996188, 0.05493715320413589,
            0.05682525432957081, 0.058182741287707895]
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
    start_figures: {energy: 8815309.405155994, tower_del: 68407979.09331228, shaft_del: 1662276.0371068495,
      pitch_travel_rate: 0.0016237413854156802, peak_overspeed: 0.2159193457604185, peak_platform_pitch: 0.09852360988564154}
    result_figures: {energy: 8802006.765562238, tower_del: 60904940.258710295, shaft_del: 1535800.2830538054,
      pitch_travel_rate: 0.0011429962425364261, peak_overspeed: 0.23860870205111384, peak_platform_pitch: 0.09698014662706513}
    result_bins:
      wind_speed: [4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0, 22.0, 24.0]
      weight: [0.11002961306549928, 0.14116891190601594, 0.15124154958466562, 0.1427017638569864, 0.12142648970435777,
        0.09436640682892139, 0.0674870630963268, 0.04463111873326242, 0.0273850208144919, 0.015627019040915235,
        0.008307820030590052]
      power_mean: [690754.2426607243, 2914572.2478845445, 6716957.864060326, 11775222.66521259, 14484503.671280248,
        14914853.232381254, 15033188.246489713, 14990549.326588325, 14965943.180202303, 15039302.58965658,
        14878969.730191391]
      tower_del: [34768878.34719795, 48713404.48981817, 58699499.10157435, 59994059.37936979, 72128059.6048631,
        66139684.74545096, 65213062.30779906, 65234206.7795481, 65249178.142451376, 68083846.19472346,
        66848115.90504289]
      shaft_del: [581025.6887389891, 1711622.863259605, 1939388.7306261556, 1775049.5747395584, 1264554.2690915798,
        860121.1354524136, 7296.218556604657, 162029.89981357855, 0.0, 182831.17925349556, 0.0]
      travel_rate: [6.474862294094112e-05, 0.0003219040424507078, 0.00011737334585746952, 0.0015272366801736127,
        0.0026889557955221133, 0.0021597243221491984, 0.0015966146508413963, 0.0015164918368530465, 0.0013268230257871315,
        0.001105039470989035, 0.0010765049163601454]
      speed_std: [0.006774957926028407, 0.01853057514161257, 0.07184056356641554, 0.08630019939375086,
        0.04742340586354361, 0.041522311999879366, 0.05106077534275788, 0.06253013443809066, 0.07386051078768946,
        0.07878708930985576, 0.07913082127353635]
      overspeed: [-0.32305167735650775, -0.2851453162493107, -0.0905731497205211, 0.03966065389368523,
        0.12198054447771489, 0.10379177651066374, 0.13904682983168293, 0.15945340395882313, 0.23860870205111384,
        0.1994457470379618, 0.19654920988633529]
      platform_pitch_max: [0.015613788491274289, 0.04343380019224253, 0.0823487233169019, 0.09698014662706513,
        0.09251339555653433, 0.08541889100447711, 0.07209655559302403, 0.07581503302413428, 0.06240570609014811,
        0.061502794399115004, 0.06087212686165578]
    trace:
    - {generation: 1, evaluations: 11, best_merit: 261.01316506965696, median_merit: 443.7815376596268,
      sigma: 0.24134468002095805, best_so_far: 261.01316506965696}
    - {generation: 2, evaluations: 21, best_merit: 209.9246498501489, median_merit: 456.29185236712374,
      sigma: 0.2526506817454748, best_so_far: 209.9246498501489}
    - {generation: 3, evaluations: 31, best_merit: 107.73922504429153, median_merit: 393.4859467362882,
      sigma: 0.24688209049835064, best_so_far: 107.73922504429153}
    - {generation: 4, evaluations: 41, best_merit: 249.8293106938753, median_merit: 336.0339623563354,
      sigma: 0.24609209470521232, best_so_far: 107.73922504429153}
    - {generation: 5, evaluations: 51, best_merit: 187.06901737312336, median_merit: 313.2207833404856,
      sigma: 0.23657458703647657, best_so_far: 107.73922504429153}
    - {generation: 6, evaluations: 61, best_merit: 178.2396674436482, median_merit: 362.20337611735044,
      sigma: 0.24168223894735408, best_so_far: 107.73922504429153}
    - {generation: 7, evaluations: 71, best_merit: 115.01843745190969, median_merit: 449.24805691644235,
      sigma: 0.23781570483768436, best_so_far: 107.73922504429153}
    - {generation: 8, evaluations: 81, best_merit: 158.80194923721024, median_merit: 326.8173759554692,
      sigma: 0.20171551131800472, best_so_far: 107.73922504429153}
    - {generation: 9, evaluations: 91, best_merit: 130.63010410878326, median_merit: 323.0520532139939,
      sigma: 0.20950964237291284, best_so_far: 107.73922504429153}
    - {generation: 10, evaluations: 101, best_merit: 133.33394418062056, median_merit: 351.12190772583483,
      sigma: 0.18988007572033774, best_so_far: 107.73922504429153}
    - {generation: 11, evaluations: 111, best_merit: 109.29481730134586, median_merit: 263.25529799905445,
      sigma: 0.16727877491593496, best_so_far: 107.73922504429153}
    - {generation: 12, evaluations: 121, best_merit: 71.97854712145032, median_merit: 206.97394969572892,
      sigma: 0.1532408093344238, best_so_far: 71.97854712145032}
    - {generation: 13, evaluations: 131, best_merit: 47.55021593721015, median_merit: 154.799478486332,
      sigma: 0.15517771906117808, best_so_far: 47.55021593721015}
    - {generation: 14, evaluations: 141, best_merit: 91.40930329185899, median_merit: 236.0973636686321,
      sigma: 0.1571793374422156, best_so_far: 47.55021593721015}
    - {generation: 15, evaluations: 151, best_merit: 88.09081987870525, median_merit: 163.6200419759853,
      sigma: 0.14517787277785288, best_so_far: 47.55021593721015}
    - {generation: 16, evaluations: 161, best_merit: 119.54750790080557, median_merit: 198.94539417740734,
      sigma: 0.1452220807553603, best_so_far: 47.55021593721015}
    - {generation: 17, evaluations: 171, best_merit: 119.8639321974143, median_merit: 177.94759081807743,
      sigma: 0.16191780090135477, best_so_far: 47.55021593721015}
    - {generation: 18, evaluations: 181, best_merit: 143.7408262946841, median_merit: 202.95103692092033,
      sigma: 0.16130233004224973, best_so_far: 47.55021593721015}
    - {generation: 19, evaluations: 191, best_merit: 145.73635034251708, median_merit: 267.6513892139602,
      sigma: 0.16412067672620503, best_so_far: 47.55021593721015}
    - {generation: 20, evaluations: 201, best_merit: 127.18205680690511, median_merit: 190.97248045707255,
      sigma: 0.1723715244500889, best_so_far: 47.55021593721015}
    - {generation: 21, evaluations: 211, best_merit: 91.57519225043238, median_merit: 209.13257782397943,
      sigma: 0.18807742293357158, best_so_far: 47.55021593721015}
    - {generation: 22, evaluations: 221, best_merit: 59.92416314035695, median_merit: 165.88631185486312,
      sigma: 0.19302605493280234, best_so_far: 47.55021593721015}
    - {generation: 23, evaluations: 231, best_merit: 96.35670014306828, median_merit: 151.33135404405238,
      sigma: 0.1834712910862842, best_so_far: 47.55021593721015}
    - {generation: 24, evaluations: 241, best_merit: 46.31037050527028, median_merit: 203.98897822562054,
      sigma: 0.17197211578274757, best_so_far: 46.31037050527028}
    - {generation: 25, evaluations: 251, best_merit: 66.65635479847764, median_merit: 146.68069975356673,
      sigma: 0.1686327020130787, best_so_far: 46.31037050527028}
    - {generation: 26, evaluations: 261, best_merit: 81.64642179010707, median_merit: 292.1585263522866,
      sigma: 0.16101542734224422, best_so_far: 46.31037050527028}
    - {generation: 27, evaluations: 271, best_merit: 39.82417734188237, median_merit: 123.34124270288399,
      sigma: 0.1483507706375306, best_so_far: 39.82417734188237}
    - {generation: 28, evaluations: 281, best_merit: 48.98742166552224, median_merit: 155.61381690064303,
      sigma: 0.146711645764462, best_so_far: 39.82417734188237}
    - {generation: 29, evaluations: 291, best_merit: 36.565950732641184, median_merit: 114.96676692213813,
      sigma: 0.14407688397626903, best_so_far: 36.565950732641184}
    - {generation: 30, evaluations: 301, best_merit: 54.82620542918227, median_merit: 178.75790407115912,
      sigma: 0.1284678340842373, best_so_far: 36.565950732641184}
    variant:
      of: iea15mw_volturnus_pitch.yaml
      changes:
        ramp_start_ratio: {from: 0.9206463288634574, to: 1.0}
      rule: the source's chosen point with these variables moved (discon_py.design.variants)
  selection:
    rule: the candidate of the lowest J in OpenFAST against the reference, on the reports' winds (discon_py.design.selection)
    reports: [../../docs/results/dlc_iea15mw_selection/dlc.json, ../../docs/results/dlc_iea15mw_selection_ramp/dlc.json]
    reference: ROSCO
    objective: {mean_wind: 10.0, tower_del_weight: 0.2, shaft_del_weight: 0.05, pitch_travel_weight: 0.02,
      constraint_weight: 10.0, soft_constraint_weight: 3.0, bin_power_ratio_min: 1.0, pitch_travel_ratio_max: 1.0,
      margin: 0.02, woehler_exponent: 4.0}
    cases:
    - [4.0, 3001]
    - [6.0, 3001]
    - [8.0, 3001]
    - [10.0, 3001]
    - [12.0, 3001]
    - [14.0, 3001]
    - [16.0, 3001]
    - [18.0, 3001]
    - [20.0, 3001]
    - [22.0, 3001]
    - [24.0, 3001]
    candidates:
    - label: iea15mw_volturnus
      file: iea15mw_volturnus.yaml
      report: ../../docs/results/dlc_iea15mw_selection/dlc.json
      merit: 188.03021381484393
      figures: {energy: 8914078.696469035, tower_del: 72240874.16580088, shaft_del: 1383953.5710603585,
        blade_root_del: 29320250.678091053, pitch_travel_rate: 0.0016023136555431367, peak_overspeed: 0.2132693331678166,
        peak_platform_pitch: 0.0946967519110509}
    - label: iea15mw_volturnus_dual
      file: ../../docs/results/dlc_iea15mw_compensation/iea15mw_volturnus_dual.yaml
      report: ../../docs/results/dlc_iea15mw_selection/dlc.json
      merit: 204.78271576076963
      figures: {energy: 8911858.55665755, tower_del: 70423259.82326311, shaft_del: 1381148.6056252443,
        blade_root_del: 29240069.24642219, pitch_travel_rate: 0.0016956064358186898, peak_overspeed: 0.23446406356060656,
        peak_platform_pitch: 0.08808633736689442}
    - label: iea15mw_volturnus_pitch_ramp10
      file: candidates/iea15mw_volturnus_pitch_ramp10.yaml
      report: ../../docs/results/dlc_iea15mw_selection_ramp/dlc.json
      merit: 112.2070613150057
      figures: {energy: 8949679.562453507, tower_del: 73260251.23569866, shaft_del: 1322091.398709535,
        blade_root_del: 29392918.40138363, pitch_travel_rate: 0.0014083262620878461, peak_overspeed: 0.2132693331678166,
        peak_platform_pitch: 0.09368694042592496}
    - label: iea15mw_volturnus_pitch_ramp11
      file: candidates/iea15mw_volturnus_pitch_ramp11.yaml
      report: ../../docs/results/dlc_iea15mw_selection_ramp/dlc.json
      merit: 186.59256041488777
      figures: {energy: 8919004.479485974, tower_del: 82705881.2914315, shaft_del: 1349242.8895738535,
        blade_root_del: 29456731.32817981, pitch_travel_rate: 0.001654752525201052, peak_overspeed: 0.2132693331678166,
        peak_platform_pitch: 0.09611065720804246}
    chosen: iea15mw_volturnus_pitch_ramp10
