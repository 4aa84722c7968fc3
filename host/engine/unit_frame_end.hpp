#pragma once
// What a unit does after its last tracker step of a frame, and after its
// last frame, the same in the waveform run (unit_runner.cpp) and the
// no-simulation run (no_simulation_run.cpp): the progress line of the frame,
// and the unit's tracks taken from its tracker.
#include <cstddef>

#include "engine/run_setup.hpp"
#include "engine/run_types.hpp"
#include "track/track_manager.hpp"

namespace semta::engine {

// Tells `sink` (if any) the frame just appended to result.frames: its record,
// truth, the frame's measurement nearest to truth in range (the frame's
// measurements start at `first_measurement`) and the primary track.
void report_frame_progress(ProgressSink* sink, const RunSetup& setup, int frame, int frames, double t_meas,
                           const UnitResult& result, std::size_t first_measurement, const track::TrackManager& tracker);

// The tracker's forward history, and its bidirectional pass where the plan
// asks for one (bi_single), into the result; timed as tracking.
void take_tracks(UnitResult& result, const RunSetup& setup, const track::TrackManager& tracker);

}  // namespace semta::engine
