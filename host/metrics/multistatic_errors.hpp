#pragma once
// Multistatic errors against ground truth (the seed's ErrorEstimation,
// multistatic part), beside the single-unit ones (unit_errors.hpp), and the
// normalised estimation error squared (NEES) of the fused track and of each
// unit's primary track:
//   NEES = e^T P^-1 e,  e = estimate - truth,
// chi-square with 2 (position) or 4 (position and velocity) degrees of
// freedom when the covariance is the error's covariance (Bar-Shalom, Li and
// Kirubarajan 2001, section 5.4.2). A mean well above the dimension says the
// tracker is overconfident by that ratio.
//
// Samples are frames where the estimate is within kOnTargetDistanceM of the
// truth (as the single-unit track errors count them); the truth of a fused
// point is the trajectory at the fused (common) time.
#include <optional>
#include <span>
#include <vector>

#include "metrics/unit_errors.hpp"
#include "multi/multistatic.hpp"
#include "scenario/scene.hpp"

namespace semta::metrics {

struct NeesSummary {
  int samples = 0;
  double mean_position = 0;  // 2 degrees of freedom
  double mean_state = 0;     // 4 degrees of freedom
};

struct TrackAccuracy {
  int samples = 0;
  double rmse_position_m = 0;
  double rmse_velocity_mps = 0;  // of the ground velocity vector
  NeesSummary nees;
};

struct MultistaticErrors {
  int frames = 0;
  TrackAccuracy track;  // the multistatic track (tracks_multi.csv)
  TrackAccuracy fused;  // the fused points before the multistatic tracker
  std::vector<std::pair<int, TrackAccuracy>> units;  // (unit, its primary track), same definitions
  int frames_with_track_on_target = 0;
  double continuity = 0;  // frames with a multistatic track on target / frames
  std::optional<double> first_track_on_target_s;  // first fused (not coasted) point on target
  int frames_without_fused_point = 0;
};

// Accumulates errors and NEES of estimates against truth states.
class AccuracyAccumulator {
 public:
  // Returns whether the estimate was on target (and counted).
  bool add(const Eigen::Vector4d& mean, const Eigen::Matrix4d& covariance, const Eigen::Vector4d& truth);
  TrackAccuracy summary() const;

 private:
  int n_ = 0, n_nees_ = 0;
  double p_ = 0, v_ = 0, nees_p_ = 0, nees_s_ = 0;
};

// `units`: the same unit tracks the fusion read.
MultistaticErrors multistatic_errors(const multi::MultistaticResult& result, std::span<const multi::UnitTracks> units,
                                     const scenario::Scene& scene);

}  // namespace semta::metrics
