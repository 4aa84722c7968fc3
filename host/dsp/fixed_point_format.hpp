#pragma once
// The fixed-point chain's number formats and options (the [fixed_point]
// table of the scene, resolved once by engine::fixed_point_config into the
// Plan: the chain reads them from there, never from the scene).
//
// A format (word W, fraction F) holds a signed W-bit integer q worth
// q 2^-F (the power cube and the CFAR sums are unsigned W-bit integers).
// Data values are in units of the ADC full scale: the ADC's code
// -2^(B-1) .. 2^(B-1)-1 is worth -1 .. 1 - 2^(1-B).
#include <array>
#include <cstdint>
#include <string_view>

namespace semta::dsp {

enum class FxpRounding { nearest, truncate };    // nearest: half up; truncate: toward -inf (drop bits)
enum class FxpOverflow { saturate, wrap };       // wrap: two's complement, keep the low W bits
enum class FftScaling { per_stage, block_floating_point };

struct FxpFormat {
  int word = 16;
  int fraction = 15;
};

struct FixedPointConfig {
  int adc_bits = 12;
  double adc_noise_dbfs = -30.0;
  FxpFormat filter, data, twiddle, power, cfar_sum;
  FxpRounding rounding = FxpRounding::nearest;
  FxpOverflow overflow = FxpOverflow::saturate;
  FftScaling scaling = FftScaling::block_floating_point;

  // The mode bits the kernels and the model take: bit 0 truncate, bit 1 wrap.
  int mode_bits() const {
    return (rounding == FxpRounding::truncate ? 1 : 0) | (overflow == FxpOverflow::wrap ? 2 : 0);
  }
};

// Fraction bits of the CFAR scale factor alpha / N (unsigned 32-bit word): at
// 2^-20 the factor (about 0.08 for the default window and Pfa) is held to
// 1e-5 relative, 0.05 dB of threshold at most for factors above 2^-7.
inline constexpr int kCfarScaleFraction = 20;

// Overflow counters, one per stage, in this order (metrics.json names them).
enum class FxpStage : int { adc = 0, range = 1, doppler = 2, power = 3, cfar = 4 };
inline constexpr int kFxpStages = 5;
inline constexpr std::array<std::string_view, kFxpStages> kFxpStageNames = {
    "adc", "range compression", "doppler fft", "power", "cfar sums"};
using SaturationCounts = std::array<std::uint64_t, kFxpStages>;

}  // namespace semta::dsp
