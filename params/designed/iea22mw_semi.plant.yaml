# Turbine and platform identified by `discon-py identify` from ../../build/iea22/IEA-22-280-RWT-Semi-v5-1b1788be26e5b68e/IEA-22-280-RWT-Semi/IEA-22-280-RWT-Semi.fst
# (provenance: where every identified number came from; do not edit by hand)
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
    order: 1
    frequency: 0.91328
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
    highpass_frequency: 0.01042
    lowpass_frequency: 0.2717
    lowpass_damping: 1.0
    integration: backward_euler
    notch_frequencies: [1.4799]
    notch_beta_num: [0.0]
    notch_beta_den: [0.25]
  schedule:
    pitch: [0.121, 0.141, 0.157, 0.171, 0.186, 0.198, 0.21, 0.221, 0.233, 0.243, 0.253, 0.263, 0.273,
      0.283, 0.292, 0.301, 0.309, 0.318, 0.327, 0.335, 0.343, 0.351, 0.36, 0.368, 0.375, 0.383, 0.39,
      0.398, 0.405, 0.413]
    kp: [-1.28, -1.142, -1.039, -0.9625, -0.9043, -0.8594, -0.8236, -0.7936, -0.7666, -0.7405, -0.7132,
      -0.6834, -0.6495, -0.6104, -0.5772, -0.5964, -0.6585, -0.7491, -0.8555, -0.9672, -1.076, -1.174,
      -1.256, -1.319, -1.36, -1.375, -1.364, -1.325, -1.278, -1.234]
    ki: [-0.05293, -0.0487, -0.04525, -0.04239, -0.03998, -0.03793, -0.03615, -0.03458, -0.03317, -0.03188,
      -0.03067, -0.02953, -0.02843, -0.02734, -0.02691, -0.02987, -0.0363, -0.04616, -0.05942, -0.07582,
      -0.09477, -0.1153, -0.1361, -0.1556, -0.1721, -0.1837, -0.1888, -0.1864, -0.1817, -0.1772]
    kc_pitch: [-7.1874, -7.1874, -7.1874, -7.1874, -7.1874, -7.1874, -7.1874, -7.1874, -7.1874, -7.1874,
      -7.1874, -7.1874, -7.1874, -7.1874, -7.1874, -7.1874, -7.1874, -7.1874, -7.1874, -7.1874, -7.1874,
      -7.1874, -7.1874, -7.1874, -7.1874, -7.1874, -7.1874, -7.1874, -7.1874, -7.1874]
    kc_torque: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
      0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    compensation_ramp_start: 0.0
    compensation_ramp_end: 0.0
    input_filter_frequency: 0.22832
    input_filter_order: 2
    input_filter_damping: 0.7
  torque: {k_omega2: 73897800.0, region3_mode: constant_torque, region3_pitch_margin: 0.01745, region3_hysteresis: 0.0,
    region3_min_speed_ratio: 0.8, law: tsr_tracking, transition_kp: -64543700.0, transition_ki: -10832700.0,
    reference_speed: null, tsr_reference: wind_estimate, tsr_optimal: 9.15, tsr_reference_frequency: 0.20944,
    transition_torque_max_ratio: 1.0}
  setpoint_smoother: {enabled: true, torque_gain: 1.0, pitch_gain: 0.001, frequency: 0.6283, first_call_power: rosco}
  wind_estimator:
    mode: extended_kalman
    frequency: 0.20944
    hub_wind_frequency: 0.020943999999999997
    gamma: 0.0
    pole_wind_speeds: [3.0, 3.294, 3.587, 3.881, 4.174, 4.468, 4.762, 5.055, 5.349, 5.642, 5.936, 6.23,
      6.523, 6.817, 7.11, 7.404, 7.698, 7.991, 8.285, 8.578, 8.872, 9.166, 9.459, 9.753, 10.046, 10.34,
      10.634, 10.927, 11.221, 11.514, 11.964, 12.414, 12.863, 13.313, 13.762, 14.212, 14.661, 15.111,
      15.56, 16.01, 16.459, 16.909, 17.358, 17.808, 18.257, 18.707, 19.156, 19.606, 20.055, 20.505, 20.954,
      21.404, 21.853, 22.303, 22.752, 23.202, 23.651, 24.101, 24.55, 25.0]
    poles: [-0.0316, -0.0347, -0.03779, -0.04088, -0.04397, -0.04707, -0.05016, -0.05325, -0.05634, -0.05944,
      -0.06253, -0.06562, -0.06872, -0.07181, -0.0749, -0.07799, -0.08109, -0.08418, -0.08727, -0.09037,
      -0.09346, -0.09655, -0.09964, -0.1027, -0.1058, -0.1089, -0.112, -0.1151, -0.1182, -0.122, -0.04092,
      -0.04655, -0.0523, -0.05935, -0.06759, -0.07545, -0.08382, -0.09296, -0.1028, -0.1121, -0.1217,
      -0.132, -0.1428, -0.1539, -0.1647, -0.1759, -0.1875, -0.1997, -0.2122, -0.2243, -0.2368, -0.2498,
      -0.2633, -0.2771, -0.2908, -0.3042, -0.3181, -0.3325, -0.3473, -0.3627]
    turbulence_length_ratio: 6.0
    turbulence_intensity: 0.18
    speed_process_noise: 1.0e-05
    mean_wind_process_noise: 0.006666666666666667
    measurement_noise: 0.02
  peak_shaving:
    enabled: true
    wind_speeds: [3.0, 3.2936, 3.5872, 3.8808, 4.1744, 4.468, 4.7616, 5.0552, 5.3488, 5.6424, 5.936, 6.2296,
      6.5232, 6.8168, 7.1104, 7.404, 7.6976, 7.9912, 8.2848, 8.5785, 8.8721, 9.1657, 9.4593, 9.7529, 10.0465,
      10.3401, 10.6337, 10.9273, 13.3125, 13.7621, 14.2116, 14.6611, 15.1106, 15.5601, 16.0097, 16.4592,
      16.9087, 17.3582, 17.8077, 18.2572, 18.7068, 19.1563, 19.6058, 20.0553, 20.5048, 20.9543, 21.4039,
      21.8534, 22.3029, 22.7524, 23.2019, 23.6514, 24.101, 24.5505, 25.0]
    pitch_min: [0.0101, 0.0089, 0.0076, 0.0064, 0.0049, 0.0032, 0.0015, -0.0002, -0.002, -0.0037, -0.0055,
      -0.0071, -0.0086, -0.0102, -0.0118, -0.0136, -0.0153, -0.0171, -0.0188, -0.0206, -0.0224, -0.0172,
      -0.0067, 0.0039, 0.0142, 0.0228, 0.0315, 0.0402, 0.0647, 0.0741, 0.0832, 0.0923, 0.101, 0.1094,
      0.1177, 0.126, 0.1342, 0.1425, 0.1503, 0.158, 0.1657, 0.1735, 0.1812, 0.1889, 0.1962, 0.2036, 0.2109,
      0.2182, 0.2256, 0.233, 0.24, 0.247, 0.254, 0.261, 0.268]
  pitch_actuator: {model: second_order, frequency: 6.2831, damping: 0.707}
  ipc: {mode: none, ramp_start_wind_speed: 0.0, ramp_end_wind_speed: 0.0, kp_1p: 0.0, kp_2p: 0.0, ki_1p: 0.0,
    ki_2p: 0.0, azimuth_offset_1p: 0.0, azimuth_offset_2p: 0.0, integral_limit: 0.0, saturation: none,
    actuator_frequency: 0.0, moment_filter_damping: 0.7}
  flaps: {mode: none, kp: 0.0, ki: 0.0, return_gain: 2.864788975654116, max_angle: 0.1745, lowpass_frequency: 0.0,
    lowpass_damping: 1.0, highpass_frequency: 0.1, moment_notch: false}
  initialisation: {first_call: hold}
  ballast: {average_time_constant: 120.0, integral_gain: 0.0, target_pitch: 0.0}
  cable: {kp: 0.0, ki: 0.0, kd: 0.0, derivative_time_constant: 0.5, moment_max: 0.0}
  safety: {overspeed_protection: false, overspeed_ratio: 1.5, stall_speed_ratio: 0.1}
tuning: {pi_mode: baseline, omega_pi: 0.3, zeta_pi: 0.7, omega_pi_detuned: 0.2, zeta_pi_detuned: 1.0,
  omega_pi_low: 0.2, zeta_pi_low: 1.0, omega_pi_high: 0.5, zeta_pi_high: 0.7, compensation: none, m_beta: 0.5,
  stability_rule: none, platform_damping_min: 0.05, m_beta_min: -3.0, rate_lowpass_frequency: null, omega_pi_floor: 0.03,
  phi_dot_max: 0.0174533, wind_speed_min: null, wind_speed_max: null, operating_points: 60, cable_bandwidth: 1.0,
  cable_damping: 0.7, ballast_settling_time: 720.0, speed_filter_frequency_ratio: 10.0, peak_shaving_thrust_ratio: 0.8,
  peak_shaving_points: 40}
interface: {stc_group_size: 25, ballast_first_stc_group: 1, cable_first_channel: 1, log: false, log_decimation: 1}
provenance:
  generated_by: discon-py identify
  model: ../../build/iea22/IEA-22-280-RWT-Semi-v5-1b1788be26e5b68e/IEA-22-280-RWT-Semi/IEA-22-280-RWT-Semi.fst
  openfast: This program is licensed under Apache License Version 2.0 and comes with ABSOLUTELY NO WARRANTY.
  training_cases:
  - {wind_speed: 16.147912, wind: steady}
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
      run: &id002 [held_sp13_183_pp2_078, held_sp11_183_pp2_078, held_sp12_183_pp2_578, held_sp12_183_pp1_578]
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
      run: &id001 [held_sp0_000_pp0_000, held_sp5_000_pp0_000, held_sp10_000_pp0_000, held_sp15_000_pp0_000,
        held_sp20_000_pp0_000, held_sp25_000_pp0_000]
      fit: least squares of F(s) - F(0) = -(k1 s + k3 s^3)
      residual: 0.002728
    platform.surge_cubic_stiffness:
      run: *id001
      fit: least squares of F(s) - F(0) = -(k1 s + k3 s^3)
      residual: 0.002728
    platform.surge_pitch_stiffness:
      run: *id002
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
