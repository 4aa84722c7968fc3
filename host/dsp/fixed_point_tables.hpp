#pragma once
// The constants of the fixed-point chain, computed once on the host in fp64
// and quantised: the same tables feed the OpenCL kernels and the bit-true
// C++ model (host/dsp/reference/fixed_point_reference.hpp).
//
//   range FFT length   N = 2^n >= max(16, n_s + L - 1) (radix 2; the float chain's n_fft need not be a power of two)
//   twiddles           W_N^k = exp(-j 2 pi k / N), k < N/2, twiddle format
//   matched filter     Hn[k] = conj(FFT_N(w_r h))[k] / max|.|, filter format, stored in bit-reversed order
//                      (the forward DIF FFT leaves the spectrum there; the inverse DIT FFT takes it from there)
//   Doppler window     w_d[p] / max(w_d), twiddle format
//   ADC gain           g = 2^(B-1) 10^(adc_noise_dbfs/20) / sigma, sigma = sqrt(n_ant kT0 f_s F / 2) the sum
//                      channel's noise rms per I/Q component: code = round(g x)
//   CFAR scale         alpha[r] / N[r] 2^20 per range bin (clipped windows), for one CPI and for K
//   power_scale        float-chain power per LSB of the power cube:
//                      2^-Fp (2^(B-1) max|H| max(w_d) / g)^2  (dequantisation for the estimator)
#include <cstdint>
#include <vector>

#include "dsp/cfar_threshold.hpp"
#include "dsp/fixed_point_format.hpp"
#include "dsp/processing_setup.hpp"
#include "sim/radar_parameters.hpp"

namespace semta::dsp {

struct FixedPointTables {
  FixedPointConfig config;
  int n_s = 0, n_p = 0, channels = 1;
  int n_range = 0, log2_range = 0;  // range FFT length (power of two) and log2
  int log2_doppler = 0;             // n_p = 2^log2_doppler
  int source_row = 0;               // row length (complex) of the float channel cube: the float chain's n_fft
  double adc_gain = 0;              // codes per unit of simulated amplitude
  std::vector<std::int32_t> range_twiddle;    // [n_range / 2][re, im]
  std::vector<std::int32_t> doppler_twiddle;  // [n_p / 2][re, im]
  std::vector<std::int32_t> filter;           // [n_range][re, im], bit-reversed order
  std::vector<std::int32_t> doppler_window;   // [n_p]
  CfarWindow window;
  int gate_first = 0, gate_last = 0;
  std::vector<std::uint32_t> cfar_scale_1, cfar_scale_k;  // [n_s]
  std::vector<int> training_cells;                        // [n_s] N[r]
  double power_scale = 0;
};

FixedPointTables make_fixed_point_tables(const FixedPointConfig& config, const sim::RadarParameters& radar,
                                         const ProcessingSetup& setup);

// Round-to-nearest quantisation of a constant to a signed (word, fraction) format, clamped to the word.
std::int32_t quantise_constant(double v, int word, int fraction);

int bit_reverse(int v, int bits);

}  // namespace semta::dsp
