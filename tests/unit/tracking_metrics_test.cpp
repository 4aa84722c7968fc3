// The plumbing of every run's tracking metrics (metrics/tracking_metrics.hpp):
// which states a unit's frame and the multistatic track hand to GOSPA, OSPA
// and SIAP, and the run means. The metrics themselves are checked against
// Stone Soup in tests/unit/metrics_vs_stonesoup.py, and a run's
// tracking_metrics.csv in tests/system/tracking_metrics_vs_stonesoup.py.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/errors.hpp"
#include "metrics/tracking_metrics.hpp"

namespace {

using namespace semta;
using namespace semta::metrics;

sim::TruthRow truth(int frame, int target, double x, double y) {
  sim::TruthRow t;
  t.frame = frame;
  t.target = target;
  t.time_s = 0.5 * frame;
  t.x_m = x;
  t.y_m = y;
  t.z_m = 3000;  // left out: the metrics compare ground positions
  t.vx_mps = 10;
  return t;
}

track::TrackRecord record(int track, int frame, double x, double y, track::TrackStatus status) {
  track::TrackRecord r;
  r.track = track;
  r.frame = frame;
  r.time_s = 0.5 * frame;
  r.mean = {x, y, 10, 0};
  r.status = status;
  return r;
}

constexpr double kC = 100;

TEST(UnitTrackingMetrics, NoTrackMissesEveryTargetAtHalfTheCutoffSquared) {
  const std::vector<sim::TruthRow> first = {truth(0, 0, 0, 0), truth(1, 0, 5, 0), truth(2, 0, 10, 0)};
  const std::vector<sim::TruthRow> more = {truth(0, 1, 500, 0), truth(1, 1, 505, 0), truth(2, 1, 510, 0)};
  const auto m = tracking_metrics(0, unit_time_steps(first, more, {}), kC);
  ASSERT_EQ(m.frames.size(), 3u);
  for (const auto& f : m.frames) {
    EXPECT_EQ(f.truths, 2);
    EXPECT_EQ(f.tracks, 0);
    EXPECT_DOUBLE_EQ(f.gospa.missed, 2 * kC * kC / 2);
    EXPECT_DOUBLE_EQ(f.gospa.localisation, 0);
    EXPECT_DOUBLE_EQ(f.gospa.false_tracks, 0);
    EXPECT_DOUBLE_EQ(f.gospa.distance, std::sqrt(kC * kC));
    EXPECT_DOUBLE_EQ(f.ospa, kC);
  }
  EXPECT_DOUBLE_EQ(m.mean_gospa.missed, kC * kC);
  EXPECT_DOUBLE_EQ(m.mean_ospa, kC);
  EXPECT_DOUBLE_EQ(m.siap.completeness, 0);
  EXPECT_DOUBLE_EQ(m.siap.spuriousness, 0);
}

TEST(UnitTrackingMetrics, ConfirmedTracksOnlyOnGroundPositions) {
  const std::vector<sim::TruthRow> first = {truth(0, 0, 0, 0), truth(1, 0, 0, 0)};
  const std::vector<track::TrackRecord> records = {
      record(7, 0, 3, 4, track::TrackStatus::confirmed),     // 5 m from target 0 (altitude ignored)
      record(8, 0, 900, 0, track::TrackStatus::tentative),   // not scored
      record(9, 1, 0, 0, track::TrackStatus::deleted),       // not scored
      record(7, 1, 0, 0, track::TrackStatus::confirmed),     // on target
      record(10, 1, 600, 0, track::TrackStatus::confirmed),  // false
      record(11, 5, 0, 0, track::TrackStatus::confirmed)};   // beyond the truth's frames
  const auto steps = unit_time_steps(first, {}, records);
  ASSERT_EQ(steps.size(), 2u);
  ASSERT_EQ(steps[0].tracks.size(), 1u);
  EXPECT_EQ(steps[0].tracks[0].id, 7);
  EXPECT_EQ(steps[0].tracks[0].position_m.z(), 0);
  EXPECT_EQ(steps[0].truths[0].position_m.z(), 0);
  EXPECT_EQ(steps[1].tracks.size(), 2u);
  const auto m = tracking_metrics(0, steps, kC);
  EXPECT_DOUBLE_EQ(m.frames[0].gospa.localisation, 25);
  EXPECT_DOUBLE_EQ(m.frames[0].gospa.distance, 5);
  EXPECT_DOUBLE_EQ(m.frames[1].gospa.localisation, 0);
  EXPECT_DOUBLE_EQ(m.frames[1].gospa.false_tracks, kC * kC / 2);
  EXPECT_DOUBLE_EQ(m.mean_gospa.distance, (5 + std::sqrt(kC * kC / 2)) / 2);
  EXPECT_DOUBLE_EQ(m.frames[1].time_s, 0.5);
  EXPECT_EQ(m.frames[1].frame, 1);
}

TEST(UnitTrackingMetrics, MultistaticTrackAgainstEveryTrajectory) {
  scenario::Scene scene;  // the default trajectory, twice: two targets on one path
  scene.more_targets.push_back({"second", scene.rcs, scene.trajectory});
  multi::MultistaticResult result;
  for (int f = 0; f < 3; ++f) {
    multi::FusedPoint p;
    p.frame = f;
    p.time_s = 0.1 * f;
    result.fused.push_back(p);
  }
  const auto steps_without = multistatic_time_steps(result, scene);
  ASSERT_EQ(steps_without.size(), 3u);
  EXPECT_EQ(steps_without[2].truths.size(), 2u);
  EXPECT_TRUE(steps_without[2].tracks.empty());
  multi::MultiTrackPoint point;
  point.frame = 1;
  point.time_s = 0.1;
  point.state.mean.head<2>() = steps_without[1].truths[0].position_m.head<2>();
  result.forward.push_back(point);
  const auto m = tracking_metrics(kMultistaticTrackingUnit, multistatic_time_steps(result, scene), kC);
  EXPECT_EQ(m.unit, kMultistaticTrackingUnit);
  EXPECT_EQ(m.frames[1].tracks, 1);
  EXPECT_NEAR(m.frames[1].gospa.localisation, 0, 1e-9);
  EXPECT_DOUBLE_EQ(m.frames[1].gospa.missed, kC * kC / 2);
  EXPECT_DOUBLE_EQ(m.frames[0].gospa.missed, kC * kC);
}

TEST(UnitTrackingMetrics, RejectsANonPositiveCutoff) {
  EXPECT_THROW(tracking_metrics(0, {}, 0), ConfigError);
  const auto m = tracking_metrics(0, {}, kC);  // no frame: means of 0
  EXPECT_TRUE(m.frames.empty());
  EXPECT_EQ(m.mean_ospa, 0);
}

}  // namespace
