#include "engine/plan_no_simulation.hpp"

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "core/embedded_files.hpp"
#include "core/errors.hpp"
#include "engine/truth_span.hpp"
#include "sim/curve_validity.hpp"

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

// detection.csv's text and its name for messages: simulation.curves/detection.csv or the built-in
// one; nullopt when it cannot be read (the curves' loader says why when the run reads them).
std::optional<std::pair<std::string, std::string>> detection_curve_text(const scenario::Scene& scene) {
  if (scene.simulation.curves.empty()) {
    const auto text = semta::embedded::find("scenarios/curves/detection.csv");
    if (!text) return std::nullopt;
    return std::pair{std::string(*text), std::string("scenarios/curves/detection.csv")};
  }
  const auto file = std::filesystem::path(scene.simulation.curves) / "detection.csv";
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return std::pair{text.str(), file.string()};
}

// The scene's truth SNR and unit range against the curves' validity range
// (sim/curve_validity.hpp): the first unit outside it, in one line, or "".
std::string outside_validity(const scenario::Scene& scene, const sim::RadarParameters& radar, std::string& checked) {
  const auto curve = detection_curve_text(scene);
  if (!curve) return "";
  const auto validity = sim::CurveValidity::parse(curve->first, curve->second);
  if (!validity) {
    checked = "; " + curve->second + " has no validity lines: truth SNR and range not checked";
    return "";
  }
  const std::string fix = "; set simulation.outside_curves = \"allow\" to run anyway";
  for (const auto& span : truth_spans(scene, radar)) {
    const std::string who = "no_simulation: unit " + std::to_string(span.unit) + "'s truth ";
    if (!validity->snr_db.contains(span.snr_db))
      return who + "SNR " + sim::interval_text(span.snr_db) + " dB is outside the curves' validity " +
             sim::interval_text(validity->snr_db) + " dB (" + curve->second + ")" + fix;
    if (!validity->range_m.contains(span.range_m))
      return who + "range " + sim::interval_text(span.range_m, 0) + " m is outside the curves' validity " +
             sim::interval_text(validity->range_m, 0) + " m (" + curve->second + ")" + fix;
  }
  checked = "; truth SNR and range of every unit within the curves' validity " + sim::interval_text(validity->snr_db) +
            " dB, " + sim::interval_text(validity->range_m, 0) + " m";
  return "";
}

}  // namespace

void apply_no_simulation(Plan& p, const scenario::Scene& scene, const sim::RadarParameters& radar) {
  if (p.chain != ChainVariant::no_simulation) return;
  // Before the first frame: a scene outside what the calibration covered
  // (refuse: exit 2; warn: `semta run` prints the line; allow: semta plan lists it).
  std::string checked;
  if (const std::string outside = outside_validity(scene, radar, checked); !outside.empty()) {
    if (scene.simulation.outside_curves == scenario::OutsideCurves::refuse) throw ConfigError(outside);
    const std::string line = outside.substr(0, outside.find("; set")) + " (outside_curves = " +
                             std::string(scenario::to_string(scene.simulation.outside_curves)) + ")";
    checked = "; " + line;
    p.warnings.push_back(line);
    if (scene.simulation.outside_curves == scenario::OutsideCurves::warn) p.outside_curves_warning = line;
  }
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
                          std::to_string(radar.n_p) + " pulses)" + checked});
  p.stages.push_back({"opencl context", false, "no_simulation = true: nothing runs on a device"});
}

}  // namespace semta::engine
