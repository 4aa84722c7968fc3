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

// The matrix holds only what can pair: the tracks with a gated measurement
// (rows, in track order) and the measurements in some gate (columns, in
// measurement order); the other tracks are missed and the other
// measurements unused whatever the assignment, and clutter outside every
// gate would otherwise widen each shortest-path scan.
void GlobalNearestNeighbourAssociator::associate(const FrameHypotheses& frame, Association& out) const {
  Association::Workspace& w = out.workspace();
  std::vector<int>& row_of_track = w.per_track;
  std::vector<int>& column_of_measurement = w.column_of_measurement;
  row_of_track.assign(frame.track_count, -1);
  column_of_measurement.assign(frame.measurement_count, -1);
  for (const Hypothesis& h : frame.hypotheses) {
    row_of_track[h.track] = 0;
    column_of_measurement[static_cast<std::size_t>(h.measurement)] = 0;
  }
  std::size_t rows = 0, cols = 0;
  for (int& row : row_of_track)
    if (row == 0) row = static_cast<int>(rows++);
  for (std::size_t m = 0; m < column_of_measurement.size(); ++m)
    if (column_of_measurement[m] == 0) column_of_measurement[m] = static_cast<int>(cols++);

  // Costs d^2 and, per cell, the hypothesis it came from (a pair has at
  // most one; the nearer wins should a gater make two).
  w.costs.assign(rows * cols, std::numeric_limits<double>::infinity());
  std::vector<int>& hypothesis_of_cell = w.cell_hypothesis;
  hypothesis_of_cell.assign(rows * cols, WeightedHypothesis::kMissedDetection);
  for (std::size_t i = 0; i < frame.hypotheses.size(); ++i) {
    const Hypothesis& h = frame.hypotheses[i];
    const std::size_t cell = static_cast<std::size_t>(row_of_track[h.track]) * cols +
                             static_cast<std::size_t>(column_of_measurement[static_cast<std::size_t>(h.measurement)]);
    const double cost = h.distance * h.distance;
    if (cost < w.costs[cell]) {
      w.costs[cell] = cost;
      hypothesis_of_cell[cell] = static_cast<int>(i);
    }
  }
  w.non_assignment_costs.assign(rows, non_assignment_cost_);
  const AssignmentResult& r = w.assignment.solve_with_non_assignment(w.costs, rows, cols, w.non_assignment_costs);
  out.clear();
  for (std::size_t t = 0; t < frame.track_count; ++t) {
    const int row = row_of_track[t];
    const int column = row < 0 ? -1 : r.column_of_row[static_cast<std::size_t>(row)];
    if (column >= 0)
      out.add_hard(hypothesis_of_cell[static_cast<std::size_t>(row) * cols + static_cast<std::size_t>(column)]);
    else
      out.add_missed();
  }
}

}  // namespace semta::track
