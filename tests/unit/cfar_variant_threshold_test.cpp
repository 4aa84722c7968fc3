// The greatest-of and ordered-statistic CFAR thresholds
// (host/dsp/cfar_variant_threshold): the exact forms against Gandhi &
// Kassam's equal-halves formula, against a Monte Carlo of the detector's
// own statistic, and the training-cell halves at the edges.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "dsp/cfar_variant_threshold.hpp"

namespace {
using namespace semta;

const dsp::CfarWindow kDefaultWindow{2, 8, 2, 4};  // num_guard [2, 2], num_train [8, 4]

// Gandhi & Kassam (1988) for two halves of n cells, T = alpha / n:
// Pfa = 2 (1 + T)^-n - 2 sum_{j<n} C(n - 1 + j, j) (2 + T)^-(n + j).
double gandhi_kassam(int n, double alpha) {
  const double t = alpha / n;
  double sum = 0;
  for (int j = 0; j < n; ++j)
    sum += std::exp(std::lgamma(n + j) - std::lgamma(j + 1.0) - std::lgamma(n) - (n + j) * std::log(2 + t));
  return 2 * std::pow(1 + t, -n) - 2 * sum;
}

TEST(UnitCfarVariantThreshold, GreatestOfMatchesGandhiKassamForEqualHalves) {
  for (int n : {1, 4, 16, 112})
    for (double pfa : {1e-2, 1e-4, 1e-6, 1e-8}) {
      const double alpha = dsp::cfar_go_alpha(n, n, pfa);
      EXPECT_NEAR(dsp::cfar_go_pfa(n, n, alpha) / pfa, 1.0, 1e-9) << n << " " << pfa;
      EXPECT_NEAR(gandhi_kassam(n, alpha) / pfa, 1.0, 1e-8) << n << " " << pfa;
      // max(m1, m2) >= m1, so at the same alpha GO alarms less than CA of one
      // half: its alpha lies below that CA's.
      EXPECT_LT(alpha, dsp::cfar_alpha(n, pfa));
    }
}

TEST(UnitCfarVariantThreshold, GreatestOfWithAnEmptyHalfIsTheCaOfTheOther) {
  EXPECT_DOUBLE_EQ(dsp::cfar_go_alpha(0, 40, 1e-6), dsp::cfar_alpha(40, 1e-6));
  EXPECT_DOUBLE_EQ(dsp::cfar_go_alpha(40, 0, 1e-6), dsp::cfar_alpha(40, 1e-6));
}

// Monte Carlo of the detector statistics themselves at Pfa = 1e-2 (so that
// 1e6 draws give 1e4 false alarms): the count is binomial, within 4 sigma
// = 4 sqrt(n Pfa (1 - Pfa)) (+-4 %) of n Pfa; fixed seeds. Unequal halves
// (the clipped windows near a range edge) for GO, two ranks for OS.
TEST(UnitCfarVariantThreshold, MonteCarloFalseAlarmRateWithinFourSigma) {
  const double pfa = 1e-2;
  const int trials = 1000000;
  const double sigma = std::sqrt(trials * pfa * (1 - pfa));
  std::exponential_distribution<double> exp1(1.0);
  {
    const int n1 = 9, n2 = 24;
    const double alpha = dsp::cfar_go_alpha(n1, n2, pfa);
    std::mt19937_64 rng(21);
    int hits = 0;
    for (int t = 0; t < trials; ++t) {
      double s1 = 0, s2 = 0;
      for (int i = 0; i < n1; ++i) s1 += exp1(rng);
      for (int i = 0; i < n2; ++i) s2 += exp1(rng);
      hits += exp1(rng) > alpha * std::max(s1 / n1, s2 / n2);
    }
    EXPECT_NEAR(hits, trials * pfa, 4 * sigma) << "GO " << n1 << " + " << n2;
  }
  for (double fraction : {0.5, 0.75}) {
    const int n = 32, k = dsp::cfar_os_rank(n, fraction);
    const double alpha = dsp::cfar_os_alpha(n, k, pfa);
    std::mt19937_64 rng(22);
    std::vector<double> cells(n);
    int hits = 0;
    for (int t = 0; t < trials; ++t) {
      for (auto& v : cells) v = exp1(rng);
      std::nth_element(cells.begin(), cells.begin() + (k - 1), cells.end());
      hits += exp1(rng) > alpha * cells[static_cast<std::size_t>(k - 1)];
    }
    EXPECT_NEAR(hits, trials * pfa, 4 * sigma) << "OS k = " << k << " of " << n;
  }
}

TEST(UnitCfarVariantThreshold, OrderedStatisticMatchesRohlingsProduct) {
  for (int n : {8, 24, 248})
    for (double fraction : {0.25, 0.75, 1.0})
      for (double pfa : {1e-3, 1e-8}) {
        const int k = dsp::cfar_os_rank(n, fraction);
        const double alpha = dsp::cfar_os_alpha(n, k, pfa);
        double product = 1;
        for (int i = 0; i < k; ++i) product *= (n - i) / (n - i + alpha);
        EXPECT_NEAR(product / pfa, 1.0, 1e-9) << n << " " << k << " " << pfa;
      }
  // k = 1 is the minimum of n exponentials, itself exponential of mean 1/n:
  // Pfa = n / (n + alpha).
  EXPECT_NEAR(dsp::cfar_os_alpha(10, 1, 1e-3), 10 * (1e3 - 1), 1e-6);
  EXPECT_EQ(dsp::cfar_os_rank(248, 0.75), 186);
  EXPECT_EQ(dsp::cfar_os_rank(10, 0.01), 1);
  EXPECT_NEAR(dsp::cfar_os_mean(4, 4), 1.0 / 4 + 1.0 / 3 + 1.0 / 2 + 1.0, 1e-15);
}

TEST(UnitCfarVariantThreshold, HalvesPartitionTheWindowButTheCellsOwnRangeBin) {
  const int n_s = 100;
  for (int r : {0, 3, 10, 50, 95, 99}) {
    const auto h = dsp::cfar_go_halves(kDefaultWindow, r, n_s);
    const int all = dsp::cfar_training_cells(kDefaultWindow, r, n_s);
    EXPECT_EQ(h.lagging + h.leading, all - 2 * kDefaultWindow.train_doppler) << r;
  }
  EXPECT_EQ(dsp::cfar_go_halves(kDefaultWindow, 0, n_s).lagging, 0);
  EXPECT_EQ(dsp::cfar_go_halves(kDefaultWindow, 50, n_s).lagging, 13 * 10 - 5 * 2);
  EXPECT_EQ(dsp::cfar_go_halves(kDefaultWindow, 99, n_s).leading, 0);
}

}  // namespace
