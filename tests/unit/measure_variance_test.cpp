// VarianceModel and ErrorCurves against the Cramer-Rao bounds computed here
// from first principles (rms bandwidth of a flat spectrum, rms duration of
// the pulse times, the ULA angle bound), and the curve file's format.
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"
#include "core/embedded_files.hpp"
#include "core/errors.hpp"
#include "core/numeric_csv.hpp"
#include "sim/error_curves.hpp"
#include "sim/variance_model.hpp"
#include "scenario/scene.hpp"
#include "sim/radar_parameters.hpp"

namespace {

using semta::kPi;
using semta::kSpeedOfLight;
using semta::sim::ErrorCurves;
using semta::sim::VarianceModel;

semta::sim::RadarParameters default_radar() { return semta::sim::derive_radar(semta::scenario::Scene{}); }

double snr_of(double snr_db) { return std::pow(10.0, snr_db / 10.0); }

// var(tau) = 1 / (8 pi^2 B_rms^2 SNR), B_rms^2 = int f^2 df / B over [-B/2, B/2].
double crb_range_var(const semta::sim::RadarParameters& r, double snr_db) {
  const double b_rms2 = r.bw * r.bw / 12.0;
  const double var_tau = 1.0 / (8.0 * kPi * kPi * b_rms2 * snr_of(snr_db));
  return var_tau * (kSpeedOfLight / 2) * (kSpeedOfLight / 2);
}

// var(f_D) = 1 / (8 pi^2 T_rms^2 SNR), T_rms^2 the variance of the pulse times n * PRI.
double crb_velocity_var(const semta::sim::RadarParameters& r, double snr_db) {
  double mean = 0, mean2 = 0;
  for (int n = 0; n < r.n_p; ++n) {
    mean += n * r.pri / r.n_p;
    mean2 += (n * r.pri) * (n * r.pri) / r.n_p;
  }
  const double t_rms2 = mean2 - mean * mean;
  const double var_f = 1.0 / (8.0 * kPi * kPi * t_rms2 * snr_of(snr_db));
  return var_f * (r.lambda / 2) * (r.lambda / 2);
}

// var(u) = 6 / (SNR k^2 d^2 (N^2 - 1)), mapped to angle by 1 / cos^2.
double crb_angle_var(const semta::sim::RadarParameters& r, double snr_db, double steer_rad) {
  const double k = 2 * kPi / r.lambda;
  const double n = r.n_ant;
  const double var_u = 6.0 / (snr_of(snr_db) * k * k * r.element_spacing * r.element_spacing * (n * n - 1));
  return var_u / (std::cos(steer_rad) * std::cos(steer_rad));
}

TEST(UnitMeasureVariance, CurveFileIsEmbeddedAndParses) {
  const auto text = semta::embedded::find(ErrorCurves::kCrbName);
  ASSERT_TRUE(text.has_value());
  const auto table = semta::NumericCsv::parse(*text, ErrorCurves::kCrbName);
  EXPECT_EQ(table.columns(), (std::vector<std::string>{"snr_db", "range_std_res", "doppler_std_res", "angle_std_res"}));
  EXPECT_GE(table.rows(), 50u);
  EXPECT_NO_THROW(ErrorCurves::crb());
}

TEST(UnitMeasureVariance, MatchesCramerRaoBounds) {
  const auto radar = default_radar();
  const VarianceModel model(radar, ErrorCurves::crb());
  // Off the 1 dB grid and on it, below the floor's knee (31.8 dB).
  for (double snr_db : {-5.0, 0.0, 7.3, 13.7, 20.0, 25.55, 30.0}) {
    SCOPED_TRACE(snr_db);
    EXPECT_NEAR(model.range_var(snr_db) / crb_range_var(radar, snr_db), 1.0, 1e-9);
    EXPECT_NEAR(model.velocity_var(snr_db) / crb_velocity_var(radar, snr_db), 1.0, 1e-9);
    for (double steer_deg : {0.0, -30.0, 45.0}) {
      const double steer = semta::deg_to_rad(steer_deg);
      EXPECT_NEAR(model.angle_var(snr_db, steer) / crb_angle_var(radar, snr_db, steer), 1.0, 1e-9);
    }
  }
}

TEST(UnitMeasureVariance, MatchesCramerRaoBoundsOfAnotherRadar) {
  // Through the scene, so that the resolutions derive_radar computes once follow the keys.
  semta::scenario::Scene scene;
  scene.radar.bw = 3.7e6;
  scene.radar.n_p = 17;
  scene.radar.prf = 2500.0;
  scene.radar.n_ant = 5;
  scene.radar.element_spacing = 0.7 * kSpeedOfLight / scene.radar.f_c;
  const auto radar = semta::sim::derive_radar(scene);
  ASSERT_NEAR(radar.pri, 1.0 / 2500.0, 1e-15);
  ASSERT_NEAR(radar.element_spacing, 0.7 * radar.lambda, 1e-15);
  const VarianceModel model(radar, ErrorCurves::crb());
  for (double snr_db : {3.0, 12.4, 18.0}) {
    EXPECT_NEAR(model.range_var(snr_db) / crb_range_var(radar, snr_db), 1.0, 1e-9);
    EXPECT_NEAR(model.velocity_var(snr_db) / crb_velocity_var(radar, snr_db), 1.0, 1e-9);
    EXPECT_NEAR(model.angle_var(snr_db, 0.2) / crb_angle_var(radar, snr_db, 0.2), 1.0, 1e-9);
  }
}

TEST(UnitMeasureVariance, MonotoneInSnrWithFloorAndConstantEnds) {
  const auto radar = default_radar();
  const VarianceModel model(radar, ErrorCurves::crb());
  double range = INFINITY, velocity = INFINITY, angle = INFINITY;
  for (double snr_db = -40; snr_db <= 100; snr_db += 0.1) {
    ASSERT_LE(model.range_var(snr_db), range) << snr_db;
    ASSERT_LE(model.velocity_var(snr_db), velocity) << snr_db;
    ASSERT_LE(model.angle_var(snr_db, 0.1), angle) << snr_db;
    range = model.range_var(snr_db);
    velocity = model.velocity_var(snr_db);
    angle = model.angle_var(snr_db, 0.1);
  }
  // Floor: 0.01 resolution at high SNR.
  const double floor_m = 0.01 * model.range_resolution_m();
  EXPECT_NEAR(model.range_var(60.0), floor_m * floor_m, 1e-12 * floor_m * floor_m);
  EXPECT_GT(model.range_var(25.0), floor_m * floor_m);
  // Beyond the table (-20 .. 80 dB) the end values hold.
  EXPECT_DOUBLE_EQ(model.range_var(-40.0), model.range_var(-20.0));
  EXPECT_DOUBLE_EQ(model.velocity_var(200.0), model.velocity_var(80.0));
  EXPECT_TRUE(std::isfinite(model.range_var(NAN)));
}

TEST(UnitMeasureVariance, UnmeasuredCoordinatesGetUniformVariances) {
  semta::scenario::Scene scene;
  scene.radar.n_ant = 1;
  scene.radar.n_p = 1;
  const auto radar = semta::sim::derive_radar(scene);
  ASSERT_DOUBLE_EQ(radar.cpi_s, radar.pri);
  const VarianceModel model(radar, ErrorCurves::crb());
  EXPECT_DOUBLE_EQ(model.angle_var(20.0, 0.0), radar.beamwidth_rad * radar.beamwidth_rad / 12.0);
  EXPECT_DOUBLE_EQ(model.angle_var_without_monopulse(), radar.beamwidth_rad * radar.beamwidth_rad / 12.0);
  const double unambiguous = radar.lambda * radar.prf / 2;
  EXPECT_NEAR(model.velocity_var(20.0), unambiguous * unambiguous / 12.0, 1e-12 * unambiguous * unambiguous);
}

TEST(UnitMeasureVariance, AngleVarianceStaysFiniteAtEndfire) {
  const VarianceModel model(default_radar(), ErrorCurves::crb());
  EXPECT_TRUE(std::isfinite(model.angle_var(20.0, kPi / 2)));
  EXPECT_TRUE(std::isfinite(model.angle_var(20.0, NAN)));
  EXPECT_GT(model.angle_var(20.0, kPi / 2), model.angle_var(20.0, 0.0));
}

TEST(UnitMeasureVariance, LogLinearInterpolationBetweenSamples) {
  const auto curves = ErrorCurves::parse(
      "# two points\nsnr_db,range_std_res,doppler_std_res,angle_std_res\n0,1,2,4\n10,0.1,0.2,0.4\n", "inline");
  EXPECT_NEAR(curves.range_std_res(5.0), std::sqrt(0.1), 1e-15);
  EXPECT_NEAR(curves.doppler_std_res(5.0), 2 * std::sqrt(0.1), 1e-15);
  EXPECT_NEAR(curves.angle_std_res(0.0), 4.0, 1e-15);
  EXPECT_NEAR(curves.angle_std_res(-3.0), 4.0, 1e-15);
}

TEST(UnitMeasureVariance, MalformedCurveFilesAreInputErrors) {
  const char* header = "snr_db,range_std_res,doppler_std_res,angle_std_res\n";
  EXPECT_THROW(ErrorCurves::parse("snr_db,range_std_res\n0,1\n", "x"), semta::InputError);  // missing columns
  EXPECT_THROW(ErrorCurves::parse(std::string(header) + "0,1,1,1\n0,1,1,1\n", "x"), semta::InputError);  // not increasing
  EXPECT_THROW(ErrorCurves::parse(std::string(header) + "0,1,0,1\n", "x"), semta::InputError);  // zero deviation
  EXPECT_THROW(ErrorCurves::parse(std::string(header) + "0,1,one,1\n", "x"), semta::InputError);
  EXPECT_THROW(ErrorCurves::parse(std::string(header) + "0,1,1\n", "x"), semta::InputError);
  EXPECT_THROW(ErrorCurves::parse(std::string(header) + "0,1,nan,1\n", "x"), semta::InputError);
  EXPECT_THROW(ErrorCurves::parse(header, "x"), semta::InputError);  // no samples
  EXPECT_THROW(ErrorCurves::parse("# only comments\n", "x"), semta::InputError);
  try {
    ErrorCurves::parse(std::string("# c\n") + header + "0,1,1,1\n5,1,x,1\n", "curves.csv");
    FAIL() << "expected an InputError";
  } catch (const semta::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("curves.csv:4"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("doppler_std_res"), std::string::npos) << e.what();
  }
}

}  // namespace
