#pragma once
// The no-simulation part of engine::Plan (ChainVariant::no_simulation): every
// signal-level stage is kept in the plan, marked left out with the reason,
// the detection simulator is added, and no device buffer is listed (so none
// is allocated, and no OpenCL context or program is made).
#include "engine/plan.hpp"

namespace semta::engine {

// Throws ConfigError when fixed_point is asked for too (its stages are the
// ones left out).
void apply_no_simulation(Plan& plan, const scenario::Scene& scene, const sim::RadarParameters& radar);

}  // namespace semta::engine
