#include "track/mixture_reduction.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace semta::track {

GaussianState reduce_mixture(std::span<const GaussianState> components, std::span<const double> weights) {
  if (components.empty() || components.size() != weights.size())
    throw InternalError("track: a mixture needs one weight per component and at least one component");
  double total = 0;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (!(weights[i] >= 0) || !std::isfinite(weights[i]))
      throw InternalError("track: a mixture weight must be finite and >= 0");
    if (components[i].time_s != components[0].time_s)
      throw InternalError("track: mixture components of different times");
    total += weights[i];
  }
  if (!(total > 0)) throw InternalError("track: mixture weights sum to 0");
  GaussianState out;
  out.time_s = components[0].time_s;
  for (std::size_t i = 0; i < components.size(); ++i) out.mean += (weights[i] / total) * components[i].mean;
  for (std::size_t i = 0; i < components.size(); ++i) {
    const VectorN<kStateSize> spread = components[i].mean - out.mean;
    out.covariance += (weights[i] / total) * (components[i].covariance + spread * spread.transpose());
  }
  out.covariance = 0.5 * (out.covariance + out.covariance.transpose()).eval();
  return out;
}

}  // namespace semta::track
