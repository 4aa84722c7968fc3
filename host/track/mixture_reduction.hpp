#pragma once
// A Gaussian mixture reduced to one Gaussian of the same mean and
// covariance (moment matching; Stone Soup's gm_reduce_single in
// stonesoup/functions), the last step of a weighted (PDA / JPDA) update:
//   w_i = weight_i / sum(weight),  x = sum w_i x_i,
//   P = sum w_i (P_i + (x_i - x)(x_i - x)^T),
// symmetrised. For a linear update of a common prediction by each
// hypothesis, and the prediction itself as the missed-detection term, this
// is the PDA filter's combined update (Bar-Shalom, Daum and Huang 2009,
// "The probabilistic data association filter", IEEE Control Systems 29(6)):
// its spread-of-innovations term is the sum of the (x_i - x)(x_i - x)^T.
#include <span>

#include "track/state.hpp"

namespace semta::track {

// Components share one time. Throws InternalError for no component, a
// weight that is negative or not finite, weights summing to 0, or
// components of different times.
GaussianState reduce_mixture(std::span<const GaussianState> components, std::span<const double> weights);

}  // namespace semta::track
