#pragma once
// Plain fp64 reference of kernels/sparse_monopulse.cl: a beam's range-Doppler
// value at one cell by the direct transform (range correlation with the
// windowed pulse, Doppler window, DFT at the cell's bin), from the beam's
// samples before range processing.
#include <complex>
#include <cstddef>
#include <vector>

#include "dsp/processing_setup.hpp"
#include "sim/radar_parameters.hpp"

namespace semta::dsp::reference {

// beam: [pulse][n_s] one beam of one CPI; cell = dd * n_s + r with dd the
// fftshifted Doppler row of the power cube.
//   y[p] = w_d[p] sum_{n < L, r + n < n_s} beam[p][r + n] conj(w_r[n] h[n])
//   value = sum_p y[p] exp(-j 2 pi p d / n_p),  d = (dd + n_p - n_p/2) mod n_p
std::complex<double> beam_value_at_cell(const std::vector<std::complex<double>>& beam,
                                        const sim::RadarParameters& radar, const ProcessingSetup& setup,
                                        std::size_t cell);

}  // namespace semta::dsp::reference
