#pragma once
// Shared pieces of the benchmarks: the device context, the default scene's
// radar, peak RSS and a measured FMA peak of the device.
#include <sys/resource.h>

#include <memory>

#include "cl/buffer.hpp"
#include "cl/context.hpp"
#include "cl/kernel.hpp"
#include "core/timing.hpp"
#include "perf/device_ceilings.hpp"

namespace semta::bench {

inline cl::ClContext& context() {
  static std::unique_ptr<cl::ClContext> ctx = std::make_unique<cl::ClContext>(cl::select_device(""));
  return *ctx;
}

inline double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

// fp32 FLOP/s of the device measured with kernels/fma_peak.cl, the same
// measurement as semta bench's ceiling (perf/device_ceilings.hpp).
inline double measured_fma_peak_flops() {
  static const double peak = perf::measure_fma_peak_flops(context(), 4096, 4096);
  return peak;
}

}  // namespace semta::bench
