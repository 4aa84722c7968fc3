#pragma once
// Checks shared by the tracking tests: symmetry and positive
// (semi-)definiteness of a covariance, measured so that the answer does not
// depend on the covariance's scale.
#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>
#include <vector>

#include "measure/measurement.hpp"
#include "track/tracker_config.hpp"
#include "sim/geometry.hpp"

namespace semta::track::checks {

// max |P - P^T| / max |P|: 0 for an exactly symmetric matrix.
template <class M>
double asymmetry(const M& p) {
  const double scale = p.cwiseAbs().maxCoeff();
  if (scale == 0) return 0;
  return (p - p.transpose()).cwiseAbs().maxCoeff() / scale;
}

// The smallest eigenvalue of the correlation form C = D^-1/2 P D^-1/2
// (D = diag P). P >= 0 exactly when C >= 0 (a congruence keeps the signs of
// the eigenvalues, Sylvester's law of inertia), and C has a unit diagonal,
// so the eigen solver's absolute error (a few eps) is relative to 1 rather
// than to the largest variance: in the stiff case P ~ diag(0.04, 1e24) a
// solver on P itself errs by eps * 1e24 ~ 2e8 and cannot see the 0.04.
// A zero variance is allowed only with a zero row (P >= 0 needs
// |P_ij| <= sqrt(P_ii P_jj)); it is then left out; a negative variance
// returns it.
template <class M>
double min_correlation_eigenvalue(const M& p) {
  const int n = static_cast<int>(p.rows());
  Eigen::VectorXd d = p.diagonal();
  for (int i = 0; i < n; ++i) {
    if (d(i) < 0) return d(i);
    if (d(i) == 0 && p.row(i).cwiseAbs().maxCoeff() != 0) return -1;
  }
  std::vector<int> keep;
  for (int i = 0; i < n; ++i)
    if (d(i) > 0) keep.push_back(i);
  if (keep.empty()) return 0;
  const int k = static_cast<int>(keep.size());
  Eigen::MatrixXd c(k, k);
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) c(i, j) = p(keep[i], keep[j]) / std::sqrt(d(keep[i]) * d(keep[j]));
  c = 0.5 * (c + c.transpose()).eval();
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(c, Eigen::EigenvaluesOnly).eigenvalues().minCoeff();
}

// The measurement a unit makes of a point: the true range and cone angle
// (sim::line_of_sight) plus Gaussian noise of the stated sigmas, with those
// sigmas as the reported variances.
inline measure::Measurement measure(const sim::RadarUnit& unit, const Eigen::Vector3d& point, double sigma_range_m,
                                   double sigma_angle_rad, std::mt19937& rng, int frame, double time_s) {
  std::normal_distribution<double> n01;
  const sim::LineOfSight los = sim::line_of_sight(unit, point);
  measure::Measurement m;
  m.unit = unit.index;
  m.frame = frame;
  m.time_s = time_s;
  m.range_m = los.range_m + sigma_range_m * n01(rng);
  m.angle_rad = los.angle_rad + sigma_angle_rad * n01(rng);
  m.range_var_m2 = sigma_range_m * sigma_range_m;
  m.angle_var_rad2 = sigma_angle_rad * sigma_angle_rad;
  m.radial_velocity_var = 1.0;
  m.snr_db = 20;
  m.cells = 4;
  return m;
}

// A noise-free measurement with the given variances.
inline measure::Measurement exact_measurement(const sim::RadarUnit& unit, const Eigen::Vector3d& point,
                                             double range_var_m2, double angle_var_rad2, int frame, double time_s) {
  const sim::LineOfSight los = sim::line_of_sight(unit, point);
  measure::Measurement m;
  m.unit = unit.index;
  m.frame = frame;
  m.time_s = time_s;
  m.range_m = los.range_m;
  m.angle_rad = los.angle_rad;
  m.range_var_m2 = range_var_m2;
  m.angle_var_rad2 = angle_var_rad2;
  return m;
}

// The tracking tests' unit: 4 km west of the origin, looking east.
inline sim::RadarUnit unit_west(int index) {
  sim::RadarUnit u;
  u.index = index;
  u.position = {-4000, 0, 0};
  u.boresight_rad = 0;
  return u;
}

// A tracker of position only (the tests' synthetic measurements carry no
// Doppler) for a target at altitude_m: sigma_v 2, 100 m/s initiation, gate 4.
inline TrackerConfig position_tracker(double altitude_m, int confirm_hits, int miss_max) {
  TrackerConfig c;
  c.update = scenario::UpdateMethod::position;
  c.target_altitude_m = altitude_m;
  c.sigma_v = 2;
  c.max_vel_mps = 100;
  c.dist_thresh = 4;
  c.miss_max = miss_max;
  c.confirm_hits = confirm_hits;
  return c;
}

}  // namespace semta::track::checks
