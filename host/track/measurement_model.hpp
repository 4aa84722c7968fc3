#pragma once
// The converted measurement: a (range, cone angle) measurement of one unit
// turned into a ground-plane position (x, y) with a covariance, so that the
// Kalman filter stays linear (z = H x, H = [I 0]).
//
// Geometry (sim/geometry.hpp): the monopulse measures the cone angle theta
// from broadside, sin(theta) = cos(el) sin(az). The target altitude is known
// (the scene's trajectory.alt), so with dz = alt - z_unit
//   ground range  g = sqrt(R^2 - dz^2)              (0 when R < |dz|)
//   azimuth       sin(az) = sin(theta) / cos(el) = R sin(theta) / g, clamped to [-1, 1]
//   offset        u = g cos(az) along the boresight, w = g sin(az) = R sin(theta) along the array axis
// and the position is the unit's plus u * boresight + w * array_axis. A line
// array cannot tell front from back: the target is taken to be in front of
// the unit (u >= 0), the half-plane its boresight looks into.
//
// Covariance: the linearised converted measurement, R_xy = J diag(var_R,
// var_theta) J^T with J the Jacobian of (x, y) in (R, theta) at the measured
// point (Lerro and Bar-Shalom 1993, "Tracking with debiased consistent
// converted measurements versus EKF", IEEE Trans. AES 29(3), the CMKF
// "linearized" covariance). It is not debiased: the bias of the conversion
// is about R var_theta / 2 along the boresight, and Lerro and Bar-Shalom's
// criterion for it to be negligible, R var_theta / sigma_R < 0.4, holds for
// the scene's geometry (R 4-14 km, sigma_theta ~ 1 deg, sigma_R of metres);
// a unit test measures it against a Monte Carlo of the nonlinear conversion.
//
// Radial velocity is not part of this conversion: it is the projection of
// the velocity on the line of sight, a nonlinear function of the whole
// state. The tracker uses it in a second, sequential EKF update after this
// linear position update (track/radial_velocity_updater.hpp,
// TrackerConfig::update, radar.update = "position_radial_velocity").
#include <Eigen/Core>

#include "measure/measurement.hpp"
#include "sim/geometry.hpp"
#include "track/state.hpp"

namespace semta::track {

struct ConvertedMeasurement {
  PositionMeasurement position;  // (x, y) global, m; covariance m^2; time_s
  double range_m = 0;            // as measured, for the coarse gate
  double range_var_m2 = 0;
  // The frame-to-frame correlated part of position.covariance, the range
  // glint var_g mapped along the line of sight: var_g j_R j_R^T, j_R the
  // range column of the Jacobian. A track weighs it by its glint factor
  // (track/glint_correlation.hpp; with_glint_factor).
  Eigen::Matrix2d glint_covariance = Eigen::Matrix2d::Zero();
  double range_glint_var_m2 = 0;
  int index = -1;                // index in the frame's measurement list
};

// The measurement as a track with glint factor g >= 1 weighs it: covariance
// R + (g - 1) R_glint, the white part once and the correlated part g times.
PositionMeasurement with_glint_factor(const ConvertedMeasurement& m, double glint_factor);

class ConvertedMeasurementModel {
 public:
  // target_altitude_m: the scene's trajectory.alt (m, global z).
  ConvertedMeasurementModel(const sim::RadarUnit& unit, double target_altitude_m);

  // Throws NumericalError for a non-finite range or angle or a variance that
  // is not finite and > 0 (corrupt input: the filter cannot weigh it).
  ConvertedMeasurement convert(const measure::Measurement& m, int index) const;

  // The position (x, y) for a range and cone angle, and its Jacobian
  // d(x, y) / d(R, theta).
  Eigen::Vector2d position(double range_m, double angle_rad) const;
  Eigen::Matrix2d jacobian(double range_m, double angle_rad, double range_var_m2, double angle_var_rad2) const;

  // H: the position part of the state [x, y, vx, vy].
  static Eigen::Matrix<double, kMeasurementSize, kStateSize> measurement_matrix();

  // From a ground position at the known altitude back to what the unit
  // measures: the slant range, its gradient d R / d(x, y), and the cone angle
  // from broadside (the convention of Measurement::angle_rad).
  double range_to(const Eigen::Vector2d& xy) const;
  Eigen::RowVector2d range_gradient(const Eigen::Vector2d& xy) const;
  double cone_angle_to(const Eigen::Vector2d& xy) const;

  const sim::RadarUnit& unit() const { return unit_; }
  double target_altitude_m() const { return altitude_m_; }

 private:
  Eigen::Vector3d target_point(const Eigen::Vector2d& xy) const;

  sim::RadarUnit unit_;
  double altitude_m_;
  double dz_m_;
  Eigen::Matrix2d to_global_;  // columns: boresight and array axis in (x, y)
};

}  // namespace semta::track
