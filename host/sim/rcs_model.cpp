#include "sim/rcs_model.hpp"

#include <algorithm>
#include <cmath>

#include "core/constants.hpp"

namespace semta::sim {

TargetRcsModel::TargetRcsModel(const scenario::RcsSetup& s, PhiloxKey key, int target)
    : average_(db_to_power(s.ave_rcs_dbsm)) {
  if (s.rcs_model == scenario::RcsModelType::constant) {
    scatterers_.push_back({Eigen::Vector3d::Zero(), std::sqrt(average_)});
    return;
  }
  const double amplitude = s.n_sc > 0 ? std::sqrt(average_ / s.n_sc) : 0.0;
  for (int i = 0; i < s.n_sc; ++i) {
    const auto r = philox_draw(key, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(target), 0,
                               RngStream::kScattererLayout);
    BodyScatterer b;
    b.offset = {(uniform_open01(r[0]) - 0.5) * s.dim, (uniform_open01(r[1]) - 0.5) * s.dim, 0.0};
    b.amplitude = amplitude;
    scatterers_.push_back(b);
  }
  specular_ = s.specular_on;
  if (specular_) {
    peak_ = db_to_power(s.peak_rcs_dbsm);
    const double ta = deg_to_rad(s.theta_ave_deg), tz = deg_to_rad(s.theta_zero_deg);
    const double l_ave = std::log(peak_ / average_);  // > 0: peak > ave (validated)
    const double l_zero = std::log(peak_);            // > l_ave: ave > 1 m^2 (validated)
    shape_ = std::log(l_zero / l_ave) / std::log(tz / ta);
    theta0_ = ta / std::pow(l_ave, 1.0 / shape_);
  }
}

double TargetRcsModel::specular_rcs(double off) const {
  if (!specular_) return 0.0;
  return peak_ * std::exp(-std::pow(std::abs(off) / theta0_, shape_));
}

Eigen::Matrix3d TargetRcsModel::body_to_world(const Eigen::Vector3d& v) {
  const double vh = std::hypot(v.x(), v.y());
  const double heading = vh > 1e-9 ? std::atan2(v.y(), v.x()) : kPi / 2;
  Eigen::Matrix3d r;
  r << std::cos(heading), -std::sin(heading), 0, std::sin(heading), std::cos(heading), 0, 0, 0, 1;
  return r;
}

double TargetRcsModel::aspect_rad(const Eigen::Vector3d& velocity, const Eigen::Vector3d& target_to_radar) {
  const Eigen::Vector3d l = body_to_world(velocity).transpose() * target_to_radar;
  const double a = std::atan2(l.y(), l.x());
  return a < 0 ? a + kTwoPi : a;
}

double TargetRcsModel::off_broadside(const Eigen::Vector3d& l) {
  return std::asin(std::clamp(std::abs(l.x()), 0.0, 1.0));
}

double TargetRcsModel::rcs(double f, const Eigen::Vector3d& l) const {
  std::complex<double> e = 0;
  const double k2 = 4 * kPi * f / kSpeedOfLight;
  for (const auto& s : scatterers_) e += std::polar(s.amplitude, k2 * s.offset.dot(l));
  if (specular_) e += std::sqrt(specular_rcs(off_broadside(l)));
  return std::norm(e);
}

RcsTables TargetRcsModel::tabulate(const scenario::RcsSetup& s) const {
  RcsTables t;
  for (int i = 0; i < s.n_freq; ++i) t.freq_hz.push_back(s.freq[0] + (s.freq[1] - s.freq[0]) * i / (s.n_freq - 1));
  const int n_aspect = static_cast<int>(std::floor(360.0 / s.res_a_deg + 1e-9));
  for (int a = 0; a < n_aspect; ++a) t.aspect_deg.push_back(a * s.res_a_deg);
  t.rcs_m2.reserve(t.freq_hz.size() * t.aspect_deg.size());
  for (double a : t.aspect_deg) {
    const double ar = deg_to_rad(a);
    const Eigen::Vector3d l(std::cos(ar), std::sin(ar), 0.0);
    for (double f : t.freq_hz) t.rcs_m2.push_back(rcs(f, l));
  }
  return t;
}

}  // namespace semta::sim
