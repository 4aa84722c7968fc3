#pragma once
// The tuning database's entry for one device and chain shape, in the manner
// of CLBlast's (src/database/): a typed table of launch parameters per
// kernel family, whose defaults are the constants the chain used before it
// could be tuned (cl/kernel.hpp: looping_group_size, vector_group_width, and
// the element-cube kernel's 64), so an untuned run is exactly the run it was.
//
// The one parameter is the work-group size (the first dimension; the others
// stay 1). Every tuned kernel is free of barriers and local memory, each
// work-item's output depends only on its global id, and the only atomics are
// integer ones (atomic_or of a status flag, atomic_inc of a histogram count,
// both order-independent), so any group size gives the same bits; the
// global size is rounded up to a multiple of it and every kernel guards its
// excess work-items (cl/kernel.hpp: launch). tests/kernels/launch_tuning_test
// checks the bits candidate by candidate. The compile-time shapes (the
// 16-lane vectors, EchoSynthesizer::kBlocksPerItem) are not candidates: the
// synthesis re-anchors its phase recurrence at each work-item, so another
// blocks-per-item count rounds differently.
#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace semta::cl {

// Every launch whose work-group size is tuned, grouped by kernel family
// (one kernels/<family> file and one host class each). Not tuned: the
// single-work-item kernels (scan_counts, noise_floor).
enum class TunedKernel : int {
  synthesize_echo,                                             // echo_synthesis.cl
  beamform_factorised, beamform_elements, element_cube,        // beamform.cl
  spectrum_multiply, power_cross,                              // range_doppler.cl
  cfar_row_prefix, cfar_detect,                                // cfar.cl
  count_hits, emit_hits,                                       // compact.cl
  noise_histogram, threshold_detect,                           // threshold.cl
  difference_range_taps, doppler_cross,                        // sparse_monopulse.cl
  fxp_adc,                                                     // fixed_point_adc.cl
  fxp_range_compress, fxp_doppler_fft,                         // fixed_point_fft.cl
  fxp_power, fxp_dequantise,                                   // fixed_point_power.cl
  fxp_cfar_prefix, fxp_cfar_detect,                            // fixed_point_cfar.cl
};
inline constexpr std::size_t kTunedKernelCount = 21;

// Where a kernel's default group size came from.
enum class DefaultGroup {
  looping,  // looping_group_size: 1 on a CPU, 64 on a GPU
  vector,   // vector_group_width: 8 on a CPU, 64 on a GPU
  fixed64,  // 64 on every device
  driver,   // none given: the driver chooses (a null local size)
};

struct TunedKernelInfo {
  TunedKernel kernel;
  std::string_view family;    // the kernels/ file
  std::string_view function;  // the OpenCL function name (DeviceTimer's key)
  DefaultGroup default_group;
};

// In enum order.
std::span<const TunedKernelInfo> tuned_kernels();
const TunedKernelInfo& tuned_kernel_info(TunedKernel k);
std::optional<TunedKernel> tuned_kernel_named(std::string_view function);
// The families in the order of tuned_kernels(), each once.
std::vector<std::string_view> tuned_families();

class LaunchTuning {
 public:
  // Today's constants for a CPU or a GPU device.
  explicit LaunchTuning(bool cpu_device = true);

  static std::size_t default_group_size(TunedKernel k, bool cpu_device);

  // 0: the driver chooses (a null local size).
  std::size_t group_size(TunedKernel k) const { return group_[index(k)]; }
  void set_group_size(TunedKernel k, std::size_t group) { group_[index(k)] = group; }
  // The local size to pass to launch(): {group_size, 1, 1}.
  std::array<std::size_t, 3> local(TunedKernel k) const { return {group_size(k), 1, 1}; }

  bool operator==(const LaunchTuning&) const = default;

 private:
  static std::size_t index(TunedKernel k) { return static_cast<std::size_t>(k); }
  std::array<std::size_t, kTunedKernelCount> group_{};
};

// The candidates `semta tune` measures: the driver's choice (0) and the
// powers of two 1..256 the device accepts (max_work_group_size).
std::vector<std::size_t> group_size_candidates(std::size_t max_work_group_size);

}  // namespace semta::cl
