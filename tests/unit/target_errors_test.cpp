// Scoring against several targets (metrics/unit_errors.hpp): a measurement
// is scored against the nearest target inside its on-target window, or none;
// a measurement with two targets inside is merged and counted for both; the
// per-target detection counts use each target's own SNR. Hand-built truth
// and measurements on the default radar's bins.
#include <gtest/gtest.h>

#include "metrics/unit_errors.hpp"
#include "scenario/loader.hpp"
#include "sim/geometry.hpp"
#include "sim/radar_parameters.hpp"

namespace {
using namespace semta;

sim::TruthRow truth(int frame, int target, double range_m, double snr_db) {
  sim::TruthRow t;
  t.frame = frame;
  t.target = target;
  t.range_m = range_m;
  t.x_m = range_m - 4000.0;
  t.snr_db = snr_db;
  return t;
}

measure::Measurement measurement(int frame, double range_m) {
  measure::Measurement m;
  m.frame = frame;
  m.range_m = range_m;
  m.angle_valid = false;
  return m;
}

TEST(UnitTargetErrors, NearestTargetInsideTheWindowOrNone) {
  const auto radar = sim::derive_radar(scenario::load_default_scene());
  const double bin = radar.range_bin_m;
  sim::RadarUnit unit;
  unit.position = {-4000.0, 0.0, 0.0};
  // Frame 0: targets 100 bins apart (one measurement on each, one far from both);
  // frame 1: the targets one bin apart (one merged measurement).
  const std::vector<sim::TruthRow> first = {truth(0, 0, 4000.0, 20.0), truth(1, 0, 4000.0, 20.0)};
  const std::vector<sim::TruthRow> second = {truth(0, 1, 4000.0 + 100 * bin, 10.0), truth(1, 1, 4000.0 + bin, 10.0)};
  const std::vector<measure::Measurement> ms = {measurement(0, 4000.0 + 0.4 * bin), measurement(0, 4000.0 + 99 * bin),
                                                measurement(0, 4000.0 + 50 * bin), measurement(1, 4000.0 + 0.7 * bin)};
  const std::vector<char> simulated = {1, 1};
  const auto e = metrics::unit_errors({unit, first, ms, {}, {}, simulated, second}, radar, 500.0);
  ASSERT_EQ(e.rows.size(), 4u);
  EXPECT_EQ(e.rows[0].target, 0);
  EXPECT_EQ(e.rows[1].target, 1);
  EXPECT_NEAR(e.rows[1].range_m, -bin, 1e-9);  // scored against target 1, not target 0
  EXPECT_EQ(e.rows[2].target, metrics::kNoTarget);
  EXPECT_FALSE(e.rows[2].on_target);
  EXPECT_EQ(e.rows[3].target, 1);  // 0.3 bins from target 1, 0.7 from target 0
  EXPECT_EQ(e.false_measurements, 1);
  ASSERT_EQ(e.targets.size(), 2u);
  EXPECT_EQ(e.targets[0].on_target_measurements, 1);
  EXPECT_EQ(e.targets[1].on_target_measurements, 2);
  EXPECT_EQ(e.targets[0].merged_measurements, 1);
  EXPECT_EQ(e.targets[1].merged_measurements, 1);
  // Target 0 is above 15 dB in both frames and detected in both (the merged one holds it);
  // target 1 never exceeds 15 dB.
  EXPECT_EQ(e.targets[0].frames_high_snr, 2);
  EXPECT_EQ(e.targets[0].frames_high_snr_detected, 2);
  EXPECT_EQ(e.targets[1].frames_high_snr, 0);
  EXPECT_EQ(e.targets[1].frames_detected, 2);
}

TEST(UnitTargetErrors, OneTargetScoresAsBefore) {
  const auto radar = sim::derive_radar(scenario::load_default_scene());
  sim::RadarUnit unit;
  const std::vector<sim::TruthRow> only = {truth(0, 0, 4000.0, 20.0)};
  const std::vector<measure::Measurement> ms = {measurement(0, 4001.0), measurement(0, 5000.0)};
  const std::vector<char> simulated = {1};
  const auto e = metrics::unit_errors({unit, only, ms, {}, {}, simulated}, radar, 500.0);
  EXPECT_EQ(e.rows[0].target, 0);
  EXPECT_NEAR(e.rows[0].range_m, 1.0, 1e-9);
  EXPECT_EQ(e.rows[1].target, metrics::kNoTarget);
  EXPECT_NEAR(e.rows[1].range_m, 1000.0, 1e-9);  // a false measurement keeps its error against the target
  ASSERT_EQ(e.targets.size(), 1u);
  EXPECT_EQ(e.targets[0].merged_measurements, 0);
  EXPECT_EQ(e.on_target_measurements, 1);
}

}  // namespace
