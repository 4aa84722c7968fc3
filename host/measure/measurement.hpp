#pragma once
// A measurement: one cluster of detected cells turned into coordinates, with
// the error variances the tracker uses. The columns of detections.csv.
namespace semta::measure {

struct Measurement {
  int unit = 0;
  int frame = 0;
  double time_s = 0;
  double range_m = 0;
  double radial_velocity_mps = 0;  // range rate, positive receding
  double angle_rad = 0;            // cone angle from the unit's broadside, positive toward the array axis
  bool angle_valid = true;         // false when the sum channel was at the noise floor (no monopulse)
  double power_db = 0;             // peak sum-channel power of the cluster, dB (10 log10 of W-scale power)
  double snr_db = 0;               // peak power over the local noise estimate, dB
  int cells = 0;                   // detected cells in the cluster
  // Error variances from the measurement-error curves (CalculateVariance).
  double range_var_m2 = 0;
  // The part of range_var_m2 that does not depend on SNR: at the table's top
  // the measured curves are the target's range glint, correlated from frame
  // to frame (track/glint_correlation.hpp); the rest is white receiver noise.
  double range_glint_var_m2 = 0;
  double radial_velocity_var = 0;  // (m/s)^2
  double angle_var_rad2 = 0;
};

}  // namespace semta::measure
