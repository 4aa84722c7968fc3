/* fastmath.h: inline, branch-free transcendental functions on 16-lane
 * vectors for the hot kernels (echo synthesis, receiver noise), so PoCL and
 * GPU compilers emit straight-line SIMD code instead of out-of-line library
 * calls. In fp64 builds (SEMTA_DOUBLE) the OpenCL built-ins are used
 * instead: accuracy first.
 *
 * cis_cycles_v(c): exp(j 2 pi c). c is reduced to r = c - rint(c) in
 *   [-1/2, 1/2], then to a quadrant q = rint(4 r) and theta = (4 r - q) pi/2
 *   in [-pi/4, pi/4], where the Taylor polynomials of degree 9 (sin) and 8
 *   (cos) are accurate to 2e-9 and 2.5e-8 (next-term bounds theta^11/11!,
 *   theta^10/10!), below fp32 rounding. Abramowitz & Stegun 4.3.65-66.
 * log_v(u), u > 0 normal: ln u = e ln 2 + ln m with m in [sqrt(1/2), sqrt(2)),
 *   ln m = 2 atanh(s), s = (m - 1)/(m + 1), |s| <= 0.1716, by the series to
 *   s^9 (A&S 4.1.28): truncation 2 s^11 / 11 < 7e-10.
 * Tested against fp64 in tests/kernels/fastmath_test.cpp.
 */
#ifndef SEMTA_FASTMATH_H
#define SEMTA_FASTMATH_H
#include "chain_abi.h"
#include "precision.h"

#if defined(SEMTA_DOUBLE) && SEMTA_DOUBLE
typedef double16 realv;
typedef long16 maskv;
#define convert_realv convert_double16
#define convert_intv_rte convert_long16_rte
#define VLOAD vload16
#define VSTORE vstore16
#else
typedef float16 realv;
typedef int16 maskv;
#define convert_realv convert_float16
#define convert_intv_rte convert_int16_rte
#define VLOAD vload16
#define VSTORE vstore16
#endif
#define LANES SEMTA_LANES /* chain_abi.h: the width the host sizes grids by */
#define LANE_INDEX ((int16)(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15))

/* r - rint(r) without a library call: round-to-nearest-even conversion. */
inline realv frac_centered_v(realv c) { return c - convert_realv(convert_intv_rte(c)); }

inline void cis_cycles_v(realv c, realv* co, realv* si) {
#if defined(SEMTA_DOUBLE) && SEMTA_DOUBLE
  realv r = frac_centered_v(c);
  *si = sincos(6.283185307179586 * r, co);
#else
  const realv r = frac_centered_v(c);
  const realv x = 4.0f * r;
  const int16 q = convert_int16_rte(x);
  const realv t = (x - convert_float16(q)) * 1.5707963267948966f;
  const realv t2 = t * t;
  const realv s = t * fma(t2, fma(t2, fma(t2, fma(t2, 2.7557319223985893e-6f, -1.9841269841269841e-4f),
                                              8.3333333333333332e-3f),
                                  -1.6666666666666666e-1f),
                          1.0f);
  const realv k = fma(t2, fma(t2, fma(t2, fma(t2, 2.4801587301587302e-5f, -1.3888888888888889e-3f),
                                      4.1666666666666664e-2f),
                              -0.5f),
                      1.0f);
  const int16 quadrant = q & 3;
  /* q = 0: (k, s); 1: (-s, k); 2: (-k, -s); 3: (s, -k) */
  const int16 odd = (quadrant & 1) != 0;
  const int16 negc = (quadrant == 1) | (quadrant == 2);
  const int16 negs = (quadrant == 2) | (quadrant == 3);
  realv cv = select(k, s, odd);
  realv sv = select(s, k, odd);
  *co = select(cv, -cv, negc);
  *si = select(sv, -sv, negs);
#endif
}

inline realv log_v(realv u) {
#if defined(SEMTA_DOUBLE) && SEMTA_DOUBLE
  return log(u);
#else
  const uint16 bits = as_uint16(u);
  int16 e = convert_int16(bits >> 23) - 127;
  realv m = as_float16((bits & 0x007fffffu) | 0x3f800000u); /* [1, 2) */
  const int16 big = m > 1.4142135623730951f;
  m = select(m, 0.5f * m, big);
  e = e + (big & 1);
  const realv s = (m - 1.0f) / (m + 1.0f);
  const realv s2 = s * s;
  const realv series = fma(s2, fma(s2, fma(s2, fma(s2, 1.0f / 9.0f, 1.0f / 7.0f), 1.0f / 5.0f), 1.0f / 3.0f), 1.0f);
  return fma(convert_float16(e), 0.69314718055994531f, 2.0f * s * series);
#endif
}
#endif
