#pragma once
// VkFFT (OpenCL backend, VKFFT_BACKEND 3) behind FftPlan. vkFFT.h defines
// non-inline functions, so it is included by vkfft_plan.cpp only; this header
// keeps the VkFFTApplication behind a pointer.
//
// Axes: contiguous = FFTdim 1, size[0] = cols, numberBatches = rows.
// Strided = FFTdim 2, size[0] = cols (the batch dimension, omitDimension[0]
// = 1: planned by VkFFT but never executed), size[1] = rows (the transform).
// VkFFT generates and compiles its kernels at plan time. Measured on PoCL 3.1
// for 128 x 2205 with empty PoCL and semta caches: 3.8 s to plan (0.75 s of
// it compiling, the rest PoCL building the binary the cache asks for), then
// 0.45 + 0.41 s at the first forward/inverse launch (PoCL's work-group
// function); 4.7 s in all. With the binaries in semta's cache: 0.009 s to
// plan, 0.86 s in all; with PoCL's own kernel cache warm too: 0.014 s. The
// compiled binaries are therefore cached on disk, see VkfftCacheOutcome.
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "cl/fft/fft_plan.hpp"

namespace semta::cl::fft {

// VkFFT configuration knobs that change the generated kernels (all part of
// the binary cache key). 0 / false = VkFFT's own default, which it picks
// from the device's vendor id (PoCL reports the CPU's, 0x8086, and so gets
// VkFFT's Intel profile: coalescedMemory 64 B, LUT twiddles, aimThreads 128,
// registerBoost 1). bench/fft_bench.cpp (BM_FftVkfftTuning) measures the
// alternatives on the running device. On PoCL none beats the defaults beyond
// run-to-run noise: the work-group shape follows from the radix
// decomposition (2205: 147 work-items, 4096: 512, the 64-point strided pass
// 512 x 8), which these knobs leave alone.
struct VkfftTuning {
  std::uint64_t coalesced_memory = 0;  // bytes per coalesced transaction
  std::uint64_t aim_threads = 0;       // threads per work-group VkFFT aims at
  std::uint64_t register_boost = 0;    // use registers as X times extra shared memory
  bool register_boost_non_pow2 = false;
  bool disable_reorder_four_step = false;  // leave four-step results unshuffled in the temp buffer
  std::uint64_t bandwidth_boost = 0;       // performBandwidthBoost for strided axes
  std::string key() const;
};

// What happened to the compiled kernels when the plan was made.
//  compiled_and_stored  compiled; binaries written to the cache
//  loaded               binaries read from the cache, nothing compiled
//                       (never in ASan builds, see loads_cached_binaries)
//  compiled_uncached    compiled, not cacheable: no cache directory, the
//                       write failed, or the length needs Bluestein (a prime
//                       factor above 13). VkFFT 1.2.26 stores the binaries of
//                       its Bluestein chirp sub-plan with sprintf("%s"),
//                       which cuts a PoCL binary at its first NUL byte
//                       (reported upstream, github.com/DTolm/VkFFT/issues/110),
//                       so those cannot round-trip.
enum class VkfftCacheOutcome { compiled_and_stored, loaded, compiled_uncached };

class VkfftPlan final : public FftPlan {
 public:
  // cache_dir empty: <ctx.programs().dir()>/fft, itself empty (no disk
  // cache) when the context has no cache directory.
  VkfftPlan(ClContext& ctx, const FftLayout& layout, const VkfftTuning& tuning = {},
            const std::filesystem::path& cache_dir = {});
  ~VkfftPlan() override;

  VkfftCacheOutcome cache_outcome() const { return outcome_; }
  // False in AddressSanitizer builds, which store binaries but never load
  // them (VkFFT 1.2.26's loader reads one byte past its own buffer).
  static bool loads_cached_binaries();
  double plan_seconds() const { return plan_seconds_; }  // initializeVkFFT wall time
  const VkfftTuning& tuning() const { return tuning_; }

 private:
  struct App;
  void execute(cl_mem data, FftDirection direction) override;
  // Slabs back to back (slab_bytes = layout().bytes()): one launch per axis
  // for all of them, from a second application planned for that many slabs
  // (numberBatches) on first use, one per slab count met (its binaries are
  // cached like the plan's); otherwise one launch per slab.
  void execute_slabs(cl_mem data, std::size_t slabs, std::size_t slab_bytes, FftDirection direction) override;
  // Plans `app` for `slabs` copies of the layout; returns the cache outcome.
  static VkfftCacheOutcome plan(App& app, ClContext& ctx, const FftLayout& layout, std::size_t slabs,
                                const VkfftTuning& tuning, const std::filesystem::path& cache_dir,
                                double* plan_seconds);
  static void append(App& app, cl_mem data, FftDirection direction, const FftLayout& layout);

  std::unique_ptr<App> app_;
  ClContext* ctx_;
  std::filesystem::path cache_dir_;
  std::map<std::size_t, std::unique_ptr<App>> batched_;  // by slab count, planned on first use
  VkfftTuning tuning_;
  VkfftCacheOutcome outcome_ = VkfftCacheOutcome::compiled_uncached;
  double plan_seconds_ = 0;
};

// VKFFT_ERROR_UNSUPPORTED_RADIX for 3001, "VKFFT_UNKNOWN_ERROR" otherwise.
std::string_view vkfft_result_name(long code);
// VkFFTGetVersion(): 10226 for 1.2.26.
int vkfft_version();

}  // namespace semta::cl::fft
