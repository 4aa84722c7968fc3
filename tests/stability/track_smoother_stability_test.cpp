// The bidirectional pass on seeded random scenarios: the two-filter
// combination is never less certain than either pass alone.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cstdio>
#include <map>
#include <random>
#include <vector>

#include "core/constants.hpp"
#include "track/smoother.hpp"
#include "track/track_manager.hpp"
#include "unit/track_test_support.hpp"

namespace {

using namespace semta::track;
using checks::asymmetry;
using checks::min_correlation_eigenvalue;

// On seeded random scenarios (geometry, target, noise, detection
// probability, frame time, sigma_v including 0), the combined covariance is
// never larger than either pass: the generalised eigenvalues of (P_c, P_f)
// and of (P_c, P_b) are <= 1, i.e. P_f - P_c and P_b - P_c are positive
// semi-definite. Tolerance 1e-9: the generalised eigen solver works through
// a Cholesky factor of P_f (or P_b), whose rounding is ~cond * eps (the
// worst cond here, with sigma_v = 0, is ~1e6). P_c is also symmetric and
// positive definite.
TEST(StabilityTrackSmoother, CombinedVarianceNeverExceedsEitherPass) {
  std::mt19937 rng(20240612);
  std::uniform_real_distribution<double> u01(0, 1);
  int fused = 0;
  double worst_f = 0, worst_b = 0;
  for (int scenario = 0; scenario < 20; ++scenario) {
    semta::sim::RadarUnit unit;
    unit.position = {-4000 + 2000 * u01(rng), 4000 * (u01(rng) - 0.5), 10 * u01(rng)};
    unit.boresight_rad = 0.4 * (u01(rng) - 0.5);
    TrackerConfig c;
    c.update = semta::scenario::UpdateMethod::position;  // these synthetic measurements carry no Doppler
    c.target_altitude_m = 200 + 800 * u01(rng);
    c.sigma_v = scenario % 4 == 0 ? 0.0 : 5 * u01(rng);
    c.max_vel_mps = 100;
    c.dist_thresh = 5;
    c.miss_max = 6;
    c.confirm_hits = 3;
    TrackManager tm(unit, c);
    const double dt = 0.02 + 0.3 * u01(rng), pd = 0.6 + 0.4 * u01(rng);
    const double sigma_r = 1 + 19 * u01(rng), sigma_th = semta::deg_to_rad(0.1 + 1.9 * u01(rng));
    const Eigen::Vector2d p0(2000 * (u01(rng) - 0.5), 2000 * (u01(rng) - 0.5));
    const Eigen::Vector2d v(40 * (u01(rng) - 0.5), 60 * (u01(rng) - 0.5));
    const int frames = 50 + static_cast<int>(100 * u01(rng));
    for (int f = 0; f < frames; ++f) {
      const double t = f * dt;
      const Eigen::Vector2d xy = p0 + v * t;
      std::vector<semta::measure::Measurement> ms;
      if (u01(rng) < pd)
        ms.push_back(checks::measure(unit, {xy.x(), xy.y(), c.target_altitude_m}, sigma_r, sigma_th, rng, f, t));
      tm.step(f, t, ms);
    }
    const BidirectionalSmoother smoother = tm.smoother();
    std::map<int, std::vector<TrackRecord>> by_track;
    for (const TrackRecord& r : tm.history()) by_track[r.track].push_back(r);
    for (const auto& [id, records] : by_track) {
      for (const SmoothedState& s : smoother.smooth(records)) {
        EXPECT_LE(asymmetry(s.combined.covariance), 1e-12);
        EXPECT_GT(min_correlation_eigenvalue(s.combined.covariance), 0.0);
        if (!s.backward) continue;
        ++fused;
        using Solver = Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix4d>;
        const double lf = Solver(s.combined.covariance, s.forward.covariance, Eigen::EigenvaluesOnly)
                              .eigenvalues()
                              .maxCoeff();
        const double lb = Solver(s.combined.covariance, s.backward->covariance, Eigen::EigenvaluesOnly)
                              .eigenvalues()
                              .maxCoeff();
        worst_f = std::max(worst_f, lf);
        worst_b = std::max(worst_b, lb);
        EXPECT_LE(lf, 1 + 1e-9) << "scenario " << scenario << " track " << id << " frame " << s.frame;
        EXPECT_LE(lb, 1 + 1e-9) << "scenario " << scenario << " track " << id << " frame " << s.frame;
        for (int i = 0; i < 4; ++i) {
          EXPECT_LE(s.combined.covariance(i, i), s.forward.covariance(i, i) * (1 + 1e-12));
          EXPECT_LE(s.combined.covariance(i, i), s.backward->covariance(i, i) * (1 + 1e-12));
        }
      }
    }
  }
  EXPECT_GT(fused, 1000);
  std::printf("[ info ] fused %d records; max generalised eigenvalue vs forward %.17g, vs backward %.17g\n", fused,
              worst_f, worst_b);
}

}  // namespace
