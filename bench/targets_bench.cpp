// Several targets: echo synthesis of two targets of 32 scatterers against
// one target of 64, per element (the path several targets take), in the same
// run. Every target's scatterers are rows of one table, so the device cost
// should follow the total count (64 both times); the second target flies
// 1 km beyond the first so its returns fall in other samples of the window.
#include <benchmark/benchmark.h>

#include "bench/bench_support.hpp"
#include "dsp/echo_synthesizer.hpp"
#include "scenario/loader.hpp"
#include "sim/echo_model.hpp"
#include "sim/echo_table.hpp"
#include "sim/scene_target.hpp"

namespace {
using namespace semta;

// Arg 1: one target, n_sc = 64; arg 2: two targets, n_sc = 32 each. No specular term, so 64 rows either way.
scenario::Scene targets_scene(int targets) {
  std::vector<std::string> set = {"target.rcs.specular_on=false", "simulation.synthesis=per_element"};
  if (targets == 1) {
    set.push_back("target.rcs.n_sc=64");
    return scenario::load_default_scene(set);
  }
  set.push_back("target.rcs.n_sc=32");
  return scenario::parse_scene(R"(
[[target]]
name = "a"
[[target]]
name = "b"
[target.trajectory]
model = "linear"
pos_st = [1000.0, 0.0, 500.0]
vel_st = [0.0, -30.0, 0.0]
)",
                               "two targets", set);
}

void BM_EchoSynthesisTargets(benchmark::State& state) {
  const int n_targets = static_cast<int>(state.range(0));
  const auto scene = targets_scene(n_targets);
  const auto radar = sim::derive_radar(scene);
  const auto targets = sim::make_targets(scene, {1, 0});
  const auto unit = sim::make_units(scene.multi)[1];
  const double t0 = 2.0;
  const double steer = sim::line_of_sight(unit, targets[0].trajectory.at(t0).position).angle_rad;
  const sim::EchoModel model(radar, targets, true);
  const auto echo = model.cpi(unit, t0, steer);
  const auto table = sim::build_echo_table(echo, radar);
  auto& ctx = bench::context();
  dsp::EchoSynthesizer synth(ctx, radar, echo.tables, echo.scatterers, dsp::Precision::single);
  bench::time_synthesis(state, ctx, synth, table);
  state.counters["scatterers"] = echo.scatterers;
  state.SetLabel(n_targets == 1 ? "one target of 64 scatterers" : "two targets of 32 scatterers");
}
BENCHMARK(BM_EchoSynthesisTargets)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The host side of the same CPI: the channel model of every scatterer and the table reduction.
void BM_EchoTableTargets(benchmark::State& state) {
  const int n_targets = static_cast<int>(state.range(0));
  const auto scene = targets_scene(n_targets);
  const auto radar = sim::derive_radar(scene);
  const auto targets = sim::make_targets(scene, {1, 0});
  const auto unit = sim::make_units(scene.multi)[1];
  const sim::EchoModel model(radar, targets, true);
  const double steer = sim::line_of_sight(unit, targets[0].trajectory.at(2.0).position).angle_rad;
  for (auto _ : state) benchmark::DoNotOptimize(sim::build_echo_table(model.cpi(unit, 2.0, steer), radar));
  state.SetLabel(n_targets == 1 ? "one target of 64 scatterers" : "two targets of 32 scatterers");
}
BENCHMARK(BM_EchoTableTargets)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
