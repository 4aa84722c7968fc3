#pragma once
// The `semta:scene` object of a SigMF recording: every key of the resolved
// scene, {"radar": {"f_s": 2e7, ...}, "target.rcs": {...}, ...}, written
// from the schema (scenario/schema.hpp) so that it is the same key set as
// scenario.toml, and read back through the scene loader (bounds, choices,
// cross-key checks and all). Keys a recording leaves out take the defaults.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/scene.hpp"

namespace semta::io {

nlohmann::json scene_json(const scenario::Scene& scene);

// The scene of `object` (semta:scene) with --set `overrides` on top.
// ConfigError naming `source` and the key for a value of the wrong kind.
scenario::Scene scene_from_json(const nlohmann::json& object, const std::string& source,
                                const std::vector<std::string>& overrides);

}  // namespace semta::io
