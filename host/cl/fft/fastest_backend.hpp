#pragma once
// The default FFT backend is the fastest one this device has for the
// layouts a run will use, measured, not guessed: each candidate plans every
// layout (a backend that cannot is skipped, with the reason kept), runs
// `warmup` untimed forward + inverse pairs (VkFFT and PoCL compile at first
// launch), then `repeats` timed pairs, each ended by clFinish; the median of
// each layout is summed. The rounds are interleaved across candidates so
// that load from other processes falls on all of them alike. The decision and the timings are cached on disk
// keyed by (platform, device, driver version, layouts with their precision,
// candidates, library versions), so every later run with the same key makes
// the same choice without measuring. Whether to measure at all is
// backend_choice.hpp's business.
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "cl/fft/fft_plan.hpp"

namespace semta::cl::fft {

struct BackendTiming {
  FftBackend backend = FftBackend::vkfft;
  bool available = false;
  double seconds = 0;  // sum over layouts of the median forward + inverse time
  std::string reason;  // why it is not available (the planning error)
};

struct BackendSelection {
  FftBackend backend = FftBackend::vkfft;
  bool measured = false;  // false: the decision was read from the cache
  std::vector<BackendTiming> timings;
  std::filesystem::path cache_file;  // empty when there is no cache directory
};

// vkfft, clfft, fftw; without clfft in an AddressSanitizer build where clFFT
// cannot run cleanly (see sanitizer.hpp).
std::vector<FftBackend> default_candidates();

struct BackendSelectionOptions {
  int warmup = 2;
  int repeats = 5;
  std::filesystem::path cache_dir;  // empty: <ctx.programs().dir()>/fft
  std::vector<FftBackend> candidates = default_candidates();
  bool remeasure = false;  // ignore a cached decision, measure and cache anew (`semta tune`)
  std::function<void()> before_measuring;  // called when a measurement is about to start
};

// Throws FftError when no candidate can do every layout (the message lists
// each backend's reason) and InputError for an empty layout list.
BackendSelection select_fastest_backend(ClContext& ctx, std::span<const FftLayout> layouts,
                                        const BackendSelectionOptions& options = {});

// The cached decision for these layouts and candidates, if one was made;
// never measures.
std::optional<BackendSelection> cached_backend_selection(ClContext& ctx, std::span<const FftLayout> layouts,
                                                         const BackendSelectionOptions& options = {});

inline FftBackend fastest_backend(ClContext& ctx, std::span<const FftLayout> layouts) {
  return select_fastest_backend(ctx, layouts).backend;
}

}  // namespace semta::cl::fft
