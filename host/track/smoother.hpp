#pragma once
// The bidirectional pass (the seed's Tracking_SingleUnit_Bidirectional and
// _Post, bi_single: "runs both forward and backwards tracking, and performs
// data fusion"), as a two-filter smoother (Fraser and Potter 1969, "The
// optimum linear smoother as a combination of two optimum linear filters",
// IEEE Trans. Automatic Control 14(4)).
//
// The same filter runs backward in time over the measurements a track
// associated going forward (the forward association is kept: the pass
// re-filters, it does not re-gate). At each record time t_k the forward
// estimate (all measurements up to and including t_k) is fused with the
// backward filter predicted to t_k (only the measurements after t_k), so no
// measurement is counted twice:
//   P_c = (P_f^-1 + P_b^-1)^-1,  x_c = P_c (P_f^-1 x_f + P_b^-1 x_b).
// It is computed without an inverse, as a Kalman update of the forward
// estimate by the backward one taken as a measurement of the whole state
// (H = I, R = P_b): K = P_f (P_f + P_b)^-1 by Cholesky solve,
// x_c = x_f + K (x_b - x_f), and P_c in Joseph form, symmetrised:
// positive definite, and P_f - P_c = P_f (P_f + P_b)^-1 P_f and
// P_b - P_c = P_b (P_f + P_b)^-1 P_b are positive semi-definite, so the
// combined variance is never larger than either pass.
//
// The backward filter starts at the track's last measurement with the same
// single-point initial state as the forward one (position covariance R,
// velocity variance max_vel^2 / 3): its velocity prior is the one piece of
// information both passes share, and it is weak (max_vel bounds the speed).
// Where there is no later measurement (the last measurement and the coasting
// records after it) the combined estimate is the forward one.
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "track/initiator.hpp"
#include "track/predictor.hpp"
#include "track/track.hpp"
#include "track/updater.hpp"

namespace semta::track {

struct SmoothedState {
  int frame = 0;
  double time_s = 0;
  GaussianState forward;                  // the forward filter at this record
  std::optional<GaussianState> backward;  // the backward filter predicted here from later measurements
  GaussianState combined;
};

class BidirectionalSmoother {
 public:
  // The tracker's own predictor and initiator (copies are kept).
  BidirectionalSmoother(const Predictor& predictor, const Initiator& initiator, KalmanUpdaterOptions options = {});

  // The records of one track, in time order (as TrackManager::history
  // holds them). Throws InternalError for records of several tracks
  // or out of time order.
  std::vector<SmoothedState> smooth(std::span<const TrackRecord> records) const;

  // The two-filter combination of two estimates of the state at one time.
  GaussianState fuse(const GaussianState& forward, const GaussianState& backward) const;

  // The options of fuse's updater, and this smoother with them replaced (the
  // multistatic tracker's fuse asks for KalmanUpdaterOptions::fixed_size_factor).
  const KalmanUpdaterOptions& fusion_options() const { return fusion_updater_.options(); }
  BidirectionalSmoother with_fusion_options(const KalmanUpdaterOptions& options) const;

 private:
  std::shared_ptr<const Predictor> predictor_;
  std::shared_ptr<const Initiator> initiator_;
  KalmanUpdater filter_updater_;
  KalmanUpdaterT<kStateSize, kStateSize> fusion_updater_;
};

// Every track of a history smoothed: the same records in the same order,
// mean and covariance replaced by the combined estimate.
std::vector<TrackRecord> smooth_history(std::span<const TrackRecord> history, const BidirectionalSmoother& smoother);

}  // namespace semta::track
