// Coarse and fine gating and nearest-neighbour association on hand-made
// cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "track/associator.hpp"
#include "track/gater.hpp"
#include "track/predictor.hpp"
#include "unit/track_test_support.hpp"

namespace {

using namespace semta::track;

semta::sim::RadarUnit unit_at_origin() {
  semta::sim::RadarUnit u;
  u.position = {0, 0, 0};
  u.boresight_rad = 0;  // looking along +x; the array axis is +y
  return u;
}

constexpr double kAlt = 500;
constexpr double kRangeVar = 4, kAngleVar = 1e-6;  // sigma_R 2 m, sigma_theta 1 mrad

struct Fixture {
  semta::sim::RadarUnit unit = unit_at_origin();
  ConvertedMeasurementModel model{unit, kAlt};
  ConstantVelocityPredictor predictor{1.0};
  KalmanUpdater updater{ConvertedMeasurementModel::measurement_matrix()};

  ConvertedMeasurement at(double x, double y, double t, int index) const {
    ConvertedMeasurement c =
        model.convert(checks::exact_measurement(unit, {x, y, kAlt}, kRangeVar, kAngleVar, 0, t), index);
    return c;
  }
};

GaussianState state_at(double x, double y, double vx, double vy, Eigen::Vector4d variances, double t) {
  GaussianState s;
  s.mean << x, y, vx, vy;
  s.covariance = variances.asDiagonal();
  s.time_s = t;
  return s;
}

// The nearest-neighbour association as one hypothesis index per track (-1: missed).
std::vector<int> nearest(std::span<const Hypothesis> hs, std::size_t tracks, std::size_t measurements) {
  Association a;
  NearestNeighbourAssociator().associate({hs, tracks, measurements}, a);
  std::vector<int> chosen;
  for (std::size_t k = 0; k < a.track_count(); ++k) chosen.push_back(a.hard(k));
  return chosen;
}

// Track at (4000, 0) moving +y at 30 m/s, predicted 1 s on to (4000, 30).
// Measurement 0 at (4003, 28): inside. Measurement 1 at (4000, 530): its
// range differs by only sqrt(4000^2 + 530^2 + 500^2) - sqrt(4000^2 + 30^2 + 500^2)
// = 35 m, within the coarse gate (100 m/s * 1 s + margin), but 500 m
// cross-range is far outside the Mahalanobis gate.
TEST(UnitTrackGating, OneMeasurementInsideOneOutside) {
  const Fixture f;
  const GaussianState last = state_at(4000, 0, 0, 30, {100, 100, 25, 25}, 0);
  const Prediction p = f.predictor.predict(last, 1.0);
  const std::vector<ConvertedMeasurement> ms = {f.at(4003, 28, 1.0, 0), f.at(4000, 530, 1.0, 1)};
  const RangeMahalanobisGater gater({.max_vel_mps = 100, .dist_thresh = 4}, f.updater);
  std::vector<Hypothesis> hs;
  gater.gate(7, last, p, f.model, ms, hs, 1.0);
  ASSERT_EQ(hs.size(), 1u);
  EXPECT_EQ(hs[0].track, 7u);
  EXPECT_EQ(hs[0].measurement, 0);
  // The distance is sqrt(nu^T S^-1 nu) with S = P-_xy + R.
  const Eigen::Vector2d nu = ms[0].position.value - p.mean.head<2>();
  const Eigen::Matrix2d s = p.covariance.topLeftCorner<2, 2>() + ms[0].position.covariance;
  EXPECT_NEAR(hs[0].distance, std::sqrt(nu.dot(s.inverse() * nu)), 1e-12);
  EXPECT_TRUE(CoarseRangeGate(100, 3).admits(f.model, last, ms[1]));
  const MeasurementPrediction mp1 = f.updater.predict_measurement(p, ms[1].position.covariance);
  EXPECT_GT(mahalanobis_distance<2>(ms[1].position.value - mp1.mean, mp1.innovation_cholesky), 4.0);
}

// A tentative-like track: position known to 5 m, velocity to 100 m/s, so
// 0.1 s later the Mahalanobis gate is ~11 m wide per sigma. The coarse gate
// bounds the range change by max_vel dt = 10 m plus 3 sqrt(var_R + 25) =
// 16.2 m. A measurement 40 m further in range is inside the Mahalanobis gate
// (d ~ 3.5) but a range jump no target slower than 100 m/s makes: rejected.
TEST(UnitTrackGating, CoarseGateRejectsARangeJumpBeyondMaxVelocity) {
  const Fixture f;
  const GaussianState last = state_at(4000, 0, 0, 0, {25, 25, 1e4, 1e4}, 0);
  const Prediction p = f.predictor.predict(last, 0.1);
  const double r0 = f.model.range_to({4000, 0});
  // Points along the line of sight, 40 m and 20 m further out in slant range.
  auto along_los = [&](double extra) {
    const double ground = std::sqrt((r0 + extra) * (r0 + extra) - kAlt * kAlt);
    return f.at(ground, 0, 0.1, 0);
  };
  const ConvertedMeasurement jump = along_los(40), step = along_los(20);
  EXPECT_NEAR(jump.range_m - r0, 40, 1e-9);

  const CoarseRangeGate coarse(100, 3);
  EXPECT_FALSE(coarse.admits(f.model, last, jump));
  EXPECT_TRUE(coarse.admits(f.model, last, step));
  const MeasurementPrediction mp = f.updater.predict_measurement(p, jump.position.covariance);
  const double d = mahalanobis_distance<2>(jump.position.value - mp.mean, mp.innovation_cholesky);
  EXPECT_LT(d, 4.0);
  EXPECT_TRUE(MahalanobisGate(4).admits(d));

  const RangeMahalanobisGater gater({.max_vel_mps = 100, .dist_thresh = 4}, f.updater);
  std::vector<Hypothesis> hs;
  const std::vector<ConvertedMeasurement> ms = {jump, step};
  gater.gate(0, last, p, f.model, ms, hs, 1.0);
  ASSERT_EQ(hs.size(), 1u);
  EXPECT_EQ(hs[0].measurement, 1);
}

// radar.gating = "mahalanobis": the fine gate alone keeps the range jump
// the coarse gate refuses above, with the same distance and prediction.
TEST(UnitTrackGating, MahalanobisGaterKeepsWhatOnlyTheCoarseGateRefuses) {
  const Fixture f;
  const GaussianState last = state_at(4000, 0, 0, 0, {25, 25, 1e4, 1e4}, 0);
  const Prediction p = f.predictor.predict(last, 0.1);
  const double r0 = f.model.range_to({4000, 0});
  const double ground = std::sqrt((r0 + 40) * (r0 + 40) - kAlt * kAlt);
  const std::vector<ConvertedMeasurement> ms = {f.at(ground, 0, 0.1, 0), f.at(4000, 530, 0.1, 1)};
  std::vector<Hypothesis> fine_only, both;
  MahalanobisGater(4, f.updater).gate(3, last, p, f.model, ms, fine_only, 1.0);
  RangeMahalanobisGater({.max_vel_mps = 100, .dist_thresh = 4}, f.updater).gate(3, last, p, f.model, ms, both, 1.0);
  EXPECT_TRUE(both.empty());
  ASSERT_EQ(fine_only.size(), 1u);  // the 500 m cross-range point is outside either way
  EXPECT_EQ(fine_only[0].track, 3u);
  EXPECT_EQ(fine_only[0].measurement, 0);
  const MeasurementPrediction mp = f.updater.predict_measurement(p, ms[0].position.covariance);
  EXPECT_EQ(fine_only[0].distance, mahalanobis_distance<2>(ms[0].position.value - mp.mean, mp.innovation_cholesky));
}

// The gate's margin scales with the noise: with no margin (0 sigmas) a
// target that did not move but was measured 6 m long is refused when dt = 0.
TEST(UnitTrackGating, CoarseGateMarginCoversRangeNoise) {
  const Fixture f;
  const GaussianState last = state_at(4000, 0, 0, 0, {25, 25, 1, 1}, 0);
  const double r0 = f.model.range_to({4000, 0});
  const double ground = std::sqrt((r0 + 6) * (r0 + 6) - kAlt * kAlt);
  const ConvertedMeasurement m = f.at(ground, 0, 0.0, 0);
  EXPECT_FALSE(CoarseRangeGate(100, 0).admits(f.model, last, m));
  EXPECT_TRUE(CoarseRangeGate(100, 3).admits(f.model, last, m));  // 6 m < 3 sqrt(4 + 25) m
}

// Two candidates inside the gate: the nearer one (in Mahalanobis distance)
// updates the track.
TEST(UnitTrackAssociation, NearestOfTwoCandidatesWins) {
  const Fixture f;
  const GaussianState last = state_at(4000, 0, 0, 30, {100, 100, 25, 25}, 0);
  const Prediction p = f.predictor.predict(last, 1.0);
  const std::vector<ConvertedMeasurement> ms = {f.at(4012, 36, 1.0, 0), f.at(4002, 31, 1.0, 1)};
  const RangeMahalanobisGater gater({.max_vel_mps = 100, .dist_thresh = 4}, f.updater);
  std::vector<Hypothesis> hs;
  gater.gate(0, last, p, f.model, ms, hs, 1.0);
  ASSERT_EQ(hs.size(), 2u);
  const std::vector<int> chosen = nearest(hs, 1, ms.size());
  ASSERT_GE(chosen[0], 0);
  EXPECT_EQ(hs[chosen[0]].measurement, 1);
}

Hypothesis fake(std::size_t track, int measurement, double distance) {
  Hypothesis h;
  h.track = track;
  h.measurement = measurement;
  h.distance = distance;
  return h;
}

// Distances: track 0 to measurements 0 and 1: 1.0 and 2.0; track 1 to
// measurements 0 and 1: 0.5 and 3.0. Track 1 takes measurement 0 (the best
// pair), track 0 falls back to measurement 1, track 2 gated nothing.
TEST(UnitTrackAssociation, ConflictGoesToTheBestDistanceAndEachMeasurementIsUsedOnce) {
  std::vector<Hypothesis> hs = {fake(0, 0, 1.0), fake(0, 1, 2.0), fake(1, 0, 0.5), fake(1, 1, 3.0)};
  const std::vector<int> chosen = nearest(hs, 3, 3);
  ASSERT_EQ(chosen.size(), 3u);
  EXPECT_EQ(hs[chosen[1]].measurement, 0);
  EXPECT_EQ(hs[chosen[0]].measurement, 1);
  EXPECT_EQ(chosen[2], -1);
}

// Equal distances: the lower track index wins, then the lower measurement
// index, whatever order the hypotheses come in.
TEST(UnitTrackAssociation, TiesBreakDeterministically) {
  std::vector<Hypothesis> hs = {fake(1, 0, 1.0), fake(0, 1, 1.0), fake(0, 0, 1.0), fake(1, 1, 1.0)};
  for (int permutation = 0; permutation < 24; ++permutation) {
    const std::vector<int> chosen = nearest(hs, 2, 2);
    EXPECT_EQ(hs[chosen[0]].measurement, 0);
    EXPECT_EQ(hs[chosen[1]].measurement, 1);
    std::next_permutation(hs.begin(), hs.end(), [](const Hypothesis& a, const Hypothesis& b) {
      return std::pair(a.track, a.measurement) < std::pair(b.track, b.measurement);
    });
  }
}

}  // namespace
