#pragma once
// Single-unit tracking: the short loop that composes the parts for one
// radar unit, frame by frame (the seed's Tracking_SingleUnit; Stone Soup's
// MultiTargetTracker in stonesoup/tracker/simple.py). The parts are the
// interfaces of track/tracking_parts.hpp, made from the scene's words or
// handed in:
//
//   predict    every active track to the frame's time        Predictor      radar.motion_model
//   gate       the measurements each track may take          Gater          radar.gating
//              (the range glint weighed by its correlation: GlintCorrelation)
//   associate  the whole frame's hypotheses at once          Associator     radar.association
//   update     per track: missed (coast), one hypothesis,    TrackUpdater   radar.update
//              or weighted ones (each updated, the mixture
//              reduced by moment matching)
//   confirm    tentative -> confirmed after confirm_hits     HitCountConfirmer
//   delete     every track the deleter calls lost            Deleter        radar.deletion
//   initiate   a tentative track per unclaimed measurement   Initiator      radar.initiation
//   record     one TrackRecord per track and frame
#include <optional>
#include <span>
#include <vector>

#include "measure/measurement.hpp"
#include "sim/geometry.hpp"
#include "track/association.hpp"
#include "track/glint_correlation.hpp"
#include "track/initiator.hpp"
#include "track/measurement_model.hpp"
#include "track/smoother.hpp"
#include "track/track.hpp"
#include "track/tracker_config.hpp"
#include "track/tracking_parts.hpp"

namespace semta::track {

class TrackManager {
 public:
  // The parts the config's choices name (make_tracking_parts). Throws
  // ConfigError for an out-of-range config (validate()).
  TrackManager(const sim::RadarUnit& unit, const TrackerConfig& config);
  // The given parts; the config still sets confirm_hits, the glint model,
  // initiate_from_gated and the smoother's options. Throws InternalError
  // for a missing part.
  TrackManager(const sim::RadarUnit& unit, const TrackerConfig& config, TrackingParts parts);

  // One frame. time_s is the time the frame's measurements refer to
  // (FrameClock::measurement_time); every measurement of the frame is taken
  // at that time. Measurements with angle_valid == false carry no angle and
  // are not used (the converted-position filter needs one). Times must not
  // decrease from frame to frame (InputError). Throws NumericalError for a
  // corrupt measurement (see ConvertedMeasurementModel::convert), and
  // InternalError for a part that breaks its contract (a hypothesis outside
  // the frame; an association with the wrong track count, another track's
  // hypothesis, or a weight not finite and >= 0).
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
  const TrackingParts& parts() const { return parts_; }
  const Predictor& predictor() const { return *parts_.predictor; }
  const Initiator& initiator() const { return *parts_.initiator; }
  BidirectionalSmoother smoother() const;

 private:
  static const TrackerConfig& validated(const TrackerConfig& config);
  // The track's weight g_N of a measurement's range glint at time_s
  // (glint_correlation.hpp (1)-(2)): the aspect rate from its prediction, N
  // the measurements it has taken, this one included.
  double glint_factor(const Track& track, const Prediction& prediction, double time_s) const;
  // The association's entry for track k checked against the frame.
  void check_association(std::size_t k) const;
  // Track k updated by weighted hypotheses: each term's posterior (the
  // prediction for the missed detection), reduced to one Gaussian; the
  // dominant measurement term is the one recorded (the bidirectional pass
  // re-filters it). Returns that term's hypothesis, or nullptr when the
  // terms hold no measurement (the track coasts).
  const Hypothesis* update_weighted(std::size_t k, std::span<const measure::Measurement> measurements);
  void record(const Track& track, int frame, bool associated, int measurement_index, double distance,
              const PositionMeasurement* measurement);

  TrackerConfig config_;  // first: its initialiser validates the config
  int unit_index_;
  ConvertedMeasurementModel model_;
  TrackingParts parts_;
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
  Association association_;
  std::vector<char> claimed_;
  std::vector<GaussianState> mixture_;
  std::vector<double> mixture_weights_;
};

}  // namespace semta::track
