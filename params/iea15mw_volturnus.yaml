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
  shaft_tilt: 0.10472   # [MODEL] rad: ElastoDyn ShftTilt -6 deg (the rotor raised)
  rotor_overhang: 12.032   # [MODEL] m: ElastoDyn OverHang -12.098 m along the shaft, times cos 6 deg
  performance_table: ../src/discon_py/data/Cp_Ct_Cq.IEA15MW.txt   # [ROSCO] surfaces
platform:
  # eq:ptfm's pitch_inertia, pitch_damping, pitch_stiffness, thrust_lever: the [REF] one-DOF equivalent the
  # shipped gains were tuned on (the [MODEL]'s own values: params/identified/iea15mw_volturnus.yaml)
  pitch_inertia: 5.43e10   # [REF] I_eff incl. added mass, kg m^2
  pitch_damping: 7.70e8   # [REF] 3 % of critical, N m s/rad
  pitch_stiffness: 3.03e9   # [REF] C_eff, N m/rad
  pitch_stiffness_includes_lines: true   # the mooring lines are the cable line model: C_eff holds them
  thrust_lever: 156.0   # [REF] hub 150 m minus z_rc -6 m
  pitch_quadratic_damping: 1.68e10  # [MODEL] HydroDyn AddBQuad(5,5) of VolturnUS-S
  tower_base_height: 15.0   # [MODEL] ElastoDyn TowerBsHt
  rna_mass: 9.478e5   # [MODEL] ElastoDyn tower-top mass (rotor, nacelle, yaw bearing)
  tower_mass: 1.467e6   # [MODEL] ElastoDyn tower mass density integrated
  tower_centre_height: 58.19   # [MODEL] m above still water: ElastoDyn's tower mass distribution
  tower_second_moment: 4.16e9   # [MODEL] kg m^2 about the tower base
  # simulator-only structure ([MODEL]: ElastoDyn, HydroDyn, WAMIT and MoorDyn of ROSCO 2.10.6's
  # IEA-15-240-RWT-UMaineSemi, and its OpenFAST free decays)
  rna_weight_moment: -6.5e7   # N m: weight of the overhanging RNA (ElastoDyn), on the platform and the tower base
  pitch_moment_offset: 1.8e6   # N m on the platform alone: [MODEL] OpenFAST's mean pitch at 14 m/s, seeds 1001-1002
  # the rotor's tilt moment M_y = (dF_a/dv) r_s^2 s_z + M_0: [MODEL] OpenFAST's LSSTipMys in steady wind of
  # shear exponents 0 and 0.2, still water, 14-20 m/s
  shear_moment_radius: 51.5   # m (0.43 R: 50.2, 51.6, 52.6 m at 14, 17, 20 m/s)
  rotor_tilt_moment: -2.43e6   # N m (-3.14, -2.43, -1.72 MN m at 14, 17, 20 m/s)
  surge_mass: 3.289e7   # kg: structure 2.025e7 + WAMIT zero-frequency A11 1.26e7
  surge_pitch_mass: 4.681e7   # kg m about z_rc (structure's first moment and WAMIT A15)
  surge_stiffness: 7.568e4   # N/m: MoorDyn held-platform surge restoring k1 s + k3 s^3, 0-25 m
  surge_cubic_stiffness: 62.34   # N/m^3: MoorDyn held-platform surge restoring, 0-25 m (as surge_stiffness)
  surge_pitch_stiffness: 1.645e6   # N/rad about z_rc: MoorDyn at the 15 m, 2.6 deg offset (force per pitch 1.48e6,
  #                                  moment per surge 1.81e6 N m/m, moments about the displaced platform)
  surge_damping: 0.0   # N s/m: none beyond the quadratic term
  surge_quadratic_damping: 9.23e5   # [MODEL] HydroDyn AddBQuad(1,1)
  # the tower's first fore-aft mode: [MODEL] ElastoDyn's TwFAM1Sh, the RNA a rigid body 4.5 m above the tower
  # top (pitch inertia 2.21e8 kg m^2 about its centre)
  tower_modal_mass: 1.246e6   # kg: m_top (1 + e s)^2 + J_rna s^2 + int mu psi^2
  tower_participation_mass: 1.26e6   # kg: m_top (1 + e s) + int mu psi
  tower_participation_moment: 1.855e8   # kg m about z_rc (p_m h_t would be 1.966e8)
  tower_frequency: 2.205   # rad/s: fixed-base, Rayleigh quotient with gravity softening
  tower_damping_ratio: 0.01   # [MODEL] ElastoDyn TwrFADmp(1) 1 %
  tower_drag_area: 516.6   # m^2: AeroDyn's tower table (TwrAero true; TwrDiam, TwrCd 0.5) under the TurbSim shear 0.14
  tower_drag_height: 84.16   # m above still water: its centre of pressure
  # the model's sea state ([MODEL] SeaState: JONSWAP, WaveHs 1.1 m, WaveTp 8.52 s, WavePkShp DEFAULT, heading 0)
  # and its WAMIT first-order excitation (HydroData/IEA-15-240-RWT-UMaineSemi.3, the heading-0 surge and pitch rows)
  wave_height: 1.1
  wave_peak_period: 8.52
  wave_peak_shape: 0.0
  wave_excitation_file: ../src/discon_py/data/IEA-15-240-RWT-UMaineSemi.heading0.3
  wave_length_scale: 1.0   # [MODEL] HydroDyn WAMITULEN
  water_density: 1025.0   # [MODEL] WtrDens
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
  ballast_water_max: 1.97e5        # ASSUMPTION kg: ballast_moment_max / (g 77.6 m), the ballast lever 1.5 x 51.75 m
  ballast_pump_rate_max: 657.0     # ASSUMPTION kg/s: ballast_moment_rate_max / (g 77.6 m)
  cable_count: 3                   # [MODEL] the three catenary mooring lines, length-controlled at the fairlead
  cable_first_azimuth: 3.141592653589793   # [MODEL] line 1's fairlead upwind at (-58, 0, -14); lines 2, 3 at +-60 deg
  # Quasi-static MoorDyn perturbation in OpenFAST v5 (platform held at the 14 m/s mean offset, surge 15 m,
  # pitch 2.6 deg; each line +-1 m; moment of the fairlead forces about the platform reference point):
  # line 1 +9.84e5, lines 2 and 3 -2.91e5 N m per metre of lengthening; least-squares fit of c cos(a):
  cable_moment_per_length: -8.5e5  # [MODEL] N m/m (negative: lengthening a downwind catenary line pitches upwind)
  # The simulator's line model: an equivalent straight line along each catenary's fairlead-anchor chord.
  cable_fairlead_radius: 58.0      # [MODEL] m
  cable_fairlead_height: -14.0     # [MODEL] m
  cable_anchor_radius: 837.6       # [MODEL] m
  cable_anchor_depth: 200.0        # [MODEL] m
  cable_axial_stiffness: null      # derived from cable_moment_per_length: EA 1.15e8 N (the chain's 3.27e9 N is not the catenary's)
  cable_pretension: 2.46e6         # [MODEL] N: fairlead tension of the MoorDyn line at rest (static catenary, 5842 N/m wet, 850 m)
  cable_tension_max: 1.3e7         # ASSUMPTION N: the 185 mm R3 chain's break load / 1.67, the fairlead jack slips beyond
  cable_length_min: -8.0           # ASSUMPTION m (a fairlead chain jack); MoorDyn allows -L/(2N) = -8.5 m at N = 50
  cable_length_max: 8.0            # ASSUMPTION m; MoorDyn allows L/N = 17 m at N = 50
  cable_length_rate_max: 0.5       # ASSUMPTION m/s
  cable_time_constant: 2.0         # ASSUMPTION s: the paper asks for actuation faster than 15 s
controller:
  features:
    pitch_compensation: true    # platform-damping pitch feedback (tuning.m_beta < 0)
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
    lowpass_frequency: 0.213       # rad/s, damping 1: set by the platform_damping rule from tuning.rate_lowpass_frequency (ROSCO F_FlCornerFreq)
    lowpass_damping: 1.0
  wind_estimator:
    # generated by discon-py tune: pi_mode baseline, compensation pitch, 60 operating points
    pole_wind_speeds: [3.0, 3.564102564102564, 4.128205128205128, 4.6923076923076925, 5.256410256410256,
      5.82051282051282, 6.384615384615385, 6.948717948717949, 7.512820512820513, 8.076923076923077,
      8.64102564102564, 9.205128205128204, 9.76923076923077, 10.333333333333332,
      10.897435897435898, 11.461538461538462, 12.025641025641026, 12.58974358974359,
      13.153846153846153, 13.717948717948717, 14.282051282051281, 14.846153846153847,
      15.41025641025641, 15.974358974358974, 16.53846153846154, 17.102564102564102,
      17.666666666666664, 18.23076923076923, 18.794871794871796, 19.358974358974358,
      19.923076923076923, 20.487179487179485, 21.05128205128205, 21.615384615384617,
      22.17948717948718, 22.743589743589745, 23.307692307692307, 23.871794871794872,
      24.435897435897434, 25.0]
    poles: [-0.016906577559445513, -0.02124750478639554, -0.02680380524807753, -0.03376920199647954,
      -0.042749314510384794, -0.05348931986053429, -0.05838618879444704, -0.058418109740027195,
      -0.06106286987831263, -0.06564779526166717, -0.07023272064502173, -0.07481764602837623,
      -0.07940257141173081, -0.08398749679508533, -0.06056184919159231, -0.059711170234868396,
      -0.06731450313955624, -0.07805031673817006, -0.09070558519203767, -0.10474172965018136,
      -0.11981864985886939, -0.1358455844180665, -0.15261019947528376, -0.17014777634611356,
      -0.1883225353550111, -0.20711115253115453, -0.22653024825950832, -0.24651291172906417,
      -0.26703285709926, -0.28806142829244513, -0.3096323165681885, -0.3317585349357543,
      -0.35437587217694166, -0.37737647826922716, -0.4007910962852739, -0.42471620535249205,
      -0.4491328256337954, -0.47395209490274354, -0.49907637412436945, -0.5245568746259699]
    mode: extended_kalman          # [ROSCO] WE_Mode 2: peak shaving reads the estimated rotor-effective wind
  peak_shaving:
    # generated by discon-py tune: pi_mode baseline, compensation pitch, 60 operating points
    wind_speeds: [3.0, 3.564102564102564, 4.128205128205128, 4.6923076923076925, 5.256410256410256,
      5.82051282051282, 6.384615384615385, 6.948717948717949, 7.512820512820513, 8.076923076923077,
      8.64102564102564, 9.205128205128204, 9.76923076923077, 10.333333333333332,
      10.897435897435898, 11.461538461538462, 12.025641025641026, 12.58974358974359,
      13.153846153846153, 13.717948717948717, 14.282051282051281, 14.846153846153847,
      15.41025641025641, 15.974358974358974, 16.53846153846154, 17.102564102564102,
      17.666666666666664, 18.23076923076923, 18.794871794871796, 19.358974358974358,
      19.923076923076923, 20.487179487179485, 21.05128205128205, 21.615384615384617,
      22.17948717948718, 22.743589743589745, 23.307692307692307, 23.871794871794872,
      24.435897435897434, 25.0]
    pitch_min: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.014544064769165418,
      0.04128747183007091, 0.06085521670215237, 0.07326398090884323, 0.08508115826728552,
      0.09646435905828948, 0.10750790019939571, 0.11827342110936526, 0.1288059001657949,
      0.1391359894153203, 0.14929094533810017, 0.15929113586604443, 0.16915162987904375,
      0.1788868194751776, 0.1885101822771199, 0.1980296281321044, 0.20745217713278347,
      0.21678814215962683, 0.22604161905041759, 0.2352154716557271, 0.24431551248176075,
      0.25334824581461424, 0.26231417741454655, 0.2712132695742354, 0.28004778374607986,
      0.2888233505865153, 0.2975426916001145, 0.30620511454094135]
    enabled: true                  # [ROSCO] PS_Mode 1: a minimum pitch on the estimated wind
  schedule:
    # generated by discon-py tune: pi_mode baseline, compensation pitch, 60 operating points
    pitch: [0.05503885087368214, 0.07066589444553668, 0.08361760462787374, 0.09500293243201526,
      0.10532321779168426, 0.1148604807212007, 0.12378596139387547, 0.13221938217065604,
      0.14024453107149987, 0.14792403993031855, 0.1553062052022985, 0.1624296957352,
      0.16932521864957495, 0.17601743885937138, 0.18252743325297624, 0.18887312097309605,
      0.19506990622992845, 0.20113032570992068, 0.2070650651893458, 0.21288396639928953,
      0.2185959090445494, 0.22420871325671904, 0.22972904193899202, 0.2351626247499098,
      0.24051458199551834, 0.24578966068628386, 0.2509923518189554, 0.25612685664194834,
      0.2611969044723821, 0.26620585553367404, 0.2711567341507404, 0.2760522023538866,
      0.28089464036569745, 0.2856863096057851, 0.2904293959852088, 0.29512589754880136,
      0.2997777517774244, 0.3043869278594785, 0.3089552667497638, 0.3134844040108965,
      0.3179758079515881, 0.32243088531846215, 0.3268508384490263, 0.3312366372649981,
      0.33558908774316376, 0.3399090836789197, 0.3441975667138625, 0.34845549098156325,
      0.3526838588805835, 0.3568838020364874, 0.3610563504740629, 0.3652023471056038,
      0.3693224791401334, 0.3734174384486665, 0.3774878281389322, 0.3815340604990891,
      0.3855564413211804, 0.38955534768631406, 0.3935312627051817, 0.39748467774137186]
    kp: [-1.851567568010781, -1.6890962797046354, -1.4680755919523771, -1.3172148271221151,
      -1.2030915287505695, -1.111284310253121, -1.0344262759023093, -0.9681964859833911,
      -0.9099696738725467, -0.8580540766298426, -0.8111404600587536, -0.7683557242334302,
      -0.7290136781392775, -0.6926426228484845, -0.6587912958222892, -0.6271115566205954,
      -0.5973596638129813, -0.5693325741603111, -0.5428387122074771, -0.5177141622704379,
      -0.49379550212636447, -0.4709757464101124, -0.4491976480301544, -0.4283566480324889,
      -0.4083673683396019, -0.3891590217738229, -0.37067318115083797, -0.3528571600969109,
      -0.33567966512818603, -0.31909407177271476, -0.30305258587452977, -0.28751751764672634,
      -0.27245806779941756, -0.25785740885645536, -0.24369052865612, -0.22993141693572852,
      -0.21655196766182735, -0.2035286422598798, -0.19083748966059152, -0.1784592501646773,
      -0.16638211516035967, -0.15459877882366196, -0.14309858416073234, -0.13187419927502875,
      -0.12092511380629847, -0.11023596480493789, -0.09978524388378376, -0.08955378775611585,
      -0.07952736614809507, -0.06969701576026878, -0.06005418967203946, -0.050593482350536345,
      -0.041312307310260435, -0.03221088012209131, -0.023288882210499344, -0.014548180964973954,
      -0.005980181043108666, 0.0024256901507056653, 0.010680405754888586, 0.018794787790556072]
    ki: [-0.24024250467645117, -0.23899762169697908, -0.20845382571722482, -0.18819209115863708,
      -0.17327766572092723, -0.1615717520675276, -0.15199549521254022, -0.1439275377437124,
      -0.13697328391637695, -0.13088809108351257, -0.1254880115103425, -0.12064979271105625,
      -0.11626791779797548, -0.11227695666005247, -0.10861808644790631, -0.10524510187774164,
      -0.10212171801069077, -0.09921292057191324, -0.09649643410378528, -0.09395423155916711,
      -0.09156540901971434, -0.08931455086982107, -0.0871892679150717, -0.08517577445773075,
      -0.08326398151324475, -0.08144635727371936, -0.0797170293658725, -0.07806923368679972,
      -0.0764970589360119, -0.074994846341603, -0.07355566554823316, -0.07217400677763663,
      -0.07084569059272958, -0.06956979582482745, -0.06834305059668874, -0.06716234963064274,
      -0.06602591703137647, -0.06493203110916566, -0.06387708945798307, -0.06285785686781059,
      -0.061872709210944524, -0.06092039769518441, -0.059997717186938415, -0.059102086244954874,
      -0.05823320516619218, -0.05739131516302231, -0.05657475571510358, -0.05578227355415314,
      -0.0550141003737461, -0.05427032571003754, -0.05354838497829719, -0.05284599357978617,
      -0.0521620837954143, -0.05149725887388203, -0.05084953272222391, -0.050217168881641086,
      -0.04959916363926714, -0.04899647382165622, -0.04840860796137132, -0.04783484278037768]
    kc_pitch: [-46.594392828943384, -32.24631170867161, -27.737820643735155, -24.835645596570842,
      -22.765364113670326, -21.187653860629624, -19.933659072846496, -18.908365333904193,
      -18.047287002950977, -17.31206177995236, -16.67543223976155, -16.11857539399387,
      -15.623978572921505, -15.18173646000346, -14.78409220600308, -14.424694485915635,
      -14.097614244908934, -13.796512942709265, -13.51893450019332, -13.263054429880588,
      -13.026309500138291, -12.80633201835181, -12.600420247433723, -12.406883026261507,
      -12.22464088846081, -12.052992741352872, -11.891406874722842, -11.739003838537686,
      -11.594648332267813, -11.457700478742474, -11.32726102118557, -11.202593018948587,
      -11.083164022164437, -10.968938639910537, -10.859505251409216, -10.754534269859132,
      -10.654069425355422, -10.558065061020871, -10.466057108139784, -10.377585995217924,
      -10.292415650802617, -10.210309685343136, -10.130684972381289, -10.053051160573851,
      -9.977288541889028, -9.90369286917239, -9.832271633016832, -9.763070278978095,
      -9.696340259698482, -9.632193143785262, -9.570197377673773, -9.509935760433924,
      -9.451194181758602, -9.39403975467208, -9.338049577817161, -9.282825597391854,
      -9.228309426284008, -9.174845196364949, -9.122503490615388, -9.071307214092277]
    kc_torque: [0.0]
    input_filter_frequency: 0.0
  torque:
    k_omega2: 3.28052e7   # [ROSCO] VS_Rgn2K, N m/(rad/s)^2
    region3_mode: constant_torque  # [ROSCO] VS_ConstPower 0
    region3_pitch_margin: 0.0174533
    region3_hysteresis: 0.0087266
    region3_min_speed_ratio: 0.8   # region 3 left below 80 % of rated speed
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
  omega_pi: 0.25                   # rad/s, above ROSCO's omega_pc 0.2: the platform-damping rule keeps the closed-loop platform damping >= 0.05
  zeta_pi: 1.0   # [ROSCO] zeta_pc 1.0
  omega_pi_detuned: 0.12           # rad/s, below omega_pi: the detuned controller
  zeta_pi_detuned: 1.0
  omega_pi_low: 0.2                # paper, scheduled detuning
  zeta_pi_low: 1.0
  omega_pi_high: 0.5
  zeta_pi_high: 0.7
  compensation: pitch              # platform-damping pitch feedback (ROSCO Fl_Mode 2 family)
  m_beta: -3.5                     # < 0 damps the platform; [ROSCO] Fl_Kp -9.2 s is -2.1 gamma_c,beta at 14 m/s
  stability_rule: platform_damping # close all loops on eq:ss_model, keep the platform mode's damping >= platform_damping_min
  platform_damping_min: 0.05
  m_beta_min: -4.0
  rate_lowpass_frequency: 0.213    # [ROSCO] ptfm_freq of the UMaineSemi tuning (from OpenFAST linearisation); the file's sqrt(k_t/J_t) is 0.236
  omega_pi_floor: 0.03
  peak_shaving_thrust_ratio: 0.8   # [ROSCO] ps_percent of the UMaineSemi tuning: thrust limited to 80 % of the steady peak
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
provenance:
  # the cases behind this file's hand-made choices: pitch_moment_offset was fitted on 14 m/s seeds
  # 1001-1002 and the controller was iterated on the team's grid 14, 17, 20 m/s x seeds 1001, 1002
  # (TurbSim IEC class B NTM, 400 s); discon-py validate marks them training and does not count them
  training_cases:
    - {wind_speed: 14.0, seed: 1001}
    - {wind_speed: 14.0, seed: 1002}
    - {wind_speed: 17.0, seed: 1001}
    - {wind_speed: 17.0, seed: 1002}
    - {wind_speed: 20.0, seed: 1001}
    - {wind_speed: 20.0, seed: 1002}
