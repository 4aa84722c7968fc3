// The plan of `semta process` (engine/plan.hpp: make_recorded_plan).
#include <sstream>

#include "dsp/device_chain.hpp"
#include "dsp/precision.hpp"
#include "engine/plan.hpp"

namespace semta::engine {

std::size_t recording_bytes(const sim::RadarParameters& radar, const scenario::Scene& scene, int frames) {
  return static_cast<std::size_t>(frames) * static_cast<std::size_t>(radar.cpi_per_frame) *
         static_cast<std::size_t>(radar.n_p) * static_cast<std::size_t>(radar.samples_per_pri) *
         static_cast<std::size_t>(radar.channels) * dsp::complex_bytes(scene.simulation.precision);
}

Plan make_recorded_plan(const scenario::Scene& scene, int frames, bool truth) {
  Plan p = make_plan(scene);
  p.chain = ChainVariant::recorded_replay;  // p.fixed_point stays: a fixed-point recording holds ADC codes
  p.frames = frames;
  p.fast_simulation = false;
  p.skipped_frames = 0;
  p.steering_feedback = false;
  p.sigmf = false;
  p.write_h5 = p.h5_cubes = p.element_cube = p.figures = false;
  p.error_estimation = truth;
  for (auto& s : p.stages) {
    if (s.name == "rcs ensemble" || s.name == "specular term" || s.name == "echo synthesis" ||
        s.name == "receiver noise" || s.name == "beamforming" || s.name == "fast simulation") {
      s.included = false;
      s.reason = "semta process: the recorded beams replace it";
    } else if (s.name == "trajectory") {
      s.reason = std::to_string(frames) + " recorded frames per unit";
    } else if (s.name == "beam steering feedback") {
      s.included = false;
      s.reason = "semta process: each frame's steering is what was recorded (no feedback loop)";
    } else if (s.name == "error estimation") {
      s.included = truth;
      s.reason = truth ? "truth from the recordings' annotations" : "the recordings carry no truth annotations";
    } else if (s.name == "run.h5" || s.name == "run.h5 cubes" || s.name == "figures" || s.name == "sigmf recording") {
      s.included = false;
      s.reason = "semta process writes detections, tracks and metrics only";
    }
  }
  p.stages.insert(p.stages.begin(), PlanStage{"recorded beams", true,
                                              "SigMF recordings uploaded at the beamformer's output, one CPI at a time"});
  p.buffers.clear();
  for (auto& b : dsp::DeviceChain::buffers(chain_config(p, sim::derive_radar(scene))))
    p.buffers.push_back({std::move(b.name), std::move(b.stage), std::move(b.shape), b.bytes});
  return p;
}

}  // namespace semta::engine
