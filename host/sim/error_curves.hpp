#pragma once
// Measurement error curves (the seed's "Results/Error Curves", read by
// CalculateVariance): the standard deviation of the range, Doppler and
// sine-space angle estimates, each in units of the resolution of its
// coordinate, versus the integrated SNR in dB. Dimensionless, so one file
// serves every radar; VarianceModel applies the radar's factors.
//
// File format: CSV with '#' comment lines and the header
// "snr_db,range_std_res,doppler_std_res,angle_std_res"; snr_db strictly
// increasing, every deviation > 0. Built in: scenarios/curves/crb_variance.csv,
// the Cramer-Rao bounds made by scripts/make_crb_curves.py (its header has the
// formulas), and scenarios/curves/measured_variance.csv, measured by the
// calibration campaign `semta calibrate` (host/campaign/calibration.hpp; the seed's "empirical
// curves from Monte Carlo tests"), which CalculateVariance prefers.
//
// Between samples the logarithm of the deviation is linear in SNR dB, which
// is exact for bounds (std proportional to 10^(-snr_db/20)); beyond the table
// the end values hold.
#include <optional>
#include <string_view>

#include "sim/piecewise_linear.hpp"

namespace semta::sim {

class ErrorCurves {
 public:
  static constexpr std::string_view kCrbName = "scenarios/curves/crb_variance.csv";

  // Throws InputError naming the source and what was expected.
  static ErrorCurves parse(std::string_view csv_text, std::string_view source);
  // The Cramer-Rao curves embedded in the binary.
  static ErrorCurves crb();
  // The curves measured by the calibration campaign (semta calibrate),
  // scenarios/curves/measured_variance.csv, when the build embeds them.
  static constexpr std::string_view kMeasuredName = "scenarios/curves/measured_variance.csv";
  static std::optional<ErrorCurves> measured();
  // The seed's choice: empirical curves where a campaign exists, else the bounds.
  static ErrorCurves best_available();

  double range_std_res(double snr_db) const;    // std(range) / (c / (2 bw))
  double doppler_std_res(double snr_db) const;  // std(f_D) / (1 / cpi_s), long-train form
  double angle_std_res(double snr_db) const;    // std(sin angle) / (lambda / (n_ant d)), long-array form
  // The range deviation as SNR -> infinity: the table's value at its highest
  // SNR, which holds beyond it. What is left there is not receiver noise but
  // the centroid's own error on the target the curves were measured with
  // (range glint of the scatterer ensemble; 0.01 resolution for the bounds).
  double range_floor_std_res() const;

 private:
  ErrorCurves(PiecewiseLinear log_range, PiecewiseLinear log_doppler, PiecewiseLinear log_angle);
  PiecewiseLinear log_range_;  // ln(std / resolution) versus snr_db
  PiecewiseLinear log_doppler_;
  PiecewiseLinear log_angle_;
};

}  // namespace semta::sim
