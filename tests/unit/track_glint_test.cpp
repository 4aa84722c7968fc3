// Range glint correlation (track/glint_correlation.hpp) and the monopulse
// axis of phase-quantised beams (sim/array.hpp): the two causes of the unit
// tracks' overconfidence (their NEES was 4-6x its expected value).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "scenario/scene.hpp"
#include "sim/array.hpp"
#include "sim/radar_parameters.hpp"
#include "track/glint_correlation.hpp"

namespace {
using semta::track::GlintCorrelation;

// g_N against the definition: N var(mean of N AR(1) samples) / s^2 =
// (1/N) sum_ij rho^|i-j|, to 1e-12 relative, across rho (the series branch
// near 1 included) and N.
TEST(UnitTrackGlint, WhiteEquivalentFactorIsTheVarianceOfTheMean) {
  for (double rho : {0.0, 0.1, 0.5, 0.88, 0.99, 1 - 1e-7, 1 - 1e-9})
    for (int n : {1, 2, 3, 10, 57, 400}) {
      double sum = 0;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) sum += std::pow(rho, std::abs(i - j));
      EXPECT_NEAR(GlintCorrelation::white_equivalent_factor(rho, n), sum / n, 1e-9 * sum / n) << rho << " " << n;
    }
  // The limits: white noise 1, a bias over N frames N, long tracks (1 + rho) / (1 - rho).
  EXPECT_DOUBLE_EQ(GlintCorrelation::white_equivalent_factor(0.0, 50), 1.0);
  EXPECT_DOUBLE_EQ(GlintCorrelation::white_equivalent_factor(1.0, 50), 50.0);
  // (2)'s second term is 2 rho / (N (1 - rho)^2) = 1.2e-3 here.
  EXPECT_NEAR(GlintCorrelation::white_equivalent_factor(0.88, 100000), 1.88 / 0.12, 2e-3);
}

// (1) on the default scene's numbers: lambda 3 cm, 10 m target, 30 m/s
// across 4 km, 25.6 ms frames: tau = 0.2 s, rho = 0.88 (the measured lag-1
// correlation of the range errors is 0.87).
TEST(UnitTrackGlint, FrameCorrelationFollowsTheAspectRate) {
  const GlintCorrelation glint(10.0, 0.03);
  EXPECT_TRUE(glint.enabled());
  const double omega = 30.0 / 4000.0;
  EXPECT_NEAR(glint.frame_correlation(omega, 0.0256), std::exp(-0.0256 * omega / (0.03 / 20.0)), 1e-15);
  EXPECT_NEAR(glint.frame_correlation(omega, 0.0256), 0.88, 0.005);
  EXPECT_DOUBLE_EQ(glint.frame_correlation(0.0, 0.0256), 1.0);  // no aspect change: a bias
  EXPECT_DOUBLE_EQ(glint.frame_correlation(std::nan(""), 0.0256), 1.0);
  const GlintCorrelation point(0.0, 0.03);
  EXPECT_FALSE(point.enabled());
  EXPECT_DOUBLE_EQ(point.frame_correlation(omega, 0.0256), 0.0);
  EXPECT_THROW(GlintCorrelation(-1.0, 0.03), semta::ConfigError);
  EXPECT_THROW(GlintCorrelation(10.0, 0.0), semta::ConfigError);
}

double ratio_at(const semta::sim::UniformLinearArray& array, double steer, double u) {
  const auto w = array.sum_weights(steer);
  const auto d = array.difference_weights(w);
  const auto a = array.steering_vector(u);
  return std::real(semta::sim::UniformLinearArray::beam_response(d, a) /
                   semta::sim::UniformLinearArray::beam_response(w, a));
}

// The axis is where Re(delta / sum) of the quantised weights vanishes; with
// ideal phase shifters it is sin(steer). With the default 6 bits it moves by
// up to a few mrad, a bias of the same order as the angle noise of a frame,
// which filtering cannot remove.
TEST(UnitTrackGlint, MonopulseAxisOfQuantisedBeams) {
  semta::scenario::Scene scene;
  const auto radar = semta::sim::derive_radar(scene);
  ASSERT_EQ(radar.phase_bits, 6);
  const semta::sim::UniformLinearArray array(radar);
  double largest = 0;
  for (double deg = -45; deg <= 45; deg += 0.37) {
    const double steer = semta::deg_to_rad(deg);
    const double u0 = array.monopulse_axis_sin(steer);
    EXPECT_NEAR(ratio_at(array, steer, u0), 0.0, 1e-9) << deg;
    largest = std::max(largest, std::abs(u0 - std::sin(steer)));
  }
  EXPECT_GT(largest, 1e-3);  // the bias the axis removes is real
  EXPECT_LT(largest, 2e-2);
  scene.radar.phase_bits = 0;
  const semta::sim::UniformLinearArray ideal(semta::sim::derive_radar(scene));
  for (double deg : {-30.0, 0.0, 12.5, 26.6})
    EXPECT_DOUBLE_EQ(ideal.monopulse_axis_sin(semta::deg_to_rad(deg)), std::sin(semta::deg_to_rad(deg)));
}

}  // namespace
