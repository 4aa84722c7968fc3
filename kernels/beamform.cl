/* beamform.cl: sum and difference beams of one CPI with receiver noise,
 * written into the zero-padded channel cube [pulse][channel][n_fft].
 *
 *   y_c[p][n] = w_c^H x[p][n] + |w_c| sigma g_c[p][n]        c = 0 (sum), 1 (difference)
 *
 * x is the noise-free element signal and g_c ~ CN(0, 1) the beam noise drawn
 * directly: element noise n = B g with B unitary and B's first columns
 * w/|w|, d/|d| (host/sim/array.hpp) makes w^H n = |w| g_0 exactly, so the
 * beams have the statistics (and, when the element cube is saved, the very
 * numbers) of beamformed element noise without drawing n_ant numbers per
 * sample. g for sample (p, n) comes from one Philox4x32-10 draw at counter
 * {p * n_s + n, epoch, unit, RECEIVER_NOISE}, key {seed, trial}: (v0, v1)
 * -> g_0, (v2, v3) -> g_1 by Box-Muller (noise.h, the one copy; the scalar
 * element_cube uses the same 16-lane conversion, so its g_0, g_1 are the
 * beams' numbers bit for bit).
 *
 * Variants:
 *   beamform_factorised: x_e = a_e(p) s[p][n] (one synthesis times the
 *     steering vector), so w_c^H x = gain[p][c] s[p][n] with gain computed on
 *     the host.
 *   beamform_elements: x = per-element synthesis [element][pulse][n_s_pad],
 *     weights [channel][element].
 *   element_cube: materialises x + B g per element (only when the cube is saved).
 * noise_scale = sigma / sqrt(2) per real component (sigma^2 = k T0 f_s F).
 * cube_channels = 1 (simulation.difference_beam = "sparse"): the cube holds
 *   the sum beam only and the difference beam goes, unpadded for the FFT, to
 *   difference_beam[difference_offset + p * n_s_pad + n] (sparse_monopulse.cl
 *   evaluates it at the declared cells); cube_channels = channels otherwise.
 * beamform_factorised_slots: the factorised beams of the slots of a slot
 *   table in one launch (dsp/device_chain.hpp; one slot at stride 0 for a
 *   single run), each with its own gains, norms and noise counter; grid
 *   (n_fft / 16, n_p, slots).
 * The beam kernels make 16 samples per work-item (fastmath.h, philox_v16.h);
 * n_fft is a multiple of 16 (host/sim/radar_parameters.cpp). Grid:
 * (n_fft / 16, n_p); samples n_s .. n_fft-1 are the zero padding.
 */
#include "chain_abi.h"
#include "complex16.h"
#include "fastmath.h"
#include "noise.h"
#include "philox_v16.h"

/* Work-items past the last sample write the FFT's zero padding of every
 * channel; returns whether this one did. */
inline bool store_padding(__global real* cube, size_t row, int channels, int n_fft, int n0, int n_s) {
  if (n0 < n_s) return false;
  for (int c = 0; c < channels; ++c) store_complex16(cube + 2 * (row + (size_t)c * n_fft + n0), (realv)(0), (realv)(0));
  return true;
}

/* Samples n0 .. n0 + 15 of pulse p of one slot's CPI (beamform_factorised_slots).
 * difference_beam points at the CPI's place. */
inline void beamform_factorised_item(__global const real* signal, __global const real2* gains, __global real* cube,
                                     int n_s, int n_s_pad, int n_fft, int channels, real noise_scale, real sum_norm,
                                     real diff_norm, uint epoch, uint unit, uint seed, uint trial,
                                     __global real* difference_beam, int cube_channels, int n0, int p) {
  if (n0 >= n_fft) return;
  const size_t row = (size_t)p * (size_t)cube_channels * (size_t)n_fft;
  const realv zero = (realv)(0);
  if (store_padding(cube, row, cube_channels, n_fft, n0, n_s)) return;
  __global real* delta = cube_channels > 1 ? cube + 2 * (row + n_fft + n0)
                                           : difference_beam + 2 * ((size_t)p * n_s_pad + n0);
  const int16 n = n0 + LANE_INDEX;
  const int16 valid = n < n_s;
  realv sr, si;
  load_complex16(signal + 2 * ((size_t)p * n_s_pad + n0), &sr, &si);
  const uint16 index = convert_uint16(p * n_s + n);
  const philox4x32_v16 r = semta_philox_v16(index, (uint16)(epoch), (uint16)(unit),
                                            (uint16)(SEMTA_STREAM_RECEIVER_NOISE), seed, trial);
  realv gx, gy;
  semta_normal_pair_v(r.v0, r.v1, &gx, &gy);
  const real2 g0 = gains[p * channels];
  const real a0 = sum_norm * noise_scale;
  realv yr = g0.x * sr - g0.y * si + a0 * gx;
  realv yi = g0.x * si + g0.y * sr + a0 * gy;
  store_complex16(cube + 2 * (row + n0), select(zero, yr, MASK_OF(valid)), select(zero, yi, MASK_OF(valid)));
  if (channels > 1) {
    semta_normal_pair_v(r.v2, r.v3, &gx, &gy);
    const real2 g1 = gains[p * channels + 1];
    const real a1 = diff_norm * noise_scale;
    yr = g1.x * sr - g1.y * si + a1 * gx;
    yi = g1.x * si + g1.y * sr + a1 * gy;
    store_complex16(delta, select(zero, yr, MASK_OF(valid)), select(zero, yi, MASK_OF(valid)));
  }
}

/* beamform_factorised of every slot in `slots` (chain_abi.h beam_slot; grid
 * z = entry): entry e's gains [pulse][channel] then its (sum_norm,
 * diff_norm) at params + e params_stride (real2 elements), its noise counter
 * in the entry; slot s's signal, cube and difference beams at s times their
 * strides (reals), the CPI's difference beam difference_offset further. */
__kernel void beamform_factorised_slots(__global const real* signal, ulong signal_stride, __global const real2* restrict params,
                                        int params_stride, __global real* cube, ulong cube_stride, int n_s,
                                        int n_s_pad, int n_fft, int n_p, int channels, real noise_scale,
                                        __global real* difference_beam, ulong difference_stride,
                                        uint difference_offset, int cube_channels,
                                        __global const beam_slot* restrict slots) {
  const size_t e = get_global_id(2);
  const beam_slot b = slots[e];
  const size_t s = (size_t)b.slot;
  __global const real2* gains = params + e * (size_t)params_stride;
  const real2 norms = gains[n_p * channels];
  beamform_factorised_item(signal + s * signal_stride, gains, cube + s * cube_stride, n_s, n_s_pad, n_fft, channels,
                           noise_scale, norms.x, norms.y, b.epoch, b.unit, b.seed, b.trial,
                           difference_beam + s * difference_stride + 2 * (size_t)difference_offset, cube_channels,
                           (int)get_global_id(0) * LANES, (int)get_global_id(1));
}

__kernel void beamform_elements(__global const real* signal, __global const real2* weights, __global real* cube,
                                int n_s, int n_s_pad, int n_fft, int n_p, int n_ant, int channels, real noise_scale,
                                real sum_norm, real diff_norm, uint epoch, uint unit, uint seed, uint trial,
                                __global real* difference_beam, uint difference_offset, int cube_channels) {
  const int n0 = (int)get_global_id(0) * LANES;
  const int p = (int)get_global_id(1);
  if (n0 >= n_fft) return;
  const size_t row = (size_t)p * (size_t)cube_channels * (size_t)n_fft;
  const realv zero = (realv)(0);
  if (store_padding(cube, row, cube_channels, n_fft, n0, n_s)) return;
  __global real* delta = cube_channels > 1 ? cube + 2 * (row + n_fft + n0)
                                           : difference_beam + 2 * ((size_t)difference_offset + (size_t)p * n_s_pad + n0);
  const int16 n = n0 + LANE_INDEX;
  const int16 valid = n < n_s;
  realv y0r = zero, y0i = zero, y1r = zero, y1i = zero;
  for (int e = 0; e < n_ant; ++e) {
    realv xr, xi;
    load_complex16(signal + 2 * (((size_t)e * n_p + p) * n_s_pad + n0), &xr, &xi);
    const real2 w0 = weights[e];
    y0r += w0.x * xr + w0.y * xi; /* conj(w) x */
    y0i += w0.x * xi - w0.y * xr;
    if (channels > 1) {
      const real2 w1 = weights[n_ant + e];
      y1r += w1.x * xr + w1.y * xi;
      y1i += w1.x * xi - w1.y * xr;
    }
  }
  const uint16 index = convert_uint16(p * n_s + n);
  const philox4x32_v16 r = semta_philox_v16(index, (uint16)(epoch), (uint16)(unit),
                                            (uint16)(SEMTA_STREAM_RECEIVER_NOISE), seed, trial);
  realv gx, gy;
  semta_normal_pair_v(r.v0, r.v1, &gx, &gy);
  const real a0 = sum_norm * noise_scale;
  store_complex16(cube + 2 * (row + n0), select(zero, y0r + a0 * gx, MASK_OF(valid)),
                  select(zero, y0i + a0 * gy, MASK_OF(valid)));
  if (channels > 1) {
    semta_normal_pair_v(r.v2, r.v3, &gx, &gy);
    const real a1 = diff_norm * noise_scale;
    store_complex16(delta, select(zero, y1r + a1 * gx, MASK_OF(valid)),
                    select(zero, y1i + a1 * gy, MASK_OF(valid)));
  }
}

/* Element cube [element][pulse][n_s] = signal + B g. factorised != 0: the
 * signal is [pulse][n_s_pad] and element_gains [pulse][element] carry a_e
 * times the pattern; else the signal is already per element. basis is
 * column-major n_ant x n_ant. Scalar: it runs only when the cube is saved. */
__kernel void element_cube(__global const real2* signal, __global const real2* element_gains,
                           __global const real2* basis, __global real2* cube, int n_s, int n_s_pad, int n_p,
                           int n_ant, int factorised, real noise_scale, uint epoch, uint unit, uint seed, uint trial) {
  const int n = (int)get_global_id(0);
  const int p = (int)get_global_id(1);
  if (n >= n_s) return;
  const uint index = (uint)(p * n_s + n);
  const philox4x32_ctr_t r = semta_philox(index, epoch, unit, SEMTA_STREAM_RECEIVER_NOISE, seed, trial);
  const real4 g = semta_normal_quad((uint4)(r.v[0], r.v[1], r.v[2], r.v[3]));
  const real2 g0 = g.xy, g1 = g.zw;
  const int extra_draws = (n_ant - 1) / 2; /* g_2 .. g_{n_ant-1}, two per draw */
  for (int e = 0; e < n_ant; ++e) {
    real2 x;
    if (factorised) x = cmul(element_gains[p * n_ant + e], signal[(size_t)p * n_s_pad + n]);
    else x = signal[((size_t)e * n_p + p) * n_s_pad + n];
    real2 noise = cmul(basis[e], g0);
    if (n_ant > 1) noise += cmul(basis[n_ant + e], g1);
    for (int j = 0; j < extra_draws; ++j) {
      const philox4x32_ctr_t q =
          semta_philox(index, epoch, unit, SEMTA_STREAM_ELEMENT_NOISE_BASIS | ((uint)j << 8), seed, trial);
      const int k = 2 + 2 * j;
      const real4 h = semta_normal_quad((uint4)(q.v[0], q.v[1], q.v[2], q.v[3]));
      if (k < n_ant) noise += cmul(basis[k * n_ant + e], h.xy);
      if (k + 1 < n_ant) noise += cmul(basis[(k + 1) * n_ant + e], h.zw);
    }
    cube[((size_t)e * n_p + p) * n_s + n] = x + noise_scale * noise;
  }
}
