/* threshold.cl: fixed-threshold detection (detect_type = "threshold"):
 * P > floor * 10^(thresh/10), with the noise floor estimated from the power
 * cube itself so targets do not bias it: the median of the gated cells,
 * from a 4096-bin histogram of the float's top bits (sign 0, 8 exponent and
 * 4 mantissa bits: bins 1/16 octave wide, ~0.19 dB) with linear
 * interpolation inside the median's bin, divided by the median-to-mean ratio
 * of the noise statistic (ln 2 for the exponential power of one CPI; the
 * Gamma(K) median for an incoherent sum of K CPIs, computed on the host).
 * The estimate's resolution is well inside the bin width; its statistical
 * error is that of a median of ~1e5 samples, ~0.3%.
 *
 * noise_histogram_slots  grid (n_s, n_p, slots): counts gated cells per bin (hist[0..4095]).
 * noise_floor_slots      one work-item per slot: writes the floor (as real bits) to
 *                        hist[4096] and zeroes the bins for the next use.
 * threshold_detect_slots grid (n_s, n_p, slots): marks detections (detection_mark.h).
 * A non-finite power sets SEMTA_STATUS_NONFINITE_NOISE (chain_abi.h).
 * Each runs for the slots of a slot table (chain_abi.h slot_entry; one slot
 * at stride 0 for a single run).
 */
#include "precision.h"
#include "chain_abi.h"
#include "detection_mark.h"

#define HIST_BINS SEMTA_HIST_BINS /* chain_abi.h, shared with the host */

inline uint power_bin(real p) {
  const float f = (float)p;
  const uint key = as_uint(f) >> 19;
  return key < HIST_BINS ? key : (HIST_BINS - 1);
}

/* The bodies of the kernels below. */
inline void histogram_cell(__global const real* power, __global uint* hist, __global uint* status, int r, int d,
                           int n_s, int n_p, int gate_first, int gate_last) {
  if (r >= n_s || d >= n_p || r < gate_first || r > gate_last) return;
  const real p = power[(size_t)d * n_s + r];
  if (!isfinite(p)) {
    atomic_or(status, SEMTA_STATUS_NONFINITE_NOISE);
    return;
  }
  atomic_inc(hist + power_bin(p > 0 ? p : 0));
}

inline void floor_of(__global uint* hist, real median_to_mean) {
  uint total = 0;
  for (int b = 0; b < HIST_BINS; ++b) total += hist[b];
  const float half_total = 0.5f * (float)total;
  uint below = 0;
  float median = 0;
  for (int b = 0; b < HIST_BINS; ++b) {
    const uint c = hist[b];
    if ((float)(below + c) >= half_total && c > 0) {
      const float lo = as_float((uint)b << 19), hi = as_float((uint)(b + 1) << 19);
      median = lo + (hi - lo) * (half_total - (float)below) / (float)c;
      break;
    }
    below += c;
  }
  for (int b = 0; b < HIST_BINS; ++b) hist[b] = 0;
  const real floor_value = (real)median / median_to_mean;
  __global real* out = (__global real*)(hist + HIST_BINS);
  out[0] = floor_value;
}

inline void detect_cell(__global const real* power, __global const uint* hist, __global uint* mask,
                        real threshold_factor, int r, int d, int n_s, int n_p, int gate_first, int gate_last,
                        mark_params mp) {
  if (r >= n_s || d >= n_p || r < gate_first || r > gate_last) return;
  const real floor_value = ((__global const real*)(hist + HIST_BINS))[0];
  if (power[(size_t)d * n_s + r] > threshold_factor * floor_value) mark_detection(mask, d, r, n_p, n_s, mp);
}

/* The three kernels for every slot in `slots` (chain_abi.h slot_entry; the
 * last grid dimension = entry), each slot's power, histogram, hit mask and
 * status word at s times its stride (elements). The histogram counts are
 * integers (atomic_inc), so their order does not change them. */
__kernel void noise_histogram_slots(__global const real* power, ulong power_stride, __global uint* hist,
                                    ulong hist_stride, __global uint* status, ulong status_stride, int n_s, int n_p,
                                    int gate_first, int gate_last, __global const slot_entry* restrict slots) {
  const size_t s = (size_t)slots[get_global_id(2)].slot;
  histogram_cell(power + s * power_stride, hist + s * hist_stride, status + s * status_stride, (int)get_global_id(0),
                 (int)get_global_id(1), n_s, n_p, gate_first, gate_last);
}

__kernel void noise_floor_slots(__global uint* hist, ulong hist_stride, real median_to_mean,
                                __global const slot_entry* restrict slots, uint entries) {
  if (get_global_id(0) >= entries) return;
  floor_of(hist + (size_t)slots[get_global_id(0)].slot * hist_stride, median_to_mean);
}

__kernel void threshold_detect_slots(__global const real* power, ulong power_stride, __global const uint* hist,
                                     ulong hist_stride, __global uint* mask, ulong mask_stride, real threshold_factor,
                                     int n_s, int n_p, int gate_first, int gate_last, mark_params mp,
                                     __global const slot_entry* restrict slots) {
  const size_t s = (size_t)slots[get_global_id(2)].slot;
  detect_cell(power + s * power_stride, hist + s * hist_stride, mask + s * mask_stride, threshold_factor,
              (int)get_global_id(0), (int)get_global_id(1), n_s, n_p, gate_first, gate_last, mp);
}
