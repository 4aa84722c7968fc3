// Clustering throughput (host/detect/clustering.hpp) on one core.
//   Cluster/Dense: Bernoulli maps at density 0.1, 0.3, 0.6 on 64 x 2000 and
//     256 x 4096; map_cells/s = n_doppler * n_range / time (the throughput of
//     dense connected-component labellers such as connected-components-3d in
//     2D), detected_cells/s = list length / time.
//   Cluster/Sparse: 10 .. 10000 detections scattered on a 64 x 2000 map;
//     time_per_detection stays of one order while the map is fixed: the cost
//     follows the list, not the map.
//   Cluster/Baseline: a copy of the list's cell indices, the memory traffic
//     any labelling of the list must pay, measured in the same run.
// The lists are DetectedCell lists, as the engine passes them.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "measure/clustering.hpp"

namespace {

using semta::dsp::DetectedCell;

std::vector<DetectedCell> bernoulli_list(std::size_t n_doppler, std::size_t n_range, double density) {
  std::mt19937 rng(12345);
  std::bernoulli_distribution hit(density);
  std::vector<DetectedCell> cells;
  for (std::size_t c = 0; c < n_doppler * n_range; ++c)
    if (hit(rng)) cells.push_back({static_cast<std::uint32_t>(c), 1.0, 0.0, 0.1});
  return cells;
}

std::vector<DetectedCell> scattered_list(std::size_t n_doppler, std::size_t n_range, std::size_t detections) {
  std::mt19937 rng(54321);
  std::vector<std::uint32_t> all(n_doppler * n_range);
  for (std::size_t c = 0; c < all.size(); ++c) all[c] = static_cast<std::uint32_t>(c);
  std::shuffle(all.begin(), all.end(), rng);
  all.resize(detections);
  std::sort(all.begin(), all.end());
  std::vector<DetectedCell> cells;
  for (auto c : all) cells.push_back({c, 1.0, 0.0, 0.1});
  return cells;
}

void set_counters(benchmark::State& state, double map_cells, double detected, double clusters) {
  using benchmark::Counter;
  state.counters["map_cells/s"] = Counter(map_cells, Counter::kIsIterationInvariantRate);
  state.counters["detected_cells/s"] = Counter(detected, Counter::kIsIterationInvariantRate);
  // Seconds per detection: the inverse of the detected-cell rate.
  state.counters["time_per_detection"] = Counter(detected, Counter::kIsIterationInvariantRate | Counter::kInvert);
  state.counters["detections"] = detected;
  state.counters["clusters"] = clusters;
}

// Args: n_doppler, n_range, density in percent.
void BM_ClusterDense(benchmark::State& state) {
  const auto n_doppler = static_cast<std::size_t>(state.range(0));
  const auto n_range = static_cast<std::size_t>(state.range(1));
  const auto cells = bernoulli_list(n_doppler, n_range, static_cast<double>(state.range(2)) / 100.0);
  semta::measure::Clusterer clusterer;
  std::uint32_t clusters = 0;
  for (auto _ : state) {
    const auto labels = clusterer.label(cells, n_doppler, n_range);
    clusters = labels.count;
    benchmark::DoNotOptimize(labels.label.data());
    benchmark::ClobberMemory();
  }
  set_counters(state, static_cast<double>(n_doppler * n_range), static_cast<double>(cells.size()), clusters);
}
BENCHMARK(BM_ClusterDense)
    ->Name("Cluster/Dense")
    ->ArgNames({"n_doppler", "n_range", "density_pct"})
    ->ArgsProduct({{64}, {2000}, {10, 30, 60}})
    ->ArgsProduct({{256}, {4096}, {10, 30, 60}});

// Args: detections on a 64 x 2000 map.
void BM_ClusterSparse(benchmark::State& state) {
  const std::size_t n_doppler = 64, n_range = 2000;
  const auto cells = scattered_list(n_doppler, n_range, static_cast<std::size_t>(state.range(0)));
  semta::measure::Clusterer clusterer;
  std::uint32_t clusters = 0;
  for (auto _ : state) {
    const auto labels = clusterer.label(cells, n_doppler, n_range);
    clusters = labels.count;
    benchmark::DoNotOptimize(labels.label.data());
    benchmark::ClobberMemory();
  }
  set_counters(state, static_cast<double>(n_doppler * n_range), static_cast<double>(cells.size()), clusters);
}
BENCHMARK(BM_ClusterSparse)->Name("Cluster/Sparse")->ArgName("detections")->Arg(10)->Arg(100)->Arg(1000)->Arg(10000);

// Baseline: gather the cell indices of the list into a flat array (what the
// clusterer's first pass reads and its last pass writes), same maps as Dense.
void BM_ClusterBaseline(benchmark::State& state) {
  const auto n_doppler = static_cast<std::size_t>(state.range(0));
  const auto n_range = static_cast<std::size_t>(state.range(1));
  const auto cells = bernoulli_list(n_doppler, n_range, static_cast<double>(state.range(2)) / 100.0);
  std::vector<std::uint32_t> out(cells.size());
  for (auto _ : state) {
    for (std::size_t i = 0; i < cells.size(); ++i) out[i] = cells[i].cell;
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  set_counters(state, static_cast<double>(n_doppler * n_range), static_cast<double>(cells.size()), 0);
}
BENCHMARK(BM_ClusterBaseline)
    ->Name("Cluster/Baseline_copy")
    ->ArgNames({"n_doppler", "n_range", "density_pct"})
    ->ArgsProduct({{64}, {2000}, {60}})
    ->ArgsProduct({{256}, {4096}, {60}});

}  // namespace
