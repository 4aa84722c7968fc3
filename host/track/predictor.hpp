#pragma once
// Prediction: the tracking part that moves a state to a new time (Stone
// Soup's Predictor, stonesoup/predictor/base.py), chosen by the scene's
// radar.motion_model. The single-unit tracker, its bidirectional pass and
// the multistatic tracker all predict with the one the scene names.
//
// Constant velocity (Stone Soup's KalmanPredictor with a ConstantVelocity
// transition model): x- = F x, P- = F P F^T + Q.
#include <memory>

#include "track/state.hpp"

namespace semta::track {

class Predictor {
 public:
  virtual ~Predictor() = default;

  // The state moved to time_s; a time before the state's predicts backward
  // (the bidirectional pass runs the same model in reverse).
  virtual Prediction predict(const GaussianState& prior, double time_s) const = 0;
  // The mean alone moved on by dt (beam steering needs no covariance).
  virtual VectorN<kStateSize> predict_mean(const VectorN<kStateSize>& mean, double dt) const = 0;
  // A copy for a holder that outlives the caller's (the smoother, the
  // multistatic tracker); predictors are immutable, so copies may be shared.
  virtual std::shared_ptr<const Predictor> clone() const = 0;
};

class ConstantVelocityPredictor final : public Predictor {
 public:
  // sigma_v is the scene's radar.sigma_v: the spectral density of the
  // continuous white-noise acceleration is q = sigma_v^2 (m^2/s^3), the same
  // on both ground axes.
  explicit ConstantVelocityPredictor(double sigma_v);

  // The state moved to time_s. A time before the state's time predicts
  // backward (the bidirectional pass): F(dt) with dt < 0 is F(|dt|)^-1, and
  // Q(dt) is the covariance of the same continuous noise over |dt| seen
  // backward, F(dt) Q(|dt|) F(dt)^T (see process_noise).
  Prediction predict(const GaussianState& prior, double time_s) const override;
  // F(dt) x, as the dense product (what the beam has always been steered by).
  VectorN<kStateSize> predict_mean(const VectorN<kStateSize>& mean, double dt) const override {
    return transition(dt) * mean;
  }
  std::shared_ptr<const Predictor> clone() const override {
    return std::make_shared<const ConstantVelocityPredictor>(*this);
  }

  // F(dt): per axis [[1, dt], [0, 1]], state order [x, y, vx, vy].
  static MatrixN<kStateSize> transition(double dt);

  // Continuous white-noise acceleration model, Bar-Shalom, Li and
  // Kirubarajan 2001, "Estimation with Applications to Tracking and
  // Navigation", section 6.2.2 (continuous white noise acceleration): per axis
  //   Q(T) = q [[T^3/3, T^2/2], [T^2/2, T]].
  // Written with |dt| and dt|dt| so that a negative dt gives
  //   q [[|dt|^3/3, -dt^2/2], [-dt^2/2, |dt|]] = F(dt) Q(|dt|) F(dt)^T,
  // the noise of the time-reversed model x_k = F(-T) x_{k+1} - F(-T) w_k.
  MatrixN<kStateSize> process_noise(double dt) const;

  double q() const { return q_; }

 private:
  double q_;
};

}  // namespace semta::track
