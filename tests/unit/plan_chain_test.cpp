// engine::Plan owns the chain variant and the device chain's configuration:
// the variant is derived once from [simulation], the chain is configured
// from the plan alone (dsp::ChainConfig), and the derived radar has each of
// its bins computed once.
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "dsp/device_chain.hpp"
#include "engine/plan.hpp"
#include "scenario/loader.hpp"
#include "scenario/radar_grid.hpp"
#include "sim/radar_parameters.hpp"

namespace {
using namespace semta;
using engine::ChainVariant;

TEST(UnitPlanChain, VariantFollowsTheSimulationKeys) {
  const auto def = engine::make_plan(scenario::load_default_scene());
  EXPECT_EQ(def.chain, ChainVariant::float_chain);
  EXPECT_FALSE(def.fixed_point.has_value());
  EXPECT_TRUE(def.sparse_difference);  // default difference_beam = "sparse" with 8 elements

  const auto fixed = engine::make_plan(scenario::load_default_scene({"simulation.fixed_point=true"}));
  EXPECT_EQ(fixed.chain, ChainVariant::fixed_point);
  ASSERT_TRUE(fixed.fixed_point.has_value());
  EXPECT_EQ(fixed.fixed_point->adc_bits, scenario::FixedPointSetup{}.adc_bits);
  EXPECT_FALSE(fixed.sparse_difference);  // the integer chain transforms the whole difference beam
  EXPECT_NE(engine::describe_plan(fixed, scenario::load_default_scene()).find("chain: fixed point\n"), std::string::npos);

  const auto nosim = engine::make_plan(scenario::load_default_scene({"simulation.no_simulation=true"}));
  EXPECT_EQ(nosim.chain, ChainVariant::no_simulation);
  EXPECT_TRUE(nosim.no_simulation());
  EXPECT_TRUE(nosim.buffers.empty());

  EXPECT_THROW(engine::chain_variant(
                   scenario::load_default_scene({"simulation.fixed_point=true", "simulation.no_simulation=true"}).simulation),
               ConfigError);
}

TEST(UnitPlanChain, ReplayKeepsTheRecordedArithmetic) {
  const auto scene = scenario::load_default_scene({"simulation.fixed_point=true"});
  const auto replay = engine::make_recorded_plan(scene, 3, true);
  EXPECT_EQ(replay.chain, ChainVariant::recorded_replay);
  EXPECT_TRUE(replay.recorded());
  ASSERT_TRUE(replay.fixed_point.has_value());  // the recording holds the ADC's codes
  const auto c = engine::chain_config(replay, sim::derive_radar(scene));
  EXPECT_TRUE(c.recorded);
  EXPECT_TRUE(c.fixed_point.has_value());

  const auto float_replay = engine::make_recorded_plan(scenario::load_default_scene(), 3, true);
  EXPECT_FALSE(engine::chain_config(float_replay, sim::derive_radar(scenario::load_default_scene())).fixed_point);
}

TEST(UnitPlanChain, ChainConfigTakesTheRadarKeysFromThePlan) {
  const auto scene = scenario::load_default_scene(
      {"radar.num_guard=[3, 1]", "radar.num_train=[9, 5]", "radar.Pfa=1e-6", "radar.thresh=12.0", "radar.det_m=2",
       "radar.r_win=\"taylor\"", "radar.r_win_sll_db=40.0", "radar.d_win=\"hann\"", "radar.taylor_nbar=5"});
  const auto plan = engine::make_plan(scene);
  const auto c = engine::chain_config(plan, sim::derive_radar(scene));
  const auto& s = c.processing;
  EXPECT_EQ(s.cfar_window.guard_range, 3);
  EXPECT_EQ(s.cfar_window.guard_doppler, 1);
  EXPECT_EQ(s.cfar_window.train_range, 9);
  EXPECT_EQ(s.cfar_window.train_doppler, 5);
  EXPECT_EQ(s.pfa, 1e-6);
  EXPECT_EQ(s.threshold_db, 12.0);
  EXPECT_EQ(s.det_m, 2);
  EXPECT_EQ(s.range_window.window, Window::taylor);
  EXPECT_EQ(s.range_window.sidelobe_db, 40.0);
  EXPECT_EQ(s.range_window.taylor_nbar, 5);
  EXPECT_EQ(s.doppler_window.window, Window::hann);
  EXPECT_EQ(s.doppler_window.taylor_nbar, 5);
  // The detectors the chain builds read the same numbers.
  EXPECT_EQ(dsp::DeviceChain::cfar_config(c).pfa, 1e-6);
  EXPECT_EQ(dsp::DeviceChain::threshold_config(c).thresh_db, 12.0);
}

TEST(UnitPlanChain, DerivedBinsComeFromTheRadarGrid) {
  const auto scene = scenario::load_default_scene({"radar.prf=8000.0", "radar.n_p=32"});
  const auto grid = scenario::radar_grid(scene);
  const auto radar = sim::derive_radar(scene);
  EXPECT_EQ(radar.velocity_bin_mps, grid.velocity_bin_mps);
  EXPECT_EQ(radar.range_bin_m, grid.range_bin_m);
  EXPECT_DOUBLE_EQ(grid.velocity_bin_mps, grid.lambda_m * 8000.0 / 64);
  EXPECT_EQ(radar.doppler_of_bin(16), 0.0);  // the fftshifted axis: zero Doppler at n_p / 2
  EXPECT_DOUBLE_EQ(radar.doppler_of_bin(17), 8000.0 / 32);
}

}  // namespace
