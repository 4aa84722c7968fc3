// Launch tuning: each tuned kernel family's device time per frame
// of the default scene with the default work-group sizes (the constants of
// cl/kernel.hpp) and with the sizes `semta tune` picks on this device,
// measured in the same run on the same chain and the same frame.
//
// The tuned sizes come from engine::tune_launches run here, at start-up, on a
// context with a temporary cache directory (so the benchmark neither reads
// nor writes the user's tuning database). Counters: <family>_ms, the family's
// kernels' device time per frame from profiling events; process_cpu_ms, CPU
// time of the whole process (PoCL's worker threads included) per frame,
// the honest figure on a loaded machine.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <filesystem>
#include <map>
#include <memory>

#include "bench/bench_support.hpp"
#include "cl/fft/backend_choice.hpp"
#include "engine/launch_tuner.hpp"
#include "engine/plan.hpp"
#include "engine/run.hpp"
#include "scenario/loader.hpp"

namespace {
using namespace semta;

double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct TunedDefaultScene {
  scenario::Scene scene = scenario::load_default_scene();
  engine::RunSetup setup{scene};
  cl::fft::FftBackend backend;
  dsp::ChainConfig config;
  cl::LaunchTuning defaults, tuned;
  std::unique_ptr<dsp::DeviceChain> chain;
  std::unique_ptr<engine::TuningFrame> frame;

  TunedDefaultScene()
      : backend(cl::fft::choose_backend(bench::context(), engine::chain_fft_layouts(setup.plan, setup.radar), "")
                    .backend),
        config(engine::chain_config(setup, backend)),
        defaults(bench::context().device().is_cpu()),
        tuned(defaults) {
    auto& ctx = bench::context();
    const auto dir = std::filesystem::temp_directory_path() / ("semta-bench-tuning-" + std::to_string(::getpid()));
    {
      cl::ClContext scratch(ctx.device(), dir);
      tuned = engine::tune_launches(scratch, setup, backend).record.tuning;
    }
    std::filesystem::remove_all(dir);
    ctx.set_launch_tuning(defaults);
    chain = std::make_unique<dsp::DeviceChain>(ctx, config);
    frame = std::make_unique<engine::TuningFrame>(setup, *chain);
  }
};

TunedDefaultScene& tuned_default_scene() {
  static TunedDefaultScene s;
  return s;
}

std::string family_counter(std::string_view family) {
  return std::string(family.substr(0, family.find('.'))) + "_ms";
}

void BM_KernelFamiliesPerFrame(benchmark::State& state) {
  const bool use_tuned = state.range(0) != 0;
  auto& s = tuned_default_scene();
  auto& ctx = bench::context();
  ctx.set_launch_tuning(use_tuned ? s.tuned : s.defaults);
  std::map<std::string_view, double> family_s;
  const double cpu0 = process_cpu_s();
  for (auto _ : state) {
    const auto before = s.chain->timer().seconds();
    benchmark::DoNotOptimize(s.frame->process(*s.chain, s.config));
    for (const auto& [name, sec] : s.chain->timer().seconds())
      if (const auto k = cl::tuned_kernel_named(name)) {
        const auto it = before.find(name);
        family_s[cl::tuned_kernel_info(*k).family] += sec - (it == before.end() ? 0.0 : it->second);
      }
  }
  const double cpu_s = process_cpu_s() - cpu0;
  ctx.set_launch_tuning(s.defaults);
  const double n = static_cast<double>(state.iterations());
  for (const auto& [family, sec] : family_s) state.counters[family_counter(family)] = sec * 1e3 / n;
  state.counters["process_cpu_ms"] = cpu_s * 1e3 / n;
  std::string label = use_tuned ? "tuned" : "default";
  if (use_tuned) {
    std::string changed;
    for (const auto& k : cl::tuned_kernels())
      if (s.tuned.group_size(k.kernel) != s.defaults.group_size(k.kernel)) {
        const auto g = s.tuned.group_size(k.kernel);
        changed += " " + std::string(k.function) + "=" + (g ? std::to_string(g) : std::string("driver"));
      }
    label += changed.empty() ? " (= default: no kernel moved)" : ":" + changed;
  }
  state.SetLabel(label + ", " + std::to_string(s.config.radar.cpi_per_frame) + " CPIs x " +
                 std::to_string(s.config.binary + s.config.incoherent) + " integrations per frame");
}
BENCHMARK(BM_KernelFamiliesPerFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

}  // namespace
