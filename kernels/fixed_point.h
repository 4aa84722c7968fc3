/* fixed_point.h: the requantisation rule of every fixed-point kernel
 * (host/dsp/reference/fixed_point_reference.hpp is its bit-true C++ model).
 *
 * v is an exact integer worth v 2^-Fin; the result in format (W, Fout), with
 * s = Fin - Fout, is
 *   s > 0: floor(v / 2^s) + (nearest ? bit s-1 of v : 0)   (round half up; truncate drops the bits)
 *   s < 0: v 2^-s
 * and outside [-2^(W-1), 2^(W-1) - 1] (unsigned: [0, 2^W - 1]) one overflow
 * is counted in *ovf and the value saturates or keeps its low W bits (wrap).
 * mode: bit 0 truncate, bit 1 wrap. Right shifts of negative longs are
 * arithmetic (LLVM ashr on every OpenCL target semta supports).
 * fxp_cmul: (a + jb)(c + jd) exactly in 64 bits (each product < 2^62).
 */
#ifndef SEMTA_FIXED_POINT_H
#define SEMTA_FIXED_POINT_H

#define FXP_TRUNCATE 1
#define FXP_WRAP 2

inline long fxp_wrap(long v, int word) {
  const int k = 64 - word;
  return as_long(as_ulong(v) << k) >> k;
}

inline long fxp_requant(long v, int shift_right, int word, int mode, uint* ovf) {
  const long hi = (1L << (word - 1)) - 1, lo = -(1L << (word - 1));
  if (shift_right > 0) {
    const int s = min(shift_right, 63);
    const long q = v >> s;
    v = (mode & FXP_TRUNCATE) ? q : q + ((v >> (s - 1)) & 1L);
  } else if (shift_right < 0) {
    const int k = min(-shift_right, 62);
    if (v > (hi >> k) || v < -((-lo) >> k)) {
      ++*ovf;
      if (!(mode & FXP_WRAP)) return v > 0 ? hi : lo;
      return fxp_wrap(as_long(as_ulong(v) << k), word);
    }
    return v * (1L << k);
  }
  if (v > hi || v < lo) {
    ++*ovf;
    return (mode & FXP_WRAP) ? fxp_wrap(v, word) : (v > hi ? hi : lo);
  }
  return v;
}

inline ulong fxp_requant_u(ulong v, int shift_right, int word, int mode, uint* ovf) {
  const ulong hi = (1UL << word) - 1;
  if (shift_right > 0) {
    const int s = min(shift_right, 63);
    const ulong q = v >> s;
    v = (mode & FXP_TRUNCATE) ? q : q + ((v >> (s - 1)) & 1UL);
  } else if (shift_right < 0) {
    const int k = min(-shift_right, 62);
    if (v > (hi >> k)) {
      ++*ovf;
      return (mode & FXP_WRAP) ? ((v << k) & hi) : hi;
    }
    return v << k;
  }
  if (v > hi) {
    ++*ovf;
    return (mode & FXP_WRAP) ? (v & hi) : hi;
  }
  return v;
}

inline long2 fxp_cmul(long2 x, long2 w) {
  const ulong re = as_ulong(x.x * w.x) - as_ulong(x.y * w.y);
  const ulong im = as_ulong(x.x * w.y) + as_ulong(x.y * w.x);
  return (long2)(as_long(re), as_long(im));
}

/* Adds a work-item's overflow count to its stage's counter. */
inline void fxp_count(__global uint* counters, int stage, uint n) {
  if (n) atomic_add(counters + stage, n);
}

inline int fxp_bit_reverse(int v, int bits) {
  int r = 0;
  for (int b = 0; b < bits; ++b) r |= ((v >> b) & 1) << (bits - 1 - b);
  return r;
}
/* fxp_requant on 16 lanes (any shift, runtime format: the ADC), overflows
 * counted per lane (a true comparison is -1, so the count subtracts it). */
inline long16 fxp_wrap16(long16 v, int word) {
  const long k = 64 - word;
  return as_long16(as_ulong16(v) << (ulong)k) >> k;
}

inline long16 fxp_requant16(long16 v, int shift_right, int word, int mode, long16* ovf) {
  const long hi = (1L << (word - 1)) - 1, lo = -(1L << (word - 1));
  if (shift_right > 0) {
    const long s = min(shift_right, 63);
    const long16 q = v >> s;
    v = (mode & FXP_TRUNCATE) ? q : q + ((v >> (s - 1)) & 1L);
  } else if (shift_right < 0) {
    const long k = min(-shift_right, 62);
    const long16 over = (v > (hi >> k)) | (v < -((-lo) >> k));
    *ovf -= over;
    const long16 up = as_long16(as_ulong16(v) << (ulong)k);
    const long16 bad = (mode & FXP_WRAP) ? fxp_wrap16(up, word) : select((long16)lo, (long16)hi, v > 0);
    return select(up, bad, over);
  }
  *ovf -= (v > hi) | (v < lo);
  return (mode & FXP_WRAP) ? fxp_wrap16(v, word) : clamp(v, lo, hi);
}

/* fxp_requant_u on 8 lanes (the CFAR sums). */
inline ulong8 fxp_requant_u8(ulong8 v, int shift_right, int word, int mode, long8* ovf) {
  const ulong hi = (1UL << word) - 1;
  if (shift_right > 0) {
    const ulong s = min(shift_right, 63);
    const ulong8 q = v >> s;
    v = (mode & FXP_TRUNCATE) ? q : q + ((v >> (s - 1)) & 1UL);
  } else if (shift_right < 0) {
    const ulong k = min(-shift_right, 62);
    const long8 over = v > (hi >> k);
    *ovf -= over;
    return select(v << k, (mode & FXP_WRAP) ? ((v << k) & hi) : (ulong8)hi, over);
  }
  const long8 over = v > hi;
  *ovf -= over;
  return select(v, (mode & FXP_WRAP) ? (v & hi) : (ulong8)hi, over);
}
#endif
