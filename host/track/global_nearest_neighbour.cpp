#include "track/global_nearest_neighbour.hpp"

#include <limits>
#include <string>

#include "core/errors.hpp"

namespace semta::track {

GlobalNearestNeighbourAssociator::GlobalNearestNeighbourAssociator(double dist_thresh)
    : non_assignment_cost_(dist_thresh * dist_thresh) {
  if (!(dist_thresh > 0))
    throw InternalError("gnn association: the gate's distance must be > 0, got " + std::to_string(dist_thresh));
}

void GlobalNearestNeighbourAssociator::associate(const FrameHypotheses& frame, Association& out) const {
  Association::Workspace& w = out.workspace();
  const std::size_t tracks = frame.track_count, measurements = frame.measurement_count;
  // The cost matrix and, per cell, the hypothesis it came from (a pair has
  // at most one; the nearer wins should a gater make two).
  w.costs.assign(tracks * measurements, std::numeric_limits<double>::infinity());
  w.order.assign(tracks * measurements, WeightedHypothesis::kMissedDetection);
  for (std::size_t i = 0; i < frame.hypotheses.size(); ++i) {
    const Hypothesis& h = frame.hypotheses[i];
    const std::size_t cell = h.track * measurements + static_cast<std::size_t>(h.measurement);
    const double cost = h.distance * h.distance;
    if (cost < w.costs[cell]) {
      w.costs[cell] = cost;
      w.order[cell] = static_cast<int>(i);
    }
  }
  w.non_assignment_costs.assign(tracks, non_assignment_cost_);
  const AssignmentResult& r = w.assignment.solve_with_non_assignment(w.costs, tracks, measurements,
                                                                     w.non_assignment_costs);
  out.clear();
  for (std::size_t t = 0; t < tracks; ++t) {
    const int m = r.column_of_row[t];
    if (m >= 0)
      out.add_hard(w.order[t * measurements + static_cast<std::size_t>(m)]);
    else
      out.add_missed();
  }
}

}  // namespace semta::track
