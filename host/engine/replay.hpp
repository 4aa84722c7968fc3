#pragma once
// `semta process`: recorded beams through the same chain as a run, from
// range processing on (DeviceChain::upload_beams + process_beams), then
// clustering, estimation, tracking and, for several units, fusion. The
// steering and integration of each frame are what was recorded: there is no
// feedback loop (make_recorded_plan says so).
#include <vector>

#include "engine/recording.hpp"
#include "engine/run.hpp"

namespace semta::engine {

struct ReplayOptions {
  std::string device;              // --device
  std::optional<std::string> fft;  // --fft; default: the recording's backend
  const std::atomic<bool>* interrupted = nullptr;
};

// units: one per recording, all of `scene`. Errors against truth when every
// frame of every unit carries truth.
RunReport replay(const scenario::Scene& scene, std::span<RecordedUnit* const> units, const ReplayOptions& options);

}  // namespace semta::engine
