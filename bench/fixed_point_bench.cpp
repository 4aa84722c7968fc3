// The fixed-point chain (simulation.fixed_point):
//  - BM_FixedPointSqnr: SQNR of each stage (ADC, range compression, Doppler
//    FFT = the range-Doppler cube, power) of the bit-true model against the
//    fp64 chain of the same structure, for ADC bits 8..16 and data word
//    lengths 12..24, both FFT scaling schedules. The bit-true model equals
//    the kernels bit for bit (tests/kernels/fixed_point_test.cpp), so these
//    are the kernels' numbers. Input: one default-scene CPI of receiver noise
//    at adc_noise_dbfs plus one point target, 0 dB per sample (41 dB after
//    compression and integration), 900 range bins out, 0.3 of the Doppler
//    band; both channels.
//  - BM_FixedPointCpiKernels / BM_FloatCpiKernels: one default CPI through
//    range, Doppler, power and CFAR on the device, integer against float.
#include <benchmark/benchmark.h>

#include <cmath>
#include <complex>
#include <random>

#include "bench/bench_support.hpp"
#include "cl/fft/fastest_backend.hpp"
#include "dsp/cfar_detector.hpp"
#include "dsp/fixed_point_processor.hpp"
#include "dsp/range_doppler_processor.hpp"
#include "dsp/reference/fft_reference.hpp"
#include "dsp/reference/fixed_point_reference.hpp"
#include "dsp/waveform.hpp"
#include "dsp/windows.hpp"
#include "scenario/loader.hpp"
#include "sim/radar_parameters.hpp"
#include "engine/plan.hpp"

namespace {
using namespace semta;
namespace fxp = dsp::reference::fxp;
using cd = std::complex<double>;

struct CpiInput {
  sim::RadarParameters radar;
  scenario::Scene scene;
  std::vector<double> x;  // [pulse][channel][n_fft] interleaved, simulated amplitude units
};

const CpiInput& default_cpi() {
  static const CpiInput in = [] {
    CpiInput c;
    c.scene = scenario::load_default_scene({});
    c.radar = sim::derive_radar(c.scene);
    const auto& r = c.radar;
    const double sigma = std::sqrt(r.n_ant * r.noise_power_w / 2);
    const auto h = dsp::transmit_pulse(r);
    std::mt19937 rng(11);
    std::normal_distribution<double> normal(0.0, sigma);
    const std::size_t row = static_cast<std::size_t>(r.n_fft);
    c.x.assign(2 * static_cast<std::size_t>(r.n_p) * r.channels * row, 0.0);
    const int delay = 900;
    for (int p = 0; p < r.n_p; ++p)
      for (int ch = 0; ch < r.channels; ++ch)
        for (int n = 0; n < r.samples_per_pri; ++n) {
          cd v(normal(rng), normal(rng));
          const int k = n - delay;
          if (k >= 0 && k < static_cast<int>(h.size()))
            v += (ch == 0 ? 1.0 : 0.3) * std::sqrt(2.0) * sigma * h[static_cast<std::size_t>(k)] *
                 std::polar(1.0, 2 * M_PI * 0.15 * p);
          const std::size_t at = 2 * ((static_cast<std::size_t>(p) * r.channels + ch) * row + n);
          c.x[at] = v.real();
          c.x[at + 1] = v.imag();
        }
    return c;
  }();
  return in;
}

struct Sqnr {
  double signal = 0, error = 0;
  void add(cd ref, cd fix) {
    signal += std::norm(ref);
    error += std::norm(fix - ref);
  }
  double db() const { return 10 * std::log10(signal / error); }
};

// The fp64 chain of the same structure: x g 2^(1-B), IDFT(DFT(x) Hn) with the exact Hn, times the
// exact window, DFT along pulses, |.|^2; the quantised chain is read in the same units.
void sqnr_case(benchmark::State& state, const std::vector<std::string>& overrides) {
  const auto& in = default_cpi();
  auto scene = scenario::load_default_scene(overrides);
  const auto& r = in.radar;
  const auto t = dsp::make_fixed_point_tables(engine::fixed_point_config(scene.fixed_point), r, engine::processing_setup(scene.radar));
  const auto& c = t.config;
  const int N = t.n_range, n_p = t.n_p, n_s = t.n_s, ch = t.channels;
  const std::size_t rows = static_cast<std::size_t>(n_p) * ch, src = static_cast<std::size_t>(t.source_row);
  const double to_fs = t.adc_gain / std::ldexp(1.0, c.adc_bits - 1);

  // fp64 reference.
  const auto h = dsp::transmit_pulse(r);
  const auto wr = dsp::make_window(scene.radar.r_win, h.size(), scene.radar.r_win_sll_db, scene.radar.taylor_nbar);
  std::vector<cd> H(static_cast<std::size_t>(N), 0.0);
  for (std::size_t n = 0; n < h.size(); ++n) H[n] = wr[n] * h[n];
  dsp::reference::fft(H, false);
  double max_h = 0;
  for (auto v : H) max_h = std::max(max_h, std::abs(v));
  for (auto& v : H) v = std::conj(v) / max_h;
  auto wd = dsp::doppler_window(r, engine::processing_setup(scene.radar));
  const double max_w = *std::max_element(wd.begin(), wd.end());
  std::vector<cd> adc_ref(rows * n_s), range_ref(rows * n_s), dop_ref(rows * n_s);
  for (std::size_t row = 0; row < rows; ++row) {
    std::vector<cd> v(static_cast<std::size_t>(N), 0.0);
    for (int n = 0; n < n_s; ++n) {
      v[n] = cd(in.x[2 * (row * src + n)], in.x[2 * (row * src + n) + 1]) * to_fs;
      adc_ref[row * n_s + n] = v[n];
    }
    dsp::reference::fft(v, false);
    for (int k = 0; k < N; ++k) v[k] *= H[k];
    dsp::reference::fft(v, true);
    for (int n = 0; n < n_s; ++n) range_ref[row * n_s + n] = v[n] / static_cast<double>(N);
  }
  for (int cc = 0; cc < ch; ++cc)
    for (int m = 0; m < n_s; ++m) {
      std::vector<cd> v(static_cast<std::size_t>(n_p));
      for (int p = 0; p < n_p; ++p) v[p] = range_ref[(static_cast<std::size_t>(p) * ch + cc) * n_s + m] * (wd[p] / max_w);
      dsp::reference::fft(v, false);
      for (int p = 0; p < n_p; ++p) dop_ref[(static_cast<std::size_t>(p) * ch + cc) * n_s + m] = v[p];
    }

  dsp::SaturationCounts sat{};
  for (auto _ : state) {
    sat = {};
    auto cube = fxp::adc(std::span<const double>(in.x), t, sat);
    const auto adc = cube;
    std::vector<int> e;
    fxp::range_compress(cube, e, t, sat);
    auto out = fxp::range_output(cube, e, t, sat);
    std::vector<int> de;
    fxp::doppler_fft(out.doppler_input, de, t, sat);
    std::vector<std::uint32_t> power;
    std::vector<std::int32_t> cross;
    fxp::power(out.doppler_input, de, t, false, power, cross, sat);

    const double lsb = std::ldexp(1.0, -c.data.fraction);
    Sqnr s_adc, s_range, s_dop, s_pow;
    for (std::size_t row = 0; row < rows; ++row)
      for (int n = 0; n < n_s; ++n) {
        const std::size_t a = 2 * (row * N + n), b = 2 * (row * n_s + n);
        s_adc.add(adc_ref[row * n_s + n], cd(adc[a], adc[a + 1]) * lsb);
        s_range.add(range_ref[row * n_s + n], cd(out.range[b], out.range[b + 1]) * lsb);
      }
    for (int p = 0; p < n_p; ++p) {
      const int bp = dsp::bit_reverse(p, t.log2_doppler);
      for (int cc = 0; cc < ch; ++cc)
        for (int m = 0; m < n_s; ++m) {
          const std::size_t f = 2 * ((static_cast<std::size_t>(bp) * ch + cc) * n_s + m);
          const double scale = std::ldexp(1.0, de[static_cast<std::size_t>(cc) * n_s + m] - c.data.fraction);
          s_dop.add(dop_ref[(static_cast<std::size_t>(p) * ch + cc) * n_s + m],
                    cd(out.doppler_input[f], out.doppler_input[f + 1]) * scale);
        }
    }
    for (int dd = 0; dd < n_p; ++dd) {
      const int d = (dd + n_p - n_p / 2) % n_p;
      for (int m = 0; m < n_s; ++m)
        s_pow.add(std::norm(dop_ref[static_cast<std::size_t>(d) * ch * n_s + m]),
                  power[static_cast<std::size_t>(dd) * n_s + m] * std::ldexp(1.0, -c.power.fraction));
    }
    state.counters["sqnr_adc_db"] = s_adc.db();
    state.counters["sqnr_range_db"] = s_range.db();
    state.counters["sqnr_rd_cube_db"] = s_dop.db();
    state.counters["sqnr_power_db"] = s_pow.db();
  }
  std::uint64_t total = 0;
  for (auto v : sat) total += v;
  state.counters["overflows"] = static_cast<double>(total);
}

// ADC bits 8..16 with 24-bit data (the ADC alone limits).
void BM_FixedPointSqnrAdcBits(benchmark::State& state) {
  const int bits = static_cast<int>(state.range(0));
  sqnr_case(state, {"fixed_point.adc_bits=" + std::to_string(bits), "fixed_point.fft_data_word=24",
                    "fixed_point.fft_data_fraction=19", "fixed_point.range_filter_word=24",
                    "fixed_point.range_filter_fraction=23", "fixed_point.fft_twiddle_word=24",
                    "fixed_point.fft_twiddle_fraction=23", "fixed_point.power_fraction=24"});
}
BENCHMARK(BM_FixedPointSqnrAdcBits)->DenseRange(8, 16, 1)->Iterations(1)->Unit(benchmark::kMillisecond);

// Data word W = 12..24 (data, twiddles and filter all W bits, data fraction W - 5: four bits of
// headroom over ADC full scale), 16-bit ADC; range(1): 0 per-stage shift, 1 block floating point.
void BM_FixedPointSqnrDataWord(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0));
  const bool bfp = state.range(1) != 0;
  const std::string ws = std::to_string(w), ts = std::to_string(w - 1);
  sqnr_case(state, {"fixed_point.adc_bits=16", "fixed_point.fft_data_word=" + ws,
                    "fixed_point.fft_data_fraction=" + std::to_string(w - 5), "fixed_point.range_filter_word=" + ws,
                    "fixed_point.range_filter_fraction=" + ts, "fixed_point.fft_twiddle_word=" + ws,
                    "fixed_point.fft_twiddle_fraction=" + ts, "fixed_point.power_fraction=24",
                    std::string("fixed_point.fft_scaling=") + (bfp ? "block_floating_point" : "per_stage")});
  state.SetLabel(bfp ? "block floating point" : "per-stage shift");
}
BENCHMARK(BM_FixedPointSqnrDataWord)
    ->ArgsProduct({{12, 14, 16, 18, 20, 22, 24}, {0, 1}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// A receive cube for the device benchmarks: the same CPI as the SQNR input, in fp32.
std::vector<float> cpi_as_float() {
  const auto& in = default_cpi();
  return std::vector<float>(in.x.begin(), in.x.end());
}

void BM_FixedPointCpiKernels(benchmark::State& state) {
  const auto& in = default_cpi();
  auto& ctx = bench::context();
  const auto& r = in.radar;
  const auto t = dsp::make_fixed_point_tables(engine::fixed_point_config(in.scene.fixed_point), r, engine::processing_setup(in.scene.radar));
  dsp::FixedPointProcessor proc(ctx, t, dsp::Precision::single, true);
  const auto x = cpi_as_float();
  cl::DeviceBuffer cube(ctx, x.size() * 4, "channel cube"), status(ctx, 4, "status"),
      mask(ctx, r.cells() * 4, "mask");
  cube.write<float>(ctx.queue(), x);
  status.fill_zero(ctx.queue());
  mask.fill_zero(ctx.queue());
  cl::DeviceTimer timer;
  for (auto _ : state) {
    proc.quantise(cube, status, &timer);
    proc.compress_range(&timer);
    proc.doppler(&timer);
    proc.power(false, &timer);
    proc.cfar(mask, dsp::mark_params_for(r, 0, 4, true), false, &timer);
    ctx.finish();
  }
  timer.resolve();
  for (const auto& [k, v] : timer.seconds())
    state.counters[k + "_ms"] = benchmark::Counter(v * 1e3 / static_cast<double>(state.iterations()));
  state.counters["samples_per_s"] = benchmark::Counter(static_cast<double>(r.n_p) * r.channels * r.samples_per_pri,
                                                       benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel("ADC + range (radix-2 4096) + Doppler + power + CFAR, integer");
}
BENCHMARK(BM_FixedPointCpiKernels)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_FloatCpiKernels(benchmark::State& state) {
  const auto& in = default_cpi();
  auto& ctx = bench::context();
  const auto& r = in.radar;
  const auto backend = cl::fft::fastest_backend(ctx, dsp::RangeDopplerProcessor::fft_layouts(r, dsp::Precision::single));
  dsp::RangeDopplerProcessor rd(ctx, r, engine::processing_setup(in.scene.radar), backend, dsp::Precision::single);
  const auto& s = in.scene.radar;
  dsp::CfarDetector cfar(ctx,
                         {{s.num_guard[0], s.num_train[0], s.num_guard[1], s.num_train[1]}, s.Pfa, r.samples_per_pri,
                          r.n_p, r.range_gate_first, r.range_gate_last, 4},
                         dsp::Precision::single);
  const auto x = cpi_as_float();
  cl::DeviceBuffer source(ctx, x.size() * 4, "receive cube"), cube(ctx, x.size() * 4, "channel cube"),
      power(ctx, r.cells() * 4, "power"), cross(ctx, r.cells() * 4, "cross"), status(ctx, 4, "status"),
      mask(ctx, r.cells() * 4, "mask");
  source.write<float>(ctx.queue(), x);
  status.fill_zero(ctx.queue());
  mask.fill_zero(ctx.queue());
  for (auto _ : state) {
    clEnqueueCopyBuffer(ctx.queue(), source.get(), cube.get(), 0, 0, cube.bytes(), 0, nullptr, nullptr);
    rd.compress_range(cube);
    rd.doppler(cube);
    rd.power_cross(cube, power, &cross, status, false);
    cfar.detect(power, mask, status, dsp::mark_params_for(r, 0, 4, true), false);
    ctx.finish();
  }
  state.counters["samples_per_s"] = benchmark::Counter(static_cast<double>(r.n_p) * r.channels * r.samples_per_pri,
                                                       benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(std::string("float, ") + std::string(cl::fft::backend_name(backend)) +
                 " range (2240) + Doppler + power + CFAR, incl. a device copy of the cube");
}
BENCHMARK(BM_FloatCpiKernels)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
