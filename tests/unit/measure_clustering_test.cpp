// Clusterer against an independent labelling: breadth-first flood fill on the
// dense map with the same connectivity (8-neighbour, Doppler circular, range
// not), compared as partitions of the detected cells.
#include <gtest/gtest.h>

#include <cstdint>
#include <deque>
#include <map>
#include <random>
#include <vector>

#include "core/errors.hpp"
#include "measure/clustering.hpp"

namespace {

using semta::measure::Clusterer;
using semta::measure::ClusterLabels;

// Sorted list of cell indices of a Bernoulli(density) map, fixed seed.
std::vector<std::uint32_t> random_map(std::size_t n_doppler, std::size_t n_range, double density, unsigned seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution hit(density);
  std::vector<std::uint32_t> cells;
  for (std::size_t c = 0; c < n_doppler * n_range; ++c)
    if (hit(rng)) cells.push_back(static_cast<std::uint32_t>(c));
  return cells;
}

// Flood fill on the dense grid; returns one label per list entry.
std::vector<int> flood_fill_labels(const std::vector<std::uint32_t>& cells, std::size_t n_doppler,
                                   std::size_t n_range) {
  const long rows = static_cast<long>(n_doppler);
  const long cols = static_cast<long>(n_range);
  std::vector<int> grid(n_doppler * n_range, -2);  // -2: not detected, -1: detected, unlabelled
  for (auto c : cells) grid[c] = -1;
  int next = 0;
  for (auto start : cells) {
    if (grid[start] != -1) continue;
    grid[start] = next;
    std::deque<std::uint32_t> queue{start};
    while (!queue.empty()) {
      const long c = queue.front();
      queue.pop_front();
      const long d = c / cols;
      const long r = c % cols;
      for (long dd = -1; dd <= 1; ++dd)
        for (long dr = -1; dr <= 1; ++dr) {
          const long nr = r + dr;
          if (nr < 0 || nr >= cols) continue;
          const long nd = ((d + dd) % rows + rows) % rows;
          const std::size_t n = static_cast<std::size_t>(nd * cols + nr);
          if (grid[n] == -1) {
            grid[n] = next;
            queue.push_back(static_cast<std::uint32_t>(n));
          }
        }
    }
    ++next;
  }
  std::vector<int> labels;
  for (auto c : cells) labels.push_back(grid[c]);
  return labels;
}

// Same equivalence classes: the map between the two labellings is a bijection.
void expect_same_partition(const ClusterLabels& got, const std::vector<int>& want) {
  ASSERT_EQ(got.label.size(), want.size());
  std::map<std::uint32_t, int> forward;
  std::map<int, std::uint32_t> backward;
  for (std::size_t i = 0; i < want.size(); ++i) {
    const auto [f, f_new] = forward.emplace(got.label[i], want[i]);
    const auto [b, b_new] = backward.emplace(want[i], got.label[i]);
    ASSERT_EQ(f->second, want[i]) << "entry " << i << ": clusterer joins cells the flood fill separates";
    ASSERT_EQ(b->second, got.label[i]) << "entry " << i << ": clusterer separates cells the flood fill joins";
  }
  EXPECT_EQ(forward.size(), got.count);
}

// Labels are 0..count-1, numbered in order of first appearance in the list.
void expect_compact_first_appearance(const ClusterLabels& got) {
  std::uint32_t seen = 0;
  for (auto l : got.label) {
    ASSERT_LE(l, seen) << "label out of first-appearance order";
    if (l == seen) ++seen;
  }
  EXPECT_EQ(seen, got.count);
}

struct MapCase {
  std::size_t n_doppler, n_range;
};

TEST(UnitMeasureClustering, MatchesFloodFillOnRandomMaps) {
  const MapCase shapes[] = {{64, 2000}, {37, 101}, {3, 513}, {128, 65}, {2, 300}, {5, 7}};
  const double densities[] = {0.001, 0.01, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  Clusterer clusterer;  // one object across all calls: exercises scratch reuse at varying sizes
  unsigned seed = 1;
  for (const auto& shape : shapes)
    for (double density : densities) {
      SCOPED_TRACE(testing::Message() << shape.n_doppler << " x " << shape.n_range << " density " << density);
      const auto cells = random_map(shape.n_doppler, shape.n_range, density, seed++);
      const auto got = clusterer.label(cells, shape.n_doppler, shape.n_range);
      expect_same_partition(got, flood_fill_labels(cells, shape.n_doppler, shape.n_range));
      expect_compact_first_appearance(got);
    }
}

TEST(UnitMeasureClustering, DetectedCellListGivesSameLabelsAsIndexList) {
  const auto cells = random_map(64, 2000, 0.3, 99);
  std::vector<semta::dsp::DetectedCell> detected;
  for (auto c : cells) detected.push_back({c, 1.0, 0.0, 0.1});
  Clusterer a, b;
  const auto from_index = a.label(cells, 64, 2000);
  const auto from_cells = b.label(detected, 64, 2000);
  ASSERT_EQ(from_index.count, from_cells.count);
  for (std::size_t i = 0; i < cells.size(); ++i) ASSERT_EQ(from_index.label[i], from_cells.label[i]);
}

TEST(UnitMeasureClustering, AllDetectedMapIsOneCluster) {
  const std::size_t n_doppler = 256, n_range = 4096;
  std::vector<std::uint32_t> cells(n_doppler * n_range);
  for (std::size_t c = 0; c < cells.size(); ++c) cells[c] = static_cast<std::uint32_t>(c);
  Clusterer clusterer;
  const auto got = clusterer.label(cells, n_doppler, n_range);
  EXPECT_EQ(got.count, 1u);
  ASSERT_EQ(got.label.size(), cells.size());
  for (auto l : got.label) ASSERT_EQ(l, 0u);
}

TEST(UnitMeasureClustering, TargetAcrossDopplerWrapIsOneCluster) {
  const std::size_t n_doppler = 64, n_range = 100;
  // Rows 0 and 63 at range 40-41, and a diagonal neighbour only across the
  // wrap (row 63, range 43 touches row 0, range 42).
  std::vector<std::uint32_t> cells = {0 * 100 + 40, 0 * 100 + 41, 0 * 100 + 42, 63 * 100 + 40, 63 * 100 + 43};
  Clusterer clusterer;
  const auto got = clusterer.label(cells, n_doppler, n_range);
  EXPECT_EQ(got.count, 1u);
  for (auto l : got.label) EXPECT_EQ(l, 0u);
}

TEST(UnitMeasureClustering, RangeDoesNotWrap) {
  // Last range bin of row 5 and first of row 6 are consecutive indices but
  // not neighbours; neither are range 0 and range n_range-1 of one row.
  const std::size_t n_doppler = 10, n_range = 50;
  std::vector<std::uint32_t> cells = {5 * 50 + 49, 6 * 50 + 0, 8 * 50 + 0, 8 * 50 + 49};
  Clusterer clusterer;
  const auto got = clusterer.label(cells, n_doppler, n_range);
  EXPECT_EQ(got.count, 4u);
}

TEST(UnitMeasureClustering, DiagonalNeighboursJoin) {
  std::vector<std::uint32_t> cells = {1 * 10 + 3, 2 * 10 + 4, 3 * 10 + 3, 3 * 10 + 7};
  Clusterer clusterer;
  const auto got = clusterer.label(cells, 10, 10);
  EXPECT_EQ(got.count, 2u);
  EXPECT_EQ(got.label[0], 0u);
  EXPECT_EQ(got.label[1], 0u);
  EXPECT_EQ(got.label[2], 0u);
  EXPECT_EQ(got.label[3], 1u);
}

TEST(UnitMeasureClustering, SingleRowAndSingleColumnMaps) {
  Clusterer clusterer;
  for (double density : {0.1, 0.5, 0.9}) {
    const auto row = random_map(1, 1000, density, 7);
    expect_same_partition(clusterer.label(row, 1, 1000), flood_fill_labels(row, 1, 1000));
    const auto column = random_map(1000, 1, density, 8);
    const auto got = clusterer.label(column, 1000, 1);
    expect_same_partition(got, flood_fill_labels(column, 1000, 1));
    expect_compact_first_appearance(got);
  }
  // A full single column joins end to end through the wrap: one cluster.
  std::vector<std::uint32_t> column(1000);
  for (std::uint32_t c = 0; c < 1000; ++c) column[c] = c;
  EXPECT_EQ(clusterer.label(column, 1000, 1).count, 1u);
  // Column with a gap except the wrap: first and last cells join across it.
  std::vector<std::uint32_t> ends = {0, 1, 997, 998, 999};
  EXPECT_EQ(clusterer.label(ends, 1000, 1).count, 1u);
}

TEST(UnitMeasureClustering, EmptyListHasNoClusters) {
  Clusterer clusterer;
  const auto got = clusterer.label(std::span<const std::uint32_t>{}, 64, 2000);
  EXPECT_EQ(got.count, 0u);
  EXPECT_TRUE(got.label.empty());
}

TEST(UnitMeasureClustering, RejectsUnsortedDuplicateAndOutsideCells) {
  Clusterer clusterer;
  const std::vector<std::uint32_t> unsorted = {5, 3};
  const std::vector<std::uint32_t> duplicate = {3, 4, 4};
  const std::vector<std::uint32_t> outside = {3, 100};
  EXPECT_THROW(clusterer.label(unsorted, 10, 10), semta::Error);
  EXPECT_THROW(clusterer.label(duplicate, 10, 10), semta::Error);
  EXPECT_THROW(clusterer.label(outside, 10, 10), semta::Error);
  EXPECT_THROW(clusterer.label(outside, 0, 10), semta::Error);
}

}  // namespace
