#include "track/glint_correlation.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.hpp"

namespace semta::track {

GlintCorrelation::GlintCorrelation(double target_extent_m, double wavelength_m) {
  if (!std::isfinite(target_extent_m) || target_extent_m < 0)
    throw ConfigError("track: the target extent must be finite and >= 0, got " + std::to_string(target_extent_m));
  if (target_extent_m > 0) {
    if (!(wavelength_m > 0) || !std::isfinite(wavelength_m))
      throw ConfigError("track: the glint model needs a wavelength > 0, got " + std::to_string(wavelength_m));
    decorrelation_aspect_rad_ = wavelength_m / (2.0 * target_extent_m);
  }
}

double GlintCorrelation::frame_correlation(double aspect_rate_rad_s, double dt_s) const {
  if (!enabled()) return 0.0;
  // rho = exp(-dt / tau) = exp(-|dt| omega / (lambda / (2 L))); a NaN rate
  // (no velocity yet) is no decorrelation, the cautious side.
  const double turned = std::abs(dt_s) * std::abs(aspect_rate_rad_s);
  if (!std::isfinite(turned)) return 1.0;
  return std::exp(-turned / decorrelation_aspect_rad_);
}

double GlintCorrelation::white_equivalent_factor(double rho, int samples) {
  const double n = samples > 1 ? static_cast<double>(samples) : 1.0;
  if (!(rho > 0)) return 1.0;
  if (rho >= 1.0) return n;
  const double one_minus = 1.0 - rho;
  // For 1 - rho below ~1e-4 the two terms of (2) cancel; the series in
  // e = 1 - rho, g_N = N - e (N^2 - 1) / 3 + O(e^2), is exact to rounding there.
  if (one_minus * n < 1e-4) return std::max(1.0, n - one_minus * (n * n - 1.0) / 3.0);
  const double g = (1.0 + rho) / one_minus - 2.0 * rho * (-std::expm1(n * std::log(rho))) / (n * one_minus * one_minus);
  return std::clamp(g, 1.0, n);
}

}  // namespace semta::track
