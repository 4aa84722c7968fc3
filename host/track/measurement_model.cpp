#include "track/measurement_model.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/constants.hpp"
#include "core/errors.hpp"

namespace semta::track {

namespace {

bool positive_finite(double v) { return std::isfinite(v) && v > 0; }

}  // namespace

ConvertedMeasurementModel::ConvertedMeasurementModel(const sim::RadarUnit& unit, double target_altitude_m)
    : unit_(unit), altitude_m_(target_altitude_m), dz_m_(target_altitude_m - unit.position.z()) {
  if (!std::isfinite(target_altitude_m))
    throw ConfigError("track: target altitude must be finite, got " + std::to_string(target_altitude_m));
  const Eigen::Vector3d b = unit.boresight();
  const Eigen::Vector3d a = unit.array_axis();
  to_global_ << b.x(), a.x(), b.y(), a.y();
}

Eigen::Vector2d ConvertedMeasurementModel::position(double range_m, double angle_rad) const {
  const double g2 = std::max(range_m * range_m - dz_m_ * dz_m_, 0.0);
  const double g = std::sqrt(g2);
  // w = g sin(az) = R sin(theta); |sin(az)| <= 1 bounds it by g.
  const double w = std::clamp(range_m * std::sin(angle_rad), -g, g);
  // (g - |w|)(g + |w|) rather than g^2 - w^2: no cancellation where the
  // clamp makes |w| = g.
  const double u = std::sqrt(std::max((g - std::abs(w)) * (g + std::abs(w)), 0.0));
  return unit_.position.head<2>() + to_global_ * Eigen::Vector2d(u, w);
}

Eigen::Matrix2d ConvertedMeasurementModel::jacobian(double range_m, double angle_rad, double range_var_m2,
                                                    double angle_var_rad2) const {
  const double r = range_m;
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  // u = sqrt(R^2 cos^2(theta) - dz^2) has an infinite slope where the cone
  // grazes the altitude plane (u -> 0). u^2 is smooth; its first-order
  // spread is sigma(u^2), and below u = sqrt(sigma(u^2)) the linearisation
  // of the square root no longer describes the spread, so the derivatives
  // are taken at that u instead (a floor only near end-fire geometry).
  const double u2 = r * r * c * c - dz_m_ * dz_m_;
  const double du2_dr = 2.0 * r * c * c;
  const double du2_dth = -2.0 * r * r * s * c;
  const double var_u2 = du2_dr * du2_dr * range_var_m2 + du2_dth * du2_dth * angle_var_rad2;
  const double u_eff = std::max(std::sqrt(std::max(u2, 0.0)), std::sqrt(std::sqrt(var_u2)));
  Eigen::Matrix2d local;
  local << 0.5 * du2_dr / u_eff, 0.5 * du2_dth / u_eff,  // du/dR, du/dtheta
      s, r * c;                                          // dw/dR, dw/dtheta
  return to_global_ * local;
}

ConvertedMeasurement ConvertedMeasurementModel::convert(const measure::Measurement& m, int index) const {
  if (!positive_finite(m.range_m)) throw NumericalError("track: measurement range must be finite and > 0");
  if (!std::isfinite(m.angle_rad) || std::abs(m.angle_rad) >= 0.5 * kPi)
    throw NumericalError("track: measurement angle must be finite and within (-90, 90) deg");
  if (!positive_finite(m.range_var_m2) || !positive_finite(m.angle_var_rad2))
    throw NumericalError("track: measurement range and angle variances must be finite and > 0");
  if (!std::isfinite(m.time_s)) throw NumericalError("track: measurement time is not finite");
  ConvertedMeasurement c;
  c.index = index;
  c.range_m = m.range_m;
  c.range_var_m2 = m.range_var_m2;
  c.position.time_s = m.time_s;
  c.position.value = position(m.range_m, m.angle_rad);
  const Eigen::Matrix2d j = jacobian(m.range_m, m.angle_rad, m.range_var_m2, m.angle_var_rad2);
  const Eigen::Vector2d variances(m.range_var_m2, m.angle_var_rad2);
  c.position.covariance.noalias() = j * variances.asDiagonal() * j.transpose();
  c.position.covariance = 0.5 * (c.position.covariance + c.position.covariance.transpose()).eval();
  if (std::isfinite(m.range_glint_var_m2) && m.range_glint_var_m2 > 0) {
    c.range_glint_var_m2 = std::min(m.range_glint_var_m2, m.range_var_m2);
    const Eigen::Vector2d j_range = j.col(0);
    c.glint_covariance.noalias() = c.range_glint_var_m2 * j_range * j_range.transpose();
  }
  return c;
}

PositionMeasurement with_glint_factor(const ConvertedMeasurement& m, double glint_factor) {
  PositionMeasurement p = m.position;
  if (glint_factor > 1.0) p.covariance += (glint_factor - 1.0) * m.glint_covariance;
  return p;
}

Eigen::Matrix<double, kMeasurementSize, kStateSize> ConvertedMeasurementModel::measurement_matrix() {
  Eigen::Matrix<double, kMeasurementSize, kStateSize> h = Eigen::Matrix<double, kMeasurementSize, kStateSize>::Zero();
  h(0, 0) = 1.0;
  h(1, 1) = 1.0;
  return h;
}

Eigen::Vector3d ConvertedMeasurementModel::target_point(const Eigen::Vector2d& xy) const {
  return {xy.x(), xy.y(), altitude_m_};
}

double ConvertedMeasurementModel::range_to(const Eigen::Vector2d& xy) const {
  return (target_point(xy) - unit_.position).norm();
}

Eigen::RowVector2d ConvertedMeasurementModel::range_gradient(const Eigen::Vector2d& xy) const {
  const Eigen::Vector3d d = target_point(xy) - unit_.position;
  const double r = d.norm();
  if (r <= 0) return Eigen::RowVector2d::Zero();
  return Eigen::RowVector2d(d.x() / r, d.y() / r);
}

double ConvertedMeasurementModel::cone_angle_to(const Eigen::Vector2d& xy) const {
  return sim::line_of_sight(unit_, target_point(xy)).angle_rad;
}

}  // namespace semta::track
