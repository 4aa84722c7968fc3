#pragma once
// The validity range of a curve set: what the calibration behind it
// covered. `semta calibrate` writes it in every curve file's header, next to
// the radar lines, as
//   # validity.snr_db = [LO, HI]       effective SNR (dB) where both integrations have a
//                                      detection.csv row and a measured_snr.csv row
//   # validity.range_m = [LO, HI]      true range (m) of the calibration's frames
//   # validity.steering_offset_beamwidths = [LO, HI]   |angle - steer| / beamwidth measured
//   # validity.integrations = ["search M-of-N", "track incoherent"]
// A no-simulation run compares its scene's truth SNR and range with it
// before the first frame (engine/plan_no_simulation.cpp).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace semta::sim {

struct Interval {
  double lo = 0, hi = 0;
  bool contains(const Interval& other) const { return other.lo >= lo && other.hi <= hi; }
};

struct CurveValidity {
  Interval snr_db, range_m, steering_offset_beamwidths;
  std::vector<std::string> integrations;
  // The "# validity.KEY = VALUE" lines.
  std::string header() const;
  // From a curve file's header; nullopt when it has no validity lines (curve
  // sets made before them). Throws InputError naming source and line when a
  // line is malformed.
  static std::optional<CurveValidity> parse(std::string_view text, const std::string& source);
};

// "9.8-15.2" with one decimal: how the messages print an interval.
std::string interval_text(const Interval& i, int decimals = 1);

}  // namespace semta::sim
