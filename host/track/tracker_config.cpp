#include "track/tracker_config.hpp"

#include <cmath>
#include <string>

#include "core/constants.hpp"
#include "core/errors.hpp"

namespace semta::track {

TrackerConfig tracker_config(const scenario::Scene& scene, const sim::RadarParameters& radar) {
  TrackerConfig c;
  // The altitude the trajectory flies at: alt for the model trajectory, the
  // start height for static and linear ones (a climbing linear target breaks
  // the known-altitude assumption by vel_st[2] t).
  // The first target's (the one a one-target scene has); waypoints: the first waypoint's height.
  const auto& trajectory = scene.trajectory;
  if (trajectory.model == scenario::TrajectoryModel::model) c.target_altitude_m = trajectory.alt;
  else if (trajectory.model == scenario::TrajectoryModel::waypoints && !trajectory.waypoints.empty())
    c.target_altitude_m = trajectory.waypoints.front().position_m[2];
  else c.target_altitude_m = trajectory.pos_st[2];
  c.sigma_v = scene.radar.sigma_v;
  c.max_vel_mps = scene.radar.max_vel;
  c.dist_thresh = scene.radar.dist_thresh;
  c.miss_max = scene.radar.miss_max;
  c.confirm_hits = scene.radar.confirm_hits;
  c.motion_model = scene.radar.motion_model;
  c.gating = scene.radar.gating;
  c.association = scene.radar.association;
  c.update = scene.radar.update;
  c.initiation = scene.radar.initiation;
  c.deletion = scene.radar.deletion;
  c.unambiguous_velocity_mps = radar.unambiguous_velocity_mps;
  c.target_extent_m = scene.rcs.rcs_model == scenario::RcsModelType::model ? scene.rcs.dim : 0.0;
  c.wavelength_m = radar.lambda;
  return c;
}

void validate(const TrackerConfig& c) {
  auto fail = [](const std::string& what) { throw ConfigError("track: " + what); };
  if (!std::isfinite(c.target_altitude_m)) fail("trajectory.alt must be finite");
  if (!std::isfinite(c.sigma_v) || c.sigma_v < 0) fail("radar.sigma_v must be finite and >= 0");
  if (!std::isfinite(c.max_vel_mps) || c.max_vel_mps <= 0) fail("radar.max_vel must be finite and > 0");
  if (!std::isfinite(c.dist_thresh) || c.dist_thresh <= 0) fail("radar.dist_thresh must be finite and > 0");
  if (c.miss_max < 1) fail("radar.miss_max must be >= 1");
  if (c.confirm_hits < 0) fail("radar.confirm_hits must be >= 0");
  if (!std::isfinite(c.target_extent_m) || c.target_extent_m < 0) fail("target.rcs.dim must be finite and >= 0");
  if (c.target_extent_m > 0 && !(c.wavelength_m > 0)) fail("the glint model needs a wavelength > 0");
  if (!std::isfinite(c.coarse_gate_sigmas) || c.coarse_gate_sigmas < 0) fail("coarse gate sigmas must be >= 0");
}

}  // namespace semta::track
