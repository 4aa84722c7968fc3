// 2D CA-CFAR (kernels/cfar.cl) and the ordered compaction: false-alarm
// rates, degenerate cubes, exact scaling, fp64 reference (the threshold
// factors themselves: tests/unit/cfar_threshold_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "chain_abi.h"
#include "dsp/buffer_names.hpp"
#include "dsp/cfar_detector.hpp"
#include "dsp/detection_compactor.hpp"
#include "dsp/reference/cfar_reference.hpp"
#include "support/device.hpp"
#include "support/false_alarm_count.hpp"

namespace {
using namespace semta;

// A CFAR + compaction on a cube uploaded from the host.
class CfarBench {
 public:
  CfarBench(int n_p, int n_s, dsp::CfarWindow w, double pfa, int gate_first, int gate_last, int cpis = 1)
      : ctx_(test::device_context()), n_p_(n_p), n_s_(n_s),
        cfar_(ctx_, dsp::CfarConfig{w, pfa, n_s, n_p, gate_first, gate_last, cpis}, dsp::Precision::single),
        compactor_(ctx_, n_s, n_p, gate_first, gate_last, dsp::Precision::single),
        power_(ctx_, static_cast<std::size_t>(n_p) * n_s * 4, "power cube"),
        mask_(ctx_, static_cast<std::size_t>(n_p) * n_s * 4, "hit mask"), status_(ctx_, 4, "chain status") {
    mask_.fill_zero(ctx_.queue());
    status_.fill_zero(ctx_.queue());
  }

  std::vector<dsp::DetectedCell> run(const std::vector<float>& power, bool integrated = false) {
    power_.write<float>(ctx_.queue(), power);
    dsp::MarkParams mark;  // one CPI, no extension
    cfar_.detect(power_, mask_, status_, mark, integrated);
    return compactor_.compact(mask_, {&power_, nullptr, &cfar_.noise_estimate(), nullptr, 1, 1.0});
  }
  std::uint32_t status() {
    std::uint32_t s = 0;
    status_.read_bytes(ctx_.queue(), &s, 4, 0);
    return s;
  }

 private:
  cl::ClContext& ctx_;
  int n_p_, n_s_;
  dsp::CfarDetector cfar_;
  dsp::DetectionCompactor compactor_;
  cl::DeviceBuffer power_, mask_, status_;
};

const dsp::CfarWindow kDefaultWindow{2, 8, 2, 4};  // num_guard [2, 2], num_train [8, 4]

// The incoherent CFAR's false-alarm probability by a different method than
// cfar_pfa_integrated's binomial sum: conditioning on the training sum
// S ~ Gamma(N K, 1) instead, Pfa = E_S[Q(K, b S)], b = alpha / N, with
// False-alarm rate on exponential noise-only cubes: 800 cubes of 64 x 128
// (6.5e6 cells; 1.0e6 of them within 10 range bins of an edge, where the
// window is clipped). The count of false alarms in n cells is binomial;
// 4 sigma = 4 sqrt(n Pfa (1 - Pfa)).
TEST(KernelCfar, FalseAlarmRateWithinFourSigmaInteriorAndEdge) {
  const int n_p = 64, n_s = 128, cubes = 800, wr = 10;
  for (double pfa : {1e-3, 1e-4}) {
    CfarBench bench(n_p, n_s, kDefaultWindow, pfa, 0, n_s - 1);
    test::expect_false_alarms_within_four_sigma([&](const std::vector<float>& cube) { return bench.run(cube); },
                                                n_p, n_s, cubes, wr, pfa, pfa > 5e-4 ? 11 : 12, "CA");
  }
}

// The incoherent CFAR on the sum of K noise-only CPIs, cells Gamma(K, 1),
// with the alpha table of the Gamma formula (K = 2 and 4): 400 cubes of
// 64 x 128 per K (3.3e6 cells, 0.5e6 within 10 range bins of an edge, where
// the window and N are clipped), Pfa = 1e-3. The false-alarm count is
// binomial, so it must lie within 4 sigma = 4 sqrt(n Pfa (1 - Pfa)) of
// n Pfa (about +-7 % interior, +-18 % edge; a false failure has probability
// 6e-5, and the seeds are fixed). A threshold from the one-CPI formula, or
// a Gamma sum with a term missing, misses by far more.
TEST(KernelCfar, IncoherentFalseAlarmRateMatchesTheGammaFormula) {
  const int n_p = 64, n_s = 128, cubes = 400, wr = 10;
  const double pfa = 1e-3;
  for (int k : {2, 4}) {
    CfarBench bench(n_p, n_s, kDefaultWindow, pfa, 0, n_s - 1, k);
    std::mt19937_64 rng(100 + k);
    std::gamma_distribution<double> noise(k, 1.0);
    std::vector<float> cube(static_cast<std::size_t>(n_p) * n_s);
    double interior_cells = 0, edge_cells = 0, interior_hits = 0, edge_hits = 0;
    for (int c = 0; c < cubes; ++c) {
      for (auto& v : cube) v = static_cast<float>(noise(rng));
      for (const auto& hit : bench.run(cube, true)) {
        const int r = static_cast<int>(hit.cell % n_s);
        (r < wr || r >= n_s - wr ? edge_hits : interior_hits) += 1;
      }
      edge_cells += 2.0 * wr * n_p;
      interior_cells += (n_s - 2.0 * wr) * n_p;
    }
    for (auto [hits, cells, name] : {std::tuple{interior_hits, interior_cells, "interior"},
                                     std::tuple{edge_hits, edge_cells, "edge"}}) {
      const double expected = cells * pfa, sigma = std::sqrt(cells * pfa * (1 - pfa));
      EXPECT_NEAR(hits, expected, 4 * sigma) << name << " cells, K = " << k << ": " << hits << " of " << cells;
    }
  }
}

TEST(KernelCfar, ZeroAndConstantCubesGiveNoDetections) {
  CfarBench bench(64, 256, kDefaultWindow, 1e-6, 0, 255);
  EXPECT_TRUE(bench.run(std::vector<float>(64 * 256, 0.0f)).empty());
  // Documented: a constant cube is below alpha * mean whenever alpha >= 1,
  // i.e. for every Pfa <= (1 + 1/N)^-N (about 0.37).
  EXPECT_TRUE(bench.run(std::vector<float>(64 * 256, 3.5f)).empty());
  EXPECT_EQ(bench.status(), 0u);
}

TEST(KernelCfar, NaNInTheCubeIsFlagged) {
  CfarBench bench(64, 256, kDefaultWindow, 1e-6, 0, 255);
  std::vector<float> cube(64 * 256, 1.0f);
  cube[5 * 256 + 100] = std::nanf("");
  bench.run(cube);
  EXPECT_NE(bench.status() & SEMTA_STATUS_NONFINITE_NOISE, 0u);
}

// Scaling by 2^40 scales every double sum exactly: the same cells, noise x 2^40.
TEST(KernelCfar, ScalingByTwoToTheFortyGivesIdenticalDetections) {
  const int n_p = 64, n_s = 2000;
  CfarBench bench(n_p, n_s, kDefaultWindow, 1e-3, 67, 1867);
  std::mt19937_64 rng(5);
  std::exponential_distribution<double> noise(1.0);
  std::vector<float> cube(static_cast<std::size_t>(n_p) * n_s), scaled(cube.size());
  for (auto& v : cube) v = static_cast<float>(noise(rng) * 1e-13);
  cube[40 * n_s + 900] = 1e-13f * 1e12f;  // a 120 dB return
  for (std::size_t i = 0; i < cube.size(); ++i) scaled[i] = std::ldexp(cube[i], 40);
  const auto a = bench.run(cube), b = bench.run(scaled);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 50u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].cell, b[i].cell);
    EXPECT_EQ(std::ldexp(a[i].noise, 40), b[i].noise);
  }
}

// Against the fp64 reference (direct window sums) on a cube with targets of
// very different strength (up to 120 dB): the same detected cells, the same
// noise means to 1e-5 relative (fp32 storage, 6e-8, plus the running sums'
// cancellation residue of the 120 dB return, 1e12 x 2^-53 ~ 1e-4 of one noise
// cell spread over the window: measured 1.6e-6).
TEST(KernelCfar, MatchesTheFp64Reference) {
  const int n_p = 64, n_s = 2000, gate_first = 67, gate_last = 1867;
  std::mt19937_64 rng(9);
  std::exponential_distribution<double> noise(1.0);
  std::vector<float> cube(static_cast<std::size_t>(n_p) * n_s);
  for (auto& v : cube) v = static_cast<float>(noise(rng));
  for (auto [d, r, gain] : {std::tuple{10, 500, 1e3}, std::tuple{63, 501, 1e12}, std::tuple{0, 1866, 30.0},
                            std::tuple{32, 70, 1e6}})
    cube[static_cast<std::size_t>(d) * n_s + r] = static_cast<float>(gain);
  for (int k : {1, 4}) {
    CfarBench bench(n_p, n_s, kDefaultWindow, 1e-4, gate_first, gate_last, 4);
    const auto got = bench.run(cube, k == 4);
    const auto want = dsp::reference::cfar(std::vector<double>(cube.begin(), cube.end()), n_p, n_s, kDefaultWindow,
                                           1e-4, k, gate_first, gate_last);
    ASSERT_EQ(got.size(), want.cells.size()) << "K = " << k;
    for (std::size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(got[i].cell, want.cells[i]);
      EXPECT_NEAR(got[i].noise / want.noise[got[i].cell], 1.0, 1e-5);
      EXPECT_EQ(got[i].power, cube[got[i].cell]);
    }
  }
}

}  // namespace
