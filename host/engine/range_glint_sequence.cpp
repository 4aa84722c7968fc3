#include "engine/range_glint_sequence.hpp"

#include <cmath>

#include "sim/detection_simulator.hpp"

namespace semta::engine {

RangeGlintSequence::RangeGlintSequence(const sim::RadarUnit& unit, const sim::Trajectory& trajectory,
                                       double glint_var_m2, double target_extent_m, double wavelength_m,
                                       PhiloxKey key, int target)
    : unit_(unit),
      trajectory_(trajectory),
      sigma_m_(std::sqrt(std::max(glint_var_m2, 0.0))),
      correlation_(target_extent_m, wavelength_m),
      key_(key),
      block_(sim::DetectionSimulator::kRangeGlintBlock + static_cast<std::uint32_t>(target)) {}

double RangeGlintSequence::aspect_rate_rad_s(double time_s) const {
  const auto s = trajectory_.at(time_s);
  const Eigen::Vector3d r = s.position - unit_.position;
  const double range = r.norm();
  if (!(range > 0)) return 0.0;
  const Eigen::Vector3d los = r / range;
  return (s.velocity - s.velocity.dot(los) * los).norm() / range;
}

double RangeGlintSequence::next(int frame, double time_s) {
  const auto b = philox_draw(key_, block_, static_cast<std::uint32_t>(frame),
                             static_cast<std::uint32_t>(unit_.index), RngStream::kDetectionDraws);
  const double n = normal_pair(b[0], b[1])[0];
  if (!started_) {
    glint_m_ = sigma_m_ * n;  // the stationary distribution
  } else {
    // rho over this frame's interval at its aspect rate (0 for a point target: white).
    const double rho = correlation_.frame_correlation(aspect_rate_rad_s(time_s), time_s - last_time_s_);
    glint_m_ = rho * glint_m_ + std::sqrt(std::max(0.0, 1.0 - rho * rho)) * sigma_m_ * n;
  }
  started_ = true;
  last_time_s_ = time_s;
  return glint_m_;
}

}  // namespace semta::engine
