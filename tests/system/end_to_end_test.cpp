// The whole chain on the built-in default scene (fixed seed): detection
// quality with the beam on the target and single-unit tracking with the
// seed's beam-steering feedback.
#include <gtest/gtest.h>

#include <set>

#include "engine/run.hpp"
#include "scenario/loader.hpp"

namespace {
using namespace semta;

const engine::RunReport& truth_steered() {
  static const engine::RunReport r =
      engine::run_scene(scenario::load_default_scene({"simulation.steering=truth"}), {});
  return r;
}

const engine::RunReport& tracker_steered() {
  static const engine::RunReport r = engine::run_scene(scenario::load_default_scene(), {});
  return r;
}

// Detection quality: with the beam held on the target, >= 90% of frames whose truth
// SNR is above 15 dB give a measurement within 3 range and 2 Doppler bins of
// the truth, and there is less than 1 false measurement per 100 frames.
TEST(SystemEndToEnd, DetectionWithTheBeamOnTheTarget) {
  const auto& report = truth_steered();
  ASSERT_EQ(report.errors.size(), 3u);
  int frames = 0, false_measurements = 0;
  for (const auto& e : report.errors) {
    ASSERT_GT(e.frames_high_snr, 300) << "unit " << e.unit;
    EXPECT_GE(static_cast<double>(e.frames_high_snr_detected) / e.frames_high_snr, 0.90) << "unit " << e.unit;
    frames += e.frames;
    false_measurements += e.false_measurements;
  }
  EXPECT_LT(100.0 * false_measurements / frames, 1.0) << false_measurements << " false in " << frames << " frames";
}

// Single-unit tracking: each unit confirms a track on the target within the first 2 s,
// keeps it for >= 90% of the remaining frames, and its position RMSE is below
// that of the raw measurements converted to x, y.
TEST(SystemEndToEnd, EachUnitTracksTheTarget) {
  const auto& report = tracker_steered();
  for (const auto& e : report.errors) {
    ASSERT_TRUE(e.first_track_on_target_s.has_value()) << "unit " << e.unit;
    EXPECT_LE(*e.first_track_on_target_s, 2.0) << "unit " << e.unit;
    EXPECT_GE(e.continuity_after_first, 0.90) << "unit " << e.unit;
    EXPECT_LT(e.track.rmse_position_m, e.measurement.rmse_position_m) << "unit " << e.unit;
    EXPECT_GT(e.track.samples, 300) << "unit " << e.unit;
    if (e.track_smoothed.samples > 0) EXPECT_LE(e.track_smoothed.rmse_position_m, e.track.rmse_position_m * 1.05);
  }
}

// Multistatic fusion: the multistatic track of the default scene has a position RMSE
// of at most 0.3x the best single unit's track (three views 26.6 deg apart:
// each unit's range, under 1 m, pins the position along its line of sight).
TEST(SystemEndToEnd, MultistaticTrackIsAFractionOfTheBestUnit) {
  const auto& report = tracker_steered();
  ASSERT_TRUE(report.multistatic_errors);
  double best = std::numeric_limits<double>::infinity();
  for (const auto& e : report.errors) best = std::min(best, e.track.rmse_position_m);
  const auto& m = *report.multistatic_errors;
  EXPECT_GT(m.track.samples, 350);
  EXPECT_LE(m.track.rmse_position_m, 0.3 * best) << "best unit " << best << " m";
  EXPECT_GE(m.continuity, 0.95);
  // Every frame with a fused point has a row of the multistatic track.
  std::set<int> rows;
  for (const auto& p : report.multistatic->track()) rows.insert(p.frame);
  for (const auto& p : report.multistatic->fused)
    if (p.state) EXPECT_TRUE(rows.count(p.frame)) << "frame " << p.frame;
}

// Leave out what a scene does not need: frames below min_SNR skip the
// signal level under fast_simulation, and the plan counts them exactly.
TEST(SystemEndToEnd, FastSimulationSkipsTheFramesThePlanCounts) {
  const auto scene = scenario::load_default_scene({"simulation.fast_simulation=true", "radar.min_SNR=27.5",
                                                   "multi.simulation_time=2.0", "simulation.steering=truth"});
  const auto report = engine::run_scene(scene, {});
  int skipped = 0;
  for (const auto& u : report.result.units) skipped += u.frames_skipped;
  EXPECT_GT(skipped, 0);
  EXPECT_EQ(skipped, report.result.plan.skipped_frames);
  for (const auto& u : report.result.units)
    for (const auto& f : u.frames)
      if (f.integration == engine::FrameIntegration::skipped) EXPECT_EQ(f.measurements, 0);
}

}  // namespace
