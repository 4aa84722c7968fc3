/* complex16.h: 16 complex samples between interleaved (re, im) memory and a
 * pair of 16-lane vectors, and the lane mask conversion that select() needs
 * in fp64 builds (long lanes). Shared by echo synthesis, beamforming and
 * the range processing spectrum multiply.
 */
#ifndef SEMTA_COMPLEX16_H
#define SEMTA_COMPLEX16_H
#include "fastmath.h"

#if defined(SEMTA_DOUBLE) && SEMTA_DOUBLE
#define MASK_OF(m) convert_long16(m)
typedef ulong16 shufflev;
#else
#define MASK_OF(m) (m)
typedef uint16 shufflev;
#endif

/* dst[2k] = re[k], dst[2k+1] = im[k] for k = 0..15. */
inline void store_complex16(__global real* dst, realv re, realv im) {
  const shufflev a = (shufflev)(0, 16, 1, 17, 2, 18, 3, 19, 4, 20, 5, 21, 6, 22, 7, 23);
  const shufflev b = (shufflev)(8, 24, 9, 25, 10, 26, 11, 27, 12, 28, 13, 29, 14, 30, 15, 31);
  VSTORE(shuffle2(re, im, a), 0, dst);
  VSTORE(shuffle2(re, im, b), 0, dst + LANES);
}

/* The inverse of store_complex16. */
inline void load_complex16(__global const real* src, realv* re, realv* im) {
  const realv lo = VLOAD(0, src), hi = VLOAD(0, src + LANES);
  *re = (realv)(lo.even, hi.even);
  *im = (realv)(lo.odd, hi.odd);
}

#endif
