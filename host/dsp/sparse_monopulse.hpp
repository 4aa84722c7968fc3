#pragma once
// Host side of kernels/sparse_monopulse.cl (simulation.difference_beam =
// "sparse"): the difference beam of each CPI of a frame stays on the device
// as the beamformer wrote it, the sum beam's range-Doppler value of each CPI
// is kept by power_cross, and at the end of the frame the monopulse cross
// term Re(delta conj(sum)) is evaluated only at the declared cells by a
// direct range correlation + Doppler DFT. The full path's range FFT, inverse
// FFT and Doppler FFT of the difference channel, and its cross cube, are
// left out: about half of the chain's FFT work.
#include <complex>
#include <vector>

#include "cl/buffer.hpp"
#include "cl/context.hpp"
#include "cl/kernel.hpp"
#include "dsp/buffer_spec.hpp"
#include "dsp/detected_cell.hpp"
#include "dsp/precision.hpp"
#include "dsp/slot_regions.hpp"
#include "dsp/processing_setup.hpp"
#include "sim/radar_parameters.hpp"

namespace semta::dsp {

class SparseMonopulse {
 public:
  // slot: a batch slot's difference_beam and sum_spectra regions, used in place of its own (dsp/slot_regions.hpp).
  SparseMonopulse(cl::ClContext& ctx, const sim::RadarParameters& radar, const ProcessingSetup& setup,
                  Precision precision, SlotRegions* slot = nullptr);

  // The device buffers the constructor allocates (engine::Plan lists them).
  static BufferList buffers(const sim::RadarParameters& radar, Precision precision);
  // g[n] = conj(w_r[n] h[n]), n < L: the matched filter in the time domain.
  static std::vector<std::complex<double>> matched_taps(const sim::RadarParameters& radar,
                                                        const ProcessingSetup& setup);
  // Cells evaluated per launch: bounds the partial sums' buffer.
  static int cells_per_launch(const sim::RadarParameters& radar);

  // [cpi][pulse][n_s_pad] difference beam; CPI `cpi` starts at element difference_offset(cpi).
  cl::DeviceBuffer& difference_beam() { return difference_; }
  const cl::DeviceBuffer& difference_beam() const { return difference_; }
  cl_uint difference_offset(int cpi) const;
  // [cpi][doppler][range] sum beam after the FFTs (fftshifted like the power cube).
  cl::DeviceBuffer& sum_spectra() { return sum_spectra_; }

  // cells[i].cross = scale * sum over CPIs first_cpi .. first_cpi + cpis - 1 of Re(D conj(S)) at the cell.
  void cross_at(std::vector<DetectedCell>& cells, int first_cpi, int cpis, double scale,
                cl::DeviceTimer* timer = nullptr);

 private:
  cl::ClContext& ctx_;
  int n_s_, n_s_pad_, n_p_, taps_len_, max_cells_;
  Precision precision_;
  cl::KernelHandle taps_kernel_, cross_kernel_;
  cl::DeviceBuffer difference_, sum_spectra_, taps_, window_, cells_, partial_, cross_;
  std::vector<std::uint32_t> indices_;
};

}  // namespace semta::dsp
