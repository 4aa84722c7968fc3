#pragma once
// The fixed-point chain's overflow counters in metrics.json
// ("fixed_point_overflows": {stage: count}, per unit and in total) and the
// warning line the CLI prints when any stage overflowed.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "dsp/fixed_point_format.hpp"
#include "engine/run_types.hpp"

namespace semta::io {

nlohmann::json fixed_point_overflows_json(const dsp::SaturationCounts& counts);

// "warning: fixed point overflowed: adc 12, power 3 (saturate; metrics.json fixed_point_overflows)",
// or nothing when the run was not fixed point or nothing overflowed.
std::optional<std::string> fixed_point_warning(const engine::RunResult& result);

// "fixed point: overflows adc 0, range compression 0, ..." for the run summary (fixed-point runs only).
std::optional<std::string> fixed_point_summary(const engine::RunResult& result);

}  // namespace semta::io
