#include "cli/progress.hpp"

#include <cmath>
#include <cstdio>

#include "core/constants.hpp"

namespace semta::cli {

void ProgressPrinter::frame_done(const engine::FrameProgress& p) {
  if (readout_ && p.record && p.truth) {
    std::printf("unit %d frame %4d t %7.3f s %-6s %-10s steer %6.2f deg  truth R %8.1f m v %6.2f m/s az %6.2f deg snr %5.1f dB",
                p.unit, p.frame, p.sim_time_s, std::string(track::to_string(p.record->mode)).c_str(),
                std::string(engine::to_string(p.record->integration)).c_str(),
                rad_to_deg(p.record->steer_angle_rad), p.truth->range_m, p.truth->radial_velocity_mps,
                rad_to_deg(p.truth->angle_rad), p.truth->snr_db);
    if (p.best_measurement)
      std::printf(" | meas R %8.1f v %6.2f az %6.2f snr %5.1f (%d)", p.best_measurement->range_m,
                  p.best_measurement->radial_velocity_mps, rad_to_deg(p.best_measurement->angle_rad),
                  p.best_measurement->snr_db, p.record->measurements);
    else
      std::printf(" | no measurement");
    std::printf("\n");
  }
  if (!terminal_) return;
  const double now = watch_.seconds();
  const bool last = p.unit == p.units - 1 && p.frame == p.frames - 1;
  if (now - last_draw_ < 0.2 && !last) return;
  last_draw_ = now;
  const double done = (p.unit + (p.frame + 1.0) / p.frames) / p.units;
  const double eta = done > 0 ? now * (1 - done) / done : 0;
  const int width = 30, filled = static_cast<int>(std::round(done * width));
  std::string bar(static_cast<std::size_t>(filled), '=');
  bar.resize(static_cast<std::size_t>(width), ' ');
  std::fprintf(stderr, "\r[%s] %3.0f%%  unit %d/%d  sim %6.2f / %.2f s  ETA %5.0f s ", bar.c_str(), 100 * done,
               p.unit + 1, p.units, p.sim_time_s, p.simulation_time_s, eta);
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressPrinter::setup_step(const std::string& what) {
  if (!terminal_ || what == last_step_) return;
  last_step_ = what;
  std::fprintf(stderr, "semta: %s ...\n", what.c_str());
  std::fflush(stderr);
}

void ProgressPrinter::finish() {
  if (drawn_) {
    std::fprintf(stderr, "\n");
    drawn_ = false;
  }
}

}  // namespace semta::cli
