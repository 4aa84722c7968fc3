// Association of one frame: the global-nearest-neighbour associator (the
// LAPJV assignment of track/linear_assignment.hpp over squared Mahalanobis
// distances, a missed dummy per track) against the nearest-neighbour
// associator (greedy over the ranked pairs) on the same frames, the
// baseline in the same run; and the bare solver on a dense N x N matrix.
//
// Frame: N tracks on a line, packed so that gates overlap: each track has
// its own measurement at d ~ |N(0, 1)| and sees its neighbours' within the
// gate (dist_thresh 4), so every track has about 3 gated pairs and the
// assignment is not trivial.
// N = 2, 10, 100 (radar.association = "nearest" / "gnn"), with no clutter
// and with 4 N measurements outside every gate.
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "track/associator.hpp"
#include "track/global_nearest_neighbour.hpp"
#include "track/linear_assignment.hpp"

namespace {

using namespace semta::track;

constexpr double kGate = 4.0;

// Tracks at x = 2.5 k (in units of the innovation sigma), measurement k at
// x = 2.5 k + noise: a measurement is within the gate of tracks k-1, k, k+1.
std::vector<Hypothesis> frame_hypotheses(std::size_t n) {
  std::mt19937 rng(20261224);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> measurement_x(n);
  for (std::size_t k = 0; k < n; ++k) measurement_x[k] = 2.5 * static_cast<double>(k) + noise(rng);
  std::vector<Hypothesis> hs;
  for (std::size_t t = 0; t < n; ++t)
    for (std::size_t m = 0; m < n; ++m) {
      const double d = std::abs(measurement_x[m] - 2.5 * static_cast<double>(t));
      if (d > kGate) continue;
      Hypothesis h;
      h.track = t;
      h.measurement = static_cast<int>(m);
      h.distance = d;
      hs.push_back(h);
    }
  return hs;
}

// range(1): measurements per track outside every gate (clutter), numbered
// after the gated ones.
void run_associator(benchmark::State& state, const Associator& associator) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const std::size_t clutter = n * static_cast<std::size_t>(state.range(1));
  const std::vector<Hypothesis> hs = frame_hypotheses(n);
  const FrameHypotheses frame{hs, n, n + clutter};
  Association out;
  for (auto _ : state) {
    associator.associate(frame, out);
    benchmark::DoNotOptimize(out);
  }
  state.counters["pairs"] = static_cast<double>(hs.size());
  state.SetItemsProcessed(state.iterations());
}

void BM_AssociateNearest(benchmark::State& state) { run_associator(state, NearestNeighbourAssociator()); }
BENCHMARK(BM_AssociateNearest)->ArgsProduct({{2, 10, 100}, {0, 4}});

void BM_AssociateGnn(benchmark::State& state) { run_associator(state, GlobalNearestNeighbourAssociator(kGate)); }
BENCHMARK(BM_AssociateGnn)->ArgsProduct({{2, 10, 100}, {0, 4}});

// The solver alone on a dense N x N matrix of uniform costs (every pair
// allowed): the worst case for LAPJV's O(N^3).
void BM_LinearAssignmentDense(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> cost(n * n);
  for (double& c : cost) c = u(rng);
  LinearAssignmentSolver solver;
  for (auto _ : state) benchmark::DoNotOptimize(solver.solve(cost, n, n).total_cost);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LinearAssignmentDense)->Arg(2)->Arg(10)->Arg(100);

}  // namespace
