// The linear assignment solver on hand cases and against brute force over
// every injection of the smaller side into the larger; scipy's
// linear_sum_assignment checks it on larger and adversarial matrices
// (tests/unit/assignment_vs_scipy.py).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include "core/errors.hpp"
#include "track/linear_assignment.hpp"

namespace {

using semta::track::AssignmentResult;
using semta::track::LinearAssignmentSolver;

constexpr double kInf = std::numeric_limits<double>::infinity();

// The least cost over every way to pair min(R, C) rows with distinct
// columns, by enumeration; +inf if every way uses a +inf entry.
double brute_force_cost(const std::vector<double>& cost, int rows, int cols) {
  const bool wide = rows <= cols;
  const int small = wide ? rows : cols, large = wide ? cols : rows;
  auto at = [&](int s, int l) { return wide ? cost[s * cols + l] : cost[l * cols + s]; };
  std::vector<int> pick(large);
  std::iota(pick.begin(), pick.end(), 0);
  double best = kInf;
  // Every permutation of the large side; its first `small` entries are an injection.
  do {
    double sum = 0;
    for (int s = 0; s < small; ++s) sum += at(s, pick[s]);
    best = std::min(best, sum);
  } while (std::next_permutation(pick.begin(), pick.end()));
  return best;
}

// The result is an assignment: distinct columns, min(R, C) pairs, each
// finite, and total_cost their sum.
void expect_valid(const AssignmentResult& r, const std::vector<double>& cost, int rows, int cols) {
  ASSERT_TRUE(r.feasible);
  ASSERT_EQ(r.column_of_row.size(), static_cast<std::size_t>(rows));
  std::vector<char> used(cols, 0);
  double sum = 0;
  for (int i = 0; i < rows; ++i) {
    const int c = r.column_of_row[i];
    if (c < 0) continue;
    ASSERT_LT(c, cols);
    EXPECT_FALSE(used[c]) << "column " << c << " assigned twice";
    used[c] = 1;
    EXPECT_TRUE(std::isfinite(cost[i * cols + c]));
    sum += cost[i * cols + c];
  }
  EXPECT_EQ(r.assigned_count(), std::min(rows, cols));
  EXPECT_DOUBLE_EQ(r.total_cost, sum);
}

TEST(UnitAssignment, OneRowTakesItsCheapestColumn) {
  LinearAssignmentSolver solver;
  const std::vector<double> cost = {5, 3, 9, 3.5};
  const auto& r = solver.solve(cost, 1, 4);
  expect_valid(r, cost, 1, 4);
  EXPECT_EQ(r.column_of_row, std::vector<int>{1});
  EXPECT_EQ(r.total_cost, 3);
}

TEST(UnitAssignment, OneColumnTakesItsCheapestRow) {
  LinearAssignmentSolver solver;
  const std::vector<double> cost = {5, 3, kInf, 2.5};
  const auto& r = solver.solve(cost, 4, 1);
  expect_valid(r, cost, 4, 1);
  EXPECT_EQ(r.column_of_row, (std::vector<int>{-1, -1, -1, 0}));
  EXPECT_EQ(r.total_cost, 2.5);
}

TEST(UnitAssignment, EmptyMatricesHaveTheEmptyAssignment) {
  LinearAssignmentSolver solver;
  for (const auto [rows, cols] : {std::pair{0, 0}, std::pair{0, 3}, std::pair{3, 0}}) {
    const auto& r = solver.solve(std::vector<double>{}, rows, cols);
    EXPECT_TRUE(r.feasible);
    EXPECT_EQ(r.column_of_row, std::vector<int>(rows, -1));
    EXPECT_EQ(r.total_cost, 0);
  }
}

TEST(UnitAssignment, AWorkedThreeByThree) {
  // Rows 0 -> 1, 1 -> 0, 2 -> 2 cost 1 + 2 + 2 = 5; every other permutation costs more.
  LinearAssignmentSolver solver;
  const std::vector<double> cost = {4, 1, 3, 2, 0, 5, 3, 2, 2};
  const auto& r = solver.solve(cost, 3, 3);
  expect_valid(r, cost, 3, 3);
  EXPECT_EQ(r.column_of_row, (std::vector<int>{1, 0, 2}));
  EXPECT_EQ(r.total_cost, 5);
}

TEST(UnitAssignment, TiesGiveAnOptimalAssignment) {
  LinearAssignmentSolver solver;
  const std::vector<double> all_equal(4 * 6, 7.0);
  const auto& r = solver.solve(all_equal, 4, 6);
  expect_valid(r, all_equal, 4, 6);
  EXPECT_EQ(r.total_cost, 28);
  // Two rows wanting the same column equally: one gets it, the other its second choice.
  const std::vector<double> contest = {1, 2, 1, 2};
  const auto& c = solver.solve(contest, 2, 2);
  expect_valid(c, contest, 2, 2);
  EXPECT_EQ(c.total_cost, 3);
}

TEST(UnitAssignment, ARowOfInfinitiesIsInfeasibleWhenEveryRowMustBeAssigned) {
  LinearAssignmentSolver solver;
  const std::vector<double> cost = {1, 2, 3, kInf, kInf, kInf};
  const auto& r = solver.solve(cost, 2, 3);
  EXPECT_FALSE(r.feasible);
  EXPECT_EQ(r.column_of_row, (std::vector<int>{-1, -1}));
  // Two rows that can only take the same column: no assignment either.
  const std::vector<double> one_column = {1, kInf, 2, kInf};
  EXPECT_FALSE(solver.solve(one_column, 2, 2).feasible);
}

TEST(UnitAssignment, ARowOfInfinitiesIsLeftOutWhenRowsOutnumberColumns) {
  LinearAssignmentSolver solver;
  const std::vector<double> cost = {kInf, kInf, 4, 1, 2, 6};
  const auto& r = solver.solve(cost, 3, 2);
  expect_valid(r, cost, 3, 2);
  EXPECT_EQ(r.column_of_row, (std::vector<int>{-1, 1, 0}));
  EXPECT_EQ(r.total_cost, 3);
}

TEST(UnitAssignment, NanAndMinusInfinityAreRejected) {
  LinearAssignmentSolver solver;
  EXPECT_THROW(solver.solve(std::vector<double>{1, std::nan("")}, 1, 2), semta::NumericalError);
  EXPECT_THROW(solver.solve(std::vector<double>{-kInf, 1}, 2, 1), semta::NumericalError);
  EXPECT_THROW(solver.solve(std::vector<double>{1, 2, 3}, 2, 2), semta::InternalError);
}

TEST(UnitAssignment, MatchesBruteForceOnRandomGatedMatrices) {
  // Fixed seed; up to 6 x 6 so that enumeration (6! = 720) stays cheap.
  // A quarter of the entries +inf (gated out), some integer-valued (ties).
  std::mt19937_64 rng(20261224);
  std::uniform_int_distribution<int> size(1, 6);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  LinearAssignmentSolver solver;
  int feasible = 0, infeasible = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int rows = size(rng), cols = size(rng);
    std::vector<double> cost(rows * cols);
    for (double& c : cost) {
      const double u = uniform(rng);
      c = u < 0.25 ? kInf : (trial % 2 ? std::floor(10 * uniform(rng)) : 100 * uniform(rng));
    }
    const double best = brute_force_cost(cost, rows, cols);
    const auto& r = solver.solve(cost, rows, cols);
    if (std::isinf(best)) {
      EXPECT_FALSE(r.feasible) << "trial " << trial;
      ++infeasible;
      continue;
    }
    ++feasible;
    expect_valid(r, cost, rows, cols);
    EXPECT_NEAR(r.total_cost, best, 1e-12 * std::max(1.0, best)) << "trial " << trial;
  }
  EXPECT_GT(feasible, 100);  // this seed: both branches exercised (9 infeasible)
  EXPECT_GT(infeasible, 5);
}

TEST(UnitAssignment, NonAssignmentCostMakesEveryProblemSolvable) {
  LinearAssignmentSolver solver;
  // Track 0 gated out everywhere; tracks 1 and 2 both want measurement 0;
  // measurement 1 is too dear for track 2 (5 > its non-assignment cost 4).
  const std::vector<double> cost = {kInf, kInf,  //
                                    1, 3,        //
                                    2, 5};
  const std::vector<double> missed = {4, 4, 4};
  const auto& r = solver.solve_with_non_assignment(cost, 3, 2, missed);
  EXPECT_TRUE(r.feasible);
  // 1 -> 1 (3) and 2 -> 0 (2) cost 5 + 4 for track 0 = 9; 1 -> 0 (1), 2 missed (4), 0 missed (4) also 9;
  // anything else costs more.
  EXPECT_EQ(r.total_cost, 9);
  EXPECT_EQ(r.column_of_row[0], -1);
  // Cheaper to miss than to take any measurement.
  const std::vector<double> cheap = {0.5, 0.5, 0.5};
  const auto& m = solver.solve_with_non_assignment(cost, 3, 2, cheap);
  EXPECT_EQ(m.column_of_row, (std::vector<int>{-1, -1, -1}));
  EXPECT_EQ(m.total_cost, 1.5);
  // No measurements at all.
  const auto& none = solver.solve_with_non_assignment(std::vector<double>{}, 2, 0, std::vector<double>{1, 2});
  EXPECT_EQ(none.column_of_row, (std::vector<int>{-1, -1}));
  EXPECT_EQ(none.total_cost, 3);
  // More tracks than measurements, every one assignable.
  const std::vector<double> crowd = {1, 2, 3};
  const auto& c = solver.solve_with_non_assignment(crowd, 3, 1, missed);
  EXPECT_EQ(c.column_of_row, (std::vector<int>{0, -1, -1}));
  EXPECT_EQ(c.total_cost, 9);
}

}  // namespace
