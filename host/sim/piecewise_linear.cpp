#include "sim/piecewise_linear.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.hpp"

namespace semta::sim {

PiecewiseLinear::PiecewiseLinear(std::vector<double> x, std::vector<double> y, std::string_view what)
    : x_(std::move(x)), y_(std::move(y)) {
  const std::string name(what);
  if (x_.empty()) throw InputError(name + ": expected at least one sample, found none");
  if (x_.size() != y_.size())
    throw InputError(name + ": expected as many ordinates as abscissae, found " + std::to_string(y_.size()) +
                     " and " + std::to_string(x_.size()));
  for (std::size_t i = 0; i < x_.size(); ++i) {
    if (!std::isfinite(x_[i]) || !std::isfinite(y_[i]))
      throw InputError(name + ": sample " + std::to_string(i + 1) + " is not finite");
    if (i > 0 && !(x_[i] > x_[i - 1]))
      throw InputError(name + ": abscissae must increase strictly, sample " + std::to_string(i + 1) + " (" +
                       std::to_string(x_[i]) + ") follows " + std::to_string(x_[i - 1]));
  }
}

double PiecewiseLinear::operator()(double x) const {
  if (!(x > x_.front())) return y_.front();
  if (x >= x_.back()) return y_.back();
  const auto upper = static_cast<std::size_t>(std::upper_bound(x_.begin(), x_.end(), x) - x_.begin());
  const std::size_t lower = upper - 1;
  const double w = (x - x_[lower]) / (x_[upper] - x_[lower]);
  return y_[lower] + w * (y_[upper] - y_[lower]);
}

}  // namespace semta::sim
