#pragma once
// The rectangular linear assignment problem: given an R x C cost matrix,
// pair min(R, C) rows with distinct columns at the least total cost. The
// solver is the shortest-augmenting-path form of Jonker-Volgenant (LAPJV)
// for rectangular matrices of
//   D. F. Crouse, "On implementing 2D rectangular assignment algorithms",
//   IEEE Trans. Aerospace and Electronic Systems 52(4), 2016, pp. 1679-1696,
//   Algorithm 1 (pp. 1685-1686),
// the algorithm behind scipy.optimize.linear_sum_assignment. It augments
// one row at a time along a shortest path in reduced costs (Dijkstra with
// dual variables u, v), O(R^2 C) for R <= C.
//
// Conventions (those of scipy, so that a test can compare the two):
//   * +inf means "not allowed"; a NaN or -inf cost is a NumericalError;
//   * R > C is solved on the transpose: then every column is assigned and
//     R - C rows are not (column_of_row = -1);
//   * a matrix with no row or no column has the empty assignment, cost 0;
//   * infeasible (no assignment of min(R, C) pairs with finite costs, e.g. a
//     row of +inf when R <= C): feasible = false and no pairs. scipy raises
//     "cost matrix is infeasible" in the same cases;
//   * ties are broken as scipy breaks them (columns scanned from the last,
//     a free column preferred among equal path costs), so the two give the
//     same pairs on ties as well, not only the same cost.
//
// Tracking needs an assignment that always exists: solve_with_non_assignment
// is the global-nearest-neighbour augmentation (Blackman & Popoli, Design
// and Analysis of Modern Tracking Systems, 1999, sec. 6.5.1): R tracks x C
// measurements get R "missed" dummy columns, the dummy of row i costing
// non_assignment_cost[i] (the gate's cost of leaving track i without a
// measurement) and +inf for every other row. Every row is then assignable
// (to its dummy) whenever its non-assignment cost is finite, fully gated-out
// rows and columns included; a row left on its dummy comes back as -1.
#include <cstddef>
#include <span>
#include <vector>

namespace semta::track {

struct AssignmentResult {
  std::vector<int> column_of_row;  // per row: its column, or -1 (not assigned)
  double total_cost = 0;           // sum of the assigned pairs' costs (rows in order)
  bool feasible = true;            // false: no full assignment exists; column_of_row all -1
  int assigned_count() const;
};

// Reuses its working storage from call to call (a warm call of the same
// shape allocates nothing). Not shareable between threads while solving.
class LinearAssignmentSolver {
 public:
  // cost: row-major, rows x cols.
  const AssignmentResult& solve(std::span<const double> cost, std::size_t rows, std::size_t cols);

  // The GNN form above. cost: rows x cols (tracks x measurements),
  // non_assignment_cost: one per row, finite and >= 0 for a solution to be
  // guaranteed. column_of_row: a measurement, or -1 (missed); total_cost
  // includes the non-assignment costs of the missed rows.
  const AssignmentResult& solve_with_non_assignment(std::span<const double> cost, std::size_t rows,
                                                    std::size_t cols,
                                                    std::span<const double> non_assignment_cost);

 private:
  void solve_wide(std::span<const double> cost, std::size_t rows, std::size_t cols);
  long shortest_augmenting_path(std::span<const double> cost, std::size_t cols, std::size_t row,
                                double& path_cost);

  AssignmentResult result_;
  std::vector<double> transposed_, augmented_;
  std::vector<double> u_, v_, shortest_path_cost_;
  std::vector<long> path_, column_of_row_, row_of_column_, remaining_;
  std::vector<char> row_visited_, column_visited_;
};

}  // namespace semta::track
