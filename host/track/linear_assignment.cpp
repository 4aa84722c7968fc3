#include "track/linear_assignment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "core/errors.hpp"

namespace semta::track {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void check_entries(std::span<const double> cost, std::size_t rows, std::size_t cols) {
  if (cost.size() != rows * cols)
    throw InternalError("linear assignment: " + std::to_string(cost.size()) + " costs for a " +
                        std::to_string(rows) + " x " + std::to_string(cols) + " matrix");
  for (const double c : cost)
    if (std::isnan(c) || c == -kInf)
      throw NumericalError("linear assignment: a cost is NaN or -inf (+inf is the only non-finite cost allowed)");
}

}  // namespace

int AssignmentResult::assigned_count() const {
  return static_cast<int>(std::count_if(column_of_row.begin(), column_of_row.end(), [](int c) { return c >= 0; }));
}

// Crouse 2016, Algorithm 1, lines 5-25: from the free row `row`, Dijkstra
// over the columns in reduced costs c_ij - u_i - v_j until a free column
// (the sink) is reached. Returns the sink, or -1 when every column left is
// +inf away (no augmenting path: infeasible). path_cost: the sink's
// distance. The scan order (last column first) and the preference for a
// free column among equal distances are scipy's, which fixes the ties.
long LinearAssignmentSolver::shortest_augmenting_path(std::span<const double> cost, std::size_t cols,
                                                      std::size_t row, double& path_cost) {
  double min_distance = 0;
  std::size_t remaining = cols;
  for (std::size_t k = 0; k < cols; ++k) remaining_[k] = static_cast<long>(cols - k - 1);
  std::fill(row_visited_.begin(), row_visited_.end(), 0);
  std::fill(column_visited_.begin(), column_visited_.end(), 0);
  std::fill(shortest_path_cost_.begin(), shortest_path_cost_.end(), kInf);

  long sink = -1;
  long i = static_cast<long>(row);
  while (sink == -1) {
    row_visited_[i] = 1;
    std::size_t closest = 0;
    double lowest = kInf;
    bool found = false;
    for (std::size_t k = 0; k < remaining; ++k) {
      const long j = remaining_[k];
      const double reduced = min_distance + cost[i * cols + j] - u_[i] - v_[j];
      if (reduced < shortest_path_cost_[j]) {
        path_[j] = i;
        shortest_path_cost_[j] = reduced;
      }
      if (shortest_path_cost_[j] < lowest || (shortest_path_cost_[j] == lowest && row_of_column_[j] == -1)) {
        lowest = shortest_path_cost_[j];
        closest = k;
        found = true;
      }
    }
    min_distance = lowest;
    if (!found || min_distance == kInf) return -1;
    const long j = remaining_[closest];
    if (row_of_column_[j] == -1)
      sink = j;
    else
      i = row_of_column_[j];
    column_visited_[j] = 1;
    remaining_[closest] = remaining_[--remaining];
  }
  path_cost = min_distance;
  return sink;
}

// rows <= cols. Crouse 2016, Algorithm 1: augment each row in turn, update
// the duals so that reduced costs stay >= 0 on the visited rows and
// columns (lines 26-29), then flip the path (lines 30-35).
void LinearAssignmentSolver::solve_wide(std::span<const double> cost, std::size_t rows, std::size_t cols) {
  u_.assign(rows, 0.0);
  v_.assign(cols, 0.0);
  shortest_path_cost_.assign(cols, kInf);
  path_.assign(cols, -1);
  column_of_row_.assign(rows, -1);
  row_of_column_.assign(cols, -1);
  remaining_.assign(cols, 0);
  row_visited_.assign(rows, 0);
  column_visited_.assign(cols, 0);

  for (std::size_t current = 0; current < rows; ++current) {
    double path_cost = 0;
    const long sink = shortest_augmenting_path(cost, cols, current, path_cost);
    if (sink < 0) {
      result_.feasible = false;
      return;
    }
    u_[current] += path_cost;
    for (std::size_t i = 0; i < rows; ++i)
      if (row_visited_[i] && i != current) u_[i] += path_cost - shortest_path_cost_[column_of_row_[i]];
    for (std::size_t j = 0; j < cols; ++j)
      if (column_visited_[j]) v_[j] -= path_cost - shortest_path_cost_[j];
    for (long j = sink;;) {
      const long i = path_[j];
      row_of_column_[j] = i;
      std::swap(column_of_row_[i], j);
      if (i == static_cast<long>(current)) break;
    }
  }
}

const AssignmentResult& LinearAssignmentSolver::solve(std::span<const double> cost, std::size_t rows,
                                                      std::size_t cols) {
  check_entries(cost, rows, cols);
  result_.column_of_row.assign(rows, -1);
  result_.total_cost = 0;
  result_.feasible = true;
  if (rows == 0 || cols == 0) return result_;

  if (rows <= cols) {
    solve_wide(cost, rows, cols);
    if (!result_.feasible) return result_;
    for (std::size_t i = 0; i < rows; ++i) result_.column_of_row[i] = static_cast<int>(column_of_row_[i]);
  } else {
    transposed_.resize(rows * cols);
    for (std::size_t i = 0; i < rows; ++i)
      for (std::size_t j = 0; j < cols; ++j) transposed_[j * rows + i] = cost[i * cols + j];
    solve_wide(transposed_, cols, rows);
    if (!result_.feasible) return result_;
    for (std::size_t j = 0; j < cols; ++j) result_.column_of_row[column_of_row_[j]] = static_cast<int>(j);
  }
  for (std::size_t i = 0; i < rows; ++i)
    if (result_.column_of_row[i] >= 0) result_.total_cost += cost[i * cols + result_.column_of_row[i]];
  return result_;
}

const AssignmentResult& LinearAssignmentSolver::solve_with_non_assignment(
    std::span<const double> cost, std::size_t rows, std::size_t cols, std::span<const double> non_assignment_cost) {
  if (non_assignment_cost.size() != rows)
    throw InternalError("linear assignment: " + std::to_string(non_assignment_cost.size()) +
                        " non-assignment costs for " + std::to_string(rows) + " rows");
  check_entries(cost, rows, cols);
  // [ cost | diag(non_assignment_cost), +inf off the diagonal ]
  const std::size_t wide = cols + rows;
  augmented_.assign(rows * wide, kInf);
  for (std::size_t i = 0; i < rows; ++i) {
    std::copy_n(cost.begin() + static_cast<std::ptrdiff_t>(i * cols), cols,
                augmented_.begin() + static_cast<std::ptrdiff_t>(i * wide));
    augmented_[i * wide + cols + i] = non_assignment_cost[i];
  }
  solve(augmented_, rows, wide);
  for (int& c : result_.column_of_row)
    if (c >= static_cast<int>(cols)) c = -1;
  return result_;
}

}  // namespace semta::track
