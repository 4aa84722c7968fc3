#include "engine/unit_frame_end.hpp"

#include <cmath>

#include "core/timing.hpp"

namespace semta::engine {
namespace {

const measure::Measurement* nearest(const std::vector<measure::Measurement>& ms, std::size_t from, const sim::TruthRow& t) {
  const measure::Measurement* best = nullptr;
  double best_d = 0;
  for (std::size_t i = from; i < ms.size(); ++i) {
    const double d = std::abs(ms[i].range_m - t.range_m);
    if (!best || d < best_d) {
      best = &ms[i];
      best_d = d;
    }
  }
  return best;
}

}  // namespace

void report_frame_progress(ProgressSink* sink, const RunSetup& setup, int frame, int frames, double t_meas,
                           const UnitResult& result, std::size_t first_measurement, const track::TrackManager& tracker) {
  if (!sink) return;
  FrameProgress p;
  p.unit = result.unit.index;
  p.units = static_cast<int>(setup.units.size());
  p.frame = frame;
  p.frames = frames;
  p.sim_time_s = t_meas;
  p.simulation_time_s = setup.scene.multi.simulation_time;
  p.record = &result.frames.back();
  p.truth = &result.truth.back();
  p.best_measurement = nearest(result.measurements, first_measurement, result.truth.back());
  const auto* primary = tracker.primary_track();
  p.track = primary && !tracker.history().empty() ? &tracker.history().back() : nullptr;
  sink->frame_done(p);
}

void take_tracks(UnitResult& result, const RunSetup& setup, const track::TrackManager& tracker) {
  ScopedStage s(result.host_seconds, "tracking (host)");
  result.tracks = tracker.history();
  if (setup.plan.bidirectional_single) result.smoothed = tracker.smoothed_history();
}

}  // namespace semta::engine
