#pragma once
// A function given by samples on a strictly increasing grid: linear between
// samples, constant beyond the first and last (no extrapolation: a curve is
// trusted only where it was measured or computed).
#include <string_view>
#include <vector>

namespace semta::sim {

class PiecewiseLinear {
 public:
  // Throws InputError naming `what` unless there is at least one sample, x and
  // y have the same length, every value is finite and x strictly increases.
  PiecewiseLinear(std::vector<double> x, std::vector<double> y, std::string_view what);

  // Finite for every argument: NaN maps to the first sample.
  double operator()(double x) const;

  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }

 private:
  std::vector<double> x_;
  std::vector<double> y_;
};

}  // namespace semta::sim
