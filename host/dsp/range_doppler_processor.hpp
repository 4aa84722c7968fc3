#pragma once
// Host side of the range and Doppler stages (kernels/range_doppler.cl and
// the FFT backends) on the channel cube [pulse][channel][n_fft], which never
// leaves the device:
//   compress_range : FFT along bins, X *= conj(H) w_d[p] / n_fft, inverse FFT  (matched filter + d_win)
//   cancel_clutter : MTI pulse canceller along pulses, d_win on its output  (only when setup.mti_order > 0;
//                    compress_range then weights with ones)
//   doppler        : FFT along pulses (in place)
//   power_cross    : |sum|^2 and Re(delta conj(sum)) into [doppler][range], fftshifted
#include <memory>

#include "cl/buffer.hpp"
#include "cl/context.hpp"
#include "cl/fft/fft_plan.hpp"
#include "cl/kernel.hpp"
#include "dsp/buffer_spec.hpp"
#include "dsp/precision.hpp"
#include "dsp/slot_table.hpp"
#include "dsp/processing_setup.hpp"
#include "sim/radar_parameters.hpp"

namespace semta::dsp {

struct PowerCrossSlots {
  SlotStrided cube, power, cross, status, sum_spectra;  // cross, sum_spectra: buffer null when absent
  std::size_t binary_plane = 0, incoherent_plane = 0;   // bytes into a slot's power (and cross) region
};

class RangeDopplerProcessor {
 public:
  // slabs > 1: the cube passed to compress_range/doppler holds `slabs` cubes
  // back to back, slab_bytes apart (a batched campaign, dsp/device_chain.hpp),
  // each transformed and filtered as a cube alone. slabs = 0: no FFT plans
  // (a batch slot, whose FFTs and power/cross the batch runs).
  RangeDopplerProcessor(cl::ClContext& ctx, const sim::RadarParameters& radar, const ProcessingSetup& setup,
                        cl::fft::FftBackend backend, Precision precision, int slabs = 1, std::size_t slab_bytes = 0);

  // The two FFT layouts (range, Doppler) of a radar, for backend selection.
  static std::vector<cl::fft::FftLayout> fft_layouts(const sim::RadarParameters& radar, Precision precision);

  // The device buffers the constructor allocates (engine::Plan lists them;
  // the FFT libraries' plans and workspace are not counted).
  static BufferList buffers(const sim::RadarParameters& radar, Precision precision, int mti_order = 0);

  void compress_range(cl::DeviceBuffer& cube, cl::DeviceTimer* timer = nullptr);
  // Forward range FFT and spectrum multiply only (the correlation spectrum
  // the seed's viewCorrelationFFT shows); finish with inverse_range.
  void correlate_spectrum(cl::DeviceBuffer& cube, cl::DeviceTimer* timer = nullptr);
  void inverse_range(cl::DeviceBuffer& cube);
  void doppler(cl::DeviceBuffer& cube);
  // The MTI pulse canceller (kernels/range_doppler.cl pulse_canceller) in
  // place on the range-compressed cube, every slab; between compress_range
  // and doppler. Refused when the setup has no MTI.
  void cancel_clutter(cl::DeviceBuffer& cube, cl::DeviceTimer* timer = nullptr);
  int mti_order() const { return mti_order_; }
  int slabs() const { return slabs_; }
  // Transform only the first n (1 <= n <= the constructor's slabs) slabs from now on.
  void use_slabs(int n);
  // One cube (power_cross_slots over one slot at stride 0):
  // accumulate: add into power/cross (incoherent integration) instead of writing.
  // keep_sum: also store the complex sum beam, [doppler][range] from element keep_sum_offset (sparse monopulse).
  void power_cross(const cl::DeviceBuffer& cube, cl::DeviceBuffer& power, cl::DeviceBuffer* cross,
                   cl::DeviceBuffer& status, bool accumulate, cl::DeviceTimer* timer = nullptr,
                   cl::DeviceBuffer* keep_sum = nullptr, cl_uint keep_sum_offset = 0);

  // power_cross of every slot in `slots` in one launch: entry e's slot writes
  // its binary or incoherent plane (SEMTA_SLOT_INCOHERENT), adding into it
  // under SEMTA_SLOT_ACCUMULATE, and with a sum_spectra buffer keeps its sum
  // beam from element e.offset of its region. The same per-cell operations
  // as power_cross on the slot's buffers alone.
  void power_cross_slots(const PowerCrossSlots& buffers, const cl::DeviceBuffer& slots, std::size_t entries,
                         cl::DeviceTimer* timer = nullptr);

  cl::fft::FftBackend backend() const { return backend_; }

 private:
  void launch_power_cross(const PowerCrossSlots& buffers, const cl::DeviceBuffer& slots, std::size_t entries,
                          bool use_table, cl_uint one_flags, cl_uint one_offset, cl::DeviceTimer* timer);

  cl::ClContext& ctx_;
  int n_s_, n_p_, n_fft_, channels_, mti_order_;
  cl::fft::FftBackend backend_;
  int slabs_, max_slabs_;
  std::size_t slab_bytes_;
  std::unique_ptr<cl::fft::FftPlan> range_fft_, doppler_fft_;
  Precision precision_;
  cl::KernelHandle multiply_, power_slots_, canceller_;
  cl::DeviceBuffer filter_, window_, mti_window_;
};

}  // namespace semta::dsp
