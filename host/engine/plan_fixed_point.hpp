#pragma once
// The fixed-point part of engine::Plan (ChainVariant::fixed_point): the integer
// stages, the float stages they replace (kept in the plan, marked left out
// with the reason), and the buffers FixedPointProcessor allocates in place of
// the float CFAR's.
#include "engine/plan.hpp"

namespace semta::engine {

void add_fixed_point_stages(Plan& plan, const scenario::Scene& scene, const sim::RadarParameters& radar);

}  // namespace semta::engine
