#include "sim/frame_clock.hpp"

#include <algorithm>
#include <cmath>

#include "scenario/radar_grid.hpp"

namespace semta::sim {

FrameClock::FrameClock(const RadarParameters& radar, double simulation_time_s, double timing_jitter_s, PhiloxKey key)
    : frame_s_(radar.frame_s),
      cpi_s_(radar.cpi_s),
      pri_(radar.pri),
      jitter_s_(timing_jitter_s),
      cpi_per_frame_(radar.cpi_per_frame),
      frames_(static_cast<int>(scenario::frame_count(simulation_time_s, radar.frame_s))),
      key_(key) {}

double FrameClock::frame_start(int unit, int frame) const {
  double jitter = 0;
  if (jitter_s_ > 0) {
    auto r = philox_draw(key_, static_cast<std::uint32_t>(frame), 0, static_cast<std::uint32_t>(unit),
                         RngStream::kTimingJitter);
    jitter = (2 * uniform_open01(r[0]) - 1) * jitter_s_;
  }
  return frame * frame_s_ + jitter;
}

double FrameClock::measurement_time(int unit, int frame, bool incoherent) const {
  const double start = frame_start(unit, frame);
  if (incoherent) return start + 0.5 * cpi_per_frame_ * cpi_s_;
  return start + (cpi_per_frame_ - 0.5) * cpi_s_;
}

}  // namespace semta::sim
