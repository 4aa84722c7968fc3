#pragma once
// Where the scene's keys put a target at a time. The scene validation checks
// targets against each other with it; sim::Trajectory takes the waypoint
// legs from here, so the two cannot differ.
#include <array>

#include "scenario/scene.hpp"

namespace semta::scenario {

struct WaypointState {
  std::array<double, 3> position_m = {0.0, 0.0, 0.0};
  std::array<double, 3> velocity_mps = {0.0, 0.0, 0.0};
};

// Constant velocity between consecutive waypoints (times increasing, at
// least one); at the first before its time and at the last after it.
WaypointState waypoint_state(const std::vector<Waypoint>& waypoints, double t_s);

// Position of a target's trajectory at t_s (the formulas of sim::Trajectory).
std::array<double, 3> target_position(const TrajectorySetup& trajectory, double t_s);

}  // namespace semta::scenario
