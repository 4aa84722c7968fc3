#include "dsp/fixed_point_tables.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include "core/constants.hpp"
#include "dsp/adc_model.hpp"
#include "dsp/reference/fft_reference.hpp"
#include "dsp/waveform.hpp"
#include "dsp/windows.hpp"

namespace semta::dsp {
namespace {

std::vector<std::int32_t> twiddles(int n, const FxpFormat& f) {
  std::vector<std::int32_t> t(static_cast<std::size_t>(n));  // n/2 complex
  for (int k = 0; k < n / 2; ++k) {
    // Phase from the exact integer k / n: no error grows with n.
    const double phase = -kTwoPi * static_cast<double>(k) / static_cast<double>(n);
    t[2 * k] = quantise_constant(std::cos(phase), f.word, f.fraction);
    t[2 * k + 1] = quantise_constant(std::sin(phase), f.word, f.fraction);
  }
  return t;
}

std::vector<std::uint32_t> cfar_scales(const std::vector<double>& alpha, const std::vector<int>& cells) {
  std::vector<std::uint32_t> s(alpha.size());
  for (std::size_t r = 0; r < s.size(); ++r) {
    const double v = std::ldexp(alpha[r] / cells[r], kCfarScaleFraction);
    s[r] = static_cast<std::uint32_t>(std::min(std::llround(v), 4294967295LL));
  }
  return s;
}

}  // namespace

std::int32_t quantise_constant(double v, int word, int fraction) {
  const double hi = std::ldexp(1.0, word - 1) - 1, lo = -std::ldexp(1.0, word - 1);
  return static_cast<std::int32_t>(std::clamp(std::nearbyint(std::ldexp(v, fraction)), lo, hi));
}

int bit_reverse(int v, int bits) {
  int r = 0;
  for (int b = 0; b < bits; ++b) r |= ((v >> b) & 1) << (bits - 1 - b);
  return r;
}

FixedPointTables make_fixed_point_tables(const FixedPointConfig& c, const sim::RadarParameters& radar,
                                         const ProcessingSetup& setup) {
  FixedPointTables t;
  t.config = c;
  t.n_s = radar.samples_per_pri;
  t.n_p = radar.n_p;
  t.channels = radar.channels;
  t.source_row = radar.n_fft;
  t.n_range = 16;  // at least 16: the range kernel works in blocks of 16 (kernels/fixed_point_fft.cl)
  while (t.n_range < radar.samples_per_pri + radar.pulse_samples - 1) t.n_range *= 2;
  while ((1 << t.log2_range) < t.n_range) ++t.log2_range;
  while ((1 << t.log2_doppler) < t.n_p) ++t.log2_doppler;

  t.adc_gain = adc_gain(c, radar);

  t.range_twiddle = twiddles(t.n_range, c.twiddle);
  t.doppler_twiddle = twiddles(t.n_p, c.twiddle);

  const auto h = transmit_pulse(radar);
  const auto w = make_window(setup.range_window, h.size());
  std::vector<std::complex<double>> spectrum(static_cast<std::size_t>(t.n_range), 0.0);
  for (std::size_t n = 0; n < h.size(); ++n) spectrum[n] = w[n] * h[n];
  reference::fft(spectrum, false);
  double max_h = 0;
  for (const auto& v : spectrum) max_h = std::max(max_h, std::abs(v));
  t.filter.resize(2 * spectrum.size());
  for (int k = 0; k < t.n_range; ++k) {
    const auto v = std::conj(spectrum[static_cast<std::size_t>(k)]) / max_h;
    const auto at = static_cast<std::size_t>(bit_reverse(k, t.log2_range));
    t.filter[2 * at] = quantise_constant(v.real(), c.filter.word, c.filter.fraction);
    t.filter[2 * at + 1] = quantise_constant(v.imag(), c.filter.word, c.filter.fraction);
  }

  const auto wd = doppler_window(radar, setup);
  const double max_w = *std::max_element(wd.begin(), wd.end());
  for (double v : wd) t.doppler_window.push_back(quantise_constant(v / max_w, c.twiddle.word, c.twiddle.fraction));

  t.window = setup.cfar_window;
  t.gate_first = radar.range_gate_first;
  t.gate_last = radar.range_gate_last;
  for (int r = 0; r < t.n_s; ++r) t.training_cells.push_back(cfar_training_cells(t.window, r, t.n_s));
  t.cfar_scale_1 = cfar_scales(cfar_alpha_table(t.window, t.n_s, setup.pfa, 1), t.training_cells);
  t.cfar_scale_k = cfar_scales(cfar_alpha_table(t.window, t.n_s, setup.pfa, radar.cpi_per_frame), t.training_cells);

  const double amplitude = std::ldexp(1.0, c.adc_bits - 1) * max_h * max_w / t.adc_gain;
  t.power_scale = std::ldexp(amplitude * amplitude, -c.power.fraction);
  return t;
}

}  // namespace semta::dsp
