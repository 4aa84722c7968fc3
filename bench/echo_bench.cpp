// Echo synthesis: time per default CPI and in-window
// scatterer-samples per second on the device, next to the fp64 reference
// loop and the device's measured FMA peak, in the same run.
#include <benchmark/benchmark.h>

#include "bench/bench_support.hpp"
#include "dsp/beamformer.hpp"
#include "dsp/echo_synthesizer.hpp"
#include "dsp/reference/echo_reference.hpp"
#include "scenario/loader.hpp"
#include "sim/echo_table.hpp"

namespace {
using namespace semta;

struct DefaultCpi {
  scenario::Scene scene = scenario::load_default_scene();
  sim::RadarParameters radar = sim::derive_radar(scene);
  sim::Trajectory trajectory{scene.trajectory};
  sim::TargetRcsModel rcs{scene.rcs, {1, 0}};
  sim::RadarUnit unit = sim::make_units(scene.multi)[0];
  double t0 = 2.0;
  double steer = sim::line_of_sight(unit, trajectory.at(t0).position).angle_rad;

  sim::CpiEcho echo(bool per_element) const { return sim::EchoModel(radar, trajectory, rcs, per_element).cpi(unit, t0, steer); }
};

std::int64_t in_window_samples(const sim::EchoTable& t) {
  std::int64_t n = 0;
  for (std::size_t i = 0; i < t.first.size(); ++i)
    if (t.amplitude[i] > 0) n += std::max(0, t.end[i] - t.first[i]);
  return n;
}

void report(benchmark::State& state, std::int64_t samples_per_iter, double flops_per_sample) {
  state.counters["scatterer_samples_per_s"] =
      benchmark::Counter(static_cast<double>(samples_per_iter), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["peak_rss_MiB"] = bench::peak_rss_mib();
  if (flops_per_sample > 0) {
    state.counters["GFLOP_per_s"] = benchmark::Counter(samples_per_iter * flops_per_sample * 1e-9,
                                                       benchmark::Counter::kIsIterationInvariantRate);
    state.counters["device_fma_peak_GFLOP_per_s"] = bench::measured_fma_peak_flops() * 1e-9;
  }
}

// Flops per in-window scatterer-sample in the kernel: argument (2 FMA),
// reduction (2), sincos (~20 counted as the polynomial's FMAs), accumulate (2).
constexpr double kKernelFlopsPerSample = 26.0;

void BM_EchoSynthesisKernel(benchmark::State& state) {
  const bool per_element = state.range(0) != 0;
  DefaultCpi cpi;
  auto& ctx = bench::context();
  const auto echo = cpi.echo(per_element);
  const auto table = sim::build_echo_table(echo, cpi.radar);
  dsp::EchoSynthesizer synth(ctx, cpi.radar, echo.tables, echo.scatterers, dsp::Precision::single);
  bench::time_synthesis(state, ctx, synth, table);
  report(state, in_window_samples(table), kKernelFlopsPerSample);
  state.SetLabel(per_element ? "per element (8 tables)" : "factorised (1 table)");
}
BENCHMARK(BM_EchoSynthesisKernel)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The whole receive cube of a default CPI: table upload, synthesis, and
// beamforming into the channel cube with receiver noise.
void BM_EchoSynthesisCpiWithNoise(benchmark::State& state) {
  const bool per_element = state.range(0) != 0;
  DefaultCpi cpi;
  auto& ctx = bench::context();
  const auto echo = cpi.echo(per_element);
  const auto table = sim::build_echo_table(echo, cpi.radar);
  dsp::EchoSynthesizer synth(ctx, cpi.radar, echo.tables, echo.scatterers, dsp::Precision::single);
  dsp::Beamformer bf(ctx, cpi.radar, per_element, false, dsp::Precision::single);
  const sim::UniformLinearArray array(cpi.radar);
  dsp::BeamSet beams{array.sum_weights(cpi.steer), {}};
  beams.difference = array.difference_weights(beams.sum);
  cl::DeviceBuffer cube(ctx, static_cast<std::size_t>(cpi.radar.n_p) * cpi.radar.channels * cpi.radar.n_fft * 8,
                        "channel cube");
  cl::DeviceTimer timer;
  std::uint32_t epoch = 0;
  for (auto _ : state) {
    synth.synthesize(table, &timer);
    if (per_element) bf.form_elements(synth.signal(), beams, {{1, 0}, 0, epoch++}, cube, &timer);
    else bf.form_factorised(synth.signal(), echo.channel_gains, beams, {{1, 0}, 0, epoch++}, cube, &timer);
    ctx.finish();
  }
  timer.resolve();
  for (const auto& [k, v] : timer.seconds()) state.counters[k + "_ms"] = v * 1e3 / static_cast<double>(state.iterations());
  report(state, in_window_samples(table), 0);
  state.SetLabel(per_element ? "per element" : "factorised");
}
BENCHMARK(BM_EchoSynthesisCpiWithNoise)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// Baseline: the fp64 reference loop on the host (one thread).
void BM_EchoSynthesisReference(benchmark::State& state) {
  const bool per_element = state.range(0) != 0;
  DefaultCpi cpi;
  const auto echo = cpi.echo(per_element);
  const auto table = sim::build_echo_table(echo, cpi.radar);
  for (auto _ : state) benchmark::DoNotOptimize(dsp::reference::synthesize_signal(echo, cpi.radar));
  report(state, in_window_samples(table), 0);
  state.SetLabel(per_element ? "fp64 reference, per element" : "fp64 reference, factorised");
}
BENCHMARK(BM_EchoSynthesisReference)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Host cost of the channel model and table reduction per CPI.
void BM_EchoTableBuild(benchmark::State& state) {
  const bool per_element = state.range(0) != 0;
  DefaultCpi cpi;
  const sim::EchoModel model(cpi.radar, cpi.trajectory, cpi.rcs, per_element);
  for (auto _ : state) benchmark::DoNotOptimize(sim::build_echo_table(model.cpi(cpi.unit, cpi.t0, cpi.steer), cpi.radar));
  state.SetLabel(per_element ? "per element" : "factorised");
}
BENCHMARK(BM_EchoTableBuild)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
