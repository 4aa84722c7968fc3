#pragma once
// Plain fp64 reference of range processing, Doppler processing and the
// power/cross products (kernels/range_doppler.cl + the FFT backends), by
// direct use of the reference FFT on the host.
#include <complex>
#include <vector>

#include "dsp/processing_setup.hpp"
#include "sim/radar_parameters.hpp"

namespace semta::dsp::reference {

struct RangeDopplerResult {
  std::vector<std::complex<double>> range_cube;  // [pulse][channel][n_fft] after range processing
  std::vector<double> power;                     // [doppler][range], fftshifted
  std::vector<double> cross;                     // [doppler][range]
};

// channel_cube: [pulse][channel][n_fft] as the beamformer writes it.
RangeDopplerResult range_doppler(const std::vector<std::complex<double>>& channel_cube,
                                 const sim::RadarParameters& radar, const ProcessingSetup& setup);

}  // namespace semta::dsp::reference
