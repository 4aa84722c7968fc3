/* noise.h: receiver noise in the kernels' precision, and the one conversion
 * of Philox draws to Gaussians that every kernel uses (tested, this very
 * copy, by kernels/rng_test.cl against host/core/philox.hpp in fp64).
 *
 * One Philox draw at counter {p * n_s + n, epoch, unit, RECEIVER_NOISE}
 * gives the four N(0,1) numbers of sample (p, n): the sum-beam and the
 * difference-beam noise. Element noise, when the element cube is saved, is
 * n = B g (host/sim/array.hpp): g_0, g_1 are these same numbers, g_2.. come
 * from stream ELEMENT_NOISE_BASIS | (j << 8), j = 0.. two per draw.
 *
 * Uniform in (0, 1): u = ((x >> 8) + 1/2) / 2^24, the top 24 bits plus half
 * an ulp, never 0 (log-safe). Box-Muller: (r cos 2 pi u_b, r sin 2 pi u_b),
 * r = sqrt(-2 ln u_a) (Box & Muller 1958), on 16 lanes with fastmath.h's
 * log and sin/cos (fp64 builds: the OpenCL built-ins).
 */
#ifndef SEMTA_NOISE_H
#define SEMTA_NOISE_H
#include "fastmath.h"
#include "rng.h"

inline realv semta_u01_v(uint16 x) { return (convert_realv(x >> 8) + (real)0.5) * (real)(1.0 / 16777216.0); }

inline void semta_normal_pair_v(uint16 a, uint16 b, realv* x, realv* y) {
  const realv r = sqrt((real)(-2.0) * log_v(semta_u01_v(a)));
  realv c, s;
  cis_cycles_v(semta_u01_v(b), &c, &s);
  *x = r * c;
  *y = r * s;
}

/* The four N(0,1) of one draw w, (w0, w1) -> (g.x, g.y) and (w2, w3) ->
 * (g.z, g.w), through the same 16-lane conversion (lanes 0 and 1), so a
 * scalar kernel draws exactly the numbers a 16-lane one draws. */
inline real4 semta_normal_quad(uint4 w) {
  uint16 a = (uint16)(0), b = (uint16)(0);
  a.s0 = w.x;
  a.s1 = w.z;
  b.s0 = w.y;
  b.s1 = w.w;
  realv x, y;
  semta_normal_pair_v(a, b, &x, &y);
  return (real4)(x.s0, y.s0, x.s1, y.s1);
}
#endif
