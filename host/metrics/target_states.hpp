#pragma once
// What the multi-target metrics (GOSPA, OSPA, SIAP) read: per time step, the
// true targets and the tracks present then, each with its id, position and
// velocity (global frame, SI). A step is one scan or frame; its time orders
// the steps. Ids are stable over time: a truth's id is its target, a
// track's its track number (the SIAP continuity measures follow them).
#include <vector>

#include <Eigen/Core>

namespace semta::metrics {

struct ObjectState {
  int id = 0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
};

struct TimeStepStates {
  double time_s = 0;
  std::vector<ObjectState> truths;
  std::vector<ObjectState> tracks;
};

}  // namespace semta::metrics
