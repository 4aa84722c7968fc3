#pragma once
// A whole run: every unit of the scene through every frame, on one OpenCL
// device, with the errors against truth computed at the end.
#include "cl/fft/fft_plan.hpp"
#include "dsp/device_chain.hpp"
#include "engine/run_setup.hpp"
#include "engine/run_types.hpp"
#include "metrics/unit_errors.hpp"

namespace semta::engine {

struct RunReport {
  RunResult result;
  std::vector<metrics::UnitErrors> errors;  // per unit
};

// The device chain's configuration for a scene: the stages and buffers its
// plan says, on the given FFT backend.
dsp::ChainConfig chain_config(const RunSetup& setup, cl::fft::FftBackend fft);

// Throws InputError for an unusable device, precision or --fft, Interrupted
// when options.interrupted is set, NumericalError for a corrupt cube.
RunReport run_scene(const scenario::Scene& scene, const RunOptions& options);

}  // namespace semta::engine
