#pragma once
// The calibrated detection curves of no-simulation mode (the seed's
// "empirical results from simulation tests" that SimulateDetections draws
// from), measured by `semta calibrate` on waveform-level runs of one radar:
//
//   detection.csv          integration,snr_db,pd,pd_ci95,frames[,false_per_frame,false_per_frame_ci95]
//       probability that a frame has an on-target measurement against the
//       frame's effective SNR (DetectionSimulator::effective_snr_db: radar
//       equation with the RCS at the frame's aspect and frequency and the
//       two-way beam loss at the steering offset); integration 0 = search
//       frames (binary M-of-N), 1 = track frames (incoherent); pd_ci95 is the
//       95% Wilson half-width of the bin; false_per_frame the off-target
//       measurements per frame at that SNR (the target's sidelobes add to the
//       noise alarms near it).
//   measured_snr.csv       integration,snr_db,gain_db,spread_db,cells,detections
//       the detected measurement's SNR (what the variance curves are read
//       at) minus the effective SNR: mean and standard deviation, and the
//       mean cells of its cluster.
//   false_measurements.csv integration,per_frame,per_frame_ci95,frames,snr_db,noise_db
//       off-target measurements per frame, their mean SNR, and the mean
//       noise level of the power cube (power_db - snr_db).
//   angle_offset.csv       offset_beamwidths,std_ratio,std_ratio_ci95,samples
//       the angle error's std against the steering offset, relative to the
//       variance model; read relative to its first (smallest offset) row, the
//       one the measured variances were fitted at.
//   angle_integration.csv  integration,std_ratio,std_ratio_ci95,samples   (optional)
//       each integration's angle std relative to measured_variance.csv's
//       angle curve, which pools both (search frames' errors are larger).
//
// Every file carries, in '#' lines, its provenance (command, trials, seed)
// and the radar it was made for: "# radar_hash: H" and one
// "# radar.KEY = VALUE" line per key of RadarIdentity. A file whose hash is
// not the scene's is refused with the keys that differ.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "scenario/scene.hpp"
#include "sim/piecewise_linear.hpp"

namespace semta::sim {

// The [radar] keys the curves depend on: waveform, array, windows and
// detector. Left out: power and gains (they move the SNR, which the curves
// are indexed by), the tracker's keys, and int_type (both integrations are
// calibrated).
struct RadarIdentity {
  std::map<std::string, std::string> keys;  // "radar.f_c" -> "1e+10" (resolved TOML text)
  std::string hash() const;                 // fnv1a64 of the keys, hex
  static RadarIdentity of(const scenario::Scene& scene);
  // The header lines "# radar_hash: ..." and "# radar.KEY = VALUE".
  std::string header() const;
};

// One calibrated curve per integration type (0 search, 1 track).
enum class CurveIntegration { search = 0, track = 1 };

struct FalseMeasurementRate {
  double per_frame = 0;
  double snr_db = 0;    // mean SNR of the false measurements
  double noise_db = 0;  // power_db - snr_db
};

class DetectionCurves {
 public:
  // Reads the three files of `dir` (empty: the ones embedded from
  // scenarios/curves). Throws InputError naming the file and line on a
  // missing column, a number that is not finite, an SNR axis that does not
  // increase, a probability outside [0, 1]; ConfigError naming the differing
  // keys when the files were made for another radar than `scene`'s; IoError
  // when a file cannot be read.
  static DetectionCurves load(const std::filesystem::path& dir, const scenario::Scene& scene);
  // The same from texts (tests): name -> text for the three file names.
  static DetectionCurves parse(const std::map<std::string, std::string>& texts, const std::string& dir_label,
                               const scenario::Scene& scene);

  double pd(CurveIntegration i, double effective_snr_db) const;
  double snr_gain_db(CurveIntegration i, double effective_snr_db) const;
  double snr_spread_db(CurveIntegration i, double effective_snr_db) const;
  double cells(CurveIntegration i, double effective_snr_db) const;
  // Factor on the angle std at a steering offset |angle - steer| / beamwidth (1 at the first row).
  double angle_std_factor(double offset_beamwidths) const;
  // Factor on the angle std of integration i (angle_integration.csv; 1 without the file).
  double angle_integration_factor(CurveIntegration i) const { return angle_integration_[static_cast<int>(i)]; }
  // Off-target measurements per frame at the frame's effective SNR
  // (detection.csv false_per_frame; without that column the rate of false_measurements.csv).
  double false_per_frame(CurveIntegration i, double effective_snr_db) const;
  const FalseMeasurementRate& false_rate(CurveIntegration i) const { return false_[static_cast<int>(i)]; }
  const std::string& source() const { return source_; }

  static constexpr std::string_view kDetection = "detection.csv";
  static constexpr std::string_view kMeasuredSnr = "measured_snr.csv";
  static constexpr std::string_view kFalse = "false_measurements.csv";
  static constexpr std::string_view kAngleOffset = "angle_offset.csv";
  static constexpr std::string_view kAngleIntegration = "angle_integration.csv";  // optional

 private:
  struct PerIntegration {
    std::optional<PiecewiseLinear> pd, gain, spread, cells, false_rate;
  };
  PerIntegration curves_[2];
  FalseMeasurementRate false_[2];
  std::optional<PiecewiseLinear> angle_factor_;
  double angle_integration_[2] = {1.0, 1.0};
  std::string source_;
};

// Checks the "# radar_hash:" line of a curve file against the scene (used for
// every file semta calibrate writes). Throws InputError when the line is
// missing, ConfigError naming file, line and the differing keys when it is
// another radar's.
void check_radar_header(std::string_view text, const std::string& source, const RadarIdentity& scene_radar);

}  // namespace semta::sim
