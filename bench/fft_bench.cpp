// FFT backends on the chain's shapes, each next to FFTW on plain host memory
// measured in the same run (the baseline: 2 threads, FFTW_MEASURE).
//
//   BM_FftCpi/<backend>         one CPI's FFTs on the channel cube 64 pulses x
//                               2 channels x n_fft = 2205: range forward +
//                               inverse over 128 rows, then the Doppler FFT of
//                               length 64 over 4410 columns (strided)
//   BM_FftCpi/default           the same with fastest_backend()'s choice
//   BM_FftBatch256x4096/<b>     256 forward transforms of length 4096
//   BM_FftRangeLength/<b>/<n>   range forward + inverse over 128 rows for the
//                               n_fft candidates 2205, 2240, 2250, 4096
//   BM_FftVkfftTuning/<knob>    BM_FftCpi on VkFFT with one tuning knob changed
//
// GFLOP/s counts 5 N log2 N per complex transform (benchFFT's convention),
// so for BM_FftRangeLength compare the time, not the rate: a longer padded
// length does more flops for the same CPI. Times are wall clock (the work
// runs on PoCL's or FFTW's threads) and include clFinish; the input is
// rewritten, untimed, before each iteration so magnitudes stay bounded.
//
// Run: semta_bench --benchmark_filter=Fft --benchmark_min_time=0.2
//      --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
// (on a shared machine add --benchmark_enable_random_interleaving=true and
// more repetitions, and read the "min" rows).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <complex>
#include <cstdlib>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "cl/buffer.hpp"
#include "cl/context.hpp"
#include "cl/device.hpp"
#include "cl/fft/clfft_library.hpp"
#include "cl/fft/fastest_backend.hpp"
#include "cl/fft/fft_plan.hpp"
#include "cl/fft/fftw_host_plan.hpp"
#include "cl/fft/vkfft_plan.hpp"
#include "core/errors.hpp"

namespace {

using namespace semta::cl;
using namespace semta::cl::fft;
using cf = std::complex<float>;

constexpr std::size_t kPulses = 64, kChannels = 2, kNfft = 2205;
constexpr int kBaselineThreads = 2;

FftLayout range_layout(std::size_t n_fft) { return {kPulses * kChannels, n_fft, FftAxis::contiguous, false}; }
FftLayout doppler_layout(std::size_t n_fft) { return {kPulses, kChannels * n_fft, FftAxis::strided, false}; }

std::vector<cf> input(std::size_t n) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<float> u(-0.5f, 0.5f);
  std::vector<cf> x(n);
  for (auto& v : x) v = {u(rng), u(rng)};
  return x;
}

// The benchmark process's OpenCL context and the plans made so far: google
// benchmark calls each function several times (iteration estimate, then each
// repetition), and a plan is made once and reused, as in the engine.
struct BenchEnv {
  // Taken first, so clFFT's own statics (made at its first setup) are
  // destroyed after this object's plans, not before (clFFT warns otherwise).
  std::shared_ptr<ClfftLibrary> clfft = ClfftLibrary::acquire();
  ClContext ctx{select_device(std::getenv("SEMTA_BENCH_DEVICE") ? std::getenv("SEMTA_BENCH_DEVICE") : "")};
  std::map<std::string, std::unique_ptr<FftPlan>> plans;
  std::map<std::string, std::unique_ptr<FftwHostPlan>> host_plans;

  FftPlan& plan(FftBackend b, const FftLayout& l, const VkfftTuning* tuning = nullptr) {
    const std::string key = std::string(backend_name(b)) + l.key() + (tuning ? tuning->key() : "");
    auto& slot = plans[key];
    if (!slot) slot = tuning ? std::make_unique<VkfftPlan>(ctx, l, *tuning) : make_fft_plan(ctx, b, l);
    return *slot;
  }
  FftwHostPlan& host_plan(const FftLayout& l) {
    auto& slot = host_plans[l.key()];
    if (!slot) slot = std::make_unique<FftwHostPlan>(l, kBaselineThreads, ctx.programs().dir() / "fft");
    return *slot;
  }
};

BenchEnv& env() {
  static BenchEnv e;
  return e;
}

void report(benchmark::State& state, double flops_per_iteration) {
  state.counters["GFLOP/s"] =
      benchmark::Counter(flops_per_iteration * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
}

// One step of a device benchmark: a plan and a direction.
struct Step {
  FftPlan* plan;
  FftDirection direction;
};

void run_device(benchmark::State& state, const std::vector<Step>& steps, const FftLayout& data_layout) {
  auto& ctx = env().ctx;
  const auto x = input(data_layout.rows * data_layout.cols);
  DeviceBuffer buf(ctx, data_layout.bytes(), "fft bench data");
  double flops = 0;
  for (const auto& s : steps) flops += s.plan->layout().flops();
  // Untimed first launch: PoCL compiles a kernel's work-group function then.
  for (const auto& s : steps) s.plan->run(buf.get(), s.direction);
  ctx.finish();
  for (auto _ : state) {
    state.PauseTiming();
    buf.write(ctx.queue(), std::span<const cf>(x));
    ctx.finish();
    state.ResumeTiming();
    for (const auto& s : steps) s.plan->run(buf.get(), s.direction);
    ctx.finish();
  }
  report(state, flops);
}

struct HostStep {
  FftwHostPlan* plan;
  FftDirection direction;
};

// The baseline's host array is 64-byte aligned like FFTW's own allocations
// (a std::vector's 16 bytes would send an AVX build of FFTW to its slower
// unaligned plan).
void run_host(benchmark::State& state, const std::vector<HostStep>& steps, const FftLayout& data_layout) {
  const auto x = input(data_layout.rows * data_layout.cols);
  const std::size_t bytes = (x.size() * sizeof(cf) + 63) / 64 * 64;
  std::unique_ptr<cf, decltype(&std::free)> data(static_cast<cf*>(std::aligned_alloc(64, bytes)), &std::free);
  if (!data) throw semta::Error("out of host memory for the FFTW baseline");
  double flops = 0;
  for (const auto& s : steps) flops += s.plan->layout().flops();
  for (auto _ : state) {
    state.PauseTiming();
    std::copy(x.begin(), x.end(), data.get());
    state.ResumeTiming();
    for (const auto& s : steps) s.plan->execute(data.get(), s.direction);
    benchmark::DoNotOptimize(data.get());
    benchmark::ClobberMemory();
  }
  report(state, flops);
}

std::vector<Step> cpi_steps(FftPlan& range, FftPlan& doppler) {
  return {{&range, FftDirection::forward}, {&range, FftDirection::inverse}, {&doppler, FftDirection::forward}};
}

// Plans a benchmark's steps; a backend that cannot do a layout skips the
// benchmark with its reason instead of failing the run.
template <typename F>
void guarded(benchmark::State& state, F&& body) {
  try {
    body();
  } catch (const semta::Error& e) {
    state.SkipWithError(e.what());
  }
}

void BM_FftCpi(benchmark::State& state, FftBackend backend) {
  guarded(state, [&] {
    auto& e = env();
    run_device(state, cpi_steps(e.plan(backend, range_layout(kNfft)), e.plan(backend, doppler_layout(kNfft))),
               range_layout(kNfft));
  });
}

void BM_FftCpiDefault(benchmark::State& state) {
  guarded(state, [&] {
    auto& e = env();
    const std::vector<FftLayout> layouts = {range_layout(kNfft), doppler_layout(kNfft)};
    const auto sel = select_fastest_backend(e.ctx, layouts);
    state.SetLabel(std::string(backend_name(sel.backend)) + (sel.measured ? " (measured now)" : " (cached choice)"));
    run_device(state, cpi_steps(e.plan(sel.backend, layouts[0]), e.plan(sel.backend, layouts[1])), layouts[0]);
  });
}

void BM_FftCpiFftwHost(benchmark::State& state) {
  guarded(state, [&] {
    auto& e = env();
    auto& range = e.host_plan(range_layout(kNfft));
    auto& doppler = e.host_plan(doppler_layout(kNfft));
    run_host(state,
             {{&range, FftDirection::forward}, {&range, FftDirection::inverse}, {&doppler, FftDirection::forward}},
             range_layout(kNfft));
  });
}

// The default run's CPI (n_fft 2240) through FFTW on the host with both
// beams in the cube (channels 2, difference_beam = "full") or the sum beam
// alone (channels 1, "sparse"): what the sparse difference beam saves.
void BM_FftCpiFftwHostChannels(benchmark::State& state) {
  guarded(state, [&] {
    const auto channels = static_cast<std::size_t>(state.range(0));
    const std::size_t n_fft = 2240;
    const FftLayout range{kPulses * channels, n_fft, FftAxis::contiguous, false};
    const FftLayout doppler{kPulses, channels * n_fft, FftAxis::strided, false};
    auto& e = env();
    auto& r = e.host_plan(range);
    auto& d = e.host_plan(doppler);
    run_host(state, {{&r, FftDirection::forward}, {&r, FftDirection::inverse}, {&d, FftDirection::forward}}, range);
  });
}

// The Doppler FFT over every column of the range-compressed sum beam
// (n_fft = 2240) or only over the n_s = 2000 range bins that power_cross
// reads: what transforming the padding columns costs.
void BM_FftDopplerColumnsFftwHost(benchmark::State& state) {
  guarded(state, [&] {
    const FftLayout doppler{kPulses, static_cast<std::size_t>(state.range(0)), FftAxis::strided, false};
    auto& d = env().host_plan(doppler);
    run_host(state, {{&d, FftDirection::forward}}, doppler);
  });
}

const FftLayout kBatch{256, 4096, FftAxis::contiguous, false};

void BM_FftBatch256x4096(benchmark::State& state, FftBackend backend) {
  guarded(state, [&] { run_device(state, {{&env().plan(backend, kBatch), FftDirection::forward}}, kBatch); });
}

void BM_FftBatch256x4096FftwHost(benchmark::State& state) {
  guarded(state, [&] { run_host(state, {{&env().host_plan(kBatch), FftDirection::forward}}, kBatch); });
}

void BM_FftRangeLength(benchmark::State& state, FftBackend backend) {
  guarded(state, [&] {
    const auto l = range_layout(static_cast<std::size_t>(state.range(0)));
    auto& plan = env().plan(backend, l);
    run_device(state, {{&plan, FftDirection::forward}, {&plan, FftDirection::inverse}}, l);
  });
}

void BM_FftRangeLengthFftwHost(benchmark::State& state) {
  guarded(state, [&] {
    const auto l = range_layout(static_cast<std::size_t>(state.range(0)));
    auto& plan = env().host_plan(l);
    run_host(state, {{&plan, FftDirection::forward}, {&plan, FftDirection::inverse}}, l);
  });
}

void BM_FftVkfftTuning(benchmark::State& state, VkfftTuning tuning) {
  guarded(state, [&] {
    auto& e = env();
    run_device(state,
               cpi_steps(e.plan(FftBackend::vkfft, range_layout(kNfft), &tuning),
                         e.plan(FftBackend::vkfft, doppler_layout(kNfft), &tuning)),
               range_layout(kNfft));
  });
}

VkfftTuning tuned(std::uint64_t coal, std::uint64_t aim, std::uint64_t rb, bool np2, bool noreorder,
                  std::uint64_t bwb) {
  VkfftTuning t;
  t.coalesced_memory = coal;
  t.aim_threads = aim;
  t.register_boost = rb;
  t.register_boost_non_pow2 = np2;
  t.disable_reorder_four_step = noreorder;
  t.bandwidth_boost = bwb;
  return t;
}

// "min" next to mean/median/stddev: on a shared machine the fastest
// repetition is the least disturbed by other processes.
double min_of(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end()); }

}  // namespace

#define SEMTA_FFT_BENCH(...) \
  __VA_ARGS__->UseRealTime()->Unit(benchmark::kMillisecond)->ComputeStatistics("min", min_of)

SEMTA_FFT_BENCH(BENCHMARK_CAPTURE(BM_FftCpi, vkfft, FftBackend::vkfft));
SEMTA_FFT_BENCH(BENCHMARK_CAPTURE(BM_FftCpi, clfft, FftBackend::clfft));
SEMTA_FFT_BENCH(BENCHMARK_CAPTURE(BM_FftCpi, fftw_mapped, FftBackend::fftw));
SEMTA_FFT_BENCH(BENCHMARK(BM_FftCpiDefault));
SEMTA_FFT_BENCH(BENCHMARK(BM_FftCpiFftwHost));
SEMTA_FFT_BENCH(BENCHMARK(BM_FftCpiFftwHostChannels)->Arg(2)->Arg(1));
SEMTA_FFT_BENCH(BENCHMARK(BM_FftDopplerColumnsFftwHost)->Arg(2240)->Arg(2000));

SEMTA_FFT_BENCH(BENCHMARK_CAPTURE(BM_FftBatch256x4096, vkfft, FftBackend::vkfft));
SEMTA_FFT_BENCH(BENCHMARK_CAPTURE(BM_FftBatch256x4096, clfft, FftBackend::clfft));
SEMTA_FFT_BENCH(BENCHMARK_CAPTURE(BM_FftBatch256x4096, fftw_mapped, FftBackend::fftw));
SEMTA_FFT_BENCH(BENCHMARK(BM_FftBatch256x4096FftwHost));

SEMTA_FFT_BENCH(BENCHMARK_CAPTURE(BM_FftRangeLength, vkfft, FftBackend::vkfft)->Arg(2205)->Arg(2240)->Arg(2250)->Arg(4096));
SEMTA_FFT_BENCH(BENCHMARK_CAPTURE(BM_FftRangeLength, clfft, FftBackend::clfft)->Arg(2205)->Arg(2240)->Arg(2250)->Arg(4096));
SEMTA_FFT_BENCH(BENCHMARK_CAPTURE(BM_FftRangeLength, fftw_mapped, FftBackend::fftw)->Arg(2205)->Arg(2240)->Arg(2250)->Arg(4096));
SEMTA_FFT_BENCH(BENCHMARK(BM_FftRangeLengthFftwHost)->Arg(2205)->Arg(2240)->Arg(2250)->Arg(4096));

SEMTA_FFT_BENCH(BENCHMARK_CAPTURE(BM_FftVkfftTuning, default, tuned(0, 0, 0, false, false, 0)));
SEMTA_FFT_BENCH(BENCHMARK_CAPTURE(BM_FftVkfftTuning, coalesced32, tuned(32, 0, 0, false, false, 0)));
SEMTA_FFT_BENCH(BENCHMARK_CAPTURE(BM_FftVkfftTuning, coalesced256, tuned(256, 0, 0, false, false, 0)));
SEMTA_FFT_BENCH(BENCHMARK_CAPTURE(BM_FftVkfftTuning, aim_threads32, tuned(0, 32, 0, false, false, 0)));
SEMTA_FFT_BENCH(BENCHMARK_CAPTURE(BM_FftVkfftTuning, aim_threads64, tuned(0, 64, 0, false, false, 0)));
SEMTA_FFT_BENCH(BENCHMARK_CAPTURE(BM_FftVkfftTuning, aim_threads256, tuned(0, 256, 0, false, false, 0)));
SEMTA_FFT_BENCH(BENCHMARK_CAPTURE(BM_FftVkfftTuning, register_boost4, tuned(0, 0, 4, false, false, 0)));
SEMTA_FFT_BENCH(BENCHMARK_CAPTURE(BM_FftVkfftTuning, register_boost2_non_pow2, tuned(0, 0, 2, true, false, 0)));
SEMTA_FFT_BENCH(BENCHMARK_CAPTURE(BM_FftVkfftTuning, no_reorder_four_step, tuned(0, 0, 0, false, true, 0)));
SEMTA_FFT_BENCH(BENCHMARK_CAPTURE(BM_FftVkfftTuning, bandwidth_boost2, tuned(0, 0, 0, false, false, 2)));
