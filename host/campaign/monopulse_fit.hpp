#pragma once
// The monopulse coefficient measured by `semta calibrate`: the estimator
// reads sin(angle) = u_0 + mono_coeff Re(delta / sum) about the quantised
// beams' null u_0 (measure/monopulse.hpp), so with q = sin(estimate) - u_0
// and x = sin(truth) - u_0 a ratio of true inverse slope c at the axis gives
//   q = k x + k3 x^3 + noise,   k = mono_coeff / c,
// the cubic term taking the tan-like bend of the ratio off the axis
// (sim/monopulse_slope.hpp), so that k is the slope at the axis that
// sim::array_mono_coeff derives. Least squares of the odd cubic from sums;
// the standard error of k from the residuals (Draper and Smith, "Applied
// Regression Analysis", 3rd ed., sec. 2.6: the diagonal of s^2 (X'X)^-1).
namespace semta::campaign {

struct MonopulseSlope {
  double k = 0, k3 = 0, k_se = 0;
  int samples = 0;
  // The measured coefficient c = mono_coeff_used / k and its 95% half-width.
  double coefficient(double mono_coeff_used) const { return mono_coeff_used / k; }
  double coefficient_ci95(double mono_coeff_used) const { return 1.959963984540054 * mono_coeff_used * k_se / (k * k); }
};

class MonopulseSlopeFit {
 public:
  void add(double x, double q);
  int samples() const { return n_; }
  // Needs at least 3 samples with distinct |x| (else the 2x2 system is singular: k = k3 = NaN).
  MonopulseSlope fit() const;

 private:
  int n_ = 0;
  double xx_ = 0, x4_ = 0, x6_ = 0, qx_ = 0, qx3_ = 0, qq_ = 0;
};

}  // namespace semta::campaign
