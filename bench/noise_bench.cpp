// The receiver-noise stage (kernels/beamform.cl beamform_factorised: the sum
// and difference beams of a default CPI with their Philox + Box-Muller
// noise) against plain fills of the same channel cube with complex normals
// on the same device (kernels/noise_fill_test.cl, benchmarks only), each
// launch of the three alternated within one iteration so load from other
// processes falls on all alike. Device time from profiling events.
//
// Counters (ms per CPI of device time): stage_ms, fill_v16_ms (the same
// 16-lane generator, no signal, no gains), fill_scalar_ms (one work-item per
// sample, Random123 and the built-in log/sincos); Mnormals_per_s of each
// (2 n_p n_s complex normals per CPI); stage_vs_fill = fill_v16_ms /
// stage_ms, the stage's rate as a fraction of the plain fill's (the issue's
// target: >= 0.7). Arg: 0 the full path (both beams in the cube), 1 the
// default run's sparse difference beam (the difference beam unpadded beside
// the cube).
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <complex>
#include <vector>

#include "bench/bench_support.hpp"
#include "chain_abi.h"
#include "dsp/beamformer.hpp"
#include "scenario/loader.hpp"
#include "sim/array.hpp"
#include "sim/radar_parameters.hpp"

namespace {
using namespace semta;

void BM_NoiseStageVsPlainFill(benchmark::State& state) {
  const bool sparse = state.range(0) != 0;
  auto& ctx = bench::context();
  const auto scene = scenario::load_default_scene();
  const auto radar = sim::derive_radar(scene);
  const auto n_p = static_cast<std::size_t>(radar.n_p), n_fft = static_cast<std::size_t>(radar.n_fft);
  const auto channels = static_cast<std::size_t>(radar.channels);
  dsp::Beamformer bf(ctx, radar, false, false, dsp::Precision::single);
  const sim::UniformLinearArray array(radar);
  dsp::BeamSet beams{array.sum_weights(0.1), {}};
  beams.difference = array.difference_weights(beams.sum);
  const std::vector<std::complex<double>> gains(n_p * channels, {0.5, -0.25});
  cl::DeviceBuffer signal(ctx, n_p * static_cast<std::size_t>(radar.samples_padded) * 8, "echo signal");
  signal.fill_zero(ctx.queue());
  cl::DeviceBuffer cube(ctx, n_p * channels * n_fft * 8, "channel cube");
  cl::DeviceBuffer difference(ctx, n_p * static_cast<std::size_t>(radar.samples_padded) * 8, "difference beam");
  auto fill_v16 = ctx.create_kernel("noise_fill_test.cl", "noise_fill_v16");
  auto fill_scalar = ctx.create_kernel("noise_fill_test.cl", "noise_fill_scalar");
  const float scale = static_cast<float>(std::sqrt(radar.noise_power_w / 2));
  const cl_int n_s = radar.samples_per_pri, nfft = radar.n_fft, ch = radar.channels;
  const std::array<std::size_t, 3> vector_local = {cl::vector_group_width(ctx.device().is_cpu()), 1, 1};
  const std::array<std::size_t, 3> scalar_local = {ctx.device().is_cpu() ? std::size_t{16} : std::size_t{64}, 1, 1};
  cl::DeviceTimer timer;
  std::uint32_t epoch = 0;
  auto one_cpi = [&] {
    const dsp::NoiseCounter noise{{1, 0}, 0, epoch++};
    bf.form_factorised(signal, gains, beams, noise, cube, &timer,
                       sparse ? dsp::DifferenceDestination{&difference, 0} : dsp::DifferenceDestination{});
    cl::set_args(fill_v16.get(), cube, n_s, nfft, ch, scale, noise.epoch, noise.unit, noise.key.seed, noise.key.trial);
    cl::launch(ctx.queue(), fill_v16.get(), {n_fft / SEMTA_LANES, n_p, 1}, 2, &vector_local, &timer);
    cl::set_args(fill_scalar.get(), cube, n_s, nfft, ch, scale, noise.epoch, noise.unit, noise.key.seed,
                 noise.key.trial);
    cl::launch(ctx.queue(), fill_scalar.get(), {static_cast<std::size_t>(n_s), n_p, 1}, 2, &scalar_local, &timer);
    ctx.finish();
  };
  one_cpi();  // untimed: PoCL compiles each kernel for its local size at the first launch
  timer.resolve();
  timer.clear();
  for (auto _ : state) one_cpi();
  timer.resolve();
  const double n = static_cast<double>(state.iterations());
  const double stage = timer.seconds().at("beamform_factorised") / n;
  const double v16 = timer.seconds().at("noise_fill_v16") / n, scalar = timer.seconds().at("noise_fill_scalar") / n;
  const double normals = 2.0 * static_cast<double>(n_p) * n_s;  // complex normals per CPI
  state.counters["stage_ms"] = stage * 1e3;
  state.counters["fill_v16_ms"] = v16 * 1e3;
  state.counters["fill_scalar_ms"] = scalar * 1e3;
  state.counters["stage_Mnormals_per_s"] = normals / stage * 1e-6;
  state.counters["fill_v16_Mnormals_per_s"] = normals / v16 * 1e-6;
  state.counters["fill_scalar_Mnormals_per_s"] = normals / scalar * 1e-6;
  state.counters["stage_vs_fill"] = v16 / stage;
  state.SetLabel(sparse ? "sparse difference beam (the default run)" : "both beams in the cube");
}
BENCHMARK(BM_NoiseStageVsPlainFill)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
