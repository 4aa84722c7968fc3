#pragma once
// Philox4x32-10 (Salmon et al., "Parallel random numbers: as easy as 1, 2, 3",
// SC'11) from Random123, the generator used on the host and in every kernel.
//
// Keys and counters (docs/ARCHITECTURE.md, "Numerics and determinism"):
//   key     = {seed, trial}
//   counter = {index, epoch, unit, stream}
// where `index` enumerates draws within one epoch (e.g. a sample pair of a
// CPI), `epoch` is the CPI (or frame) number within the unit and `stream`
// separates independent uses. The numbers therefore depend only on (seed,
// trial, unit, epoch, stream, index): never on thread count, batch size,
// shard split or device.
#include <Random123/philox.h>

#include "rng_streams.h"  // kernels/: the stream ids the kernels use too

#include <array>
#include <cmath>
#include <cstdint>

namespace semta {

// kernels/rng_streams.h says what each stream is for.
enum class RngStream : std::uint32_t {
  kReceiverNoise = SEMTA_STREAM_RECEIVER_NOISE,
  kTimingJitter = SEMTA_STREAM_TIMING_JITTER,
  kScattererLayout = SEMTA_STREAM_SCATTERER_LAYOUT,
  kElementNoiseBasis = SEMTA_STREAM_ELEMENT_NOISE_BASIS,
  kDetectionDraws = SEMTA_STREAM_DETECTION_DRAWS,
};

using PhiloxBlock = std::array<std::uint32_t, 4>;

struct PhiloxKey {
  std::uint32_t seed = 0;
  std::uint32_t trial = 0;
};

inline PhiloxBlock philox4x32_10(const PhiloxBlock& counter, const std::array<std::uint32_t, 2>& key) {
  r123::Philox4x32 rng;
  r123::Philox4x32::ctr_type c = {{counter[0], counter[1], counter[2], counter[3]}};
  r123::Philox4x32::key_type k = {{key[0], key[1]}};
  auto r = rng(c, k);
  return {r[0], r[1], r[2], r[3]};
}

inline PhiloxBlock philox_draw(PhiloxKey key, std::uint32_t index, std::uint32_t epoch, std::uint32_t unit,
                               RngStream stream) {
  return philox4x32_10({index, epoch, unit, static_cast<std::uint32_t>(stream)}, {key.seed, key.trial});
}

// Uniform in (0, 1), never 0 or 1 (safe for log): the top 24 bits plus half
// an ulp. Same formula as semta_u01_v() in kernels/noise.h.
inline double uniform_open01(std::uint32_t x) { return (static_cast<double>(x >> 8) + 0.5) * (1.0 / 16777216.0); }

// Box-Muller: two independent N(0,1) from two uniforms. Same formula as
// semta_normal_pair_v() in kernels/noise.h, evaluated in double: the
// reference that tests/kernels/philox_test.cpp checks the kernels' copy against.
inline std::array<double, 2> normal_pair(std::uint32_t a, std::uint32_t b) {
  const double r = std::sqrt(-2.0 * std::log(uniform_open01(a)));
  const double t = 6.283185307179586 * uniform_open01(b);
  return {r * std::cos(t), r * std::sin(t)};
}

}  // namespace semta
