#pragma once
// Errors against ground truth (the seed's ErrorEstimation): what every run
// reports next to what it cost.
//
// Per unit and frame:
//   * a measurement is "on target" when it is within 3 range bins and 2
//     Doppler bins of the truth (the on-target window); others are false
//     measurements;
//   * a confirmed track is "on target" when its position is within
//     kOnTargetDistance of the true position (ground plane); the nearest
//     confirmed track is the one measured.
// With several targets each row is scored against one target: a
// measurement against the nearest target inside its on-target window (in
// bins; none when no target is inside: a false measurement), a track row
// against its target (per frame and target, the confirmed track nearest to
// it). A measurement with more than one target inside its window is
// merged: two targets in one resolution cell give one measurement, as a
// real radar sees them. The unit's figures count a row on any target; the
// per-target figures (TargetErrors) count the rows scored against it.
// RMSEs: range, radial velocity, angle and ground position. Measurements'
// positions come from the tracker's converted-measurement model (known
// altitude), so track and measurement positions compare like for like.
// The per-frame errors the RMSEs are taken over are kept as rows
// (errors.csv, run.h5 /errors): the figures read them, nothing downstream
// recomputes geometry.
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "measure/measurement.hpp"
#include "sim/geometry.hpp"
#include "sim/radar_parameters.hpp"
#include "sim/truth.hpp"
#include "track/track.hpp"

namespace semta::metrics {

inline constexpr double kOnTargetDistanceM = 100.0;
inline constexpr double kMeasurementRangeBins = 3.0;
inline constexpr double kMeasurementDopplerBins = 2.0;
inline constexpr double kHighSnrDb = 15.0;

// What an error row measures.
enum class ErrorSource { measurement, track, track_smoothed };
std::string_view to_string(ErrorSource source);

// One row of errors.csv: an estimate against the truth of its unit and frame
// (estimate - truth). Measurement rows: every measurement, in the order of
// detections.csv; id is its place among its unit's rows there; the angle and
// position errors are NaN when the measurement has no valid angle. Track
// rows: per frame, the nearest confirmed track (the one metrics measure); id
// is its track number. on_target is the criterion above; the RMSEs are over
// the on-target rows (measurements: with a valid angle).
inline constexpr int kNoTarget = -1;

struct ErrorRow {
  int unit = 0;
  int frame = 0;
  double time_s = 0;
  ErrorSource source = ErrorSource::measurement;
  int id = 0;
  bool on_target = false;
  double range_m = 0;
  double radial_velocity_mps = 0;  // wrapped into the Doppler axis' unambiguous interval
  double angle_rad = 0;
  double position_m = 0;  // ground-plane distance to the true position
  int target = kNoTarget;  // the target scored against when on target (errors.csv `target`: its name, or none)
};

struct ErrorSummary {
  int samples = 0;
  double rmse_range_m = 0, rmse_radial_velocity_mps = 0, rmse_angle_deg = 0, rmse_position_m = 0;
};

// One target's share of a unit's errors.
struct TargetErrors {
  int target = 0;
  ErrorSummary measurement;          // measurements scored against it (on target, valid angle)
  ErrorSummary track;                // confirmed track nearest to it, on target
  int on_target_measurements = 0;    // scored against it
  int merged_measurements = 0;       // measurements with it and another target inside the window
  int frames_high_snr = 0;           // its truth SNR above kHighSnrDb (and simulated)
  int frames_high_snr_detected = 0;  // ... with a measurement whose window holds it
  int frames_detected = 0;           // simulated frames with a measurement whose window holds it
  int frames_with_track_on_target = 0;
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
  std::vector<ErrorRow> rows;  // measurements, then track, then track_smoothed; each in frame (then target) order
  std::vector<TargetErrors> targets;  // per target, in scene order (one for a one-target scene)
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
  std::span<const sim::TruthRow> more_truth = {};  // the other targets' truth (UnitResult::more_truth)
};

// target_altitude_m: the tracker's known altitude (track::TrackerConfig),
// which turns a measurement's (range, angle) into a ground position.
UnitErrors unit_errors(const UnitOutcome& unit, const sim::RadarParameters& radar, double target_altitude_m);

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
