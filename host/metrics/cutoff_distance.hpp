#pragma once
// The distance matrix GOSPA and OSPA assign over: Euclidean distances
// between positions, cut off at c (an entry is d when d < c, else c), as
// Stone Soup's GOSPAMetric.compute_cost_matrix builds it.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "metrics/target_states.hpp"

namespace semta::metrics {

// rows x cols, row-major: rows = `rows`, cols = `cols`; the matrix is
// padded with c up to padded_rows x padded_cols (OSPA's square matrix).
inline std::vector<double> cutoff_distances(const std::vector<ObjectState>& rows,
                                            const std::vector<ObjectState>& cols, double c,
                                            std::size_t padded_rows, std::size_t padded_cols) {
  std::vector<double> d(padded_rows * padded_cols, c);
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < cols.size(); ++j) {
      const double distance = (rows[i].position_m - cols[j].position_m).norm();
      if (distance < c) d[i * padded_cols + j] = distance;
    }
  return d;
}

}  // namespace semta::metrics
