#pragma once
// A run with [simulation] no_simulation = true (the seed's
// FullSystem_NoSimulation / Main_NoSimulation): the frame loop of
// UnitRunner with the signal level replaced by sim::DetectionSimulator, and
// everything after it (tracking, beam steering and mode, fusion, errors,
// outputs) as in a waveform-level run. No OpenCL context, program or buffer
// is created.
#include "engine/run.hpp"
#include "sim/detection_curves.hpp"

namespace semta::engine {

// The curves a no-simulation run of `scene` reads (simulation.curves, or the
// built-in ones), checked against the scene's radar. Throws InputError /
// ConfigError naming the file and line (DetectionCurves::load).
sim::DetectionCurves no_simulation_curves(const scenario::Scene& scene);

// Throws what no_simulation_curves throws, Interrupted when asked.
RunReport run_no_simulation(const scenario::Scene& scene, const RunOptions& options);

}  // namespace semta::engine
