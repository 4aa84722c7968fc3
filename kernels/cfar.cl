/* cfar.cl: 2D cell-averaging CFAR on the power cube [doppler][range]
 * (cfar_type = "ca"; the greatest-of and ordered-statistic variants are
 * cfar_go_slots and cfar_os_slots at the end of the file)
 * (fftshifted Doppler rows), O(1) work per cell.
 *
 * For the cell under test (d, r), the training cells are the
 * (2 Wd + 1) x (2 Wr + 1) window around it minus the (2 Gd + 1) x (2 Gr + 1)
 * guard window (Wd = Gd + Td, Wr = Gr + Tr; num_guard = [Gr, Gd],
 * num_train = [Tr, Td]). With mu the mean of the N training cells, the cell
 * is detected when P > alpha mu. For exponential (square-law) noise and one
 * CPI, alpha = N (Pfa^(-1/N) - 1) gives false-alarm probability Pfa
 * (Richards, Fundamentals of Radar Signal Processing, 2nd ed., eq. 6.111);
 * for an incoherent sum of K CPIs the host solves the Gamma(K) form (see
 * host/dsp/cfar_threshold.cpp). Edge policy: Doppler is circular (rows wrap);
 * near the range edges the window is clipped to the cube and N and alpha are
 * those of the cells actually used, from the per-range-bin table alpha[r].
 *
 * O(1) per cell: cfar_row_prefix makes the row prefix sums S[d][r] (double,
 * n_s + 1 per row) so a range-window sum is S[d][hi+1] - S[d][lo]; cfar_detect
 * then slides the Doppler window down each range column with running sums,
 * one add and one subtract per window per row. Sums are double: a return
 * 120 dB over the noise leaves a cancellation residue of 1e12 * 2^-53 ~ 1e-4
 * of the noise level, and scaling the cube by 2^40 scales every sum exactly
 * (identical detections).
 * Only range bins in [gate_first, gate_last] (rng_limits) are tested; every
 * tested cell's mu goes to noise[d][r]; detections are marked in the hit
 * mask (detection_mark.h); a non-finite power (hence a non-finite row sum)
 * sets SEMTA_STATUS_NONFINITE_NOISE (chain_abi.h).
 * Grids: cfar_row_prefix_slots (n_p, slots); cfar_detect_slots (n_s / 16
 * rounded up, slots): 16 range columns per work-item as double16 lanes when
 * their windows are unclipped, one column at a time near the edges; the
 * second dimension runs over the slots of a slot table (chain_abi.h
 * slot_entry; one slot at stride 0 for a single run).
 */
#include "precision.h"
#include "chain_abi.h"
#include "detection_mark.h"

#pragma OPENCL EXTENSION cl_khr_fp64 : enable

/* Row prefix sums, 16 columns at a time: an in-register inclusive scan
 * (log-step shifts, Hillis & Steele 1986) plus the running carry. A row
 * holding NaN or inf ends with a non-finite total: SEMTA_STATUS_NONFINITE_NOISE. */
#if defined(SEMTA_DOUBLE) && SEMTA_DOUBLE
#define LOAD_ROW16(ptr) vload16(0, ptr)
#else
#define LOAD_ROW16(ptr) convert_double16(vload16(0, ptr))
#endif

inline double16 shift_in_zeros(double16 v, int by) {
  const double16 z = (double16)(0);
  switch (by) {
    case 1: return shuffle2(z, v, (ulong16)(15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30));
    case 2: return shuffle2(z, v, (ulong16)(14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29));
    case 4: return shuffle2(z, v, (ulong16)(12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27));
    default: return shuffle2(z, v, (ulong16)(8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23));
  }
}

/* Row d's prefix sums of one slot's power (cfar_row_prefix_slots). */
inline void cfar_prefix_row(__global const real* power, __global double* prefix, __global uint* status, int n_s,
                            int d) {
  __global const real* row = power + (size_t)d * n_s;
  __global double* out = prefix + (size_t)d * (n_s + 1);
  double carry = 0;
  out[0] = 0;
  int r = 0;
  for (; r + 16 <= n_s; r += 16) {
    double16 v = LOAD_ROW16(row + r);
    v += shift_in_zeros(v, 1);
    v += shift_in_zeros(v, 2);
    v += shift_in_zeros(v, 4);
    v += shift_in_zeros(v, 8);
    v += carry;
    vstore16(v, 0, out + r + 1);
    carry = v.sf;
  }
  for (; r < n_s; ++r) {
    carry += (double)row[r];
    out[r + 1] = carry;
  }
  if (!isfinite(carry)) atomic_or(status, SEMTA_STATUS_NONFINITE_NOISE);
}

/* cfar_row_prefix of every slot in `slots` (chain_abi.h; grid y = entry):
 * slot s's power at power + s power_stride, its row sums at prefix +
 * s prefix_stride, its status word at s status_stride (elements). */
__kernel void cfar_row_prefix_slots(__global const real* power, ulong power_stride, __global double* prefix,
                                    ulong prefix_stride, __global uint* status, ulong status_stride, int n_s, int n_p,
                                    __global const slot_entry* restrict slots) {
  const int d = (int)get_global_id(0);
  if (d >= n_p) return;
  const size_t s = (size_t)slots[get_global_id(1)].slot;
  cfar_prefix_row(power + s * power_stride, prefix + s * prefix_stride, status + s * status_stride, n_s, d);
}

inline double window_sum(__global const double* prefix, int d, int lo, int hi, int n_s) {
  __global const double* row = prefix + (size_t)d * (n_s + 1);
  return row[hi + 1] - row[lo];
}

/* One range column the plain way: clipped windows near the range edges. */
inline void cfar_column(__global const real* power, __global const double* prefix, __global const double* alpha,
                        __global real* noise, __global uint* mask, __global uint* status, int r, int n_s, int n_p,
                        int guard_r, int train_r, int guard_d, int train_d, mark_params mp) {
  const int wr = guard_r + train_r, wd = guard_d + train_d;
  const int ro0 = max(0, r - wr), ro1 = min(n_s - 1, r + wr);
  const int rg0 = max(0, r - guard_r), rg1 = min(n_s - 1, r + guard_r);
  const double n_used = (double)(2 * wd + 1) * (ro1 - ro0 + 1) - (double)(2 * guard_d + 1) * (rg1 - rg0 + 1);
  const double a = alpha[r];
  double outer = 0, inner = 0;
  for (int j = -wd; j <= wd; ++j) outer += window_sum(prefix, (j + n_p) % n_p, ro0, ro1, n_s);
  for (int j = -guard_d; j <= guard_d; ++j) inner += window_sum(prefix, (j + n_p) % n_p, rg0, rg1, n_s);
  for (int d = 0; d < n_p; ++d) {
    const double mu = (outer - inner) / n_used;
    const real p = power[(size_t)d * n_s + r];
    noise[(size_t)d * n_s + r] = (real)mu;
    if ((double)p > a * mu) mark_detection(mask, d, r, n_p, n_s, mp);
    outer += window_sum(prefix, (d + wd + 1) % n_p, ro0, ro1, n_s) - window_sum(prefix, (d - wd + n_p) % n_p, ro0, ro1, n_s);
    inner += window_sum(prefix, (d + guard_d + 1) % n_p, rg0, rg1, n_s) -
             window_sum(prefix, (d - guard_d + n_p) % n_p, rg0, rg1, n_s);
  }
}

/* 16 consecutive range columns whose windows are not clipped: every window
 * sum is two contiguous 16-lane loads of the row prefix sums. */
inline double16 window_sum16(__global const double* prefix, int d, int lo, int hi, int n_s) {
  __global const double* row = prefix + (size_t)d * (n_s + 1);
  return vload16(0, row + hi + 1) - vload16(0, row + lo);
}

#if defined(SEMTA_DOUBLE) && SEMTA_DOUBLE
#define LOAD_POWER16(ptr) vload16(0, ptr)
#define STORE_NOISE16(v, ptr) vstore16(v, 0, ptr)
#else
#define LOAD_POWER16(ptr) convert_double16(vload16(0, ptr))
#define STORE_NOISE16(v, ptr) vstore16(convert_float16(v), 0, ptr)
#endif

/* Range columns r0 .. r0 + 15 of one slot (cfar_detect_slots). */
inline void cfar_detect_columns(__global const real* power, __global const double* prefix,
                                __global const double* alpha, __global real* noise, __global uint* mask,
                                __global uint* status, int n_s, int n_p, int guard_r, int train_r, int guard_d,
                                int train_d, int gate_first, int gate_last, mark_params mp, int r0) {
  if (r0 >= n_s || r0 + 15 < gate_first || r0 > gate_last) return;
  const int wr = guard_r + train_r, wd = guard_d + train_d;
  const int first = max(r0, gate_first), last = min(min(r0 + 15, gate_last), n_s - 1);
  if (first != r0 || last != r0 + 15 || r0 - wr < 0 || r0 + 15 + wr > n_s - 1) {
    for (int r = first; r <= last; ++r)
      cfar_column(power, prefix, alpha, noise, mask, status, r, n_s, n_p, guard_r, train_r, guard_d, train_d, mp);
    return;
  }
  const double n_used = (double)(2 * wd + 1) * (2 * wr + 1) - (double)(2 * guard_d + 1) * (2 * guard_r + 1);
  const double inv_n = 1.0 / n_used;
  const double16 a = vload16(0, alpha + r0);
  const int ro0 = r0 - wr, ro1 = r0 + wr, rg0 = r0 - guard_r, rg1 = r0 + guard_r;
  double16 outer = (double16)(0), inner = (double16)(0);
  for (int j = -wd; j <= wd; ++j) outer += window_sum16(prefix, (j + n_p) % n_p, ro0, ro1, n_s);
  for (int j = -guard_d; j <= guard_d; ++j) inner += window_sum16(prefix, (j + n_p) % n_p, rg0, rg1, n_s);
  int enter_o = wd + 1, leave_o = n_p - wd, enter_g = guard_d + 1, leave_g = n_p - guard_d; /* rows mod n_p */
  enter_o %= n_p;
  leave_o %= n_p;
  enter_g %= n_p;
  leave_g %= n_p;
  for (int d = 0; d < n_p; ++d) {
    const double16 mu = (outer - inner) * inv_n;
    const double16 p = LOAD_POWER16(power + (size_t)d * n_s + r0);
    STORE_NOISE16(mu, noise + (size_t)d * n_s + r0);
    const long16 hit = p > a * mu;
    if (any(hit)) {
      long lanes[16];
      vstore16(hit, 0, lanes);
      for (int i = 0; i < 16; ++i)
        if (lanes[i]) mark_detection(mask, d, r0 + i, n_p, n_s, mp);
    }
    outer += window_sum16(prefix, enter_o, ro0, ro1, n_s) - window_sum16(prefix, leave_o, ro0, ro1, n_s);
    inner += window_sum16(prefix, enter_g, rg0, rg1, n_s) - window_sum16(prefix, leave_g, rg0, rg1, n_s);
    enter_o = enter_o + 1 == n_p ? 0 : enter_o + 1;
    leave_o = leave_o + 1 == n_p ? 0 : leave_o + 1;
    enter_g = enter_g + 1 == n_p ? 0 : enter_g + 1;
    leave_g = leave_g + 1 == n_p ? 0 : leave_g + 1;
  }
}

/* cfar_detect of every slot in `slots` (grid y = entry), each slot's power,
 * row sums, noise estimate, hit mask and status word at s times its stride
 * (elements); one alpha table and mark_params for all (the same CPI of
 * frames of the same shape). */
__kernel void cfar_detect_slots(__global const real* power, ulong power_stride, __global const double* prefix,
                                ulong prefix_stride, __global const double* alpha, __global real* noise,
                                ulong noise_stride, __global uint* mask, ulong mask_stride, __global uint* status,
                                ulong status_stride, int n_s, int n_p, int guard_r, int train_r, int guard_d,
                                int train_d, int gate_first, int gate_last, mark_params mp,
                                __global const slot_entry* restrict slots) {
  const size_t s = (size_t)slots[get_global_id(1)].slot;
  cfar_detect_columns(power + s * power_stride, prefix + s * prefix_stride, alpha, noise + s * noise_stride,
                      mask + s * mask_stride, status + s * status_stride, n_s, n_p, guard_r, train_r, guard_d,
                      train_d, gate_first, gate_last, mp, (int)get_global_id(0) * 16);
}

/* Greatest-of CA-CFAR (cfar_type = "go"; host/dsp/cfar_variant_threshold.hpp
 * has the halves and the threshold). One range column per work-item, the
 * same row prefix sums: the lagging half is the window's range bins
 * [r - Wr, r - 1] over Doppler rows [-Wd, Wd] minus the guard's
 * [r - Gr, r - 1] over [-Gd, Gd], the leading half the mirror image, both
 * clipped at the range edges; mu = max of the two means (the one mean when
 * a half is empty). noise[d][r] = mu; P > alpha[r] mu marks the cell.
 * Grid (n_s, slots). */
inline double range_sum(__global const double* prefix, int d, int lo, int hi, int n_s) {
  return lo > hi ? 0.0 : window_sum(prefix, d, lo, hi, n_s);
}

inline void cfar_go_column(__global const real* power, __global const double* prefix, __global const double* alpha,
                           __global real* noise, __global uint* mask, int r, int n_s, int n_p, int guard_r,
                           int train_r, int guard_d, int train_d, mark_params mp) {
  const int wr = guard_r + train_r, wd = guard_d + train_d;
  const int lag_o = max(0, r - wr), lag_g = max(0, r - guard_r);
  const int lead_o = min(n_s - 1, r + wr), lead_g = min(n_s - 1, r + guard_r);
  const double n_lag = (double)(2 * wd + 1) * (r - lag_o) - (double)(2 * guard_d + 1) * (r - lag_g);
  const double n_lead = (double)(2 * wd + 1) * (lead_o - r) - (double)(2 * guard_d + 1) * (lead_g - r);
  const double a = alpha[r];
  double lag_outer = 0, lag_inner = 0, lead_outer = 0, lead_inner = 0;
  for (int j = -wd; j <= wd; ++j) {
    const int row = (j + n_p) % n_p;
    lag_outer += range_sum(prefix, row, lag_o, r - 1, n_s);
    lead_outer += range_sum(prefix, row, r + 1, lead_o, n_s);
  }
  for (int j = -guard_d; j <= guard_d; ++j) {
    const int row = (j + n_p) % n_p;
    lag_inner += range_sum(prefix, row, lag_g, r - 1, n_s);
    lead_inner += range_sum(prefix, row, r + 1, lead_g, n_s);
  }
  for (int d = 0; d < n_p; ++d) {
    const double m_lag = n_lag > 0 ? (lag_outer - lag_inner) / n_lag : 0.0;
    const double m_lead = n_lead > 0 ? (lead_outer - lead_inner) / n_lead : 0.0;
    const double mu = fmax(m_lag, m_lead);
    const real p = power[(size_t)d * n_s + r];
    noise[(size_t)d * n_s + r] = (real)mu;
    if ((double)p > a * mu) mark_detection(mask, d, r, n_p, n_s, mp);
    const int enter_o = (d + wd + 1) % n_p, leave_o = (d - wd + n_p) % n_p;
    const int enter_g = (d + guard_d + 1) % n_p, leave_g = (d - guard_d + n_p) % n_p;
    lag_outer += range_sum(prefix, enter_o, lag_o, r - 1, n_s) - range_sum(prefix, leave_o, lag_o, r - 1, n_s);
    lead_outer += range_sum(prefix, enter_o, r + 1, lead_o, n_s) - range_sum(prefix, leave_o, r + 1, lead_o, n_s);
    lag_inner += range_sum(prefix, enter_g, lag_g, r - 1, n_s) - range_sum(prefix, leave_g, lag_g, r - 1, n_s);
    lead_inner += range_sum(prefix, enter_g, r + 1, lead_g, n_s) - range_sum(prefix, leave_g, r + 1, lead_g, n_s);
  }
}

__kernel void cfar_go_slots(__global const real* power, ulong power_stride, __global const double* prefix,
                            ulong prefix_stride, __global const double* alpha, __global real* noise,
                            ulong noise_stride, __global uint* mask, ulong mask_stride, int n_s, int n_p, int guard_r,
                            int train_r, int guard_d, int train_d, int gate_first, int gate_last, mark_params mp,
                            __global const slot_entry* restrict slots) {
  const int r = gate_first + (int)get_global_id(0);
  if (r > gate_last || r >= n_s) return;
  const size_t s = (size_t)slots[get_global_id(1)].slot;
  cfar_go_column(power + s * power_stride, prefix + s * prefix_stride, alpha, noise + s * noise_stride,
                 mask + s * mask_stride, r, n_s, n_p, guard_r, train_r, guard_d, train_d, mp);
}

/* Ordered-statistic CFAR (cfar_type = "os"; Rohling 1983): the rank-th
 * smallest X_(k) of the N training cells of the CA window (same edge
 * policy), by a partial selection (Hoare's quickselect) over a private copy
 * of the cells, O(N) per cell on average; N <= SEMTA_OS_MAX_CELLS (the host
 * checks). table[r] = alpha H, table[n_s + r] = 1 / H and
 * rank[r] = k (host/dsp/cfar_variant_threshold.hpp): noise[d][r] = X_(k) / H,
 * the cell is marked when P > (alpha H) (X_(k) / H), i.e. P > alpha X_(k).
 * A non-finite power reaching a window sets SEMTA_STATUS_NONFINITE_NOISE.
 * Grid (number of tested range bins, slots), a work-item per range column. */
#define SEMTA_OS_MAX_CELLS 1024

inline real select_kth(real* v, int n, int k) {
  int lo = 0, hi = n - 1;
  while (lo < hi) {
    const real pivot = v[(lo + hi) >> 1];
    int i = lo, j = hi;
    while (i <= j) {
      while (v[i] < pivot) ++i;
      while (v[j] > pivot) --j;
      if (i <= j) {
        const real t = v[i];
        v[i] = v[j];
        v[j] = t;
        ++i;
        --j;
      }
    }
    if (k <= j) hi = j;
    else if (k >= i) lo = i;
    else return v[k];
  }
  return v[k];
}

inline void cfar_os_column(__global const real* power, __global const double* table, __global const int* rank,
                           __global real* noise, __global uint* mask, __global uint* status, int r, int n_s, int n_p,
                           int guard_r, int train_r, int guard_d, int train_d, mark_params mp) {
  const int wr = guard_r + train_r, wd = guard_d + train_d;
  const int ro0 = max(0, r - wr), ro1 = min(n_s - 1, r + wr);
  const double a = table[r], inv_h = table[n_s + r];
  const int k = rank[r] - 1;
  real cells[SEMTA_OS_MAX_CELLS];
  for (int d = 0; d < n_p; ++d) {
    int n = 0;
    bool finite = true;
    for (int j = -wd; j <= wd; ++j) {
      __global const real* row = power + (size_t)((d + j + n_p) % n_p) * n_s;
      const bool guard_row = j >= -guard_d && j <= guard_d;
      for (int rr = ro0; rr <= ro1; ++rr) {
        if (guard_row && rr >= r - guard_r && rr <= r + guard_r) continue;
        const real v = row[rr];
        finite = finite && isfinite(v);
        cells[n++] = v;
      }
    }
    if (!finite) {
      atomic_or(status, SEMTA_STATUS_NONFINITE_NOISE);
      continue;
    }
    const double mu = (double)select_kth(cells, n, k) * inv_h;
    const real p = power[(size_t)d * n_s + r];
    noise[(size_t)d * n_s + r] = (real)mu;
    if ((double)p > a * mu) mark_detection(mask, d, r, n_p, n_s, mp);
  }
}

__kernel void cfar_os_slots(__global const real* power, ulong power_stride, __global const double* table,
                            __global const int* rank, __global real* noise, ulong noise_stride, __global uint* mask,
                            ulong mask_stride, __global uint* status, ulong status_stride, int n_s, int n_p,
                            int guard_r, int train_r, int guard_d, int train_d, int gate_first, int gate_last,
                            mark_params mp, __global const slot_entry* restrict slots) {
  const int r = gate_first + (int)get_global_id(0);
  if (r > gate_last || r >= n_s) return;
  const size_t s = (size_t)slots[get_global_id(1)].slot;
  cfar_os_column(power + s * power_stride, table, rank, noise + s * noise_stride, mask + s * mask_stride,
                 status + s * status_stride, r, n_s, n_p, guard_r, train_r, guard_d, train_d, mp);
}
