#pragma once
// Amplitude monopulse (the seed's Detection.m: "an estimation of the target's
// angle-of-arrival is computed by taking a power-weighted average of the
// amplitude monopulse value in each bin of detection").
//
// Per cell the monopulse value is Re(delta / sum) = cross / power
// (core/cube_layout.hpp). Its power-weighted average over a cluster's cells,
// sum(power * cross / power) / sum(power), is sum(cross) / sum(power) over the
// cells where the value is defined. The angle follows in sine space, where a
// uniform linear array's difference pattern is linear near the beam axis:
//   sin(angle) = u_0 + mono_coeff * ratio,  u_0 = sin(steer) for ideal phase shifters
// (sim::UniformLinearArray::monopulse_axis_sin for quantised ones),
// mono_coeff being the seed's empirically calibrated monopulse slope.
#include <cmath>
#include <limits>

#include "dsp/detected_cell.hpp"

namespace semta::measure {

// The monopulse value of a cell is defined only where the sum channel rises
// above its local noise estimate: power > noise, power a normal fp32 number
// (the cubes are fp32 by default, so anything below FLT_MIN is an underflow,
// never a measured power: it covers zero and denormal sums), and both powers
// finite.
inline bool monopulse_defined(const dsp::DetectedCell& c) {
  return std::isfinite(c.power) && std::isfinite(c.cross) && c.power >= std::numeric_limits<float>::min() &&
         c.power > c.noise;
}

// The angle (rad) of a monopulse ratio about the beams' axis u_0 (sine); the sine is clamped to [-1, 1] so
// that a ratio beyond the linear region still maps to a real angle.
// Returns NaN only for non-finite arguments; callers check.
inline double monopulse_angle_about(double axis_sin, double mono_coeff, double ratio) {
  const double u = axis_sin + mono_coeff * ratio;
  if (!std::isfinite(u)) return std::numeric_limits<double>::quiet_NaN();
  return std::asin(u < -1.0 ? -1.0 : (u > 1.0 ? 1.0 : u));
}

// About the commanded steering, u_0 = sin(steer): ideal phase shifters.
inline double monopulse_angle(double steer_angle_rad, double mono_coeff, double ratio) {
  return monopulse_angle_about(std::sin(steer_angle_rad), mono_coeff, ratio);
}

}  // namespace semta::measure
