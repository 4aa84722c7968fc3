// Greatest-of and ordered-statistic CFAR kernels (kernels/cfar.cl
// cfar_go_slots, cfar_os_slots): false-alarm rate on white noise against
// the design Pfa, the fp64 references, and the refusals (the thresholds
// themselves: tests/unit/cfar_variant_threshold_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <tuple>

#include "chain_abi.h"
#include "core/errors.hpp"
#include "dsp/cfar_detector.hpp"
#include "dsp/detection_compactor.hpp"
#include "dsp/reference/cfar_variant_reference.hpp"
#include "support/device.hpp"
#include "support/false_alarm_count.hpp"

namespace {
using namespace semta;

const dsp::CfarWindow kDefaultWindow{2, 8, 2, 4};  // num_guard [2, 2], num_train [8, 4]

// A CFAR of the given type + compaction on a cube uploaded from the host.
class VariantBench {
 public:
  VariantBench(CfarType type, int n_p, int n_s, double pfa, int gate_first, int gate_last, double rank = 0.75)
      : ctx_(test::device_context()),
        cfar_(ctx_, config(type, n_p, n_s, pfa, gate_first, gate_last, rank), dsp::Precision::single),
        compactor_(ctx_, n_s, n_p, gate_first, gate_last, dsp::Precision::single),
        power_(ctx_, static_cast<std::size_t>(n_p) * n_s * 4, "power cube"),
        mask_(ctx_, static_cast<std::size_t>(n_p) * n_s * 4, "hit mask"), status_(ctx_, 4, "chain status") {
    status_.fill_zero(ctx_.queue());
  }

  std::vector<dsp::DetectedCell> run(const std::vector<float>& power) {
    power_.write<float>(ctx_.queue(), power);
    mask_.fill_zero(ctx_.queue());
    dsp::MarkParams mark;  // one CPI, no extension
    cfar_.detect(power_, mask_, status_, mark, false);
    return compactor_.compact(mask_, {&power_, nullptr, &cfar_.noise_estimate(), nullptr, 1, 1.0});
  }
  std::uint32_t status() {
    std::uint32_t s = 0;
    status_.read_bytes(ctx_.queue(), &s, 4, 0);
    return s;
  }

 private:
  static dsp::CfarConfig config(CfarType type, int n_p, int n_s, double pfa, int gate_first, int gate_last,
                                double rank) {
    dsp::CfarConfig c{kDefaultWindow, pfa, n_s, n_p, gate_first, gate_last, 1};
    c.type = type;
    c.os_rank = rank;
    return c;
  }
  cl::ClContext& ctx_;
  dsp::CfarDetector cfar_;
  dsp::DetectionCompactor compactor_;
  cl::DeviceBuffer power_, mask_, status_;
};

// False alarms on exponential noise-only cubes at Pfa = 1e-3: 400 cubes of
// 64 x 128 (3.3e6 cells; 0.5e6 within 10 range bins of an edge, where the
// window is clipped and GO's lagging or leading half shrinks or vanishes).
// Were the cells' decisions independent the count would be binomial, so it
// must lie within 4 sigma = 4 sqrt(n Pfa (1 - Pfa)) of n Pfa (about +-7 %
// interior, +-18 % edge); neighbouring cells share training cells, which
// correlates their decisions only weakly at Pfa = 1e-3 (a false alarm is
// mostly the cell's own draw), as the CA test of cfar_test.cpp relies on
// too. Fixed seeds. A CA threshold used for GO (too low) or a rank off by
// a few cells for OS misses by far more.
TEST(KernelCfarVariant, FalseAlarmRateWithinFourSigmaInteriorAndEdge) {
  const int n_p = 64, n_s = 128, cubes = 400, wr = 10;
  const double pfa = 1e-3;
  for (auto [type, rank, name] : {std::tuple{CfarType::go, 0.75, "GO"}, std::tuple{CfarType::os, 0.75, "OS"},
                                  std::tuple{CfarType::os, 0.5, "OS median"}}) {
    VariantBench bench(type, n_p, n_s, pfa, 0, n_s - 1, rank);
    test::expect_false_alarms_within_four_sigma([&](const std::vector<float>& cube) { return bench.run(cube); },
                                                n_p, n_s, cubes, wr, pfa, 31, name);
    EXPECT_EQ(bench.status(), 0u);
  }
}

// Against the fp64 references on a cube with targets of very different
// strength (up to 120 dB), gated away from the ends and at them: the same
// detected cells; OS's order statistic is a copy of one float cell, so its
// noise matches to a double's rounding of x / H stored as float (6e-8); GO's
// running sums carry the 120 dB return's cancellation residue like CA's
// (cfar_test.cpp: 1e-5).
TEST(KernelCfarVariant, MatchesTheFp64Reference) {
  const int n_p = 64, n_s = 600;
  std::mt19937_64 rng(9);
  std::exponential_distribution<double> noise(1.0);
  std::vector<float> cube(static_cast<std::size_t>(n_p) * n_s);
  for (auto& v : cube) v = static_cast<float>(noise(rng));
  for (auto [d, r, gain] : {std::tuple{10, 300, 1e3}, std::tuple{63, 301, 1e12}, std::tuple{0, 598, 30.0},
                            std::tuple{32, 2, 1e6}, std::tuple{33, 12, 50.0}})
    cube[static_cast<std::size_t>(d) * n_s + r] = static_cast<float>(gain);
  const std::vector<double> wide(cube.begin(), cube.end());
  for (auto [first, last] : {std::pair{0, n_s - 1}, std::pair{37, 511}}) {
    for (auto type : {CfarType::go, CfarType::os}) {
      VariantBench bench(type, n_p, n_s, 1e-4, first, last);
      const auto got = bench.run(cube);
      const auto want = type == CfarType::go
                            ? dsp::reference::cfar_go(wide, n_p, n_s, kDefaultWindow, 1e-4, first, last)
                            : dsp::reference::cfar_os(wide, n_p, n_s, kDefaultWindow, 1e-4, 0.75, first, last);
      const double tolerance = type == CfarType::go ? 1e-5 : 1.2e-7;
      ASSERT_EQ(got.size(), want.cells.size()) << static_cast<int>(type) << " gate " << first;
      ASSERT_GE(got.size(), 3u);
      for (std::size_t i = 0; i < got.size(); ++i) {
        EXPECT_EQ(got[i].cell, want.cells[i]);
        EXPECT_NEAR(got[i].noise / want.noise[got[i].cell], 1.0, tolerance);
        EXPECT_EQ(got[i].power, cube[got[i].cell]);
      }
    }
  }
}

TEST(KernelCfarVariant, ZeroAndConstantCubesGiveNoDetectionsAndNaNIsFlagged) {
  for (auto type : {CfarType::go, CfarType::os}) {
    VariantBench bench(type, 64, 256, 1e-6, 0, 255);
    EXPECT_TRUE(bench.run(std::vector<float>(64 * 256, 0.0f)).empty());
    EXPECT_TRUE(bench.run(std::vector<float>(64 * 256, 3.5f)).empty());
    EXPECT_EQ(bench.status(), 0u);
    std::vector<float> cube(64 * 256, 1.0f);
    cube[5 * 256 + 100] = std::nanf("");
    bench.run(cube);
    EXPECT_NE(bench.status() & SEMTA_STATUS_NONFINITE_NOISE, 0u);
  }
}

TEST(KernelCfarVariant, IncoherentSumsAreRefused) {
  auto& ctx = test::device_context();
  dsp::CfarConfig c{kDefaultWindow, 1e-6, 128, 64, 0, 127, 4};
  c.type = CfarType::go;
  dsp::CfarDetector cfar(ctx, c, dsp::Precision::single);
  cl::DeviceBuffer power(ctx, 64 * 128 * 4, "power"), mask(ctx, 64 * 128 * 4, "mask"), status(ctx, 4, "status");
  EXPECT_THROW(cfar.detect(power, mask, status, dsp::MarkParams{}, true), ConfigError);
}

}  // namespace
