#include "dsp/reference/pulse_canceller_reference.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace semta::dsp::reference {

std::vector<std::complex<double>> pulse_canceller(const std::vector<std::complex<double>>& cube, int n_p, int channels,
                                                  int n_fft, int order, const std::vector<double>& window) {
  if (order < 1 || order > 2) throw Error("pulse_canceller reference: order " + std::to_string(order));
  const std::vector<double> c = order == 1 ? std::vector<double>{1, -1} : std::vector<double>{1, -2, 1};
  const double gain = 1 / std::sqrt(order == 1 ? 2.0 : 6.0);
  const std::size_t pulse = static_cast<std::size_t>(channels) * n_fft;
  std::vector<std::complex<double>> out(cube.size());
  for (int p = 0; p + order < n_p; ++p)
    for (std::size_t i = 0; i < pulse; ++i) {
      std::complex<double> y = 0;
      for (int k = 0; k <= order; ++k) y += c[static_cast<std::size_t>(k)] * cube[(p + k) * pulse + i];
      out[p * pulse + i] = y * (gain * window[static_cast<std::size_t>(p)]);
    }
  return out;
}

}  // namespace semta::dsp::reference
