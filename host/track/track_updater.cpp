#include "track/track_updater.hpp"

#include <cmath>

namespace semta::track {

Update PositionUpdater::update(const Prediction& prediction, const MeasurementPrediction& prediction_of_position,
                               const PositionMeasurement& position, const measure::Measurement&) const {
  return position_.update(prediction, prediction_of_position, position);
}

Update PositionRadialVelocityUpdater::update(const Prediction& prediction,
                                             const MeasurementPrediction& prediction_of_position,
                                             const PositionMeasurement& position,
                                             const measure::Measurement& raw) const {
  const Update after_position = position_.update(prediction, prediction_of_position, position);
  if (!(raw.radial_velocity_var > 0 && std::isfinite(raw.radial_velocity_mps))) return after_position;
  return radial_.update(after_position, raw.radial_velocity_mps, raw.radial_velocity_var);
}

}  // namespace semta::track
