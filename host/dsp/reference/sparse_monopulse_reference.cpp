#include "dsp/reference/sparse_monopulse_reference.hpp"

#include <cmath>

#include "core/constants.hpp"
#include "dsp/waveform.hpp"
#include "dsp/windows.hpp"

namespace semta::dsp::reference {

std::complex<double> beam_value_at_cell(const std::vector<std::complex<double>>& beam,
                                        const sim::RadarParameters& radar, const ProcessingSetup& setup,
                                        std::size_t cell) {
  const auto n_s = static_cast<std::size_t>(radar.samples_per_pri), n_p = static_cast<std::size_t>(radar.n_p);
  const std::size_t r = cell % n_s, dd = cell / n_s;
  const std::size_t d = (dd + n_p - n_p / 2) % n_p;
  const auto h = transmit_pulse(radar);
  const auto w_r = make_window(setup.range_window, h.size());
  const auto w_d = make_window(setup.doppler_window, n_p);
  std::complex<double> value = 0;
  for (std::size_t p = 0; p < n_p; ++p) {
    std::complex<double> y = 0;
    for (std::size_t n = 0; n < h.size() && r + n < n_s; ++n) y += beam[p * n_s + r + n] * std::conj(w_r[n] * h[n]);
    const double turns = static_cast<double>((p * d) % n_p) / static_cast<double>(n_p);
    value += w_d[p] * y * std::polar(1.0, -kTwoPi * turns);
  }
  return value;
}

}  // namespace semta::dsp::reference
