#pragma once
// The units of a run side by side (simulation.concurrent_units): the units
// are independent until fusion, so each lane (a thread with a device chain
// on a command queue of its own) takes the next unit not yet taken and runs
// its whole frame loop. A unit's numbers depend only on the unit (its Philox
// counters, its own closed loop), never on the lane or the order, so the
// results are those of the units one after another; they come back in unit
// order and unit_finished is called in unit order once all have finished.
// The first unit to fail stops the others (at their next frame) and its
// error is rethrown; an interrupt stops them all.
#include <functional>
#include <vector>

#include "dsp/device_chain.hpp"
#include "engine/run_types.hpp"
#include "sim/geometry.hpp"

namespace semta::engine {

using UnitJob = std::function<UnitResult(dsp::DeviceChain&, const sim::RadarUnit&, const RunOptions&)>;

std::vector<UnitResult> run_units_concurrently(const std::vector<sim::RadarUnit>& units,
                                               const std::vector<dsp::DeviceChain*>& chains,
                                               const RunOptions& options, const UnitJob& run_unit);

}  // namespace semta::engine
