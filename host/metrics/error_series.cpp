#include "metrics/error_series.hpp"

#include <cmath>

#include "metrics/unit_errors.hpp"

namespace semta::metrics {

std::vector<FrameError> track_error_series(std::span<const track::TrackRecord> records,
                                           std::span<const sim::TruthRow> truth) {
  std::vector<FrameError> out(truth.size());
  for (std::size_t f = 0; f < truth.size(); ++f) out[f] = {truth[f].frame, truth[f].time_s, std::nullopt};
  for (const auto& r : records) {
    if (r.status != track::TrackStatus::confirmed || r.frame < 0 || r.frame >= static_cast<int>(truth.size()))
      continue;
    const auto& t = truth[static_cast<std::size_t>(r.frame)];
    const double d = std::hypot(r.mean[0] - t.x_m, r.mean[1] - t.y_m);
    auto& e = out[static_cast<std::size_t>(r.frame)].position_error_m;
    if (d <= kOnTargetDistanceM && (!e || d < *e)) e = d;
  }
  return out;
}

}  // namespace semta::metrics

#include "sim/trajectory.hpp"

namespace semta::metrics {

std::vector<FrameError> multistatic_error_series(std::span<const multi::MultiTrackPoint> track,
                                                 const scenario::Scene& scene) {
  const sim::Trajectory trajectory(scene.trajectory);
  std::vector<FrameError> out;
  for (const auto& p : track) {
    const auto truth = trajectory.at(p.time_s).position;
    const double d = std::hypot(p.state.mean[0] - truth.x(), p.state.mean[1] - truth.y());
    out.push_back({p.frame, p.time_s, d <= kOnTargetDistanceM ? std::optional<double>(d) : std::nullopt});
  }
  return out;
}

}  // namespace semta::metrics
