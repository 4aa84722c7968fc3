#pragma once
// The multistatic tracker a scene asks for: the units' own predictor and
// two-filter fuse (radar.sigma_v, radar.max_vel), [multi] fusion,
// radar.bi_multi, and radar.miss_max frames of coasting.
#include "multi/multistatic.hpp"
#include "scenario/scene.hpp"
#include "sim/radar_parameters.hpp"

namespace semta::multi {

// Throws ConfigError for an unknown [multi] fusion.
MultistaticTracker multistatic_tracker(const scenario::Scene& scene, const sim::RadarParameters& radar);

}  // namespace semta::multi
