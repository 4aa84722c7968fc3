#include "metrics/multistatic_errors.hpp"

#include <Eigen/Cholesky>
#include <cmath>

#include "sim/trajectory.hpp"

namespace semta::metrics {
namespace {

Eigen::Vector4d truth_at(const sim::Trajectory& trajectory, double t) {
  const auto s = trajectory.at(t);
  return {s.position.x(), s.position.y(), s.velocity.x(), s.velocity.y()};
}

// e^T P^-1 e by Cholesky solve; nullopt when P is not positive definite.
std::optional<double> nees(const Eigen::VectorXd& e, const Eigen::MatrixXd& p) {
  const Eigen::LLT<Eigen::MatrixXd> llt(0.5 * (p + p.transpose()));
  if (llt.info() != Eigen::Success) return std::nullopt;
  const double v = e.dot(llt.solve(e));
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

}  // namespace

bool AccuracyAccumulator::add(const Eigen::Vector4d& mean, const Eigen::Matrix4d& covariance,
                              const Eigen::Vector4d& truth) {
  const Eigen::Vector4d e = mean - truth;
  const double dp = std::hypot(e[0], e[1]);
  if (!(dp <= kOnTargetDistanceM)) return false;
  ++n_;
  p_ += dp * dp;
  v_ += e[2] * e[2] + e[3] * e[3];
  const auto np = nees(e.head<2>(), covariance.topLeftCorner<2, 2>());
  const auto ns = nees(e, covariance);
  if (np && ns) {
    ++n_nees_;
    nees_p_ += *np;
    nees_s_ += *ns;
  }
  return true;
}

TrackAccuracy AccuracyAccumulator::summary() const {
  TrackAccuracy a;
  a.samples = n_;
  if (n_ > 0) {
    a.rmse_position_m = std::sqrt(p_ / n_);
    a.rmse_velocity_mps = std::sqrt(v_ / n_);
  }
  a.nees.samples = n_nees_;
  if (n_nees_ > 0) {
    a.nees.mean_position = nees_p_ / n_nees_;
    a.nees.mean_state = nees_s_ / n_nees_;
  }
  return a;
}

MultistaticErrors multistatic_errors(const multi::MultistaticResult& result, std::span<const multi::UnitTracks> units,
                                     const scenario::Scene& scene) {
  const sim::Trajectory trajectory(scene.trajectory);
  MultistaticErrors e;
  e.frames = static_cast<int>(result.fused.size());
  e.frames_without_fused_point = result.frames_without_fused_point;

  AccuracyAccumulator track;
  std::vector<char> on_target(result.fused.size(), 0);
  for (const auto& p : result.track()) {
    if (!track.add(p.state.mean, p.state.covariance, truth_at(trajectory, p.time_s)) || p.frame < 0 ||
        p.frame >= e.frames)
      continue;
    on_target[static_cast<std::size_t>(p.frame)] = 1;
    // The first fused point on target: the backward pass also coasts back
    // over the frames before it, which no unit saw.
    if (p.status == multi::MultiTrackStatus::fused && (!e.first_track_on_target_s || p.time_s < *e.first_track_on_target_s))
      e.first_track_on_target_s = p.time_s;
  }
  e.track = track.summary();
  for (char on : on_target) e.frames_with_track_on_target += on;
  e.continuity = e.frames > 0 ? static_cast<double>(e.frames_with_track_on_target) / e.frames : 0;

  AccuracyAccumulator fused;
  for (const auto& p : result.fused)
    if (p.state) fused.add(p.state->mean, p.state->covariance, truth_at(trajectory, p.time_s));
  e.fused = fused.summary();

  for (const auto& u : units) {
    AccuracyAccumulator a;
    for (const auto* r : multi::primary_records(u.records, e.frames))
      if (r) a.add(r->mean, r->covariance, truth_at(trajectory, r->time_s));
    e.units.emplace_back(u.unit, a.summary());
  }
  return e;
}

}  // namespace semta::metrics
