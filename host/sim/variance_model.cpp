#include "sim/variance_model.hpp"

#include <cmath>

#include "core/constants.hpp"
#include "core/errors.hpp"

namespace semta::sim {
namespace {

// cos^2 of the steering is held above this so that the sine-to-angle mapping
// stays finite at endfire (|steer| > 89.94 deg), where its linearisation
// fails anyway.
constexpr double kMinCos2 = 1e-6;

double finite_factor(int n) {
  const double n2 = static_cast<double>(n) * n;
  return n2 / (n2 - 1.0);
}

}  // namespace

VarianceModel::VarianceModel(const sim::RadarParameters& radar, ErrorCurves curves) : curves_(std::move(curves)) {
  if (!(radar.range_resolution_m > 0) || !(radar.velocity_resolution_mps > 0) || radar.n_p < 1)
    throw Error("VarianceModel: the radar needs bw > 0, lambda > 0, cpi_s > 0 and n_p >= 1");
  range_resolution_m_ = radar.range_resolution_m;
  velocity_resolution_mps_ = radar.velocity_resolution_mps;
  if (radar.n_p >= 2) train_factor_ = finite_factor(radar.n_p);
  // lambda prf / 2 = n_p lambda / (2 cpi): the unambiguous velocity interval.
  const double unambiguous_mps = radar.n_p * velocity_resolution_mps_;
  unambiguous_velocity_var_ = unambiguous_mps * unambiguous_mps / 12.0;
  if (radar.n_ant >= 2) {
    if (!(radar.sine_resolution > 0)) throw Error("VarianceModel: an array needs element_spacing > 0");
    sine_resolution_ = radar.sine_resolution;
    array_factor_ = finite_factor(radar.n_ant);
  }
  const double beam = std::isfinite(radar.beamwidth_rad) && radar.beamwidth_rad > 0 ? radar.beamwidth_rad : kPi;
  beam_var_ = beam * beam / 12.0;
}

double VarianceModel::range_var(double snr_db) const {
  const double s = curves_.range_std_res(snr_db) * range_resolution_m_;
  return s * s;
}

double VarianceModel::range_glint_var() const {
  const double s = curves_.range_floor_std_res() * range_resolution_m_;
  return s * s;
}

double VarianceModel::velocity_var(double snr_db) const {
  if (train_factor_ == 0) return unambiguous_velocity_var_;
  const double s = curves_.doppler_std_res(snr_db) * velocity_resolution_mps_;
  return s * s * train_factor_;
}

double VarianceModel::angle_var(double snr_db, double steer_angle_rad) const {
  if (array_factor_ == 0) return beam_var_;
  const double s = curves_.angle_std_res(snr_db) * sine_resolution_;
  const double c = std::cos(steer_angle_rad);
  const double c2 = c * c >= kMinCos2 ? c * c : kMinCos2;  // also catches a NaN steering
  return s * s * array_factor_ / c2;
}

double VarianceModel::angle_var_without_monopulse() const { return beam_var_; }

}  // namespace semta::sim
