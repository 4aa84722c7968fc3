/* fixed_point_fft.cl: the radix-2 integer FFTs of the fixed-point chain, in
 * place, bit for bit host/dsp/reference/fixed_point_reference.cpp's:
 *
 *   forward DIF: X[k] = sum_n x[n] W^kn, W = exp(-j 2 pi / N), natural order in, bit-reversed out
 *                (decimation in frequency, Gentleman & Sande 1966):
 *                top = rq(a + b, s), bot = rq(rq(a - b, s) W^(j N/2span), Ft)
 *   inverse DIT: unnormalised, conjugate twiddles, bit-reversed in, natural out (decimation in time):
 *                t = rq(b conj(W)^(j N/2span), Ft), top = rq(a + t, s), bot = rq(a - t, s)
 * for the butterflies (a, b) = (x[g + j], x[g + j + span]) of each stage; DIF
 * spans N/2 .. 1, DIT 1 .. N/2. rq is fixed_point.h's requantisation into the
 * data word, overflows counted to stage `stage`. The stage shift s is 1 at
 * every stage (block_fp = 0, per-stage scaling, X 2^-log2N) or, block
 * floating point, 1 when the row's largest |component| before the stage is
 * >= 2^(W-3); the number of stages that scaled is the row's exponent.
 *
 * fxp_range_compress: one range row per work-item, the whole compression in
 *   one pass over a row that stays in cache: DIF FFT, Y[k] = rq(X[k] Hn[k], Fh)
 *   (Hn in bit-reversed order, filter format), DIT inverse;
 *   exponent[row] = both FFTs' exponents; then the range output z[m] = rq(Z[m], log2N - e) and the
 *   Doppler input rq(z w_d[p], Ft), m < n_s (Z carries 2^-e from the scaled stages and the
 *   inverse's factor N, so z is the linear correlation sum_n x[n + m] conj(w_r h)[n] / max|H|;
 *   overflows of z count to stage 1, range, of the windowed value to stage 2, Doppler) into
 *   out [row][n_s] = the Doppler input [pulse][channel][n_s].
 *   The row is worked on as two planes (re | im) in scratch [row][2][N]; the filter is planar too.
 *   Eight butterflies at a time (long8
 *   lanes, fixed_point_vec.h): spans >= 8 take 8 consecutive j; spans 4, 2, 1
 *   take a block of 16 values apart into its 8 (a, b) pairs and back. Twiddles
 *   by span (stage_tw): re at [span - 1 + j], im at [N - 1 + span - 1 + j] =
 *   W^(j N/2span), j < span, so each stage reads them consecutively.
 *   Rows: cube [row][N], row = pulse * channels + channel. Grid: rows. N >= 16.
 * fxp_doppler_fft: the DIF FFT along pulses, eight neighbouring range bins of
 *   one channel per work-item, one bin per lane (each lane its own block
 *   floating-point shift and exponent); bin m of channel c, pulse p at
 *   (p channels + c) n_s + m; exponent[c n_s + m]. The last bins of a
 *   channel (n_s not a multiple of 8) run one by one. Twiddles [N/2][re, im].
 *   Grid: channels * ceil(n_s / 8).
 */
#include "fixed_point_vec.h"

FXP_INLINE long abs_max(long2 v) { return max(v.x < 0 ? -v.x : v.x, v.y < 0 ? -v.y : v.y); }

/* One row with a stride, one butterfly at a time: the Doppler FFT's last bins. */
FXP_INLINE int fxp_dif_row(__global int* data, size_t base, size_t stride, int log2n, __global const int* twiddle,
                           uint* ovf) {
  const int word = FXP_WORD, twiddle_fraction = FXP_TWIDDLE_FRACTION, mode = FXP_MODE, block_fp = FXP_BLOCK_FP;
#define AT(i) (data + 2 * (base + (size_t)(i) * stride))
  const int n = 1 << log2n;
  const long quarter = (long)FXP_QUARTER;
  long m = 0;
  for (int i = 0; block_fp && i < n; ++i) m = max(m, abs_max((long2)(AT(i)[0], AT(i)[1])));
  int e = 0;
  for (int st = 0; st < log2n; ++st) {
    const int span = n >> (st + 1), tstep = 1 << st;
    const int s = block_fp ? (m >= quarter ? 1 : 0) : 1;
    long next = 0;
    e += s;
    for (int g = 0; g < n; g += 2 * span)
      for (int j = 0; j < span; ++j) {
        __global int* pa = AT(g + j);
        __global int* pb = AT(g + j + span);
        const long2 a = (long2)(pa[0], pa[1]), b = (long2)(pb[0], pb[1]);
        const long2 w = (long2)(twiddle[2 * j * tstep], twiddle[2 * j * tstep + 1]);
        const long2 top = (long2)(fxp_requant(a.x + b.x, s, word, mode, ovf), fxp_requant(a.y + b.y, s, word, mode, ovf));
        const long2 d = (long2)(fxp_requant(a.x - b.x, s, word, mode, ovf), fxp_requant(a.y - b.y, s, word, mode, ovf));
        const long2 p = fxp_cmul(d, w);
        const long2 bot = (long2)(fxp_requant(p.x, twiddle_fraction, word, mode, ovf),
                                  fxp_requant(p.y, twiddle_fraction, word, mode, ovf));
        pa[0] = (int)top.x;
        pa[1] = (int)top.y;
        pb[0] = (int)bot.x;
        pb[1] = (int)bot.y;
        next = max(next, max(abs_max(top), abs_max(bot)));
      }
    m = next;
  }
#undef AT
  return e;
}

/* One DIF butterfly on 8 lanes; s per lane in {0, 1}. */
FXP_INLINE void fxp_dif8(fxv* ar, fxv* ai, fxv* br, fxv* bi, fxv wr, fxv wi, fxv s, fxv* ovf) {
  const fxv tr = fxp_sum01(*ar + *br, s), ti = fxp_sum01(*ai + *bi, s);
  const fxv dr = fxp_diff01(*ar - *br, s, ovf), di = fxp_diff01(*ai - *bi, s, ovf);
  fxv pr, pi;
  fxp_cmul8(dr, di, wr, wi, &pr, &pi);
  *ar = tr;
  *ai = ti;
  *br = fxp_rq8(pr, FXP_TWIDDLE_FRACTION, ovf);
  *bi = fxp_rq8(pi, FXP_TWIDDLE_FRACTION, ovf);
}

/* One DIT butterfly on 8 lanes (w already conjugated). */
FXP_INLINE void fxp_dit8(fxv* ar, fxv* ai, fxv* br, fxv* bi, fxv wr, fxv wi, fxv s, fxv* ovf) {
  fxv pr, pi;
  fxp_cmul8(*br, *bi, wr, wi, &pr, &pi);
  const fxv ur = fxp_rq8(pr, FXP_TWIDDLE_FRACTION, ovf), ui = fxp_rq8(pi, FXP_TWIDDLE_FRACTION, ovf);
  const fxv a_r = *ar, a_i = *ai;
  *ar = fxp_sum01(a_r + ur, s);
  *ai = fxp_sum01(a_i + ui, s);
  *br = fxp_diff01(a_r - ur, s, ovf);
  *bi = fxp_diff01(a_i - ui, s, ovf);
}

/* A block of 16 values x[0..15] as the 8 butterflies (a, b) of span 4, 2 or
 * 1: lane l holds the l-th index i with (i & span) == 0 as a, i + span as b. */
FXP_INLINE int8 fxp_take_a(int16 v, int span) {
  return span == 4 ? (int8)(v.s0123, v.s89ab) : span == 2 ? (int8)(v.s01, v.s45, v.s89, v.scd) : v.even;
}
FXP_INLINE int8 fxp_take_b(int16 v, int span) {
  return span == 4 ? (int8)(v.s4567, v.scdef) : span == 2 ? (int8)(v.s23, v.s67, v.sab, v.sef) : v.odd;
}
FXP_INLINE int16 fxp_put_ab(int8 a, int8 b, int span) {
  return span == 4   ? (int16)(a.s0123, b.s0123, a.s4567, b.s4567)
         : span == 2 ? (int16)(a.s01, b.s01, a.s23, b.s23, a.s45, b.s45, a.s67, b.s67)
                     : (int16)(a.s0, b.s0, a.s1, b.s1, a.s2, b.s2, a.s3, b.s3, a.s4, b.s4, a.s5, b.s5, a.s6, b.s6,
                               a.s7, b.s7);
}

/* The twiddles of a span < 8 stage on the lanes: lane l has j = l % span. */
FXP_INLINE void fxp_small_twiddles(__global const int* twr, __global const int* twi, int span, bool conjugate, fxv* wr,
                               fxv* wi) {
  const int8 j = (int8)(0, 1, 2, 3, 4, 5, 6, 7) & (span - 1);
  const int o = span - 1;
  *wr = (fxv)(twr[o + j.s0], twr[o + j.s1], twr[o + j.s2], twr[o + j.s3], twr[o + j.s4], twr[o + j.s5],
                twr[o + j.s6], twr[o + j.s7]);
  *wi = (fxv)(twi[o + j.s0], twi[o + j.s1], twi[o + j.s2], twi[o + j.s3], twi[o + j.s4], twi[o + j.s5],
                twi[o + j.s6], twi[o + j.s7]);
  if (conjugate) *wi = -*wi;
}

/* The range row while it is worked on: planes xr = re, xi = im (n values each) in the
 * scratch, so the lanes load and store without de-interleaving. */
FXP_INLINE void fxp_load8p(const __global int* xr, const __global int* xi, int i, fxv* re, fxv* im) {
  *re = fxp_conv(vload8(0, xr + i));
  *im = fxp_conv(vload8(0, xi + i));
}

FXP_INLINE void fxp_store8p(__global int* xr, __global int* xi, int i, fxv re, fxv im) {
  vstore8(convert_int8(re), 0, xr + i);
  vstore8(convert_int8(im), 0, xi + i);
}

/* One stage of span < 8 over the row, n / 16 blocks; span is a literal at each call so the
 * shuffles fold. Returns the largest |component| the stage wrote. */
FXP_INLINE ulong fxp_small_stage(__global int* xr, __global int* xi, int n, int span, bool dit,
                                 __global const int* twr, __global const int* twi, fxv s, fxv* ovf) {
  fxv wr, wi;
  fxp_small_twiddles(twr, twi, span, dit, &wr, &wi);
  fxv vmax = 0, vmin = 0;
  for (int g = 0; g < n; g += 16) {
    const int16 re = vload16(0, xr + g), im = vload16(0, xi + g);
    fxv ar = fxp_conv(fxp_take_a(re, span)), ai = fxp_conv(fxp_take_a(im, span));
    fxv br = fxp_conv(fxp_take_b(re, span)), bi = fxp_conv(fxp_take_b(im, span));
    if (dit) fxp_dit8(&ar, &ai, &br, &bi, wr, wi, s, ovf);
    else fxp_dif8(&ar, &ai, &br, &bi, wr, wi, s, ovf);
    FXP_TRACK(vmax, vmin, ar, ai, br, bi);
    vstore16(fxp_put_ab(convert_int8(ar), convert_int8(br), span), 0, xr + g);
    vstore16(fxp_put_ab(convert_int8(ai), convert_int8(bi), span), 0, xi + g);
  }
  return fxp_magnitude(vmax, vmin);
}

/* One stage of span >= 8, 8 consecutive j at a time. */
FXP_INLINE ulong fxp_wide_stage(__global int* xr, __global int* xi, int n, int span, bool dit,
                                __global const int* twr, __global const int* twi, fxv s, fxv* ovf) {
  fxv vmax = 0, vmin = 0;
  for (int g = 0; g < n; g += 2 * span)
    for (int j = 0; j < span; j += 8) {
      fxv ar, ai, br, bi;
      const int a = g + j, b = g + j + span;
      fxp_load8p(xr, xi, a, &ar, &ai);
      fxp_load8p(xr, xi, b, &br, &bi);
      const fxv wr = fxp_conv(vload8(0, twr + span - 1 + j));
      const fxv wi = fxp_conv(vload8(0, twi + span - 1 + j));
      if (dit) fxp_dit8(&ar, &ai, &br, &bi, wr, -wi, s, ovf);
      else fxp_dif8(&ar, &ai, &br, &bi, wr, wi, s, ovf);
      FXP_TRACK(vmax, vmin, ar, ai, br, bi);
      fxp_store8p(xr, xi, a, ar, ai);
      fxp_store8p(xr, xi, b, br, bi);
    }
  return fxp_magnitude(vmax, vmin);
}

FXP_INLINE ulong fxp_stage(__global int* xr, __global int* xi, int n, int span, bool dit, __global const int* twr,
                           __global const int* twi, fxv s, fxv* ovf) {
  if (span >= 8) return fxp_wide_stage(xr, xi, n, span, dit, twr, twi, s, ovf);
  if (span == 4) return fxp_small_stage(xr, xi, n, 4, dit, twr, twi, s, ovf);
  if (span == 2) return fxp_small_stage(xr, xi, n, 2, dit, twr, twi, s, ovf);
  return fxp_small_stage(xr, xi, n, 1, dit, twr, twi, s, ovf);
}

/* The shift of the next stage from the largest |component| m before it. */
FXP_INLINE fxv fxp_stage_shift(ulong m) { return (fxv)(FXP_BLOCK_FP ? (m >= FXP_QUARTER) : 1); }

__kernel void fxp_range_compress(__global int* cube, __global int* scratch, __global const int* stage_tw,
                                 __global const int* filter, __global const int* window, __global int* out,
                                 __global int* exponent, __global uint* counters, int rows, int log2n, int n_s,
                                 int channels) {
  const int row = (int)get_global_id(0);
  if (row >= rows) return;
  const int n = 1 << log2n;
  __global int* x = cube + 2 * (size_t)row * (size_t)n;
  __global int* xr = scratch + 2 * (size_t)row * (size_t)n;
  __global int* xi = xr + n;
  __global const int* twr = stage_tw;
  __global const int* twi = stage_tw + (n - 1);
  __global const int* hr = filter;
  __global const int* hi = filter + n;
  fxv ovf = 0;
  fxv vmax = 0, vmin = 0;
  for (int i = 0; i < n; i += 8) {
    fxv re, im;
    fxp_load8(x + 2 * i, &re, &im);
    FXP_TRACK(vmax, vmin, re, im, re, im);
    fxp_store8p(xr, xi, i, re, im);
  }
  ulong m = fxp_magnitude(vmax, vmin);
  int e = 0;
  for (int st = 0; st < log2n; ++st) {
    const fxv s = fxp_stage_shift(m);
    e += (int)s.s0;
    m = fxp_stage(xr, xi, n, n >> (st + 1), false, twr, twi, s, &ovf);
  }
  vmax = 0;
  vmin = 0;
  for (int k = 0; k < n; k += 8) {
    fxv re, im, h_r, h_i, pr, pi;
    fxp_load8p(xr, xi, k, &re, &im);
    fxp_load8p(hr, hi, k, &h_r, &h_i);
    fxp_cmul8(re, im, h_r, h_i, &pr, &pi);
    re = fxp_rq8(pr, FXP_FILTER_FRACTION, &ovf);
    im = fxp_rq8(pi, FXP_FILTER_FRACTION, &ovf);
    FXP_TRACK(vmax, vmin, re, im, re, im);
    fxp_store8p(xr, xi, k, re, im);
  }
  m = fxp_magnitude(vmax, vmin);
  for (int st = 0; st < log2n; ++st) {
    const fxv s = fxp_stage_shift(m);
    e += (int)s.s0;
    m = fxp_stage(xr, xi, n, 1 << st, true, twr, twi, s, &ovf);
  }
  exponent[row] = e;
  /* Back into the cube, interleaved; the range output and the Doppler window while the row is
   * in cache; the last n_s % 8 one by one. */
  const int shift = log2n - e;
  const fxv w = (fxv)(window[row / channels]);
  __global int* d = out + 2 * (size_t)row * (size_t)n_s;
  fxv ovf_d = 0;
  for (int i = 0; i < n; i += 8) {
    fxv re, im;
    fxp_load8p(xr, xi, i, &re, &im);
    fxp_store8(x + 2 * i, re, im);
    if (i + 8 <= n_s) {
      re = fxp_rq8(fxp_rq8_any(re, shift, &ovf) * w, FXP_TWIDDLE_FRACTION, &ovf_d);
      im = fxp_rq8(fxp_rq8_any(im, shift, &ovf) * w, FXP_TWIDDLE_FRACTION, &ovf_d);
      fxp_store8(d + 2 * i, re, im);
    }
  }
  uint tail_r = 0, tail_d = 0;
  for (int i = n_s / 8 * 8; i < n_s; ++i)
    for (int part = 0; part < 2; ++part) {
      const long z = fxp_requant(x[2 * i + part], shift, FXP_WORD, FXP_MODE, &tail_r);
      d[2 * i + part] = (int)fxp_requant(z * window[row / channels], FXP_TWIDDLE_FRACTION, FXP_WORD, FXP_MODE, &tail_d);
    }
  fxp_count(counters, 1, fxp_lanes_sum(ovf) + tail_r);
  fxp_count(counters, 2, fxp_lanes_sum(ovf_d) + tail_d);
}

__kernel void fxp_doppler_fft(__global int* data, __global const int* twiddle, __global int* exponent,
                              __global uint* counters, int n_s, int channels, int log2n, int stage) {
  const int groups = (n_s + 7) / 8, id = (int)get_global_id(0);
  if (id >= groups * channels) return;
  const int c = id / groups, m0 = (id % groups) * 8;
  const size_t stride = (size_t)channels * (size_t)n_s;
  if (m0 + 8 > n_s) {
    uint ovf = 0;
    for (int m = m0; m < n_s; ++m)
      exponent[c * n_s + m] = fxp_dif_row(data, (size_t)c * n_s + m, stride, log2n, twiddle, &ovf);
    fxp_count(counters, stage, ovf);
    return;
  }
  __global int* base = data + 2 * ((size_t)c * n_s + m0);
  const int n = 1 << log2n;
  fxv ovf = 0, e = 0;
  fxv m = 0;
  for (int i = 0; FXP_BLOCK_FP && i < n; ++i) {
    fxv re, im;
    fxp_load8(base + 2 * i * stride, &re, &im);
    m = max(m, fxp_abs_max8(re, im));
  }
  for (int st = 0; st < log2n; ++st) {
    const int span = n >> (st + 1), tstep = 1 << st;
    const fxv s = FXP_BLOCK_FP ? -(m >= (fxs)FXP_QUARTER) : (fxv)1;  // a true comparison is -1
    e += s;
    fxv vmax = 0, vmin = 0;
    for (int g = 0; g < n; g += 2 * span)
      for (int j = 0; j < span; ++j) {
        fxv ar, ai, br, bi;
        __global int* pa = base + 2 * (size_t)(g + j) * stride;
        __global int* pb = base + 2 * (size_t)(g + j + span) * stride;
        fxp_load8(pa, &ar, &ai);
        fxp_load8(pb, &br, &bi);
        const fxv wr = (fxv)(twiddle[2 * j * tstep]), wi = (fxv)(twiddle[2 * j * tstep + 1]);
        fxp_dif8(&ar, &ai, &br, &bi, wr, wi, s, &ovf);
        FXP_TRACK(vmax, vmin, ar, ai, br, bi);
        fxp_store8(pa, ar, ai);
        fxp_store8(pb, br, bi);
      }
    m = max(vmax, -vmin);
  }
  vstore8(convert_int8(e), 0, exponent + c * n_s + m0);
  fxp_count(counters, stage, fxp_lanes_sum(ovf));
}
