#include "engine/plan_no_simulation.hpp"

#include "core/errors.hpp"

namespace semta::engine {
namespace {

// The stages of the waveform-level chain, each with what the detection
// simulator puts in its place.
struct LeftOut {
  const char* stage;
  const char* instead;
};
constexpr LeftOut kSignalLevel[] = {
    {"echo synthesis", "no echo: the target's RCS at the frame's aspect and the beam's loss enter the effective SNR"},
    {"receiver noise", "no samples: noise enters through the calibrated detection probability and variances"},
    {"beamforming", "no channels: the sum/difference beams enter as the two-way beam loss at the steering offset"},
    {"range processing", "no range cube: ranges are drawn on the range axis (SimulateAxes)"},
    {"doppler processing", "no Doppler cube: radial velocities are drawn on the Doppler axis (SimulateAxes)"},
    {"monopulse", "no difference channel: angles drawn with the calibrated angle variance"},
    {"cfar", "no detector: detection with the calibrated probability, false measurements at the calibrated rate"},
    {"threshold detector", "no detector"},
    {"binary m-of-n integration", "search frames use the calibrated M-of-N detection curve"},
    {"incoherent integration", "track frames use the calibrated incoherent detection curve"},
    {"clustering", "no cells: one measurement per detection"},
    {"estimation", "no centroid: errors drawn from the calibrated variances plus the range offset curve, the range "
                   "glint as the frame-correlated sequence the tracker models"},
    {"run.h5 cubes", "no cubes exist"},
};

}  // namespace

void apply_no_simulation(Plan& p, const scenario::Scene& scene, const sim::RadarParameters& radar) {
  if (p.chain != ChainVariant::no_simulation) return;
  for (auto& s : p.stages)
    for (const auto& l : kSignalLevel)
      if (s.name == l.stage) {
        const bool was = s.included;
        s.included = false;
        s.reason = "no_simulation = true: " + std::string(l.instead) + (was ? " (waveform level: " + s.reason + ")" : "");
      }
  if (p.fast_simulation)
    for (auto& s : p.stages)
      if (s.name == "fast simulation") {
        s.included = false;
        s.reason = "no_simulation = true: no frame has a signal level to skip";
      }
  p.fast_simulation = false;
  p.skipped_frames = 0;
  p.per_element_synthesis = false;
  p.cfar = false;
  p.binary_integration = false;
  p.incoherent_integration = false;
  p.h5_cubes = false;
  p.element_cube = false;
  p.buffers.clear();
  p.stages.push_back({"detection simulator", true,
                      "no_simulation = true: per frame and unit, Pd(effective SNR) of the search / track curve, "
                      "errors from the measured variances (the range glint correlated over frames, "
                      "tau = lambda / (2 dim omega)), false measurements at the calibrated rate, from " +
                          (scene.simulation.curves.empty() ? std::string("the built-in scenarios/curves")
                                                           : "simulation.curves = \"" + scene.simulation.curves + "\"") +
                          " (made for this radar: " + std::to_string(radar.n_ant) + " elements, " +
                          std::to_string(radar.n_p) + " pulses)"});
  p.stages.push_back({"opencl context", false, "no_simulation = true: nothing runs on a device"});
}

}  // namespace semta::engine
