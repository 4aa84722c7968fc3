#pragma once
// Multistatic processing of a run's units (the seed's DataFusion,
// Tracking_Multi and Tracking_Multi_Bidirectional): a function of the
// units' track histories alone, so the engine, a campaign or a
// post-processing server can call it.
//
// 1. Per frame, each unit contributes its primary track (the confirmed
//    track with the most updates so far, ties to the lower id: the track
//    TrackManager::primary_track steers by), or nothing when it has no
//    confirmed track then (missing, tentative or deleted).
// 2. The contributions are brought to a common time, the mean of their
//    measurement times (the units' frames differ by [multi] timing_jitter
//    and by the integration mode's reference time), with the units'
//    predictor (radar.motion_model), and fused (TrackFuser, [multi] fusion).
// 3. The multistatic tracker runs over the fused sequence: predict with the
//    same predictor, then combine the prediction with the fused point. The
//    fused points are not independent measurements: each summarises its
//    units' whole history, so the prediction from the last point and the new
//    point share almost all their information. The seed's Kalman update
//    (fused point as a measurement of the state, R = P_fused: the
//    BidirectionalSmoother's fuse) counts it again at every frame and
//    shrinks the covariance far below the error (MultistaticUpdate::kalman,
//    kept to measure this); the default combines them by covariance
//    intersection (intersect(), the same fuse on scaled covariances), which
//    is consistent whatever the correlation. Both go through the units'
//    two-filter updater with its fixed-size factor
//    (track::KalmanUpdaterOptions::fixed_size_factor): the same equations
//    and decisions, equal to rounding, several times faster for a 4x4.
// 4. bi_multi: the same filter backward in time over the fused sequence,
//    combined with the forward one at each frame as the unit smoother does
//    (the backward filter predicted from the later frames), by the same rule.
//
// A frame where no unit contributes has no fused point; the multistatic
// track coasts (prediction only) for up to miss_max such frames and is then
// dropped until the next fused point starts it again.
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "multi/fusion.hpp"
#include "track/predictor.hpp"
#include "track/smoother.hpp"
#include "track/track.hpp"

namespace semta::multi {

// One unit's outcome as fusion reads it: its track records (forward filter
// history, frame order) and the time of each of its frames.
struct UnitTracks {
  int unit = 0;
  std::span<const track::TrackRecord> records;
  std::span<const double> frame_time_s;
};

struct FusedPoint {
  int frame = 0;
  double time_s = 0;
  std::optional<track::GaussianState> state;  // absent: no unit contributed
  std::vector<int> units;                     // contributing units
  std::vector<int> without_track;             // units with no confirmed track at this frame
  std::vector<RefusedUnit> refused;           // units whose track could not be fused, and why
};

enum class MultiTrackStatus { fused, coasted };
std::string_view to_string(MultiTrackStatus status);

struct MultiTrackPoint {
  int frame = 0;
  double time_s = 0;
  track::GaussianState state;
  int units = 0;  // units fused at this frame (0 when coasting)
  MultiTrackStatus status = MultiTrackStatus::fused;
};

enum class MultistaticUpdate { covariance_intersection, kalman };

struct MultistaticConfig {
  FusionMethod fusion = FusionMethod::information;
  bool bidirectional = false;  // bi_multi
  int miss_max = 5;            // frames without a fused point before the track is dropped
  MultistaticUpdate update = MultistaticUpdate::covariance_intersection;
};

struct MultistaticResult {
  FusionMethod fusion = FusionMethod::information;
  bool bidirectional = false;
  std::vector<FusedPoint> fused;            // one per frame
  std::vector<MultiTrackPoint> forward;     // the forward multistatic tracker
  std::vector<MultiTrackPoint> smoothed;    // forward and backward combined (bi_multi), else empty
  int frames_without_fused_point = 0;

  // What tracks_multi.csv holds: the bidirectional track when bi_multi, else the forward one.
  const std::vector<MultiTrackPoint>& track() const { return bidirectional ? smoothed : forward; }
};

// Per frame of [0, frames), the unit's primary confirmed record, or nullptr.
std::vector<const track::TrackRecord*> primary_records(std::span<const track::TrackRecord> records, int frames);

class MultistaticTracker {
 public:
  // predictor: the units' (track::make_predictor of their config); a copy is kept.
  MultistaticTracker(const track::Predictor& predictor, const track::BidirectionalSmoother& two_filter,
                     MultistaticConfig config);

  // Step 1-2: one fused point per frame.
  std::vector<FusedPoint> fuse_frames(std::span<const UnitTracks> units, int frames) const;
  // Step 3 (backward = false) or the backward pass of step 4, over the fused
  // points in frame order; the output is in frame order either way.
  std::vector<MultiTrackPoint> filter(std::span<const FusedPoint> fused, bool backward) const;
  // Step 4: forward and backward (both from filter) combined per frame.
  std::vector<MultiTrackPoint> combine(std::span<const MultiTrackPoint> forward,
                                       std::span<const MultiTrackPoint> backward) const;
  // Everything: 1-4 as the config says.
  MultistaticResult run(std::span<const UnitTracks> units, int frames) const;

  const MultistaticConfig& config() const { return config_; }

 private:
  track::GaussianState update(const track::GaussianState& prediction, const track::GaussianState& fused) const;

  std::shared_ptr<const track::Predictor> predictor_;
  track::BidirectionalSmoother two_filter_;
  TrackFuser fuser_;
  MultistaticConfig config_;
};

}  // namespace semta::multi
