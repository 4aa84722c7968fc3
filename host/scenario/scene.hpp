#pragma once
// A scene: every parameter of the seed's four setup scripts (SetupRadarScenario,
// SetupSimulation, SetupTarget, SetupMulti) plus what the chain needs that the
// seed leaves implicit. Member initialisers are the built-in defaults and equal
// scenarios/default.toml (a unit test keeps the two identical).
//
// Values are held in the units of the scene file, named with a unit suffix
// where it is not SI (_db, _dbsm, _deg); host/sim converts them to SI.
// Documentation of each key (meaning, unit, limits) lives in schema.cpp;
// keys with a fixed set of words are enums (scenario/choices.hpp).
#include <array>
#include <optional>
#include <cstdint>
#include <string>
#include <vector>

#include "scenario/choices.hpp"

namespace semta::scenario {

struct RadarSetup {  // [radar], SetupRadarScenario.m
  double f_c = 10e9;
  double f_s = 20e6;
  double t_p = 10e-6;
  double bw = 10e6;
  double prf = 10e3;
  int n_p = 64;
  int n_ant = 8;
  double element_spacing = 0.0;  // 0: half a wavelength at f_c
  double tx_pow = 10.0;
  double rx_ant_gain_db = 20.0;
  double tx_ant_gain_db = 20.0;
  double rx_nf_db = 5.0;
  bool range_off = false;
  double beamwidth_deg = 12.8;
  std::optional<double> mono_coeff;  // nullopt: "auto", the slope of the array's patterns (sim::array_mono_coeff)
  int phase_bits = 6;
  Window r_win = Window::hamming;
  Window d_win = Window::hamming;
  double r_win_sll_db = 35.0;
  double d_win_sll_db = 35.0;
  int taylor_nbar = 4;
  Detector detect_type = Detector::cfar;
  CfarType cfar_type = CfarType::ca;
  double cfar_os_rank = 0.75;  // Rohling's k ~ 3N/4
  Mti mti = Mti::none;
  double thresh_db = 15.0;
  double Pfa = 1e-8;  // 115k tested cells per frame: < 1 false alarm per 100 incoherent frames needs Pfa < 9e-8
  std::array<int, 2> num_guard = {2, 2};  // [range, Doppler]
  std::array<int, 2> num_train = {8, 4};  // [range, Doppler]
  std::array<double, 2> rng_limits = {500.0, 14000.0};
  int det_m = 3;
  int cpi_per_frame = 4;
  IntegrationType int_type = IntegrationType::automatic;
  ClusterSplit cluster_split = ClusterSplit::none;
  double cluster_split_db = 1.0;  // saddle depth below the lower peak that keeps two peaks apart (dB)
  double min_SNR_db = 5.0;
  double max_vel = 100.0;
  double max_acc = 10.0;
  double dist_thresh = 4.0;
  int miss_max = 5;
  double sigma_v = 2.0;
  bool bi_multi = true;
  bool bi_single = true;
  std::array<double, 2> search_sector_deg = {-45.0, 45.0};
  int confirm_hits = 3;
  // The tracker's parts (host/track); each word names one implementation.
  MotionModel motion_model = MotionModel::constant_velocity;
  GatingMethod gating = GatingMethod::range_mahalanobis;
  AssociationMethod association = AssociationMethod::nearest;
  UpdateMethod update = UpdateMethod::position_radial_velocity;
  InitiationMethod initiation = InitiationMethod::single_point;
  DeletionMethod deletion = DeletionMethod::miss_count;
};

struct SimulationSetup {  // [simulation], SetupSimulation.m
  bool readout = false;
  bool send_alert = false;
  bool attach_zip = false;
  std::string alert_address;
  bool par_cfar = true;
  bool fast_simulation = false;
  std::string filename = "semta";
  bool timestampfile = true;
  std::vector<FigureFormat> save_format = {FigureFormat::png};
  bool save_figs = false;
  bool save_mat = false;
  bool reduce_mat = false;
  bool save_track = true;
  bool save_track_single = true;
  std::string server_IP;
  SystemMode mode = SystemMode::full;
  std::int64_t seed = 1;
  Precision precision = Precision::single;
  Steering steering = Steering::tracker;
  double steer_angle_deg = 0.0;
  double frame_time = 0.0;  // 0: back-to-back frames
  int saved_frame = 10;
  int saved_unit = 0;
  std::int64_t trial = 0;          // Monte Carlo trial: the second word of the Philox key
  Synthesis synthesis = Synthesis::automatic;  // echo synthesis path: auto (the plan decides) or per_element
  bool fixed_point = false;  // bit-true integer range/Doppler/power/CFAR kernels ([fixed_point])
  DifferenceBeam difference_beam = DifferenceBeam::sparse;  // monopulse difference beam at the declared cells only
  bool concurrent_units = true;  // the units' chains run side by side until fusion (one thread and queue each)
  bool save_sigmf = false;   // each unit's receive signal as a SigMF recording (io/sigmf_writer.hpp)
  bool no_simulation = false;  // detections drawn from the calibrated curves (FullSystem_NoSimulation)
  std::string curves;          // directory of the curve files; empty: the built-in scenarios/curves
  OutsideCurves outside_curves = OutsideCurves::refuse;  // truth SNR / range outside the curves' validity range
};

struct RcsSetup {  // [target.rcs], SetupTarget.m (scenario.rcs)
  RcsModelType rcs_model = RcsModelType::model;
  double ave_rcs_dbsm = 10.0;
  double dim = 10.0;
  int n_sc = 32;
  double res_a_deg = 0.1;  // the 10 m ensemble decorrelates over lambda/(2 dim) ~ 0.09 deg
  std::array<double, 2> freq = {9.5e9, 10.5e9};
  int n_freq = 101;
  bool specular_on = true;
  double theta_zero_deg = 8.0;
  double theta_ave_deg = 3.0;
  double peak_rcs_dbsm = 30.0;
};

// A waypoint of the waypoints trajectory: time (s) and position [x, y, z] (m).
struct Waypoint {
  double t_s = 0;
  std::array<double, 3> position_m = {0.0, 0.0, 0.0};
};

struct TrajectorySetup {  // [target.trajectory], SetupTarget.m (scenario.traj)
  TrajectoryModel model = TrajectoryModel::model;
  double alt = 500.0;
  double yvel = 30.0;
  double exc = 300.0;
  double per = 60.0;
  std::array<double, 3> pos_st = {0.0, 0.0, 500.0};
  std::array<double, 3> vel_st = {0.0, 30.0, 0.0};
  std::vector<Waypoint> waypoints;  // model = "waypoints": times increasing, constant velocity between them
};

// One target of a scene: [target] (or one [[target]] of the array) with its
// own [target.rcs] and [target.trajectory].
struct TargetSetup {
  std::string name = "target";
  RcsSetup rcs;
  TrajectorySetup trajectory;
};

struct MultiSetup {  // [multi], SetupMulti.m
  int num_receivers = 3;
  double dist_from_center = 4000.0;
  double unit_spacing = 2000.0;
  double spacing_offset = 0.0;
  double simulation_time = 10.0;
  double timing_jitter = 1e-5;
  FusionMethod fusion = FusionMethod::information;
};

struct FixedPointSetup {  // [fixed_point], the seed's SignalProcessing_FixedPoint / Detection_FixedPoint
  int adc_bits = 12;
  double adc_noise_dbfs = -30.0;  // receiver gain: noise rms of one I/Q component below ADC full scale
  int range_filter_word = 16;
  int range_filter_fraction = 15;
  int fft_data_word = 16;
  int fft_data_fraction = 11;
  int fft_twiddle_word = 16;
  int fft_twiddle_fraction = 15;
  int power_word = 32;
  int power_fraction = 16;
  int cfar_sum_word = 32;
  int cfar_sum_fraction = 8;
  FxpRoundingChoice rounding = FxpRoundingChoice::nearest;
  FxpOverflowChoice overflow = FxpOverflowChoice::saturate;
  FxpScalingChoice fft_scaling = FxpScalingChoice::block_floating_point;
};

// [metrics]: how every run scores its tracks (metrics/tracking_metrics.hpp).
struct MetricsSetup {
  double gospa_cutoff_m = 100.0;  // c of GOSPA and OSPA, and SIAP's association threshold
};

struct Scene {
  RadarSetup radar;
  SimulationSetup simulation;
  // The first target (the only one of a one-target scene) is held in rcs,
  // trajectory and target_name, where every one-target reader has always
  // found it; the targets after it, in file order, in more_targets.
  RcsSetup rcs;
  TrajectorySetup trajectory;
  std::string target_name = "target";
  std::vector<TargetSetup> more_targets;
  MultiSetup multi;
  FixedPointSetup fixed_point;
  MetricsSetup metrics;
  std::string source = "<built-in default>";  // file it came from, for messages
};

// Every target of the scene, the first one first.
inline std::vector<TargetSetup> scene_targets(const Scene& s) {
  std::vector<TargetSetup> all{{s.target_name, s.rcs, s.trajectory}};
  all.insert(all.end(), s.more_targets.begin(), s.more_targets.end());
  return all;
}

inline int target_count(const Scene& s) { return 1 + static_cast<int>(s.more_targets.size()); }

}  // namespace semta::scenario
