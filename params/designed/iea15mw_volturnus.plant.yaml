# Turbine and platform identified by `discon-py identify` from ../../.venv/lib/python3.11/site-packages/Examples/Test_Cases/IEA-15-240-RWT/IEA-15-240-RWT-UMaineSemi/IEA-15-240-RWT-UMaineSemi.fst
# (provenance: where every identified number came from; do not edit by hand)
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
    frequency: 1.0081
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
    lowpass_frequency: 0.213
    lowpass_damping: 1.0
    integration: backward_euler
    notch_frequencies: [3.355]
    notch_beta_num: [0.0]
    notch_beta_den: [0.25]
  schedule:
    pitch: [0.062, 0.089, 0.109, 0.127, 0.143, 0.158, 0.172, 0.185, 0.197, 0.209, 0.22, 0.231, 0.242,
      0.252, 0.263, 0.272, 0.282, 0.292, 0.301, 0.31, 0.319, 0.328, 0.336, 0.345, 0.353, 0.362, 0.37,
      0.378, 0.386, 0.394]
    kp: [-1.143, -0.9877, -0.8598, -0.7525, -0.6612, -0.5826, -0.5141, -0.454, -0.4008, -0.3534, -0.3108,
      -0.2724, -0.2376, -0.2059, -0.1769, -0.1503, -0.1258, -0.1031, -0.08214, -0.06261, -0.0444, -0.0274,
      -0.01147, 0.00347, 0.01752, 0.03075, 0.04323, 0.05503, 0.0662, 0.07679]
    ki: [-0.1196, -0.1081, -0.09862, -0.09068, -0.08392, -0.0781, -0.07304, -0.06859, -0.06465, -0.06114,
      -0.05799, -0.05515, -0.05258, -0.05023, -0.04809, -0.04612, -0.04431, -0.04263, -0.04107, -0.03963,
      -0.03828, -0.03702, -0.03585, -0.03474, -0.0337, -0.03272, -0.0318, -0.03092, -0.0301, -0.02931]
    kc_pitch: [-9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984,
      -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984,
      -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984, -9.1984]
    kc_torque: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
      0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    compensation_ramp_start: 0.0
    compensation_ramp_end: 0.0
    input_filter_frequency: 0.252025
    input_filter_order: 2
    input_filter_damping: 0.7
  torque: {k_omega2: 32805200.0, region3_mode: constant_torque, region3_pitch_margin: 0.01745, region3_hysteresis: 0.0,
    region3_min_speed_ratio: 0.8, law: tsr_tracking, transition_kp: -35730600.0, transition_ki: -4499370.0,
    reference_speed: null, tsr_reference: wind_estimate, tsr_optimal: 9.0, tsr_reference_frequency: 0.20944,
    transition_torque_max_ratio: 1.0}
  setpoint_smoother: {enabled: true, torque_gain: 1.0, pitch_gain: 0.05, frequency: 0.6283, first_call_power: rosco}
  wind_estimator:
    mode: extended_kalman
    frequency: 0.20944
    hub_wind_frequency: 0.020943999999999997
    gamma: 0.0
    pole_wind_speeds: [3.0, 3.267, 3.534, 3.801, 4.068, 4.334, 4.601, 4.868, 5.135, 5.402, 5.669, 5.936,
      6.203, 6.47, 6.737, 7.003, 7.27, 7.537, 7.804, 8.071, 8.338, 8.605, 8.872, 9.139, 9.406, 9.672,
      9.939, 10.206, 10.473, 10.74, 11.215, 11.691, 12.166, 12.641, 13.117, 13.592, 14.067, 14.543, 15.018,
      15.493, 15.969, 16.444, 16.919, 17.395, 17.87, 18.345, 18.821, 19.296, 19.771, 20.247, 20.722, 21.197,
      21.673, 22.148, 22.623, 23.099, 23.574, 24.049, 24.525, 25.0]
    poles: [-0.02568, -0.02796, -0.03025, -0.03253, -0.03482, -0.0371, -0.03939, -0.04167, -0.04396, -0.04624,
      -0.04852, -0.05081, -0.05309, -0.05538, -0.05766, -0.05995, -0.06223, -0.06452, -0.0668, -0.06909,
      -0.07137, -0.07365, -0.07594, -0.07822, -0.08051, -0.08279, -0.08508, -0.08736, -0.08965, -0.09073,
      -0.0601, -0.0629, -0.06991, -0.07914, -0.08983, -0.1016, -0.1142, -0.1274, -0.1414, -0.156, -0.1709,
      -0.1865, -0.2025, -0.2189, -0.2359, -0.2531, -0.2709, -0.2889, -0.3074, -0.3263, -0.3455, -0.365,
      -0.3849, -0.4052, -0.4258, -0.4466, -0.4677, -0.489, -0.5107, -0.5324]
    turbulence_length_ratio: 6.0
    turbulence_intensity: 0.18
    speed_process_noise: 1.0e-05
    mean_wind_process_noise: 0.006666666666666667
    measurement_noise: 0.02
  peak_shaving:
    enabled: true
    wind_speeds: [3.0, 3.2669, 3.5338, 3.8007, 4.0676, 4.3345, 4.6014, 4.8683, 5.1352, 5.4021, 5.669,
      5.9359, 6.2028, 6.4697, 6.7366, 7.0034, 7.2703, 7.5372, 7.8041, 8.071, 8.3379, 8.6048, 8.8717, 9.1386,
      9.4055, 9.6724, 9.9393, 10.2062, 10.4731, 10.74, 11.2153, 11.6907, 12.166, 12.6413, 13.1167, 13.592,
      14.0673, 14.5427, 15.018, 15.4933, 15.9687, 16.444, 16.9193, 17.3947, 17.87, 18.3453, 18.8207, 19.296,
      19.7713, 20.2467, 20.722, 21.1973, 21.6727, 22.148, 22.6233, 23.0987, 23.574, 24.0493, 24.5247,
      25.0]
    pitch_min: [0.06, 0.06, 0.06, 0.06, 0.06, 0.06, 0.0562, 0.0521, 0.0472, 0.0415, 0.0355, 0.029, 0.0221,
      0.0152, 0.0081, 0.001, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0061, 0.0205, 0.0332, 0.0442,
      0.053, 0.0638, 0.0741, 0.0839, 0.0935, 0.1028, 0.1118, 0.1208, 0.1295, 0.1382, 0.1466, 0.155, 0.1633,
      0.1715, 0.1796, 0.1877, 0.1956, 0.2035, 0.2114, 0.2191, 0.2269, 0.2345, 0.2421, 0.2496, 0.2572,
      0.2646, 0.272, 0.2795, 0.2868, 0.2941, 0.3013]
  pitch_actuator: {model: second_order, frequency: 1.5708, damping: 0.707}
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
  model: ../../.venv/lib/python3.11/site-packages/Examples/Test_Cases/IEA-15-240-RWT/IEA-15-240-RWT-UMaineSemi/IEA-15-240-RWT-UMaineSemi.fst
  openfast: This program is licensed under Apache License Version 2.0 and comes with ABSOLUTELY NO WARRANTY.
  training_cases:
  - {wind_speed: 15.863017, wind: steady}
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
      run: &id002 [held_sp15_032_pp2_021, held_sp13_032_pp2_021, held_sp14_032_pp2_521, held_sp14_032_pp1_521]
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
