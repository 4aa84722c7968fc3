// The derived monopulse slope (mono_coeff = "auto", sim/monopulse_slope):
// 2 lambda / (pi N d) without phase quantisation, and within 1% of it with
// the default 6-bit phase shifters.
#include <gtest/gtest.h>

#include <string>

#include "core/constants.hpp"
#include "scenario/loader.hpp"
#include "sim/monopulse_slope.hpp"
#include "sim/radar_parameters.hpp"

namespace {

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

}  // namespace
