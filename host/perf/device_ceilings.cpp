#include "perf/device_ceilings.hpp"

#include <algorithm>

#include "cl/buffer.hpp"
#include "cl/cl_error.hpp"
#include "cl/handles.hpp"
#include "cl/kernel.hpp"
#include "core/timing.hpp"

namespace semta::perf {

namespace {

double copy_seconds(cl::ClContext& ctx, const cl::DeviceBuffer& a, const cl::DeviceBuffer& b) {
  cl_event ev = nullptr;
  cl::check(clEnqueueCopyBuffer(ctx.queue(), a.get(), b.get(), 0, 0, a.bytes(), 0, nullptr, &ev), "clEnqueueCopyBuffer",
            "copy bandwidth");
  const cl::EventHandle event(ev);
  ctx.finish();
  cl_ulong start = 0, end = 0;
  cl::check(clGetEventProfilingInfo(ev, CL_PROFILING_COMMAND_START, sizeof start, &start, nullptr),
            "clGetEventProfilingInfo", "copy bandwidth");
  cl::check(clGetEventProfilingInfo(ev, CL_PROFILING_COMMAND_END, sizeof end, &end, nullptr),
            "clGetEventProfilingInfo", "copy bandwidth");
  return end > start ? static_cast<double>(end - start) * 1e-9 : 0.0;
}

}  // namespace

std::vector<CopyMeasurement> measure_copy_bandwidth(cl::ClContext& ctx, double min_seconds) {
  std::vector<CopyMeasurement> out;
  for (const std::size_t mib : {4, 64}) {
    const std::size_t bytes = mib << 20;
    if (2 * bytes > ctx.device().global_mem_bytes / 2 || bytes > ctx.device().max_alloc_bytes) continue;
    cl::DeviceBuffer a(ctx, bytes, "copy bandwidth source"), b(ctx, bytes, "copy bandwidth target");
    a.fill_zero(ctx.queue());
    b.fill_zero(ctx.queue());
    // Warm up (PoCL's threads wake, pages are mapped), then copies back to
    // back until min_seconds of device time: the mean, as a benchmark loop
    // (BM_DeviceCopyCube) measures it; a few copies alone read low.
    for (int i = 0; i < 10; ++i) (void)copy_seconds(ctx, a, b);
    CopyMeasurement m;
    m.bytes = bytes;
    int copies = 0;
    double total = 0;
    while ((total < min_seconds || copies < 10) && copies < 100000) {
      total += copy_seconds(ctx, a, b);
      ++copies;
    }
    m.copies = copies;
    m.seconds = total / copies;
    if (m.seconds > 0) m.bytes_per_s = 2.0 * static_cast<double>(bytes) / m.seconds;
    out.push_back(m);
  }
  return out;
}

double measure_fma_peak_flops(cl::ClContext& ctx, std::size_t items, int iterations) {
  cl::DeviceBuffer out(ctx, items * 4, "fma peak");
  auto k = ctx.create_kernel("fma_peak.cl", "fma_peak");
  cl::set_args(k.get(), out, iterations);
  cl::launch_1d(ctx.queue(), k.get(), items);  // warm up
  ctx.finish();
  double best = 0;
  for (int rep = 0; rep < 10; ++rep) {  // the best of 10: another process taking a core reads low
    Stopwatch w;
    cl::launch_1d(ctx.queue(), k.get(), items);
    ctx.finish();
    // 8 chains of float16 FMAs, 2 flops per lane each (kernels/fma_peak.cl).
    best = std::max(best, static_cast<double>(items) * iterations * 8 * 16 * 2 / w.seconds());
  }
  return best;
}

DeviceCeilings measure_device_ceilings(cl::ClContext& ctx) {
  DeviceCeilings c;
  c.copies = measure_copy_bandwidth(ctx);
  for (const auto& m : c.copies) c.copy_bytes_per_s = std::max(c.copy_bytes_per_s, m.bytes_per_s);
  const bool cpu = ctx.device().is_cpu();
  c.fma_items = cpu ? 4096 : std::size_t{1} << 20;
  c.fma_iterations = 4096;
  c.fma_flops = measure_fma_peak_flops(ctx, c.fma_items, c.fma_iterations);
  return c;
}

}  // namespace semta::perf
