#include "dsp/waveform.hpp"

#include "core/constants.hpp"
#include "dsp/reference/fft_reference.hpp"
#include "dsp/windows.hpp"

namespace semta::dsp {

std::vector<std::complex<double>> transmit_pulse(const sim::RadarParameters& r) {
  std::vector<std::complex<double>> h(static_cast<std::size_t>(r.pulse_samples));
  for (std::size_t n = 0; n < h.size(); ++n) {
    const double t = static_cast<double>(n) / r.f_s - 0.5 * r.t_p;
    h[n] = std::polar(1.0, kPi * r.chirp_rate * t * t);
  }
  return h;
}

std::vector<std::complex<double>> range_filter_spectrum(const sim::RadarParameters& r, const ProcessingSetup& s) {
  const auto h = transmit_pulse(r);
  const auto w = make_window(s.range_window, h.size());
  std::vector<std::complex<double>> spectrum(static_cast<std::size_t>(r.n_fft), 0.0);
  for (std::size_t n = 0; n < h.size(); ++n) spectrum[n] = w[n] * h[n];
  reference::fft(spectrum, false);
  for (auto& v : spectrum) v = std::conj(v) / static_cast<double>(r.n_fft);
  return spectrum;
}

std::vector<double> doppler_window(const sim::RadarParameters& r, const ProcessingSetup& s) {
  return make_window(s.doppler_window, static_cast<std::size_t>(r.n_p));
}

}  // namespace semta::dsp
