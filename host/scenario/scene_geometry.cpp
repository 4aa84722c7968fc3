#include "scenario/scene_geometry.hpp"

#include <cmath>

#include "core/constants.hpp"

namespace semta::scenario {

WaypointState waypoint_state(const std::vector<Waypoint>& w, double t) {
  WaypointState s;
  if (w.empty()) return s;
  if (t <= w.front().t_s) {
    s.position_m = w.front().position_m;
    return s;
  }
  if (t >= w.back().t_s) {
    s.position_m = w.back().position_m;
    return s;
  }
  std::size_t i = 1;
  while (w[i].t_s < t) ++i;
  const auto& a = w[i - 1];
  const auto& b = w[i];
  const double dt = b.t_s - a.t_s;
  for (int k = 0; k < 3; ++k) {
    s.velocity_mps[k] = (b.position_m[k] - a.position_m[k]) / dt;
    s.position_m[k] = a.position_m[k] + s.velocity_mps[k] * (t - a.t_s);
  }
  return s;
}

std::array<double, 3> target_position(const TrajectorySetup& tr, double t) {
  switch (tr.model) {
    case TrajectoryModel::fixed_position: return tr.pos_st;
    case TrajectoryModel::linear:
      return {tr.pos_st[0] + tr.vel_st[0] * t, tr.pos_st[1] + tr.vel_st[1] * t, tr.pos_st[2] + tr.vel_st[2] * t};
    case TrajectoryModel::model: return {tr.exc * std::sin(kTwoPi / tr.per * t), tr.yvel * t, tr.alt};
    case TrajectoryModel::waypoints: return waypoint_state(tr.waypoints, t).position_m;
  }
  return tr.pos_st;
}

}  // namespace semta::scenario
