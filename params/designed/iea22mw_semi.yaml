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
    kp: [-2.2242419855012536, -1.6565142503197314, -1.3961678788884202, -1.2246313490499825, -1.1002787989386347,
      -1.0038594198360637, -0.9252939567111791, -0.8588408656775495, -0.8013452012773671, -0.7506941250315392,
      -0.7054017338210647, -0.6643914314385865, -0.6268853501323243, -0.5923732999992736, -0.560447845870858,
      -0.5307670634523588, -0.5030443200365807, -0.4770374049093194, -0.4525333791998569, -0.42934937386594774,
      -0.40718573453028567, -0.38591059519899884, -0.3654758125207923, -0.34583330807218526, -0.3269769601042286,
      -0.3088578737647679, -0.29141900909185614, -0.27460823469086276, -0.2583726080482116, -0.2426245517941627,
      -0.22733576506386166, -0.21251618875653033, -0.19817375930822614, -0.1842760858447782, -0.17078887336083756,
      -0.15767780552500688, -0.14491056963142246, -0.13245908454562713, -0.12029148478811816, -0.1083671308232364,
      -0.09670290379404452, -0.08531967550790973, -0.07420834047478446, -0.06335467905011068, -0.052742284572186486,
      -0.042353193648033714, -0.032168642541068285, -0.0221699004446119, -0.012339141531241668, -0.002661088545681722,
      0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    ki: [-0.10414876574943349, -0.07709162712074058, -0.06516957094510455, -0.05748213139729004, -0.05207312164359873,
      -0.04803233579951594, -0.044844233080537435, -0.04221460729555958, -0.03998959621776576, -0.03807152765737889,
      -0.03639219069358193, -0.03490250871284929, -0.03356662931379928, -0.032360263744435014, -0.03126583796556022,
      -0.03026823584648509, -0.029354298482881007, -0.028512485737461787, -0.02773276963133768, -0.027006204165876613,
      -0.026316388012696694, -0.025658052986975554, -0.025031639221313188, -0.024437220749234566, -0.023874400185858742,
      -0.023342301065271628, -0.022839630365255992, -0.022364742761609022, -0.021915036043397763, -0.021483689576516703,
      -0.02106816435363206, -0.020667537206258163, -0.02028159564162138, -0.01991055491627614, -0.01955479881461701,
      -0.019214717734251166, -0.018890591040126845, -0.018582503293024605, -0.0182885937056303, -0.01800173825842573,
      -0.017719987765985223, -0.017442503333324998, -0.017168994717465275, -0.016899472932250945, -0.016634153727815553,
      -0.01637338083523061, -0.016117562831371755, -0.015867122386517184, -0.015622456554265396, -0.01538490936750788,
      -0.015156032284714516, -0.014935266106880814, -0.01472198566991472, -0.0145156236418202, -0.014315697388470607,
      -0.014121783201016922, -0.01393351227241681, -0.013750567604461781, -0.013572681058573927, -0.013399630539026468]
    kc_pitch: [-40.15729428161433, -28.801482975481385, -23.963524026478165, -20.900724379602227, -18.808841476192423,
      -17.309315050684784, -16.167585114954754, -15.25092091321129, -14.492970211630144, -13.854268652803439,
      -13.307551881548445, -12.833403474875455, -12.417401219886614, -12.04909349660155, -11.721642531588598,
      -11.429078406016924, -11.166075441067377, -10.927885476364779, -10.710540449765128, -10.510463473160195,
      -10.321399072112103, -10.14185675295936, -9.972699771226338, -9.814489816326729, -9.666612710750327,
      -9.52900031892882, -9.401470978542614, -9.283532334618494, -9.174122902120066, -9.07021749944093,
      -8.970535251153958, -8.874168070833745, -8.78072007861514, -8.690775026653236, -8.605019968425193,
      -8.524112406442441, -8.448580235769471, -8.378744800874903, -8.313879910975768, -8.25050940336818,
      -8.187239402406213, -8.123279761940587, -8.058640737174409, -7.993571403177143, -7.928450873593719,
      -7.863731754746179, -7.79989238028816, -7.737397269298753, -7.6766650831225745, -7.618531222967587,
      -7.5638370330797855, -7.512293943251449, -7.4633513523553034, -7.415950349626156, -7.369808650798458,
      -7.324766195259831, -7.280696557380302, -7.237506965069016, -7.195138197556167, -7.153564369524274]
    kc_torque: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
      0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
      0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
      0.0, 0.0]
    compensation_ramp_start: 9.54877343423913
    compensation_ramp_end: 10.392729601077692
    input_filter_frequency: 0.16367888050933319
    input_filter_order: 2
    input_filter_damping: 0.7
  torque: {k_omega2: 75640413.31528965, region3_mode: constant_torque, region3_pitch_margin: 0.01745,
    region3_hysteresis: 0.0, region3_min_speed_ratio: 0.8, law: tsr_tracking, transition_kp: -105612429.5060569,
    transition_ki: -4240356.111852853, reference_speed: null, tsr_reference: wind_estimate, tsr_optimal: 8.884350000000001,
    tsr_reference_frequency: 0.0772185503094937, transition_torque_max_ratio: 1.0}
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
      0.022125891036716187, 0.0589944307792271, 0.07172624767425234, 0.08375141154061597, 0.09526548134468885,
      0.10639732570825242, 0.11722949051850848, 0.12782616891987492, 0.13822588306502476, 0.14844375475735966,
      0.1585001054651411, 0.16841679554844458, 0.17820677903556548, 0.18787423744601084, 0.19742287474082365,
      0.2068654205323463, 0.21621647817464218, 0.2254865454558575, 0.2346788414845517, 0.24379028524905583,
      0.25281870177932997, 0.26176305118010545, 0.2706237966385625, 0.27940574073331803, 0.2881206653012861,
      0.2967821686810068]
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
tuning: {pi_mode: baseline, omega_pi: 0.111624209708382, zeta_pi: 1.380984601088195, omega_pi_detuned: 0.2,
  zeta_pi_detuned: 1.0, omega_pi_low: 0.2, zeta_pi_low: 1.0, omega_pi_high: 0.5, zeta_pi_high: 0.7, compensation: pitch,
  m_beta: -2.5331893707275923, stability_rule: platform_damping, platform_damping_min: 0.05, m_beta_min: -4.0,
  rate_lowpass_frequency: null, omega_pi_floor: 0.03, phi_dot_max: 0.0174533, wind_speed_min: null, wind_speed_max: null,
  operating_points: 60, cable_bandwidth: 1.0, cable_damping: 0.7, ballast_settling_time: 720.0, speed_filter_frequency_ratio: 10.0,
  peak_shaving_thrust_ratio: 0.7047582260257147, peak_shaving_points: 40}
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
      compensation: {value: pitch, rule: 'searched with pitch, then the mode of the lowest J (provenance.design.compensation)'}
      m_beta_min: {value: -4.0, rule: the m_beta bound of the optimizer}
      peak_shaving: {value: true, rule: 'on: the thrust peak is shaved'}
      torque_transition_kp: {value: -105612429.5060569, rule: 'pole placement of the region-2 drivetrain
          at omega_vs, zeta_vs (0.75 v_rated)'}
      torque_transition_ki: {value: -4240356.111852853, rule: pole placement of the region-2 drivetrain
          at omega_vs (0.75 v_rated)}
      tsr_reference_frequency: {value: 0.0772185503094937, rule: 'omega_vs: the torque loop''s bandwidth'}
      compensation_ramp_start: {value: 9.54877343423913, rule: ramp_start_ratio x turbine.rated_wind_speed
          (chosen)}
      compensation_ramp_end: {value: 10.392729601077692, rule: compensation_ramp_start + ramp_width_ratio
          x turbine.rated_wind_speed (chosen)}
    chosen:
      omega_pi:
        value: 0.111624209708382
        bounds: [0.08, 0.4]
        start: 0.2
        meaning: pitch PI closed-loop natural frequency, rad/s
      zeta_pi:
        value: 1.380984601088195
        bounds: [0.5, 1.5]
        start: 1.0
        meaning: pitch PI closed-loop damping ratio
      m_beta:
        value: -2.5331893707275923
        bounds: [-4.0, 0.0]
        start: -2.0
        meaning: blade pitch compensation share (negative damps the platform)
      peak_shaving_thrust_ratio:
        value: 0.7047582260257147
        bounds: [0.7, 1.0]
        start: 0.85
        meaning: thrust limit / the steady curve's peak thrust
      ramp_start_ratio:
        value: 0.8869976434591357
        bounds: [0.7, 1.1]
        start: 0.9
        meaning: pitch compensation ramp start / rated wind speed
      ramp_width_ratio:
        value: 0.07839615593814304
        bounds: [0.02, 0.4]
        start: 0.15
        meaning: pitch compensation ramp width / rated wind speed
      omega_vs:
        value: 0.0772185503094937
        bounds: [0.05, 0.4]
        start: 0.15
        meaning: TSR tracking torque PI natural frequency, rad/s
      zeta_vs:
        value: 1.309743037946934
        bounds: [0.5, 1.5]
        start: 1.0
        meaning: TSR tracking torque PI damping ratio
    optimizer: {method: CMA-ES (cma), seed: 20261225, sigma0: 0.25, evaluations: 301, merit: 403.29789599196613}
    compensation:
      chosen: pitch
      rule: the mode of the lowest J at the best point (searched with pitch compensation); the others
        flown on the training winds at the same point
      alternatives:
      - compensation: torque
        merit: 623.4611215084752
        figures: {energy: 12940895.518124707, tower_del: 129864947.70409846, shaft_del: 2138540.5850759274,
          pitch_travel_rate: 0.0009515694620237527, peak_overspeed: 0.24860117330682585, peak_platform_pitch: 0.13087950843675908}
        bins:
          wind_speed: [4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0, 22.0, 24.0]
          weight: [0.11002961306549928, 0.14116891190601594, 0.15124154958466562, 0.1427017638569864,
            0.12142648970435777, 0.09436640682892139, 0.0674870630963268, 0.04463111873326242, 0.0273850208144919,
            0.015627019040915235, 0.008307820030590052]
          power_mean: [1211354.564331986, 4180075.2511334796, 9337990.048787106, 17536672.19910997, 21695837.77996395,
            21984905.787055433, 22031184.061761074, 21958903.1904796, 21939641.508152984, 22068526.503345508,
            21794970.82673701]
          tower_del: [35487518.16433139, 60004818.48231662, 89939141.63524435, 148095625.65412784, 172038297.4603198,
            134420829.20792463, 127727491.36207388, 126794201.88829087, 137163445.53894407, 131323977.71145518,
            112984254.65117215]
          shaft_del: [924404.9594928577, 1789677.9793237918, 2771012.126031423, 2699011.4173399042, 1583616.2178437582,
            1550444.3288646962, 421717.32631117484, 437689.3936821376, 490403.9049823123, 486132.00655438076,
            401759.8611125869]
          travel_rate: [3.835544793722346e-05, 0.0, 0.0, 0.0013056899282265634, 0.002497606090140472,
            0.0018849251182021817, 0.001411565074722973, 0.0013536840471953969, 0.0012141169183384583,
            0.0008398344792379538, 0.0007053261815734026]
          speed_std: [0.05065521212680114, 0.06598353722744635, 0.07040941445191269, 0.11321238222349095,
            0.0812246814309903, 0.06418948540671905, 0.06170488654507722, 0.06831824392919546, 0.08049541992029163,
            0.08236855635435703, 0.08068829575292899]
          overspeed: [-0.5707663297389545, -0.3599689901662577, -0.16272836452283979, 0.12534809604761565,
            0.18921174689096043, 0.11939235896313294, 0.16675514867714525, 0.17620786604343341, 0.24860117330682585,
            0.2042318548777029, 0.19678207473594145]
          platform_pitch_max: [0.015074529706859456, 0.03820821020551913, 0.0826425648980201, 0.12248461268441833,
            0.13087950843675908, 0.09959584559247894, 0.07672157266836738, 0.07953793867530803, 0.07442547912975966,
            0.07151431643437389, 0.06269383950065842]
      - compensation: dual
        merit: 557.2353884174504
        figures: {energy: 12913597.470737716, tower_del: 92257725.45055784, shaft_del: 2086070.6153073353,
          pitch_travel_rate: 0.001373019829093334, peak_overspeed: 0.22533051340506738, peak_platform_pitch: 0.11397645604013236}
        bins:
          wind_speed: [4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0, 22.0, 24.0]
          weight: [0.11002961306549928, 0.14116891190601594, 0.15124154958466562, 0.1427017638569864,
            0.12142648970435777, 0.09436640682892139, 0.0674870630963268, 0.04463111873326242, 0.0273850208144919,
            0.015627019040915235, 0.008307820030590052]
          power_mean: [1211341.6650695703, 4180037.349897562, 9338018.636040451, 17399529.338886037, 21595464.699899126,
            22027961.91628969, 22035202.430820335, 21960011.821180303, 21946557.473498452, 22067888.81070386,
            21782901.409614485]
          tower_del: [35485233.9043705, 60011763.12366599, 89913144.74297366, 98587877.94092867, 120683511.04273689,
            99059527.60230552, 79445312.78571686, 80645225.39489503, 79745426.38351615, 81869480.46843767,
            81440528.11032374]
          shaft_del: [923385.4632063715, 1788350.975329211, 2767603.6366026853, 2639864.510316986, 986905.0556563304,
            900031.7358026039, 181307.19874423946, 210125.63658782392, 218734.72941491017, 246353.29806275875,
            228910.20868483972]
          travel_rate: [3.8351538718561825e-05, 0.0, 1.6341221954512268e-06, 0.0022997641434672877, 0.004294174394485269,
            0.00216975105993772, 0.0013351452558841303, 0.0013336921532958671, 0.0012411161152204703,
            0.0010984275714470654, 0.0011524469225878105]
          speed_std: [0.050656085060255276, 0.0659906911829163, 0.07042033104985017, 0.10395906398522257,
            0.06791818663255392, 0.053500605456469306, 0.05239029864140016, 0.06381640763510728, 0.07859379755956056,
            0.07923731106911061, 0.07869456449082454]
          overspeed: [-0.5707189693287088, -0.3598696826537834, -0.16267732634932763, 0.09784896975300406,
            0.1754301832616818, 0.11892592004413483, 0.12926806135349045, 0.14971412871544088, 0.22533051340506738,
            0.21591194422440396, 0.19690896108836609]
          platform_pitch_max: [0.015072438847862966, 0.03819709068157681, 0.0826351123077936, 0.11397645604013236,
            0.10848548428155919, 0.09460802292903751, 0.06498730055976082, 0.07365495845694052, 0.05724364215812354,
            0.06018671254778771, 0.05308137179692404]
    reference:
      name: rosco
      what: the model's ROSCO DISCON.IN with ROSCO's libdiscon.so on the built-in simulator, on the training
        winds (discon_py.design.rosco_reference)
      figures: {energy: 12879701.887883304, tower_del: 106738324.39683291, shaft_del: 2203004.684840079,
        pitch_travel_rate: 0.001185414808183634, peak_overspeed: 0.16946652436205878, peak_platform_pitch: 0.1137299294349727}
      bins:
        wind_speed: [4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0, 22.0, 24.0]
        weight: [0.11002961306549928, 0.14116891190601594, 0.15124154958466562, 0.1427017638569864, 0.12142648970435777,
          0.09436640682892139, 0.0674870630963268, 0.04463111873326242, 0.0273850208144919, 0.015627019040915235,
          0.008307820030590052]
        power_mean: [1202551.082917165, 4097445.317854962, 9055362.391659042, 17364292.21022772, 21794099.591239803,
          22066865.362746704, 22050347.928351358, 21920292.068651177, 21914571.398263678, 21982637.62048345,
          21984746.744434677]
        tower_del: [36856677.29130099, 65679997.83047581, 95598151.06041287, 117533136.36122556, 146522804.91495094,
          112671934.92580232, 71230272.16535608, 71135157.63253574, 80702270.2015904, 104521868.02538262,
          70870978.92799698]
        shaft_del: [902369.1218183402, 1648669.4080141773, 2835653.9551965646, 2954097.661460543, 539129.2122440503,
          179424.13009974113, 0.0, 0.0, 0.0, 0.0, 0.0]
        travel_rate: [8.331552327598459e-05, 0.00014813896468387773, 0.00032537865711720546, 0.0015162698764047873,
          0.0025397963335800624, 0.0020547994900767036, 0.0014946730440574267, 0.0016715683593044534,
          0.0020798489132911116, 0.002603578494381407, 0.0029706582272763194]
        speed_std: [0.052402456183237606, 0.06759973547521778, 0.06906950384148597, 0.0995147734140901,
          0.06093237649644459, 0.03974447184539312, 0.03485716571417327, 0.03489063601399247, 0.030371661882384663,
          0.022255333124188325, 0.015362605819021971]
        overspeed: [-0.5543072714964667, -0.34508152398140224, -0.13364407245920806, 0.09954857625302571,
          0.16946652436205878, 0.08566739102312315, 0.09582667777448295, 0.10324011304554737, 0.10992527759236737,
          0.0722606326359223, 0.034367494384895725]
        platform_pitch_max: [0.014742672370842768, 0.04242306689664412, 0.08935900518660174, 0.11113748215308573,
          0.1137299294349727, 0.10324126904772392, 0.06380850001815744, 0.06501829052931143, 0.05313534834993282,
          0.05458502526868856, 0.04347012299007374]
    start_figures: {energy: 12961157.000457346, tower_del: 167021042.4557418, shaft_del: 2163701.6517560855,
      pitch_travel_rate: 0.003018504336501878, peak_overspeed: 0.3614196996093837, peak_platform_pitch: 0.14336735917216534}
    result_figures: {energy: 12913360.148786003, tower_del: 96794792.13413188, shaft_del: 2048592.5001937351,
      pitch_travel_rate: 0.0011890675251230338, peak_overspeed: 0.22022524828132006, peak_platform_pitch: 0.11481087990198309}
    result_bins:
      wind_speed: [4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0, 22.0, 24.0]
      weight: [0.11002961306549928, 0.14116891190601594, 0.15124154958466562, 0.1427017638569864, 0.12142648970435777,
        0.09436640682892139, 0.0674870630963268, 0.04463111873326242, 0.0273850208144919, 0.015627019040915235,
        0.008307820030590052]
      power_mean: [1211101.0751157845, 4179675.2628233526, 9337183.181893948, 17382843.053428397, 21627325.126684036,
        22015761.404314972, 22033733.478070438, 21959254.085419804, 21942341.30918707, 22061284.22564781,
        21780737.854063716]
      tower_del: [35487491.08512945, 59987062.30917527, 89664091.35671625, 105736761.65924321, 131226141.96079606,
        100692423.40584119, 76465867.58550893, 77312420.8928092, 76725681.61792989, 80208885.5106282,
        78914106.50082344]
      shaft_del: [918277.8069931685, 1777347.5923447786, 2742282.3787802914, 2561621.848375952, 731108.6161401684,
        897893.8098475933, 0.0, 0.0, 0.0, 0.0, 0.0]
      travel_rate: [3.83272824517276e-05, 0.0, 1.2403863522183577e-06, 0.0018862253316829346, 0.0034254177843804317,
        0.0019972065118939366, 0.0013834179889408915, 0.00140197058340407, 0.0013354051747954177, 0.0011749064185764687,
        0.0012396583236313256]
      speed_std: [0.050700541040171236, 0.06607427095529467, 0.07056107552203614, 0.10521499074682142,
        0.06692713197196476, 0.05309701411751362, 0.053117509910001026, 0.06423786423231764, 0.07938862587666284,
        0.07967100113941898, 0.07895055657590744]
      overspeed: [-0.5705556341365472, -0.3596542179991252, -0.16199947929057146, 0.09769077347152688,
        0.19130690697463204, 0.11066988437392267, 0.1306765477352123, 0.15015224047366638, 0.22022524828132006,
        0.21940869247615535, 0.19732497720620135]
      platform_pitch_max: [0.015078186352204497, 0.038117047358420024, 0.08243872575777987, 0.11481087990198309,
        0.11141572329304901, 0.09685582202047437, 0.06263369260137773, 0.07105566406804294, 0.05442472530353457,
        0.05926745237956501, 0.0520972733600345]
    trace:
    - {generation: 1, evaluations: 11, best_merit: 1069.4969279563168, median_merit: 2111.110901138948,
      sigma: 0.24730884825377608, best_so_far: 1069.4969279563168}
    - {generation: 2, evaluations: 21, best_merit: 901.3196546826266, median_merit: 1785.1879689451384,
      sigma: 0.2591906825048333, best_so_far: 901.3196546826266}
    - {generation: 3, evaluations: 31, best_merit: 908.8478974062311, median_merit: 1444.1705227140703,
      sigma: 0.2672236898091062, best_so_far: 901.3196546826266}
    - {generation: 4, evaluations: 41, best_merit: 892.4145696131148, median_merit: 1704.7611198101401,
      sigma: 0.2211468066020345, best_so_far: 892.4145696131148}
    - {generation: 5, evaluations: 51, best_merit: 589.5003131310314, median_merit: 984.9551225559012,
      sigma: 0.2298472461807954, best_so_far: 589.5003131310314}
    - {generation: 6, evaluations: 61, best_merit: 710.3165455367821, median_merit: 1127.3337454129532,
      sigma: 0.22925953524168935, best_so_far: 589.5003131310314}
    - {generation: 7, evaluations: 71, best_merit: 617.9590415966854, median_merit: 991.3157739037905,
      sigma: 0.24154054369165312, best_so_far: 589.5003131310314}
    - {generation: 8, evaluations: 81, best_merit: 655.8515936202699, median_merit: 1269.3062468216838,
      sigma: 0.24033506462897794, best_so_far: 589.5003131310314}
    - {generation: 9, evaluations: 91, best_merit: 728.2938592564184, median_merit: 1011.2513020369457,
      sigma: 0.2186823209305662, best_so_far: 589.5003131310314}
    - {generation: 10, evaluations: 101, best_merit: 471.1243081653329, median_merit: 815.2543855368924,
      sigma: 0.22020829772290648, best_so_far: 471.1243081653329}
    - {generation: 11, evaluations: 111, best_merit: 526.306554225979, median_merit: 918.5456236227916,
      sigma: 0.23695939084255493, best_so_far: 471.1243081653329}
    - {generation: 12, evaluations: 121, best_merit: 640.6849883534464, median_merit: 1127.127545532624,
      sigma: 0.21311254126048848, best_so_far: 471.1243081653329}
    - {generation: 13, evaluations: 131, best_merit: 623.0856256843293, median_merit: 984.1461943589015,
      sigma: 0.19528851063722916, best_so_far: 471.1243081653329}
    - {generation: 14, evaluations: 141, best_merit: 525.8602637858503, median_merit: 1024.1014949300493,
      sigma: 0.19368830201445, best_so_far: 471.1243081653329}
    - {generation: 15, evaluations: 151, best_merit: 620.506892813622, median_merit: 870.242826652646,
      sigma: 0.20570494252822943, best_so_far: 471.1243081653329}
    - {generation: 16, evaluations: 161, best_merit: 591.1123222625268, median_merit: 817.0152032687075,
      sigma: 0.18711124417138492, best_so_far: 471.1243081653329}
    - {generation: 17, evaluations: 171, best_merit: 558.0836720356152, median_merit: 732.5842213631064,
      sigma: 0.17511170435476875, best_so_far: 471.1243081653329}
    - {generation: 18, evaluations: 181, best_merit: 471.67286686716153, median_merit: 542.4710073103595,
      sigma: 0.18071020298185597, best_so_far: 471.1243081653329}
    - {generation: 19, evaluations: 191, best_merit: 506.40778048779055, median_merit: 672.5168579366639,
      sigma: 0.18424493966402672, best_so_far: 471.1243081653329}
    - {generation: 20, evaluations: 201, best_merit: 554.1288640477583, median_merit: 689.4202269566636,
      sigma: 0.19132974228855193, best_so_far: 471.1243081653329}
    - {generation: 21, evaluations: 211, best_merit: 543.6177002067786, median_merit: 745.5344152021604,
      sigma: 0.18264675275925868, best_so_far: 471.1243081653329}
    - {generation: 22, evaluations: 221, best_merit: 495.84213346634226, median_merit: 623.9895262281801,
      sigma: 0.17743550321334792, best_so_far: 471.1243081653329}
    - {generation: 23, evaluations: 231, best_merit: 447.50665908217036, median_merit: 567.2728583026017,
      sigma: 0.18126047933408002, best_so_far: 447.50665908217036}
    - {generation: 24, evaluations: 241, best_merit: 530.5281131097898, median_merit: 856.4060945547224,
      sigma: 0.1943671040117344, best_so_far: 447.50665908217036}
    - {generation: 25, evaluations: 251, best_merit: 556.7531914968476, median_merit: 677.9557245660185,
      sigma: 0.18149681230432255, best_so_far: 447.50665908217036}
    - {generation: 26, evaluations: 261, best_merit: 494.0558870595305, median_merit: 635.1679108358823,
      sigma: 0.17813330592135168, best_so_far: 447.50665908217036}
    - {generation: 27, evaluations: 271, best_merit: 403.29789599196613, median_merit: 690.18029555359,
      sigma: 0.17551113087904896, best_so_far: 403.29789599196613}
    - {generation: 28, evaluations: 281, best_merit: 537.6515770500972, median_merit: 640.5110097485444,
      sigma: 0.1593709155644736, best_so_far: 403.29789599196613}
    - {generation: 29, evaluations: 291, best_merit: 473.2680383564751, median_merit: 601.2816214947916,
      sigma: 0.1575312079225893, best_so_far: 403.29789599196613}
    - {generation: 30, evaluations: 301, best_merit: 521.9492716842237, median_merit: 577.0369777596297,
      sigma: 0.14711822867286928, best_so_far: 403.29789599196613}
