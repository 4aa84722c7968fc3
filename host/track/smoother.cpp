#include "track/smoother.hpp"

#include <map>

#include "core/errors.hpp"
#include "track/measurement_model.hpp"

namespace semta::track {

BidirectionalSmoother::BidirectionalSmoother(const Predictor& predictor, const Initiator& initiator,
                                             KalmanUpdaterOptions options)
    : predictor_(predictor.clone()),
      initiator_(initiator.clone()),
      filter_updater_(ConvertedMeasurementModel::measurement_matrix(), options),
      fusion_updater_(MatrixN<kStateSize>::Identity(), options) {}

BidirectionalSmoother BidirectionalSmoother::with_fusion_options(const KalmanUpdaterOptions& options) const {
  BidirectionalSmoother s = *this;
  s.fusion_updater_ = KalmanUpdaterT<kStateSize, kStateSize>(MatrixN<kStateSize>::Identity(), options);
  return s;
}

GaussianState BidirectionalSmoother::fuse(const GaussianState& forward, const GaussianState& backward) const {
  if (forward.time_s != backward.time_s)
    throw InternalError("track: fusing estimates of different times");
  GaussianMeasurementN<kStateSize> as_measurement;
  as_measurement.value = backward.mean;
  as_measurement.covariance = backward.covariance;
  as_measurement.time_s = backward.time_s;
  return fusion_updater_.update(Prediction(forward), as_measurement);
}

std::vector<SmoothedState> BidirectionalSmoother::smooth(std::span<const TrackRecord> records) const {
  for (std::size_t k = 1; k < records.size(); ++k) {
    if (records[k].track != records[0].track || records[k].unit != records[0].unit)
      throw InternalError("track: smoothing records of more than one track");
    if (records[k].time_s < records[k - 1].time_s)
      throw InternalError("track: smoothing records out of time order");
  }
  std::vector<SmoothedState> out(records.size());
  std::optional<GaussianState> backward;  // the backward filter, at the time of the last record visited
  for (std::size_t i = records.size(); i-- > 0;) {
    const TrackRecord& r = records[i];
    SmoothedState& s = out[i];
    s.frame = r.frame;
    s.time_s = r.time_s;
    s.forward.mean = r.mean;
    s.forward.covariance = r.covariance;
    s.forward.time_s = r.time_s;
    std::optional<Prediction> backward_here;
    if (backward) {
      backward_here = predictor_->predict(*backward, r.time_s);
      s.backward = *backward_here;
      s.combined = fuse(s.forward, *s.backward);
    } else {
      s.combined = s.forward;
    }
    if (r.associated) {
      PositionMeasurement z = r.measurement;
      z.time_s = r.time_s;
      if (backward_here)
        backward = filter_updater_.update(*backward_here, z);
      else
        backward = initiator_->initial_state(z);
    } else if (backward_here) {
      backward = *backward_here;
    }
  }
  return out;
}

std::vector<TrackRecord> smooth_history(std::span<const TrackRecord> history, const BidirectionalSmoother& smoother) {
  std::map<std::pair<int, int>, std::vector<std::size_t>> by_track;  // (unit, track) -> record indices
  for (std::size_t i = 0; i < history.size(); ++i) by_track[{history[i].unit, history[i].track}].push_back(i);
  std::vector<TrackRecord> out(history.begin(), history.end());
  std::vector<TrackRecord> one;
  for (const auto& [key, indices] : by_track) {
    one.clear();
    for (std::size_t i : indices) one.push_back(history[i]);
    const std::vector<SmoothedState> smoothed = smoother.smooth(one);
    for (std::size_t k = 0; k < indices.size(); ++k) {
      out[indices[k]].mean = smoothed[k].combined.mean;
      out[indices[k]].covariance = smoothed[k].combined.covariance;
    }
  }
  return out;
}

}  // namespace semta::track
