#include "track/gater.hpp"

#include <algorithm>
#include <cmath>

namespace semta::track {

bool CoarseRangeGate::admits(const ConvertedMeasurementModel& model, const GaussianState& track_state,
                             const ConvertedMeasurement& measurement, double glint_factor) const {
  const Eigen::Vector2d xy = track_state.mean.head<2>();
  const double track_range = model.range_to(xy);
  const Eigen::RowVector2d g = model.range_gradient(xy);
  const double track_range_var = g * track_state.covariance.topLeftCorner<2, 2>() * g.transpose();
  const double range_var = measurement.range_var_m2 + std::max(glint_factor - 1.0, 0.0) * measurement.range_glint_var_m2;
  const double sigma = std::sqrt(range_var + std::max(track_range_var, 0.0));
  const double dt = std::abs(measurement.position.time_s - track_state.time_s);
  return std::abs(measurement.range_m - track_range) <= max_vel_mps_ * dt + n_sigmas_ * sigma;
}

namespace {

// The hypothesis of one measurement; whether it is inside the fine gate.
// File-local so that both gaters' loops inline it.
inline bool admit(const MahalanobisGate& fine, const KalmanUpdater& updater, std::size_t track, int index,
                  const Prediction& prediction, const ConvertedMeasurement& m, double glint_factor, Hypothesis& h) {
  h.track = track;
  h.measurement = index;
  h.measurement_prediction = updater.predict_measurement(prediction, with_glint_factor(m, glint_factor).covariance);
  h.distance = mahalanobis_distance<kMeasurementSize>(m.position.value - h.measurement_prediction.mean,
                                                      h.measurement_prediction.innovation_cholesky);
  return fine.admits(h.distance);
}

}  // namespace

void MahalanobisGater::gate(std::size_t track, const GaussianState&, const Prediction& prediction,
                            const ConvertedMeasurementModel&, std::span<const ConvertedMeasurement> measurements,
                            std::vector<Hypothesis>& out, double glint_factor) const {
  for (std::size_t i = 0; i < measurements.size(); ++i) {
    Hypothesis h;
    if (admit(fine_, updater_, track, static_cast<int>(i), prediction, measurements[i], glint_factor, h))
      out.push_back(std::move(h));
  }
}

RangeMahalanobisGater::RangeMahalanobisGater(const GateParameters& p, const KalmanUpdater& updater)
    : coarse_(p.max_vel_mps, p.coarse_gate_sigmas), fine_(p.dist_thresh), updater_(updater) {}

void RangeMahalanobisGater::gate(std::size_t track, const GaussianState& last_state, const Prediction& prediction,
                                 const ConvertedMeasurementModel& model,
                                 std::span<const ConvertedMeasurement> measurements, std::vector<Hypothesis>& out,
                                 double glint_factor) const {
  for (std::size_t i = 0; i < measurements.size(); ++i) {
    const ConvertedMeasurement& m = measurements[i];
    if (!coarse_.admits(model, last_state, m, glint_factor)) continue;
    Hypothesis h;
    if (admit(fine_, updater_, track, static_cast<int>(i), prediction, m, glint_factor, h)) out.push_back(std::move(h));
  }
}

}  // namespace semta::track
