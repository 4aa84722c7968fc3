/* fixed_point_power.cl: power cube and monopulse cross term of the integer
 * Doppler output, and their dequantisation for the estimator.
 *
 *   fxp_power: Doppler row dd (fftshifted: d = (dd + n_p - n_p/2) mod n_p, read at the DIF FFT's
 *              bit-reversed position), range bin r, sum S and difference D with row exponents eS, eD:
 *                P = rq_u(|S|^2, 2 Fd - Fp - 2 eS)        unsigned power word
 *                C = rq(Re(D conj(S)), 2 Fd - Fp - eS - eD) signed, same word and fraction
 *              accumulate = 1 adds into the cubes with the same overflow rule (incoherent
 *              integration over a frame's CPIs). Overflows count to stage 3.
 *   fxp_dequantise: power_f = P power_scale (and C), noise_f = S_q 2^-Fs / N[r] * 2^Fp power_scale:
 *              the float chain's units, for clustering and estimation (power_scale in
 *              host/dsp/fixed_point_tables.hpp). Not part of the bit-true path.
 * Grids: fxp_power (n_p): one Doppler row per work-item; fxp_dequantise (n_s, n_p).
 */
#include "precision.h"
#include "fixed_point.h"

#pragma OPENCL EXTENSION cl_khr_fp64 : enable

__kernel void fxp_power(__global const int* cube, __global const int* exponent, __global uint* power,
                        __global int* cross, __global uint* counters, int n_s, int n_p, int log2_np, int channels,
                        int data_fraction, int power_word, int power_fraction, int mode, int accumulate) {
  const int dd = (int)get_global_id(0);
  if (dd >= n_p) return;
  const int d = (dd + n_p - n_p / 2) % n_p;
  const size_t bd = (size_t)fxp_bit_reverse(d, log2_np);
  __global const int* s_row = cube + 2 * bd * (size_t)channels * (size_t)n_s;
  __global const int* d_row = s_row + 2 * (size_t)n_s;
  __global uint* p_row = power + (size_t)dd * (size_t)n_s;
  __global int* c_row = cross + (size_t)dd * (size_t)n_s;
  const int base = 2 * data_fraction - power_fraction;
  uint ovf = 0;
  /* One Doppler row per work-item: the loop over range bins has no atomics, so the compiler
   * may vectorise it; the count goes out once. */
  for (int r = 0; r < n_s; ++r) {
    const long sr = s_row[2 * r], si = s_row[2 * r + 1];
    const int es = exponent[r];
    const ulong p2 = as_ulong(sr * sr) + as_ulong(si * si);
    ulong p = fxp_requant_u(p2, base - 2 * es, power_word, mode, &ovf);
    if (accumulate) p = fxp_requant_u(p + (ulong)p_row[r], 0, power_word, mode, &ovf);
    p_row[r] = (uint)p;
    if (channels > 1) {
      const long dr = d_row[2 * r], di = d_row[2 * r + 1];
      const long x = as_long(as_ulong(dr * sr) + as_ulong(di * si));
      long v = fxp_requant(x, base - es - exponent[n_s + r], power_word, mode, &ovf);
      if (accumulate) v = fxp_requant(v + (long)c_row[r], 0, power_word, mode, &ovf);
      c_row[r] = (int)v;
    }
  }
  fxp_count(counters, 3, ovf);
}

__kernel void fxp_dequantise(__global const uint* power, __global const int* cross, __global real* power_f,
                             __global real* cross_f, int n_s, int n_p, int channels, double power_scale) {
  const int r = (int)get_global_id(0), d = (int)get_global_id(1);
  if (r >= n_s || d >= n_p) return;
  const size_t i = (size_t)d * (size_t)n_s + (size_t)r;
  power_f[i] = (real)((double)power[i] * power_scale);
  if (channels > 1) cross_f[i] = (real)((double)cross[i] * power_scale);
}
