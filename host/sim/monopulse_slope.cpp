#include "sim/monopulse_slope.hpp"

#include <cmath>
#include <limits>

#include "sim/array.hpp"

namespace semta::sim {

double array_mono_coeff(const RadarParameters& radar, double lo, double hi) {
  if (radar.n_ant < 2 || !(radar.element_spacing > 0) || !(radar.lambda > 0))
    return std::numeric_limits<double>::quiet_NaN();
  const UniformLinearArray array(radar);
  const double du = 1e-3 * radar.lambda / (radar.n_ant * radar.element_spacing);  // 1/1000 of the sine resolution
  auto ratio = [&](const std::vector<cdouble>& w, const std::vector<cdouble>& d, double u) {
    const auto a = array.steering_vector(u);
    return (UniformLinearArray::beam_response(d, a) / UniformLinearArray::beam_response(w, a)).real();
  };
  const double step = 3.141592653589793 / 180.0;
  double sum = 0;
  int n = 0;
  for (double steer = lo; steer <= hi + 1e-12; steer += step) {
    const auto w = array.sum_weights(steer);
    const auto d = array.difference_weights(w);
    const double u = std::sin(steer);
    sum += (ratio(w, d, u + du) - ratio(w, d, u - du)) / (2 * du);
    ++n;
  }
  if (n == 0) {  // an empty sector: the broadside beam
    const auto w = array.sum_weights(0.0);
    sum = (ratio(w, array.difference_weights(w), du) - ratio(w, array.difference_weights(w), -du)) / (2 * du);
    n = 1;
  }
  return n / sum;
}

}  // namespace semta::sim
