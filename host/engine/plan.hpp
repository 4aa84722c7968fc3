#pragma once
// engine::Plan: which stages a scene needs, each with the reason it is in or
// out (the key and value that decided it), and the device buffers the stages
// that run need. It is the single place that decides what runs and what is
// allocated: the device chain allocates exactly plan.buffers, and stages the
// plan leaves out are never called. Every switch below engine/ is a typed
// field of the plan (or of the dsp::ChainConfig built from it): nothing there
// reads the scene to decide what runs.
#include "core/philox.hpp"
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cl/fft/fft_plan.hpp"
#include "dsp/fixed_point_format.hpp"
#include "dsp/processing_setup.hpp"
#include "scenario/scene.hpp"
#include "sim/radar_parameters.hpp"

namespace semta::dsp {
struct ChainConfig;
}

namespace semta::engine {

struct PlanStage {
  std::string name;
  bool included = false;
  std::string reason;
};

struct PlanBuffer {
  std::string name;   // the DeviceBuffer label
  std::string stage;  // the stage that owns it
  std::string shape;  // e.g. "2 x 64 x 2240 complex"
  std::size_t bytes = 0;
};

// What computes each frame's signal level: the one switch between the
// chains, derived once from [simulation] (chain_variant) or set by
// make_recorded_plan. Double precision is an option of the float chain
// (Plan::precision), not a chain of its own.
enum class ChainVariant {
  float_chain,      // waveform level: synthesis, beamforming and the float kernels
  fixed_point,      // the float synthesis, then the bit-true integer range/Doppler/power/CFAR kernels
  recorded_replay,  // semta process: SigMF beams uploaded at the beamformer's output
  no_simulation,    // detections drawn from the calibrated curves; no device
};
std::string_view to_string(ChainVariant chain);

// The variant a scene asks for (simulation.fixed_point, simulation.no_simulation):
// the only place below the scenario module that reads those two keys.
ChainVariant chain_variant(const scenario::SimulationSetup& simulation);

struct Plan {
  // Decisions, read by the engine.
  ChainVariant chain = ChainVariant::float_chain;
  // The integer stages' formats: set on the fixed-point chain, and on the
  // replay of a recording made by it (its samples are the ADC's codes).
  std::optional<dsp::FixedPointConfig> fixed_point;
  dsp::ProcessingSetup processing;     // windows and detector settings of the device chain ([radar])
  bool rcs_ensemble = false;           // rcs_model = model
  bool specular = false;               // ... and specular_on
  int scatterers = 0;                  // point scatterers synthesised per pulse (ensemble + specular, or 1)
  bool per_element_synthesis = false;  // else factorised narrowband (one synthesis x steering vector)
  bool monopulse = false;              // difference channel (n_ant >= 2)
  bool sparse_difference = false;      // ... at the declared cells only (difference_beam = sparse, float arithmetic)
  int unit_lanes = 1;                  // units processed side by side (simulation.concurrent_units)
  bool cfar = false;                   // else fixed threshold
  bool binary_integration = false;     // M-of-N with range-migration compensation (search frames)
  bool incoherent_integration = false; // incoherent sum + CFAR (track frames)
  bool steering_feedback = false;      // the tracker steers the beam (steering = tracker)
  bool tracking = true;
  bool bidirectional_single = false;   // bi_single
  bool error_estimation = true;        // truth exists in every simulated mode
  bool fast_simulation = false;
  int frames = 0;                      // per unit
  int skipped_frames = 0;              // all units, frames below min_SNR under fast_simulation
  bool write_h5 = false;               // save_mat
  bool h5_cubes = false;               // save_mat and not reduce_mat
  bool element_cube = false;           // materialise the per-element receive cube (run.h5 only)
  bool figures = false;                // save_figs
  bool tracks_csv = false;             // save_track_single
  scenario::Precision precision = scenario::Precision::single;  // [simulation] precision of the kernels
  bool multistatic = false;            // num_receivers > 1: fusion and the multistatic tracker
  bool bidirectional_multi = false;    // ... and bi_multi
  bool tracks_multi_csv = false;       // ... and save_track
  bool sigmf = false;                  // save_sigmf: each unit's beams as a SigMF recording

  std::vector<PlanStage> stages;
  // no_simulation with outside_curves = warn: the scene leaves the curves' validity range (one line; "" inside).
  std::string outside_curves_warning;
  std::vector<std::string> warnings;  // settings that run but are probably wrong (semta plan prints them)
  std::vector<PlanBuffer> buffers;

  std::size_t device_bytes() const;
  const PlanBuffer* buffer(const std::string& name) const;
  const PlanStage* stage(const std::string& name) const;
  bool includes(const std::string& stage_name) const;
  bool recorded() const { return chain == ChainVariant::recorded_replay; }
  bool no_simulation() const { return chain == ChainVariant::no_simulation; }
};

Plan make_plan(const scenario::Scene& scene);

// The [radar] keys the device chain's processing stages read, in its terms.
dsp::ProcessingSetup processing_setup(const scenario::RadarSetup& radar);
// The [fixed_point] table as the integer stages' formats.
dsp::FixedPointConfig fixed_point_config(const scenario::FixedPointSetup& setup);

// The device chain's configuration for the plan's decisions (the FFT
// backend left at its default; the run sets it). make_plan lists the
// buffers of this configuration, the run builds its chain from it.
dsp::ChainConfig chain_config(const Plan& plan, const sim::RadarParameters& radar);
// The FFT layouts of that chain (one channel when the difference beam is sparse): what backend choice measures.
std::vector<cl::fft::FftLayout> chain_fft_layouts(const Plan& plan, const sim::RadarParameters& radar);

// The Philox key of a run: (seed, trial). Trial t of a campaign draws the same
// target and noise at every point (common random numbers), and trial 0 is a
// plain run.
inline PhiloxKey philox_key(const scenario::SimulationSetup& s) {
  return {static_cast<std::uint32_t>(s.seed), static_cast<std::uint32_t>(s.trial)};
}

// The plan of `semta process`: the scene's, with the stages before the
// recorded beams (synthesis, noise, beamforming) and the steering feedback
// left out, since the steering is what was recorded; `frames` per unit and
// whether the recordings carry truth come from them.
Plan make_recorded_plan(const scenario::Scene& scene, int frames, bool truth);

// Bytes of one unit's recording under save_sigmf (the plan prints it).
std::size_t recording_bytes(const sim::RadarParameters& radar, const scenario::Scene& scene, int frames);

// The text `semta plan` prints.
std::string describe_plan(const Plan& plan, const scenario::Scene& scene);

}  // namespace semta::engine
