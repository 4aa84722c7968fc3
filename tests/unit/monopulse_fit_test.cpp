// `semta calibrate` measures the monopulse coefficient from its
// waveform trials (campaign/monopulse_fit.hpp); here the fit on responses
// whose coefficient is known.
#include <gtest/gtest.h>

#include <cmath>

#include "campaign/monopulse_fit.hpp"
#include "core/philox.hpp"

namespace semta {
namespace {

TEST(UnitCalibrationMonopulse, FitRecoversTheSlopeOfAnIdealArrayAtItsAxis) {
  // Ideal phases: Re(delta / sum) = tan(x / c), c = 2 lambda / (pi N d) = 0.159 for 8 elements at
  // lambda / 2 (sim/monopulse_slope.hpp); read with mono_coeff 0.18, q = 0.18 tan(x / c). Noise-free
  // over half a beamwidth (|x| <= 0.11): the odd cubic leaves the x^5 term of tan, about 1% of c.
  const double c = 2.0 / (3.141592653589793 * 8 * 0.5), used = 0.18;
  campaign::MonopulseSlopeFit fit;
  for (int i = -500; i <= 500; ++i) {
    const double x = 0.11 * i / 500.0;
    fit.add(x, used * std::tan(x / c));
  }
  const auto s = fit.fit();
  EXPECT_NEAR(s.coefficient(used) / c, 1.0, 0.015);
  EXPECT_GT(s.k3, 0.0);  // tan bends upward
}

TEST(UnitCalibrationMonopulse, FitIsUnbiasedInNoiseAndItsIntervalHasTheRightWidth) {
  // q = k x + k3 x^3 + sigma n, k = 1.06 (a coefficient 6% off), sigma = 0.002, 4000 samples with
  // x uniform over +-0.11 (Philox, fixed key). The estimate's std is sigma sqrt((X'X)^-1_11)
  // (~0.0017 here); bounds: 5 of those on k, and the reported standard error within 10% of it
  // (its relative std is 1 / sqrt(2 n) = 1.1%); the interval is 1.96 (the 97.5% normal quantile) of it.
  const double k = 1.06, k3 = 12.0, sigma = 0.002;
  campaign::MonopulseSlopeFit fit;
  double xx = 0, x4 = 0, x6 = 0;
  const PhiloxKey key{7, 11};
  for (std::uint32_t i = 0; i < 4000; ++i) {
    const auto b = philox_draw(key, i, 0, 0, RngStream::kDetectionDraws);
    const double x = 0.11 * (2 * uniform_open01(b[0]) - 1);
    fit.add(x, k * x + k3 * x * x * x + sigma * normal_pair(b[1], b[2])[0]);
    xx += x * x, x4 += std::pow(x, 4), x6 += std::pow(x, 6);
  }
  const auto s = fit.fit();
  const double se = sigma * std::sqrt(x6 / (xx * x6 - x4 * x4));
  EXPECT_NEAR(s.k, k, 5 * se);
  EXPECT_NEAR(s.k_se / se, 1.0, 0.1);
  EXPECT_NEAR(s.coefficient(0.159), 0.159 / k, 5 * se * 0.159 / (k * k));
  EXPECT_NEAR(s.coefficient_ci95(0.159), 1.959963984540054 * s.k_se * 0.159 / (s.k * s.k), 1e-9);
}

TEST(UnitCalibrationMonopulse, TooFewOrDegenerateSamplesGiveNoSlope) {
  campaign::MonopulseSlopeFit fit;
  fit.add(0.01, 0.01);
  fit.add(-0.01, -0.01);
  EXPECT_TRUE(std::isnan(fit.fit().k));
}

}  // namespace
}  // namespace semta
