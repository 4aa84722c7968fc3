// Batched campaign trials (engine::Session::run_batch): the trials advanced
// together on one DeviceChain of B slots give, bit for bit, the numbers they give one
// by one on a plain session, whatever their slot: measurements, frame
// records (mode, integration, steering: each trial's own closed loop),
// tracks, errors and the multistatic result.
#include <gtest/gtest.h>

#include "engine/session.hpp"
#include "scenario/loader.hpp"

namespace {
using namespace semta;

// Five trials of two units (ten (trial, unit) items for four slots: slots
// are refilled, and the last round is a partial batch), tracker-steered so
// that search and track frames (binary and incoherent integration) meet in
// one batch; fast_simulation, so that a slot may idle through a skipped frame.
std::vector<scenario::Scene> trials(int count = 5, const std::vector<std::string>& extra = {}) {
  std::vector<scenario::Scene> s;
  for (int t = 0; t < count; ++t) {
    std::vector<std::string> o = {"multi.num_receivers=2", "multi.simulation_time=1.0",
                                  "simulation.fast_simulation=true", "simulation.seed=7",
                                  "simulation.trial=" + std::to_string(t)};
    o.insert(o.end(), extra.begin(), extra.end());
    s.push_back(scenario::load_default_scene(o));
  }
  return s;
}

void expect_same_errors(const metrics::ErrorSummary& a, const metrics::ErrorSummary& b) {
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_EQ(a.rmse_range_m, b.rmse_range_m);
  EXPECT_EQ(a.rmse_radial_velocity_mps, b.rmse_radial_velocity_mps);
  EXPECT_EQ(a.rmse_angle_deg, b.rmse_angle_deg);
  EXPECT_EQ(a.rmse_position_m, b.rmse_position_m);
}

// Every trial's numbers, batched in 4 slots against one by one, as the tests below ask.
void expect_batched_equal_alone(const std::vector<scenario::Scene>& scenes, int min_measurements) {
  std::vector<engine::RunReport> alone;
  {
    engine::Session session("", std::string("fftw"));
    for (const auto& s : scenes) alone.push_back(session.run(s, {}));
  }
  std::vector<std::optional<engine::RunReport>> batched(scenes.size());
  {
    engine::Session session("", std::string("fftw"));
    session.run_batch(scenes, 4, {}, [&](std::size_t i, engine::RunReport&& r) {
      ASSERT_LT(i, batched.size());
      EXPECT_FALSE(batched[i]) << "trial " << i << " reported twice";
      batched[i] = std::move(r);
    });
  }
  int search = 0, track = 0, measurements = 0;
  for (std::size_t t = 0; t < scenes.size(); ++t) {
    ASSERT_TRUE(batched[t]) << "trial " << t;
    const auto& a = alone[t].result;
    const auto& b = batched[t]->result;
    ASSERT_EQ(a.units.size(), b.units.size());
    for (std::size_t u = 0; u < a.units.size(); ++u) {
      SCOPED_TRACE("trial " + std::to_string(t) + " unit " + std::to_string(u));
      const auto& x = a.units[u];
      const auto& y = b.units[u];
      EXPECT_EQ(x.cpis, y.cpis);
      EXPECT_EQ(x.frames_skipped, y.frames_skipped);
      ASSERT_EQ(x.frames.size(), y.frames.size());
      for (std::size_t f = 0; f < x.frames.size(); ++f) {
        EXPECT_EQ(x.frames[f].mode, y.frames[f].mode);
        EXPECT_EQ(x.frames[f].integration, y.frames[f].integration);
        EXPECT_EQ(x.frames[f].steer_angle_rad, y.frames[f].steer_angle_rad);
        EXPECT_EQ(x.frames[f].detected_cells, y.frames[f].detected_cells);
        (x.frames[f].mode == track::RadarMode::track ? track : search) += 1;
      }
      ASSERT_EQ(x.measurements.size(), y.measurements.size());
      for (std::size_t i = 0; i < x.measurements.size(); ++i) {
        EXPECT_EQ(x.measurements[i].frame, y.measurements[i].frame);
        EXPECT_EQ(x.measurements[i].cells, y.measurements[i].cells);
        EXPECT_EQ(x.measurements[i].range_m, y.measurements[i].range_m);
        EXPECT_EQ(x.measurements[i].radial_velocity_mps, y.measurements[i].radial_velocity_mps);
        EXPECT_EQ(x.measurements[i].angle_valid, y.measurements[i].angle_valid);
        EXPECT_EQ(x.measurements[i].angle_rad, y.measurements[i].angle_rad);
        ++measurements;
      }
      ASSERT_EQ(x.tracks.size(), y.tracks.size());
      for (std::size_t i = 0; i < x.tracks.size(); ++i) {
        EXPECT_EQ(x.tracks[i].track, y.tracks[i].track);
        EXPECT_EQ(x.tracks[i].status, y.tracks[i].status);
        EXPECT_TRUE(x.tracks[i].mean == y.tracks[i].mean) << "track record " << i;
        EXPECT_TRUE(x.tracks[i].covariance == y.tracks[i].covariance) << "track record " << i;
      }
      expect_same_errors(alone[t].errors[u].track, batched[t]->errors[u].track);
      expect_same_errors(alone[t].errors[u].measurement, batched[t]->errors[u].measurement);
    }
    ASSERT_EQ(alone[t].multistatic_errors.has_value(), batched[t]->multistatic_errors.has_value());
  }
  // The batch held trials in both modes, and the comparison had something to compare.
  EXPECT_GT(search, 0);
  EXPECT_GT(track, 0);
  EXPECT_GT(measurements, min_measurements);
}

TEST(SystemBatchRun, BatchedTrialsAreTheTrialsOneByOne) { expect_batched_equal_alone(trials(), 50); }

// The other detector and the full difference channel (cross planes in the
// batch's power/cross launch, threshold detection batched per CPI).
TEST(SystemBatchRun, ThresholdDetectionAndFullDifferenceBeamToo) {
  expect_batched_equal_alone(trials(3, {"radar.detect_type=threshold", "simulation.difference_beam=full"}), 20);
}

// Incoherent frames only: the threshold detector runs per slot at the end of
// each frame, on the slot's own histogram region (which must start zeroed:
// the histogram counts into it).
TEST(SystemBatchRun, ThresholdDetectionOnIncoherentFramesToo) {
  expect_batched_equal_alone(trials(3, {"radar.detect_type=threshold", "radar.int_type=incoherent"}), 20);
}

// A scene that cannot batch (the fixed-point chain) runs one by one and still reports every trial.
TEST(SystemBatchRun, UnbatchableScenesRunOneByOne) {
  std::vector<scenario::Scene> scenes;
  for (int t = 0; t < 2; ++t)
    scenes.push_back(scenario::load_default_scene({"multi.num_receivers=1", "multi.simulation_time=0.3",
                                                   "simulation.fixed_point=true", "simulation.trial=" + std::to_string(t)}));
  engine::Session session("", std::string("fftw"));
  std::vector<std::size_t> seen;
  session.run_batch(scenes, 4, {}, [&](std::size_t i, engine::RunReport&& r) {
    seen.push_back(i);
    EXPECT_EQ(r.result.units.size(), 1u);
  });
  EXPECT_EQ(seen, (std::vector<std::size_t>{0, 1}));
}

}  // namespace
