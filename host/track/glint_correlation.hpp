#pragma once
// Range glint of an extended target is not white noise: the frame-to-frame
// correlation of the range error, and what it does to a Kalman filter that
// takes every frame's range as independent.
//
// The centroid range of a target made of many scatterers wanders with the
// phases of their sum (range glint). Those phases change as the aspect
// turns: two scatterers d apart across the line of sight change their
// relative two-way phase by 4 pi d dtheta / lambda, so for scatterers spread
// over a cross-range extent L the return decorrelates over an aspect change
// of lambda / (2 L) (the first zero of the ensemble's characteristic
// function; scene.hpp's res_a uses the same scale). At an aspect rate
// omega = |v_perp| / R the glint is a first-order Gauss-Markov sequence
// with correlation time and frame-to-frame correlation
//   tau = lambda / (2 L omega),   rho = exp(-dt / tau).                       (1)
// On the default scene (L = 10 m, lambda = 3 cm, 30 m/s across 4 km:
// tau = 0.2 s, rho = 0.88 per 25.6 ms frame) the measured range errors of a
// unit have lag-1, 4, 8, 16 correlations 0.87, 0.62, 0.38, 0.15 against
// (1)'s 0.88, 0.60, 0.36, 0.13, while the angle and radial-velocity errors
// are white (|correlation| < 0.15); with dim = 0.5 m the range errors drop
// to 0.6 m and their lag-1 correlation to 0.18.
//
// A filter averaging N frames of such a sequence (variance s_g^2) gets the
// variance of the mean of N samples of an AR(1) sequence,
//   var = s_g^2 / N * g_N(rho),
//   g_N = (1 + rho) / (1 - rho) - 2 rho (1 - rho^N) / (N (1 - rho)^2),         (2)
// (Box, Jenkins and Reinsel, "Time Series Analysis", 4th ed., eq. 2.1.13
// summed), not s_g^2 / N. The filter therefore weighs each frame's glint
// variance by g_N: the white-noise equivalent of a correlated sequence,
// whose spectral density at low frequency it matches (Maybeck,
// "Stochastic Models, Estimation and Control" vol. 1, sec. 4.11: a
// Gauss-Markov noise of correlation time short against the filter's memory
// is white noise of strength 2 s_g^2 tau, g -> 2 tau / dt). g_N runs from
// 1 for a single sample (a new track, whose initial covariance is the
// measurement's) to (1 + rho) / (1 - rho) once N >> tau / dt; it is at most
// N, so a glint that does not decorrelate (omega -> 0, rho -> 1) counts as a
// bias over the track's N frames rather than shrinking with them. Without
// this factor the default scene's unit tracks had a mean state NEES of 13-26
// against 4, all of it along the line of sight (along-range error 1.6 m
// against a filter sigma of 0.57 m).
namespace semta::track {

class GlintCorrelation {
 public:
  // target_extent_m: L (the scene's target.rcs.dim; 0 for a point target,
  // whose range errors are white); wavelength_m: lambda.
  GlintCorrelation(double target_extent_m, double wavelength_m);

  // (1): the correlation of the glint between two frames dt apart at an
  // aspect rate omega (rad/s). 0 when the target has no extent.
  double frame_correlation(double aspect_rate_rad_s, double dt_s) const;
  // (2): the factor g_N by which a filter that has averaged `samples`
  // frames (this one included) must weigh the glint variance of a frame.
  static double white_equivalent_factor(double rho, int samples);

  bool enabled() const { return decorrelation_aspect_rad_ > 0; }

 private:
  double decorrelation_aspect_rad_ = 0;  // lambda / (2 L); 0: no glint model
};

}  // namespace semta::track
