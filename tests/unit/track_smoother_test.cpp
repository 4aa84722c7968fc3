// The bidirectional pass: two-filter (Fraser-Potter) fusion of the forward
// track and a backward filter over the same measurements.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cstdio>
#include <map>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "track/smoother.hpp"
#include "track/track_manager.hpp"
#include "unit/track_test_support.hpp"

namespace {

using namespace semta::track;
using checks::asymmetry;
using checks::min_correlation_eigenvalue;

BidirectionalSmoother make_smoother(double sigma_v = 2, double max_vel = 100) {
  return BidirectionalSmoother(ConstantVelocityPredictor(sigma_v), TentativeTrackInitiator(max_vel));
}

Eigen::Matrix4d random_spd(std::mt19937& rng, double floor) {
  std::normal_distribution<double> n01;
  Eigen::Matrix4d a;
  for (int i = 0; i < 16; ++i) a(i) = n01(rng);
  return a * a.transpose() + floor * Eigen::Matrix4d::Identity();
}

// Against the information form with explicit inverses (the reference only):
// P_c = (P_f^-1 + P_b^-1)^-1, x_c = P_c (P_f^-1 x_f + P_b^-1 x_b).
TEST(UnitTrackSmoother, FuseMatchesTheInformationForm) {
  const BidirectionalSmoother smoother = make_smoother();
  std::mt19937 rng(1969);
  std::normal_distribution<double> n01;
  for (int trial = 0; trial < 100; ++trial) {
    GaussianState f, b;
    f.covariance = random_spd(rng, 0.05);
    b.covariance = random_spd(rng, 0.05);
    for (int i = 0; i < 4; ++i) {
      f.mean(i) = 5 * n01(rng);
      b.mean(i) = 5 * n01(rng);
    }
    f.time_s = b.time_s = 3.0;
    const GaussianState c = smoother.fuse(f, b);
    const Eigen::Matrix4d info = f.covariance.inverse() + b.covariance.inverse();
    const Eigen::Matrix4d pc = info.inverse();
    const Eigen::Vector4d xc = pc * (f.covariance.inverse() * f.mean + b.covariance.inverse() * b.mean);
    EXPECT_LE((c.covariance - pc).cwiseAbs().maxCoeff(), 1e-9 * pc.cwiseAbs().maxCoeff()) << trial;
    EXPECT_LE((c.mean - xc).cwiseAbs().maxCoeff(), 1e-8 * (1 + xc.cwiseAbs().maxCoeff())) << trial;
    EXPECT_EQ(c.time_s, 3.0);
  }
}

TEST(UnitTrackSmoother, FusingTwoEqualEstimatesHalvesTheCovariance) {
  const BidirectionalSmoother smoother = make_smoother();
  GaussianState f;
  f.mean << 1, 2, 3, 4;
  f.covariance = Eigen::Vector4d(16, 9, 4, 1).asDiagonal();
  GaussianState b = f;
  b.mean << 3, 2, 1, 0;
  const GaussianState c = smoother.fuse(f, b);
  EXPECT_LE((c.covariance - 0.5 * f.covariance).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LE((c.mean - Eigen::Vector4d(2, 2, 2, 2)).cwiseAbs().maxCoeff(), 1e-14);
  b.time_s = 1;
  EXPECT_THROW(smoother.fuse(f, b), semta::InternalError);
}

TrackRecord record(int frame, double t, bool associated, Eigen::Vector2d z = Eigen::Vector2d::Zero()) {
  TrackRecord r;
  r.track = 4;
  r.frame = frame;
  r.time_s = t;
  r.mean << z, 0, 0;
  r.covariance = Eigen::Vector4d(25, 25, 100, 100).asDiagonal();
  r.associated = associated;
  r.measurement.value = z;
  r.measurement.covariance = Eigen::Vector2d(25, 16).asDiagonal();
  r.measurement.time_s = t;
  return r;
}

// Record k is fused with the backward filter built from the measurements
// after t_k only; after the last measurement there is nothing to fuse.
TEST(UnitTrackSmoother, BackwardPassUsesOnlyLaterMeasurements) {
  const ConstantVelocityPredictor predictor(2);
  const TentativeTrackInitiator initiator(100);
  const BidirectionalSmoother smoother(predictor, initiator);
  const std::vector<TrackRecord> rs = {record(0, 0.0, true, {10, 20}), record(1, 0.5, true, {12, 35}),
                                       record(2, 1.0, false)};
  const std::vector<SmoothedState> s = smoother.smooth(rs);
  ASSERT_EQ(s.size(), 3u);
  // The coasting record after the last measurement and the last measurement: forward only.
  EXPECT_FALSE(s[2].backward.has_value());
  EXPECT_EQ(s[2].combined.mean, rs[2].mean);
  EXPECT_FALSE(s[1].backward.has_value());
  EXPECT_EQ(s[1].combined.covariance, rs[1].covariance);
  // Record 0: the backward filter started at z(0.5) and predicted back to 0.
  ASSERT_TRUE(s[0].backward.has_value());
  PositionMeasurement z1 = rs[1].measurement;
  const Prediction expected = predictor.predict(initiator.initial_state(z1), 0.0);
  EXPECT_LE((s[0].backward->mean - expected.mean).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LE((s[0].backward->covariance - expected.covariance).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(s[0].frame, 0);
  EXPECT_EQ(s[0].time_s, 0.0);
}

TEST(UnitTrackSmoother, RecordsOfSeveralTracksOrOutOfOrderAreRefused) {
  const BidirectionalSmoother smoother = make_smoother();
  std::vector<TrackRecord> rs = {record(0, 0.0, true, {1, 1}), record(1, 0.5, true, {1, 2})};
  rs[1].track = 5;
  EXPECT_THROW(smoother.smooth(rs), semta::InternalError);
  rs[1].track = 4;
  rs[1].time_s = -1;
  EXPECT_THROW(smoother.smooth(rs), semta::InternalError);
}

// smooth_history keeps the records and their order and replaces only the
// estimates, track by track.
TEST(UnitTrackSmoother, HistoryKeepsOrderAndReplacesEstimates) {
  const BidirectionalSmoother smoother = make_smoother();
  std::vector<TrackRecord> h = {record(0, 0.0, true, {1, 1}), record(0, 0.0, true, {500, 0}),
                                record(1, 0.5, true, {1, 16}), record(1, 0.5, true, {500, 10})};
  h[1].track = h[3].track = 9;
  const std::vector<TrackRecord> s = smooth_history(h, smoother);
  ASSERT_EQ(s.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(s[i].track, h[i].track);
    EXPECT_EQ(s[i].frame, h[i].frame);
    EXPECT_EQ(s[i].associated, h[i].associated);
  }
  const std::vector<TrackRecord> only4 = {h[0], h[2]};
  EXPECT_EQ(s[0].mean, smoother.smooth(only4)[0].combined.mean);
  EXPECT_NE(s[0].mean, h[0].mean);
  EXPECT_EQ(s[3].mean, h[3].mean);  // the last record of a track is its forward estimate
}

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
