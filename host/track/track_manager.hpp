#pragma once
// Single-unit tracking: the short loop that composes the parts for one
// radar unit, frame by frame (the seed's Tracking_SingleUnit; Stone Soup's
// MultiTargetTracker in stonesoup/tracker/simple.py):
//
//   predict    every active track to the frame's time        ConstantVelocityPredictor
//   gate       coarse (range rate) then fine (Mahalanobis)   Gater
//   associate  nearest neighbour, one-to-one                 NearestNeighbourAssociator
//              the range glint weighed by its correlation   GlintCorrelation
//   update     Joseph-form Kalman update                     KalmanUpdater
//              then the measured radial velocity             RadialVelocityUpdater (use_radial_velocity)
//   confirm    tentative -> confirmed after confirm_hits     HitCountConfirmer
//   delete     after miss_max consecutive misses             MissCountDeleter
//   initiate   a tentative track per unclaimed measurement   TentativeTrackInitiator
//   record     one TrackRecord per track and frame
#include <optional>
#include <span>
#include <vector>

#include "measure/measurement.hpp"
#include "sim/geometry.hpp"
#include "track/associator.hpp"
#include "track/deleter.hpp"
#include "track/gater.hpp"
#include "track/glint_correlation.hpp"
#include "track/initiator.hpp"
#include "track/measurement_model.hpp"
#include "track/predictor.hpp"
#include "track/radial_velocity_updater.hpp"
#include "track/smoother.hpp"
#include "track/track.hpp"
#include "track/tracker_config.hpp"
#include "track/updater.hpp"

namespace semta::track {

class TrackManager {
 public:
  // Throws ConfigError for an out-of-range config (validate()).
  TrackManager(const sim::RadarUnit& unit, const TrackerConfig& config);

  // One frame. time_s is the time the frame's measurements refer to
  // (FrameClock::measurement_time); every measurement of the frame is taken
  // at that time. Measurements with angle_valid == false carry no angle and
  // are not used (the converted-position filter needs one). Times must not
  // decrease from frame to frame (InputError). Throws NumericalError for a
  // corrupt measurement (see ConvertedMeasurementModel::convert).
  void step(int frame, double time_s, std::span<const measure::Measurement> measurements);

  // Tracks not deleted, in id order.
  std::span<const Track> active_tracks() const { return tracks_; }

  // The track beam steering and the metrics follow: the confirmed track with
  // the most updates, ties to the lower id; nullptr when none is confirmed.
  const Track* primary_track() const;
  // The primary track, or (when there is none and include_tentative) the
  // tentative track with the most updates, ties to the lower id.
  const Track* steering_track(bool include_tentative) const;
  // Whether a measurement of the latest frame was associated to the primary track.
  bool primary_updated() const;

  // Cone angle from the unit's broadside (Measurement::angle_rad's
  // convention) of the primary track's mean predicted to time_s, at the
  // known altitude; nullopt without a primary track.
  std::optional<double> predicted_angle(double time_s) const;
  double predicted_angle(const Track& track, double time_s) const;

  // Every record so far, in frame order and, within a frame, id order.
  const std::vector<TrackRecord>& history() const { return history_; }
  // Hands the records over (for writing them out as they come) and starts an
  // empty history.
  std::vector<TrackRecord> take_history();
  std::vector<TrackRow> rows() const { return track_rows(history_); }
  // The history after the bidirectional pass (bi_single).
  std::vector<TrackRecord> smoothed_history() const;

  const TrackerConfig& config() const { return config_; }
  const ConvertedMeasurementModel& measurement_model() const { return model_; }
  const ConstantVelocityPredictor& predictor() const { return predictor_; }
  const TentativeTrackInitiator& initiator() const { return initiator_; }
  BidirectionalSmoother smoother() const;

 private:
  static int validated_miss_max(const TrackerConfig& config);
  // The track's weight g_N of a measurement's range glint at time_s
  // (glint_correlation.hpp (1)-(2)): the aspect rate from its prediction, N
  // the measurements it has taken, this one included.
  double glint_factor(const Track& track, const Prediction& prediction, double time_s) const;
  void record(const Track& track, int frame, bool associated, int measurement_index, double distance,
              const PositionMeasurement* measurement);

  TrackerConfig config_;
  int unit_index_;
  MissCountDeleter deleter_;  // first: its initialiser validates the config
  ConvertedMeasurementModel model_;
  ConstantVelocityPredictor predictor_;
  KalmanUpdater updater_;
  RadialVelocityUpdater radial_updater_;
  Gater gater_;
  NearestNeighbourAssociator associator_;
  TentativeTrackInitiator initiator_;
  HitCountConfirmer confirmer_;
  GlintCorrelation glint_;

  std::vector<Track> tracks_;
  std::vector<TrackRecord> history_;
  int next_id_ = 0;
  bool stepped_ = false;
  double last_time_s_ = 0;

  // Per-frame scratch, kept to reuse its storage.
  std::vector<ConvertedMeasurement> converted_;
  std::vector<Prediction> predictions_;
  std::vector<double> glint_factors_;
  std::vector<Hypothesis> hypotheses_;
  std::vector<char> claimed_;
};

}  // namespace semta::track
