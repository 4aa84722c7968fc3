/* fixed_point_fft.cl: radix-2 integer FFTs of the fixed-point chain, one row
 * (one transform) per work-item, in place.
 *
 *   fxp_fft_dif : forward X[k] = sum_n x[n] W^kn, W = exp(-j 2 pi / N), natural order in,
 *                 bit-reversed out (decimation in frequency, Gentleman & Sande 1966):
 *                 top = rq(a + b, s), bot = rq(rq(a - b, s) W^(j 2^st), Ft)
 *   fxp_ifft_dit: inverse, unnormalised, bit-reversed in, natural out (decimation in time):
 *                 t = rq(b conj(W)^(j N/2^(st+1)), Ft), top = rq(a + t, s), bot = rq(a - t, s)
 * rq is fixed_point.h's requantisation into the data word (overflows count
 * to stage `stage` of the counters). The stage shift s is 1 at every stage
 * (block_fp = 0, per-stage scaling, X 2^-log2N) or, block floating point,
 * 1 when the row's largest |component| before the stage is >= 2^(W-3); the
 * number of stages that scaled is the row's exponent, added to exponent[row]
 * (accumulate = 1) or written.
 * Row addressing: element i of row `row` is complex number
 *   (row / inner) * outer_stride + (row % inner) * inner_stride + i * stride
 * (range rows: inner = rows, inner_stride = N, stride = 1; Doppler rows over
 * pulses: inner = n_s, inner_stride = 1, outer_stride = n_s, stride = channels n_s).
 * The FFT of the power-of-two range and Doppler lengths only; twiddles
 * [N/2][re, im] in the twiddle format. Grid: rows.
 */
#include "fixed_point.h"

typedef struct {
  __global int* data;
  size_t base, stride;
} fxp_row;

inline long2 row_get(fxp_row r, int i) {
  const __global int* p = r.data + 2 * (r.base + (size_t)i * r.stride);
  return (long2)(p[0], p[1]);
}

inline void row_set(fxp_row r, int i, long2 v) {
  __global int* p = r.data + 2 * (r.base + (size_t)i * r.stride);
  p[0] = (int)v.x;
  p[1] = (int)v.y;
}

inline long abs_max(long2 v) { return max(v.x < 0 ? -v.x : v.x, v.y < 0 ? -v.y : v.y); }

/* The row's largest |component| before the first stage; later stages take
 * it from the previous stage's outputs as they are written (the same number
 * the model's scan before each stage finds). */
inline long row_max(fxp_row r, int n) {
  long m = 0;
  for (int i = 0; i < n; ++i) m = max(m, abs_max(row_get(r, i)));
  return m;
}

inline fxp_row make_row(__global int* data, int row, int inner, long inner_stride, long outer_stride, long stride) {
  fxp_row r;
  r.data = data;
  r.base = (size_t)(row / inner) * (size_t)outer_stride + (size_t)(row % inner) * (size_t)inner_stride;
  r.stride = (size_t)stride;
  return r;
}

__kernel void fxp_fft_dif(__global int* data, __global const int* twiddle, __global int* exponent,
                          __global uint* counters, int rows, int log2n, int inner, long inner_stride,
                          long outer_stride, long stride, int word, int twiddle_fraction, int mode, int block_fp,
                          int accumulate, int stage) {
  const int row = (int)get_global_id(0);
  if (row >= rows) return;
  const fxp_row r = make_row(data, row, inner, inner_stride, outer_stride, stride);
  const int n = 1 << log2n;
  uint ovf = 0;
  int e = 0;
  const long quarter = word >= 3 ? (1L << (word - 3)) : 1L;
  long m = block_fp ? row_max(r, n) : 0;
  for (int st = 0; st < log2n; ++st) {
    const int span = n >> (st + 1), tstep = 1 << st;
    const int s = block_fp ? (m >= quarter ? 1 : 0) : 1;
    long next = 0;
    e += s;
    for (int g = 0; g < n; g += 2 * span)
      for (int j = 0; j < span; ++j) {
        const long2 a = row_get(r, g + j), b = row_get(r, g + j + span);
        const long2 w = (long2)(twiddle[2 * j * tstep], twiddle[2 * j * tstep + 1]);
        const long2 top = (long2)(fxp_requant(a.x + b.x, s, word, mode, &ovf), fxp_requant(a.y + b.y, s, word, mode, &ovf));
        const long2 d = (long2)(fxp_requant(a.x - b.x, s, word, mode, &ovf), fxp_requant(a.y - b.y, s, word, mode, &ovf));
        const long2 p = fxp_cmul(d, w);
        const long2 bot = (long2)(fxp_requant(p.x, twiddle_fraction, word, mode, &ovf),
                                  fxp_requant(p.y, twiddle_fraction, word, mode, &ovf));
        row_set(r, g + j, top);
        row_set(r, g + j + span, bot);
        next = max(next, max(abs_max(top), abs_max(bot)));
      }
    m = next;
  }
  exponent[row] = accumulate ? exponent[row] + e : e;
  fxp_count(counters, stage, ovf);
}

__kernel void fxp_ifft_dit(__global int* data, __global const int* twiddle, __global int* exponent,
                           __global uint* counters, int rows, int log2n, int inner, long inner_stride,
                           long outer_stride, long stride, int word, int twiddle_fraction, int mode, int block_fp,
                           int accumulate, int stage) {
  const int row = (int)get_global_id(0);
  if (row >= rows) return;
  const fxp_row r = make_row(data, row, inner, inner_stride, outer_stride, stride);
  const int n = 1 << log2n;
  uint ovf = 0;
  int e = 0;
  const long quarter = word >= 3 ? (1L << (word - 3)) : 1L;
  long m = block_fp ? row_max(r, n) : 0;
  for (int st = 0; st < log2n; ++st) {
    const int span = 1 << st, tstep = n >> (st + 1);
    const int s = block_fp ? (m >= quarter ? 1 : 0) : 1;
    long next = 0;
    e += s;
    for (int g = 0; g < n; g += 2 * span)
      for (int j = 0; j < span; ++j) {
        const long2 a = row_get(r, g + j), b = row_get(r, g + j + span);
        const long2 w = (long2)(twiddle[2 * j * tstep], -(long)twiddle[2 * j * tstep + 1]);
        const long2 p = fxp_cmul(b, w);
        const long2 u = (long2)(fxp_requant(p.x, twiddle_fraction, word, mode, &ovf),
                                fxp_requant(p.y, twiddle_fraction, word, mode, &ovf));
        const long2 top = (long2)(fxp_requant(a.x + u.x, s, word, mode, &ovf), fxp_requant(a.y + u.y, s, word, mode, &ovf));
        const long2 bot = (long2)(fxp_requant(a.x - u.x, s, word, mode, &ovf), fxp_requant(a.y - u.y, s, word, mode, &ovf));
        row_set(r, g + j, top);
        row_set(r, g + j + span, bot);
        next = max(next, max(abs_max(top), abs_max(bot)));
      }
    m = next;
  }
  exponent[row] = accumulate ? exponent[row] + e : e;
  fxp_count(counters, stage, ovf);
}
