#pragma once
// Writing a scene as TOML: every key, each preceded by a comment with its
// meaning and unit. Used for the resolved scenario.toml of a run directory and
// to regenerate scenarios/default.toml (`semta scene --schema-defaults`).
#include <string>

#include "scenario/scene.hpp"

namespace semta::scenario {

std::string write_scene_toml(const Scene& scene, const std::string& header_comment);

}  // namespace semta::scenario
