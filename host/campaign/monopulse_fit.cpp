#include "campaign/monopulse_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace semta::campaign {

void MonopulseSlopeFit::add(double x, double q) {
  const double x2 = x * x, x3 = x2 * x;
  ++n_;
  xx_ += x2, x4_ += x2 * x2, x6_ += x3 * x3;
  qx_ += q * x, qx3_ += q * x3, qq_ += q * q;
}

MonopulseSlope MonopulseSlopeFit::fit() const {
  MonopulseSlope s;
  s.samples = n_;
  // Normal equations [xx x4; x4 x6] [k; k3] = [qx; qx3].
  const double det = xx_ * x6_ - x4_ * x4_;
  if (n_ < 3 || !(det > 0)) {
    s.k = s.k3 = s.k_se = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  s.k = (qx_ * x6_ - qx3_ * x4_) / det;
  s.k3 = (xx_ * qx3_ - x4_ * qx_) / det;
  // Residual sum of squares from the sums: q'q - 2 b'X'q + b'X'X b.
  const double rss = std::max(0.0, qq_ - 2 * (s.k * qx_ + s.k3 * qx3_) + s.k * s.k * xx_ + 2 * s.k * s.k3 * x4_ +
                                       s.k3 * s.k3 * x6_);
  s.k_se = std::sqrt(rss / (n_ - 2) * x6_ / det);
  return s;
}

}  // namespace semta::campaign
