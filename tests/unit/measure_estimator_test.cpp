// CentroidEstimator: centroid unbiasedness on symmetric blobs (also across the
// Doppler wrap), monopulse ratio recovery, degenerate sum channels, range
// offset application, output order and fields.
#include <gtest/gtest.h>

#include "sim/array.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "measure/clustering.hpp"
#include "measure/estimator.hpp"
#include "scenario/scene.hpp"

namespace {

using semta::dsp::DetectedCell;
using semta::measure::BeamState;
using semta::measure::CentroidEstimator;
using semta::measure::Clusterer;
using semta::sim::ErrorCurves;
using semta::measure::FrameStamp;
using semta::measure::Measurement;
using semta::sim::RangeOffsetCurve;
using semta::sim::VarianceModel;

semta::sim::RadarParameters default_radar() { return semta::sim::derive_radar(semta::scenario::Scene{}); }

std::uint32_t wrap_doppler(long d, int n_p) { return static_cast<std::uint32_t>(((d % n_p) + n_p) % n_p); }

// A Gaussian blob (sigma 1 bin) sampled on +-5 bins around the nearest bin of
// (doppler, range); cells sorted by index as the device returns them.
std::vector<DetectedCell> gaussian_blob(const semta::sim::RadarParameters& r, double doppler, double range,
                                        double ratio = 0.0) {
  std::vector<DetectedCell> cells;
  const long d0 = std::lround(doppler);
  const long r0 = std::lround(range);
  for (long dd = -5; dd <= 5; ++dd)
    for (long dr = -5; dr <= 5; ++dr) {
      const double x = static_cast<double>(d0 + dd) - doppler;
      const double y = static_cast<double>(r0 + dr) - range;
      const double power = 1e-9 * std::exp(-(x * x + y * y) / 2.0);
      const auto cell = wrap_doppler(d0 + dd, r.n_p) * r.samples_per_pri + static_cast<std::uint32_t>(r0 + dr);
      cells.push_back({cell, power, ratio * power, 1e-20});
    }
  std::sort(cells.begin(), cells.end(), [](const auto& a, const auto& b) { return a.cell < b.cell; });
  return cells;
}

struct Fixture {
  semta::sim::RadarParameters radar = default_radar();
  Clusterer clusterer;
  std::vector<Measurement> run(CentroidEstimator& estimator, const std::vector<DetectedCell>& cells,
                               BeamState beam = {}, FrameStamp stamp = {}) {
    const auto labels = clusterer.label(cells, radar.n_p, radar.samples_per_pri);
    return estimator.estimate(cells, labels, beam, stamp);
  }
};

// The centroid before the estimator's LFM range-Doppler coupling correction
// (c v / (lambda k), estimator.hpp), in range bins.
double centroid_bin(const Measurement& m, const semta::sim::RadarParameters& r) {
  return (m.range_m + semta::kSpeedOfLight * m.radial_velocity_mps / (r.lambda * r.chirp_rate)) / r.range_bin_m;
}

void expect_finite(const Measurement& m) {
  EXPECT_TRUE(std::isfinite(m.range_m));
  EXPECT_TRUE(std::isfinite(m.radial_velocity_mps));
  EXPECT_TRUE(std::isfinite(m.angle_rad));
  EXPECT_TRUE(std::isfinite(m.power_db));
  EXPECT_TRUE(std::isfinite(m.snr_db));
  EXPECT_TRUE(std::isfinite(m.range_var_m2));
  EXPECT_TRUE(std::isfinite(m.radial_velocity_var));
  EXPECT_TRUE(std::isfinite(m.angle_var_rad2));
  EXPECT_GT(m.range_var_m2, 0);
  EXPECT_GT(m.radial_velocity_var, 0);
  EXPECT_GT(m.angle_var_rad2, 0);
}

TEST(UnitMeasureEstimator, CentroidUnbiasedOnSymmetricBlobs) {
  Fixture f;
  CentroidEstimator estimator(f.radar, VarianceModel(f.radar, ErrorCurves::crb()));
  // Doppler centres include the wrap: 0.3 and -0.4 spread over rows 59..63 and 0..5.
  for (double doppler : {20.0, 20.25, 31.5, 40.4, 0.3, -0.4, 63.45})
    for (double range : {300.0, 300.1, 812.5, 1200.37, 1999.0 - 5.6}) {
      SCOPED_TRACE(testing::Message() << "doppler " << doppler << " range " << range);
      const auto out = f.run(estimator, gaussian_blob(f.radar, doppler, range));
      ASSERT_EQ(out.size(), 1u);
      EXPECT_NEAR(centroid_bin(out[0], f.radar), range, 0.01);
      const double wrapped = std::fmod(doppler + f.radar.n_p, f.radar.n_p);
      EXPECT_NEAR(out[0].radial_velocity_mps, f.radar.velocity_of_bin(wrapped), 0.01 * f.radar.velocity_bin_mps);
      EXPECT_EQ(out[0].cells, 121);
    }
}

TEST(UnitMeasureEstimator, TwoCellTentGivesExactSubBinCentroid) {
  // Powers (1 - a, a) on bins k, k + 1: centroid k + a exactly.
  Fixture f;
  CentroidEstimator estimator(f.radar, VarianceModel(f.radar, ErrorCurves::crb()));
  const auto n_s = static_cast<std::uint32_t>(f.radar.samples_per_pri);
  for (double a : {0.1, 0.37, 0.5, 0.8}) {
    const std::vector<DetectedCell> range_pair = {{10 * n_s + 500, 1 - a, 0, 1e-3}, {10 * n_s + 501, a, 0, 1e-3}};
    const auto r = f.run(estimator, range_pair);
    EXPECT_NEAR(centroid_bin(r[0], f.radar) * f.radar.range_bin_m, (500 + a) * f.radar.range_bin_m, 1e-9);
    // Across the wrap: rows 63 (weight 1 - a) and 0 (weight a): centroid 63 + a, i.e. -1 + a.
    const std::vector<DetectedCell> doppler_pair = {{0 * n_s + 700, a, 0, 1e-3}, {63 * n_s + 700, 1 - a, 0, 1e-3}};
    const auto d = f.run(estimator, doppler_pair);
    ASSERT_EQ(d.size(), 1u);
    EXPECT_NEAR(d[0].radial_velocity_mps, f.radar.velocity_of_bin(63 + a), 1e-9);
  }
}

TEST(UnitMeasureEstimator, MonopulseRatioRecovered) {
  Fixture f;
  CentroidEstimator estimator(f.radar, VarianceModel(f.radar, ErrorCurves::crb()));
  for (double steer_deg : {0.0, 20.0, -35.0})
    for (double ratio : {-1.2, -0.3, 0.0, 0.45, 1.0}) {
      const double steer = semta::deg_to_rad(steer_deg);
      const auto out = f.run(estimator, gaussian_blob(f.radar, 30.2, 640.7, ratio), {steer, true});
      ASSERT_EQ(out.size(), 1u);
      EXPECT_TRUE(out[0].angle_valid);
      // About the quantised beams' axis (phase_bits = 6), not sin(steer).
      const double axis = semta::sim::UniformLinearArray(f.radar).monopulse_axis_sin(steer);
      EXPECT_NEAR(out[0].angle_rad, std::asin(axis + f.radar.mono_coeff * ratio), 1e-12);
    }
}

TEST(UnitMeasureEstimator, MonopulseIsPowerWeightedOverDefinedCells) {
  Fixture f;
  CentroidEstimator estimator(f.radar, VarianceModel(f.radar, ErrorCurves::crb()));
  const auto n_s = static_cast<std::uint32_t>(f.radar.samples_per_pri);
  // Ratios 0.2 (power 4) and 0.8 (power 1): weighted ratio (0.8 + 0.8) / 5 = 0.32.
  // The third cell is below its noise: its wild ratio must not count.
  const std::vector<DetectedCell> cells = {
      {5 * n_s + 100, 4.0, 0.8, 1.0}, {5 * n_s + 101, 1.0, 0.8, 0.5}, {5 * n_s + 102, 0.1, 50.0, 0.2}};
  const auto out = f.run(estimator, cells, {0.1, true});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(out[0].angle_valid);
  const double axis = semta::sim::UniformLinearArray(f.radar).monopulse_axis_sin(0.1);
  EXPECT_NEAR(out[0].angle_rad, std::asin(axis + f.radar.mono_coeff * 0.32), 1e-12);
  // Large ratios clamp the sine rather than leaving the real line.
  const std::vector<DetectedCell> saturated = {{5 * n_s + 100, 1.0, 100.0, 0.1}};
  const auto s = f.run(estimator, saturated, {0.0, true});
  EXPECT_TRUE(s[0].angle_valid);
  EXPECT_DOUBLE_EQ(s[0].angle_rad, semta::kPi / 2);
}

TEST(UnitMeasureEstimator, SumChannelAtZeroGivesInvalidAngleAndFiniteValues) {
  Fixture f;
  CentroidEstimator estimator(f.radar, VarianceModel(f.radar, ErrorCurves::crb()));
  const auto n_s = static_cast<std::uint32_t>(f.radar.samples_per_pri);
  const double denorm = std::numeric_limits<double>::denorm_min();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<std::vector<DetectedCell>> cases = {
      {{3 * n_s + 10, 0.0, 0.0, 0.0}},                                  // all zero
      {{3 * n_s + 10, 0.0, 0.0, 0.0}, {3 * n_s + 11, 0.0, 1.0, 0.0}},   // zero sum, non-zero cross
      {{3 * n_s + 10, denorm, denorm, 0.0}},                            // double denormal
      {{3 * n_s + 10, 1e-310, -1e-310, 1e-315}},                        // double denormal above its noise
      {{3 * n_s + 10, 1e-40, 1e-40, 0.0}},                              // fp32 denormal
      {{3 * n_s + 10, 1.0, 0.5, 2.0}},                                  // below its noise
      {{3 * n_s + 10, nan, nan, nan}, {3 * n_s + 11, inf, -inf, inf}},  // not numbers
      {{3 * n_s + 10, -1.0, 3.0, -2.0}},                                // negative power and noise
  };
  for (std::size_t k = 0; k < cases.size(); ++k) {
    SCOPED_TRACE(k);
    const auto out = f.run(estimator, cases[k], {0.25, true});
    ASSERT_EQ(out.size(), 1u);
    EXPECT_FALSE(out[0].angle_valid);
    EXPECT_DOUBLE_EQ(out[0].angle_rad, 0.25);
    EXPECT_DOUBLE_EQ(out[0].angle_var_rad2, f.radar.beamwidth_rad * f.radar.beamwidth_rad / 12.0);
    expect_finite(out[0]);
  }
  // Zero noise under a real peak: SNR capped, finite.
  const auto z = f.run(estimator, {{3 * n_s + 10, 1e-12, 1e-13, 0.0}}, {0.0, true});
  EXPECT_TRUE(z[0].angle_valid);
  expect_finite(z[0]);
}

TEST(UnitMeasureEstimator, HugeCrossTermsNeverGiveNaN) {
  Fixture f;
  CentroidEstimator estimator(f.radar, VarianceModel(f.radar, ErrorCurves::crb()));
  const auto n_s = static_cast<std::uint32_t>(f.radar.samples_per_pri);
  const double big = std::numeric_limits<double>::max();
  const std::vector<DetectedCell> cells = {{7 * n_s + 10, 2e-38, big, 1e-39}, {7 * n_s + 11, 2e-38, -big, 1e-39}};
  const auto out = f.run(estimator, cells, {0.0, true});
  ASSERT_EQ(out.size(), 1u);
  expect_finite(out[0]);
}

TEST(UnitMeasureEstimator, NoMonopulseWithoutDifferenceChannel) {
  Fixture f;
  {
    CentroidEstimator estimator(f.radar, VarianceModel(f.radar, ErrorCurves::crb()));
    const auto out = f.run(estimator, gaussian_blob(f.radar, 30, 640, 0.5), {0.3, false});
    EXPECT_FALSE(out[0].angle_valid);
    EXPECT_DOUBLE_EQ(out[0].angle_rad, 0.3);
  }
  f.radar.n_ant = 1;
  f.radar.channels = 1;
  CentroidEstimator single(f.radar, VarianceModel(f.radar, ErrorCurves::crb()));
  const auto out = f.run(single, gaussian_blob(f.radar, 30, 640, 0.5), {0.3, true});
  EXPECT_FALSE(out[0].angle_valid);
  EXPECT_DOUBLE_EQ(out[0].angle_rad, 0.3);
  expect_finite(out[0]);
}

TEST(UnitMeasureEstimator, PowerSnrVariancesAndStamp) {
  Fixture f;
  const VarianceModel model(f.radar, ErrorCurves::crb());
  CentroidEstimator estimator(f.radar, model);
  const auto n_s = static_cast<std::uint32_t>(f.radar.samples_per_pri);
  const std::vector<DetectedCell> cells = {{9 * n_s + 40, 2e-10, 0, 1e-12}, {9 * n_s + 41, 8e-10, 0, 4e-12}};
  const auto out = f.run(estimator, cells, {0.2, true}, {3, 17, 1.25});
  ASSERT_EQ(out.size(), 1u);
  const auto& m = out[0];
  EXPECT_EQ(m.unit, 3);
  EXPECT_EQ(m.frame, 17);
  EXPECT_DOUBLE_EQ(m.time_s, 1.25);
  EXPECT_EQ(m.cells, 2);
  EXPECT_NEAR(m.power_db, 10 * std::log10(8e-10), 1e-12);
  EXPECT_NEAR(m.snr_db, 10 * std::log10(200.0), 1e-12);  // noise of the peak cell
  EXPECT_DOUBLE_EQ(m.range_var_m2, model.range_var(m.snr_db));
  EXPECT_DOUBLE_EQ(m.radial_velocity_var, model.velocity_var(m.snr_db));
  EXPECT_DOUBLE_EQ(m.angle_var_rad2, model.angle_var(m.snr_db, 0.2));
}

TEST(UnitMeasureEstimator, RangeOffsetCurveIsSubtracted) {
  Fixture f;
  const auto curve = RangeOffsetCurve::parse("range_m,offset_m\n0,1\n20000,3\n", "inline");
  CentroidEstimator plain(f.radar, VarianceModel(f.radar, ErrorCurves::crb()));
  CentroidEstimator corrected(f.radar, VarianceModel(f.radar, ErrorCurves::crb()), curve);
  const auto blob = gaussian_blob(f.radar, 12.3, 1000.4);
  const double raw = f.run(plain, blob)[0].range_m;
  EXPECT_NEAR(f.run(corrected, blob)[0].range_m, raw - (1 + 2 * raw / 20000), 1e-9);
}

TEST(UnitMeasureEstimator, MeasurementsInClusterOrder) {
  Fixture f;
  CentroidEstimator estimator(f.radar, VarianceModel(f.radar, ErrorCurves::crb()));
  auto cells = gaussian_blob(f.radar, 40, 1500);
  const auto second = gaussian_blob(f.radar, 10, 200);
  cells.insert(cells.end(), second.begin(), second.end());
  std::sort(cells.begin(), cells.end(), [](const auto& a, const auto& b) { return a.cell < b.cell; });
  const auto out = f.run(estimator, cells);
  ASSERT_EQ(out.size(), 2u);
  // The cluster whose first cell comes first in the list (Doppler 5) is first.
  EXPECT_NEAR(centroid_bin(out[0], f.radar), 200, 0.01);
  EXPECT_NEAR(centroid_bin(out[1], f.radar), 1500, 0.01);
}

TEST(UnitMeasureEstimator, EmptyListGivesNoMeasurements) {
  Fixture f;
  CentroidEstimator estimator(f.radar, VarianceModel(f.radar, ErrorCurves::crb()));
  EXPECT_TRUE(f.run(estimator, {}).empty());
}

TEST(UnitMeasureEstimator, RejectsMismatchedInputs) {
  Fixture f;
  CentroidEstimator estimator(f.radar, VarianceModel(f.radar, ErrorCurves::crb()));
  const auto cells = gaussian_blob(f.radar, 40, 1500);
  const auto labels = f.clusterer.label(cells, f.radar.n_p, f.radar.samples_per_pri);
  const std::vector<DetectedCell> fewer(cells.begin(), cells.begin() + 3);
  EXPECT_THROW(estimator.estimate(fewer, labels, {}, {}), semta::Error);
  EXPECT_THROW(estimator.estimate(cells, labels, {NAN, true}, {}), semta::Error);
  const std::vector<std::uint32_t> bad_label = {0, 1};
  const std::vector<DetectedCell> two(cells.begin(), cells.begin() + 2);
  EXPECT_THROW(estimator.estimate(two, {bad_label, 1}, {}, {}), semta::Error);
}

}  // namespace
