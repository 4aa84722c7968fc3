#pragma once
// The Kalman update of a linear-Gaussian measurement z = H x + v, v ~ N(0, R)
// (Stone Soup's KalmanUpdater): predict the measurement, then correct the
// prediction with the innovation nu = z - H x-.
//
//   S  = H P- H^T + R            factored S = L L^T (Cholesky), never inverted
//   K  = P- H^T S^-1             by solving S K^T = H P-
//   x+ = x- + K nu
//   P+ = (I - K H) P- (I - K H)^T + K R K^T      (Joseph form)
//
// The Joseph form (Bucy and Joseph 1968; Bar-Shalom, Li and Kirubarajan 2001,
// ch. 5) is a sum of two positive semi-definite terms, so rounding cannot make
// P+ indefinite the way the short form (I - K H) P- can when R << H P- H^T,
// and it is the true covariance of the estimate for any gain K, not only the
// optimal one. Both numerical choices are explicit options, as Stone Soup's
// use_joseph_cov and force_symmetric_covariance are.
//
// A singular or non-positive-definite S (R = 0 with a degenerate prior, a
// measurement vector that repeats a component, an exact measurement
// repeated) is an error, thrown as SingularInnovation: the distance and the
// gain do not exist there, and continuing would hand NaN or a negative
// distance to the gate.
#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <string>

#include "core/errors.hpp"
#include "track/spd_factor.hpp"
#include "track/state.hpp"

namespace semta::track {

struct KalmanUpdaterOptions {
  bool use_joseph_form = true;  // false: P+ = (I - K H) P-, exact only for the optimal gain in exact arithmetic
  bool force_symmetric = true;  // replace P+ by (P+ + P+^T) / 2
  // The conditioning test of S (kMinInnovationRcond): true first computes
  // the exact reciprocal condition from the factor's inverse
  // (track/spd_factor.hpp, ~20 ns for a 4x4) and asks Eigen's 1-norm
  // estimate (LLT::rcond, ~300 ns) only where that fails; the estimate is
  // never below the exact value, so the decisions, the factor and every
  // result are the same either way. false: the estimate always (the
  // behaviour before; kept so the benchmark can show the difference).
  bool exact_condition_first = true;
  // true: S is factored by the fixed-size Cholesky of track/spd_factor.hpp
  // and the gain solved with that factor by written-out substitution (for
  // the 4x4 of the two-filter fusion several times faster than Eigen's LLT
  // and its triangular solves with a matrix right-hand side); the same
  // equations and the same decisions (a factor that fails or an exact
  // condition below the bound falls back to Eigen's LLT and its verdict),
  // results equal to rounding. false (the default) keeps the single-unit tracks bit for bit
  // as they were; the multistatic tracker asks for true.
  bool fixed_size_factor = false;
};

// S was not finite, not positive definite, too ill-conditioned to solve
// with (reciprocal condition number below kMinInnovationRcond), or below the
// resolution of the predicted measurement (kInnovationResolution).
class SingularInnovation : public NumericalError {
 public:
  using NumericalError::NumericalError;
};

// Below this reciprocal condition number a solve with S keeps fewer than 4
// of the 16 significant digits of double, so the gain and the Mahalanobis
// distance mean nothing. It is taken of the correlation form
// D^-1/2 S D^-1/2 (D = diag S, Eigen's LLT::rcond, a 1-norm estimate), so it
// does not depend on units: the fusion of the bidirectional pass mixes m^2
// and (m/s)^2 in one S. A genuine converted-position S is far above it: for
// [[1, rho], [rho, 1]] the rcond is (1 - |rho|) / (1 + |rho|), about
// (sigma_R / sigma_cross)^2 = 1e-6 even for a 1 m range sigma against a 1 km
// cross-range sigma on a diagonal line of sight.
inline constexpr double kMinInnovationRcond = 1e-12;

// The innovation nu = z - H x- is rounded to about eps |H x-|. A standard
// deviation sqrt(S_ii) below kInnovationResolution |H x-|_i (1e4 eps) leaves
// fewer than 4 digits of nu / sigma: the distance is rounding noise over
// rounding noise, however well-conditioned S looks. This is what an exact
// (R = 0) measurement repeated after an exact update produces: the first
// update leaves a position covariance that is zero up to rounding
// (~1e-30 m^2), and a small but "positive definite" residue is not a
// variance.
inline constexpr double kInnovationResolution = 1e4 * std::numeric_limits<double>::epsilon();

// The Mahalanobis distance d = sqrt(nu^T S^-1 nu) = ||L^-1 nu|| from the
// Cholesky factor S = L L^T: one triangular solve, non-negative by
// construction (Mahalanobis 1936; the fine gate of the seed's
// MahanalobisDistance).
template <int M>
double mahalanobis_distance(const VectorN<M>& innovation, const MatrixN<M>& cholesky_lower) {
  if (!innovation.allFinite()) throw NumericalError("track: innovation is not finite");
  return cholesky_lower.template triangularView<Eigen::Lower>().solve(innovation).norm();
}

template <int Nx, int Nz>
class KalmanUpdaterT {
 public:
  using MeasurementMatrix = Eigen::Matrix<double, Nz, Nx>;
  using Gain = Eigen::Matrix<double, Nx, Nz>;
  using MeasurementPredictionT = MeasurementPredictionN<Nz, Nx>;

  explicit KalmanUpdaterT(const MeasurementMatrix& h, KalmanUpdaterOptions options = {})
      : h_(h), options_(options) {}

  const MeasurementMatrix& measurement_matrix() const { return h_; }
  const KalmanUpdaterOptions& options() const { return options_; }

  // H x- and S = H P- H^T + R, factored. Throws SingularInnovation.
  MeasurementPredictionT predict_measurement(const PredictionN<Nx>& prediction,
                                             const MatrixN<Nz>& measurement_covariance) const {
    MeasurementPredictionT mp;
    mp.mean.noalias() = h_ * prediction.mean;
    mp.cross_covariance.noalias() = prediction.covariance * h_.transpose();
    mp.covariance.noalias() = h_ * mp.cross_covariance;
    mp.covariance += measurement_covariance;
    mp.covariance = 0.5 * (mp.covariance + mp.covariance.transpose()).eval();
    if (!mp.covariance.allFinite() || !mp.cross_covariance.allFinite())
      throw SingularInnovation("track: innovation covariance S is not finite");
    if (!(mp.covariance.diagonal().array() > 0).all())
      throw SingularInnovation("track: innovation covariance S is not positive definite");
    const VectorN<Nz> sigma = mp.covariance.diagonal().cwiseSqrt();
    if (!(sigma.array() >= kInnovationResolution * mp.mean.array().abs()).all())
      throw SingularInnovation("track: innovation covariance S is below the resolution of the predicted measurement");
    // Factor the correlation form C = D^-1/2 S D^-1/2; then S = L L^T with
    // L = D^1/2 L_C (lower triangular with a positive diagonal: the
    // Cholesky factor of S), and the condition is judged free of units.
    const VectorN<Nz> scale = sigma.cwiseInverse();
    const MatrixN<Nz> correlation = scale.asDiagonal() * mp.covariance * scale.asDiagonal();
    if (options_.fixed_size_factor) {
      MatrixN<Nz> lower;
      if (cholesky_lower<Nz>(correlation, lower) &&
          exact_rcond<Nz>(correlation, inverse_from_cholesky<Nz>(lower)) >= kMinInnovationRcond) {
        mp.innovation_cholesky.noalias() = sigma.asDiagonal() * lower;
        return mp;
      }
    }
    const Eigen::LLT<MatrixN<Nz>> correlation_factor(correlation);
    if (correlation_factor.info() != Eigen::Success)
      throw SingularInnovation("track: innovation covariance S is not positive definite");
    if (!(options_.exact_condition_first &&
          exact_rcond_passes<Nz>(correlation, correlation_factor, kMinInnovationRcond))) {
      const double rcond = correlation_factor.rcond();
      if (!(rcond >= kMinInnovationRcond))
        throw SingularInnovation("track: innovation covariance S is singular (rcond " + std::to_string(rcond) + ")");
    }
    mp.innovation_cholesky.noalias() = sigma.asDiagonal() * MatrixN<Nz>(correlation_factor.matrixL());
    return mp;
  }

  // K = P- H^T S^-1, from L L^T K^T = (P- H^T)^T: two triangular solves.
  Gain gain(const MeasurementPredictionT& mp) const {
    if (options_.fixed_size_factor)  // the same two triangular solves, written out for the fixed size
      return cholesky_solve<Nz, Nx>(mp.innovation_cholesky, mp.cross_covariance.transpose().eval()).transpose();
    const auto l = mp.innovation_cholesky.template triangularView<Eigen::Lower>();
    Eigen::Matrix<double, Nz, Nx> kt = l.solve(mp.cross_covariance.transpose());
    kt = l.transpose().solve(kt);
    return kt.transpose();
  }

  // The posterior with the optimal gain, reusing a measurement prediction
  // the gate already made for this measurement.
  UpdateN<Nx> update(const PredictionN<Nx>& prediction, const MeasurementPredictionT& mp,
                     const GaussianMeasurementN<Nz>& measurement) const {
    return update_with_gain(prediction, measurement, gain(mp));
  }

  UpdateN<Nx> update(const PredictionN<Nx>& prediction, const GaussianMeasurementN<Nz>& measurement) const {
    return update(prediction, predict_measurement(prediction, measurement.covariance), measurement);
  }

  // The posterior for a gain chosen by the caller (a sub-optimal gain, a
  // gain from elsewhere). With the Joseph form the covariance is the true
  // error covariance of x+ for that gain.
  UpdateN<Nx> update_with_gain(const PredictionN<Nx>& prediction, const GaussianMeasurementN<Nz>& measurement,
                               const Gain& k) const {
    UpdateN<Nx> post;
    post.time_s = prediction.time_s;
    post.mean = prediction.mean;
    post.mean.noalias() += k * (measurement.value - h_ * prediction.mean);
    MatrixN<Nx> a = MatrixN<Nx>::Identity();
    a.noalias() -= k * h_;
    if (options_.use_joseph_form) {
      const MatrixN<Nx> ap = a * prediction.covariance;
      post.covariance.noalias() = ap * a.transpose();
      const Gain kr = k * measurement.covariance;
      post.covariance.noalias() += kr * k.transpose();
    } else {
      post.covariance.noalias() = a * prediction.covariance;
    }
    if (options_.force_symmetric) post.covariance = 0.5 * (post.covariance + post.covariance.transpose()).eval();
    if (!post.mean.allFinite() || !post.covariance.allFinite())
      throw NumericalError("track: Kalman update produced a non-finite state");
    return post;
  }

 private:
  MeasurementMatrix h_;
  KalmanUpdaterOptions options_;
};

// The tracking filter: 4-state constant velocity measured in converted
// position (H = [I 0]), and the two-filter fusion of the bidirectional pass,
// which is an update with the full state measured (H = I).
extern template class KalmanUpdaterT<kStateSize, kMeasurementSize>;
extern template class KalmanUpdaterT<kStateSize, kStateSize>;
using KalmanUpdater = KalmanUpdaterT<kStateSize, kMeasurementSize>;

}  // namespace semta::track
