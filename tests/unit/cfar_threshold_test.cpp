// The CA-CFAR threshold factors (host/dsp/cfar_threshold): the closed form
// for one CPI, the Gamma(K) form after incoherent integration against an
// independent quadrature, and the training-cell count at the edges.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dsp/cfar_threshold.hpp"

namespace {
using namespace semta;

const dsp::CfarWindow kDefaultWindow{2, 8, 2, 4};  // num_guard [2, 2], num_train [8, 4]

TEST(UnitCfarThreshold, AlphaMatchesTheClosedForm) {
  for (int n : {1, 8, 56, 248, 1000})
    for (double pfa : {1e-1, 1e-3, 1e-6, 1e-12, 1e-300}) {
      const double naive = n * (std::pow(pfa, -1.0 / n) - 1);
      if (std::isfinite(naive)) EXPECT_NEAR(dsp::cfar_alpha(n, pfa), naive, 1e-12 * naive) << n << " " << pfa;
      EXPECT_NEAR(dsp::cfar_pfa(n, dsp::cfar_alpha(n, pfa)) / pfa, 1.0, 1e-12) << n << " " << pfa;
      // The Gamma(K) sum (lgamma terms) at K = 1 against the one-CPI closed
      // form (log1p): two code paths for the same probability.
      const double a = dsp::cfar_alpha(n, pfa);
      if (std::isfinite(a))
        EXPECT_NEAR(dsp::cfar_pfa_integrated(n, 1, a) / dsp::cfar_pfa(n, a), 1.0, 1e-10) << n << " " << pfa;
    }
}

// Q(K, x) = exp(-x) sum_{i<K} x^i / i! the Gamma(K) tail, integrated over
// S's density by composite Simpson over NK +- 40 sqrt(NK) (the density
// beyond is below exp(-700)) with 20000 panels; the integrand is smooth on
// the scale sqrt(NK), so the quadrature error is far below 1e-10 relative.
double pfa_by_quadrature(int n, int k, double alpha) {
  const double nk = static_cast<double>(n) * k, b = alpha / n, half = 40 * std::sqrt(nk);
  const double lo = std::max(1e-300, nk - half), hi = nk + half;
  const int panels = 20000;
  const double h = (hi - lo) / panels;
  auto f = [&](double s) {
    double term = 1, tail = 1;
    for (int i = 1; i < k; ++i) {
      term *= b * s / i;
      tail += term;
    }
    return std::exp((nk - 1) * std::log(s) - s - std::lgamma(nk) - b * s) * tail;
  };
  double sum = f(lo) + f(hi);
  for (int i = 1; i < panels; ++i) sum += (i % 2 ? 4 : 2) * f(lo + i * h);
  return sum * h / 3;
}

TEST(UnitCfarThreshold, IntegratedPfaMatchesAnIndependentQuadrature) {
  for (int n : {16, 56, 248})
    for (int k : {1, 2, 4, 8})
      for (double pfa : {1e-3, 1e-6}) {
        const double a = dsp::cfar_alpha_integrated(n, k, pfa);
        EXPECT_NEAR(pfa_by_quadrature(n, k, a) / pfa, 1.0, 1e-8) << "N " << n << " K " << k << " Pfa " << pfa;
        if (k > 1) EXPECT_LT(a, dsp::cfar_alpha(n, pfa) * k);  // integration lowers the threshold per CPI
      }
  EXPECT_NEAR(dsp::gamma_median_over_mean(1), std::log(2.0), 1e-12);
}

TEST(UnitCfarThreshold, EdgeCellsUseTheirOwnTrainingCount) {
  EXPECT_EQ(dsp::cfar_training_cells(kDefaultWindow, 100, 2000), 13 * 21 - 5 * 5);
  EXPECT_EQ(dsp::cfar_training_cells(kDefaultWindow, 0, 2000), 13 * 11 - 5 * 3);
  EXPECT_EQ(dsp::cfar_training_cells(kDefaultWindow, 1999, 2000), 13 * 11 - 5 * 3);
}

}  // namespace
