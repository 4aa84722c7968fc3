#include "dsp/reference/range_doppler_reference.hpp"

#include "dsp/reference/fft_reference.hpp"
#include "dsp/waveform.hpp"

namespace semta::dsp::reference {

RangeDopplerResult range_doppler(const std::vector<std::complex<double>>& cube, const sim::RadarParameters& r,
                                 const ProcessingSetup& setup) {
  const std::size_t n_p = static_cast<std::size_t>(r.n_p), ch = static_cast<std::size_t>(r.channels);
  const std::size_t n_fft = static_cast<std::size_t>(r.n_fft), n_s = static_cast<std::size_t>(r.samples_per_pri);
  const auto filter = range_filter_spectrum(r, setup);
  const auto window = doppler_window(r, setup);
  RangeDopplerResult out;
  out.range_cube = cube;
  std::vector<std::complex<double>> row(n_fft);
  for (std::size_t p = 0; p < n_p; ++p)
    for (std::size_t c = 0; c < ch; ++c) {
      auto* x = out.range_cube.data() + (p * ch + c) * n_fft;
      std::copy(x, x + n_fft, row.begin());
      fft(row, false);
      for (std::size_t f = 0; f < n_fft; ++f) row[f] *= filter[f] * window[p];
      fft(row, true);
      std::copy(row.begin(), row.end(), x);
    }
  auto doppler = out.range_cube;
  fft_columns(doppler, n_p, ch * n_fft, false);
  out.power.assign(n_p * n_s, 0.0);
  out.cross.assign(n_p * n_s, 0.0);
  for (std::size_t dd = 0; dd < n_p; ++dd) {
    const std::size_t d = (dd + n_p - n_p / 2) % n_p;
    for (std::size_t rr = 0; rr < n_s; ++rr) {
      const auto s = doppler[(d * ch) * n_fft + rr];
      out.power[dd * n_s + rr] = std::norm(s);
      if (ch > 1) out.cross[dd * n_s + rr] = std::real(doppler[(d * ch + 1) * n_fft + rr] * std::conj(s));
    }
  }
  return out;
}

}  // namespace semta::dsp::reference
