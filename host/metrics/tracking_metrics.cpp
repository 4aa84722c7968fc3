#include "metrics/tracking_metrics.hpp"

#include "metrics/ospa.hpp"
#include "sim/trajectory.hpp"

namespace semta::metrics {
namespace {

ObjectState ground_state(int id, double x, double y, double vx, double vy) {
  return {id, Eigen::Vector3d(x, y, 0), Eigen::Vector3d(vx, vy, 0)};
}

ObjectState truth_state(const sim::TruthRow& t) { return ground_state(t.target, t.x_m, t.y_m, t.vx_mps, t.vy_mps); }

}  // namespace

std::vector<TimeStepStates> unit_time_steps(std::span<const sim::TruthRow> truth,
                                            std::span<const sim::TruthRow> more_truth,
                                            std::span<const track::TrackRecord> tracks) {
  const std::size_t frames = truth.size();
  const std::size_t more_per_frame = frames == 0 ? 0 : more_truth.size() / frames;
  std::vector<TimeStepStates> steps(frames);
  for (std::size_t f = 0; f < frames; ++f) {
    steps[f].time_s = truth[f].time_s;
    steps[f].truths.push_back(truth_state(truth[f]));
    for (std::size_t j = 0; j < more_per_frame; ++j) steps[f].truths.push_back(truth_state(more_truth[f * more_per_frame + j]));
  }
  for (const auto& r : tracks) {
    if (r.status != track::TrackStatus::confirmed) continue;
    if (r.frame < 0 || r.frame >= static_cast<int>(frames)) continue;
    steps[static_cast<std::size_t>(r.frame)].tracks.push_back(ground_state(r.track, r.mean[0], r.mean[1], r.mean[2], r.mean[3]));
  }
  return steps;
}

std::vector<TimeStepStates> multistatic_time_steps(const multi::MultistaticResult& result, const scenario::Scene& scene) {
  std::vector<sim::Trajectory> trajectories;
  for (const auto& t : scenario::scene_targets(scene)) trajectories.emplace_back(t.trajectory);
  std::vector<TimeStepStates> steps(result.fused.size());
  for (std::size_t f = 0; f < result.fused.size(); ++f) {
    steps[f].time_s = result.fused[f].time_s;
    for (std::size_t j = 0; j < trajectories.size(); ++j) {
      const auto s = trajectories[j].at(steps[f].time_s);
      steps[f].truths.push_back(
          ground_state(static_cast<int>(j), s.position.x(), s.position.y(), s.velocity.x(), s.velocity.y()));
    }
  }
  for (const auto& p : result.track()) {
    if (p.frame < 0 || p.frame >= static_cast<int>(steps.size())) continue;
    const auto& m = p.state.mean;
    steps[static_cast<std::size_t>(p.frame)].tracks.push_back(ground_state(0, m[0], m[1], m[2], m[3]));
  }
  return steps;
}

TrackingMetrics tracking_metrics(int unit, const std::vector<TimeStepStates>& steps, double cutoff_m) {
  const GospaParameters gospa_parameters{kTrackingMetricsP, cutoff_m};
  const OspaParameters ospa_parameters{kTrackingMetricsP, cutoff_m, OspaAssignment::sum_of_distances};
  check(gospa_parameters);
  TrackingMetrics m;
  m.unit = unit;
  m.cutoff_m = cutoff_m;
  const auto g = gospa_over_time(steps, gospa_parameters);
  const auto o = ospa_over_time(steps, ospa_parameters);
  for (std::size_t f = 0; f < steps.size(); ++f) {
    m.frames.push_back({static_cast<int>(f), steps[f].time_s, g[f], o[f], static_cast<int>(steps[f].truths.size()),
                        static_cast<int>(steps[f].tracks.size())});
    m.mean_gospa.distance += g[f].distance;
    m.mean_gospa.localisation += g[f].localisation;
    m.mean_gospa.missed += g[f].missed;
    m.mean_gospa.false_tracks += g[f].false_tracks;
    m.mean_ospa += o[f];
  }
  if (!steps.empty()) {
    const double n = static_cast<double>(steps.size());
    m.mean_gospa.distance /= n;
    m.mean_gospa.localisation /= n;
    m.mean_gospa.missed /= n;
    m.mean_gospa.false_tracks /= n;
    m.mean_ospa /= n;
  }
  TrackToTruthParameters association;
  association.association_threshold_m = cutoff_m;
  m.siap = siap(steps, association);
  return m;
}

}  // namespace semta::metrics
