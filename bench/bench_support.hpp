#pragma once
// Shared pieces of the benchmarks: the device context, the default scene's
// radar, peak RSS and a measured FMA peak of the device.
#include <sys/resource.h>

#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "cl/buffer.hpp"
#include "cl/context.hpp"
#include "cl/kernel.hpp"
#include "dsp/echo_synthesizer.hpp"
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

// The detectors' benchmark input: an n_p x n_s power cube of fixed
// pseudo-random values in [0.5, 1.5) (Knuth's multiplicative hash, so every
// run and every detector sees the same cells), a zeroed hit mask and status word.
struct PowerCube {
  cl::DeviceBuffer power, mask, status;
  PowerCube(cl::ClContext& ctx, int n_p, int n_s)
      : power(ctx, static_cast<std::size_t>(n_p) * n_s * 4, "power"),
        mask(ctx, static_cast<std::size_t>(n_p) * n_s * 4, "mask"),
        status(ctx, 4, "status") {
    const std::size_t cells = static_cast<std::size_t>(n_p) * n_s;
    std::vector<float> p(cells);
    for (std::size_t i = 0; i < cells; ++i) p[i] = static_cast<float>((i * 2654435761u) % 1000) * 1e-3f + 0.5f;
    power.write<float>(ctx.queue(), p);
    mask.fill_zero(ctx.queue());
    status.fill_zero(ctx.queue());
  }
};

// Echo synthesis of one CPI's table per iteration, after one untimed warm-up
// launch; sets the device_ms_per_cpi counter from the launches' profiling events.
inline void time_synthesis(benchmark::State& state, cl::ClContext& ctx, dsp::EchoSynthesizer& synth,
                           const sim::EchoTable& table) {
  cl::DeviceTimer timer;
  synth.synthesize(table);
  ctx.finish();
  for (auto _ : state) {
    synth.synthesize(table, &timer);
    ctx.finish();
  }
  timer.resolve();
  state.counters["device_ms_per_cpi"] = timer.total_seconds() * 1e3 / static_cast<double>(state.iterations());
}

}  // namespace semta::bench
