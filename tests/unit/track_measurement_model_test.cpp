// The converted measurement: (range, cone angle) of a unit and the known
// altitude -> ground position, against sim::line_of_sight, and its
// linearised covariance against a Monte Carlo of the nonlinear conversion.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "track/measurement_model.hpp"
#include "unit/track_test_support.hpp"

namespace {

using namespace semta::track;
using semta::sim::RadarUnit;

RadarUnit unit_at(double x, double y, double z, double boresight_rad, int index = 0) {
  RadarUnit u;
  u.index = index;
  u.position = {x, y, z};
  u.boresight_rad = boresight_rad;
  return u;
}

// Points in front of units of several positions, heights and boresights,
// at several altitudes: position from the true (range, angle) is the truth
// to 1e-9 m (the worst rounding is in u = sqrt(g^2 - w^2) at u = 150 m,
// R = 14 km: ~3e-10 m).
TEST(UnitTrackConvertedMeasurement, RoundTripThroughLineOfSight) {
  const std::vector<RadarUnit> units = {unit_at(-4000, 0, 0, 0), unit_at(4000, 2000, 0, semta::kPi),
                                        unit_at(100, -300, 12, 0.7), unit_at(0, 0, 3, -2.0)};
  int checked = 0;
  for (const RadarUnit& unit : units) {
    for (double alt : {unit.position.z(), 500.0, 3000.0}) {
      const ConvertedMeasurementModel model(unit, alt);
      for (double u : {150.0, 1000.0, 4000.0, 12000.0}) {
        for (double w : {-8000.0, -1000.0, 0.0, 500.0, 6000.0}) {
          const Eigen::Vector3d truth = unit.position + u * unit.boresight() + w * unit.array_axis() +
                                        Eigen::Vector3d(0, 0, alt - unit.position.z());
          const semta::sim::LineOfSight los = semta::sim::line_of_sight(unit, truth);
          const Eigen::Vector2d xy = model.position(los.range_m, los.angle_rad);
          EXPECT_LE((xy - truth.head<2>()).norm(), 1e-9) << "u " << u << " w " << w << " alt " << alt;
          EXPECT_NEAR(model.range_to(xy), los.range_m, 1e-9);
          EXPECT_NEAR(model.cone_angle_to(xy), los.angle_rad, 1e-12);
          ++checked;
        }
      }
    }
  }
  EXPECT_EQ(checked, 4 * 3 * 4 * 5);
}

// A line array cannot tell front from back: a point behind the unit comes
// back mirrored into the boresight half-plane.
TEST(UnitTrackConvertedMeasurement, PointBehindTheUnitIsMirroredInFront) {
  const RadarUnit unit = unit_at(-4000, 0, 0, 0);
  const ConvertedMeasurementModel model(unit, 500);
  const Eigen::Vector3d behind(-6000, 700, 500);
  const semta::sim::LineOfSight los = semta::sim::line_of_sight(unit, behind);
  const Eigen::Vector2d xy = model.position(los.range_m, los.angle_rad);
  EXPECT_LE((xy - Eigen::Vector2d(-2000, 700)).norm(), 1e-9);
}

// Where no point at the known altitude fits the measurement the conversion
// clamps: R < |dz| puts it at the unit's ground position; a cone that does
// not reach the altitude plane puts it on the array axis at the ground range.
TEST(UnitTrackConvertedMeasurement, InconsistentGeometryIsClamped) {
  const RadarUnit unit = unit_at(10, 20, 0, 0);
  const ConvertedMeasurementModel model(unit, 500);
  EXPECT_LE((model.position(400, 0.1) - Eigen::Vector2d(10, 20)).norm(), 1e-12);
  // R = 1000, dz = 500: ground range sqrt(750000) = 866.03; sin(80 deg) * 1000 > 866.
  const Eigen::Vector2d xy = model.position(1000, semta::deg_to_rad(80));
  EXPECT_NEAR(xy.x(), 10, 1e-9);
  EXPECT_NEAR(xy.y(), 20 + std::sqrt(750000.0), 1e-9);
  // The covariance stays finite and positive semi-definite there.
  semta::measure::Measurement m;
  m.range_m = 1000;
  m.angle_rad = semta::deg_to_rad(80);
  m.range_var_m2 = 4;
  m.angle_var_rad2 = 1e-4;
  const ConvertedMeasurement c = model.convert(m, 0);
  EXPECT_TRUE(c.position.covariance.allFinite());
  EXPECT_GE(checks::min_correlation_eigenvalue(c.position.covariance), -1e-12);
}

// The Jacobian against central differences of the conversion itself
// (step 1e-3 m and 1e-7 rad; the O(h^2) error is below 1e-6 relative).
TEST(UnitTrackConvertedMeasurement, JacobianMatchesFiniteDifferences) {
  for (double boresight : {0.0, 0.7, semta::kPi}) {
    const ConvertedMeasurementModel model(unit_at(-4000, 300, 5, boresight), 500);
    for (double r : {1500.0, 4300.0, 13000.0}) {
      for (double th : {-0.6, -0.1, 0.0, 0.35, 0.7}) {
        const double hr = 1e-3, ht = 1e-7;
        Eigen::Matrix2d fd;
        fd.col(0) = (model.position(r + hr, th) - model.position(r - hr, th)) / (2 * hr);
        fd.col(1) = (model.position(r, th + ht) - model.position(r, th - ht)) / (2 * ht);
        const Eigen::Matrix2d j = model.jacobian(r, th, 1e-6, 1e-12);
        EXPECT_LE((j - fd).cwiseAbs().maxCoeff(), 1e-6 * j.cwiseAbs().maxCoeff()) << r << " " << th;
      }
    }
  }
}

// The linearised covariance against the sample covariance of 200000 noisy
// (R, theta) pairs pushed through the nonlinear conversion (seed 1993):
// R = 4.3 km, theta = 20 deg, el = 6.7 deg, sigma_R = 5 m, sigma_theta = 1 deg.
// Tolerance, in the whitened form R_lin^-1/2 R_mc R_lin^-1/2 - I (spectral
// norm): 0.06 = sampling, 3 sqrt(2 / N) = 1%, plus the curvature the
// linearisation leaves out, chiefly the range arc's sagitta
// R^2 sigma_theta^4 / 2 = 0.9 m^2 along the line of sight against 25 m^2
// (3.4%). The conversion's bias (not removed) is R sigma_theta^2 / 2 = 0.65 m,
// 0.13 sigma_R: under the 0.2 sigma asserted (Lerro and Bar-Shalom's
// R sigma_theta^2 / sigma_R = 0.26 < 0.4).
TEST(UnitTrackConvertedMeasurement, CovarianceMatchesMonteCarloOfTheNonlinearConversion) {
  const RadarUnit unit = unit_at(-4000, 1000, 0, 0.3);
  const ConvertedMeasurementModel model(unit, 500);
  const Eigen::Vector3d truth = unit.position + 4000 * unit.boresight() + 1500 * unit.array_axis() +
                                Eigen::Vector3d(0, 0, 500);
  const semta::sim::LineOfSight los = semta::sim::line_of_sight(unit, truth);
  const double sigma_r = 5, sigma_th = semta::deg_to_rad(1.0);
  semta::measure::Measurement m = checks::exact_measurement(unit, truth, sigma_r * sigma_r, sigma_th * sigma_th, 0, 0);
  const ConvertedMeasurement c = model.convert(m, 0);

  std::mt19937 rng(1993);
  std::normal_distribution<double> n01;
  const int n = 200000;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  Eigen::Matrix2d sum2 = Eigen::Matrix2d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d xy =
        model.position(los.range_m + sigma_r * n01(rng), los.angle_rad + sigma_th * n01(rng)) - c.position.value;
    sum += xy;
    sum2 += xy * xy.transpose();
  }
  const Eigen::Vector2d mean = sum / n;
  const Eigen::Matrix2d mc = (sum2 - n * mean * mean.transpose()) / (n - 1);

  const Eigen::LLT<Eigen::Matrix2d> llt(c.position.covariance);
  const Eigen::Matrix2d l_inv = llt.matrixL().solve(Eigen::Matrix2d::Identity());
  const Eigen::Matrix2d whitened = l_inv * mc * l_inv.transpose() - Eigen::Matrix2d::Identity();
  const double err = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(whitened).eigenvalues().cwiseAbs().maxCoeff();
  EXPECT_LE(err, 0.06) << "linearised\n" << c.position.covariance << "\nMonte Carlo\n" << mc;
  EXPECT_LE((l_inv * mean).norm(), 0.2) << mean.transpose();
  // The cross-range spread dominates: sqrt of the larger eigenvalue ~ R sigma_theta.
  const double major = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(c.position.covariance).eigenvalues()(1);
  EXPECT_NEAR(std::sqrt(major), los.range_m * sigma_th, 0.05 * los.range_m * sigma_th);
}

TEST(UnitTrackConvertedMeasurement, CorruptMeasurementsAreNumericalErrors) {
  const ConvertedMeasurementModel model(unit_at(0, 0, 0, 0), 500);
  semta::measure::Measurement good;
  good.range_m = 3000;
  good.angle_rad = 0.2;
  good.range_var_m2 = 4;
  good.angle_var_rad2 = 1e-4;
  EXPECT_NO_THROW(model.convert(good, 0));
  auto with = [&](auto change) {
    semta::measure::Measurement m = good;
    change(m);
    return m;
  };
  EXPECT_THROW(model.convert(with([](auto& m) { m.range_var_m2 = 0; }), 0), semta::NumericalError);
  EXPECT_THROW(model.convert(with([](auto& m) { m.angle_var_rad2 = -1; }), 0), semta::NumericalError);
  EXPECT_THROW(model.convert(with([](auto& m) { m.range_m = std::nan(""); }), 0), semta::NumericalError);
  EXPECT_THROW(model.convert(with([](auto& m) { m.range_m = 0; }), 0), semta::NumericalError);
  EXPECT_THROW(model.convert(with([](auto& m) { m.angle_rad = semta::kPi / 2; }), 0), semta::NumericalError);
}

TEST(UnitTrackConvertedMeasurement, MeasurementMatrixSelectsThePosition) {
  Eigen::Matrix<double, 2, 4> h;
  h << 1, 0, 0, 0, 0, 1, 0, 0;
  EXPECT_EQ(ConvertedMeasurementModel::measurement_matrix(), h);
}

}  // namespace
