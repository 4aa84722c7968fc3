#pragma once
// Physical constants (SI) and unit conversions used at the config/output
// boundary. Inside semta everything is SI: metres, seconds, hertz, watts,
// radians; dB and degrees appear only in scene files and outputs.
#include <cmath>
#include <numbers>

namespace semta {

inline constexpr double kSpeedOfLight = 299'792'458.0;  // m/s
inline constexpr double kBoltzmann = 1.380649e-23;      // J/K
inline constexpr double kReferenceTemperature = 290.0;  // K, IEEE standard noise temperature T0
inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

inline double db_to_power(double db) { return std::pow(10.0, db / 10.0); }
inline double power_to_db(double p) { return 10.0 * std::log10(p); }
inline constexpr double deg_to_rad(double deg) { return deg * (std::numbers::pi / 180.0); }
inline constexpr double rad_to_deg(double rad) { return rad * (180.0 / std::numbers::pi); }

// Fractional part in [0, 1): used to reduce carrier phases f_c * tau in double
// before they reach fp32 kernels (docs/ARCHITECTURE.md, "Numerics and determinism").
inline double frac(double x) { return x - std::floor(x); }

// Wrap an angle to [-pi, pi).
inline double wrap_pi(double a) {
  a = std::fmod(a + kPi, kTwoPi);
  if (a < 0) a += kTwoPi;
  return a - kPi;
}

}  // namespace semta
