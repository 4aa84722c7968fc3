#pragma once
// The two ceilings of a device's roofline, measured on it: the rate at which
// it copies memory (clEnqueueCopyBuffer, bytes read plus bytes written) and
// its fp32 FMA throughput (kernels/fma_peak.cl). semta bench
// (perf/kernel_bench.hpp) and the Google benchmarks (bench/bench_support.hpp)
// both measure them here.
#include <cstddef>
#include <vector>

#include "cl/context.hpp"

namespace semta::perf {

struct CopyMeasurement {
  std::size_t bytes = 0;        // the buffer copied
  int copies = 0;               // timed back to back
  double seconds = 0;           // mean device time of one copy (profiling events)
  double bytes_per_s = 0;       // 2 bytes / seconds: read and written
};

struct DeviceCeilings {
  std::vector<CopyMeasurement> copies;  // one per buffer size
  double copy_bytes_per_s = 0;          // the best of them
  double fma_flops = 0;                 // fp32, 2 per lane per FMA
  std::size_t fma_items = 0;
  int fma_iterations = 0;
};

// Copies of 4 MiB (a cube of the default scene's order, in a CPU's cache) and
// 64 MiB (past any cache), each timed by profiling events over at least
// `min_seconds` of copies after a warm-up.
std::vector<CopyMeasurement> measure_copy_bandwidth(cl::ClContext& ctx, double min_seconds = 0.2);

// fp32 FLOP/s of kernels/fma_peak.cl: `items` work-items of 8 float16 FMA
// chains, `iterations` each, best of 10 wall-clock launches after a warm-up
// (4096 x 4096 on a CPU; a GPU needs more work-items to fill it).
double measure_fma_peak_flops(cl::ClContext& ctx, std::size_t items, int iterations);

DeviceCeilings measure_device_ceilings(cl::ClContext& ctx);

}  // namespace semta::perf
