// Track-to-track fusion (host/multi/fusion): exact against a two-unit case
// worked by hand, invariant to the order of the units, one unit is that
// unit, and the extremes either fuse to a finite estimate with a symmetric
// positive definite covariance or refuse the unit with a stated reason.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "multi/fusion.hpp"
#include "track/initiator.hpp"
#include "unit/track_test_support.hpp"

namespace {
using namespace semta;
using multi::FusionMethod;
using multi::TrackFuser;
using multi::UnitEstimate;
using track::GaussianState;

track::BidirectionalSmoother two_filter() {
  return track::BidirectionalSmoother(track::ConstantVelocityPredictor(2.0), track::TentativeTrackInitiator(100.0));
}

GaussianState state(Eigen::Vector4d mean, Eigen::Matrix4d cov, double t = 1.5) {
  GaussianState s;
  s.mean = mean;
  s.covariance = cov;
  s.time_s = t;
  return s;
}

// Unit A: position covariance [[2, 1], [1, 2]] (inverse [[2, -1], [-1, 2]] / 3),
// velocity variance 1, mean (0, 0, 1, -1). Unit B: [[2, -1], [-1, 2]]
// (inverse [[2, 1], [1, 2]] / 3), velocity variance 3, mean (3, 3, 5, 3).
std::vector<UnitEstimate> hand_case() {
  Eigen::Matrix4d a = Eigen::Matrix4d::Identity(), b = Eigen::Matrix4d::Identity() * 3;
  a.topLeftCorner<2, 2>() << 2, 1, 1, 2;
  b.topLeftCorner<2, 2>() << 2, -1, -1, 2;
  return {{0, state({0, 0, 1, -1}, a)}, {1, state({3, 3, 5, 3}, b)}};
}

void expect_near(const Eigen::MatrixXd& got, const Eigen::MatrixXd& want, double tol) {
  ASSERT_EQ(got.rows(), want.rows());
  ASSERT_EQ(got.cols(), want.cols());
  for (int i = 0; i < got.rows(); ++i)
    for (int j = 0; j < got.cols(); ++j) EXPECT_NEAR(got(i, j), want(i, j), tol) << "(" << i << ", " << j << ")";
}

// Information: P^-1 = A^-1 + B^-1: position (4/3) I, velocity 4/3 -> P = 0.75 I.
// x = P (A^-1 x_A + B^-1 x_B): position 0.75 (B^-1 (3, 3)) = 0.75 (3, 3) = (2.25, 2.25);
// velocity 0.75 ((1, -1) + (5, 3) / 3) = (2, 0).
TEST(UnitMultiFusion, InformationMatchesTheHandWorkedCase) {
  const TrackFuser fuser(FusionMethod::information, two_filter());
  const auto f = fuser.fuse(hand_case());
  ASSERT_TRUE(f.state);
  EXPECT_EQ(f.units, (std::vector<int>{0, 1}));
  EXPECT_TRUE(f.refused.empty());
  expect_near(f.state->mean, Eigen::Vector4d(2.25, 2.25, 2, 0), 1e-12);
  expect_near(f.state->covariance, 0.75 * Eigen::Matrix4d::Identity(), 1e-12);
  EXPECT_EQ(f.state->time_s, 1.5);
}

// Diagonal (the seed): per component, variances (2, 2, 1, 1) and (2, 2, 3, 3):
// position var 1, x = (0 / 2 + 3 / 2) = 1.5; velocity var 0.75, x = (2, 0).
TEST(UnitMultiFusion, DiagonalMatchesTheHandWorkedCase) {
  const TrackFuser fuser(FusionMethod::diagonal, two_filter());
  const auto f = fuser.fuse(hand_case());
  ASSERT_TRUE(f.state);
  expect_near(f.state->mean, Eigen::Vector4d(1.5, 1.5, 2, 0), 1e-12);
  expect_near(f.state->covariance, Eigen::Vector4d(1, 1, 0.75, 0.75).asDiagonal().toDenseMatrix(), 1e-12);
}

// Covariance intersection, fast-CI weights: position traces 4 and 4 ->
// w = 1/2 each. P^-1 = (A^-1 + B^-1) / 2: position (2/3) I -> 1.5 I, velocity
// (1 + 1/3) / 2 = 2/3 -> 1.5. x: position 1.5 (3, 3) / 2 = (2.25, 2.25);
// velocity 1.5 ((1, -1) + (5, 3) / 3) / 2 = (2, 0).
TEST(UnitMultiFusion, CovarianceIntersectionMatchesTheHandWorkedCase) {
  const TrackFuser fuser(FusionMethod::covariance_intersection, two_filter());
  const auto f = fuser.fuse(hand_case());
  ASSERT_TRUE(f.state);
  expect_near(f.state->mean, Eigen::Vector4d(2.25, 2.25, 2, 0), 1e-12);
  expect_near(f.state->covariance, 1.5 * Eigen::Matrix4d::Identity(), 1e-12);
}

Eigen::Matrix4d random_spd(std::mt19937& rng, double scale) {
  std::normal_distribution<double> n01;
  Eigen::Matrix4d a;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) a(i, j) = n01(rng);
  return scale * (a * a.transpose() + 0.1 * Eigen::Matrix4d::Identity());
}

TEST(UnitMultiFusion, InvariantToTheOrderOfTheUnits) {
  std::mt19937 rng(12);
  std::normal_distribution<double> n01;
  std::vector<UnitEstimate> units;
  for (int u = 0; u < 4; ++u)
    units.push_back({u, state(Eigen::Vector4d(100 + 10 * n01(rng), 50 * n01(rng), n01(rng), 30 + n01(rng)),
                              random_spd(rng, std::pow(10.0, u - 1)))});
  for (auto method : {FusionMethod::information, FusionMethod::diagonal, FusionMethod::covariance_intersection}) {
    const TrackFuser fuser(method, two_filter());
    const auto reference = fuser.fuse(units);
    ASSERT_TRUE(reference.state);
    std::vector<int> order = {0, 1, 2, 3};
    int permutations = 0;
    while (std::next_permutation(order.begin(), order.end())) {
      std::vector<UnitEstimate> shuffled;
      for (int i : order) shuffled.push_back(units[static_cast<std::size_t>(i)]);
      const auto f = fuser.fuse(shuffled);
      ASSERT_TRUE(f.state);
      const double pscale = reference.state->covariance.cwiseAbs().maxCoeff();
      expect_near(f.state->mean, reference.state->mean, 1e-12 * reference.state->mean.cwiseAbs().maxCoeff());
      expect_near(f.state->covariance, reference.state->covariance, 1e-12 * pscale);
      ++permutations;
    }
    EXPECT_EQ(permutations, 23) << to_string(method);
  }
}

TEST(UnitMultiFusion, OneUnitIsThatUnitAndNoUnitIsNoState) {
  const auto one = std::vector<UnitEstimate>{hand_case()[1]};
  for (auto method : {FusionMethod::information, FusionMethod::diagonal, FusionMethod::covariance_intersection}) {
    const TrackFuser fuser(method, two_filter());
    const auto f = fuser.fuse(one);
    ASSERT_TRUE(f.state) << to_string(method);
    EXPECT_EQ(f.state->mean, one[0].state.mean) << to_string(method);
    EXPECT_EQ(f.state->covariance, one[0].state.covariance) << to_string(method);
    EXPECT_EQ(f.units, std::vector<int>{1});
    const auto none = fuser.fuse({});
    EXPECT_FALSE(none.state) << to_string(method);
    EXPECT_TRUE(none.units.empty());
  }
}

TEST(UnitMultiFusion, FusionNeverHasMoreVarianceThanTheBestUnit) {
  // Information fusion of independent estimates: P <= each P_i (P_i - P is PSD).
  const TrackFuser fuser(FusionMethod::information, two_filter());
  const auto units = hand_case();
  const auto f = fuser.fuse(units);
  for (const auto& u : units)
    EXPECT_GE(track::checks::min_correlation_eigenvalue(Eigen::MatrixXd(u.state.covariance - f.state->covariance)), -1e-12);
}

TEST(UnitMultiFusion, DifferentTimesAreRejected) {
  auto units = hand_case();
  units[1].state.time_s += 1e-3;
  const TrackFuser fuser(FusionMethod::information, two_filter());
  EXPECT_THROW(fuser.fuse(units), std::invalid_argument);
}

TEST(UnitMultiFusion, ParsesTheSceneKey) {
  using semta::scenario::parse_choice;
  EXPECT_EQ(parse_choice<FusionMethod>("information"), FusionMethod::information);
  EXPECT_EQ(parse_choice<FusionMethod>("diagonal"), FusionMethod::diagonal);
  EXPECT_EQ(parse_choice<FusionMethod>("covariance_intersection"), FusionMethod::covariance_intersection);
  EXPECT_FALSE(parse_choice<FusionMethod>("average"));
}

// --- Extremes -------------------------------------------------------------

void expect_spd_and_finite(const multi::FusedEstimate& f) {
  ASSERT_TRUE(f.state);
  EXPECT_TRUE(f.state->mean.allFinite());
  EXPECT_TRUE(f.state->covariance.allFinite());
  EXPECT_EQ(track::checks::asymmetry(f.state->covariance), 0.0);
  EXPECT_GT(track::checks::min_correlation_eigenvalue(f.state->covariance), 0.0);
}

Eigen::Matrix4d rotated_position(double angle_rad, double along_var, double across_var, double vel_var) {
  Eigen::Matrix2d r;
  r << std::cos(angle_rad), -std::sin(angle_rad), std::sin(angle_rad), std::cos(angle_rad);
  Eigen::Matrix4d p = Eigen::Matrix4d::Identity() * vel_var;
  p.topLeftCorner<2, 2>() = r * Eigen::Vector2d(along_var, across_var).asDiagonal() * r.transpose();
  return p;
}

TEST(StabilityMultiFusion, VariancesFrom1e_12To1e12InOneFusion) {
  const std::vector<UnitEstimate> units = {
      {0, state({100, 200, 1, 30}, Eigen::Vector4d(1e-12, 1e12, 1e-12, 1e12).asDiagonal().toDenseMatrix())},
      {1, state({101, 199, 2, 29}, Eigen::Vector4d(1e12, 1e-12, 1e12, 1e-12).asDiagonal().toDenseMatrix())},
      {2, state({100.5, 199.5, 1.5, 29.5}, rotated_position(0.4, 1e-6, 1e6, 1.0))}};
  for (auto method : {FusionMethod::information, FusionMethod::diagonal, FusionMethod::covariance_intersection}) {
    SCOPED_TRACE(std::string(to_string(method)));
    const TrackFuser fuser(method, two_filter());
    const auto f = fuser.fuse(units);
    expect_spd_and_finite(f);
    EXPECT_TRUE(f.refused.empty()) << f.refused.front().reason;
    if (method == FusionMethod::covariance_intersection) continue;  // CI weights the 1e-12 variances down
    // Each component is pinned by the unit that knows it to 1e-6 m.
    EXPECT_NEAR(f.state->mean[0], 100, 1e-3);
    EXPECT_NEAR(f.state->mean[1], 199, 1e-3);
  }
}

TEST(StabilityMultiFusion, SingularAndInfiniteCovariancesAreRefusedWithAReason) {
  Eigen::Matrix4d singular = Eigen::Matrix4d::Identity();
  singular.topLeftCorner<2, 2>() << 4, 4, 4, 4;  // rank one in position
  Eigen::Matrix4d infinite = Eigen::Matrix4d::Identity();
  infinite(0, 0) = std::numeric_limits<double>::infinity();
  Eigen::Matrix4d zero = Eigen::Matrix4d::Zero();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto good = hand_case();
  std::vector<UnitEstimate> units = {good[0], {5, state({1, 1, 0, 0}, singular)}, {6, state({1, 1, 0, 0}, infinite)},
                                     {7, state({1, 1, 0, 0}, zero)},  {8, state({nan, 1, 0, 0}, good[0].state.covariance)},
                                     good[1]};
  for (auto method : {FusionMethod::information, FusionMethod::covariance_intersection}) {
    SCOPED_TRACE(std::string(to_string(method)));
    const TrackFuser fuser(method, two_filter());
    const auto f = fuser.fuse(units);
    expect_spd_and_finite(f);
    EXPECT_EQ(f.units, (std::vector<int>{0, 1}));
    ASSERT_EQ(f.refused.size(), 4u);
    for (const auto& r : f.refused) EXPECT_FALSE(r.reason.empty()) << r.unit;
    EXPECT_NE(f.refused[0].reason.find("singular"), std::string::npos) << f.refused[0].reason;
    EXPECT_NE(f.refused[1].reason.find("not finite"), std::string::npos) << f.refused[1].reason;
    // The usable units fuse as if the refused ones were absent.
    const auto clean = fuser.fuse(good);
    EXPECT_EQ(f.state->mean, clean.state->mean);
  }
  // The diagonal average needs only the variances: the rank-one unit is
  // usable there, the infinite, zero and NaN ones are not.
  const TrackFuser diagonal(FusionMethod::diagonal, two_filter());
  const auto d = diagonal.fuse(units);
  expect_spd_and_finite(d);
  EXPECT_EQ(d.units, (std::vector<int>{0, 5, 1}));
  EXPECT_EQ(d.refused.size(), 3u);
}

TEST(StabilityMultiFusion, NearlyCollinearGeometry) {
  // Target and units on one line: both long axes (cross-range, 9 m sigma) in
  // the same direction, 1e-6 rad apart; cross-range is nearly unobservable
  // and the fusion must say so with a large but finite variance.
  const std::vector<UnitEstimate> units = {{0, state({0, 0, 0, 30}, rotated_position(0.3, 0.25, 81, 4))},
                                           {1, state({0.5, 0.1, 0, 30}, rotated_position(0.3 + 1e-6, 0.25, 81, 4))},
                                           {2, state({0.2, -0.1, 0, 30}, rotated_position(0.3, 1e-10, 1e10, 4))}};
  for (auto method : {FusionMethod::information, FusionMethod::diagonal, FusionMethod::covariance_intersection}) {
    SCOPED_TRACE(std::string(to_string(method)));
    const TrackFuser fuser(method, two_filter());
    const auto f = fuser.fuse(units);
    expect_spd_and_finite(f);
    for (const auto& r : f.refused) EXPECT_FALSE(r.reason.empty());
    // The cross-range variance is not below what two 9 m looks along one line give (81 / 2).
    const Eigen::Vector2d across(-std::sin(0.3), std::cos(0.3));
    if (method == FusionMethod::information)
      EXPECT_GT(across.dot(f.state->covariance.topLeftCorner<2, 2>() * across), 81.0 / 2 * 0.99);
  }
}

}  // namespace
