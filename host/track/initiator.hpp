#pragma once
// Track initiation in two steps: every measurement no track claims starts a
// tentative track (the Initiator, the tracking part chosen by the scene's
// radar.initiation; Stone Soup's Initiator), which is confirmed once it has
// been updated confirm_hits times (HitCountConfirmer). The bidirectional
// pass starts its backward filter with the same initiator's initial state.
//
// Single-point initial state (Mallick and La Scala 2008, "Comparison of
// single-point and two-point difference track initiation algorithms using
// position measurements", Acta Automatica Sinica 34(3)): the mean is the converted position
// with zero velocity; the position covariance is the converted measurement's
// R, and each velocity component gets the variance of a uniform distribution
// on [-max_vel, max_vel], max_vel^2 / 3. max_vel bounds the speed and nothing
// else is known before a second measurement; the uniform variance covers
// every admissible velocity within 1.73 sigma, where (max_vel / 2)^2 would
// make the fastest admissible target a 2-sigma event.
#include <memory>

#include "track/measurement_model.hpp"
#include "track/track.hpp"

namespace semta::track {

class Initiator {
 public:
  virtual ~Initiator() = default;
  // The state of a track whose only measurement so far is this one.
  virtual GaussianState initial_state(const PositionMeasurement& measurement) const = 0;
  // A new tentative track, numbered `id`, from a measurement of `frame`.
  virtual Track initiate(const ConvertedMeasurement& measurement, int id, int frame) const = 0;
  // A copy for a holder that outlives the caller's (the smoother).
  virtual std::shared_ptr<const Initiator> clone() const = 0;
};

// radar.initiation = "single_point".
class TentativeTrackInitiator final : public Initiator {
 public:
  explicit TentativeTrackInitiator(double max_vel_mps);

  GaussianState initial_state(const PositionMeasurement& measurement) const override;
  Track initiate(const ConvertedMeasurement& measurement, int id, int frame) const override;
  std::shared_ptr<const Initiator> clone() const override {
    return std::make_shared<const TentativeTrackInitiator>(*this);
  }

  double velocity_variance() const { return velocity_var_; }

 private:
  double velocity_var_;
};

class HitCountConfirmer {
 public:
  explicit HitCountConfirmer(int confirm_hits) : confirm_hits_(confirm_hits) {}

  // Tentative -> confirmed when the track has confirm_hits updates after
  // the initiating measurement (0: confirmed at initiation).
  void confirm(Track& track) const {
    if (track.status == TrackStatus::tentative && track.updates >= confirm_hits_)
      track.status = TrackStatus::confirmed;
  }

 private:
  int confirm_hits_;
};

}  // namespace semta::track
