// simulation.fixed_point from the command line: the run reports its overflow
// counters (metrics.json, the summary) and warns when a stage overflowed; bad
// word lengths exit 2 naming the key and write nothing (the plan's
// fixed-point stages: tests/unit/fixed_point_plan_test.cpp).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/cli.hpp"

namespace {
using namespace semta;
namespace fs = std::filesystem;

const std::string kShort =
    " --set simulation.fixed_point=true --set multi.simulation_time=0.1 --set multi.num_receivers=1"
    " --set simulation.timestampfile=false";

TEST(SystemFixedPoint, RunCountsOverflowsAndWarnsWhenTheAdcClips) {
  const auto out = test::fresh_temp_dir("fixed-point");
  // Noise 1 dB below full scale: the ADC clips about a third of the samples.
  const auto r = test::run_cli("run --out " + out.string() + kShort +
                               " --set simulation.filename=clip --set fixed_point.adc_noise_dbfs=-1.0");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("warning: fixed-point overflow"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("fixed point (12-bit ADC, 16-bit data"), std::string::npos) << r.out;
  const auto metrics = nlohmann::json::parse(test::read_text(out / "clip" / "metrics.json"));
  const auto& total = metrics.at("fixed_point_overflows");
  EXPECT_GT(total.at("adc").get<std::uint64_t>(), 10000u);
  EXPECT_EQ(metrics.at("units").at(0).at("fixed_point_overflows"), total);  // one unit: its counts are the total
  fs::remove_all(out);
}

// Beam on the target (steering = truth) for 4 frames: the float chain measures it in 3 or more,
// and so must the fixed-point chain with its default formats.
TEST(SystemFixedPoint, RunWithTheDefaultFormatsMeasuresTheTargetLikeTheFloatChain) {
  const auto out = test::fresh_temp_dir("fixed-point");
  const std::string common = " --set simulation.steering=truth --set simulation.fixed_point=";
  const auto fx = test::run_cli("run --out " + out.string() + kShort + common + "true --set simulation.filename=fx");
  ASSERT_EQ(fx.status, 0) << fx.err;
  const auto fl = test::run_cli("run --out " + out.string() + kShort + common + "false --set simulation.filename=fl");
  ASSERT_EQ(fl.status, 0) << fl.err;
  const auto mx = nlohmann::json::parse(test::read_text(out / "fx" / "metrics.json"));
  const auto mf = nlohmann::json::parse(test::read_text(out / "fl" / "metrics.json"));
  EXPECT_TRUE(mx.contains("fixed_point_overflows"));
  EXPECT_FALSE(mf.contains("fixed_point_overflows"));
  const auto on_target = [](const nlohmann::json& m) {
    return m.at("units").at(0).at("errors").at("detection").at("on_target_measurements").get<int>();
  };
  EXPECT_GE(on_target(mf), 3);
  EXPECT_GE(on_target(mx), on_target(mf));
  fs::remove_all(out);
}

TEST(SystemFixedPoint, BadFormatsExit2NamingTheKey) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"fixed_point.fft_data_fraction=17", "fft_data_fraction"},  // longer than the 16-bit word
      {"fixed_point.power_word=33", "power_word"},
      {"fixed_point.adc_bits=0", "adc_bits"},
      {"fixed_point.cfar_sum_fraction=40", "cfar_sum_fraction"},
      {"simulation.fixed_point=true --set radar.n_p=48", "n_p"},
  };
  for (const auto& [set, key] : bad) {
    const auto out = test::fresh_temp_dir("fixed-point-bad");
    const auto r = test::run_cli("run --out " + out.string() + " --set " + set);
    EXPECT_EQ(r.status, 2) << set << ": " << r.err;
    EXPECT_EQ(r.err_lines(), 1) << r.err;
    EXPECT_NE(r.err.find(key), std::string::npos) << r.err;
    EXPECT_TRUE(fs::is_empty(out)) << set;
    fs::remove_all(out);
  }
}

}  // namespace
