#pragma once
// Global nearest neighbour association (radar.association = "gnn"): the
// one-to-one pairing of the frame's tracks and gated measurements of least
// total cost, solved exactly as a linear assignment (LAPJV,
// track/linear_assignment.hpp) rather than greedily (nearest,
// associator.hpp). The cost of a gated pair is its squared Mahalanobis
// distance d^2 = nu^T S^-1 nu (the negative log-likelihood up to terms the
// pairing does not change when S is alike across pairs); pairs outside the
// gate are not allowed (+inf). A track may also stay without a measurement
// at the gate's non-assignment cost dist_thresh^2, the cost at the gate's
// edge (Blackman & Popoli 1999, sec. 6.5.1: a missed-detection dummy per
// track), so every frame has a solution, tracks gated out entirely and
// measurements inside no gate included. With one track it takes the
// measurement nearest it, as nearest does.
#include "track/associator.hpp"

namespace semta::track {

class GlobalNearestNeighbourAssociator final : public Associator {
 public:
  // dist_thresh: the fine gate's Mahalanobis distance (radar.dist_thresh), > 0.
  explicit GlobalNearestNeighbourAssociator(double dist_thresh);
  void associate(const FrameHypotheses& frame, Association& out) const override;

 private:
  double non_assignment_cost_;
};

}  // namespace semta::track
