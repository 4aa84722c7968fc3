// Multistatic fusion and tracking (issue 12): the fusion of 3 units'
// track states at one time, and the whole multistatic pass (primary-track
// selection, alignment to the common time, fusion, the tracker, and with
// bi_multi the backward pass and the combination) per fused time step.
//
// Target: under 2 us per fused time step for 3 units. Baseline in the same
// run: BM_TrackKalmanPredictUpdate (track_bench.cpp), one single-unit
// predict + update, the operation each step is made of several times over.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "multi/fusion.hpp"
#include "multi/multistatic.hpp"
#include "track/initiator.hpp"

namespace {

using namespace semta;

constexpr double kFrameS = 0.0256;

track::BidirectionalSmoother two_filter() {
  return track::BidirectionalSmoother(track::ConstantVelocityPredictor(2.0), track::TentativeTrackInitiator(100.0));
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

void BM_MultiFuse3Units(benchmark::State& state) {
  const auto method = static_cast<multi::FusionMethod>(state.range(0));
  const multi::TrackFuser fuser(method, two_filter());
  std::vector<multi::UnitEstimate> e;
  for (int u = 0; u < 3; ++u) {
    track::GaussianState s;
    s.mean << u, 2 * u, 5, 30;
    s.covariance = unit_covariance((u - 1) * 0.4636);
    e.push_back({u, s});
  }
  for (auto _ : state) benchmark::DoNotOptimize(fuser.fuse(e));
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::string(multi::to_string(method)));
}
BENCHMARK(BM_MultiFuse3Units)->Arg(0)->Arg(1)->Arg(2);

// The whole multistatic pass over 390 frames; items = fused time steps.
void BM_MultiPassPerStep(benchmark::State& state) {
  const int frames = 390;
  const History h = history(frames);
  const track::ConstantVelocityPredictor predictor(2.0);
  multi::MultistaticConfig c;
  c.fusion = static_cast<multi::FusionMethod>(state.range(0));
  c.bidirectional = state.range(1) != 0;
  const multi::MultistaticTracker tracker(predictor, two_filter(), c);
  for (auto _ : state) benchmark::DoNotOptimize(tracker.run(h.units, frames));
  state.SetItemsProcessed(state.iterations() * frames);
  state.SetLabel(std::string(multi::to_string(c.fusion)) + (c.bidirectional ? ", bi_multi" : ", forward"));
}
BENCHMARK(BM_MultiPassPerStep)->Args({0, 0})->Args({0, 1})->Args({1, 1})->Args({2, 1})->Unit(benchmark::kMicrosecond);

}  // namespace
