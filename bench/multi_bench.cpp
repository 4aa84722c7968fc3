// Multistatic fusion and tracking: the fusion of 3 units'
// track states at one time, and the whole multistatic pass (primary-track
// selection, alignment to the common time, fusion, the tracker, and with
// bi_multi the backward pass and the combination) per fused time step.
//
// Target: under 2 us per fused time step for 3 units. Baselines in the same
// run: the *Baseline variants, the code before the information-form rewrite
// (bench/multi_baseline.cpp, with the updater's rcond estimate always asked:
// exact_condition_first = false), on the same inputs; and
// BM_TrackKalmanPredictUpdate (track_bench.cpp), one single-unit predict +
// update.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "multi_baseline.hpp"
#include "multi/fusion.hpp"
#include "multi/multistatic.hpp"
#include "track/initiator.hpp"

namespace {

using namespace semta;

constexpr double kFrameS = 0.0256;

track::BidirectionalSmoother two_filter() {
  return track::BidirectionalSmoother(track::ConstantVelocityPredictor(2.0), track::TentativeTrackInitiator(100.0));
}

// The updater as it was: Eigen's rcond estimate for every S.
track::BidirectionalSmoother two_filter_baseline() {
  track::KalmanUpdaterOptions o;
  o.exact_condition_first = false;
  return track::BidirectionalSmoother(track::ConstantVelocityPredictor(2.0), track::TentativeTrackInitiator(100.0), o);
}

// One unit's covariance: 0.7 m along its line of sight, 9 m across it.
Eigen::Matrix4d unit_covariance(double los_rad) {
  Eigen::Matrix2d r;
  r << std::cos(los_rad), -std::sin(los_rad), std::sin(los_rad), std::cos(los_rad);
  Eigen::Matrix4d p = Eigen::Matrix4d::Identity() * 4.0;
  p.topLeftCorner<2, 2>() = r * Eigen::Vector2d(0.49, 81).asDiagonal() * r.transpose();
  p(0, 2) = p(2, 0) = 0.3;
  p(1, 3) = p(3, 1) = 0.3;
  return p;
}

struct History {
  std::vector<std::vector<track::TrackRecord>> records;
  std::vector<std::vector<double>> times;
  std::vector<multi::UnitTracks> units;
};

// 3 units 26.6 deg apart, 390 frames (the default scene), one confirmed
// track each with its time jittered by 10 us.
History history(int frames) {
  std::mt19937 rng(9);
  std::normal_distribution<double> n01;
  History h;
  h.records.resize(3);
  h.times.resize(3);
  for (int u = 0; u < 3; ++u)
    for (int f = 0; f < frames; ++f) {
      const double t = f * kFrameS + 1e-5 * n01(rng);
      h.times[u].push_back(t);
      track::TrackRecord r;
      r.unit = u;
      r.frame = f;
      r.time_s = t;
      r.mean << 5 * t + n01(rng), 30 * t + 3 * n01(rng), 5, 30;
      r.covariance = unit_covariance((u - 1) * 0.4636);
      r.status = track::TrackStatus::confirmed;
      r.associated = true;
      h.records[u].push_back(r);
    }
  for (int u = 0; u < 3; ++u) h.units.push_back({u, h.records[u], h.times[u]});
  return h;
}

std::vector<multi::UnitEstimate> three_units() {
  std::vector<multi::UnitEstimate> e;
  for (int u = 0; u < 3; ++u) {
    track::GaussianState s;
    s.mean << u, 2 * u, 5, 30;
    s.covariance = unit_covariance((u - 1) * 0.4636);
    e.push_back({u, s});
  }
  return e;
}

void BM_MultiFuse3Units(benchmark::State& state) {
  const auto method = static_cast<multi::FusionMethod>(state.range(0));
  const multi::TrackFuser fuser(method, two_filter());
  const auto e = three_units();
  for (auto _ : state) benchmark::DoNotOptimize(fuser.fuse(e));
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::string(multi::to_string(method)));
}
BENCHMARK(BM_MultiFuse3Units)->Arg(0)->Arg(1)->Arg(2);

void BM_MultiFuse3UnitsBaseline(benchmark::State& state) {
  const auto method = static_cast<multi::FusionMethod>(state.range(0));
  const bench_baseline::ChainFuser fuser(method, two_filter_baseline());
  const auto e = three_units();
  for (auto _ : state) benchmark::DoNotOptimize(fuser.fuse(e));
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::string(multi::to_string(method)) + ", before");
}
BENCHMARK(BM_MultiFuse3UnitsBaseline)->Arg(0)->Arg(1)->Arg(2);

multi::MultistaticConfig config(const benchmark::State& state) {
  multi::MultistaticConfig c;
  c.fusion = static_cast<multi::FusionMethod>(state.range(0));
  c.bidirectional = state.range(1) != 0;
  return c;
}

// The whole multistatic pass over 390 frames; items = fused time steps.
void BM_MultiPassPerStep(benchmark::State& state) {
  const int frames = 390;
  const History h = history(frames);
  const multi::MultistaticConfig c = config(state);
  const multi::MultistaticTracker tracker(track::ConstantVelocityPredictor(2.0), two_filter(), c);
  for (auto _ : state) benchmark::DoNotOptimize(tracker.run(h.units, frames));
  state.SetItemsProcessed(state.iterations() * frames);
  state.SetLabel(std::string(multi::to_string(c.fusion)) + (c.bidirectional ? ", bi_multi" : ", forward"));
}
BENCHMARK(BM_MultiPassPerStep)->Args({0, 0})->Args({0, 1})->Args({1, 1})->Args({2, 1})->Unit(benchmark::kMicrosecond);

void BM_MultiPassPerStepBaseline(benchmark::State& state) {
  const int frames = 390;
  const History h = history(frames);
  const multi::MultistaticConfig c = config(state);
  const bench_baseline::MultistaticTrackerV1 tracker(track::ConstantVelocityPredictor(2.0), two_filter_baseline(), c);
  for (auto _ : state) benchmark::DoNotOptimize(tracker.run(h.units, frames));
  state.SetItemsProcessed(state.iterations() * frames);
  state.SetLabel(std::string(multi::to_string(c.fusion)) + (c.bidirectional ? ", bi_multi" : ", forward") + ", before");
}
BENCHMARK(BM_MultiPassPerStepBaseline)->Args({0, 0})->Args({0, 1})->Args({1, 1})->Args({2, 1})->Unit(benchmark::kMicrosecond);

}  // namespace
