#pragma once
// Errors against time (the seed's viewErrorsSingle): per frame, the ground
// position error of the track unit_errors() measures there, the nearest
// confirmed track when it is within kOnTargetDistanceM of the truth.
#include <optional>
#include <span>
#include <vector>

#include "sim/truth.hpp"
#include "track/track.hpp"

namespace semta::metrics {

struct FrameError {
  int frame = 0;
  double time_s = 0;
  std::optional<double> position_error_m;  // none: no confirmed track on target at this frame
};

// One entry per truth row (frame), in frame order.
std::vector<FrameError> track_error_series(std::span<const track::TrackRecord> records,
                                           std::span<const sim::TruthRow> truth);

}  // namespace semta::metrics

#include "multi/multistatic.hpp"
#include "scenario/scene.hpp"

namespace semta::metrics {

// The same for the multistatic track: per point, its ground position error
// against the trajectory at the point's (common) time, when within
// kOnTargetDistanceM (as multistatic_errors counts them).
std::vector<FrameError> multistatic_error_series(std::span<const multi::MultiTrackPoint> track,
                                                 const scenario::Scene& scene);

}  // namespace semta::metrics
