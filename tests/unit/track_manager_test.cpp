// Track management for one unit: initiation, confirmation, deletion,
// history, the primary track and its predicted angle, and a closed loop on
// a simulated constant-velocity target.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "track/track_manager.hpp"
#include "unit/track_test_support.hpp"

namespace {

using namespace semta::track;
using semta::measure::Measurement;

constexpr double kAlt = 500;
constexpr double kDt = 0.1;

semta::sim::RadarUnit unit_west() { return checks::unit_west(2); }
TrackerConfig config() { return checks::position_tracker(kAlt, 3, 5); }

Eigen::Vector3d target(double t) { return {3 * t, -300 + 30 * t, kAlt}; }

Measurement exact_at(double t, int frame) {
  return checks::exact_measurement(unit_west(), target(t), 4.0, 1e-6, frame, t);
}

TEST(UnitTrackManager, TentativeUntilConfirmHitsUpdatesThenConfirmed) {
  TrackManager tm(unit_west(), config());
  for (int f = 0; f <= 3; ++f) {
    const Measurement m = exact_at(f * kDt, f);
    tm.step(f, f * kDt, std::span(&m, 1));
    ASSERT_EQ(tm.active_tracks().size(), 1u) << f;
    const Track& t = tm.active_tracks()[0];
    EXPECT_EQ(t.id, 0);
    EXPECT_EQ(t.updates, f);
    EXPECT_EQ(t.status, f < 3 ? TrackStatus::tentative : TrackStatus::confirmed) << f;
    EXPECT_EQ(tm.primary_track() != nullptr, f == 3);
    EXPECT_EQ(tm.primary_updated(), f == 3);
  }
  ASSERT_EQ(tm.history().size(), 4u);
  EXPECT_EQ(tm.history()[0].status, TrackStatus::tentative);
  EXPECT_EQ(tm.history()[3].status, TrackStatus::confirmed);
}

TEST(UnitTrackManager, DeletedAtTheMissMaxthConsecutiveMiss) {
  TrackManager tm(unit_west(), config());
  int f = 0;
  for (; f < 6; ++f) {
    const Measurement m = exact_at(f * kDt, f);
    tm.step(f, f * kDt, std::span(&m, 1));
  }
  ASSERT_NE(tm.primary_track(), nullptr);
  for (int miss = 1; miss <= 5; ++miss, ++f) {
    tm.step(f, f * kDt, {});
    if (miss < 5) {
      ASSERT_EQ(tm.active_tracks().size(), 1u) << miss;
      EXPECT_EQ(tm.active_tracks()[0].consecutive_misses, miss);
      EXPECT_EQ(tm.active_tracks()[0].status, TrackStatus::confirmed);
      EXPECT_FALSE(tm.primary_updated());
    } else {
      EXPECT_TRUE(tm.active_tracks().empty());
      EXPECT_EQ(tm.primary_track(), nullptr);
    }
  }
  const TrackRecord& last = tm.history().back();
  EXPECT_EQ(last.status, TrackStatus::deleted);
  EXPECT_EQ(last.frame, 10);
  EXPECT_FALSE(last.associated);
  // Coasting grows the uncertainty.
  const TrackRecord& last_update = tm.history()[5];
  EXPECT_TRUE(last_update.associated);
  EXPECT_GT(last.covariance(0, 0), last_update.covariance(0, 0));
  // Nothing is left to update: a later measurement starts a new track.
  const Measurement m = exact_at(f * kDt, f);
  tm.step(f, f * kDt, std::span(&m, 1));
  ASSERT_EQ(tm.active_tracks().size(), 1u);
  EXPECT_EQ(tm.active_tracks()[0].id, 1);
}

TEST(UnitTrackManager, HistoryRecordsAndTrackRows) {
  TrackManager tm(unit_west(), config());
  const Measurement clutter = checks::exact_measurement(unit_west(), {2500, 3000, kAlt}, 4.0, 1e-6, 0, 0);
  const std::vector<Measurement> frame0 = {exact_at(0, 0), clutter};
  tm.step(0, 0, frame0);
  const Measurement m1 = exact_at(kDt, 1);
  tm.step(1, kDt, std::span(&m1, 1));
  const auto& h = tm.history();
  ASSERT_EQ(h.size(), 4u);  // frame 0: two new tracks; frame 1: both again
  EXPECT_EQ(h[0].track, 0);
  EXPECT_EQ(h[0].measurement_index, 0);
  EXPECT_EQ(h[1].track, 1);
  EXPECT_EQ(h[1].measurement_index, 1);
  EXPECT_TRUE(h[1].associated);
  EXPECT_EQ(h[2].track, 0);
  EXPECT_TRUE(h[2].associated);
  EXPECT_EQ(h[2].measurement_index, 0);
  EXPECT_GT(h[2].distance, 0.0);
  EXPECT_EQ(h[3].track, 1);
  EXPECT_FALSE(h[3].associated);
  EXPECT_EQ(h[3].measurement_index, -1);
  for (const TrackRecord& r : h) EXPECT_EQ(r.unit, 2);

  const std::vector<TrackRow> rows = tm.rows();
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[2].frame, 1);
  EXPECT_DOUBLE_EQ(rows[2].time_s, kDt);
  EXPECT_DOUBLE_EQ(rows[2].x_m, h[2].mean(0));
  EXPECT_DOUBLE_EQ(rows[2].vy_mps, h[2].mean(3));
  EXPECT_DOUBLE_EQ(rows[2].var_y, h[2].covariance(1, 1));
  EXPECT_EQ(rows[2].status, "tentative");

  const std::vector<TrackRecord> taken = tm.take_history();
  EXPECT_EQ(taken.size(), 4u);
  EXPECT_TRUE(tm.history().empty());
}

// The initial state: converted position, zero velocity, velocity variance
// max_vel^2 / 3.
TEST(UnitTrackManager, InitiatedTrackHasTheSinglePointState) {
  TrackManager tm(unit_west(), config());
  const Measurement m = exact_at(0, 0);
  tm.step(0, 0, std::span(&m, 1));
  const Track& t = tm.active_tracks()[0];
  EXPECT_LE((t.state.mean.head<2>() - target(0).head<2>()).norm(), 1e-9);
  EXPECT_EQ(t.state.mean(2), 0.0);
  EXPECT_EQ(t.state.mean(3), 0.0);
  EXPECT_DOUBLE_EQ(t.state.covariance(2, 2), 100.0 * 100.0 / 3);
  const ConvertedMeasurement c = tm.measurement_model().convert(m, 0);
  EXPECT_EQ(Eigen::Matrix2d(t.state.covariance.topLeftCorner<2, 2>()), c.position.covariance);
}

TEST(UnitTrackManager, PrimaryIsTheMostUpdatedConfirmedTrackTiesToLowerId) {
  TrackerConfig c = config();
  c.confirm_hits = 1;
  TrackManager tm(unit_west(), c);
  const Eigen::Vector3d other(1500, 2000, kAlt);
  auto both = [&](int f) {
    return std::vector<Measurement>{exact_at(f * kDt, f),
                                    checks::exact_measurement(unit_west(), other, 4.0, 1e-6, f, f * kDt)};
  };
  for (int f = 0; f < 3; ++f) tm.step(f, f * kDt, both(f));
  ASSERT_EQ(tm.active_tracks().size(), 2u);
  EXPECT_EQ(tm.primary_track()->id, 0);  // equal updates: the lower id
  // Track 1 alone for two frames: it has more updates.
  for (int f = 3; f < 5; ++f) {
    const Measurement m = checks::exact_measurement(unit_west(), other, 4.0, 1e-6, f, f * kDt);
    tm.step(f, f * kDt, std::span(&m, 1));
  }
  ASSERT_EQ(tm.active_tracks().size(), 2u);
  EXPECT_EQ(tm.primary_track()->id, 1);
  EXPECT_TRUE(tm.primary_updated());
}

// The predicted angle is the cone angle, from the unit's broadside, of the
// primary track's mean moved to the requested time at the known altitude.
TEST(UnitTrackManager, PredictedAngleOfThePrimaryTrack) {
  TrackManager tm(unit_west(), config());
  EXPECT_FALSE(tm.predicted_angle(0.0).has_value());
  int f = 0;
  for (; f < 8; ++f) {
    const Measurement m = exact_at(f * kDt, f);
    tm.step(f, f * kDt, std::span(&m, 1));
  }
  const Track& t = *tm.primary_track();
  const double t_next = f * kDt;
  const Eigen::Vector4d x = ConstantVelocityPredictor::transition(t_next - t.state.time_s) * t.state.mean;
  const double expected =
      semta::sim::line_of_sight(unit_west(), Eigen::Vector3d(x(0), x(1), kAlt)).angle_rad;
  ASSERT_TRUE(tm.predicted_angle(t_next).has_value());
  EXPECT_NEAR(*tm.predicted_angle(t_next), expected, 1e-15);
  // And it is close to the truth's angle: the track has found the velocity.
  EXPECT_NEAR(*tm.predicted_angle(t_next), semta::sim::line_of_sight(unit_west(), target(t_next)).angle_rad, 2e-3);
}

TEST(UnitTrackManager, MeasurementsWithoutAnAngleAreNotUsed) {
  TrackManager tm(unit_west(), config());
  Measurement m = exact_at(0, 0);
  m.angle_valid = false;
  m.angle_var_rad2 = 0;  // not even read
  tm.step(0, 0, std::span(&m, 1));
  EXPECT_TRUE(tm.active_tracks().empty());
  EXPECT_TRUE(tm.history().empty());
}

// A second return of a tracked target inside its gate (a split cluster)
// does not start a duplicate track unless initiate_from_gated is set.
TEST(UnitTrackManager, GatedLeftoverMeasurementStartsNoTrackByDefault) {
  for (bool from_gated : {false, true}) {
    TrackerConfig c = config();
    c.initiate_from_gated = from_gated;
    TrackManager tm(unit_west(), c);
    const Measurement m0 = exact_at(0, 0);
    tm.step(0, 0, std::span(&m0, 1));
    const Eigen::Vector3d near = target(kDt) + Eigen::Vector3d(0, 4, 0);
    const std::vector<Measurement> split = {exact_at(kDt, 1),
                                            checks::exact_measurement(unit_west(), near, 4.0, 1e-6, 1, kDt)};
    tm.step(1, kDt, split);
    EXPECT_EQ(tm.active_tracks().size(), from_gated ? 2u : 1u);
  }
}

TEST(UnitTrackManager, TimeGoingBackwardIsAnInputError) {
  TrackManager tm(unit_west(), config());
  tm.step(0, 1.0, {});
  EXPECT_THROW(tm.step(1, 0.5, {}), semta::InputError);
}

TEST(UnitTrackManager, OutOfRangeConfigIsAConfigError) {
  auto with = [](auto change) {
    TrackerConfig c = config();
    change(c);
    return c;
  };
  EXPECT_THROW(TrackManager(unit_west(), with([](auto& c) { c.miss_max = 0; })), semta::ConfigError);
  EXPECT_THROW(TrackManager(unit_west(), with([](auto& c) { c.max_vel_mps = 0; })), semta::ConfigError);
  EXPECT_THROW(TrackManager(unit_west(), with([](auto& c) { c.dist_thresh = -1; })), semta::ConfigError);
  EXPECT_THROW(TrackManager(unit_west(), with([](auto& c) { c.sigma_v = -1; })), semta::ConfigError);
  EXPECT_THROW(TrackManager(unit_west(), with([](auto& c) { c.confirm_hits = -1; })), semta::ConfigError);
}

TEST(UnitTrackManager, ConfigFromTheScene) {
  semta::scenario::Scene scene;
  scene.trajectory.alt = 750;
  scene.radar.sigma_v = 1.5;
  scene.radar.max_vel = 80;
  scene.radar.dist_thresh = 3.5;
  scene.radar.miss_max = 4;
  scene.radar.confirm_hits = 2;
  scene.radar.gating = semta::scenario::GatingMethod::mahalanobis;
  scene.radar.update = semta::scenario::UpdateMethod::position;
  const auto radar = semta::sim::derive_radar(scene);
  const TrackerConfig c = tracker_config(scene, radar);
  EXPECT_EQ(c.target_altitude_m, 750);
  EXPECT_EQ(c.sigma_v, 1.5);
  EXPECT_EQ(c.max_vel_mps, 80);
  EXPECT_EQ(c.dist_thresh, 3.5);
  EXPECT_EQ(c.miss_max, 4);
  EXPECT_EQ(c.confirm_hits, 2);
  EXPECT_EQ(c.gating, semta::scenario::GatingMethod::mahalanobis);
  EXPECT_EQ(c.update, semta::scenario::UpdateMethod::position);
  EXPECT_EQ(c.association, semta::scenario::AssociationMethod::nearest);
  // The Doppler axis of the derived radar: +-lambda prf / 4 (10 GHz, 10 kHz: 74.9 m/s).
  EXPECT_EQ(c.unambiguous_velocity_mps, radar.unambiguous_velocity_mps);
  EXPECT_NEAR(c.unambiguous_velocity_mps, semta::kSpeedOfLight / 10e9 * 10e3 / 4, 1e-9);
  EXPECT_NO_THROW(validate(c));
}

// Closed loop: a constant-velocity target 4 km off, measured every 25.6 ms
// (the default scene's frame) with sigma_R = 5 m and sigma_theta = 0.5 deg
// (35 m cross-range), seed 42. After a 40-frame settling time the track's
// position RMSE is below the converted measurements' RMSE, and the
// bidirectional pass is below the forward track's.
TEST(UnitTrackManager, ClosedLoopTrackBeatsTheRawMeasurements) {
  TrackManager tm(unit_west(), config());
  std::mt19937 rng(42);
  const double dt = 0.0256, sigma_r = 5, sigma_th = semta::deg_to_rad(0.5);
  const int frames = 400, settle = 40;
  double raw2 = 0, track2 = 0;
  int n = 0;
  for (int f = 0; f < frames; ++f) {
    const double t = f * dt;
    const Measurement m = checks::measure(unit_west(), target(t), sigma_r, sigma_th, rng, f, t);
    tm.step(f, t, std::span(&m, 1));
    ASSERT_EQ(tm.active_tracks().size(), 1u) << f;
    if (f < settle) continue;
    const Eigen::Vector2d truth = target(t).head<2>();
    raw2 += (tm.measurement_model().convert(m, 0).position.value - truth).squaredNorm();
    track2 += (tm.active_tracks()[0].state.mean.head<2>() - truth).squaredNorm();
    ++n;
  }
  const double raw_rmse = std::sqrt(raw2 / n), track_rmse = std::sqrt(track2 / n);
  EXPECT_LT(track_rmse, raw_rmse);
  EXPECT_LT(track_rmse, 0.5 * raw_rmse) << track_rmse << " vs " << raw_rmse;

  const std::vector<TrackRecord> smoothed = tm.smoothed_history();
  ASSERT_EQ(smoothed.size(), tm.history().size());
  double smooth2 = 0;
  for (std::size_t i = settle; i < smoothed.size(); ++i)
    smooth2 += (smoothed[i].mean.head<2>() - target(smoothed[i].time_s).head<2>()).squaredNorm();
  const double smooth_rmse = std::sqrt(smooth2 / n);
  EXPECT_LT(smooth_rmse, track_rmse) << smooth_rmse << " vs " << track_rmse;
}

}  // namespace
