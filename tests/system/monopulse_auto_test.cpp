// mono_coeff = "auto" follows the array. The seed's 0.159 is the
// 8-element lambda/2 slope 2 lambda / (pi N d); with n_ant = 32 (beamwidth
// 3.2 deg) it measures angles degrees off and the tracker never confirms a
// track in 2 s, while "auto" (2 / (16 pi) = 0.0398) does.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/constants.hpp"
#include "scenario/loader.hpp"
#include "sim/monopulse_slope.hpp"
#include "support/cli.hpp"

namespace {
namespace fs = std::filesystem;
using semta::test::run_cli;

TEST(UnitMonopulseAuto, SlopeIsTwoLambdaOverPiNdWithoutQuantisation) {
  for (int n : {8, 32}) {
    auto scene = semta::scenario::load_default_scene(
        {"radar.n_ant=" + std::to_string(n), "radar.beamwidth=" + std::to_string(102.0 / n), "radar.phase_bits=0"});
    const auto radar = semta::sim::derive_radar(scene);
    // The exact ratio is tan(pi N d (u - u_s) / (2 lambda)): its slope at the axis is the linear one.
    EXPECT_NEAR(radar.mono_coeff, 2.0 * radar.lambda / (semta::kPi * n * radar.element_spacing), 1e-6) << n;
  }
  // 6 phase bits move the slope by well under 1% over the +-45 deg sector.
  const auto quantised = semta::sim::derive_radar(semta::scenario::load_default_scene());
  EXPECT_NEAR(quantised.mono_coeff, 2.0 / (4.0 * semta::kPi), 0.01 * 0.159);
}

TEST(SystemMonopulseAuto, PlanWarnsWhenAGivenValueIsMoreThan20PercentOff) {
  const std::string array = "plan --set radar.n_ant=32 --set radar.beamwidth=3.2";
  const auto off = run_cli(array + " --set radar.mono_coeff=0.159");
  ASSERT_EQ(off.status, 0) << off.err;
  EXPECT_NE(off.out.find("warning: [radar] mono_coeff = 0.159 is"), std::string::npos) << off.out;
  const auto near = run_cli(array + " --set radar.mono_coeff=0.045");  // 13% above 0.0398
  EXPECT_EQ(near.out.find("warning:"), std::string::npos) << near.out;
  const auto automatic = run_cli(array);
  EXPECT_EQ(automatic.out.find("warning:"), std::string::npos) << automatic.out;
  EXPECT_NE(automatic.out.find("(auto: the array's sum/difference slope)"), std::string::npos) << automatic.out;
}

TEST(SystemMonopulseAuto, ThirtyTwoElementArrayFormsATrackIn2Seconds) {
  const auto out = semta::test::fresh_temp_dir("mono32");
  const auto r = run_cli("run --set radar.n_ant=32 --set radar.beamwidth=3.2 --set multi.num_receivers=1 "
                         "--set multi.simulation_time=2.0 --set simulation.timestampfile=false --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto m = nlohmann::json::parse(semta::test::read_text(out / "semta" / "metrics.json"));
  const auto& first = m["units"][0]["errors"]["first_track_on_target_s"];
  ASSERT_FALSE(first.is_null()) << "no confirmed track on target in 2 s";
  EXPECT_LT(first.get<double>(), 2.0);
  fs::remove_all(out);
}

}  // namespace
