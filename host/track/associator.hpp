#pragma once
// Association: the tracking part that decides which gated measurements
// update which track (Stone Soup's DataAssociator), chosen by the scene's
// radar.association. It sees the whole frame at once (every track's
// hypotheses against every measurement), so a method may solve a global
// assignment (global nearest neighbour) or weigh the joint events (JPDA) as
// well as pick per pair; its verdict is an Association (association.hpp):
// per track missed, one hypothesis, or probability-weighted hypotheses.
//
// Nearest neighbour (the seed: "the remaining measurement which has the
// lowest Mahanalobis distance from the predicted location of the tracked
// target" updates the track), made one-to-one across tracks: every gated
// pair is ranked by distance and taken greedily, so a track gets its
// nearest measurement unless a nearer track claimed it first, and a
// measurement updates at most one track. Ties break by lower track index,
// then lower measurement index, so the result does not depend on the order
// the hypotheses arrive in.
#include <span>
#include <vector>

#include "track/association.hpp"
#include "track/hypothesis.hpp"

namespace semta::track {

// The hypotheses of one frame: track indices in [0, track_count),
// measurement indices in [0, measurement_count).
struct FrameHypotheses {
  std::span<const Hypothesis> hypotheses;
  std::size_t track_count = 0;
  std::size_t measurement_count = 0;
};

class Associator {
 public:
  virtual ~Associator() = default;
  // Fills `out` (cleared first) with one entry per track, in track order.
  virtual void associate(const FrameHypotheses& frame, Association& out) const = 0;
};

class NearestNeighbourAssociator final : public Associator {
 public:
  void associate(const FrameHypotheses& frame, Association& out) const override;
};

}  // namespace semta::track
