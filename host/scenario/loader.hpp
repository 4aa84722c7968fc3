#pragma once
// Loading a scene: TOML file (or the embedded default) + --set overrides ->
// a validated Scene. Every problem is a ConfigError with one line naming the
// file and line (or the --set flag), the key, what was expected and what was
// found.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "scenario/scene.hpp"

namespace semta::scenario {

// Scene files larger than this are refused (the default is ~8 KiB).
inline constexpr std::size_t kMaxSceneFileBytes = 1 << 20;

// `overrides` are "section.key=value" strings, e.g. "radar.prf=5000" or
// "target.rcs.rcs_model=constant"; the value is a TOML value, and a bare word
// is taken as a string.
Scene load_scene_file(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});
Scene load_default_scene(const std::vector<std::string>& overrides = {});
Scene parse_scene(std::string_view toml_text, const std::string& source_name,
                  const std::vector<std::string>& overrides = {});

// scenarios/default.toml as embedded in the binary.
std::string_view default_scene_text();

}  // namespace semta::scenario
