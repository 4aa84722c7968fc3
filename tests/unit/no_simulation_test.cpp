// No-simulation mode: the detection curves' loader and the detection simulator of
// no-simulation mode, on synthetic curves whose answers are known.
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "engine/run_setup.hpp"
#include "scenario/loader.hpp"
#include "sim/detection_curves.hpp"
#include "sim/detection_simulator.hpp"
#include "sim/error_curves.hpp"

namespace semta {
namespace {

std::map<std::string, std::string> curves(const scenario::Scene& scene, double pd, double false_rate,
                                          const std::string& extra_detection_row = "") {
  const auto h = sim::RadarIdentity::of(scene).header();
  return {
      {"detection.csv", h + "integration,snr_db,pd,pd_ci95,frames\n0,0," + std::to_string(pd) + ",0,100\n0,10," +
                            std::to_string(pd) + ",0,100\n1,0," + std::to_string(pd) + ",0,100\n" + extra_detection_row},
      {"measured_snr.csv", h + "integration,snr_db,gain_db,spread_db,cells,detections\n0,0,3,0,4,100\n1,0,3,0,4,100\n"},
      {"false_measurements.csv", h + "integration,per_frame,per_frame_ci95,frames,snr_db,noise_db\n0," +
                                     std::to_string(false_rate) + ",0,100,14,-60\n1," + std::to_string(false_rate) +
                                     ",0,100,14,-60\n"},
      {"angle_offset.csv", h + "offset_beamwidths,std_ratio,std_ratio_ci95,samples\n0.025,1,0,100\n0.5,2,0,100\n"},
  };
}

TEST(UnitNoSimulation, CurvesInterpolateAndNameTheLineOfABadValue) {
  const auto scene = scenario::load_default_scene();
  const auto c = sim::DetectionCurves::parse(curves(scene, 0.5, 0.1), "mem", scene);
  EXPECT_DOUBLE_EQ(c.pd(sim::CurveIntegration::search, 5), 0.5);
  EXPECT_DOUBLE_EQ(c.angle_std_factor(0.2625), 1.5);  // halfway between the rows: (1 + 2) / 2
  EXPECT_DOUBLE_EQ(c.false_rate(sim::CurveIntegration::track).per_frame, 0.1);
  try {
    (void)sim::DetectionCurves::parse(curves(scene, 0.5, 0.1, "1,5,1.5,0,100\n"), "mem", scene);
    FAIL() << "pd = 1.5 accepted";
  } catch (const InputError& e) {
    // Header lines: radar_hash + the identity keys, then the column line; the bad row is the 4th data row.
    const int header = 1 + static_cast<int>(sim::RadarIdentity::of(scene).keys.size()) + 1;
    EXPECT_NE(std::string(e.what()).find("mem/detection.csv:" + std::to_string(header + 4)), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'pd'"), std::string::npos) << e.what();
  }
}

TEST(UnitNoSimulation, AngleIntegrationFactorIsOptionalAndChecked) {
  const auto scene = scenario::load_default_scene();
  auto texts = curves(scene, 0.5, 0.1);
  EXPECT_DOUBLE_EQ(sim::DetectionCurves::parse(texts, "mem", scene).angle_integration_factor(sim::CurveIntegration::track),
                   1.0);  // curve sets made before the file: the pooled curve as it is
  const auto h = sim::RadarIdentity::of(scene).header();
  texts["angle_integration.csv"] = h + "integration,std_ratio,std_ratio_ci95,samples\n0,1.3,0,100\n1,0.8,0,100\n";
  const auto c = sim::DetectionCurves::parse(texts, "mem", scene);
  EXPECT_DOUBLE_EQ(c.angle_integration_factor(sim::CurveIntegration::search), 1.3);
  EXPECT_DOUBLE_EQ(c.angle_integration_factor(sim::CurveIntegration::track), 0.8);
  texts["angle_integration.csv"] = h + "integration,std_ratio,std_ratio_ci95,samples\n0,1.3,0,100\n1,0,0,100\n";
  try {
    (void)sim::DetectionCurves::parse(texts, "mem", scene);
    FAIL() << "std_ratio = 0 accepted";
  } catch (const InputError& e) {
    const int header = 1 + static_cast<int>(sim::RadarIdentity::of(scene).keys.size()) + 1;
    EXPECT_NE(std::string(e.what()).find("mem/angle_integration.csv:" + std::to_string(header + 2)), std::string::npos)
        << e.what();
  }
}

TEST(UnitNoSimulation, BeamGainIsZeroOnTargetAndSixDbDownAtHalfTheBeamwidth) {
  const auto scene = scenario::load_default_scene();
  const engine::RunSetup setup(scene);
  const sim::EffectiveSnr snr(setup.radar, setup.trajectory, setup.rcs, 10.0);
  // Phase quantisation (6 bits) costs < 0.1 dB on the steering.
  EXPECT_NEAR(snr.beam_gain_db(0.1, 0.1), 0.0, 0.1);
  // Two-way: -3 dB on transmit and on receive at half the 3 dB beamwidth (12.8 deg for 8 elements at lambda/2).
  EXPECT_NEAR(snr.beam_gain_db(deg_to_rad(6.4), 0.0), -6.0, 0.5);
}

TEST(UnitNoSimulation, DrawsFollowTheCurvesAndReplay) {
  const auto scene = scenario::load_default_scene({"multi.num_receivers=1"});
  const engine::RunSetup setup(scene);
  const sim::VarianceModel variance(setup.radar, sim::ErrorCurves::best_available());
  auto make = [&](double pd, double rate) {
    return sim::DetectionSimulator(setup.radar, sim::EffectiveSnr(setup.radar, setup.trajectory, setup.rcs, 10.0),
                                   sim::DetectionCurves::parse(curves(scene, pd, rate), "mem", scene), variance,
                                   std::nullopt, false, setup.key);
  };
  const auto unit = setup.units.front();
  // pd = 0.7, 0.4 false measurements per frame over 4000 frames (fixed seed): the detected
  // fraction has std sqrt(0.21 / 4000) = 0.007 and the false count per frame sqrt(0.4 / 4000) = 0.01;
  // bounds at 5 sigma.
  const auto sim = make(0.7, 0.4);
  int detected = 0, false_count = 0, frames = 4000;
  bool shift_checked = false;
  double sum_dr = 0, sum_dr2 = 0, var_sum = 0;
  for (int f = 0; f < frames; ++f) {
    const auto truth = sim::truth_at(unit, f, 0.0256 * f / 40, setup.trajectory, setup.radar, 10.0);
    const auto ms = sim.frame(unit, truth, {sim::CurveIntegration::track, truth.angle_rad, true});
    for (const auto& m : ms) {
      const double dr = m.range_m - truth.range_m;
      if (std::abs(dr) < 3 * setup.radar.range_bin_m && m.cells == 4) {
        ++detected;
        // The range error is the caller's glint (0 here) plus the white rest of the variance.
        EXPECT_DOUBLE_EQ(m.range_glint_var_m2, std::min(sim.range_glint_var(), m.range_var_m2));
        sum_dr += dr, sum_dr2 += dr * dr, var_sum += m.range_var_m2 - m.range_glint_var_m2;
      } else {
        ++false_count;
      }
    }
    if (f == 7) EXPECT_EQ(ms.size(), sim.frame(unit, truth, {sim::CurveIntegration::track, truth.angle_rad, true}).size());
    if (!shift_checked && !ms.empty() && ms.front().cells == 4) {
      shift_checked = true;
      // The same draws with a glint of 1.5 m: the range moves by it, nothing else does.
      const auto shifted = sim.frame(unit, truth, {sim::CurveIntegration::track, truth.angle_rad, true, 1.5});
      ASSERT_EQ(shifted.size(), ms.size());
      EXPECT_NEAR(shifted.front().range_m - ms.front().range_m, 1.5, 1e-9);
      EXPECT_EQ(shifted.front().angle_rad, ms.front().angle_rad);
    }
  }
  EXPECT_TRUE(shift_checked);
  EXPECT_NEAR(static_cast<double>(detected) / frames, 0.7, 0.035);
  EXPECT_NEAR(static_cast<double>(false_count) / frames, 0.4, 0.05);
  // Range errors: mean 0, variance the model's at the measured SNR less the glint's (std of the variance
  // estimate ~ sqrt(2/2800) = 2.7%).
  const double mean = sum_dr / detected, var = sum_dr2 / detected - mean * mean;
  EXPECT_NEAR(mean, 0.0, 5 * std::sqrt(var / detected));
  EXPECT_NEAR(var / (var_sum / detected), 1.0, 0.15);
}

}  // namespace
}  // namespace semta
