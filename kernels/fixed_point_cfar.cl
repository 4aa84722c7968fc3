/* fixed_point_cfar.cl: 2D cell-averaging CFAR on the integer power cube
 * [doppler][range] (fftshifted rows), in integers throughout.
 *
 * The window is cfar.cl's: training cells are the (2 Wd + 1) x (2 Wr + 1)
 * box minus the (2 Gd + 1) x (2 Gr + 1) guard box, Doppler circular, range
 * clipped at the cube edges (N[r] cells). For the cell under test (d, r):
 *   S   = sum of the training cells' P, exact (ulong: N 2^32 << 2^64)
 *   S_q = rq_u(S, Fp - Fs, Ws)                     (CFAR sum format; overflows count to stage 4)
 *   hit = P 2^(20 + Fs - Fp) > (alpha[r]/N[r])_q S_q   compared exactly in integers, where
 *         (alpha/N)_q = round(alpha/N 2^20) (host/dsp/fixed_point_tables.hpp; alpha as cfar.cl's,
 *         Richards eq. 6.111 and its Gamma(K) form for incoherent sums)
 * The box sum comes from exact row prefix sums (fxp_cfar_prefix), so its
 * value does not depend on the order of the additions: the model sums the
 * box directly and agrees bit for bit. Only range bins in [gate_first,
 * gate_last] are tested; detections go into the hit mask through
 * detection_mark.h (range-migration extension as the float chain); the noise
 * estimate S_q 2^-Fs / N[r] goes out dequantised (noise_scale = 2^Fp power_scale).
 * fxp_cfar_detect takes 8 neighbouring range columns per work-item (ulong8
 * lanes) and slides the Doppler window down them with running box sums, as
 * cfar.cl does: exact in integers, so the same S whatever the order. Columns
 * near the range edges or the gates (clipped windows) go one cell at a time.
 * Grids: prefix (n_p); detect (ceil(n_s / 8)).
 */
#include "precision.h"
#include "detection_mark.h"
#include "fixed_point.h"

#pragma OPENCL EXTENSION cl_khr_fp64 : enable

__kernel void fxp_cfar_prefix(__global const uint* power, __global ulong* prefix, int n_s, int n_p) {
  const int d = (int)get_global_id(0);
  if (d >= n_p) return;
  __global const uint* row = power + (size_t)d * n_s;
  __global ulong* out = prefix + (size_t)d * (n_s + 1);
  ulong carry = 0;
  out[0] = 0;
  for (int r = 0; r < n_s; ++r) {
    carry += row[r];
    out[r + 1] = carry;
  }
}

inline ulong box(__global const ulong* prefix, int d, int lo, int hi, int n_s) {
  __global const ulong* row = prefix + (size_t)d * (n_s + 1);
  return row[hi + 1] - row[lo];
}

/* One cell the plain way (clipped windows). */
inline void fxp_cfar_cell(__global const uint* power, __global const ulong* prefix, __global const uint* scale,
                          __global const int* cells, __global uint* sums, __global real* noise, __global uint* mask,
                          uint* ovf, int r, int d, int n_s, int n_p, int guard_r, int train_r, int guard_d,
                          int train_d, int power_fraction, int sum_word, int sum_fraction, int scale_fraction,
                          int mode, double noise_scale, mark_params mp) {
  const int wr = guard_r + train_r, wd = guard_d + train_d;
  const int ro0 = max(0, r - wr), ro1 = min(n_s - 1, r + wr);
  const int rg0 = max(0, r - guard_r), rg1 = min(n_s - 1, r + guard_r);
  ulong outer = 0, inner = 0;
  for (int j = -wd; j <= wd; ++j) outer += box(prefix, ((d + j) % n_p + n_p) % n_p, ro0, ro1, n_s);
  for (int j = -guard_d; j <= guard_d; ++j) inner += box(prefix, ((d + j) % n_p + n_p) % n_p, rg0, rg1, n_s);
  const ulong sq = fxp_requant_u(outer - inner, power_fraction - sum_fraction, sum_word, mode, ovf);
  const ulong threshold = sq * (ulong)scale[r];
  const ulong p = power[(size_t)d * n_s + r];
  const int k = scale_fraction + sum_fraction - power_fraction;
  const bool hit = k >= 0 ? p > (threshold >> min(k, 63)) : (p > 0 && ((p - 1) >> min(-k, 63)) >= threshold);
  const size_t cell = (size_t)d * n_s + r;
  sums[cell] = (uint)sq;
  noise[cell] = (real)((double)sq * noise_scale / (double)cells[r]);
  if (hit) mark_detection(mask, d, r, n_p, n_s, mp);
}

inline ulong8 box8(__global const ulong* prefix, int d, int lo, int hi, int n_s) {
  __global const ulong* row = prefix + (size_t)d * (n_s + 1);
  return vload8(0, row + hi + 1) - vload8(0, row + lo);
}

#if defined(SEMTA_DOUBLE) && SEMTA_DOUBLE
#define STORE_NOISE8(v, ptr) vstore8(v, 0, ptr)
#else
#define STORE_NOISE8(v, ptr) vstore8(convert_float8(v), 0, ptr)
#endif

__kernel void fxp_cfar_detect(__global const uint* power, __global const ulong* prefix, __global const uint* scale,
                              __global const int* cells, __global uint* sums, __global real* noise,
                              __global uint* mask, __global uint* counters, int n_s, int n_p, int guard_r,
                              int train_r, int guard_d, int train_d, int gate_first, int gate_last,
                              int power_fraction, int sum_word, int sum_fraction, int scale_fraction, int mode,
                              double noise_scale, mark_params mp) {
  const int r0 = (int)get_global_id(0) * 8;
  if (r0 >= n_s || r0 + 7 < gate_first || r0 > gate_last) return;
  const int wr = guard_r + train_r, wd = guard_d + train_d;
  const int first = max(r0, gate_first), last = min(min(r0 + 7, gate_last), n_s - 1);
  if (first != r0 || last != r0 + 7 || r0 - wr < 0 || r0 + 7 + wr > n_s - 1) {
    uint ovf = 0;
    for (int r = first; r <= last; ++r)
      for (int d = 0; d < n_p; ++d)
        fxp_cfar_cell(power, prefix, scale, cells, sums, noise, mask, &ovf, r, d, n_s, n_p, guard_r, train_r,
                      guard_d, train_d, power_fraction, sum_word, sum_fraction, scale_fraction, mode, noise_scale,
                      mp);
    fxp_count(counters, 4, ovf);
    return;
  }
  const int ro0 = r0 - wr, ro1 = r0 + wr, rg0 = r0 - guard_r, rg1 = r0 + guard_r;
  const ulong8 sc = convert_ulong8(vload8(0, scale + r0));
  const double8 n_cells = convert_double8(vload8(0, cells + r0));
  const int k = scale_fraction + sum_fraction - power_fraction;
  ulong8 outer = 0, inner = 0;
  for (int j = -wd; j <= wd; ++j) outer += box8(prefix, ((j % n_p) + n_p) % n_p, ro0, ro1, n_s);
  for (int j = -guard_d; j <= guard_d; ++j) inner += box8(prefix, ((j % n_p) + n_p) % n_p, rg0, rg1, n_s);
  /* The rows entering and leaving the windows as d moves on, mod n_p. */
  int enter_o = (wd + 1) % n_p, leave_o = ((-wd % n_p) + n_p) % n_p;
  int enter_g = (guard_d + 1) % n_p, leave_g = ((-guard_d % n_p) + n_p) % n_p;
  long8 ovf = 0;
  for (int d = 0; d < n_p; ++d) {
    const ulong8 sq = fxp_requant_u8(outer - inner, power_fraction - sum_fraction, sum_word, mode, &ovf);
    const ulong8 threshold = sq * sc;
    const ulong8 p = convert_ulong8(vload8(0, power + (size_t)d * n_s + r0));
    const long8 hit = k >= 0 ? p > (threshold >> (ulong)min(k, 63))
                             : (p > 0) & (((p - 1) >> (ulong)min(-k, 63)) >= threshold);
    const size_t cell = (size_t)d * n_s + r0;
    vstore8(convert_uint8(sq), 0, sums + cell);
    STORE_NOISE8(convert_double8(sq) * noise_scale / n_cells, noise + cell);
    if (any(hit)) {
      long lanes[8];
      vstore8(hit, 0, lanes);
      for (int i = 0; i < 8; ++i)
        if (lanes[i]) mark_detection(mask, d, r0 + i, n_p, n_s, mp);
    }
    outer += box8(prefix, enter_o, ro0, ro1, n_s) - box8(prefix, leave_o, ro0, ro1, n_s);
    inner += box8(prefix, enter_g, rg0, rg1, n_s) - box8(prefix, leave_g, rg0, rg1, n_s);
    enter_o = enter_o + 1 == n_p ? 0 : enter_o + 1;
    leave_o = leave_o + 1 == n_p ? 0 : leave_o + 1;
    enter_g = enter_g + 1 == n_p ? 0 : enter_g + 1;
    leave_g = leave_g + 1 == n_p ? 0 : leave_g + 1;
  }
  const long4 t = ovf.lo + ovf.hi;
  fxp_count(counters, 4, (uint)(t.s0 + t.s1 + t.s2 + t.s3));
}
