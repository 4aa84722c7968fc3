/* detection_mark.h: recording a detection of CPI `cpi` of a frame in the hit
 * mask [doppler][range] (uint32, bit c = CPI c detected here), with the
 * seed's range-bin migration compensation for binary M-of-N integration: a
 * detection in Doppler row d at range bin r is extended through the swath of
 * range bins a target there would cover, moving at that row's radial
 * velocity v(d), during the rest of the frame:
 *   far = r + v(d) (N - 1 - c) T_cpi / dr,   bins min(r, floor(far)) .. max(r, ceil(far)).
 * The last CPI (and incoherent frames, cpi = 0 of N = 1) marks r only.
 * v(d) = -(d - n_p/2) dv (fftshifted rows; positive receding, range grows).
 * Doppler-aliased targets (|v| > lambda prf / 4) are extended the wrong way:
 * a limit of the method, as in the seed.
 */
#ifndef SEMTA_DETECTION_MARK_H
#define SEMTA_DETECTION_MARK_H

#include "chain_abi.h" /* mark_params, shared with the host */

inline void mark_detection(__global uint* mask, int d, int r, int n_p, int n_s, mark_params mp) {
  const uint bit = 1u << mp.cpi;
  int lo = r, hi = r;
  const int remaining = mp.cpis - 1 - mp.cpi;
  if (mp.compensate && remaining > 0) {
    const float v = -(float)(d - n_p / 2) * mp.velocity_bin;
    const float far = (float)r + v * (float)remaining * mp.bins_per_mps_cpi;
    lo = min(r, (int)floor(far));
    hi = max(r, (int)ceil(far));
    lo = max(lo, 0);
    hi = min(hi, n_s - 1);
  }
  __global uint* row = mask + (size_t)d * (size_t)n_s;
  for (int b = lo; b <= hi; ++b) atomic_or(row + b, bit);
}
#endif
