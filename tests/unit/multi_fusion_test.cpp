// Track-to-track fusion (host/multi/fusion): exact against a two-unit case
// worked by hand, invariant to the order of the units, one unit is that unit
// (its extremes: tests/stability/multi_fusion_extremes_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "multi/fusion.hpp"
#include "support/fusion_cases.hpp"
#include "track/initiator.hpp"
#include "unit/track_test_support.hpp"

namespace {
using namespace semta;
using multi::FusionMethod;
using multi::TrackFuser;
using multi::UnitEstimate;
using track::GaussianState;
using namespace semta::test::fusion;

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

}  // namespace
