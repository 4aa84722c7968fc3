#pragma once
// How a run's FFT backend is chosen (`--fft vkfft|clfft|fftw|auto`; README.md,
// "Devices and FFT backends"):
//
//   a name   that backend; nothing measured.
//   auto     the fastest measured for the run's layouts on this device
//            (select_fastest_backend): measured once per (device, driver,
//            layouts, libraries), then read from the cache.
//   none     (the default) a measurement already cached for these layouts,
//            made by `semta tune` or an earlier `--fft auto`, if there is
//            one; else, on a CPU device, FFTW on the mapped buffer without
//            measuring: on PoCL it is 10x faster than VkFFT or clFFT for
//            every layout measured (bench/README.md), and measuring the two
//            costs their plan compilation, ~48 s for each new FFT shape, to
//            learn nothing. On any other device the measurement runs (and is
//            cached), since there the answer is not known in advance.
// `semta tune` asks for remeasure: measured again whatever is cached.
#include <span>
#include <string>
#include <string_view>

#include "cl/fft/fastest_backend.hpp"

namespace semta::cl::fft {

enum class BackendChoiceReason {
  requested,         // --fft <name>
  measured,          // measured in this call (and cached)
  cached,            // a cached measurement
  cpu_default,       // CPU device, nothing cached: FFTW without measuring
};

struct BackendChoice {
  FftBackend backend = FftBackend::fftw;
  BackendChoiceReason reason = BackendChoiceReason::cpu_default;
  BackendSelection selection;  // timings when measured or cached
};

// "requested", "measured", "cached measurement", "CPU device: FFTW without measuring".
std::string_view describe(BackendChoiceReason reason);
// "" or "auto" or a backend name (parse_backend; InputError otherwise).
bool is_backend_request(std::string_view request);

// `request`: "" (the default), "auto", or a backend name. Throws InputError
// for another request, FftError when a measurement finds no usable backend.
BackendChoice choose_backend(ClContext& ctx, std::span<const FftLayout> layouts, std::string_view request,
                             const BackendSelectionOptions& options = {});

}  // namespace semta::cl::fft
