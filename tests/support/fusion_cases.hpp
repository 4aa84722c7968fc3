#pragma once
// Cases shared by the fusion tests (tests/unit: exact cases and invariants;
// tests/stability: extreme covariances): a two-filter smoother, a Gaussian
// state, and a two-unit case worked by hand.
#include <Eigen/Dense>
#include <vector>

#include "multi/fusion.hpp"
#include "track/initiator.hpp"

namespace semta::test::fusion {

using multi::UnitEstimate;
using track::GaussianState;

inline track::BidirectionalSmoother two_filter() {
  return track::BidirectionalSmoother(track::ConstantVelocityPredictor(2.0), track::TentativeTrackInitiator(100.0));
}

inline GaussianState state(Eigen::Vector4d mean, Eigen::Matrix4d cov, double t = 1.5) {
  GaussianState s;
  s.mean = mean;
  s.covariance = cov;
  s.time_s = t;
  return s;
}

// Unit A: position covariance [[2, 1], [1, 2]] (inverse [[2, -1], [-1, 2]] / 3),
// velocity variance 1, mean (0, 0, 1, -1). Unit B: [[2, -1], [-1, 2]]
// (inverse [[2, 1], [1, 2]] / 3), velocity variance 3, mean (3, 3, 5, 3).
inline std::vector<UnitEstimate> hand_case() {
  Eigen::Matrix4d a = Eigen::Matrix4d::Identity(), b = Eigen::Matrix4d::Identity() * 3;
  a.topLeftCorner<2, 2>() << 2, 1, 1, 2;
  b.topLeftCorner<2, 2>() << 2, -1, -1, 2;
  return {{0, state({0, 0, 1, -1}, a)}, {1, state({3, 3, 5, 3}, b)}};
}

}  // namespace semta::test::fusion
