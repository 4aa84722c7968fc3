#pragma once
// A whole run: every unit of the scene through every frame, on one OpenCL
// device, with the errors against truth computed at the end.
#include "cl/fft/fft_plan.hpp"
#include "dsp/device_chain.hpp"
#include "engine/run_setup.hpp"
#include "engine/run_types.hpp"
#include "metrics/multistatic_errors.hpp"
#include "metrics/tracking_metrics.hpp"
#include "metrics/unit_errors.hpp"
#include "multi/multistatic.hpp"

namespace semta::engine {

struct RunReport {
  RunResult result;
  std::vector<metrics::UnitErrors> errors;  // per unit
  // Multistatic fusion and tracking (plan.multistatic: more than one unit).
  std::optional<multi::MultistaticResult> multistatic;
  std::optional<metrics::MultistaticErrors> multistatic_errors;
  // GOSPA, OSPA and SIAP of each unit's confirmed tracks (per unit, in
  // unit order) and of the multistatic track, against every target.
  std::vector<metrics::TrackingMetrics> tracking;
  std::optional<metrics::TrackingMetrics> multistatic_tracking;
};

// The tracking metrics of a report whose units (and multistatic result,
// when it has one) are final: fills tracking and multistatic_tracking.
void add_tracking_metrics(RunReport& report);

// The multistatic fusion, tracking and errors of a run's units: a function
// of the units' results and the scene only (a campaign or a server can call
// it on results it holds). Throws ConfigError for an unknown [multi] fusion.
void add_multistatic(RunReport& report);

// After the units' frame loops (waveform or no-simulation): the truth
// trajectory and RCS tables when run.h5 or the figures read them, each
// unit's errors against truth, and the multistatic result.
void finish_report(RunReport& report, const RunSetup& setup);

// The device chain's configuration for a scene: the stages and buffers its
// plan says, on the given FFT backend.
dsp::ChainConfig chain_config(const RunSetup& setup, cl::fft::FftBackend fft);

// How many units of the scene run side by side (simulation.concurrent_units):
// one lane per unit, at most two per core (at least two lanes); 1 when off.
int concurrent_lanes(const RunSetup& setup);

// Throws InputError for an unusable device, precision or --fft, Interrupted
// when options.interrupted is set, NumericalError for a corrupt cube.
RunReport run_scene(const scenario::Scene& scene, const RunOptions& options);

}  // namespace semta::engine
