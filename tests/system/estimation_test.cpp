// Coordinate estimation on simulated CPIs: a constant-RCS point
// target at high SNR, beam on it; range, radial velocity and angle errors of
// the measurements against the Cramer-Rao bounds at the measured SNR.
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"
#include "engine/run.hpp"
#include "scenario/loader.hpp"

namespace {
using namespace semta;

// RMS errors within 2x of the bounds sqrt(12 / (8 pi^2 SNR)) times the
// resolution (c/2B in range, lambda/(2 CPI) in velocity, lambda/(N d) in sine
// space, times sqrt(N^2/(N^2-1)) for the finite pulse train and array), with
// SNR the mean measured peak SNR. The array bound is also the one the
// monopulse slope implies for a uniform array. The range-Doppler coupling of
// the LFM is removed by the estimator, so the range bias is < 0.05 m.
TEST(SystemEstimation, ErrorsWithinTwiceTheCramerRaoBound) {
  const auto scene = scenario::load_default_scene({"multi.simulation_time=3.0", "simulation.steering=truth",
                                                   "target.rcs.rcs_model=constant", "target.rcs.ave_rcs=25.0",
                                                   "multi.num_receivers=1"});
  const auto report = engine::run_scene(scene, {});
  const auto& r = report.result.radar;
  const auto& u = report.result.units.at(0);
  double snr = 0, dr2 = 0, dv2 = 0, du2 = 0, bias = 0;
  int n = 0;
  for (const auto& m : u.measurements) {
    const auto& t = u.truth.at(static_cast<std::size_t>(m.frame));
    const double dr = m.range_m - t.range_m;
    if (std::abs(dr) > 3 * r.range_bin_m || !m.angle_valid) continue;
    ++n;
    snr += db_to_power(m.snr_db);
    bias += dr;
    dr2 += dr * dr;
    dv2 += std::pow(m.radial_velocity_mps - t.radial_velocity_mps, 2);
    du2 += std::pow(std::sin(m.angle_rad) - std::sin(t.angle_rad), 2);
  }
  ASSERT_GT(n, 100);
  snr /= n;
  EXPECT_GT(power_to_db(snr), 25.0) << "high SNR expected";
  const double unit_bound = std::sqrt(12 / (8 * kPi * kPi * snr));
  const double range_crb = kSpeedOfLight / (2 * r.bw) * unit_bound;
  const double velocity_crb = r.lambda / (2 * r.cpi_s) * unit_bound * std::sqrt(r.n_p * r.n_p / (r.n_p * r.n_p - 1.0));
  const double sine_crb =
      r.lambda / (r.n_ant * r.element_spacing) * unit_bound * std::sqrt(r.n_ant * r.n_ant / (r.n_ant * r.n_ant - 1.0));
  EXPECT_LT(std::sqrt(dr2 / n), 2 * range_crb);
  EXPECT_LT(std::sqrt(dv2 / n), 2 * velocity_crb);
  EXPECT_LT(std::sqrt(du2 / n), 2 * sine_crb);
  EXPECT_LT(std::abs(bias / n), 0.05);
}

}  // namespace
