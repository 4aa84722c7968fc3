// The fixed-point kernels (kernels/fixed_point_*.cl) against the bit-true C++
// model (host/dsp/reference/fixed_point_reference.hpp): every stage must
// agree bit for bit, overflow counters included, on random inputs and on the
// edge cases (all zero, full scale, alternating signs, saturating input),
// for several formats and options. Each stage is fed the kernel's own
// previous output, so a mismatch names the stage that broke.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dsp/fixed_point_processor.hpp"
#include "dsp/reference/fixed_point_reference.hpp"
#include "scenario/loader.hpp"
#include "sim/radar_parameters.hpp"
#include "support/device.hpp"
#include "engine/plan.hpp"

namespace {
using namespace semta;
namespace fxp = dsp::reference::fxp;

// A small radar: n_s = 200, 20-sample pulse (N = 256), n_p = 16, two channels.
const std::vector<std::string> kSmall = {"radar.t_p=1e-6", "radar.prf=100000.0", "radar.n_p=16",
                                         "radar.rng_limits=[100.0, 1400.0]"};

enum class Input { random, zero, full_scale, alternating, saturating };

std::string name(Input i) {
  switch (i) {
    case Input::random: return "random";
    case Input::zero: return "all zero";
    case Input::full_scale: return "full scale";
    case Input::alternating: return "alternating signs";
    default: return "saturating";
  }
}

struct Case {
  std::vector<std::string> options;  // [fixed_point] overrides
  Input input;
};

std::vector<float> make_input(const dsp::FixedPointTables& t, Input kind, unsigned seed) {
  const std::size_t rows = static_cast<std::size_t>(t.n_p) * t.channels;
  std::vector<float> x(2 * rows * static_cast<std::size_t>(t.source_row), 0.0f);
  const double fs = std::ldexp(1.0, t.config.adc_bits - 1) / t.adc_gain;  // amplitude of ADC full scale
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double sigma = fs * std::pow(10.0, t.config.adc_noise_dbfs / 20);
  for (std::size_t row = 0; row < rows; ++row)
    for (int i = 0; i < t.n_s; ++i)
      for (int part = 0; part < 2; ++part) {
        double v = 0;
        switch (kind) {
          case Input::random: v = sigma * normal(rng) + (i == 40 ? 0.05 * fs : 0.0); break;
          case Input::zero: break;
          case Input::full_scale: v = fs; break;
          case Input::alternating: v = ((i + part) % 2 ? -1.0 : 1.0) * fs; break;
          case Input::saturating: v = 4 * fs * normal(rng); break;
        }
        x[2 * (row * static_cast<std::size_t>(t.source_row) + static_cast<std::size_t>(i)) + part] =
            static_cast<float>(v);
      }
  return x;
}

template <typename T>
std::vector<T> read(cl::ClContext& ctx, const cl::DeviceBuffer& b) {
  return b.read_all<T>(ctx.queue());
}

void expect_counts(const dsp::SaturationCounts& device, const dsp::SaturationCounts& model, const std::string& what) {
  for (int i = 0; i < dsp::kFxpStages; ++i)
    EXPECT_EQ(device[i], model[i]) << what << ": overflow counter of " << dsp::kFxpStageNames[i];
}

class KernelFixedPoint : public ::testing::TestWithParam<Case> {};

TEST_P(KernelFixedPoint, EveryStageMatchesTheModelBitForBit) {
  auto& ctx = test::device_context();
  std::vector<std::string> overrides = kSmall;
  for (const auto& o : GetParam().options) overrides.push_back("fixed_point." + o);
  const auto scene = scenario::load_default_scene(overrides);
  const auto radar = sim::derive_radar(scene);
  const auto tables = dsp::make_fixed_point_tables(engine::fixed_point_config(scene.fixed_point), radar, engine::processing_setup(scene.radar));
  ASSERT_EQ(tables.n_range, 256);
  const std::string what = ::testing::PrintToString(GetParam().options) + ", " + name(GetParam().input);

  dsp::FixedPointProcessor proc(ctx, tables, dsp::Precision::single, true);
  const auto x = make_input(tables, GetParam().input, 7);
  cl::DeviceBuffer cube(ctx, x.size() * sizeof(float), "channel cube"), status(ctx, 4, "chain status");
  cube.write<float>(ctx.queue(), x);
  status.fill_zero(ctx.queue());

  // ADC.
  dsp::SaturationCounts model{};
  proc.quantise(cube, status);
  const auto adc = read<std::int32_t>(ctx, proc.integer_cube());
  EXPECT_EQ(adc, fxp::adc(std::span<const float>(x), tables, model)) << what << ": adc";
  expect_counts(proc.take_saturations(), model, what + " adc");

  // Range compression: FFT, filter, inverse FFT, renormalise + window.
  model = {};
  proc.compress_range();
  auto range = adc;
  std::vector<int> range_exp;
  fxp::range_compress(range, range_exp, tables, model);
  const auto out = fxp::range_output(range, range_exp, tables, model);
  EXPECT_EQ(read<std::int32_t>(ctx, proc.integer_cube()), range) << what << ": range compression";
  EXPECT_EQ(read<std::int32_t>(ctx, proc.range_exponents()), range_exp) << what << ": range exponents";
  EXPECT_EQ(read<std::int32_t>(ctx, proc.doppler_cube()), out.doppler_input) << what << ": range output";
  expect_counts(proc.take_saturations(), model, what + " range");

  // Doppler FFT.
  model = {};
  proc.doppler();
  auto doppler = read<std::int32_t>(ctx, proc.doppler_cube());
  auto doppler_in = out.doppler_input;
  std::vector<int> doppler_exp;
  fxp::doppler_fft(doppler_in, doppler_exp, tables, model);
  EXPECT_EQ(doppler, doppler_in) << what << ": doppler fft";
  EXPECT_EQ(read<std::int32_t>(ctx, proc.doppler_exponents()), doppler_exp) << what << ": doppler exponents";
  expect_counts(proc.take_saturations(), model, what + " doppler");

  // Power, written then accumulated (incoherent integration).
  std::vector<std::uint32_t> power;
  std::vector<std::int32_t> cross;
  for (bool accumulate : {false, true}) {
    model = {};
    proc.power(accumulate);
    fxp::power(doppler, doppler_exp, tables, accumulate, power, cross, model);
    EXPECT_EQ(read<std::uint32_t>(ctx, proc.power_cube()), power) << what << ": power, accumulate " << accumulate;
    EXPECT_EQ(read<std::int32_t>(ctx, proc.cross_cube()), cross) << what << ": cross, accumulate " << accumulate;
    expect_counts(proc.take_saturations(), model, what + " power");
  }

  // CFAR on the accumulated power, one-CPI and integrated thresholds; mask bit 0 = detected.
  for (bool integrated : {false, true}) {
    model = {};
    cl::DeviceBuffer mask(ctx, power.size() * 4, "hit mask");
    mask.fill_zero(ctx.queue());
    dsp::MarkParams mark;
    mark.compensate = 0;
    proc.cfar(mask, mark, integrated);
    const auto res = fxp::cfar(power, tables, integrated, model);
    const auto m = read<std::uint32_t>(ctx, mask);
    std::size_t mismatched = 0;
    for (std::size_t i = 0; i < m.size(); ++i) mismatched += (m[i] != 0) != (res.detected[i] != 0);
    EXPECT_EQ(mismatched, 0u) << what << ": cfar detections, integrated " << integrated;
    const auto sums = read<std::uint32_t>(ctx, proc.cfar_sums());
    std::size_t sum_mismatch = 0;
    for (int d = 0; d < tables.n_p; ++d)
      for (int r = tables.gate_first; r <= tables.gate_last; ++r) {
        const std::size_t i = static_cast<std::size_t>(d) * tables.n_s + r;
        sum_mismatch += sums[i] != res.sums[i];
      }
    EXPECT_EQ(sum_mismatch, 0u) << what << ": cfar sums";
    expect_counts(proc.take_saturations(), model, what + " cfar");
  }
  EXPECT_EQ(read<std::uint32_t>(ctx, status)[0], 0u);
}

std::vector<Case> cases() {
  const std::vector<std::vector<std::string>> configs = {
      {},                                                                        // defaults: BFP, nearest, saturate
      {"fft_scaling=\"per_stage\"", "rounding=\"truncate\"", "overflow=\"wrap\""},
      {"adc_bits=8", "fft_data_word=12", "fft_data_fraction=7", "fft_twiddle_word=10", "fft_twiddle_fraction=9",
       "power_word=16", "power_fraction=4", "cfar_sum_word=16", "cfar_sum_fraction=0", "overflow=\"wrap\""},
      {"adc_bits=16", "fft_data_word=32", "fft_data_fraction=24", "fft_twiddle_word=32", "fft_twiddle_fraction=31",
       "range_filter_word=32", "range_filter_fraction=31", "power_word=32", "power_fraction=30",
       "cfar_sum_word=32", "cfar_sum_fraction=26"},
  };
  std::vector<Case> c;
  for (const auto& cfg : configs)
    for (Input in : {Input::random, Input::zero, Input::full_scale, Input::alternating, Input::saturating})
      c.push_back({cfg, in});
  return c;
}

INSTANTIATE_TEST_SUITE_P(KernelFixedPointFormats, KernelFixedPoint, ::testing::ValuesIn(cases()));

// The kernels work in lanes of 8 and do the last n_s % 8 range bins (ADC, range output, Doppler
// FFT, CFAR columns) one by one: n_s = 215 reaches those paths, which n_s = 200 does not. Whole
// chain against the model, the narrow (32-bit lanes) and the wide formats, random and saturating input.
TEST(KernelFixedPointTails, RangeBinsBeyondTheLastFullLaneMatchTheModel) {
  auto& ctx = test::device_context();
  for (const std::vector<std::string>& formats :
       {std::vector<std::string>{},
        std::vector<std::string>{"fixed_point.fft_data_word=32", "fixed_point.fft_data_fraction=24",
                                 "fixed_point.fft_twiddle_word=32", "fixed_point.fft_twiddle_fraction=31",
                                 "fixed_point.overflow=\"wrap\"", "fixed_point.rounding=\"truncate\""}})
    for (Input input : {Input::random, Input::saturating}) {
      std::vector<std::string> overrides = {"radar.t_p=1e-6", "radar.prf=93000.0", "radar.n_p=16",
                                            "radar.rng_limits=[100.0, 1400.0]"};
      overrides.insert(overrides.end(), formats.begin(), formats.end());
      const auto scene = scenario::load_default_scene(overrides);
      const auto radar = sim::derive_radar(scene);
      const auto t = dsp::make_fixed_point_tables(engine::fixed_point_config(scene.fixed_point), radar, engine::processing_setup(scene.radar));
      ASSERT_NE(t.n_s % 8, 0);
      const std::string what = ::testing::PrintToString(formats) + ", " + name(input);
      dsp::FixedPointProcessor proc(ctx, t, dsp::Precision::single, true);
      const auto x = make_input(t, input, 5);
      cl::DeviceBuffer cube(ctx, x.size() * sizeof(float), "channel cube"), status(ctx, 4, "chain status");
      cube.write<float>(ctx.queue(), x);
      status.fill_zero(ctx.queue());
      dsp::SaturationCounts model{};
      proc.quantise(cube, status);
      proc.compress_range();
      proc.doppler();
      proc.power(false);
      cl::DeviceBuffer mask(ctx, static_cast<std::size_t>(t.n_p) * t.n_s * 4, "hit mask");
      mask.fill_zero(ctx.queue());
      dsp::MarkParams mark;
      mark.compensate = 0;
      proc.cfar(mask, mark, false);

      auto cube_i = fxp::adc(std::span<const float>(x), t, model);
      std::vector<int> range_exp, doppler_exp;
      fxp::range_compress(cube_i, range_exp, t, model);
      auto out = fxp::range_output(cube_i, range_exp, t, model);
      fxp::doppler_fft(out.doppler_input, doppler_exp, t, model);
      std::vector<std::uint32_t> power;
      std::vector<std::int32_t> cross;
      fxp::power(out.doppler_input, doppler_exp, t, false, power, cross, model);
      const auto res = fxp::cfar(power, t, false, model);
      EXPECT_EQ(read<std::int32_t>(ctx, proc.integer_cube()), cube_i) << what << ": range compression";
      EXPECT_EQ(read<std::int32_t>(ctx, proc.doppler_cube()), out.doppler_input) << what << ": doppler fft";
      EXPECT_EQ(read<std::int32_t>(ctx, proc.doppler_exponents()), doppler_exp) << what << ": doppler exponents";
      EXPECT_EQ(read<std::uint32_t>(ctx, proc.power_cube()), power) << what << ": power";
      const auto m = read<std::uint32_t>(ctx, mask);
      std::size_t mismatched = 0;
      for (std::size_t i = 0; i < m.size(); ++i) mismatched += (m[i] != 0) != (res.detected[i] != 0);
      EXPECT_EQ(mismatched, 0u) << what << ": cfar detections";
      expect_counts(proc.take_saturations(), model, what);
    }
}

// The edge cases must reach what they are meant to: a saturating input
// overflows the ADC; the all-zero input gives an all-zero power cube.
TEST(KernelFixedPointEdges, SaturatingInputIsCountedAndZeroStaysZero) {
  const auto scene = scenario::load_default_scene(kSmall);
  const auto radar = sim::derive_radar(scene);
  const auto t = dsp::make_fixed_point_tables(engine::fixed_point_config(scene.fixed_point), radar, engine::processing_setup(scene.radar));
  dsp::SaturationCounts sat{};
  const auto big = make_input(t, Input::saturating, 3);
  fxp::adc(std::span<const float>(big), t, sat);
  EXPECT_GT(sat[0], 1000u);
  sat = {};
  auto zero = fxp::adc(std::span<const float>(make_input(t, Input::zero, 3)), t, sat);
  std::vector<int> e;
  fxp::range_compress(zero, e, t, sat);
  auto out = fxp::range_output(zero, e, t, sat);
  fxp::doppler_fft(out.doppler_input, e, t, sat);
  std::vector<std::uint32_t> p;
  std::vector<std::int32_t> c;
  fxp::power(out.doppler_input, e, t, false, p, c, sat);
  EXPECT_EQ(std::count(p.begin(), p.end(), 0u), static_cast<long>(p.size()));
  for (auto s : sat) EXPECT_EQ(s, 0u);
}

}  // namespace
