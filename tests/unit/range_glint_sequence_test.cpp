// No-simulation's range glint is the Gauss-Markov sequence the
// tracker models (track/glint_correlation.hpp), so that the glint no longer
// averages out over a track's frames or in the fusion of units.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/range_glint_sequence.hpp"
#include "engine/run_setup.hpp"
#include "scenario/loader.hpp"

namespace semta {
namespace {

struct GlintStatistics {
  double var = 0;              // of g
  double innovation_var = 0;   // of e_k = (g_k - rho_k g_{k-1}) / sqrt(1 - rho_k^2), rho_k the tracker's
  double innovation_corr = 0;  // correlation of e_k with g_{k-1}
  double mean_rho = 0;
};

GlintStatistics run_glint(const std::vector<std::string>& overrides, double glint_var, int frames, double dt) {
  const auto scene = scenario::load_default_scene(overrides);
  const engine::RunSetup setup(scene);
  const auto& unit = setup.units.front();
  engine::RangeGlintSequence glint(unit, setup.trajectory, glint_var, setup.tracker.target_extent_m,
                                   setup.tracker.wavelength_m, setup.key);
  const track::GlintCorrelation model(setup.tracker.target_extent_m, setup.tracker.wavelength_m);
  GlintStatistics s;
  double prev = glint.next(0, 0.0), sum_g2 = prev * prev, sum_e2 = 0, sum_eg = 0, sum_prev2 = 0;
  for (int f = 1; f < frames; ++f) {
    const double t = f * dt;
    const double g = glint.next(f, t);
    const double rho = model.frame_correlation(glint.aspect_rate_rad_s(t), dt);
    const double e = (g - rho * prev) / std::sqrt(1 - rho * rho);
    sum_g2 += g * g, sum_e2 += e * e, sum_eg += e * prev, sum_prev2 += prev * prev;
    s.mean_rho += rho / (frames - 1);
    prev = g;
  }
  s.var = sum_g2 / frames;
  s.innovation_var = sum_e2 / (frames - 1);
  s.innovation_corr = sum_eg / std::sqrt(sum_e2 * sum_prev2);
  return s;
}

TEST(UnitNoSimulation, RangeGlintIsTheTrackersGaussMarkovSequence) {
  // The default scene's 10 m target seen from 4 km: rho ~ 0.88 per 25.6 ms frame. 20000 frames
  // (fixed seed); the innovations are white N(0, s^2) only when the sequence uses the tracker's rho:
  // their variance has std sqrt(2 / 20000) = 1% (bound 5 sigma) and their correlation with the
  // previous glint std 1 / sqrt(20000) = 0.007 (bound 0.035). The glint's own variance has about
  // 20000 (1 - rho^2) / (1 + rho^2) ~ 2600 effective samples: std 2.8%, bound 15%.
  const double dt = 0.0256, var = 2.35;
  const auto s = run_glint({"multi.num_receivers=1"}, var, 20000, dt);
  EXPECT_GT(s.mean_rho, 0.5);
  EXPECT_LT(s.mean_rho, 0.99);
  EXPECT_NEAR(s.innovation_var / var, 1.0, 0.05);
  EXPECT_NEAR(s.innovation_corr, 0.0, 0.035);
  EXPECT_NEAR(s.var / var, 1.0, 0.15);
}

TEST(UnitNoSimulation, RangeGlintOfAPointTargetIsWhite) {
  // rcs_model = "constant": no extent, rho = 0, the glint is white N(0, s^2) (bounds as above).
  const auto s = run_glint({"multi.num_receivers=1", "target.rcs.rcs_model=\"constant\""}, 2.0, 20000, 0.0256);
  EXPECT_EQ(s.mean_rho, 0.0);
  EXPECT_NEAR(s.var / 2.0, 1.0, 0.05);
  EXPECT_NEAR(s.innovation_corr, 0.0, 0.035);
}

}  // namespace
}  // namespace semta
