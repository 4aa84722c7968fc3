#pragma once
// Error variances of a measurement (the seed's CalculateVariance: "estimate
// error variance of measurement at set coordinates", used by the Kalman
// filter): the dimensionless ErrorCurves scaled by the radar's resolutions.
//
//   range     var = (s_R(SNR) c / (2 bw))^2
//   velocity  var = (s_D(SNR) lambda / (2 cpi))^2 n_p^2 / (n_p^2 - 1)
//   angle     var = (s_u(SNR) lambda / (n_ant d))^2 n_ant^2 / (n_ant^2 - 1) / cos^2(steer)
//
// c / (2 bw), lambda / (2 cpi) and lambda / (n_ant d) are the range,
// velocity and sine-space resolutions; N^2 / (N^2 - 1) turns the long-train
// and long-array form of the curves into the bound of N pulses or elements
// (scripts/make_crb_curves.py); 1 / cos^2 maps sine space to angle,
// d(angle) = d(sin angle) / cos(angle), linearised at the beam's steering.
// With the built-in curves these are the Cramer-Rao bounds
//   var(tau) = 1/(8 pi^2 B_rms^2 SNR), var(f_D) = 1/(8 pi^2 T_rms^2 SNR),
//   var(u) = 6/(SNR k^2 d^2 (N^2 - 1)),
// for a flat spectrum and a uniform pulse train, above a floor of 0.01
// resolution.
//
// Where a coordinate is not measured the variance says what is known
// instead: no monopulse (n_ant < 2, or the estimator found no valid cell)
// leaves the target anywhere in the beam, uniform over the beamwidth
// (beamwidth^2 / 12); a single pulse leaves the velocity uniform over the
// unambiguous interval ((lambda prf / 2)^2 / 12).
#include "sim/error_curves.hpp"
#include "sim/radar_parameters.hpp"

namespace semta::sim {

class VarianceModel {
 public:
  // Throws semta::Error when the radar has no bandwidth, wavelength or CPI,
  // or an array without element spacing.
  VarianceModel(const sim::RadarParameters& radar, ErrorCurves curves);

  double range_var(double snr_db) const;                          // m^2
  // The SNR-independent part of range_var (<= range_var at every SNR):
  // (s_R(inf) c / (2 bw))^2, the floor of the curves. On the measured curves
  // it is the range glint of the calibration's extended target (2.35 m for
  // the default 10 m target, whose scatterers spread dim / sqrt(12) = 2.9 m
  // along any line of sight), which is correlated from frame to frame
  // (track/glint_correlation.hpp) and does not average away like the rest.
  double range_glint_var() const;                                 // m^2
  double velocity_var(double snr_db) const;                       // (m/s)^2
  double angle_var(double snr_db, double steer_angle_rad) const;  // rad^2
  double angle_var_without_monopulse() const;                     // rad^2

  double range_resolution_m() const { return range_resolution_m_; }
  double velocity_resolution_mps() const { return velocity_resolution_mps_; }
  double sine_resolution() const { return sine_resolution_; }

 private:
  ErrorCurves curves_;
  double range_resolution_m_ = 0;
  double velocity_resolution_mps_ = 0;
  double sine_resolution_ = 0;  // 0 without an array
  double train_factor_ = 0;     // n_p^2 / (n_p^2 - 1); 0 for a single pulse
  double array_factor_ = 0;     // n_ant^2 / (n_ant^2 - 1); 0 without an array
  double unambiguous_velocity_var_ = 0;
  double beam_var_ = 0;
};

}  // namespace semta::sim
