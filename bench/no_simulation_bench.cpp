// No-simulation mode: a no-simulation trial against a waveform-level trial of the
// default scene (3 units x 10 s), in the same run. Both on a campaign's
// footing: the waveform trial is the second run on one device session (the
// context, programs, FFT plans and buffers were built by the first), the
// no-simulation trial needs no session at all. Counters: seconds per trial of
// each and their ratio (the acceptance: >= 1000).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "core/timing.hpp"
#include "engine/session.hpp"
#include "scenario/loader.hpp"

namespace semta {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void BM_NoSimulationVsWaveformTrial(benchmark::State& state) {
  const auto waveform = scenario::load_default_scene({"simulation.trial=1"});
  const int nosim_trials = static_cast<int>(state.range(0));
  double waveform_s = 0, nosim_s = 0, detections_w = 0, detections_n = 0;
  for (auto _ : state) {
    engine::Session session("", std::nullopt);
    (void)session.run(scenario::load_default_scene({"simulation.trial=0"}), {});  // builds the session
    Stopwatch w;
    const auto wr = session.run(waveform, {});
    waveform_s = w.seconds();
    for (const auto& u : wr.result.units) detections_w += static_cast<double>(u.measurements.size());
    std::vector<double> times;
    for (int t = 0; t < nosim_trials; ++t) {
      const auto scene = scenario::load_default_scene({"simulation.no_simulation=true",
                                                       "simulation.trial=" + std::to_string(t + 1)});
      Stopwatch n;
      const auto nr = session.run(scene, {});
      times.push_back(n.seconds());
      if (t == 0)
        for (const auto& u : nr.result.units) detections_n += static_cast<double>(u.measurements.size());
    }
    nosim_s = median(times);
  }
  state.counters["waveform_s_per_trial"] = waveform_s;
  state.counters["no_simulation_s_per_trial"] = nosim_s;
  state.counters["speedup"] = waveform_s / nosim_s;
  state.counters["measurements_waveform"] = detections_w;
  state.counters["measurements_no_simulation"] = detections_n;
  state.SetLabel("default scene, 3 units x 10 s; no_simulation: median of " + std::to_string(nosim_trials) + " trials");
}
BENCHMARK(BM_NoSimulationVsWaveformTrial)->Arg(20)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// The no-simulation trial alone (what a large campaign pays per trial).
void BM_NoSimulationTrial(benchmark::State& state) {
  engine::Session session("", std::nullopt);
  int trial = 0;
  for (auto _ : state) {
    const auto scene = scenario::load_default_scene({"simulation.no_simulation=true",
                                                     "simulation.trial=" + std::to_string(++trial)});
    benchmark::DoNotOptimize(session.run(scene, {}));
  }
  state.SetLabel("default scene, 3 units x 10 s, scene loading included");
}
BENCHMARK(BM_NoSimulationTrial)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace semta
