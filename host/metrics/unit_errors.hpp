#pragma once
// Errors against ground truth (the seed's ErrorEstimation): what every run
// reports next to what it cost.
//
// Per unit and frame:
//   * a measurement is "on target" when it is within 3 range bins and 2
//     Doppler bins of the truth (the issue 5 window); others are false
//     measurements;
//   * a confirmed track is "on target" when its position is within
//     kOnTargetDistance of the true position (ground plane); the nearest
//     confirmed track is the one measured.
// RMSEs: range, radial velocity, angle and ground position. Measurements'
// positions come from the tracker's converted-measurement model (known
// altitude), so track and measurement positions compare like for like.
#include <optional>
#include <span>
#include <vector>

#include "measure/measurement.hpp"
#include "scenario/scene.hpp"
#include "sim/geometry.hpp"
#include "sim/radar_parameters.hpp"
#include "sim/truth.hpp"
#include "track/track.hpp"

namespace semta::metrics {

inline constexpr double kOnTargetDistanceM = 100.0;
inline constexpr double kMeasurementRangeBins = 3.0;
inline constexpr double kMeasurementDopplerBins = 2.0;
inline constexpr double kHighSnrDb = 15.0;

struct ErrorSummary {
  int samples = 0;
  double rmse_range_m = 0, rmse_radial_velocity_mps = 0, rmse_angle_deg = 0, rmse_position_m = 0;
};

struct UnitErrors {
  int unit = 0;
  int frames = 0;
  ErrorSummary track;           // confirmed track on target, forward filter
  ErrorSummary track_smoothed;  // the same after the bidirectional pass (bi_single)
  ErrorSummary measurement;     // on-target measurements, raw
  int frames_with_track_on_target = 0;
  double continuity = 0;        // frames with a confirmed track on target / frames
  std::optional<double> first_track_on_target_s;
  double continuity_after_first = 0;  // the same over the frames from the first one on
  // Detection statistics.
  int frames_high_snr = 0;           // truth SNR above kHighSnrDb (and simulated)
  int frames_high_snr_detected = 0;  // ... with an on-target measurement
  int frames_simulated = 0;          // frames whose signal level ran
  int frames_detected = 0;           // ... with an on-target measurement (any SNR)
  int on_target_measurements = 0;
  int false_measurements = 0;
  double false_per_100_frames = 0;
};

// What one unit's errors are computed from: its truth, measurements and
// track records, and per frame whether the signal level ran (false for the
// frames fast_simulation skipped).
struct UnitOutcome {
  sim::RadarUnit unit;
  std::span<const sim::TruthRow> truth;
  std::span<const measure::Measurement> measurements;
  std::span<const track::TrackRecord> tracks;
  std::span<const track::TrackRecord> smoothed;
  std::span<const char> frame_simulated;
};

UnitErrors unit_errors(const UnitOutcome& unit, const scenario::Scene& scene, const sim::RadarParameters& radar);

// Accumulates squared errors into an ErrorSummary.
class RmseAccumulator {
 public:
  void add(double d_range, double d_velocity, double d_angle_rad, double d_position);
  ErrorSummary summary() const;

 private:
  int n_ = 0;
  double r_ = 0, v_ = 0, a_ = 0, p_ = 0;
};

}  // namespace semta::metrics
