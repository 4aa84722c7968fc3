#include "track/predictor.hpp"

#include <cmath>
#include <string>

#include "core/errors.hpp"

namespace semta::track {

ConstantVelocityPredictor::ConstantVelocityPredictor(double sigma_v) : q_(sigma_v * sigma_v) {
  if (!(sigma_v >= 0) || !std::isfinite(sigma_v))
    throw ConfigError("track: sigma_v must be finite and >= 0, got " + std::to_string(sigma_v));
}

MatrixN<kStateSize> ConstantVelocityPredictor::transition(double dt) {
  MatrixN<kStateSize> f = MatrixN<kStateSize>::Identity();
  f(0, 2) = dt;
  f(1, 3) = dt;
  return f;
}

MatrixN<kStateSize> ConstantVelocityPredictor::process_noise(double dt) const {
  const double t = std::abs(dt);
  const double pp = q_ * t * t * t / 3.0;
  const double pv = q_ * dt * t / 2.0;
  const double vv = q_ * t;
  MatrixN<kStateSize> noise = MatrixN<kStateSize>::Zero();
  noise(0, 0) = noise(1, 1) = pp;
  noise(0, 2) = noise(2, 0) = noise(1, 3) = noise(3, 1) = pv;
  noise(2, 2) = noise(3, 3) = vv;
  return noise;
}

Prediction ConstantVelocityPredictor::predict(const GaussianState& prior, double time_s) const {
  const double dt = time_s - prior.time_s;
  Prediction p;
  if (prior.mean.allFinite() && prior.covariance.allFinite()) {
    // F = I + dt (e_0 e_2^T + e_1 e_3^T): F x and F P F^T written out. Each
    // entry is the dense product's sum without its terms 0 * a, which are
    // exact zeros for finite a, so the result is the dense product's bit for
    // bit at a fraction of the 4x4x4 multiply-adds.
    p.mean = prior.mean;
    p.mean[0] += dt * prior.mean[2];
    p.mean[1] += dt * prior.mean[3];
    MatrixN<kStateSize> fp = prior.covariance;  // F P: rows 0, 1 += dt rows 2, 3
    fp.row(0) += dt * prior.covariance.row(2);
    fp.row(1) += dt * prior.covariance.row(3);
    p.covariance = fp;  // (F P) F^T: columns 0, 1 += dt columns 2, 3
    p.covariance.col(0) += dt * fp.col(2);
    p.covariance.col(1) += dt * fp.col(3);
  } else {  // 0 * inf is NaN in the dense product: keep its answer
    const MatrixN<kStateSize> f = transition(dt);
    p.mean = f * prior.mean;
    p.covariance.noalias() = f * prior.covariance * f.transpose();
  }
  p.covariance += process_noise(dt);
  // F P F^T + Q is symmetric in exact arithmetic; the product rounds each
  // triangle differently, so take the symmetric part (docs/ARCHITECTURE.md, numerics).
  p.covariance = 0.5 * (p.covariance + p.covariance.transpose()).eval();
  p.time_s = time_s;
  return p;
}

}  // namespace semta::track
