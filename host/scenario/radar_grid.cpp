#include "scenario/radar_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/constants.hpp"

namespace semta::scenario {

double frame_count(double simulation_time_s, double frame_s) {
  return std::max(1.0, std::floor(simulation_time_s / frame_s + 1e-9));
}

// Sample counts as int, saturated: a scene asking for more than INT_MAX
// samples (prf = 1e-5 at 20 MHz: 2e12) is refused by validation with its
// numbers, and the cast of an out-of-range double would be undefined
// (found by tests/fuzz/scene_fuzzer; the reproducer is in its corpus).
static int saturated_int(double v) {
  if (!(v < static_cast<double>(std::numeric_limits<int>::max()))) return std::numeric_limits<int>::max();
  if (v < static_cast<double>(std::numeric_limits<int>::min())) return std::numeric_limits<int>::min();
  return static_cast<int>(v);
}

RadarGrid radar_grid(const Scene& scene) {
  const auto& r = scene.radar;
  RadarGrid g;
  g.lambda_m = kSpeedOfLight / r.f_c;
  g.element_spacing_m = r.element_spacing > 0 ? r.element_spacing : g.lambda_m / 2;
  // 1e-9: an f_s/prf or t_p f_s that is an integer up to rounding counts as that integer.
  g.samples_per_pri = saturated_int(std::floor(r.f_s / r.prf + 1e-9));
  g.pulse_samples = saturated_int(std::ceil(r.t_p * r.f_s - 1e-9));
  g.range_bin_m = kSpeedOfLight / (2 * r.f_s);
  g.velocity_bin_mps = g.lambda_m * r.prf / (2 * r.n_p);
  g.cpi_s = r.n_p / r.prf;
  g.range_resolution_m = kSpeedOfLight / (2.0 * r.bw);
  g.velocity_resolution_mps = g.lambda_m / (2.0 * g.cpi_s);
  g.sine_resolution = r.n_ant >= 2 ? g.lambda_m / (r.n_ant * g.element_spacing_m) : 0.0;
  g.unambiguous_range_m = kSpeedOfLight / (2 * r.prf);
  g.window_end_m = (g.samples_per_pri - 1) * kSpeedOfLight / (2 * r.f_s);
  g.unambiguous_velocity_mps = g.lambda_m * r.prf / 4;
  g.frame_s = scene.simulation.frame_time > 0 ? scene.simulation.frame_time : r.cpi_per_frame * g.cpi_s;
  g.frames = frame_count(scene.multi.simulation_time, g.frame_s);
  return g;
}

}  // namespace semta::scenario
