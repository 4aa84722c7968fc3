#pragma once
// Plain fp64 reference of the MTI pulse canceller (kernels/range_doppler.cl
// pulse_canceller): y[p] = w[p] sum_k c_k x[p + k] / sqrt(sum_k c_k^2) for
// p < n_p - L, zero beyond, per channel and fast-time bin of the cube
// [pulse][channel][n_fft]; c = [1, -1] (L = 1) or [1, -2, 1] (L = 2).
#include <complex>
#include <vector>

namespace semta::dsp::reference {

// window: the n_p - L output pulses' weights.
std::vector<std::complex<double>> pulse_canceller(const std::vector<std::complex<double>>& cube, int n_p, int channels,
                                                  int n_fft, int order, const std::vector<double>& window);

}  // namespace semta::dsp::reference
