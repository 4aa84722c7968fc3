#pragma once
// The truth SNR and range a scene produces, per unit over its frames and
// targets (truth.csv's snr_db and range_m: the radar equation of one CPI at
// the average RCS, beam on target), computed from the geometry alone before
// the first frame: what a no-simulation run compares with the curves'
// validity range.
#include <vector>

#include "scenario/scene.hpp"
#include "sim/curve_validity.hpp"
#include "sim/radar_parameters.hpp"

namespace semta::engine {

struct UnitTruthSpan {
  int unit = 0;
  sim::Interval snr_db, range_m;
};

// One entry per unit, in unit order. Each frame is evaluated at both of its
// measurement times (search and track integration), so the span holds
// whichever mode the tracker picks.
std::vector<UnitTruthSpan> truth_spans(const scenario::Scene& scene, const sim::RadarParameters& radar);

}  // namespace semta::engine
