// CFAR variants and the MTI canceller, each against its baseline in the
// same run: CA / GO / OS CFAR (radar.cfar_type) on the default 64 x 2000
// cube and 21 x 13 window, and the range -> MTI -> Doppler stages against
// range -> Doppler without the canceller (radar.mti).
#include <benchmark/benchmark.h>

#include "bench/bench_support.hpp"
#include "core/signal_choices.hpp"
#include "dsp/cfar_detector.hpp"
#include "dsp/range_doppler_processor.hpp"
#include "engine/plan.hpp"
#include "scenario/loader.hpp"
#include "sim/radar_parameters.hpp"

namespace {
using namespace semta;

void BM_CfarVariant(benchmark::State& state) {
  const auto type = static_cast<CfarType>(state.range(0));
  const int n_p = 64, n_s = 2000;
  auto& ctx = bench::context();
  dsp::CfarConfig c{{2, 8, 2, 4}, 1e-6, n_s, n_p, 0, n_s - 1, 1};
  c.type = type;
  dsp::CfarDetector cfar(ctx, c, dsp::Precision::single);
  const std::size_t cells = static_cast<std::size_t>(n_p) * n_s;
  bench::PowerCube input(ctx, n_p, n_s);
  auto& [power, mask, status] = input;
  for (auto _ : state) {
    cfar.detect(power, mask, status, dsp::MarkParams{}, false);
    ctx.finish();
  }
  state.counters["ns_per_cell"] = benchmark::Counter(static_cast<double>(cells) * 1e-9,
                                                     benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  static const char* names[] = {"ca (baseline)", "go", "os"};
  state.SetLabel(std::string(names[state.range(0)]) + ", 21x13 window, 64x2000");
}
BENCHMARK(BM_CfarVariant)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();

// Range compression + (MTI) + Doppler FFT on the default scene's cube.
void BM_RangeMtiDoppler(benchmark::State& state) {
  static const char* mti[] = {"none", "two_pulse", "three_pulse"};
  const auto scene = scenario::load_default_scene({std::string("radar.mti=\"") + mti[state.range(0)] + "\""});
  const auto radar = sim::derive_radar(scene);
  auto& ctx = bench::context();
  dsp::RangeDopplerProcessor rd(ctx, radar, engine::processing_setup(scene.radar), cl::fft::FftBackend::fftw,
                                dsp::Precision::single);
  cl::DeviceBuffer cube(ctx, static_cast<std::size_t>(radar.n_p) * radar.channels * radar.n_fft * 8, "cube");
  cube.fill_zero(ctx.queue());
  for (auto _ : state) {
    rd.compress_range(cube);
    if (rd.mti_order() > 0) rd.cancel_clutter(cube);
    rd.doppler(cube);
    ctx.finish();
  }
  state.SetLabel(std::string("mti = ") + mti[state.range(0)] + (state.range(0) ? "" : " (baseline)"));
}
BENCHMARK(BM_RangeMtiDoppler)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
