#pragma once
// The targets of a scene as the simulation sees them: each one's name,
// motion and reflectivity, in scene order (the first is the one a
// one-target scene has).
#include <string>
#include <vector>

#include "core/philox.hpp"
#include "scenario/scene.hpp"
#include "sim/rcs_model.hpp"
#include "sim/trajectory.hpp"

namespace semta::sim {

struct SceneTarget {
  int index = 0;
  std::string name;
  Trajectory trajectory;
  TargetRcsModel rcs;
  double ave_rcs_m2 = 0;  // for the radar-equation SNR of truth.csv
};

std::vector<SceneTarget> make_targets(const scenario::Scene& scene, PhiloxKey key);

}  // namespace semta::sim
