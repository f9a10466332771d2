# Turbine and platform identified by `discon-py identify` from ../../.venv/lib/python3.11/site-packages/Examples/Test_Cases/IEA-15-240-RWT/IEA-15-240-RWT-UMaineSemi/IEA-15-240-RWT-UMaineSemi.fst
# (provenance: where every identified number came from; do not edit by hand)
turbine: {name: IEA 15 MW on VolturnUS-S, rotor_radius: 120.97, hub_height: 150.00008534861206, gearbox_ratio: 1.0,
  rotor_inertia: 352383195.64544725, generator_inertia: 1836784.0, generator_efficiency: 0.95756, rated_rotor_speed: 0.79168,
  min_rotor_speed: 0.5236, rated_generator_torque: 19786800.0, rated_power: 15000000.0, rated_wind_speed: 10.74,
  cut_in_wind_speed: 3.0, cut_out_wind_speed: 25.0, air_density: 1.225, shaft_tilt: 0.10471975511965978,
  rotor_overhang: 12.03172589016537, performance_table: data/Cp_Ct_Cq.IEA15MW.txt}
platform: {pitch_inertia: 55611101962.84381, pitch_damping: 0.0, pitch_stiffness: 2806779269.6425285,
  pitch_stiffness_includes_lines: true, thrust_lever: 154.57711321003882, pitch_quadratic_damping: 36954281364.87748,
  tower_base_height: 15.0, rna_mass: 947784.9809066091, tower_mass: 1466657.2324532112, rna_weight_moment: -64998068.59647939,
  shear_moment_radius: 50.48709235606711, rotor_tilt_moment: -2621333.209217555, tower_centre_height: 58.186875959990445,
  tower_second_moment: 4160344318.530978, pitch_moment_offset: 1559831.7012215238, surge_mass: 32894956.21335982,
  surge_pitch_mass: 0.0, surge_stiffness: 75716.94942799243, surge_cubic_stiffness: 62.283240119577485,
  surge_pitch_stiffness: 1763043.0119892578, surge_damping: 55732.10220612902, surge_quadratic_damping: 983819.2301227509,
  tower_modal_mass: 1245559.594510744, tower_participation_mass: 1259811.8842698012, tower_participation_moment: 183668679.10336542,
  tower_frequency: 2.2050406922241508, tower_damping_ratio: 0.01, tower_drag_area: 531.4270285704085,
  tower_drag_height: 83.4079590077065, wave_height: 1.1, wave_peak_period: 8.52, wave_peak_shape: 0.0,
  wave_excitation_file: data/IEA-15-240-RWT-UMaineSemi.heading0.3, wave_length_scale: 1.0, water_density: 1025.0}
actuators: {pitch_min: 0.0, pitch_max: 1.5708, pitch_floor: null, pitch_rate_max: 0.0349, pitch_actuator_frequency: 10.0,
  pitch_actuator_damping: 0.7, torque_max_ratio: 1.2, torque_min: 0.0, torque_rate_max: 4500000.0, torque_time_constant: 0.05,
  ballast_columns: 3, ballast_column_radius: 51.75, ballast_first_azimuth: 3.141592653589793, ballast_moment_max: 150000000.0,
  ballast_moment_rate_max: 500000.0, ballast_time_constant: 60.0, ballast_water_max: 197000.0, ballast_pump_rate_max: 657.0,
  cable_count: 3, cable_first_azimuth: 3.141592653589793, cable_moment_per_length: -860624.8572374377,
  cable_length_min: -8.0, cable_length_max: 8.0, cable_length_rate_max: 0.5, cable_time_constant: 2.0,
  cable_fairlead_radius: 58.0, cable_fairlead_height: -14.0, cable_anchor_radius: 837.6, cable_anchor_depth: 200.0,
  cable_axial_stiffness: null, cable_pretension: 2437555.3016519416, cable_tension_max: 13000000.0}
controller:
  features: {pitch_compensation: true, torque_compensation: false, ballast_control: false, cable_control: false}
  speed_filter:
    order: 1
    frequency: 1.0081
    damping: 0.7
    notch: false
    notch_frequency: 2.0
    notch_beta_num: 0.0
    notch_beta_den: 0.25
    extra_notch_frequencies: []
    extra_notch_beta_num: []
    extra_notch_beta_den: []
  platform_rate:
    source: platform_motion
    highpass_frequency: 0.01042
    lowpass_frequency: 0.213
    lowpass_damping: 1.0
    integration: trapezoidal
    notch_frequencies: []
    notch_beta_num: []
    notch_beta_den: []
  schedule:
    pitch: [0.05503885087368214, 0.07066589444553668, 0.08361760462787374, 0.09500293243201526, 0.10532321779168426,
      0.1148604807212007, 0.12378596139387547, 0.13221938217065604, 0.14024453107149987, 0.14792403993031855,
      0.1553062052022985, 0.1624296957352, 0.16932521864957495, 0.17601743885937138, 0.18252743325297624,
      0.18887312097309605, 0.19506990622992845, 0.20113032570992068, 0.2070650651893458, 0.21288396639928953,
      0.2185959090445494, 0.22420871325671904, 0.22972904193899202, 0.2351626247499098, 0.24051458199551834,
      0.24578966068628386, 0.2509923518189554, 0.25612685664194834, 0.2611969044723821, 0.26620585553367404,
      0.2711567341507404, 0.2760522023538866, 0.28089464036569745, 0.2856863096057851, 0.2904293959852088,
      0.29512589754880136, 0.2997777517774244, 0.3043869278594785, 0.3089552667497638, 0.3134844040108965,
      0.3179758079515881, 0.32243088531846215, 0.3268508384490263, 0.3312366372649981, 0.33558908774316376,
      0.3399090836789197, 0.3441975667138625, 0.34845549098156325, 0.3526838588805835, 0.3568838020364874,
      0.3610563504740629, 0.3652023471056038, 0.3693224791401334, 0.3734174384486665, 0.3774878281389322,
      0.3815340604990891, 0.3855564413211804, 0.38955534768631406, 0.3935312627051817, 0.39748467774137186]
    kp: [-1.851567568010781, -1.6890962797046354, -1.4680755919523771, -1.3172148271221151, -1.2030915287505695,
      -1.111284310253121, -1.0344262759023093, -0.9681964859833911, -0.9099696738725467, -0.8580540766298426,
      -0.8111404600587536, -0.7683557242334302, -0.7290136781392775, -0.6926426228484845, -0.6587912958222892,
      -0.6271115566205954, -0.5973596638129813, -0.5693325741603111, -0.5428387122074771, -0.5177141622704379,
      -0.49379550212636447, -0.4709757464101124, -0.4491976480301544, -0.4283566480324889, -0.4083673683396019,
      -0.3891590217738229, -0.37067318115083797, -0.3528571600969109, -0.33567966512818603, -0.31909407177271476,
      -0.30305258587452977, -0.28751751764672634, -0.27245806779941756, -0.25785740885645536, -0.24369052865612,
      -0.22993141693572852, -0.21655196766182735, -0.2035286422598798, -0.19083748966059152, -0.1784592501646773,
      -0.16638211516035967, -0.15459877882366196, -0.14309858416073234, -0.13187419927502875, -0.12092511380629847,
      -0.11023596480493789, -0.09978524388378376, -0.08955378775611585, -0.07952736614809507, -0.06969701576026878,
      -0.06005418967203946, -0.050593482350536345, -0.041312307310260435, -0.03221088012209131, -0.023288882210499344,
      -0.014548180964973954, -0.005980181043108666, 0.0024256901507056653, 0.010680405754888586, 0.018794787790556072]
    ki: [-0.24024250467645117, -0.23899762169697908, -0.20845382571722482, -0.18819209115863708, -0.17327766572092723,
      -0.1615717520675276, -0.15199549521254022, -0.1439275377437124, -0.13697328391637695, -0.13088809108351257,
      -0.1254880115103425, -0.12064979271105625, -0.11626791779797548, -0.11227695666005247, -0.10861808644790631,
      -0.10524510187774164, -0.10212171801069077, -0.09921292057191324, -0.09649643410378528, -0.09395423155916711,
      -0.09156540901971434, -0.08931455086982107, -0.0871892679150717, -0.08517577445773075, -0.08326398151324475,
      -0.08144635727371936, -0.0797170293658725, -0.07806923368679972, -0.0764970589360119, -0.074994846341603,
      -0.07355566554823316, -0.07217400677763663, -0.07084569059272958, -0.06956979582482745, -0.06834305059668874,
      -0.06716234963064274, -0.06602591703137647, -0.06493203110916566, -0.06387708945798307, -0.06285785686781059,
      -0.061872709210944524, -0.06092039769518441, -0.059997717186938415, -0.059102086244954874, -0.05823320516619218,
      -0.05739131516302231, -0.05657475571510358, -0.05578227355415314, -0.0550141003737461, -0.05427032571003754,
      -0.05354838497829719, -0.05284599357978617, -0.0521620837954143, -0.05149725887388203, -0.05084953272222391,
      -0.050217168881641086, -0.04959916363926714, -0.04899647382165622, -0.04840860796137132, -0.04783484278037768]
    kc_pitch: [-46.594392828943384, -32.24631170867161, -27.737820643735155, -24.835645596570842, -22.765364113670326,
      -21.187653860629624, -19.933659072846496, -18.908365333904193, -18.047287002950977, -17.31206177995236,
      -16.67543223976155, -16.11857539399387, -15.623978572921505, -15.18173646000346, -14.78409220600308,
      -14.424694485915635, -14.097614244908934, -13.796512942709265, -13.51893450019332, -13.263054429880588,
      -13.026309500138291, -12.80633201835181, -12.600420247433723, -12.406883026261507, -12.22464088846081,
      -12.052992741352872, -11.891406874722842, -11.739003838537686, -11.594648332267813, -11.457700478742474,
      -11.32726102118557, -11.202593018948587, -11.083164022164437, -10.968938639910537, -10.859505251409216,
      -10.754534269859132, -10.654069425355422, -10.558065061020871, -10.466057108139784, -10.377585995217924,
      -10.292415650802617, -10.210309685343136, -10.130684972381289, -10.053051160573851, -9.977288541889028,
      -9.90369286917239, -9.832271633016832, -9.763070278978095, -9.696340259698482, -9.632193143785262,
      -9.570197377673773, -9.509935760433924, -9.451194181758602, -9.39403975467208, -9.338049577817161,
      -9.282825597391854, -9.228309426284008, -9.174845196364949, -9.122503490615388, -9.071307214092277]
    kc_torque: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
      0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
      0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
      0.0, 0.0]
    input_filter_frequency: 0.0
    input_filter_order: 1
    input_filter_damping: 0.7
  torque: {k_omega2: 32805200.0, region3_mode: constant_torque, region3_pitch_margin: 0.0174533, region3_hysteresis: 0.0087266,
    region3_min_speed_ratio: 0.8, law: k_omega2, transition_kp: 0.0, transition_ki: 0.0, reference_speed: null,
    tsr_reference: wind_estimate, tsr_optimal: 8.0, tsr_reference_frequency: 0.2094, transition_torque_max_ratio: 1.0}
  setpoint_smoother: {enabled: false, torque_gain: 1.0, pitch_gain: 0.001, frequency: 0.6283, first_call_power: measured}
  wind_estimator:
    mode: extended_kalman
    frequency: 0.20944
    hub_wind_frequency: 0.020944
    gamma: 0.0
    pole_wind_speeds: [3.0, 3.564102564102564, 4.128205128205128, 4.6923076923076925, 5.256410256410256,
      5.82051282051282, 6.384615384615385, 6.948717948717949, 7.512820512820513, 8.076923076923077, 8.64102564102564,
      9.205128205128204, 9.76923076923077, 10.333333333333332, 10.897435897435898, 11.461538461538462,
      12.025641025641026, 12.58974358974359, 13.153846153846153, 13.717948717948717, 14.282051282051281,
      14.846153846153847, 15.41025641025641, 15.974358974358974, 16.53846153846154, 17.102564102564102,
      17.666666666666664, 18.23076923076923, 18.794871794871796, 19.358974358974358, 19.923076923076923,
      20.487179487179485, 21.05128205128205, 21.615384615384617, 22.17948717948718, 22.743589743589745,
      23.307692307692307, 23.871794871794872, 24.435897435897434, 25.0]
    poles: [-0.016906577559445513, -0.02124750478639554, -0.02680380524807753, -0.03376920199647954, -0.042749314510384794,
      -0.05348931986053429, -0.05838618879444704, -0.058418109740027195, -0.06106286987831263, -0.06564779526166717,
      -0.07023272064502173, -0.07481764602837623, -0.07940257141173081, -0.08398749679508533, -0.06056184919159231,
      -0.059711170234868396, -0.06731450313955624, -0.07805031673817006, -0.09070558519203767, -0.10474172965018136,
      -0.11981864985886939, -0.1358455844180665, -0.15261019947528376, -0.17014777634611356, -0.1883225353550111,
      -0.20711115253115453, -0.22653024825950832, -0.24651291172906417, -0.26703285709926, -0.28806142829244513,
      -0.3096323165681885, -0.3317585349357543, -0.35437587217694166, -0.37737647826922716, -0.4007910962852739,
      -0.42471620535249205, -0.4491328256337954, -0.47395209490274354, -0.49907637412436945, -0.5245568746259699]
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
    pitch_min: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.014544064769165418, 0.04128747183007091,
      0.06085521670215237, 0.07326398090884323, 0.08508115826728552, 0.09646435905828948, 0.10750790019939571,
      0.11827342110936526, 0.1288059001657949, 0.1391359894153203, 0.14929094533810017, 0.15929113586604443,
      0.16915162987904375, 0.1788868194751776, 0.1885101822771199, 0.1980296281321044, 0.20745217713278347,
      0.21678814215962683, 0.22604161905041759, 0.2352154716557271, 0.24431551248176075, 0.25334824581461424,
      0.26231417741454655, 0.2712132695742354, 0.28004778374607986, 0.2888233505865153, 0.2975426916001145,
      0.30620511454094135]
  pitch_actuator: {model: none, frequency: 3.14, damping: 0.707}
  ipc: {mode: none, ramp_start_wind_speed: 0.0, ramp_end_wind_speed: 0.0, kp_1p: 0.0, kp_2p: 0.0, ki_1p: 0.0,
    ki_2p: 0.0, azimuth_offset_1p: 0.0, azimuth_offset_2p: 0.0, integral_limit: 0.0, saturation: none,
    actuator_frequency: 0.0, moment_filter_damping: 0.7}
  flaps: {mode: none, kp: 0.0, ki: 0.0, return_gain: 2.864788975654116, max_angle: 0.1745, lowpass_frequency: 0.0,
    lowpass_damping: 1.0, highpass_frequency: 0.1, moment_notch: false}
  initialisation: {first_call: step}
  ballast: {average_time_constant: 120.0, integral_gain: 0.0, target_pitch: 0.0}
  cable: {kp: 0.0, ki: 0.0, kd: 0.0, derivative_time_constant: 0.5, moment_max: 10000000.0}
  safety: {overspeed_protection: true, overspeed_ratio: 1.5, stall_speed_ratio: 0.1}
tuning: {pi_mode: baseline, omega_pi: 0.25, zeta_pi: 1.0, omega_pi_detuned: 0.12, zeta_pi_detuned: 1.0,
  omega_pi_low: 0.2, zeta_pi_low: 1.0, omega_pi_high: 0.5, zeta_pi_high: 0.7, compensation: pitch, m_beta: -3.5,
  stability_rule: platform_damping, platform_damping_min: 0.05, m_beta_min: -4.0, rate_lowpass_frequency: 0.213,
  omega_pi_floor: 0.03, phi_dot_max: 0.0174533, wind_speed_min: 11.0, wind_speed_max: 25.0, operating_points: 60,
  cable_bandwidth: 1.0, cable_damping: 0.7, ballast_settling_time: 720.0, speed_filter_frequency_ratio: 10.0,
  peak_shaving_thrust_ratio: 0.8, peak_shaving_points: 40}
interface: {stc_group_size: 25, ballast_first_stc_group: 1, cable_first_channel: 1, log: false, log_decimation: 1}
provenance:
  generated_by: discon-py identify
  model: ../../.venv/lib/python3.11/site-packages/Examples/Test_Cases/IEA-15-240-RWT/IEA-15-240-RWT-UMaineSemi/IEA-15-240-RWT-UMaineSemi.fst
  openfast: This program is licensed under Apache License Version 2.0 and comes with ABSOLUTELY NO WARRANTY.
  training_cases:
  - {wind_speed: 14.0, seed: 1001}
  - {wind_speed: 14.0, seed: 1002}
  - {wind_speed: 17.0, seed: 1001}
  - {wind_speed: 17.0, seed: 1002}
  - {wind_speed: 20.0, seed: 1001}
  - {wind_speed: 20.0, seed: 1002}
  - {wind_speed: 16.11, wind: steady}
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
  - {run: held_sp14_889_pp1_972, key: ffc4029a9b66c869ca127c335b696a2dac0c2782575e531e0f0648d67250edf7,
    tmax: 1.0}
  - {run: held_sp12_889_pp1_972, key: 03c6628f539290bc6ae20514ef87079ee5bb0a5811b28c78d2540498d60379c3,
    tmax: 1.0}
  - {run: held_sp13_889_pp2_472, key: 1329fe93ac51100409f0422130d047efd216bcbea8924898b5996be237a81567,
    tmax: 1.0}
  - {run: held_sp13_889_pp1_472, key: acf77f8af909cfb5b8f79309b63385138f41bf62318a9fd44b64bbf56223cb59,
    tmax: 1.0}
  - {run: decay_pitch, key: c2524684199793a303817164a080e17d5506ecc6a94fcbe9b3d3317795e0d61d, tmax: 200.0}
  - {run: decay_surge, key: c53e3f1bbfb5a3b5f88418c7bdc4cfc861007d5d18e5a3ac115e82fc67d85701, tmax: 600.0}
  - {run: held_sp13_889_pp1_972_L1p1_000, key: fc4f186387f8388f85af843da8a1cfeb8cb7e9e239d0a41670cdf160b8390bea,
    tmax: 1.0}
  - {run: held_sp13_889_pp1_972_L1m1_000, key: 9df3f1e625584e707abf74c1df180a3f035b52cf4c8028da1cbc3b622971fabe,
    tmax: 1.0}
  - {run: held_sp13_889_pp1_972_L2p1_000, key: fe15d2f5e7696fb03c254ef235b4f01635104eb0c33e481efb2bdbf82f3ea4f4,
    tmax: 1.0}
  - {run: held_sp13_889_pp1_972_L2m1_000, key: f5cffd20ac5b28016b87e7f7ec66b42c39664679215f307431f40b8309b53fd6,
    tmax: 1.0}
  - {run: held_sp13_889_pp1_972_L3p1_000, key: 8ce7fb618ce175a6b33bea23b83cc9c79b80ee47a6ee7bb59efe72c9eaf34418,
    tmax: 1.0}
  - {run: held_sp13_889_pp1_972_L3m1_000, key: 046e6a7c981140dd9cfa4f200f7a98da05efd40436dc37cca5f6879258cf856f,
    tmax: 1.0}
  - {run: steady_16_110ms_shear0_000, key: ecc03a6e6003a59b7d4027567bc001bf1d5ff221476092ed7317fd2aeaa8a676,
    tmax: 200.0}
  - {run: steady_16_110ms_shear0_200, key: d36786c086fa359605e50747e442508c869d3a9ba1b48eae8333336e7b931641,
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
        omega A, least squares (D = 0)', residual: 0.037831, observed: 'from 0.1242 rad: period 28.91
        s, damping ratios per half cycle 0.0394, 0.0321, 0.0303, 0.0279, 0.0249, 0.0241, 0.0206, 0.0206,
        0.0196, 0.0177, 0.0181, 0.0151'}
    platform.pitch_stiffness:
      run: &id002 [held_sp14_889_pp1_972, held_sp12_889_pp1_972, held_sp13_889_pp2_472, held_sp13_889_pp1_472]
      fit: 'WAMIT .hst + weight -M g z_G + MoorDyn''s central differences at the operating offset 13.89
        m, 1.97 deg (OpenFAST''s mean offset in steady_16_110ms_shear0_000 (steady 16.11 m/s, the model''s
        ROSCO)), about z_rc; residual: the mooring matrix''s asymmetry'
      residual: 0.050246
    platform.pitch_stiffness_includes_lines: {source: the mooring's stiffness is in pitch_stiffness}
    platform.thrust_lever: {source: 'hub height minus z_rc = m_x,phi / m_x,x = -4.577 m (structure + IEA-15-240-RWT-UMaineSemi.1
        (period -1) and ElastoDyn''s masses)'}
    platform.pitch_quadratic_damping: {run: decay_pitch, fit: 'equivalent linear damping per cycle, (8/(3
        pi)) B omega A, least squares (D = 0)', residual: 0.037831}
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
      run: &id001 [held_sp0_000_pp0_000, held_sp5_000_pp0_000, held_sp10_000_pp0_000, held_sp15_000_pp0_000,
        held_sp20_000_pp0_000, held_sp25_000_pp0_000]
      fit: least squares of F(s) - F(0) = -(k1 s + k3 s^3)
      residual: 0.003609
    platform.surge_cubic_stiffness:
      run: *id001
      fit: least squares of F(s) - F(0) = -(k1 s + k3 s^3)
      residual: 0.003609
    platform.surge_pitch_stiffness:
      run: *id002
      fit: the symmetrised coupling at the operating offset 13.89 m, 1.97 deg (OpenFAST's mean offset
        in steady_16_110ms_shear0_000 (steady 16.11 m/s, the model's ROSCO))
      residual: 0.050246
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
      run: [held_sp13_889_pp1_972_L1p1_000, held_sp13_889_pp1_972_L1m1_000, held_sp13_889_pp1_972_L2p1_000,
        held_sp13_889_pp1_972_L2m1_000, held_sp13_889_pp1_972_L3p1_000, held_sp13_889_pp1_972_L3m1_000]
      fit: least squares of g_i = c cos(a_i) over the lines
      residual: 0.228593
    actuators.cable_fairlead_radius: {source: MoorDyn line 1's fairlead}
    actuators.cable_fairlead_height: {source: MoorDyn line 1's fairlead}
    actuators.cable_anchor_radius: {source: MoorDyn line 1's anchor}
    actuators.cable_anchor_depth: {source: MoorDyn line 1's anchor}
    actuators.cable_pretension: {run: held_sp0_000_pp0_000, fit: '|(F_x, F_z)| of line 1''s fairlead force
        at rest (its vertical plane)', residual: 0.0}
    platform.pitch_moment_offset: {run: steady_16_110ms_shear0_000, fit: k_t (OpenFAST's mean pitch 1.9716
        deg - the built-in static pitch 1.9397 deg under OpenFAST's mean thrust and tilt moment), residual: 0.000283}
    platform.shear_moment_radius:
      run: [steady_16_110ms_shear0_000, steady_16_110ms_shear0_200]
      fit: M_y = (dF_a/dv) r_s^2 s_z + M_0 from LSSTipMys at shear exponents 0 and 0.2, 16.11 m/s
      residual: 0.0
    platform.rotor_tilt_moment: {run: steady_16_110ms_shear0_000, fit: 'M_y = (dF_a/dv) r_s^2 s_z + M_0
        from LSSTipMys at shear exponents 0 and 0.2, 16.11 m/s', residual: 0.0}
  kept: {}
  copied:
    turbine.performance_table: {from: ../../src/discon_py/data/Cp_Ct_Cq.IEA15MW.txt, sha256: 536345ba152428c42aac6bcee87d11f23685a31d2c9c1d264adb8df61fff25e1}
    platform.wave_excitation_file: {from: ../../.venv/lib/python3.11/site-packages/Examples/Test_Cases/IEA-15-240-RWT/IEA-15-240-RWT-UMaineSemi/HydroData/IEA-15-240-RWT-UMaineSemi.3,
      rows: 'heading 0, modes 1 and 5', sha256: a6fd78f6cb35dcbb79ab82982cee5c5abd11ca6ddc44b6f6f8d657032fb1ed35}
