#pragma once
// False alarms of a detector on exponential (square-law, unit-mean) noise-only
// cubes, counted apart in the interior and within `edge` range bins of either
// end, where a CFAR window is clipped. Were the cells' decisions independent
// each count would be binomial, so it must lie within 4 sigma =
// 4 sqrt(n Pfa (1 - Pfa)) of n Pfa (the callers say why their windows' shared
// training cells do not break that at their Pfa). Fixed seed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <tuple>
#include <vector>

namespace semta::test {

// `detect(cube)` returns the detected cells of one n_p x n_s power cube
// (each with `.cell` = doppler * n_s + range).
template <class Detect>
void expect_false_alarms_within_four_sigma(Detect&& detect, int n_p, int n_s, int cubes, int edge, double pfa,
                                           std::uint64_t seed, const std::string& label) {
  std::mt19937_64 rng(seed);
  std::exponential_distribution<double> noise(1.0);
  std::vector<float> cube(static_cast<std::size_t>(n_p) * n_s);
  double interior_cells = 0, edge_cells = 0, interior_hits = 0, edge_hits = 0;
  for (int c = 0; c < cubes; ++c) {
    for (auto& v : cube) v = static_cast<float>(noise(rng));
    for (const auto& hit : detect(cube)) {
      const int r = static_cast<int>(hit.cell % n_s);
      (r < edge || r >= n_s - edge ? edge_hits : interior_hits) += 1;
    }
    edge_cells += 2.0 * edge * n_p;
    interior_cells += (n_s - 2.0 * edge) * n_p;
  }
  for (auto [hits, cells, part] : {std::tuple{interior_hits, interior_cells, "interior"},
                                   std::tuple{edge_hits, edge_cells, "edge"}}) {
    const double expected = cells * pfa, sigma = std::sqrt(cells * pfa * (1 - pfa));
    EXPECT_NEAR(hits, expected, 4 * sigma) << label << ", " << part << " cells at Pfa " << pfa << ": " << hits
                                           << " of " << cells;
  }
}

}  // namespace semta::test
