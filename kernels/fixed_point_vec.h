/* fixed_point_vec.h: fixed_point.h's requantisation on 8 lanes at once, for
 * the vectorised FFT kernels of the fixed-point chain. Lane for lane the
 * result and the overflow count are fixed_point.h's fxp_requant (and so the
 * C++ model's requant) for shifts >= 0, the only ones the FFTs and the
 * filter multiply use.
 *
 * The formats are compile-time constants (host/dsp/fixed_point_processor.cpp
 * builds the program for its configuration): FXP_WORD (data word),
 * FXP_TWIDDLE_FRACTION, FXP_FILTER_FRACTION, FXP_MODE (fixed_point.h's mode
 * bits), FXP_BLOCK_FP (1: block floating point), and FXP_NARROW:
 *   FXP_NARROW = 0: lanes are long8, every intermediate exact in 64 bits (fixed_point.h).
 *   FXP_NARROW = 1: lanes are int8. The host sets it only when every
 *     intermediate provably fits 32 bits: W <= 31 (a +- b of two W-bit
 *     values), and 2^(W-1) max_k (|Re c_k| + |Im c_k|) < 2^31 over the
 *     twiddle and filter tables c (a complex product's components). Then
 *     the 32-bit arithmetic is the 64-bit one, and twice as many lanes fit
 *     a register pass, the multiplies are single instructions, and nothing
 *     is widened or narrowed between memory and the lanes.
 * Overflows count per lane (a comparison is -1 where true, so the count
 * subtracts it); fxp_lanes_sum adds the lanes up for fxp_count.
 * PoCL vectorises nothing across a work-item loop that holds inner loops,
 * so these kernels say their lanes explicitly.
 */
#ifndef SEMTA_FIXED_POINT_VEC_H
#define SEMTA_FIXED_POINT_VEC_H
#include "fixed_point.h"

/* Every helper inlined: PoCL (LLVM 15) otherwise calls them with the lanes
 * through memory and cannot fold the span-specific shuffles. */
#define FXP_INLINE inline __attribute__((always_inline))

#if FXP_NARROW
typedef int8 fxv;    /* the lanes */
typedef int fxs;     /* one lane */
typedef uint fxsu;
#define fxp_conv convert_int8
#define FXP_BITS 32
#else
typedef long8 fxv;
typedef long fxs;
typedef ulong fxsu;
#define fxp_conv convert_long8
#define FXP_BITS 64
#endif

#if FXP_NARROW  /* reinterpretations */
#define FXP_AS_U as_uint8
#define FXP_AS_S as_int8
#else
#define FXP_AS_U as_ulong8
#define FXP_AS_S as_long8
#endif

/* Block floating point scales a stage when the row's largest |component| reaches a quarter of full scale. */
#define FXP_QUARTER (FXP_WORD >= 3 ? (1UL << (FXP_WORD - 3)) : 1UL)
#define FXP_HI (((fxs)1 << (FXP_WORD - 1)) - 1)
#define FXP_LO (-((fxs)1 << (FXP_WORD - 1)))

/* Two's complement wrap to the data word: the low W bits, sign-extended. */
FXP_INLINE fxv fxp_wrap8(fxv v) {
  const fxs k = FXP_BITS - FXP_WORD;
  return FXP_AS_S(FXP_AS_U(v) << (fxsu)k) >> k;
}

/* Saturate or wrap into the data word; counts the lanes outside it. Wrapping
 * a lane inside the word leaves it as it is, so wrap applies to all lanes. */
FXP_INLINE fxv fxp_limit8(fxv v, fxv* ovf) {
#if FXP_MODE & FXP_WRAP
  *ovf -= (v > FXP_HI) | (v < FXP_LO);
  return fxp_wrap8(v);
#else
  const fxv c = clamp(v, (fxs)FXP_LO, (fxs)FXP_HI);
  *ovf -= c != v;
  return c;
#endif
}

/* Uniform shift s >= 0 (a constant). */
#define fxp_rq8(v, s, ovf) fxp_rq8_const((v), (s), (ovf))
FXP_INLINE fxv fxp_rq8_const(fxv v, int s, fxv* ovf) {
  if (s > 0) {
    const fxv q = v >> (fxs)s;
#if FXP_MODE & FXP_TRUNCATE
    v = q;
#else
    v = q + ((v >> (fxs)(s - 1)) & (fxs)1);
#endif
  }
  return fxp_limit8(v, ovf);
}

/* Uniform shift of either sign (the renormalisation after the inverse FFT). */
FXP_INLINE fxv fxp_rq8_any(fxv v, int shift_right, fxv* ovf) {
  if (shift_right >= 0) return fxp_rq8_const(v, shift_right, ovf);
  const fxs k = min(-shift_right, FXP_BITS - 2);
  const fxv over = (v > (FXP_HI >> k)) | (v < -((-FXP_LO) >> k));
  *ovf -= over;
  const fxv up = FXP_AS_S(FXP_AS_U(v) << (fxsu)k);
#if FXP_MODE & FXP_WRAP
  return select(up, fxp_wrap8(up), over);
#else
  return select(up, select((fxv)FXP_LO, (fxv)FXP_HI, v > 0), over);
#endif
}

/* Per-lane shift s in {0, 1} (block floating point: one exponent per lane;
 * per-stage scaling: s = 1) of a butterfly's sum or difference of two
 * W-bit values x, y (a +- b, a +- t); rounding adds bit 0 only where s = 1.
 * Which lanes can overflow is known, so the kernels test only those:
 *   s = 1: x + y is in [-2^W, 2^W - 2], halved (either rounding) in the word.
 *          x - y is in [-2^W + 1, 2^W - 1]; only 2^W - 1 (x = hi, y = lo) rounds
 *          to nearest out of the word, to 2^(W-1): one upper check.
 *   s = 0: block floating point chose it because every |value| of the row (of
 *          the lane's column) is below 2^(W-3), and a twiddle product t is at
 *          most 2 |b| + 1 (|Re w|, |Im w| <= 1): |x +- y| < 3 2^(W-3), in the word.
 * (W < 3: s = 0 only for a row of zeros.) */
FXP_INLINE fxv fxp_sum01(fxv v, fxv s) {
#if FXP_MODE & FXP_TRUNCATE
  return v >> s;
#else
  return (v >> s) + (v & s);
#endif
}

FXP_INLINE fxv fxp_diff01(fxv v, fxv s, fxv* ovf) {
#if FXP_MODE & FXP_TRUNCATE
  return v >> s;
#else
  const fxv r = (v >> s) + (v & s);
  const fxv over = r > FXP_HI;
  *ovf -= over;
#if FXP_MODE & FXP_WRAP
  return select(r, (fxv)FXP_LO, over); /* 2^(W-1) wraps to -2^(W-1) */
#else
  return min(r, (fxv)FXP_HI);
#endif
#endif
}

FXP_INLINE uint fxp_lanes_sum(fxv v) {
  const fxs a = v.s0 + v.s1 + v.s2 + v.s3 + v.s4 + v.s5 + v.s6 + v.s7;
  return (uint)a;
}

FXP_INLINE ulong fxp_lanes_max(fxv v) {
  const fxs m = max(max(max(v.s0, v.s1), max(v.s2, v.s3)), max(max(v.s4, v.s5), max(v.s6, v.s7)));
  return (ulong)m;
}

/* (re + j im)(wr + j wi) exactly, lane for lane, as fxp_cmul (the sums
 * wrap in unsigned arithmetic like the model's). */
FXP_INLINE void fxp_cmul8(fxv re, fxv im, fxv wr, fxv wi, fxv* out_re, fxv* out_im) {
  *out_re = FXP_AS_S(FXP_AS_U(re * wr) - FXP_AS_U(im * wi));
  *out_im = FXP_AS_S(FXP_AS_U(re * wi) + FXP_AS_U(im * wr));
}

/* 8 consecutive complex int32 values (interleaved re, im) from / to p. */
FXP_INLINE void fxp_load8(const __global int* p, fxv* re, fxv* im) {
  const int16 v = vload16(0, p);
  *re = fxp_conv(v.even);
  *im = fxp_conv(v.odd);
}

FXP_INLINE void fxp_store8(__global int* p, fxv re, fxv im) {
  int16 v;
  v.even = convert_int8(re);
  v.odd = convert_int8(im);
  vstore16(v, 0, p);
}

/* The largest |component| a stage writes, for block floating point: the
 * lanes' running max and min (cheaper than |.| per value); with per-stage
 * scaling nothing is tracked. fxp_magnitude = max(max, -min) over the lanes. */
#if FXP_BLOCK_FP
#define FXP_TRACK(hi, lo, a, b, c, d)               \
  do {                                              \
    hi = max(max(hi, max(a, b)), max(c, d));        \
    lo = min(min(lo, min(a, b)), min(c, d));        \
  } while (0)
#else
#define FXP_TRACK(hi, lo, a, b, c, d) do { } while (0)
#endif

FXP_INLINE ulong fxp_magnitude(fxv hi, fxv lo) {
  const fxv m = max(hi, -lo);
  return (ulong)max(max(max(m.s0, m.s1), max(m.s2, m.s3)), max(max(m.s4, m.s5), max(m.s6, m.s7)));
}

/* max(|re|, |im|) per lane; max(v, -v) rather than abs(), which PoCL splits into 128-bit pieces.
 * Exact: no lane holds -2^31 in the narrow lanes (W <= 31). */
FXP_INLINE fxv fxp_abs_max8(fxv re, fxv im) { return max(max(re, -re), max(im, -im)); }
#endif
