// Scenes: the default, a file or TOML text, each with `--set` overrides;
// the resolved TOML; the plan. The same loader, validation and writer the
// CLI uses (host/scenario), so a scene that loads here loads there.
#include <nanobind/nanobind.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "bindings.hpp"
#include "engine/plan.hpp"
#include "scenario/loader.hpp"
#include "scenario/scene.hpp"
#include "scenario/writer.hpp"

namespace nb = nanobind;

namespace semta::python {
namespace {

nb::dict plan_dict(const scenario::Scene& scene) {
  const auto plan = engine::make_plan(scene);
  nb::dict d;
  d["chain"] = std::string(engine::to_string(plan.chain));
  d["precision"] = std::string(scenario::to_string(plan.precision));
  d["frames"] = plan.frames;
  d["skipped_frames"] = plan.skipped_frames;
  d["unit_lanes"] = plan.unit_lanes;
  d["device_bytes"] = plan.device_bytes();
  nb::dict decisions;
  decisions["rcs_ensemble"] = plan.rcs_ensemble;
  decisions["specular"] = plan.specular;
  decisions["scatterers"] = plan.scatterers;
  decisions["per_element_synthesis"] = plan.per_element_synthesis;
  decisions["monopulse"] = plan.monopulse;
  decisions["sparse_difference"] = plan.sparse_difference;
  decisions["cfar"] = plan.cfar;
  decisions["binary_integration"] = plan.binary_integration;
  decisions["incoherent_integration"] = plan.incoherent_integration;
  decisions["steering_feedback"] = plan.steering_feedback;
  decisions["tracking"] = plan.tracking;
  decisions["bidirectional_single"] = plan.bidirectional_single;
  decisions["error_estimation"] = plan.error_estimation;
  decisions["fast_simulation"] = plan.fast_simulation;
  decisions["multistatic"] = plan.multistatic;
  decisions["bidirectional_multi"] = plan.bidirectional_multi;
  decisions["write_h5"] = plan.write_h5;
  decisions["h5_cubes"] = plan.h5_cubes;
  decisions["figures"] = plan.figures;
  decisions["sigmf"] = plan.sigmf;
  d["decisions"] = decisions;
  nb::list stages;
  for (const auto& s : plan.stages) {
    nb::dict st;
    st["name"] = s.name;
    st["included"] = s.included;
    st["reason"] = s.reason;
    stages.append(st);
  }
  d["stages"] = stages;
  nb::list buffers;
  for (const auto& b : plan.buffers) {
    nb::dict bd;
    bd["name"] = b.name;
    bd["stage"] = b.stage;
    bd["shape"] = b.shape;
    bd["bytes"] = b.bytes;
    buffers.append(bd);
  }
  d["buffers"] = buffers;
  d["warnings"] = plan.warnings;
  d["text"] = engine::describe_plan(plan, scene);
  return d;
}

}  // namespace

void bind_scene(nb::module_& m) {
  nb::class_<scenario::Scene>(m, "Scene", "a loaded, validated scene (wrapped by semta.Scene)")
      .def_prop_ro("source", [](const scenario::Scene& s) { return s.source; })
      .def_prop_ro("filename", [](const scenario::Scene& s) { return s.simulation.filename; });
  m.def("load_default_scene", &scenario::load_default_scene, nb::arg("overrides"),
        "the built-in default scene with `--set` overrides");
  m.def("load_scene_file", [](const std::string& path, const std::vector<std::string>& overrides) {
        return scenario::load_scene_file(path, overrides);
      }, nb::arg("path"), nb::arg("overrides"), "a scene file with `--set` overrides");
  m.def("parse_scene", [](const std::string& text, const std::string& source, const std::vector<std::string>& overrides) {
        return scenario::parse_scene(text, source, overrides);
      }, nb::arg("text"), nb::arg("source"), nb::arg("overrides"), "a scene from TOML text with `--set` overrides");
  m.def("default_scene_text", [] { return std::string(scenario::default_scene_text()); },
        "scenarios/default.toml as embedded");
  m.def("scene_toml", [](const scenario::Scene& s) {
        return scenario::write_scene_toml(s, "semta scene, fully resolved (every default filled in) from " + s.source);
      }, nb::arg("scene"), "the resolved scene as scenario.toml writes it");
  m.def("plan", &plan_dict, nb::arg("scene"), "engine::make_plan of the scene as a dict");
}

}  // namespace semta::python
