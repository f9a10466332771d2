# Controller designed by `discon-py init` on the plant iea22mw_semi.plant.yaml
# (provenance.design: the objective, the training winds, every derived and chosen value, the optimizer's trace; do not edit by hand)
turbine: {name: IEA-22-280-RWT-Semi, rotor_radius: 142.0, hub_height: 170.0, gearbox_ratio: 1.0, rotor_inertia: 708028846.727571,
  generator_inertia: 3117597.5395135996, generator_efficiency: 0.9540000000000001, rated_rotor_speed: 0.73944,
  min_rotor_speed: 0.19331, rated_generator_torque: 31187000.0, rated_power: 22000000.0, rated_wind_speed: 10.765274862513259,
  cut_in_wind_speed: 3.0, cut_out_wind_speed: 25.0, air_density: 1.225, shaft_tilt: 0.1047197551196598,
  rotor_overhang: 14.0, performance_table: data/IEA-22-280-RWT_Cp_Ct_Cq.txt}
platform: {pitch_inertia: 89218022669.6748, pitch_damping: 0.0, pitch_stiffness: 4765246155.387679, pitch_stiffness_includes_lines: true,
  thrust_lever: 175.47420059213493, pitch_quadratic_damping: 78687949980.50708, tower_base_height: 15.0,
  rna_mass: 1217711.1853971863, tower_mass: 1577541.5576832863, rna_weight_moment: -97854751.10748397,
  shear_moment_radius: 54.22240354143495, rotor_tilt_moment: -5671950.432250344, tower_centre_height: 76.60706957578705,
  tower_second_moment: 8644319168.386581, pitch_moment_offset: 769501.047158573, surge_mass: 42605724.31127083,
  surge_pitch_mass: 0.0, surge_stiffness: 136273.73012550717, surge_cubic_stiffness: 113.9626662757461,
  surge_pitch_stiffness: 3302426.9398621097, surge_damping: 16335.27807175896, surge_quadratic_damping: 781520.7834323782,
  tower_modal_mass: 1641653.5417605296, tower_participation_mass: 1676123.2143748533, tower_participation_moment: 278637800.2410118,
  tower_frequency: 1.3094310440746655, tower_damping_ratio: 0.0033, tower_drag_area: 482.7373333700702,
  tower_drag_height: 89.49598745897977, wave_height: 0.83, wave_peak_period: 6.9, wave_peak_shape: 0.0,
  wave_excitation_file: data/IEA-22-280-RWT-Semi.heading0.3, wave_length_scale: 1.0, water_density: 1025.0}
actuators: {pitch_min: -0.07, pitch_max: 1.57, pitch_floor: -0.07, pitch_rate_max: 0.03491, pitch_actuator_frequency: 10.0,
  pitch_actuator_damping: 0.7, torque_max_ratio: 1.1, torque_min: 0.0, torque_rate_max: 4500000.0, torque_time_constant: 0.05,
  ballast_columns: 3, ballast_column_radius: 50.0, ballast_first_azimuth: 0.0, ballast_moment_max: 0.0,
  ballast_moment_rate_max: 0.0, ballast_time_constant: 60.0, ballast_water_max: null, ballast_pump_rate_max: null,
  cable_count: 3, cable_first_azimuth: 3.141592653589793, cable_moment_per_length: -1493047.5109681543,
  cable_length_min: -1.0, cable_length_max: 1.0, cable_length_rate_max: 0.5, cable_time_constant: 1.0,
  cable_fairlead_radius: 65.0, cable_fairlead_height: -18.144, cable_anchor_radius: 837.8, cable_anchor_depth: 200.0,
  cable_axial_stiffness: 100000000.0, cable_pretension: 3842716.1667217393, cable_tension_max: 10000000.0}
controller:
  features: {pitch_compensation: true, torque_compensation: false, ballast_control: false, cable_control: false}
  speed_filter:
    order: 2
    frequency: 0.6547155220373327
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
    highpass_frequency: 0.011555437082988685
    lowpass_frequency: 0.23110874165977371
    lowpass_damping: 1.0
    integration: backward_euler
    notch_frequencies: [1.4799]
    notch_beta_num: [0.0]
    notch_beta_den: [0.25]
  schedule:
    pitch: [0.0753797965003389, 0.09318941889441124, 0.10715712163948587, 0.11907483796894568, 0.12963838378961723,
      0.13925679255494652, 0.14817831964634542, 0.15655451607927712, 0.16448597979849677, 0.17204616242292536,
      0.17929101634143166, 0.18626416608521462, 0.19300035094738618, 0.19952757081234143, 0.2058694009020178,
      0.2120460225303508, 0.2180746087813638, 0.22396963970275222, 0.22974326949359347, 0.2354056773087368,
      0.24096450816341003, 0.24642493238957064, 0.2517922658197468, 0.2570722383365548, 0.26227055039765546,
      0.26739267700745517, 0.272444062487996, 0.27742997040472755, 0.28235530038266765, 0.28722381911669215,
      0.29203803876617795, 0.29679999345649877, 0.30151127277801104, 0.3061735819195658, 0.3107889725333056,
      0.31535986013669115, 0.3198889804694717, 0.32437929889737116, 0.3288337969290739, 0.3332541749950231,
      0.33764080917838046, 0.3419935019709198, 0.3463118693542566, 0.3505956080237586, 0.35484458503132665,
      0.35905889169919825, 0.3632388697186001, 0.36738511397775975, 0.3714984563225949, 0.3755800096944333,
      0.3796314607024078, 0.38365457666166203, 0.38765092228448594, 0.39162158403883185, 0.3955672906562987,
      0.399488670049924, 0.4033862736768603, 0.4072605945005917, 0.41111208493061446, 0.41494117467683267]
    kp: [-2.229308431967681, -2.2190328379306274, -2.097272645492803, -2.063497794799409, -1.8602087703993408,
      -1.70482011551205, -1.5797290220470266, -1.4749004431483208, -1.3849340423782273, -1.306291600522889,
      -1.2364917772497546, -1.1737417759713327, -1.1167405163167639, -1.0646233500746263, -1.0167263750414632,
      -0.9724870694165666, -0.9314267658023802, -0.8931348422982431, -0.8572520165558238, -0.8234648659522468,
      -0.7912343830502053, -0.7603518205125291, -0.7307754580703809, -0.7024582977097646, -0.6753884184388258,
      -0.6495041346854372, -0.6247295367463025, -0.600988482160525, -0.5781900530057649, -0.55614713487441,
      -0.5347943738556241, -0.5141282385738961, -0.49415356444843833, -0.47484110195520635, -0.45616215685283096,
      -0.4380881100839231, -0.42059072585966284, -0.40364315708475806, -0.3871863828489213, -0.3710757991185284,
      -0.3552998415665386, -0.3398671395723455, -0.32476435198012277, -0.3099774198760419, -0.2954930851515826,
      -0.28129840065890677, -0.2673805652348969, -0.2537270163186474, -0.24032572249106454, -0.22718102066334897,
      -0.21430455650369087, -0.20168184350796026, -0.18931461162397392, -0.177245466612697, -0.16546794220051939,
      -0.1539703225694042, -0.1427415509039103, -0.13177095550628246, -0.12104799195418588, -0.11056200081514289]
    ki: [-0.12436233487971352, -0.15374673399276484, -0.15956922192992978, -0.17279958995499337, -0.1565393253339692,
      -0.1443921394175756, -0.1348082421405888, -0.1269032071961004, -0.12021450250575524, -0.1144485113588779,
      -0.1094001818748035, -0.1049219826644298, -0.10090613623052305, -0.09727962707620533, -0.09398962510118018,
      -0.09099068903315294, -0.08824326130498107, -0.08571265059707356, -0.08336871135640196, -0.0811845506188784,
      -0.07911086362230609, -0.07713181344214896, -0.07524872318057728, -0.07346181539306086, -0.07176989548324754,
      -0.07017032866799892, -0.06865922793576013, -0.06723164720431957, -0.06587976385173784, -0.06458307406669107,
      -0.0633339452263884, -0.062129602153015294, -0.060969406062600866, -0.05985400404744031, -0.05878454981885925,
      -0.057762216968455585, -0.05678784530761646, -0.05586168903826256, -0.05497815436494717, -0.05411582545597351,
      -0.05326884277840299, -0.052434684492740656, -0.05161247808666529, -0.05080225666938552, -0.0500046688169667,
      -0.04922074783465984, -0.04845172196356977, -0.04769886181160512, -0.046963360979235154, -0.0462492598234698,
      -0.045561222252569054, -0.04489756723355226, -0.044256415432857195, -0.04363606136855583, -0.043035054172749644,
      -0.04245212011543611, -0.04188615050937381, -0.04133619241215941, -0.0408014397604966, -0.04028122490255017]
    kc_pitch: [-63.409857542675844, -45.47861017940228, -37.83929350626522, -33.003019231205826, -29.699858515970444,
      -27.33205065630468, -25.529216728571757, -24.0817699449463, -22.884937666491815, -21.87640420869785,
      -21.013118143198586, -20.264420217726393, -19.60753722303839, -19.02596566342099, -18.508908440938015,
      -18.04693883226617, -17.631647392962517, -17.255536601633583, -16.9123407409353, -16.596411771838977,
      -16.297872068123436, -16.01436808499852, -15.747262934964773, -15.4974435464456, -15.263940110365843,
      -15.046645038135248, -14.84527147821134, -14.659041983824594, -4.678112104472373, -4.625128170511666,
      -4.574297727396004, -4.525157719403994, -4.477506277603986, -4.431641071653547, -4.3879124471085635,
      -4.34665568075683, -4.308139959344308, -4.272529144361016, -4.239452933171139, -4.207138744461382,
      -4.174875806575324, -4.142261204454526, -4.109300167480619, -4.07611970519008, -4.042913137004311,
      -4.009911258077936, -3.9773579825680785, -3.945490180238732, -3.914521336861215, -3.8848774441673526,
      -3.856987524391011, -3.8307044284481684, -3.805747391210027, -3.7815764478950955, -3.758047654776694,
      -3.7350793929909583, -3.7126071949832014, -3.6905837539704414, -3.668978871817878, -3.647779348962095]
    kc_torque: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
      0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
      0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
      0.0, 0.0]
    compensation_ramp_start: 8.686656016254483
    compensation_ramp_end: 11.323019180777244
    input_filter_frequency: 0.16367888050933319
    input_filter_order: 2
    input_filter_damping: 0.7
  torque: {k_omega2: 75640413.31528965, region3_mode: constant_torque, region3_pitch_margin: 0.01745,
    region3_hysteresis: 0.0, region3_min_speed_ratio: 0.8, law: tsr_tracking, transition_kp: -163507456.7130213,
    transition_ki: -13877791.939511208, reference_speed: null, tsr_reference: wind_estimate, tsr_optimal: 8.884350000000001,
    tsr_reference_frequency: 0.13969493650228215, transition_torque_max_ratio: 1.0}
  setpoint_smoother: {enabled: true, torque_gain: 1.0, pitch_gain: 0.001, frequency: 0.6283, first_call_power: rosco}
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
    poles: [-0.03296791335560021, -0.044973099355088135, -0.052091143857332295, -0.05920918835957647,
      -0.06632723286182061, -0.0734452773640648, -0.08056332186630896, -0.08768136636855313, -0.09479941087079725,
      -0.10191745537304148, -0.1090354998752856, -0.1161535443775298, -0.12327158887977399, -0.1303896333820181,
      -0.13488112354715562, -0.041289598266731106, -0.04586203466640757, -0.05366985772103557, -0.0628951146526741,
      -0.07310048509884703, -0.08410884267915197, -0.09578662691438904, -0.10800152681621493, -0.12066217877165977,
      -0.13385985263759062, -0.14761555247376248, -0.16195380237973675, -0.1768061036588869, -0.19198343586762573,
      -0.2075323156371898, -0.22359584926420298, -0.24015231937725626, -0.25698444183724356, -0.2741266894334933,
      -0.2917308807425476, -0.30995119125881715, -0.3288381052525514, -0.3481125515142899, -0.3676164768727613,
      -0.3873286270960177]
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
    pitch_min: [0.01999999999999999, 0.010999999999999996, 0.010999999999999996, 0.010999999999999996,
      0.010999999999999996, 0.010999999999999996, 0.010999999999999996, 0.010999999999999996, 0.010999999999999996,
      0.010999999999999996, 0.010999999999999996, 0.010999999999999996, 0.010999999999999996, 0.010999999999999996,
      0.023528120912208877, 0.060081274787631506, 0.0727666731310063, 0.08475995870164249, 0.0962499882554963,
      0.10736368062055082, 0.11818109563707485, 0.12876515958102985, 0.139153564150712, 0.14936156503165182,
      0.1594094870666115, 0.1693188501598079, 0.1791020520783146, 0.18876294421673423, 0.19830559668305392,
      0.20774299839826038, 0.21708951216652472, 0.22635533035395, 0.23554349283489295, 0.2446508877333261,
      0.25367531187693504, 0.2626157152680967, 0.27147261546576473, 0.28025096387560877, 0.28896278686703303,
      0.29762167206761514]
  pitch_actuator: {model: second_order, frequency: 6.2831, damping: 0.707}
  ipc: {mode: none, ramp_start_wind_speed: 0.0, ramp_end_wind_speed: 0.0, kp_1p: 0.0, kp_2p: 0.0, ki_1p: 0.0,
    ki_2p: 0.0, azimuth_offset_1p: 0.0, azimuth_offset_2p: 0.0, integral_limit: 0.0, saturation: none,
    actuator_frequency: 0.0, moment_filter_damping: 0.7}
  flaps: {mode: none, kp: 0.0, ki: 0.0, return_gain: 2.864788975654116, max_angle: 0.1745, lowpass_frequency: 0.0,
    lowpass_damping: 1.0, highpass_frequency: 0.1, moment_notch: false}
  initialisation: {first_call: hold}
  ballast: {average_time_constant: 120.0, integral_gain: 15529933.28281414, target_pitch: 0.0}
  cable: {kp: 30265692223.51357, ki: 19998122512.947132, kd: 96131147481.8421, derivative_time_constant: 0.15025791238678396,
    moment_max: 0.0}
  safety: {overspeed_protection: false, overspeed_ratio: 1.5, stall_speed_ratio: 0.1}
tuning: {pi_mode: baseline, omega_pi: 0.1935366945487873, zeta_pi: 1.2662645871318217, omega_pi_detuned: 0.2,
  zeta_pi_detuned: 1.0, omega_pi_low: 0.2, zeta_pi_low: 1.0, omega_pi_high: 0.5, zeta_pi_high: 0.7, compensation: pitch,
  m_beta: -1.291735895033948, stability_rule: platform_damping, platform_damping_min: 0.05, m_beta_min: -4.0,
  rate_lowpass_frequency: null, omega_pi_floor: 0.03, phi_dot_max: 0.0174533, wind_speed_min: null, wind_speed_max: null,
  operating_points: 60, cable_bandwidth: 1.0, cable_damping: 0.7, ballast_settling_time: 720.0, speed_filter_frequency_ratio: 10.0,
  peak_shaving_thrust_ratio: 0.7015401348241747, peak_shaving_points: 40}
interface: {stc_group_size: 25, ballast_first_stc_group: 1, cable_first_channel: 1, log: false, log_decimation: 1}
provenance:
  generated_by: discon-py init
  model: ../../build/iea22/IEA-22-280-RWT-Semi-v5-1b1788be26e5b68e/IEA-22-280-RWT-Semi/IEA-22-280-RWT-Semi.fst
  openfast: This program is licensed under Apache License Version 2.0 and comes with ABSOLUTELY NO WARRANTY.
  training_cases:
  - {wind_speed: 16.147912, wind: steady}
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
  - {run: held_sp0_000_pp0_000, key: 5331318a61a2f4de5c57e91a5bf62e8724e3ba47cca86057fa22b4ccbe41c7a1,
    tmax: 1.0}
  - {run: held_sp5_000_pp0_000, key: eea08dac95ffcdf5b97ac3b43cecd87095ea97ed164f1051808571a54b51a04d,
    tmax: 1.0}
  - {run: held_sp10_000_pp0_000, key: 0427d1d63d05098291dc842ba73311181cf0e9c56c8e10a7ae4f31388386cb60,
    tmax: 1.0}
  - {run: held_sp15_000_pp0_000, key: be3c57646331bf58fc1dbbc251f78b8ef3be567269e32b9b04c5f840fb396a1a,
    tmax: 1.0}
  - {run: held_sp20_000_pp0_000, key: 9148c8a1c80f5632e40a6d3af8980e0b2d227af49e11055f376870b5a4f9384f,
    tmax: 1.0}
  - {run: held_sp25_000_pp0_000, key: 8ac0ee29e64035333ca297ef0f129ea43b6905c8009779231e1ca63942602d1b,
    tmax: 1.0}
  - {run: held_sp13_183_pp2_078, key: 2b2ec5dd34c282825e9fea18d5317b00990702f906024f17c5cec1c3b4ffd4c6,
    tmax: 1.0}
  - {run: held_sp11_183_pp2_078, key: 1878d7eabbc18197f48b3d1010eb22d433b4d464b71edd045b927fe2ba45645a,
    tmax: 1.0}
  - {run: held_sp12_183_pp2_578, key: 3d948c7c6dfe1b25d352d783564961267ca0f0758e70aa518b7c779c25e40d34,
    tmax: 1.0}
  - {run: held_sp12_183_pp1_578, key: c1022f7d8aa29c0259dc0809ed18e99ce35487147d7318137dcd1244c4c736f7,
    tmax: 1.0}
  - {run: decay_pitch, key: 5d9804c5240b60735d4fc55b39bf1506b8d4af74f2976348da49fa48bdb87154, tmax: 200.0}
  - {run: decay_surge, key: c5d94aedac2969492285f58240fc9cdfa5798886008f422ab0a72babb5492c42, tmax: 600.0}
  - {run: held_sp12_183_pp2_078_L1p1_000, key: fdfac1a9c223e0785aacd7e4c21371560f245bd0fcf3059479c6f9483b3438bb,
    tmax: 1.0}
  - {run: held_sp12_183_pp2_078_L1m1_000, key: 4636ca0a007583986e5d3e7ee0d233083cf4e7bd43964da6369d02616988868f,
    tmax: 1.0}
  - {run: held_sp12_183_pp2_078_L2p1_000, key: 14ac1bc3679b2b41bcc442df408ad66ede2cb5269fb135b2a6b0e5d72927a6a7,
    tmax: 1.0}
  - {run: held_sp12_183_pp2_078_L2m1_000, key: fc77a1d0696b60ee3274a9f21bd05b180f7c23950831538ff87f8352e7b69bbf,
    tmax: 1.0}
  - {run: held_sp12_183_pp2_078_L3p1_000, key: 67a09243eba1750daeabba82bd52994c22945976852607cd0904b1bb60290f5b,
    tmax: 1.0}
  - {run: held_sp12_183_pp2_078_L3m1_000, key: 2522a3476a1c975b803fa4c9863198c674d0774bd4bb0a5cc7f10cf900a33aa1,
    tmax: 1.0}
  - {run: steady_16_148ms_shear0_000, key: a2308ca18104aa715bc0c49e5c260014bd88a8947b9be58ec160bbd34f73c27b,
    tmax: 200.0}
  - {run: steady_16_148ms_shear0_200, key: f407851565dae48900707da886ae53c310a59c669134f6cd536480a4b25a0229,
    tmax: 200.0}
  cache: 'discon_py.openfast.result_cache (the key: SHA-256 of the deck, its files, the controller and
    OpenFAST)'
  values:
    turbine.rotor_radius: {source: IEA-22-280-RWT-Semi.fst (ElastoDyn) TipRad}
    turbine.hub_height: {source: IEA-22-280-RWT-Semi.fst (ElastoDyn) TowerHt + Twr2Shft + |OverHang| sin(tilt)}
    turbine.gearbox_ratio: {source: IEA-22-280-RWT-Semi.fst (ElastoDyn) GBRatio}
    turbine.rotor_inertia: {source: IEA-22-280-RWT-Semi.fst (ElastoDyn) HubIner + NumBl int mu (r cos(PreCone))^2
        dr of the blade file}
    turbine.generator_inertia: {source: IEA-22-280-RWT-Semi.fst (ElastoDyn) GenIner}
    turbine.generator_efficiency: {source: IEA-22-280-RWT-Semi.fst (ServoDyn) GenEff}
    turbine.shaft_tilt: {source: IEA-22-280-RWT-Semi.fst (ElastoDyn) -ShftTilt}
    turbine.rotor_overhang: {source: IEA-22-280-RWT-Semi.fst (ElastoDyn) |OverHang| cos(tilt)}
    platform.pitch_inertia: {source: 'semi.1 (period -1) and ElastoDyn''s masses, about z_rc'}
    platform.pitch_damping: {run: decay_pitch, fit: 'equivalent linear damping per cycle, (8/(3 pi)) B
        omega A, least squares (D = 0)', residual: 0.046947, observed: 'from 0.1763 rad: period 28.85
        s, damping ratios per half cycle 0.0648, 0.0526, 0.0443, 0.0367, 0.0319, 0.0310, 0.0266, 0.0254,
        0.0248, 0.0204, 0.0214, 0.0195'}
    platform.pitch_stiffness:
      run: [held_sp13_183_pp2_078, held_sp11_183_pp2_078, held_sp12_183_pp2_578, held_sp12_183_pp1_578]
      fit: 'WAMIT .hst + weight -M g z_G + MoorDyn''s central differences at the operating offset 12.18
        m, 2.08 deg (OpenFAST''s mean offset in steady_16_148ms_shear0_000 (steady 16.15 m/s, the model''s
        ROSCO)), about z_rc; residual: the mooring matrix''s asymmetry'
      residual: 0.034284
    platform.pitch_stiffness_includes_lines: {source: the mooring's stiffness is in pitch_stiffness}
    platform.thrust_lever: {source: 'hub height minus z_rc = m_x,phi / m_x,x = -5.474 m (structure + semi.1
        (period -1) and ElastoDyn''s masses)'}
    platform.pitch_quadratic_damping: {run: decay_pitch, fit: 'equivalent linear damping per cycle, (8/(3
        pi)) B omega A, least squares (D = 0)', residual: 0.046947}
    platform.tower_base_height: {source: IEA-22-280-RWT-Semi.fst (ElastoDyn) TowerBsHt}
    platform.rna_mass: {source: IEA-22-280-RWT-Semi.fst (ElastoDyn) NacMass + YawBrMass + HubMass + blades}
    platform.tower_mass: {source: IEA-22-280-RWT-Semi.fst (ElastoDyn tower) TMassDen x AdjTwMa integrated}
    platform.tower_centre_height: {source: IEA-22-280-RWT-Semi.fst (ElastoDyn tower) mass distribution}
    platform.tower_second_moment: {source: IEA-22-280-RWT-Semi.fst (ElastoDyn tower) about the base}
    platform.rna_weight_moment: {source: IEA-22-280-RWT-Semi.fst (ElastoDyn) g sum m_i x_i of the parts}
    platform.surge_mass: {source: semi.1 (period -1) and ElastoDyn's masses}
    platform.surge_pitch_mass: {source: zero by the choice of z_rc}
    platform.surge_stiffness:
      run: [held_sp0_000_pp0_000, held_sp5_000_pp0_000, held_sp10_000_pp0_000, held_sp15_000_pp0_000,
        held_sp20_000_pp0_000, held_sp25_000_pp0_000]
      fit: least squares of F(s) - F(0) = -(k1 s + k3 s^3)
      residual: 0.002728
    platform.surge_cubic_stiffness:
      run: [held_sp0_000_pp0_000, held_sp5_000_pp0_000, held_sp10_000_pp0_000, held_sp15_000_pp0_000,
        held_sp20_000_pp0_000, held_sp25_000_pp0_000]
      fit: least squares of F(s) - F(0) = -(k1 s + k3 s^3)
      residual: 0.002728
    platform.surge_pitch_stiffness:
      run: [held_sp13_183_pp2_078, held_sp11_183_pp2_078, held_sp12_183_pp2_578, held_sp12_183_pp1_578]
      fit: the symmetrised coupling at the operating offset 12.18 m, 2.08 deg (OpenFAST's mean offset
        in steady_16_148ms_shear0_000 (steady 16.15 m/s, the model's ROSCO))
      residual: 0.034284
    platform.surge_damping: {run: decay_surge, fit: 'equivalent linear damping per cycle, D + (8/(3 pi))
        B omega A, least squares', residual: 0.048114, observed: 'from 20 m: period 115.03 s, damping
        ratios per half cycle 0.1108, 0.0911, 0.0644, 0.0579, 0.0461, 0.0420, 0.0360, 0.0336, 0.0295'}
    platform.surge_quadratic_damping: {run: decay_surge, fit: 'equivalent linear damping per cycle, D
        + (8/(3 pi)) B omega A, least squares', residual: 0.048114}
    platform.tower_modal_mass: {source: 'IEA-22-280-RWT-Semi.fst (ElastoDyn tower) TwFAM1Sh, TwFAStif
        with the RNA rigid above the top (Rayleigh quotient with gravity softening)'}
    platform.tower_participation_mass: {source: 'IEA-22-280-RWT-Semi.fst (ElastoDyn tower) TwFAM1Sh, TwFAStif
        with the RNA rigid above the top (Rayleigh quotient with gravity softening)'}
    platform.tower_participation_moment: {source: 'IEA-22-280-RWT-Semi.fst (ElastoDyn tower) TwFAM1Sh,
        TwFAStif with the RNA rigid above the top (Rayleigh quotient with gravity softening)'}
    platform.tower_frequency: {source: 'IEA-22-280-RWT-Semi.fst (ElastoDyn tower) TwFAM1Sh, TwFAStif with
        the RNA rigid above the top (Rayleigh quotient with gravity softening)'}
    platform.tower_damping_ratio: {source: IEA-22-280-RWT-Semi.fst (ElastoDyn tower) TwrFADmp(1)}
    platform.tower_drag_area: {source: 'IEA-22-280-RWT-Semi.fst (AeroDyn) TwrDiam, TwrCd under PLExp 0.14'}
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
      run: [held_sp12_183_pp2_078_L1p1_000, held_sp12_183_pp2_078_L1m1_000, held_sp12_183_pp2_078_L2p1_000,
        held_sp12_183_pp2_078_L2m1_000, held_sp12_183_pp2_078_L3p1_000, held_sp12_183_pp2_078_L3m1_000]
      fit: least squares of g_i = c cos(a_i) over the lines
      residual: 0.369217
    actuators.cable_fairlead_radius: {source: MoorDyn line 1's fairlead}
    actuators.cable_fairlead_height: {source: MoorDyn line 1's fairlead}
    actuators.cable_anchor_radius: {source: MoorDyn line 1's anchor}
    actuators.cable_anchor_depth: {source: MoorDyn line 1's anchor}
    actuators.cable_pretension: {run: held_sp0_000_pp0_000, fit: '|(F_x, F_z)| of line 1''s fairlead force
        at rest (its vertical plane)', residual: 0.0}
    platform.pitch_moment_offset: {run: steady_16_148ms_shear0_000, fit: k_t (OpenFAST's mean pitch 2.0782
        deg - the built-in static pitch 2.0690 deg under OpenFAST's mean thrust and tilt moment), residual: 0.000149}
    platform.shear_moment_radius:
      run: [steady_16_148ms_shear0_000, steady_16_148ms_shear0_200]
      fit: M_y = (dF_a/dv) r_s^2 s_z + M_0 from LSSTipMys at shear exponents 0 and 0.2, 16.15 m/s
      residual: 0.0
    platform.rotor_tilt_moment: {run: steady_16_148ms_shear0_000, fit: 'M_y = (dF_a/dv) r_s^2 s_z + M_0
        from LSSTipMys at shear exponents 0 and 0.2, 16.15 m/s', residual: 0.0}
  kept: {}
  copied:
    turbine.performance_table: {from: ../../build/iea22/IEA-22-280-RWT-Semi-v5-1b1788be26e5b68e/IEA-22-280-RWT/IEA-22-280-RWT_Cp_Ct_Cq.txt,
      sha256: 9067814897d1d77bda2d29a58af2644c353dcb6a99bd64c94d9517049176e78b}
    platform.wave_excitation_file: {from: ../../build/iea22/IEA-22-280-RWT-Semi-v5-1b1788be26e5b68e/IEA-22-280-RWT-Semi/HydroData/semi.3,
      rows: 'heading 0, modes 1 and 5', sha256: afd4012642258d7274b60103055abd312da2597bc54c9299b096dc5a021f5b81}
  plant: iea22mw_semi.plant.yaml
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
      tsr_optimal: {value: 8.884350000000001, rule: lambda at the largest Cp of the rotor's smooth Cp
          surface at pitch >= actuators.pitch_min}
      k_omega2: {value: 75640413.31528965, rule: rho pi R^5 Cp_max / (2 lambda*^3 N_g^3) (steady lambda*
          tracking)}
      speed_filter_frequency: {value: 0.6547155220373327, rule: half the tower's first fore-aft frequency
          (platform.tower_frequency / 2)}
      speed_filter_order: {value: 2, rule: second-order low-pass}
      speed_filter_damping: {value: 0.7, rule: damping 0.7}
      schedule_filter_frequency: {value: 0.16367888050933319, rule: a quarter of the speed low-pass corner}
      platform_rate_hpf_frequency: {value: 0.011555437082988685, rule: a twentieth of the platform pitch
          frequency sqrt(k_t / J_t)}
      rate_lowpass_frequency: {value: null, rule: 'null: the tuner''s platform_damping rule puts the rate
          low-pass at sqrt(k_t / J_t)'}
      stability_rule: {value: platform_damping, rule: 'platform_damping: every loop closed on eq:ss_model,
          platform mode damping >= tuning.platform_damping_min'}
      pi_mode: {value: baseline, rule: 'one (omega_pi, zeta_pi): the optimizer''s'}
      compensation: {value: pitch, rule: pitch (platform damping)}
      m_beta_min: {value: -4.0, rule: the m_beta bound of the optimizer}
      peak_shaving: {value: true, rule: 'on: the thrust peak is shaved'}
      torque_transition_kp: {value: -163507456.7130213, rule: 'pole placement of the region-2 drivetrain
          at omega_vs, zeta_vs (0.75 v_rated)'}
      torque_transition_ki: {value: -13877791.939511208, rule: pole placement of the region-2 drivetrain
          at omega_vs (0.75 v_rated)}
      tsr_reference_frequency: {value: 0.13969493650228215, rule: 'omega_vs: the torque loop''s bandwidth'}
      compensation_ramp_start: {value: 8.686656016254483, rule: ramp_start_ratio x turbine.rated_wind_speed
          (chosen)}
      compensation_ramp_end: {value: 11.323019180777244, rule: compensation_ramp_start + ramp_width_ratio
          x turbine.rated_wind_speed (chosen)}
    chosen:
      omega_pi:
        value: 0.1935366945487873
        bounds: [0.08, 0.4]
        start: 0.2
        meaning: pitch PI closed-loop natural frequency, rad/s
      zeta_pi:
        value: 1.2662645871318217
        bounds: [0.5, 1.5]
        start: 1.0
        meaning: pitch PI closed-loop damping ratio
      m_beta:
        value: -1.291735895033948
        bounds: [-4.0, 0.0]
        start: -2.0
        meaning: blade pitch compensation share (negative damps the platform)
      peak_shaving_thrust_ratio:
        value: 0.7015401348241747
        bounds: [0.7, 1.0]
        start: 0.85
        meaning: thrust limit / the steady curve's peak thrust
      ramp_start_ratio:
        value: 0.8069144659281369
        bounds: [0.7, 1.1]
        start: 0.9
        meaning: pitch compensation ramp start / rated wind speed
      ramp_width_ratio:
        value: 0.2448951093392961
        bounds: [0.02, 0.4]
        start: 0.15
        meaning: pitch compensation ramp width / rated wind speed
      omega_vs:
        value: 0.13969493650228215
        bounds: [0.05, 0.4]
        start: 0.15
        meaning: TSR tracking torque PI natural frequency, rad/s
      zeta_vs:
        value: 1.0153687791716526
        bounds: [0.5, 1.5]
        start: 1.0
        meaning: TSR tracking torque PI damping ratio
    optimizer: {method: CMA-ES (cma), seed: 20261225, sigma0: 0.25, evaluations: 151, merit: 132.75410758211933}
    reference:
      name: rosco
      what: the model's ROSCO DISCON.IN with ROSCO's libdiscon.so on the built-in simulator, on the training
        winds (discon_py.design.rosco_reference)
      figures: {energy: 12879701.8878833, tower_del: 106738324.3968329, pitch_travel_rate: 0.0011854148081836334,
        peak_overspeed: 0.16946652436205878, peak_platform_pitch: 0.1137299294349727}
      bins:
        wind_speed: [4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0, 22.0, 24.0]
        weight: [0.1100296130654993, 0.14116891190601588, 0.15124154958466574, 0.14270176385698652, 0.12142648970435765,
          0.09436640682892128, 0.06748706309632668, 0.04463111873326264, 0.0273850208144919, 0.015627019040915124,
          0.008307820030590052]
        power_mean: [1202551.082917165, 4097445.317854962, 9055362.391659042, 17364292.21022772, 21794099.591239803,
          22066865.362746704, 22050347.928351358, 21920292.068651177, 21914571.398263678, 21982637.62048345,
          21984746.744434677]
        tower_del: [36856677.29130099, 65679997.83047581, 95598151.06041287, 117533136.36122556, 146522804.91495094,
          112671934.92580232, 71230272.16535608, 71135157.63253574, 80702270.2015904, 104521868.02538262,
          70870978.92799698]
        travel_rate: [8.331552327598459e-05, 0.00014813896468387773, 0.00032537865711720546, 0.0015162698764047873,
          0.0025397963335800624, 0.0020547994900767036, 0.0014946730440574267, 0.0016715683593044534,
          0.0020798489132911116, 0.002603578494381407, 0.0029706582272763194]
        speed_std: [0.052402456183237606, 0.06759973547521778, 0.06906950384148597, 0.0995147734140901,
          0.06093237649644459, 0.03974447184539312, 0.03485716571417327, 0.03489063601399247, 0.030371661882384663,
          0.022255333124188325, 0.015362605819021971]
    start_figures: {energy: 12961157.000457348, tower_del: 167021042.45574176, pitch_travel_rate: 0.003018504336501876,
      peak_overspeed: 0.3614196996093837, peak_platform_pitch: 0.14336735917216534}
    result_figures: {energy: 12890052.235847307, tower_del: 108568568.06780165, pitch_travel_rate: 0.001959400028311405,
      peak_overspeed: 0.1385323141806376, peak_platform_pitch: 0.11367655616541109}
    result_bins:
      wind_speed: [4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0, 22.0, 24.0]
      weight: [0.1100296130654993, 0.14116891190601588, 0.15124154958466574, 0.14270176385698652, 0.12142648970435765,
        0.09436640682892128, 0.06748706309632668, 0.04463111873326264, 0.0273850208144919, 0.015627019040915124,
        0.008307820030590052]
      power_mean: [1210284.5283508522, 4175366.595839558, 9341239.236058936, 17316259.344108075, 21592295.33134032,
        21930899.98605707, 21999292.486727916, 21981267.023904238, 21938125.45936051, 21985321.458953004,
        21923295.62288408]
      tower_del: [35430572.36929041, 59276407.5076029, 84950324.17522387, 100346489.16157202, 156103477.6450233,
        111395660.36582103, 89423839.28844486, 95665899.17996195, 119175467.9149832, 116399881.92292789,
        106909632.43751429]
      travel_rate: [3.85002908568546e-05, 0.0, 3.3544368716193986e-05, 0.0024652603839924988, 0.005271051221245238,
        0.00476938902366838, 0.0024703402436507768, 0.002117204326518328, 0.0022144274842084664, 0.0016136252439343103,
        0.0015559692710855224]
      speed_std: [0.04998994661160097, 0.06441570704450923, 0.0650049609900676, 0.09970247470708375, 0.05412240733735273,
        0.04115131091592679, 0.034844377611151986, 0.04041681803454507, 0.04704887360239696, 0.05230059079108412,
        0.055162556333134494]
    trace:
    - {generation: 1, evaluations: 11, best_merit: 235.0499627819869, median_merit: 780.6580310027834,
      sigma: 0.23511813522396724, best_so_far: 235.0499627819869}
    - {generation: 2, evaluations: 21, best_merit: 251.64378580156801, median_merit: 534.0710752099843,
      sigma: 0.23201021738845715, best_so_far: 235.0499627819869}
    - {generation: 3, evaluations: 31, best_merit: 254.88349505950555, median_merit: 385.2455200577737,
      sigma: 0.21750902788589047, best_so_far: 235.0499627819869}
    - {generation: 4, evaluations: 41, best_merit: 167.16487821990575, median_merit: 465.83621789527575,
      sigma: 0.2052681505815092, best_so_far: 167.16487821990575}
    - {generation: 5, evaluations: 51, best_merit: 221.06096950180404, median_merit: 419.6116846976727,
      sigma: 0.18900840842430136, best_so_far: 167.16487821990575}
    - {generation: 6, evaluations: 61, best_merit: 183.29632290586224, median_merit: 295.52331823865416,
      sigma: 0.16501401788009015, best_so_far: 167.16487821990575}
    - {generation: 7, evaluations: 71, best_merit: 202.97579806681182, median_merit: 306.19756266974815,
      sigma: 0.16053600077563077, best_so_far: 167.16487821990575}
    - {generation: 8, evaluations: 81, best_merit: 191.14928172793856, median_merit: 383.67784323753364,
      sigma: 0.16260153068859212, best_so_far: 167.16487821990575}
    - {generation: 9, evaluations: 91, best_merit: 135.1034687758954, median_merit: 247.6084940884841,
      sigma: 0.1573823049172771, best_so_far: 135.1034687758954}
    - {generation: 10, evaluations: 101, best_merit: 166.34700826391065, median_merit: 236.35187030712484,
      sigma: 0.157233869559579, best_so_far: 135.1034687758954}
    - {generation: 11, evaluations: 111, best_merit: 138.79591263944366, median_merit: 238.25454717090997,
      sigma: 0.1541513456013112, best_so_far: 135.1034687758954}
    - {generation: 12, evaluations: 121, best_merit: 133.8620998349695, median_merit: 211.84538152341818,
      sigma: 0.1402374869867329, best_so_far: 133.8620998349695}
    - {generation: 13, evaluations: 131, best_merit: 136.439372666073, median_merit: 223.19737265508343,
      sigma: 0.12451367234880406, best_so_far: 133.8620998349695}
    - {generation: 14, evaluations: 141, best_merit: 154.34191294216586, median_merit: 205.95486251989294,
      sigma: 0.12243579355667218, best_so_far: 133.8620998349695}
    - {generation: 15, evaluations: 151, best_merit: 132.75410758211933, median_merit: 157.82774249452925,
      sigma: 0.12300231118262117, best_so_far: 132.75410758211933}
