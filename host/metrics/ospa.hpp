#pragma once
// OSPA, the optimal sub-pattern assignment distance between the tracks and
// the truths of one time step (D. Schuhmacher, B.-T. Vo, B.-N. Vo, "A
// consistent metric for performance evaluation of multi-object filters",
// IEEE Trans. Signal Processing 56(8), 2008, eq. 3): with m <= n the smaller
// and larger set sizes and d^(c) = min(d, c) the cut-off Euclidean distance
// between positions,
//
//   d_p^(c)(X, Y) = ( (1/n) ( min_pi sum_{i<=m} d^(c)(x_i, y_pi(i))^p + c^p (n - m) ) )^(1/p),
//   p = inf: max_i d^(c)(x_i, y_pi(i)) when m = n, else c.
//
// The assignment pi comes from the LAPJV solver (track/linear_assignment.hpp)
// on the n x n matrix of d^(c) padded with c (tracks x truths), as in Stone
// Soup 1.9.1's OSPAMetric.compute_OSPA_distance. Which sum it minimises is
// an explicit choice: Stone Soup minimises the sum of cut-off distances and
// then reports the p-th power mean of that assignment's distances; the paper
// minimises the sum of their p-th powers. The two agree for p = 1 and
// whenever one assignment minimises both; otherwise the paper's is the
// smaller. Both sets empty: 0.
#include <limits>
#include <vector>

#include "metrics/target_states.hpp"
#include "track/linear_assignment.hpp"

namespace semta::metrics {

enum class OspaAssignment {
  sum_of_distances,  // Stone Soup 1.9.1's OSPAMetric (the default: results compare with Stone Soup's)
  sum_of_powers,     // Schuhmacher et al. 2008, eq. 3, as written
};

struct OspaParameters {
  double p = 2;         // 1 <= p, or +inf
  double cutoff_m = 0;  // c > 0
  OspaAssignment assignment = OspaAssignment::sum_of_distances;
};

// Throws ConfigError when p < 1 (or NaN) or c <= 0.
void check(const OspaParameters& parameters);

double ospa(const std::vector<ObjectState>& tracks, const std::vector<ObjectState>& truths,
            const OspaParameters& parameters, track::LinearAssignmentSolver& solver);

// One value per time step, in the steps' order.
std::vector<double> ospa_over_time(const std::vector<TimeStepStates>& steps, const OspaParameters& parameters);

}  // namespace semta::metrics
