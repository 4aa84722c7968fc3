#pragma once
// The track update: the tracking part that turns a prediction and one
// hypothesis into a posterior (Stone Soup's Updater), chosen by the scene's
// radar.update:
//   position_radial_velocity  the converted-position Kalman update, then the
//                             measured radial velocity as a second EKF row
//                             (RadialVelocityUpdater) where the measurement
//                             has one (a finite value with a variance > 0);
//   position                  the converted-position update alone.
// Both reuse the measurement prediction the gater made for the hypothesis,
// so S is factored once per pair. A weighted association updates with
// each of its hypotheses and reduces the mixture (mixture_reduction.hpp).
#include "measure/measurement.hpp"
#include "sim/geometry.hpp"
#include "track/radial_velocity_updater.hpp"
#include "track/state.hpp"
#include "track/updater.hpp"

namespace semta::track {

class TrackUpdater {
 public:
  virtual ~TrackUpdater() = default;
  // position: the converted measurement as the track weighs it
  // (with_glint_factor); prediction_of_position: the gater's H x- and S for
  // it; raw: the measurement as the unit reported it (radial velocity).
  virtual Update update(const Prediction& prediction, const MeasurementPrediction& prediction_of_position,
                        const PositionMeasurement& position, const measure::Measurement& raw) const = 0;
};

class PositionUpdater final : public TrackUpdater {
 public:
  explicit PositionUpdater(const KalmanUpdater& position) : position_(position) {}
  Update update(const Prediction& prediction, const MeasurementPrediction& prediction_of_position,
                const PositionMeasurement& position, const measure::Measurement& raw) const override;

 private:
  KalmanUpdater position_;
};

class PositionRadialVelocityUpdater final : public TrackUpdater {
 public:
  PositionRadialVelocityUpdater(const KalmanUpdater& position, const RadialVelocityUpdater& radial)
      : position_(position), radial_(radial) {}
  Update update(const Prediction& prediction, const MeasurementPrediction& prediction_of_position,
                const PositionMeasurement& position, const measure::Measurement& raw) const override;

 private:
  KalmanUpdater position_;
  RadialVelocityUpdater radial_;
};

}  // namespace semta::track
