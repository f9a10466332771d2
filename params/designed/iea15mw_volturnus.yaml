# Controller designed by `discon-py init` on the plant iea15mw_volturnus.plant.yaml
# (provenance.design: the objective, the training winds, every derived and chosen value, the optimizer's trace; do not edit by hand)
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
    lowpass_frequency: 0.213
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
    kp: [-2.2178118493023264, -1.6427570148636197, -1.3832854812561954, -1.2207318790339279, -1.1028753150234574,
      -1.010880006396924, -0.934901292481974, -0.8704004738773354, -0.8140971465223701, -0.7642141741372608,
      -0.7193838978838614, -0.6786831032820204, -0.6413467384837508, -0.6068908114395877, -0.574921325310883,
      -0.545066099298684, -0.5170550747313232, -0.49066605305354194, -0.4657537942378685, -0.44215958098659286,
      -0.4197287583691851, -0.39833459471216326, -0.3778896543131193, -0.35834203169822904, -0.3396082423047146,
      -0.32161623666884365, -0.3043061986529897, -0.28762483824615503, -0.2715253860451363, -0.25598255932223174,
      -0.24095455050562314, -0.2264038098070074, -0.21229896090668182, -0.19861890621867925, -0.18534434829335356,
      -0.17245048699682536, -0.15991312011019287, -0.14770887029932436, -0.13581481276018798, -0.12421153154097223,
      -0.11288462718456543, -0.10182711694540919, -0.09103024307905601, -0.08048680492075863, -0.07019272921103019,
      -0.060146079953820535, -0.050327771533129236, -0.04071807799334465, -0.031299778995824416, -0.022061128716357303,
      -0.012993736620267898, -0.004092522273398327, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    ki: [-0.1509429259065148, -0.11092230303698422, -0.0935492029800184, -0.08303357292824372, -0.07564260492173243,
      -0.07004803993738574, -0.06554664052509086, -0.06182223052230189, -0.05864692896136833, -0.05589451505526219,
      -0.053469610224293404, -0.05131122224779486, -0.04936786451558955, -0.04760419080679876, -0.04599404362780736,
      -0.044514527644950806, -0.043149085120362196, -0.041881752231651546, -0.04070012329189159, -0.03959608634076319,
      -0.03856121277222757, -0.03758798612092846, -0.03667060342327259, -0.03580330702304199, -0.034980949539941214,
      -0.03419984448403632, -0.03345729258702441, -0.032750645083072634, -0.03207706236670131, -0.031434198925165455,
      -0.030819339766503966, -0.03022987707404655, -0.02966369609308582, -0.029119899745985868, -0.02859762765301987,
      -0.028095244259484106, -0.027611645054765745, -0.027146439613148537, -0.026698327170419773, -0.026265861247483934,
      -0.02584795950731215, -0.0254444249828916, -0.02505398966764291, -0.02467542108043948, -0.02430797747310167,
      -0.023951979645123064, -0.023606796658008217, -0.023271835480496463, -0.022946840436251247, -0.022632355559048897,
      -0.02232751117512044, -0.022031294008905782, -0.021742908040913042, -0.021462666796987603, -0.021190001371881765,
      -0.020924066194290755, -0.02066421394875588, -0.02041059439628788, -0.020163288393328826, -0.019921939617814726]
    kc_pitch: [-33.17984956854118, -23.51735313843461, -19.466896755897974, -17.093458318718948, -15.477126948878661,
      -14.293524227787213, -13.369424273031212, -12.627266602706115, -12.012699305830164, -11.493808213715896,
      -11.047491369240332, -10.659661101843025, -10.318482442598714, -10.014789703622382, -9.742485863878809,
      -9.496935454322982, -9.274659266658832, -9.071747277763823, -8.884630891861265, -8.71204982211593,
      -8.552613841742245, -8.404892237425749, -8.267542258149556, -8.138697470134776, -8.017385422631543,
      -7.903065930534686, -7.795404800000044, -7.693997881201056, -7.598285527252612, -7.507575927253898,
      -7.42134125406104, -7.339053461871931, -7.260291804240579, -7.184927497017766, -7.1128239055968345,
      -7.043667946660187, -6.977332539943602, -6.9139230273704015, -6.853233218960088, -6.794969662925946,
      -6.738899757729464, -6.684980812683254, -6.632859642533609, -6.582189133577824, -6.532746823156569,
      -6.484614814531839, -6.437809497620204, -6.3923660894076875, -6.348385488184272, -6.306127773782435,
      -6.265393110031367, -6.225908105314906, -6.1874426104854, -6.150069145069478, -6.113594120215635,
      -6.0777344265427065, -6.042283599460087, -6.007387021726907, -5.973181038855618, -5.939672291802904]
    kc_torque: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
      0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
      0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
      0.0, 0.0]
    compensation_ramp_start: 8.488671082140234
    compensation_ramp_end: 11.943559939305118
    input_filter_frequency: 0.27563008652801885
    input_filter_order: 2
    input_filter_damping: 0.7
  torque: {k_omega2: 35593496.55943754, region3_mode: constant_torque, region3_pitch_margin: 0.01745,
    region3_hysteresis: 0.0, region3_min_speed_ratio: 0.8, law: tsr_tracking, transition_kp: -224821361.33764818,
    transition_ki: -36290055.155961, reference_speed: null, tsr_reference: wind_estimate, tsr_optimal: 8.7,
    tsr_reference_frequency: 0.3200790779134777, transition_torque_max_ratio: 1.0}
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
    pitch_min: [0.06, 0.06, 0.06, 0.055, 0.045, 0.0325, 0.0175, 0.0025, 0.0, 0.0, 0.0, 0.0, 0.0, 0.028908833341450002,
      0.053517336327656095, 0.06614743609343898, 0.07809403899197565, 0.08955503228757883, 0.10064341049337969,
      0.11143144243989558, 0.12197030993628238, 0.13229590927930934, 0.14243632041878562, 0.1524159914943476,
      0.16225147398923018, 0.1719570486782292, 0.18154742655761658, 0.1910323705886512, 0.20041885961363315,
      0.209715818148842, 0.21893090877979837, 0.22806576635146386, 0.2371256736422686, 0.24611732429814742,
      0.2550436368667327, 0.263904013088195, 0.2726996676852882, 0.2814346496542328, 0.290114478315324,
      0.29873917959469265]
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
tuning: {pi_mode: baseline, omega_pi: 0.15357015001201152, zeta_pi: 1.3078618559434592, omega_pi_detuned: 0.2,
  zeta_pi_detuned: 1.0, omega_pi_low: 0.2, zeta_pi_low: 1.0, omega_pi_high: 0.5, zeta_pi_high: 0.7, compensation: pitch,
  m_beta: -2.3341172552957845, stability_rule: platform_damping, platform_damping_min: 0.05, m_beta_min: -4.0,
  rate_lowpass_frequency: null, omega_pi_floor: 0.03, phi_dot_max: 0.0174533, wind_speed_min: null, wind_speed_max: null,
  operating_points: 60, cable_bandwidth: 1.0, cable_damping: 0.7, ballast_settling_time: 720.0, speed_filter_frequency_ratio: 10.0,
  peak_shaving_thrust_ratio: 0.8357429150492501, peak_shaving_points: 40}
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
  plant: iea15mw_volturnus.plant.yaml
  design:
    objective: {mean_wind: 10.0, tower_del_weight: 0.2, pitch_travel_weight: 0.02, constraint_weight: 10.0,
      soft_constraint_weight: 1.0, bin_power_ratio_min: 1.0, pitch_travel_ratio_max: 1.0, woehler_exponent: 4.0,
      definition: 'J = -100 (E/E_R - 1) + tower_del_weight 100 (D/D_R - 1) + pitch_travel_weight 100 (T/T_R
        - 1) + constraint_weight 100 [per-bin power, peaks] + soft_constraint_weight 100 [pitch travel,
        per-bin speed STD], R the reference (discon_py.design.objective)'}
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
      compensation: {value: pitch, rule: pitch (platform damping)}
      m_beta_min: {value: -4.0, rule: the m_beta bound of the optimizer}
      peak_shaving: {value: true, rule: 'on: the thrust peak is shaved'}
      torque_transition_kp: {value: -224821361.33764818, rule: 'pole placement of the region-2 drivetrain
          at omega_vs, zeta_vs (0.75 v_rated)'}
      torque_transition_ki: {value: -36290055.155961, rule: pole placement of the region-2 drivetrain
          at omega_vs (0.75 v_rated)}
      tsr_reference_frequency: {value: 0.3200790779134777, rule: 'omega_vs: the torque loop''s bandwidth'}
      compensation_ramp_start: {value: 8.488671082140234, rule: ramp_start_ratio x turbine.rated_wind_speed
          (chosen)}
      compensation_ramp_end: {value: 11.943559939305118, rule: compensation_ramp_start + ramp_width_ratio
          x turbine.rated_wind_speed (chosen)}
    chosen:
      omega_pi:
        value: 0.15357015001201152
        bounds: [0.08, 0.4]
        start: 0.2
        meaning: pitch PI closed-loop natural frequency, rad/s
      zeta_pi:
        value: 1.3078618559434592
        bounds: [0.5, 1.5]
        start: 1.0
        meaning: pitch PI closed-loop damping ratio
      m_beta:
        value: -2.3341172552957845
        bounds: [-4.0, 0.0]
        start: -2.0
        meaning: blade pitch compensation share (negative damps the platform)
      peak_shaving_thrust_ratio:
        value: 0.8357429150492501
        bounds: [0.7, 1.0]
        start: 0.85
        meaning: thrust limit / the steady curve's peak thrust
      ramp_start_ratio:
        value: 0.8026850749749459
        bounds: [0.7, 1.1]
        start: 0.9
        meaning: pitch compensation ramp start / rated wind speed
      ramp_width_ratio:
        value: 0.3266927996748698
        bounds: [0.02, 0.4]
        start: 0.15
        meaning: pitch compensation ramp width / rated wind speed
      omega_vs:
        value: 0.3200790779134777
        bounds: [0.05, 0.4]
        start: 0.15
        meaning: TSR tracking torque PI natural frequency, rad/s
      zeta_vs:
        value: 1.0806383599321685
        bounds: [0.5, 1.5]
        start: 1.0
        meaning: TSR tracking torque PI damping ratio
    optimizer: {method: CMA-ES (cma), seed: 20261225, sigma0: 0.25, evaluations: 151, merit: 2.839004697842105}
    reference:
      name: rosco
      what: the model's ROSCO DISCON.IN with ROSCO's libdiscon.so on the built-in simulator, on the training
        winds (discon_py.design.rosco_reference)
      figures: {energy: 8792911.268744381, tower_del: 70110475.08690916, pitch_travel_rate: 0.0013441420077425926,
        peak_overspeed: 0.24377983374570134, peak_platform_pitch: 0.09796180977436722}
    start_figures: {energy: 8815309.405155992, tower_del: 68407979.09331226, pitch_travel_rate: 0.0016237413854156796,
      peak_overspeed: 0.2159193457604185, peak_platform_pitch: 0.09852360988564154}
    result_figures: {energy: 8832871.34400534, tower_del: 59835357.39594035, pitch_travel_rate: 0.0013195734837137094,
      peak_overspeed: 0.2298854896112119, peak_platform_pitch: 0.09606122950969782}
    trace:
    - {generation: 1, evaluations: 11, best_merit: 34.63563414941337, median_merit: 148.79678296820435,
      sigma: 0.2349946368196464, best_so_far: 29.176136069441924}
    - {generation: 2, evaluations: 21, best_merit: 8.310735801263338, median_merit: 80.01967660081286,
      sigma: 0.21577464212902037, best_so_far: 8.310735801263338}
    - {generation: 3, evaluations: 31, best_merit: 10.051831430782132, median_merit: 68.38769092067398,
      sigma: 0.19918259239971936, best_so_far: 8.310735801263338}
    - {generation: 4, evaluations: 41, best_merit: 14.193578265574235, median_merit: 52.9623477010837,
      sigma: 0.19538296572885722, best_so_far: 8.310735801263338}
    - {generation: 5, evaluations: 51, best_merit: 4.143499486876863, median_merit: 33.528086001682794,
      sigma: 0.1785448155578317, best_so_far: 4.143499486876863}
    - {generation: 6, evaluations: 61, best_merit: 7.743970632320179, median_merit: 63.75477714017484,
      sigma: 0.16762557657236396, best_so_far: 4.143499486876863}
    - {generation: 7, evaluations: 71, best_merit: 27.789704133132187, median_merit: 45.20511221521056,
      sigma: 0.15480627259093943, best_so_far: 4.143499486876863}
    - {generation: 8, evaluations: 81, best_merit: 9.561697889558932, median_merit: 50.49858590826958,
      sigma: 0.14464863265850655, best_so_far: 4.143499486876863}
    - {generation: 9, evaluations: 91, best_merit: 12.57570994705423, median_merit: 67.26181819682407,
      sigma: 0.13570223481804658, best_so_far: 4.143499486876863}
    - {generation: 10, evaluations: 101, best_merit: 3.6083559506065463, median_merit: 73.72461953269227,
      sigma: 0.12259368169388808, best_so_far: 3.6083559506065463}
    - {generation: 11, evaluations: 111, best_merit: 5.717488447512632, median_merit: 40.416876259475075,
      sigma: 0.10752853865400659, best_so_far: 3.6083559506065463}
    - {generation: 12, evaluations: 121, best_merit: 4.128744691869952, median_merit: 14.265433925635,
      sigma: 0.10159435725215588, best_so_far: 3.6083559506065463}
    - {generation: 13, evaluations: 131, best_merit: 2.839004697842105, median_merit: 19.71486476208407,
      sigma: 0.09911824278637564, best_so_far: 2.839004697842105}
    - {generation: 14, evaluations: 141, best_merit: 4.463370739177139, median_merit: 27.94360154325796,
      sigma: 0.10911504884879038, best_so_far: 2.839004697842105}
    - {generation: 15, evaluations: 151, best_merit: 6.376018356167079, median_merit: 24.290076369551635,
      sigma: 0.11247477989530125, best_so_far: 2.839004697842105}
