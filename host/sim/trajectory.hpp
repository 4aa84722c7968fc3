#pragma once
// The target's motion (the seed's TrajectoryModel): position, velocity and
// acceleration at any time, in the global frame (x east / cross-track,
// y north / along-track, z up).
#include <Eigen/Core>

#include "scenario/scene.hpp"

namespace semta::sim {

struct KinematicState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
};

class Trajectory {
 public:
  explicit Trajectory(const scenario::TrajectorySetup& setup);

  // static:  p = pos_st
  // linear:  p = pos_st + vel_st t
  // model:   p = (exc sin(2 pi t / per), yvel t, alt): a constant along-track
  //          speed with a sinusoidal cross-track weave about x = 0.
  // waypoints: constant velocity between consecutive waypoints
  //          (scenario::waypoint_state; no acceleration is modelled at a corner).
  KinematicState at(double t_s) const;

 private:
  scenario::TrajectorySetup setup_;
};

}  // namespace semta::sim
