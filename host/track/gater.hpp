#pragma once
// Gating: which measurements are plausible for a track (the seed's
// Tracking_SingleUnit and MahanalobisDistance), the tracking part that makes
// the frame's hypotheses (Stone Soup's hypothesiser with a gate), chosen by
// the scene's radar.gating: range_mahalanobis (the coarse gate, then the
// fine one) or mahalanobis (the fine gate alone).
//
// Coarse gate: "eliminates all detections which have a larger change in
// range than is possible during the frame time, based on a maximum target
// velocity": |R_meas - R_track| <= max_vel |dt| + n_sigma sigma, where
// R_track is the range of the track's last state from the unit and
// sigma^2 = var_R(measurement) + grad_R P_xy grad_R^T is the variance of the
// difference of the two ranges (the measurement's own range variance plus
// the track's position covariance projected on the line of sight), so the
// gate does not reject a target that did not move but was measured with
// noise. It needs no matrix solve and throws away clutter cheaply.
//
// Fine gate: the Mahalanobis distance of the innovation,
// d = sqrt(nu^T S^-1 nu) <= dist_thresh (a distance, not its square; under
// the Gaussian model d^2 is chi-square with 2 degrees of freedom, so the
// default 4 keeps a true measurement with probability 1 - exp(-8) = 0.9997).
#include <span>
#include <vector>

#include "track/hypothesis.hpp"
#include "track/measurement_model.hpp"
#include "track/updater.hpp"

namespace semta::track {

struct GateParameters {
  double max_vel_mps = 0;          // radar.max_vel
  double dist_thresh = 0;          // radar.dist_thresh (Mahalanobis distance)
  double coarse_gate_sigmas = 3.0;  // n_sigma: margin for range noise in the coarse gate
};

class CoarseRangeGate {
 public:
  CoarseRangeGate(double max_vel_mps, double n_sigmas) : max_vel_mps_(max_vel_mps), n_sigmas_(n_sigmas) {}

  // track_state: the track's last state (its time is the start of dt).
  bool admits(const ConvertedMeasurementModel& model, const GaussianState& track_state,
              const ConvertedMeasurement& measurement, double glint_factor = 1.0) const;

 private:
  double max_vel_mps_;
  double n_sigmas_;
};

class MahalanobisGate {
 public:
  explicit MahalanobisGate(double dist_thresh) : dist_thresh_(dist_thresh) {}
  bool admits(double distance) const { return distance <= dist_thresh_; }

 private:
  double dist_thresh_;
};

class Gater {
 public:
  virtual ~Gater() = default;

  // Appends to `out` one hypothesis per measurement that passes the gate
  // for this track, in measurement order. last_state: the track's state
  // before prediction; prediction: at the frame's time. glint_factor: the
  // track's weight of the measurements' correlated range glint
  // (with_glint_factor; 1 weighs it as white noise). One call per track and
  // frame, so the dispatch is not paid per measurement.
  virtual void gate(std::size_t track, const GaussianState& last_state, const Prediction& prediction,
                    const ConvertedMeasurementModel& model, std::span<const ConvertedMeasurement> measurements,
                    std::vector<Hypothesis>& out, double glint_factor) const = 0;
};

// The fine gate alone: every measurement within dist_thresh.
class MahalanobisGater final : public Gater {
 public:
  MahalanobisGater(double dist_thresh, const KalmanUpdater& updater) : fine_(dist_thresh), updater_(updater) {}

  void gate(std::size_t track, const GaussianState& last_state, const Prediction& prediction,
            const ConvertedMeasurementModel& model, std::span<const ConvertedMeasurement> measurements,
            std::vector<Hypothesis>& out, double glint_factor) const override;

 private:
  MahalanobisGate fine_;
  KalmanUpdater updater_;  // the position filter's: H and the factorisation of S
};

// The coarse range gate, then the fine gate on what it admits (the seed's order).
class RangeMahalanobisGater final : public Gater {
 public:
  RangeMahalanobisGater(const GateParameters& parameters, const KalmanUpdater& updater);

  void gate(std::size_t track, const GaussianState& last_state, const Prediction& prediction,
            const ConvertedMeasurementModel& model, std::span<const ConvertedMeasurement> measurements,
            std::vector<Hypothesis>& out, double glint_factor) const override;

 private:
  CoarseRangeGate coarse_;
  MahalanobisGate fine_;
  KalmanUpdater updater_;
};

}  // namespace semta::track
