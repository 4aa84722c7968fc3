// Stiff and extreme cases of the Kalman filter: the covariance stays
// symmetric positive (semi-)definite, and a singular innovation covariance
// takes the explicit failure path.
//
// Positive definiteness is measured on the correlation form
// (checks::min_correlation_eigenvalue), which does not depend on the scale
// of the variances; symmetry as max|P - P^T| / max|P| <= 1e-12 (the updater
// symmetrises, so it is 0 in practice).
#include <gtest/gtest.h>

#include <random>

#include "track/measurement_model.hpp"
#include "track/predictor.hpp"
#include "track/updater.hpp"
#include "unit/track_test_support.hpp"

namespace {

using namespace semta::track;
using checks::asymmetry;
using checks::min_correlation_eigenvalue;

using Updater21 = KalmanUpdaterT<2, 1>;

Updater21 first_state_updater(KalmanUpdaterOptions options = {}) {
  return Updater21(Eigen::RowVector2d(1, 0), options);
}

GaussianMeasurementN<1> scalar_measurement(double value, double variance) {
  GaussianMeasurementN<1> z;
  z.value << value;
  z.covariance << variance;
  return z;
}

// P = [[1e24, 1e-24], [1e-24, 1e24]], H = [1 0], R = 0.04. In double
// S = 1e24 + 0.04 rounds to 1e24, so K = [1, 1e-48] and the short form
// (I - K H) P gives P+_11 = 0; the Joseph form keeps K R K^T = 0.04 there.
// Exact posterior: P+_11 = a r / (a + r) = 0.04 (1 - 4e-26),
// P+_12 = c r / (a + r) = 4e-50, P+_22 = b - c^2 / (a + r) = 1e24.
// Tolerance: 1e-12 relative on both variances, and the correlation
// |P+_12| / sqrt(P+_11 P+_22) below 1e-12 (exact: 2e-61).
TEST(StabilityTrackKalman, HugePriorMeasuredInOneStateKeepsTheMeasurementVariance) {
  PredictionN<2> p;
  p.mean << 3, -7;
  p.covariance << 1e24, 1e-24, 1e-24, 1e24;
  const UpdateN<2> u = first_state_updater().update(p, scalar_measurement(1.5, 0.04));
  EXPECT_NEAR(u.covariance(0, 0), 0.04, 0.04 * 1e-12);
  EXPECT_NEAR(u.covariance(1, 1), 1e24, 1e24 * 1e-12);
  EXPECT_LE(std::abs(u.covariance(0, 1)) / std::sqrt(u.covariance(0, 0) * u.covariance(1, 1)), 1e-12);
  EXPECT_LE(asymmetry(u.covariance), 1e-12);
  EXPECT_GT(min_correlation_eigenvalue(u.covariance), 0.0);
  EXPECT_NEAR(u.mean(0), 1.5, 1e-12);  // K_1 = 1: the estimate is the measurement
  EXPECT_NEAR(u.mean(1), -7, 1e-12);   // K_2 = 1e-48: the second state does not move

  // What the Joseph form is for: the short form loses the 0.04.
  const UpdateN<2> short_form =
      first_state_updater({.use_joseph_form = false}).update(p, scalar_measurement(1.5, 0.04));
  EXPECT_LT(short_form.covariance(0, 0), 0.02);
}

// A halved (non-optimal) gain K' = K / 2. P = [[4, 1], [1, 2]], H = [1 0],
// R = 1: S = 5, K = [0.8, 0.2], K' = [0.4, 0.1], A = I - K' H = [[0.6, 0], [-0.1, 1]].
//   A P A^T = [[1.44, 0.36], [0.36, 1.84]], K' R K'^T = [[0.16, 0.04], [0.04, 0.01]]
//   P+ = [[1.60, 0.40], [0.40, 1.85]]
// It exceeds the optimal posterior [[0.8, 0.2], [0.2, 1.8]] by exactly
// (K' - K) S (K' - K)^T = [[0.8, 0.2], [0.2, 0.05]]; the short form
// (I - K' H) P = [[2.4, 0.6], [0.6, 1.9]] is not the covariance of the estimate.
TEST(StabilityTrackKalman, HalvedGainMatchesTheAnalyticJosephForm) {
  PredictionN<2> p;
  p.mean << 0, 0;
  p.covariance << 4, 1, 1, 2;
  const auto z = scalar_measurement(2.0, 1.0);
  const Updater21 updater = first_state_updater();
  const auto mp = updater.predict_measurement(p, z.covariance);
  const Eigen::Vector2d k = updater.gain(mp);
  EXPECT_NEAR(k(0), 0.8, 1e-15);
  EXPECT_NEAR(k(1), 0.2, 1e-15);
  const UpdateN<2> half = updater.update_with_gain(p, z, 0.5 * k);
  Eigen::Matrix2d expected;
  expected << 1.60, 0.40, 0.40, 1.85;
  EXPECT_LE((half.covariance - expected).cwiseAbs().maxCoeff(), 1e-12) << half.covariance;
  EXPECT_NEAR(half.mean(0), 0.8, 1e-12);  // 0.4 * 2
  EXPECT_NEAR(half.mean(1), 0.2, 1e-12);  // 0.1 * 2
  EXPECT_LE(asymmetry(half.covariance), 1e-12);
  EXPECT_GT(min_correlation_eigenvalue(half.covariance), 0.0);

  const UpdateN<2> optimal = updater.update(p, mp, z);
  Eigen::Matrix2d excess;
  excess << 0.8, 0.2, 0.2, 0.05;
  EXPECT_LE(((half.covariance - optimal.covariance) - excess).cwiseAbs().maxCoeff(), 1e-12);

  const UpdateN<2> short_form = first_state_updater({.use_joseph_form = false}).update_with_gain(p, z, 0.5 * k);
  EXPECT_GT((short_form.covariance - expected).cwiseAbs().maxCoeff(), 0.5);
}

// R = 1e-10 of the prior's position variance (1e-6 m^2 against 1e4 m^2),
// correlated, over 1e5 predict + update steps: every covariance stays
// symmetric and positive definite and the estimate follows the truth.
TEST(StabilityTrackKalman, TinyMeasurementNoiseOverAHundredThousandSteps) {
  const ConstantVelocityPredictor predictor(1.0);
  const KalmanUpdater updater(ConvertedMeasurementModel::measurement_matrix());
  std::mt19937 rng(7);
  std::normal_distribution<double> n01;
  const double dt = 0.1;
  const Eigen::Vector2d p0(1000, -2000), v(12, 30);
  GaussianState s;
  s.mean << p0, 0, 0;
  s.covariance = Eigen::Vector4d(1e4, 1e4, 1e2, 1e2).asDiagonal();
  PositionMeasurement z;
  z.covariance << 1e-6, 0.5e-6, 0.5e-6, 1e-6;
  const Eigen::Matrix2d l = z.covariance.llt().matrixL();
  double worst_asymmetry = 0, worst_eigen = 1;
  for (int k = 1; k <= 100000; ++k) {
    const double t = k * dt;
    const Prediction p = predictor.predict(s, t);
    z.value = p0 + v * t + l * Eigen::Vector2d(n01(rng), n01(rng));
    z.time_s = t;
    s = updater.update(p, z);
    worst_asymmetry = std::max(worst_asymmetry, asymmetry(s.covariance));
    worst_eigen = std::min(worst_eigen, min_correlation_eigenvalue(s.covariance));
    if (!(worst_eigen > 0)) break;
  }
  EXPECT_LE(worst_asymmetry, 1e-12);
  EXPECT_GT(worst_eigen, 0.0);
  EXPECT_LE((s.mean.head<2>() - (p0 + v * s.time_s)).norm(), 0.01);
  EXPECT_LE(s.covariance(0, 0), 2e-6);
}

// sigma_v = 0: no process noise, so the filter is recursive least squares
// and its variances shrink without bound (velocity as 1/k^3). With a nearly
// flat prior the position and velocity variances at the last of k
// measurements spaced T apart match the straight-line regression:
//   var(x_k) = sigma^2 2 (2k - 1) / (k (k + 1)),  var(v) = sigma^2 12 / (T^2 k (k^2 - 1))
// (tolerance 1e-6 relative: the prior adds information ~1e-8 of the data's).
TEST(StabilityTrackKalman, ZeroProcessNoiseOverManyStepsIsLeastSquares) {
  const ConstantVelocityPredictor predictor(0.0);
  const KalmanUpdater updater(ConvertedMeasurementModel::measurement_matrix());
  const double dt = 1.0, sigma2 = 1.0;
  GaussianState s;
  s.mean.setZero();
  s.covariance = Eigen::Vector4d(1e8, 1e8, 1e6, 1e6).asDiagonal();
  PositionMeasurement z;
  z.covariance = sigma2 * Eigen::Matrix2d::Identity();
  double worst_asymmetry = 0, worst_eigen = 1;
  for (int k = 1; k <= 100000; ++k) {
    const double t = (k - 1) * dt;
    const Prediction p = predictor.predict(s, t);
    z.value << 5 + 2 * t, -3 + 0.5 * t;
    z.time_s = t;
    s = updater.update(p, z);
    worst_asymmetry = std::max(worst_asymmetry, asymmetry(s.covariance));
    worst_eigen = std::min(worst_eigen, min_correlation_eigenvalue(s.covariance));
    if (k == 10 || k == 1000 || k == 100000) {
      const double kk = k;
      EXPECT_NEAR(s.covariance(0, 0), sigma2 * 2 * (2 * kk - 1) / (kk * (kk + 1)),
                  1e-6 * s.covariance(0, 0)) << k;
      EXPECT_NEAR(s.covariance(2, 2), sigma2 * 12 / (dt * dt * kk * (kk * kk - 1)), 1e-6 * s.covariance(2, 2))
          << k;
    }
  }
  EXPECT_LE(worst_asymmetry, 1e-12);
  EXPECT_GT(worst_eigen, 0.0);
  EXPECT_NEAR(s.mean(2), 2.0, 1e-9);
  EXPECT_NEAR(s.mean(3), 0.5, 1e-9);
}

// R = 0 with a degenerate prior: the position is known exactly and measured
// exactly, so S = 0.
TEST(StabilityTrackKalman, ExactMeasurementOfAnExactPositionIsASingularInnovation) {
  const KalmanUpdater updater(ConvertedMeasurementModel::measurement_matrix());
  Prediction p;
  p.mean << 1, 2, 3, 4;
  p.covariance = Eigen::Vector4d(0, 0, 1, 1).asDiagonal();
  EXPECT_THROW(updater.predict_measurement(p, Eigen::Matrix2d::Zero()), SingularInnovation);
  PositionMeasurement z;
  z.value << 1, 2;
  EXPECT_THROW(updater.update(p, z), SingularInnovation);
}

// A measurement vector that repeats a component, with R = 0: S = [[p, p],
// [p, p]] has rank 1 whatever the prior.
TEST(StabilityTrackKalman, DuplicateComponentWithZeroNoiseIsASingularInnovation) {
  Eigen::Matrix<double, 2, 2> h;
  h << 1, 0, 1, 0;
  const KalmanUpdaterT<2, 2> updater(h);
  PredictionN<2> p;
  p.mean << 0, 0;
  p.covariance << 3, 1, 1, 2;
  EXPECT_THROW(updater.predict_measurement(p, Eigen::Matrix2d::Zero()), SingularInnovation);
  // The same with a prior whose first variance is 1e-30: still singular, not
  // "small and fine".
  p.covariance << 1e-30, 0, 0, 2;
  EXPECT_THROW(updater.predict_measurement(p, Eigen::Matrix2d::Zero()), SingularInnovation);
}

// The same measurement twice with R = 0: after the first update the
// position covariance is zero up to rounding (~1e-30 m^2, not exactly 0),
// and the second innovation covariance is that residue: positive definite
// and well-conditioned in floating point, but below the resolution of the
// predicted position (kInnovationResolution), so it is refused too.
TEST(StabilityTrackKalman, RepeatedExactMeasurementIsASingularInnovation) {
  const KalmanUpdater updater(ConvertedMeasurementModel::measurement_matrix());
  Prediction p;
  p.mean << 10, 20, 1, -1;
  p.covariance << 30, 5, 4, 1,  //
      5, 20, 1, 3,              //
      4, 1, 6, 0.5,             //
      1, 3, 0.5, 5;
  PositionMeasurement z;
  z.value << 11, 19;
  const Update first = updater.update(p, z);
  EXPECT_GE(min_correlation_eigenvalue(first.covariance), -1e-12);
  const Eigen::Matrix2d position_block = first.covariance.topLeftCorner<2, 2>();
  EXPECT_LT(position_block.cwiseAbs().maxCoeff(), 1e-20);
  EXPECT_THROW(updater.predict_measurement(Prediction(first), z.covariance), SingularInnovation);
  EXPECT_THROW(updater.update(Prediction(first), z), SingularInnovation);
}

TEST(StabilityTrackKalman, NonFiniteInnovationIsANumericalError) {
  EXPECT_THROW(mahalanobis_distance<2>(Eigen::Vector2d(std::nan(""), 0), Eigen::Matrix2d::Identity()),
               semta::NumericalError);
}

}  // namespace
