#include "cl/tuning/launch_tuning.hpp"

#include <algorithm>

#include "cl/kernel.hpp"

namespace semta::cl {
namespace {

using K = TunedKernel;
using D = DefaultGroup;

constexpr std::array<TunedKernelInfo, kTunedKernelCount> kKernels = {{
    {K::synthesize_echo, "echo_synthesis.cl", "synthesize_echo", D::vector},
    {K::beamform_factorised, "beamform.cl", "beamform_factorised", D::vector},
    {K::beamform_elements, "beamform.cl", "beamform_elements", D::vector},
    {K::element_cube, "beamform.cl", "element_cube", D::fixed64},
    {K::spectrum_multiply, "range_doppler.cl", "spectrum_multiply", D::vector},
    {K::power_cross, "range_doppler.cl", "power_cross", D::driver},
    {K::cfar_row_prefix, "cfar.cl", "cfar_row_prefix", D::looping},
    {K::cfar_detect, "cfar.cl", "cfar_detect", D::looping},
    {K::count_hits, "compact.cl", "count_hits", D::looping},
    {K::emit_hits, "compact.cl", "emit_hits", D::looping},
    {K::noise_histogram, "threshold.cl", "noise_histogram", D::driver},
    {K::threshold_detect, "threshold.cl", "threshold_detect", D::driver},
    {K::difference_range_taps, "sparse_monopulse.cl", "difference_range_taps", D::driver},
    {K::doppler_cross, "sparse_monopulse.cl", "doppler_cross", D::driver},
    {K::fxp_adc, "fixed_point_adc.cl", "fxp_adc", D::looping},
    {K::fxp_range_compress, "fixed_point_fft.cl", "fxp_range_compress", D::looping},
    {K::fxp_doppler_fft, "fixed_point_fft.cl", "fxp_doppler_fft", D::looping},
    {K::fxp_power, "fixed_point_power.cl", "fxp_power", D::looping},
    {K::fxp_dequantise, "fixed_point_power.cl", "fxp_dequantise", D::driver},
    {K::fxp_cfar_prefix, "fixed_point_cfar.cl", "fxp_cfar_prefix", D::looping},
    {K::fxp_cfar_detect, "fixed_point_cfar.cl", "fxp_cfar_detect", D::looping},
}};

constexpr bool in_enum_order() {
  for (std::size_t i = 0; i < kKernels.size(); ++i)
    if (static_cast<std::size_t>(kKernels[i].kernel) != i) return false;
  return true;
}
static_assert(in_enum_order(), "kKernels must list every TunedKernel once, in enum order");

}  // namespace

std::span<const TunedKernelInfo> tuned_kernels() { return kKernels; }

const TunedKernelInfo& tuned_kernel_info(TunedKernel k) { return kKernels[static_cast<std::size_t>(k)]; }

std::optional<TunedKernel> tuned_kernel_named(std::string_view function) {
  for (const auto& k : kKernels)
    if (k.function == function) return k.kernel;
  return std::nullopt;
}

std::vector<std::string_view> tuned_families() {
  std::vector<std::string_view> out;
  for (const auto& k : kKernels)
    if (std::find(out.begin(), out.end(), k.family) == out.end()) out.push_back(k.family);
  return out;
}

// The constants of cl/kernel.hpp, whose comments say how they were measured.
std::size_t LaunchTuning::default_group_size(TunedKernel k, bool cpu_device) {
  switch (tuned_kernel_info(k).default_group) {
    case DefaultGroup::looping: return looping_group_size(cpu_device);
    case DefaultGroup::vector: return vector_group_width(cpu_device);
    case DefaultGroup::fixed64: return 64;
    case DefaultGroup::driver: return 0;
  }
  return 0;
}

LaunchTuning::LaunchTuning(bool cpu_device) {
  for (const auto& k : kKernels) group_[index(k.kernel)] = default_group_size(k.kernel, cpu_device);
}

std::vector<std::size_t> group_size_candidates(std::size_t max_work_group_size) {
  std::vector<std::size_t> out{0};
  for (std::size_t g = 1; g <= 256 && g <= max_work_group_size; g *= 2) out.push_back(g);
  return out;
}

}  // namespace semta::cl
