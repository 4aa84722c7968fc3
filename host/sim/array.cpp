#include "sim/array.hpp"

#include <cmath>
#include <limits>

#include "core/constants.hpp"
#include "core/errors.hpp"

namespace semta::sim {

UniformLinearArray::UniformLinearArray(const RadarParameters& radar)
    : k_(kTwoPi / radar.lambda), phase_bits_(radar.phase_bits) {
  positions_.resize(static_cast<std::size_t>(radar.n_ant));
  for (int e = 0; e < radar.n_ant; ++e)
    positions_[static_cast<std::size_t>(e)] = (e - 0.5 * (radar.n_ant - 1)) * radar.element_spacing;
}

std::vector<cdouble> UniformLinearArray::steering_vector(double u) const {
  std::vector<cdouble> a(positions_.size());
  for (std::size_t e = 0; e < a.size(); ++e) a[e] = std::polar(1.0, k_ * positions_[e] * u);
  return a;
}

std::vector<cdouble> UniformLinearArray::sum_weights(double steer_rad) const {
  const double u = std::sin(steer_rad);
  std::vector<cdouble> w(positions_.size());
  const double step = phase_bits_ > 0 ? kTwoPi / std::ldexp(1.0, phase_bits_) : 0.0;
  for (std::size_t e = 0; e < w.size(); ++e) {
    double phase = k_ * positions_[e] * u;
    if (step > 0) phase = std::round(phase / step) * step;  // phase shifter with 2^bits levels
    w[e] = std::polar(1.0, phase);
  }
  return w;
}

std::vector<cdouble> UniformLinearArray::difference_weights(const std::vector<cdouble>& sum) const {
  const std::size_t n = sum.size();
  std::vector<cdouble> d(n);
  for (std::size_t e = 0; e < n; ++e) {
    const double centre = 0.5 * static_cast<double>(n - 1);
    const double s = static_cast<double>(e) < centre ? -1.0 : (static_cast<double>(e) > centre ? 1.0 : 0.0);
    d[e] = cdouble(0, s) * sum[e];
  }
  return d;
}

double UniformLinearArray::monopulse_axis_sin(double steer_rad) const {
  const double u_s = std::sin(steer_rad);
  if (phase_bits_ <= 0 || positions_.size() < 2 || !std::isfinite(u_s)) return u_s;
  const std::vector<cdouble> w = sum_weights(steer_rad);
  const std::vector<cdouble> d = difference_weights(w);
  auto ratio = [&](double u) {
    const std::vector<cdouble> a = steering_vector(u);
    const cdouble sum = beam_response(w, a);
    return std::norm(sum) > 0 ? std::real(beam_response(d, a) / sum) : std::numeric_limits<double>::quiet_NaN();
  };
  double u0 = u_s, u1 = u_s + 1e-3;
  double r0 = ratio(u0), r1 = ratio(u1);
  for (int i = 0; i < 20 && std::isfinite(r0) && std::isfinite(r1); ++i) {
    if (r1 == r0) break;
    const double u2 = u1 - r1 * (u1 - u0) / (r1 - r0);
    u0 = u1, r0 = r1;
    u1 = u2, r1 = ratio(u1);
    if (std::abs(u1 - u0) < 1e-12) return std::abs(u1 - u_s) < 0.1 ? u1 : u_s;
  }
  return u_s;
}

double UniformLinearArray::element_power_pattern(double angle_rad) {
  const double c = std::cos(angle_rad);
  return c > 0 ? c : 0.0;
}

cdouble UniformLinearArray::transmit_factor(const std::vector<cdouble>& w, double u) const {
  cdouble af = 0;
  for (std::size_t e = 0; e < w.size(); ++e) af += std::conj(w[e]) * std::polar(1.0, k_ * positions_[e] * u);
  return af / static_cast<double>(w.size());
}

cdouble UniformLinearArray::beam_response(const std::vector<cdouble>& w, const std::vector<cdouble>& a) {
  cdouble y = 0;
  for (std::size_t e = 0; e < w.size(); ++e) y += std::conj(w[e]) * a[e];
  return y;
}

std::vector<cdouble> UniformLinearArray::noise_basis(const std::vector<cdouble>& sum,
                                                      const std::vector<cdouble>& diff) const {
  const std::size_t n = sum.size();
  std::vector<std::vector<cdouble>> basis;
  auto add = [&](std::vector<cdouble> v) {
    for (const auto& b : basis) {  // modified Gram-Schmidt
      cdouble proj = 0;
      for (std::size_t i = 0; i < n; ++i) proj += std::conj(b[i]) * v[i];
      for (std::size_t i = 0; i < n; ++i) v[i] -= proj * b[i];
    }
    double norm = 0;
    for (const auto& x : v) norm += std::norm(x);
    norm = std::sqrt(norm);
    if (norm < 1e-8) return;  // dependent on what we have
    for (auto& x : v) x /= norm;
    basis.push_back(std::move(v));
  };
  add(sum);
  if (n > 1) add(diff);
  for (std::size_t e = 0; e < n && basis.size() < n; ++e) {
    std::vector<cdouble> unit(n, 0.0);
    unit[e] = 1.0;
    add(unit);
  }
  if (basis.size() != n) throw NumericalError("noise basis: Gram-Schmidt produced " + std::to_string(basis.size()) +
                                              " of " + std::to_string(n) + " vectors");
  std::vector<cdouble> out(n * n);
  for (std::size_t c = 0; c < n; ++c)
    for (std::size_t r = 0; r < n; ++r) out[c * n + r] = basis[c][r];  // column-major: column c = basis vector c
  return out;
}

}  // namespace semta::sim
