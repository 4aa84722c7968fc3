// The fixed-size SPD helpers (host/track/spd_factor.hpp) against Eigen, and
// the updater's two fast paths against its Eigen path: the factor, inverse
// and solve agree to rounding; the exact reciprocal condition is never above
// Eigen's estimate (so skipping the estimate where the exact value passes
// changes no decision); the fixed-size factor refuses what Eigen refuses.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <random>

#include "track/spd_factor.hpp"
#include "track/updater.hpp"

namespace {
using namespace semta::track;

// Correlation-form SPD matrices from well to badly conditioned: a random
// orthogonal basis with eigenvalues spread over `decades`.
Eigen::Matrix4d random_correlation(std::mt19937& rng, double decades) {
  std::normal_distribution<double> n01;
  Eigen::Matrix4d a;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) a(i, j) = n01(rng);
  const Eigen::HouseholderQR<Eigen::Matrix4d> qr(a);
  const Eigen::Matrix4d q = qr.householderQ();
  Eigen::Vector4d eig;
  for (int i = 0; i < 4; ++i) eig[i] = std::pow(10.0, -decades * i / 3.0);
  Eigen::Matrix4d p = q * eig.asDiagonal() * q.transpose();
  p = 0.5 * (p + p.transpose()).eval();
  const Eigen::Vector4d s = p.diagonal().cwiseSqrt().cwiseInverse();
  return s.asDiagonal() * p * s.asDiagonal();
}

TEST(UnitTrackSpdFactor, FactorInverseAndSolveAgreeWithEigen) {
  std::mt19937 rng(4);
  for (int k = 0; k < 200; ++k) {
    const double decades = 6.0 * (k % 4) / 3.0;  // condition up to 1e6
    const Eigen::Matrix4d c = random_correlation(rng, decades);
    Eigen::Matrix4d l;
    ASSERT_TRUE(cholesky_lower<4>(c, l));
    const Eigen::Matrix4d eigen_l = Eigen::LLT<Eigen::Matrix4d>(c).matrixL();
    // Cholesky is backward stable: the factors agree to ~cond * eps.
    EXPECT_LT((l - eigen_l).cwiseAbs().maxCoeff(), 1e-15 * std::pow(10.0, decades) * 10) << k;
    const Eigen::Matrix4d inv = inverse_from_cholesky<4>(l);
    EXPECT_EQ(inv, inv.transpose());  // exactly symmetric
    EXPECT_LT((inv * c - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff(), 1e-15 * std::pow(10.0, decades) * 40) << k;
    const Eigen::Matrix<double, 4, 2> b = Eigen::Matrix<double, 4, 2>::Random();
    const Eigen::Matrix<double, 4, 2> x = cholesky_solve<4, 2>(l, b);
    EXPECT_LT((c * x - b).cwiseAbs().maxCoeff(), 1e-15 * std::pow(10.0, decades) * 40) << k;
  }
}

// Hager's estimate is a lower bound on ||C^-1||_1, so its reciprocal
// condition is at least the exact one (to rounding: 1e-12 relative).
TEST(UnitTrackSpdFactor, ExactConditionIsNeverAboveTheEstimate) {
  std::mt19937 rng(7);
  for (int k = 0; k < 400; ++k) {
    const double decades = 14.0 * (k % 8) / 7.0;  // condition 1 to 1e14
    const Eigen::Matrix4d c = random_correlation(rng, decades);
    const Eigen::LLT<Eigen::Matrix4d> llt(c);
    if (llt.info() != Eigen::Success) continue;
    const Eigen::Matrix4d l = llt.matrixL();
    const double exact = exact_rcond<4>(c, inverse_from_cholesky<4>(l));
    EXPECT_LE(exact, llt.rcond() * (1 + 1e-12)) << k;
    EXPECT_GT(exact, 0.0) << k;
  }
}

TEST(UnitTrackSpdFactor, FixedSizeFactorUpdateEqualsTheEigenPathToRounding) {
  std::mt19937 rng(11);
  std::normal_distribution<double> n01;
  KalmanUpdaterOptions fast;
  fast.fixed_size_factor = true;
  KalmanUpdaterOptions estimate_only;
  estimate_only.exact_condition_first = false;
  const Eigen::Matrix4d h = Eigen::Matrix4d::Identity();
  const KalmanUpdaterT<4, 4> eigen_path(h, estimate_only), fixed(h, fast), exact_first(h);
  for (int k = 0; k < 100; ++k) {
    PredictionN<4> prior;
    GaussianMeasurementN<4> z;
    const Eigen::Vector4d sp(3, 9, 1, 2);
    prior.covariance = sp.asDiagonal() * random_correlation(rng, 3) * sp.asDiagonal();
    z.covariance = 0.5 * sp.asDiagonal() * random_correlation(rng, 3) * sp.asDiagonal();
    for (int i = 0; i < 4; ++i) {
      prior.mean[i] = 1000 + 10 * n01(rng);
      z.value[i] = prior.mean[i] + 3 * n01(rng);
    }
    const auto a = eigen_path.update(prior, z);
    const auto b = fixed.update(prior, z);
    const auto c = exact_first.update(prior, z);
    EXPECT_EQ(a.mean, c.mean);  // the exact condition first changes nothing at all
    EXPECT_EQ(a.covariance, c.covariance);
    EXPECT_LT((a.mean - b.mean).cwiseAbs().maxCoeff(), 1e-12 * 1000) << k;
    EXPECT_LT((a.covariance - b.covariance).cwiseAbs().maxCoeff(), 1e-12 * a.covariance.cwiseAbs().maxCoeff()) << k;
  }
}

TEST(UnitTrackSpdFactor, FixedSizeFactorRefusesWhatEigenRefuses) {
  KalmanUpdaterOptions fast;
  fast.fixed_size_factor = true;
  const KalmanUpdaterT<4, 4> fixed(Eigen::Matrix4d::Identity(), fast);
  PredictionN<4> prior;
  prior.mean << 1, 2, 3, 4;
  prior.covariance = Eigen::Matrix4d::Zero();
  prior.covariance.topLeftCorner<2, 2>() << 4, 4, 4, 4;  // rank one
  GaussianMeasurementN<4> z;
  z.value = prior.mean;
  z.covariance = Eigen::Matrix4d::Zero();
  z.covariance(2, 2) = z.covariance(3, 3) = 1;  // S singular in position
  EXPECT_THROW(fixed.update(prior, z), SingularInnovation);
}

}  // namespace
