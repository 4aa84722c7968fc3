// Batched campaign trials (engine::Session::run_batch): per-trial wall and
// CPU time of 16 one-unit trials (0.4 s each, tracker-steered) run B at a
// time on one DeviceChain of B slots, against B = 1 (the trials one by one through
// Session::run, today's campaign) in the same process and sitting. The
// session is built and warmed before timing, as a campaign's is after its
// first trial. CPU time is the process's (PoCL's and FFTW's threads
// included): the honest figure on a shared machine. SEMTA_BENCH_DEVICE and
// SEMTA_BENCH_FFT (default fftw) pick the device and backend (scripts/gpu_check.sh).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "engine/session.hpp"
#include "scenario/loader.hpp"

namespace {
using namespace semta;

constexpr int kTrials = 16;

std::vector<scenario::Scene> trial_scenes() {
  std::vector<scenario::Scene> s;
  for (int t = 0; t < kTrials; ++t)
    s.push_back(scenario::load_default_scene({"multi.num_receivers=1", "multi.simulation_time=0.4", "simulation.seed=5",
                                              "simulation.trial=" + std::to_string(t)}));
  return s;
}

void BM_CampaignBatch(benchmark::State& state) {
  const int slots = static_cast<int>(state.range(0));
  const auto scenes = trial_scenes();
  const char* device = std::getenv("SEMTA_BENCH_DEVICE");
  const char* fft = std::getenv("SEMTA_BENCH_FFT");
  engine::Session session(device ? device : "", std::string(fft ? fft : "fftw"));
  int reported = 0;
  auto count = [&](std::size_t, engine::RunReport&&) { ++reported; };
  session.run_batch({scenes.front()}, slots, {}, count);  // builds the chains, plans and programs
  if (slots > 1) session.run_batch({scenes[0], scenes[1]}, slots, {}, count);  // and the batch
  for (auto _ : state) session.run_batch(scenes, slots, {}, count);
  state.counters["trial_s"] = benchmark::Counter(static_cast<double>(kTrials) * state.iterations(),
                                                 benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetLabel(slots == 1 ? "B=1: trials one by one (Session::run)" : "B=" + std::to_string(slots));
}
BENCHMARK(BM_CampaignBatch)
    ->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Arg(16)
    ->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime()->MeasureProcessCPUTime();

}  // namespace
