// Track-to-track fusion (host/multi/fusion) at the extremes: variances from
// 1e-12 to 1e12 in one fusion, singular, infinite, zero and NaN covariances,
// and a nearly collinear geometry either fuse to a finite estimate with a
// symmetric positive definite covariance or refuse the unit with a reason.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "multi/fusion.hpp"
#include "support/fusion_cases.hpp"
#include "unit/track_test_support.hpp"

namespace {
using namespace semta;
using multi::FusionMethod;
using multi::TrackFuser;
using multi::UnitEstimate;
using namespace semta::test::fusion;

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
