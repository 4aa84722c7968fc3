#include "sim/trajectory.hpp"

#include <cmath>

#include "core/constants.hpp"
#include "scenario/scene_geometry.hpp"

namespace semta::sim {

Trajectory::Trajectory(const scenario::TrajectorySetup& setup) : setup_(setup) {}

KinematicState Trajectory::at(double t) const {
  KinematicState s;
  if (setup_.model == scenario::TrajectoryModel::fixed_position) {
    s.position = {setup_.pos_st[0], setup_.pos_st[1], setup_.pos_st[2]};
  } else if (setup_.model == scenario::TrajectoryModel::linear) {
    const Eigen::Vector3d p0(setup_.pos_st[0], setup_.pos_st[1], setup_.pos_st[2]);
    s.velocity = {setup_.vel_st[0], setup_.vel_st[1], setup_.vel_st[2]};
    s.position = p0 + s.velocity * t;
  } else if (setup_.model == scenario::TrajectoryModel::waypoints) {
    const auto w = scenario::waypoint_state(setup_.waypoints, t);
    s.position = {w.position_m[0], w.position_m[1], w.position_m[2]};
    s.velocity = {w.velocity_mps[0], w.velocity_mps[1], w.velocity_mps[2]};
  } else {  // model
    const double w = kTwoPi / setup_.per;
    s.position = {setup_.exc * std::sin(w * t), setup_.yvel * t, setup_.alt};
    s.velocity = {setup_.exc * w * std::cos(w * t), setup_.yvel, 0.0};
    s.acceleration = {-setup_.exc * w * w * std::sin(w * t), 0.0, 0.0};
  }
  return s;
}

}  // namespace semta::sim
