#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/scene_input.hpp"
#include "engine/plan.hpp"
#include "scenario/writer.hpp"

namespace semta::cli {

int run_plan(const SceneOptions& opts) {
  const auto scene = load_scene(opts);
  const auto plan = engine::make_plan(scene);
  std::cout << engine::describe_plan(plan, scene);
  return 0;
}

int run_scene(const SceneOptions& opts, bool schema_defaults) {
  if (schema_defaults) {
    // On the heap: GCC 12 at -O3 warns (-Wmaybe-uninitialized, a false
    // positive) about the inlined destructor of a Scene on the stack here.
    const auto defaults = std::make_unique<scenario::Scene>();
    std::cout << scenario::write_scene_toml(
        *defaults,
        "semta built-in default scene (embedded in the binary; `semta run` with no SCENE runs it).\n"
        "An X-band scene: 10 GHz, 10 MHz LFM, 64 pulses, 8-element array, three units 4 km from the track.\n"
        "Every key of the seed's setup scripts, with unit and meaning; keys marked 'added' are not seed parameters.\n"
        "Regenerate with: semta scene --schema-defaults > scenarios/default.toml");
    return 0;
  }
  const auto scene = load_scene(opts);
  std::cout << scenario::write_scene_toml(scene, "semta scene, fully resolved from " + scene.source);
  return 0;
}

}  // namespace semta::cli
