#pragma once
// A single-target hypothesis: "this measurement is this track's target"
// (Stone Soup's SingleHypothesis): the track's prediction, the measurement,
// the measurement predicted for it and their Mahalanobis distance. Made by
// the gater for every measurement inside a track's gate; the associator
// picks what updates each track (association.hpp); the updater consumes it.
#include <cstddef>

#include "track/state.hpp"

namespace semta::track {

struct Hypothesis {
  std::size_t track = 0;   // index into the manager's active tracks
  int measurement = -1;    // index into the frame's converted measurements
  double distance = 0;     // Mahalanobis distance, >= 0
  MeasurementPrediction measurement_prediction;
};

// One term of a track's association (Stone Soup's MultipleHypothesis of
// probability-weighted SingleHypothesis): a hypothesis of the frame, or the
// missed detection (the track's prediction stands), with its probability.
struct WeightedHypothesis {
  static constexpr int kMissedDetection = -1;
  int hypothesis = kMissedDetection;  // index into the frame's hypotheses, or kMissedDetection
  double weight = 1.0;                // >= 0; a track's weights are normalised by their sum
};

}  // namespace semta::track
