// Single-unit tracking: one Kalman predict + update (4 states, 2 measured),
// one measurement conversion, and a whole TrackManager::step (the parts of
// track/tracking_parts.hpp composed by the manager's loop), with the
// default gating and with the Mahalanobis gate alone.
//
// Baseline for the filter: a published Eigen figure for the same sizes is
// about 0.23 us per predict + update; the target here is <= 0.5 us on one core.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "track/measurement_model.hpp"
#include "track/predictor.hpp"
#include "track/track_manager.hpp"
#include "track/updater.hpp"

namespace {

using namespace semta::track;

semta::sim::RadarUnit bench_unit() {
  semta::sim::RadarUnit u;
  u.position = {-4000, 0, 0};
  u.boresight_rad = 0;
  return u;
}

// Predict 25.6 ms on (the default scene's frame), then update with a
// converted-position measurement: F P F^T + Q, S = H P H^T + R by Cholesky,
// K by solve, Joseph-form covariance. The measurements cycle through a
// precomputed set so the work is the filter's alone.
void BM_TrackKalmanPredictUpdate(benchmark::State& state) {
  const ConstantVelocityPredictor predictor(2.0);
  const KalmanUpdater updater(ConvertedMeasurementModel::measurement_matrix());
  std::mt19937 rng(5);
  std::normal_distribution<double> n01;
  const double dt = 0.0256;
  std::vector<PositionMeasurement> zs(256);
  for (std::size_t i = 0; i < zs.size(); ++i) {
    zs[i].value << 3 * dt * i + 5 * n01(rng), -300 + 30 * dt * i + 30 * n01(rng);
    zs[i].covariance << 25, 10, 10, 900;
  }
  GaussianState s;
  s.mean << 0, -300, 0, 0;
  s.covariance = Eigen::Vector4d(25, 900, 3333, 3333).asDiagonal();
  double t = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    t += dt;
    const Prediction p = predictor.predict(s, t);
    s = updater.update(p, zs[i]);
    i = (i + 1) & 255;
    benchmark::DoNotOptimize(s);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TrackKalmanPredictUpdate);

void BM_TrackConvertMeasurement(benchmark::State& state) {
  const ConvertedMeasurementModel model(bench_unit(), 500);
  semta::measure::Measurement m;
  m.range_m = 4100;
  m.angle_rad = 0.05;
  m.range_var_m2 = 25;
  m.angle_var_rad2 = 1e-4;
  for (auto _ : state) {
    m.angle_rad = -m.angle_rad;
    benchmark::DoNotOptimize(model.convert(m, 0));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TrackConvertMeasurement);

// A whole frame for one unit: a target plus `clutter` false alarms spread
// over the +-45 deg sector and 1-14 km, with sigma_R 5 m and sigma_theta
// 1 deg. 256 frames are precomputed; the manager starts afresh every 256
// frames (outside the timing), so the track population (one confirmed track
// plus tentative clutter tracks living miss_max frames) is steady.
void run_manager_steps(benchmark::State& state, semta::scenario::GatingMethod gating) {
  const int clutter = static_cast<int>(state.range(0));
  const semta::sim::RadarUnit unit = bench_unit();
  TrackerConfig config;
  config.target_altitude_m = 500;
  config.sigma_v = 2;
  config.max_vel_mps = 100;
  config.dist_thresh = 4;
  config.miss_max = 5;
  config.confirm_hits = 3;
  config.gating = gating;
  std::mt19937 rng(11);
  std::normal_distribution<double> n01;
  std::uniform_real_distribution<double> u01(0, 1);
  const double dt = 0.0256, sigma_r = 5, sigma_th = 0.0175;
  constexpr int kFrames = 256;
  std::vector<std::vector<semta::measure::Measurement>> frames(kFrames);
  for (int f = 0; f < kFrames; ++f) {
    const double t = f * dt;
    auto add = [&](double range, double angle) {
      semta::measure::Measurement m;
      m.frame = f;
      m.time_s = t;
      m.range_m = range + sigma_r * n01(rng);
      m.angle_rad = angle + sigma_th * n01(rng);
      m.range_var_m2 = sigma_r * sigma_r;
      m.angle_var_rad2 = sigma_th * sigma_th;
      frames[f].push_back(m);
    };
    const semta::sim::LineOfSight los =
        semta::sim::line_of_sight(unit, Eigen::Vector3d(3 * t, -300 + 30 * t, 500));
    add(los.range_m, los.angle_rad);
    for (int k = 0; k < clutter; ++k) add(1000 + 13000 * u01(rng), 0.78 * (2 * u01(rng) - 1));
  }
  TrackManager tm(unit, config);
  int f = 0;
  std::int64_t measurements = 0;
  for (auto _ : state) {
    if (f == kFrames) {
      state.PauseTiming();
      tm = TrackManager(unit, config);
      f = 0;
      state.ResumeTiming();
    }
    tm.step(f, f * dt, frames[f]);
    measurements += static_cast<std::int64_t>(frames[f].size());
    ++f;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["measurements/s"] = benchmark::Counter(static_cast<double>(measurements), benchmark::Counter::kIsRate);
  state.counters["active_tracks"] = static_cast<double>(tm.active_tracks().size());
}

// The default parts (radar.gating = range_mahalanobis: the coarse range
// gate throws most clutter pairs away before the 2x2 factorisation).
void BM_TrackManagerStep(benchmark::State& state) {
  run_manager_steps(state, semta::scenario::GatingMethod::range_mahalanobis);
}
BENCHMARK(BM_TrackManagerStep)->Arg(0)->Arg(3)->Arg(8);

// radar.gating = mahalanobis: every pair factored; what the coarse gate saves.
void BM_TrackManagerStepMahalanobisGating(benchmark::State& state) {
  run_manager_steps(state, semta::scenario::GatingMethod::mahalanobis);
}
BENCHMARK(BM_TrackManagerStepMahalanobisGating)->Arg(0)->Arg(3)->Arg(8);

}  // namespace
