#include "track/track_manager.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.hpp"
#include "track/mixture_reduction.hpp"

namespace semta::track {

const TrackerConfig& TrackManager::validated(const TrackerConfig& config) {
  validate(config);
  return config;
}

TrackManager::TrackManager(const sim::RadarUnit& unit, const TrackerConfig& config)
    : TrackManager(unit, config, make_tracking_parts(unit, config)) {}

TrackManager::TrackManager(const sim::RadarUnit& unit, const TrackerConfig& config, TrackingParts parts)
    : config_(validated(config)),
      unit_index_(unit.index),
      model_(unit, config.target_altitude_m),
      parts_(std::move(parts)),
      confirmer_(config.confirm_hits),
      glint_(config.target_extent_m, config.wavelength_m) {
  if (!parts_.predictor || !parts_.gater || !parts_.associator || !parts_.updater || !parts_.initiator ||
      !parts_.deleter)
    throw InternalError("track: a tracker needs every part (predictor, gater, associator, updater, initiator, deleter)");
}

double TrackManager::glint_factor(const Track& track, const Prediction& prediction, double time_s) const {
  if (!glint_.enabled()) return 1.0;
  // omega = |v_perp| / R: the rate at which the line of sight turns across
  // the target, from the predicted ground position and velocity.
  const Eigen::Vector3d r(prediction.mean[0] - model_.unit().position.x(),
                          prediction.mean[1] - model_.unit().position.y(),
                          model_.target_altitude_m() - model_.unit().position.z());
  const double range = r.norm();
  if (!(range > 0)) return 1.0;
  const Eigen::Vector3d v(prediction.mean[2], prediction.mean[3], 0.0);
  const Eigen::Vector3d los = r / range;
  const double aspect_rate = (v - v.dot(los) * los).norm() / range;
  const double rho = glint_.frame_correlation(aspect_rate, time_s - track.state.time_s);
  return GlintCorrelation::white_equivalent_factor(rho, track.updates + 2);
}

void TrackManager::step(int frame, double time_s, std::span<const measure::Measurement> measurements) {
  if (!std::isfinite(time_s)) throw InputError("track: frame " + std::to_string(frame) + " has a non-finite time");
  if (stepped_ && time_s < last_time_s_)
    throw InputError("track: frame " + std::to_string(frame) + " at " + std::to_string(time_s) +
                     " s is earlier than the previous frame at " + std::to_string(last_time_s_) + " s");
  stepped_ = true;
  last_time_s_ = time_s;

  converted_.clear();
  for (std::size_t i = 0; i < measurements.size(); ++i) {
    if (!measurements[i].angle_valid) continue;
    converted_.push_back(model_.convert(measurements[i], static_cast<int>(i)));
    converted_.back().position.time_s = time_s;
  }

  // Predict and gate.
  predictions_.resize(tracks_.size());
  glint_factors_.resize(tracks_.size());
  hypotheses_.clear();
  for (std::size_t k = 0; k < tracks_.size(); ++k) {
    predictions_[k] = parts_.predictor->predict(tracks_[k].state, time_s);
    glint_factors_[k] = glint_factor(tracks_[k], predictions_[k], time_s);
    parts_.gater->gate(k, tracks_[k].state, predictions_[k], model_, converted_, hypotheses_, glint_factors_[k]);
  }
  for (const Hypothesis& h : hypotheses_)
    if (h.track >= tracks_.size() || h.measurement < 0 || static_cast<std::size_t>(h.measurement) >= converted_.size())
      throw InternalError("track: the gater made a hypothesis of track index " + std::to_string(h.track) +
                          " and measurement " + std::to_string(h.measurement) + " outside the frame");

  // Associate, the whole frame at once. claimed_: 0 free, 1 inside some
  // gate, 2 used by an update.
  parts_.associator->associate({hypotheses_, tracks_.size(), converted_.size()}, association_);
  if (association_.track_count() != tracks_.size())
    throw InternalError("track: the association has " + std::to_string(association_.track_count()) +
                        " entries for " + std::to_string(tracks_.size()) + " tracks");
  claimed_.assign(converted_.size(), 0);
  if (!config_.initiate_from_gated)
    for (const Hypothesis& h : hypotheses_) claimed_[h.measurement] = 1;

  // Update or coast, confirm, delete.
  for (std::size_t k = 0; k < tracks_.size(); ++k) {
    Track& t = tracks_[k];
    check_association(k);
    const int hard = association_.hard(k);
    const Hypothesis* used = nullptr;  // the hypothesis recorded for the update
    PositionMeasurement weighed;       // its measurement as the gate weighed it
    if (hard >= 0) {
      used = &hypotheses_[static_cast<std::size_t>(hard)];
      const ConvertedMeasurement& m = converted_[used->measurement];
      // As the gate weighed it; recorded so, the backward pass refilters it the same way.
      weighed = with_glint_factor(m, glint_factors_[k]);
      t.state = parts_.updater->update(predictions_[k], used->measurement_prediction, weighed,
                                       measurements[static_cast<std::size_t>(m.index)]);
    } else if (!association_.terms(k).empty()) {
      used = update_weighted(k, measurements);
      if (used) weighed = with_glint_factor(converted_[used->measurement], glint_factors_[k]);
    }
    if (used) {
      ++t.updates;
      t.consecutive_misses = 0;
      t.associated_this_frame = true;
      for (const WeightedHypothesis& term : association_.terms(k))
        if (term.hypothesis >= 0) claimed_[hypotheses_[term.hypothesis].measurement] = 2;
      confirmer_.confirm(t);
    } else {
      t.state = predictions_[k];
      ++t.consecutive_misses;
      t.associated_this_frame = false;
    }
    if (parts_.deleter->should_delete(t)) t.status = TrackStatus::deleted;
    if (used)
      record(t, frame, true, converted_[used->measurement].index, used->distance, &weighed);
    else
      record(t, frame, false, -1, 0.0, nullptr);
  }
  std::erase_if(tracks_, [](const Track& t) { return t.status == TrackStatus::deleted; });

  // Initiate from what no track claimed.
  for (std::size_t j = 0; j < converted_.size(); ++j) {
    if (claimed_[j] != 0) continue;
    Track t = parts_.initiator->initiate(converted_[j], next_id_++, frame);
    confirmer_.confirm(t);
    record(t, frame, true, converted_[j].index, 0.0, &converted_[j].position);
    tracks_.push_back(std::move(t));
  }
}

void TrackManager::check_association(std::size_t k) const {
  for (const WeightedHypothesis& term : association_.terms(k)) {
    if (!(term.weight >= 0) || !std::isfinite(term.weight))
      throw InternalError("track: an association weight of track index " + std::to_string(k) +
                          " is not finite and >= 0");
    if (term.hypothesis == WeightedHypothesis::kMissedDetection) continue;
    if (term.hypothesis < 0 || static_cast<std::size_t>(term.hypothesis) >= hypotheses_.size() ||
        hypotheses_[static_cast<std::size_t>(term.hypothesis)].track != k)
      throw InternalError("track: the association gives track index " + std::to_string(k) +
                          " a hypothesis that is not one of its own");
  }
}

const Hypothesis* TrackManager::update_weighted(std::size_t k, std::span<const measure::Measurement> measurements) {
  mixture_.clear();
  mixture_weights_.clear();
  const Hypothesis* dominant = nullptr;
  double dominant_weight = -1;
  for (const WeightedHypothesis& term : association_.terms(k)) {
    if (term.hypothesis == WeightedHypothesis::kMissedDetection) {
      mixture_.push_back(predictions_[k]);
    } else {
      const Hypothesis& h = hypotheses_[static_cast<std::size_t>(term.hypothesis)];
      const ConvertedMeasurement& m = converted_[h.measurement];
      mixture_.push_back(parts_.updater->update(predictions_[k], h.measurement_prediction,
                                                with_glint_factor(m, glint_factors_[k]),
                                                measurements[static_cast<std::size_t>(m.index)]));
      if (term.weight > dominant_weight) {  // ties to the first, so the order of the terms decides
        dominant = &h;
        dominant_weight = term.weight;
      }
    }
    mixture_weights_.push_back(term.weight);
  }
  if (!dominant) return nullptr;  // the missed detection alone: the track coasts
  tracks_[k].state = reduce_mixture(mixture_, mixture_weights_);
  return dominant;
}

void TrackManager::record(const Track& t, int frame, bool associated, int measurement_index, double distance,
                          const PositionMeasurement* measurement) {
  TrackRecord r;
  r.unit = unit_index_;
  r.track = t.id;
  r.frame = frame;
  r.time_s = t.state.time_s;
  r.mean = t.state.mean;
  r.covariance = t.state.covariance;
  r.status = t.status;
  r.associated = associated;
  r.measurement_index = measurement_index;
  r.distance = distance;
  if (measurement) r.measurement = *measurement;
  history_.push_back(r);
}

namespace {

// Most updates, ties to the lower id (tracks are held in id order, so the
// first of the most-updated wins).
const Track* most_updated(std::span<const Track> tracks, TrackStatus status) {
  const Track* best = nullptr;
  for (const Track& t : tracks)
    if (t.status == status && (!best || t.updates > best->updates)) best = &t;
  return best;
}

}  // namespace

const Track* TrackManager::primary_track() const { return most_updated(tracks_, TrackStatus::confirmed); }

const Track* TrackManager::steering_track(bool include_tentative) const {
  const Track* p = primary_track();
  if (p || !include_tentative) return p;
  return most_updated(tracks_, TrackStatus::tentative);
}

bool TrackManager::primary_updated() const {
  const Track* p = primary_track();
  return p && p->associated_this_frame;
}

double TrackManager::predicted_angle(const Track& track, double time_s) const {
  const Eigen::Vector4d x = parts_.predictor->predict_mean(track.state.mean, time_s - track.state.time_s);
  return model_.cone_angle_to(x.head<2>());
}

std::optional<double> TrackManager::predicted_angle(double time_s) const {
  const Track* p = primary_track();
  if (!p) return std::nullopt;
  return predicted_angle(*p, time_s);
}

std::vector<TrackRecord> TrackManager::take_history() {
  std::vector<TrackRecord> out;
  out.swap(history_);
  return out;
}

BidirectionalSmoother TrackManager::smoother() const {
  return BidirectionalSmoother(*parts_.predictor, *parts_.initiator, config_.updater);
}

std::vector<TrackRecord> TrackManager::smoothed_history() const { return smooth_history(history_, smoother()); }

}  // namespace semta::track
