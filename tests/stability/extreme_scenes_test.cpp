// Degenerate and extreme scenes run through the whole chain without NaN,
// inf or crashes, with the documented outcome.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/run.hpp"
#include "scenario/loader.hpp"

namespace {
using namespace semta;

engine::RunReport run(std::vector<std::string> overrides) {
  overrides.push_back("multi.num_receivers=1");
  if (std::none_of(overrides.begin(), overrides.end(), [](const auto& o) { return o.rfind("multi.simulation_time", 0) == 0; }))
    overrides.push_back("multi.simulation_time=0.5");
  return engine::run_scene(scenario::load_default_scene(overrides), {});
}

// Every measurement and track record finite. Only for runs that have some:
// over an empty list the check would pass whatever the chain did.
void expect_finite(const engine::RunReport& r) {
  for (const auto& u : r.result.units) {
    ASSERT_FALSE(u.measurements.empty()) << "expect_finite on a run without measurements checks nothing";
    ASSERT_FALSE(u.tracks.empty()) << "expect_finite on a run without tracks checks nothing";
    for (const auto& m : u.measurements) {
      EXPECT_TRUE(std::isfinite(m.range_m) && std::isfinite(m.radial_velocity_mps) && std::isfinite(m.angle_rad));
      EXPECT_TRUE(std::isfinite(m.power_db) && std::isfinite(m.snr_db));
      EXPECT_GT(m.range_var_m2, 0);
    }
    for (const auto& t : u.tracks) EXPECT_TRUE(t.mean.allFinite() && t.covariance.allFinite());
  }
}

// No scatterers: nothing to detect; noise alone at Pfa 1e-8 over 20 frames
// of 1.2e5 cells (2e-2 false alarms expected before M-of-N; seed 1 has
// none) gives no measurement and no track, while every frame is processed.
TEST(StabilityScenes, ZeroScatterersRunClean) {
  const auto r = run({"target.rcs.n_sc=0", "target.rcs.specular_on=false"});
  const auto& u = r.result.units.at(0);
  ASSERT_EQ(static_cast<int>(u.frames.size()), r.result.plan.frames);
  for (const auto& f : u.frames) {
    EXPECT_NE(f.integration, engine::FrameIntegration::skipped);
    EXPECT_EQ(f.detected_cells, 0) << "frame " << f.frame;
  }
  EXPECT_TRUE(u.measurements.empty());
  EXPECT_TRUE(u.tracks.empty());
  EXPECT_FALSE(r.errors[0].first_track_on_target_s.has_value());
}

// A target beyond the receive window gives no echo: the chain simulates each
// pulse's own echo (no second-time-around returns), and an echo that starts
// after the last sample of the window is dropped. A 60 dBsm target, detected
// on target at 13 km, leaves not one detected cell at 16 km, where its echo
// starts beyond the window (n_s range bins, 15 km). An echo folded into the
// PRI instead (delay mod PRI) would sit at ~1 km, inside rng_limits, at
// ~60 dB SNR.
TEST(StabilityScenes, TargetBeyondTheReceiveWindow) {
  const std::vector<std::string> strong = {"target.rcs.ave_rcs=60.0", "target.rcs.peak_rcs=70.0",
                                           "simulation.steering=truth"};
  auto at = [&](const char* distance) {
    auto o = strong;
    o.push_back(std::string("multi.dist_from_center=") + distance);
    return run(o);
  };
  const auto inside = at("13000.0");
  ASSERT_GT(inside.errors[0].on_target_measurements, 10) << "the same target inside the window is detected";

  const auto beyond = at("16000.0");
  const auto& radar = beyond.result.radar;
  const auto& u = beyond.result.units.at(0);
  ASSERT_FALSE(u.truth.empty());
  for (const auto& t : u.truth)
    ASSERT_GE(t.range_m, radar.samples_per_pri * radar.range_bin_m) << "the echo must start beyond the window";
  for (const auto& f : u.frames) EXPECT_EQ(f.detected_cells, 0) << "frame " << f.frame;
  EXPECT_TRUE(u.measurements.empty());
}

// A 30 dB stronger target (120 dB over the noise per sample after
// processing) still gives finite, accurate measurements.
TEST(StabilityScenes, VeryStrongTarget) {
  const auto r = run({"target.rcs.ave_rcs=60.0", "target.rcs.peak_rcs=70.0", "simulation.steering=truth",
                      "multi.simulation_time=1.0"});
  expect_finite(r);
  EXPECT_GT(r.errors[0].on_target_measurements, 30);
  EXPECT_LT(r.errors[0].measurement.rmse_range_m, 5.0);
}

// Pfa extremes: 1e-300 (alpha finite: CA-CFAR over 248 training cells puts
// the threshold 36 dB over the noise estimate, so a target of ~56 dB SNR, 30
// dB over the default, is still detected, and nothing else is; an alpha that
// overflowed to inf would detect nothing) and 0.1 (a cube full of false
// alarms, clustered into a handful of big clusters; still finite).
TEST(StabilityScenes, PfaExtremes) {
  const auto tiny = run({"radar.Pfa=1e-300", "simulation.steering=truth", "target.rcs.ave_rcs=40.0",
                         "target.rcs.peak_rcs=50.0"});
  expect_finite(tiny);
  EXPECT_GT(tiny.errors[0].on_target_measurements, 10);
  EXPECT_EQ(tiny.errors[0].false_measurements, 0);
  const auto huge = run({"radar.Pfa=0.1", "simulation.steering=truth", "multi.simulation_time=0.1"});
  expect_finite(huge);
  EXPECT_GT(huge.errors[0].false_measurements, 0);
}

// A static target at zero Doppler and a target at the Doppler edge both work.
TEST(StabilityScenes, StaticTargetAndDopplerEdge) {
  expect_finite(run({"target.trajectory.model=static", "target.trajectory.pos_st=[0.0, 0.0, 500.0]",
                     "simulation.steering=truth"}));
  // 74 m/s radial: the last Doppler bin before the +-75 m/s ambiguity.
  expect_finite(run({"target.trajectory.model=linear", "target.trajectory.pos_st=[0.0, 0.0, 0.0]",
                     "target.trajectory.vel_st=[-74.0, 0.0, 0.0]", "simulation.steering=truth"}));
}

// fp64 kernels give the same measurements as fp32 to well inside a bin.
TEST(StabilityScenes, DoublePrecisionAgreesWithSingle) {
  const auto a = run({"simulation.steering=truth", "target.rcs.rcs_model=constant"});
  const auto b = run({"simulation.steering=truth", "target.rcs.rcs_model=constant", "simulation.precision=double"});
  ASSERT_EQ(a.result.units[0].measurements.size(), b.result.units[0].measurements.size());
  for (std::size_t i = 0; i < a.result.units[0].measurements.size(); ++i) {
    EXPECT_NEAR(a.result.units[0].measurements[i].range_m, b.result.units[0].measurements[i].range_m, 0.01);
    EXPECT_NEAR(a.result.units[0].measurements[i].radial_velocity_mps,
                b.result.units[0].measurements[i].radial_velocity_mps, 0.01);
  }
}

}  // namespace
