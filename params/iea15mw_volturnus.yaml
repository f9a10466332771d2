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
  performance_table: ../src/discon_py/data/Cp_Ct_Cq.IEA15MW.txt   # [ROSCO] surfaces
platform:
  # ASSUMPTION: a NAUTILUS-class semi-submersible ([REF]): restoring 2.2e9 N m/rad keeps the
  # rated-thrust heel near 5 deg; inertia chosen for a 27 s pitch period; 3 % critical damping.
  pitch_inertia: 5.43e10   # [REF] I_eff incl. added mass, kg m^2
  pitch_damping: 7.70e8   # ASSUMPTION 3 % of critical: 2 (0.03) sqrt(k_t J_t), N m s/rad
  pitch_stiffness: 3.03e9   # [REF] C_eff, N m/rad (hydrostatic and mooring)
  pitch_stiffness_includes_lines: true   # the mooring lines are the cable line model: C_eff holds them
  thrust_lever: 156.0   # [REF] hub 150 m minus z_rc -6 m
  pitch_quadratic_damping: 1.68e10  # [REF] HydroDyn AddBQuad of VolturnUS-S
  tower_base_height: 15.0   # [IEA] VolturnUS-S tower base 15 m above still water
  rna_mass: 1.017e6   # [IEA] rotor-nacelle assembly mass (check)
  tower_mass: 1.263e6   # [IEA] tower mass (check)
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
    pitch_compensation: true    # platform-damping pitch feedback (tuning.m_beta < 0, issue 14)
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
  schedule:
    # generated by discon-py tune: pi_mode baseline, compensation pitch, 60 operating points
    pitch: [0.05503885087368215, 0.07066589444553678, 0.08361760462787379, 0.09500293243201524,
      0.10532321779168426, 0.11486048072120067, 0.12378596139387547, 0.13221938217065599,
      0.14024453107149992, 0.1479240399303185, 0.15530620520229854, 0.16242969573520002,
      0.16932521864957495, 0.17601743885937138, 0.1825274332529762, 0.18887312097309608,
      0.19506990622992842, 0.20113032570992068, 0.2070650651893458, 0.21288396639928953,
      0.2185959090445494, 0.22420871325671904, 0.22972904193899205, 0.23516262474990976,
      0.24051458199551834, 0.24578966068628388, 0.2509923518189554, 0.2561268566419483,
      0.2611969044723821, 0.26620585553367404, 0.27115673415074093, 0.2760522023538866,
      0.28089464036569745, 0.2856863096057851, 0.2904293959852088, 0.29512589754880136,
      0.29977775177742716, 0.3043869278594785, 0.3089552667497638, 0.3134844040108892,
      0.3179758079515881, 0.32243088531845465, 0.3268508384490263, 0.3312366372649981,
      0.33558908774316376, 0.3399090836789197, 0.3441975667138659, 0.34845549098156325,
      0.3526838588805835, 0.35688380203648734, 0.3610563504740659, 0.36520234710559707,
      0.3693224791401334, 0.3734174384486665, 0.3774878281389322, 0.3815340604990891,
      0.38555644132118033, 0.3895553476863191, 0.3935312627051817, 0.39748467774137186]
    kp: [-1.8515675680107806, -1.689096279704634, -1.4680755919523758, -1.3172148271221151,
      -1.2030915287505695, -1.111284310253121, -1.0344262759023093, -0.9681964859833916,
      -0.9099696738725463, -0.8580540766298426, -0.8111404600587534, -0.7683557242334298,
      -0.7290136781392774, -0.6926426228484845, -0.6587912958222892, -0.6271115566205954,
      -0.5973596638129814, -0.5693325741603112, -0.5428387122074771, -0.5177141622704379,
      -0.49379550212636447, -0.4709757464101124, -0.4491976480301543, -0.42835664803248896,
      -0.40836736833960185, -0.3891590217738227, -0.37067318115083797, -0.352857160096911,
      -0.33567966512818603, -0.31909407177271476, -0.30305258587452855, -0.28751751764672634,
      -0.27245806779941756, -0.25785740885645536, -0.24369052865611995, -0.22993141693572858,
      -0.21655196766182178, -0.2035286422598798, -0.19083748966059152, -0.17845925016469155,
      -0.16638211516035967, -0.15459877882367612, -0.14309858416073232, -0.1318741992750288,
      -0.12092511380629847, -0.11023596480493783, -0.09978524388377762, -0.08955378775611585,
      -0.07952736614809501, -0.06969701576026899, -0.06005418967203425, -0.050593482350547975,
      -0.04131230731026025, -0.03221088012209131, -0.023288882210499344, -0.014548180964973954,
      -0.005980181043108755, 0.002425690150713918, 0.010680405754888586, 0.01879478779055599]
    ki: [-0.24024250467645114, -0.23899762169697894, -0.20845382571722468, -0.18819209115863708,
      -0.17327766572092723, -0.1615717520675276, -0.15199549521254022, -0.14392753774371242,
      -0.13697328391637692, -0.13088809108351257, -0.12548801151034247, -0.1206497927110562,
      -0.11626791779797548, -0.11227695666005247, -0.10861808644790631, -0.10524510187774164,
      -0.10212171801069077, -0.09921292057191324, -0.09649643410378528, -0.09395423155916711,
      -0.09156540901971434, -0.08931455086982107, -0.0871892679150717, -0.08517577445773077,
      -0.08326398151324475, -0.08144635727371935, -0.0797170293658725, -0.07806923368679973,
      -0.0764970589360119, -0.074994846341603, -0.07355566554823308, -0.07217400677763663,
      -0.07084569059272958, -0.06956979582482745, -0.06834305059668874, -0.06716234963064274,
      -0.06602591703137617, -0.06493203110916566, -0.06387708945798307, -0.06285785686781135,
      -0.061872709210944524, -0.060920397695185154, -0.059997717186938415, -0.059102086244954874,
      -0.05823320516619218, -0.05739131516302231, -0.056574755715103286, -0.05578227355415314,
      -0.0550141003737461, -0.054270325710037544, -0.053548384978296955, -0.0528459935797867,
      -0.0521620837954143, -0.05149725887388203, -0.05084953272222391, -0.050217168881641086,
      -0.04959916363926714, -0.048996473821655895, -0.04840860796137132, -0.04783484278037768]
    kc_pitch: [-46.59439282894338, -32.2463117086716, -27.73782064373514, -24.835645596570835,
      -22.765364113670326, -21.187653860629624, -19.933659072846496, -18.908365333904193,
      -18.047287002950974, -17.31206177995236, -16.675432239761548, -16.118575393993865,
      -15.62397857292151, -15.181736460003465, -14.784092206003084, -14.424694485915632,
      -14.097614244908934, -13.79651294270926, -13.51893450019332, -13.263054429880588,
      -13.026309500138293, -12.806332018351817, -12.600420247433725, -12.406883026261507,
      -12.224640888460815, -12.052992741352869, -11.891406874722842, -11.739003838537688,
      -11.594648332267813, -11.457700478742474, -11.327261021185548, -11.202593018948587,
      -11.083164022164437, -10.968938639910537, -10.859505251409217, -10.75453426985913,
      -10.654069425355317, -10.558065061020871, -10.466057108139783, -10.377585995218189,
      -10.292415650802619, -10.210309685343399, -10.130684972381289, -10.053051160573848,
      -9.977288541889028, -9.90369286917239, -9.83227163301672, -9.763070278978095,
      -9.696340259698484, -9.632193143785265, -9.570197377673681, -9.509935760434127,
      -9.451194181758602, -9.39403975467208, -9.33804957781716, -9.282825597391856,
      -9.228309426284008, -9.174845196364807, -9.122503490615387, -9.071307214092277]
    kc_torque: [0.0]
    input_filter_frequency: 0.0
  torque:
    k_omega2: 3.28052e7   # [ROSCO] VS_Rgn2K, N m/(rad/s)^2
    region3_mode: constant_torque  # [ROSCO] VS_ConstPower 0 (the shipped constant_power misread it; its -tau/omega slope costs platform damping)
    region3_pitch_margin: 0.0174533
    region3_hysteresis: 0.0087266
    region3_min_speed_ratio: 0.8   # region 3 left below 80 % of rated speed (at 90 % turbulent dips cost 1 % of mean power at 20 m/s)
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
  omega_pi: 0.25                   # above ROSCO's 0.2: the platform-damping pitch feedback allows it (closed-loop platform damping >= 0.05, eq:ss_model with all loops)
  zeta_pi: 1.0   # [ROSCO] zeta_pc 1.0
  omega_pi_detuned: 0.12           # detuned below the baseline (was equal to it: Baseline == Detuned)
  zeta_pi_detuned: 1.0
  omega_pi_low: 0.2                # paper, scheduled detuning
  zeta_pi_low: 1.0
  omega_pi_high: 0.5
  zeta_pi_high: 0.7
  compensation: pitch              # platform-damping pitch feedback (ROSCO Fl_Mode 2 family)
  m_beta: -3.5                     # < 0: damps the platform (ROSCO's Fl_Kp -9.2 s is -2.1 gamma_c,beta at 14 m/s); the paper's +0.5 removes aero damping
  stability_rule: platform_damping # issue 14: close all loops on eq:ss_model, keep the platform mode's damping >= platform_damping_min
  platform_damping_min: 0.05
  m_beta_min: -4.0
  rate_lowpass_frequency: 0.213    # [ROSCO] ptfm_freq of the UMaineSemi tuning (from OpenFAST linearisation); the file's sqrt(k_t/J_t) is 0.236
  omega_pi_floor: 0.03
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
