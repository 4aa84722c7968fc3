#include "sim/scene_target.hpp"

#include "core/constants.hpp"

namespace semta::sim {

std::vector<SceneTarget> make_targets(const scenario::Scene& scene, PhiloxKey key) {
  std::vector<SceneTarget> out;
  const auto targets = scenario::scene_targets(scene);
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const int index = static_cast<int>(i);
    out.push_back({index, targets[i].name, Trajectory(targets[i].trajectory), TargetRcsModel(targets[i].rcs, key, index),
                   db_to_power(targets[i].rcs.ave_rcs_dbsm)});
  }
  return out;
}

}  // namespace semta::sim
