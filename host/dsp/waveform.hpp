#pragma once
// The transmitted LFM pulse and the matched filter built from it.
//
//   h[n] = u(n / f_s) = exp(j pi k (n/f_s - t_p/2)^2),  n = 0 .. L-1, L = ceil(t_p f_s)
// (an up-chirp from -bw/2 to +bw/2, k = bw / t_p). The range filter is the
// r_win-windowed pulse; correlating by FFT of length n_fft >= n_s + L - 1
// gives the linear correlation y[m] = sum_n x[n + m] conj(w_r[n] h[n]) for
// every m < n_s (Richards, Fundamentals of Radar Signal Processing, 2nd ed.,
// sec. 4.6 and 8.3.2), range bin m at c m / (2 f_s).
#include <complex>
#include <vector>

#include "dsp/processing_setup.hpp"
#include "sim/radar_parameters.hpp"

namespace semta::dsp {

std::vector<std::complex<double>> transmit_pulse(const sim::RadarParameters& radar);

// conj(FFT_nfft(w_r h)) / n_fft: the spectrum the range kernel multiplies by
// (the inverse FFT's 1/n_fft folded in).
std::vector<std::complex<double>> range_filter_spectrum(const sim::RadarParameters& radar,
                                                        const ProcessingSetup& setup);

// The d_win weights of the n_p pulses.
std::vector<double> doppler_window(const sim::RadarParameters& radar, const ProcessingSetup& setup);

}  // namespace semta::dsp
