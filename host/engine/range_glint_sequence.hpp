#pragma once
// The range glint of no-simulation mode: the frame-correlated part of a
// unit's range error, drawn as the first-order Gauss-Markov sequence the
// tracker models (track/glint_correlation.hpp, eq. 1),
//   g_0 ~ N(0, s_g^2),   g_k = rho_k g_{k-1} + sqrt(1 - rho_k^2) s_g n_k,
//   rho_k = exp(-dt_k / tau_k),   tau_k = lambda / (2 L omega_k),
// stationary with variance s_g^2 (the measured curves' SNR-independent
// floor, VarianceModel::range_glint_var: what the waveform chain's centroid
// estimator sets as range_glint_var_m2) and omega_k the true aspect rate
// |v_perp| / R of the frame. It advances at every frame, detected or not:
// the scatterers' phases turn with the aspect whether the frame detects or
// not. Drawn white, the glint averaged out over a track's frames and in the
// fusion of three units (the fused RMSE came out half the waveform run's,
// its NEES 17 against 4).
//
// The innovation n_k comes from Philox (seed, trial) at counter
// (DetectionSimulator::kRangeGlintBlock, frame, unit, kDetectionDraws), so a
// trial replays alone, like every other draw of the detection simulator.
#include "core/philox.hpp"
#include "sim/geometry.hpp"
#include "sim/trajectory.hpp"
#include "track/glint_correlation.hpp"

namespace semta::engine {

class RangeGlintSequence {
 public:
  // glint_var_m2: s_g^2; target_extent_m: L (0: no extent, white glint);
  // wavelength_m: lambda.
  // target: the target's index in the scene (its innovations' block is kRangeGlintBlock + target).
  RangeGlintSequence(const sim::RadarUnit& unit, const sim::Trajectory& trajectory, double glint_var_m2,
                     double target_extent_m, double wavelength_m, PhiloxKey key, int target = 0);

  // The glint (m) of `frame` at `time_s` (frames in increasing time).
  double next(int frame, double time_s);

  // omega = |v_perp| / R of the target seen from the unit at `time_s`.
  double aspect_rate_rad_s(double time_s) const;

 private:
  const sim::RadarUnit& unit_;
  const sim::Trajectory& trajectory_;
  double sigma_m_;
  track::GlintCorrelation correlation_;
  PhiloxKey key_;
  std::uint32_t block_;
  bool started_ = false;
  double last_time_s_ = 0;
  double glint_m_ = 0;
};

}  // namespace semta::engine
