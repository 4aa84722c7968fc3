/* rng_test.cl: exposes the in-kernel generator for tests.
 *   philox_block: out[4i..4i+3] = Philox4x32-10(counter = ctr[4i..4i+3], key = key[2i..2i+1])
 *   normal_pairs: for sample i (16 per work-item), the four N(0,1) of the
 *                 draw at counter {i, epoch, unit, stream} through noise.h's
 *                 conversion, the very functions the beamforming kernels
 *                 call: out[4i..4i+3] = semta_normal_pair_v of (v0, v1) and
 *                 of (v2, v3); quad[4i..4i+3] = semta_normal_quad of the same
 *                 draw (the scalar element cube's path).
 */
#include "noise.h"
#include "philox_v16.h"

__kernel void philox_block(__global const uint* ctr, __global const uint* key, __global uint* out, uint n) {
  uint i = get_global_id(0);
  if (i >= n) return;
  philox4x32_ctr_t c = {{ctr[4 * i], ctr[4 * i + 1], ctr[4 * i + 2], ctr[4 * i + 3]}};
  philox4x32_key_t k = {{key[2 * i], key[2 * i + 1]}};
  philox4x32_ctr_t r = philox4x32(c, k);
  out[4 * i] = r.v[0];
  out[4 * i + 1] = r.v[1];
  out[4 * i + 2] = r.v[2];
  out[4 * i + 3] = r.v[3];
}

/* n is a multiple of 16. */
__kernel void normal_pairs(__global real* out, __global real* quad, uint epoch, uint unit, uint stream, uint seed,
                           uint trial) {
  const uint i0 = (uint)get_global_id(0) * LANES;
  const uint16 index = i0 + convert_uint16(LANE_INDEX);
  const philox4x32_v16 r = semta_philox_v16(index, (uint16)(epoch), (uint16)(unit), (uint16)(stream), seed, trial);
  realv x0, y0, x1, y1;
  semta_normal_pair_v(r.v0, r.v1, &x0, &y0);
  semta_normal_pair_v(r.v2, r.v3, &x1, &y1);
  real a[4 * LANES];
  VSTORE(x0, 0, a);
  VSTORE(y0, 0, a + LANES);
  VSTORE(x1, 0, a + 2 * LANES);
  VSTORE(y1, 0, a + 3 * LANES);
  for (int k = 0; k < LANES; ++k) {
    __global real* o = out + 4 * (size_t)(i0 + k);
    o[0] = a[k];
    o[1] = a[LANES + k];
    o[2] = a[2 * LANES + k];
    o[3] = a[3 * LANES + k];
    const philox4x32_ctr_t w = semta_philox(i0 + k, epoch, unit, stream, seed, trial);
    const real4 g = semta_normal_quad((uint4)(w.v[0], w.v[1], w.v[2], w.v[3]));
    __global real* q = quad + 4 * (size_t)(i0 + k);
    q[0] = g.x;
    q[1] = g.y;
    q[2] = g.z;
    q[3] = g.w;
  }
}
