#pragma once
// Host side of the fixed-point chain (kernels/fixed_point_{adc,fft,power,cfar}.cl;
// simulation.fixed_point): the stages that replace the float chain's range
// processing, Doppler FFT, power/cross and CFAR, in integer arithmetic, with
// one overflow counter per stage on the device. The bit-true C++ model of
// every stage is host/dsp/reference/fixed_point_reference.hpp; the tables
// both read are host/dsp/fixed_point_tables.hpp.
//
//   quantise        ADC of the float channel cube               -> integer cube [pulse][channel][N]
//   compress_range  DIF FFT, x Hn, DIT inverse FFT, renormalise and Doppler window (one kernel)
//                                                               -> Doppler input [pulse][channel][n_s]
//   doppler         DIF FFT along pulses (row exponents)
//   power           |S|^2 and Re(D conj S) into the power cube (or added to it: incoherent frames)
//   cfar            integer CA-CFAR into the hit mask; noise estimate dequantised
//   dequantise      power / cross into float buffers for compaction and estimation
// One class for the five files: they share the integer buffers and the counters.
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "cl/buffer.hpp"
#include "cl/context.hpp"
#include "cl/kernel.hpp"
#include "dsp/fixed_point_tables.hpp"
#include "dsp/mark_params.hpp"
#include "dsp/precision.hpp"

namespace semta::dsp {

namespace fixed_point_buffers {
inline constexpr const char* kIntegerCube = "fixed-point range cube";
inline constexpr const char* kRangeExponents = "fixed-point range exponents";
inline constexpr const char* kRangeScratch = "fixed-point range scratch";
inline constexpr const char* kDopplerCube = "fixed-point doppler cube";
inline constexpr const char* kDopplerExponents = "fixed-point doppler exponents";
inline constexpr const char* kTables = "fixed-point tables";
inline constexpr const char* kPower = "fixed-point power cube";
inline constexpr const char* kCross = "fixed-point cross cube";
inline constexpr const char* kCfarPrefix = "fixed-point cfar row sums";
inline constexpr const char* kCfarSums = "fixed-point cfar sums";
inline constexpr const char* kNoise = "fixed-point noise estimate";
inline constexpr const char* kCounters = "fixed-point overflow counters";
}  // namespace fixed_point_buffers

struct FixedPointBufferSpec {
  std::string name, stage, shape;
  std::size_t bytes = 0;
};

class FixedPointProcessor {
 public:
  FixedPointProcessor(cl::ClContext& ctx, FixedPointTables tables, Precision precision, bool cfar);

  // What the constructor allocates (engine::Plan lists these).
  static std::vector<FixedPointBufferSpec> buffers(const FixedPointTables& tables, Precision precision, bool cfar);

  void quantise(const cl::DeviceBuffer& channel_cube, cl::DeviceBuffer& status, cl::DeviceTimer* timer = nullptr);
  void compress_range(cl::DeviceTimer* timer = nullptr);
  void doppler(cl::DeviceTimer* timer = nullptr);
  void power(bool accumulate, cl::DeviceTimer* timer = nullptr);
  void cfar(cl::DeviceBuffer& mask, const MarkParams& mark, bool integrated, cl::DeviceTimer* timer = nullptr);
  void dequantise(cl::DeviceBuffer& power_f, cl::DeviceBuffer* cross_f, cl::DeviceTimer* timer = nullptr);

  // The sum channel after range compression and the Doppler window, [pulse][n_s], dequantised to the
  // float chain's units (run.h5's range_cube); call between compress_range and doppler.
  std::vector<std::complex<double>> read_range_output();

  // Overflow counts since the last call (read from the device, then zeroed).
  SaturationCounts take_saturations();

  const FixedPointTables& tables() const { return t_; }
  const cl::DeviceBuffer& noise_estimate() const { return noise_; }
  // The integer buffers, for the bit-exact tests.
  cl::DeviceBuffer& integer_cube() { return cube_; }
  cl::DeviceBuffer& range_exponents() { return range_exp_; }
  cl::DeviceBuffer& doppler_cube() { return doppler_; }
  cl::DeviceBuffer& doppler_exponents() { return doppler_exp_; }
  cl::DeviceBuffer& power_cube() { return power_; }
  cl::DeviceBuffer& cross_cube() { return cross_; }
  cl::DeviceBuffer& cfar_sums() { return sums_; }

 private:
  const cl::LaunchTuning& tuning() const { return ctx_.launch_tuning(); }
  cl::ClContext& ctx_;
  FixedPointTables t_;
  Precision precision_;
  cl::KernelHandle adc_, range_fft_, doppler_fft_, power_k_, dequant_, prefix_k_, detect_;
  cl::DeviceBuffer cube_, scratch_, range_exp_, doppler_, doppler_exp_, range_tw_, doppler_tw_, filter_, window_;
  cl::DeviceBuffer power_, cross_, prefix_, scale_1_, scale_k_, cells_, sums_, noise_, counters_;
};

}  // namespace semta::dsp
