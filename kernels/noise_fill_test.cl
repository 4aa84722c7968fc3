/* noise_fill_test.cl (benchmarks only, bench/noise_bench.cpp): plain fills
 * of the beamformer's channel cube [pulse][channel][n_fft] with complex
 * normals, the baselines the receiver-noise stage (beamform.cl) is measured
 * against on the same device, buffer and grid. No signal is read and no gain
 * applied: what is left is the generator and the stores.
 *
 *   noise_fill_v16: grid (n_fft / 16, n_p), 16 samples per work-item, one
 *     Philox4x32-10 draw per sample (philox_v16.h) -> two complex normals
 *     by Box-Muller through noise.h: the beamformer's numbers for its two
 *     channels, without the beams. Samples n_s .. n_fft - 1 are written as
 *     zeros (the FFT padding), as the beamformer does.
 *   noise_fill_scalar: grid (n_s, n_p), one sample per work-item, Random123's
 *     philox4x32 and the built-in log, sqrt and sincos (Box & Muller 1958):
 *     the textbook fill, not vectorised by hand. Writes samples < n_s only.
 */
#include "complex16.h"
#include "noise.h"
#include "philox_v16.h"

__kernel void noise_fill_v16(__global real* cube, int n_s, int n_fft, int channels, real scale, uint epoch, uint unit,
                             uint seed, uint trial) {
  const int n0 = (int)get_global_id(0) * LANES;
  const int p = (int)get_global_id(1);
  if (n0 >= n_fft) return;
  const size_t row = (size_t)p * (size_t)channels * (size_t)n_fft;
  const realv zero = (realv)(0);
  if (n0 >= n_s) {
    for (int c = 0; c < channels; ++c) store_complex16(cube + 2 * (row + (size_t)c * n_fft + n0), zero, zero);
    return;
  }
  const int16 valid = (n0 + LANE_INDEX) < n_s;
  const uint16 index = convert_uint16(p * n_s + n0 + LANE_INDEX);
  const philox4x32_v16 r = semta_philox_v16(index, (uint16)(epoch), (uint16)(unit),
                                            (uint16)(SEMTA_STREAM_RECEIVER_NOISE), seed, trial);
  realv gx, gy;
  semta_normal_pair_v(r.v0, r.v1, &gx, &gy);
  store_complex16(cube + 2 * (row + n0), select(zero, scale * gx, MASK_OF(valid)),
                  select(zero, scale * gy, MASK_OF(valid)));
  if (channels > 1) {
    semta_normal_pair_v(r.v2, r.v3, &gx, &gy);
    store_complex16(cube + 2 * (row + n_fft + n0), select(zero, scale * gx, MASK_OF(valid)),
                    select(zero, scale * gy, MASK_OF(valid)));
  }
}

__kernel void noise_fill_scalar(__global real2* cube, int n_s, int n_fft, int channels, real scale, uint epoch,
                                uint unit, uint seed, uint trial) {
  const int n = (int)get_global_id(0);
  const int p = (int)get_global_id(1);
  if (n >= n_s) return;
  const philox4x32_ctr_t w = semta_philox((uint)(p * n_s + n), epoch, unit, SEMTA_STREAM_RECEIVER_NOISE, seed, trial);
  const size_t row = (size_t)p * (size_t)channels * (size_t)n_fft;
  for (int c = 0; c < channels && c < 2; ++c) {
    const real ua = ((real)(w.v[2 * c] >> 8) + (real)0.5) * (real)(1.0 / 16777216.0);
    const real ub = ((real)(w.v[2 * c + 1] >> 8) + (real)0.5) * (real)(1.0 / 16777216.0);
    const real radius = sqrt((real)(-2) * log(ua));
    real co;
    const real si = sincos((real)(6.283185307179586) * ub, &co);
    cube[row + (size_t)c * n_fft + n] = (real2)(scale * radius * co, scale * radius * si);
  }
}
