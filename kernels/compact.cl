/* compact.cl: the sparse detection list of a frame, in cell order, from the
 * hit mask. A cell (index d * n_s + r) is declared when at least `m` of its
 * bits are set (binary M-of-N; m = 1 for incoherent frames) and its range
 * bin is inside the gates. Records are real4 {index bits, power, cross,
 * noise}, power/cross/noise multiplied by `scale` (1/K turns an incoherent
 * sum of K CPIs into a per-CPI mean). The noise is the detector's estimate:
 * the CFAR's per-cell mean, or the threshold detector's floor (scalar_noise).
 *
 * Deterministic order without atomics: the cells are cut into chunks of
 * CHUNK cells, each handled by one work-item in order; count_hits counts,
 * scan_counts (one work-item) turns the counts into offsets and the total
 * (counts[groups]), emit_hits writes each chunk's records at its offset and
 * clears the mask for the next frame.
 */
#include "chain_abi.h"
#include "precision.h"

#define CHUNK SEMTA_COMPACTION_CHUNK /* chain_abi.h, shared with the host */

inline int declared(uint bits, int m, int r, int gate_first, int gate_last) {
  return popcount(bits) >= (uint)m && r >= gate_first && r <= gate_last;
}

__kernel void count_hits(__global const uint* mask, __global uint* counts, int cells, int n_s, int m,
                         int gate_first, int gate_last) {
  const int g = (int)get_global_id(0);
  const int begin = g * CHUNK;
  if (begin >= cells) return;
  const int end = min(begin + CHUNK, cells);
  /* The range bin advances with the cell instead of a division per cell
   * (i % n_s cost most of this loop on a CPU device: semta bench). */
  uint count = 0;
  int r = begin % n_s;
  for (int i = begin; i < end; ++i) {
    count += declared(mask[i], m, r, gate_first, gate_last) ? 1u : 0u;
    r = r + 1 == n_s ? 0 : r + 1;
  }
  counts[g] = count;
}

__kernel void scan_counts(__global uint* counts, int groups) {
  if (get_global_id(0) != 0) return;
  uint total = 0;
  for (int g = 0; g < groups; ++g) {
    const uint c = counts[g];
    counts[g] = total;
    total += c;
  }
  counts[groups] = total;
}

__kernel void emit_hits(__global uint* mask, __global const uint* counts, __global const real* power,
                        __global const real* cross, __global const real* noise, __global const uint* scalar_noise,
                        __global real4* records, int cells, int n_s, int m, int gate_first, int gate_last,
                        int has_cross, int noise_is_scalar, real scale) {
  const int g = (int)get_global_id(0);
  const int begin = g * CHUNK;
  if (begin >= cells) return;
  const int end = min(begin + CHUNK, cells);
  uint out = counts[g];
  const real floor_value = noise_is_scalar ? ((__global const real*)scalar_noise)[0] : (real)0;
  for (int i = begin; i < end; ++i) {
    const uint bits = mask[i];
    if (bits == 0) continue;
    mask[i] = 0;
    if (!declared(bits, m, i % n_s, gate_first, gate_last)) continue;
    real4 rec;
#if defined(SEMTA_DOUBLE) && SEMTA_DOUBLE
    rec.x = as_double((ulong)(uint)i);
#else
    rec.x = as_float((uint)i);
#endif
    rec.y = power[i] * scale;
    rec.z = has_cross ? cross[i] * scale : (real)0;
    rec.w = (noise_is_scalar ? floor_value : noise[i]) * scale;
    records[out++] = rec;
  }
}
