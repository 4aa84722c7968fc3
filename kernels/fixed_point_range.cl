/* fixed_point_range.cl: the step of integer range compression after
 * fixed_point_fft.cl's fxp_range_compress (forward DIF FFT, the filter
 * multiply Y[k] = rq(X[k] Hn[k], Fh) in bit-reversed order with Hn =
 * conj(FFT(w_r h)) / max|.| in the filter format, inverse DIT FFT).
 *
 *   fxp_range_output   : z[m] = rq(Z[m], log2N - e) = the linear correlation
 *                        sum_n x[n + m] conj(w_r h)[n] / max|H| in the data format (Z carries
 *                        2^-e from the scaled FFT stages and the inverse's factor N), m < n_s;
 *                        then d = rq(z w_d[p], Ft) with the Doppler window (twiddle format)
 *                        into the Doppler input [pulse][channel][n_s]
 * Overflows of z count to stage 1 (range), of d to stage 2 (doppler).
 * Grid: (n_s, rows); rows = n_p * channels.
 */
#include "fixed_point.h"

__kernel void fxp_range_output(__global const int* cube, __global const int* exponent, __global const int* window,
                               __global int* out, __global uint* counters, int n, int log2n, int n_s, int rows,
                               int channels, int word, int twiddle_fraction, int mode) {
  const int m = (int)get_global_id(0), row = (int)get_global_id(1);
  if (m >= n_s || row >= rows) return;
  const int shift = log2n - exponent[row];
  const long w = window[row / channels];
  uint ovf_r = 0, ovf_d = 0;
  for (int part = 0; part < 2; ++part) {
    const long z = fxp_requant(cube[2 * ((size_t)row * n + m) + part], shift, word, mode, &ovf_r);
    out[2 * ((size_t)row * n_s + m) + part] = (int)fxp_requant(z * w, twiddle_fraction, word, mode, &ovf_d);
  }
  fxp_count(counters, 1, ovf_r);
  fxp_count(counters, 2, ovf_d);
}
