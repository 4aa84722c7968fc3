/* echo_synthesis.cl: the noise-free receive signal of one CPI.
 *
 * For table t (an element on the per-element path, the phase centre on the
 * factorised path), pulse p and fast-time sample n (t_n = n / f_s):
 *
 *   s[t][p][n] = C[n] * sum_s A_s exp(j 2 pi (psi0_s + dpsi_s (n - n0_s)))   for n0_s <= n < n1_s
 *
 * which is the sum over scatterers of A exp(-j 2 pi f_c tau) exp(j 2 pi f_D t_n) u(t_n - tau)
 * (host/sim/echo_model.hpp) split as
 *   phase(n) = pi k (n / f_s)^2            common chirp term, C[n] = exp(j pi k (n/f_s)^2), one table
 *            + 2 pi (psi0 + dpsi (n - n0)) the scatterer's anchor phase and per-sample step,
 * with the large parts (f_c tau ~ 1e5..1e7 cycles) reduced in double on the
 * host (host/sim/echo_table.cpp).
 *
 * Evaluation. A work-item makes BLOCKS blocks of LANES = 16 consecutive
 * samples as 16-lane vectors (fastmath.h). For each scatterer it evaluates
 * the phase exactly once, at its first block: dpsi = dpsi_hi + dpsi_lo with
 * dpsi_hi holding 12 significant bits, so dpsi_hi * k is exact in fp32 for
 * k < 4096 and reduces mod 1 exactly (a Cody-Waite split) and the argument
 * reaching cis is below 2 cycles with error ~1e-7 cycles at any range. The
 * following blocks come from the complex recurrence z_{b+1} = z_b W,
 * W = exp(j 2 pi 16 dpsi) computed in double on the host: at most BLOCKS-1
 * fp32 products, ~2e-7 relative, re-anchored at every work-item.
 *
 * Work skipping: window[t][p] = [first, end) is the union of the scatterers'
 * sample windows for the pulse; work-items outside it write zeros and do
 * nothing else, a scatterer whose window misses the work-item's samples
 * costs two scalar compares, and lane masks are applied only in blocks the
 * scatterer covers partly.
 *
 * Table: one buffer (uchar) holding, at the byte offsets passed in,
 *   first[M], end[M] (int), window[T n_p] (int2),
 *   amp[M] (sqrt W), psi0[M], dpsi_hi[M], dpsi_lo[M] (cycles), w_re[M], w_im[M] (real)
 * with entry m = (t * n_p + p) * n_scat + s.
 * Grid: (n_s_pad / (16 BLOCKS) rounded up, n_p, tables); rows are n_s_pad =
 * n_s rounded up to 16 (the padding is written as zeros).
 * The one kernel, synthesize_echo_slots, runs this for the slots of a slot
 * table (dsp/device_chain.hpp; one slot at stride 0 for a single run),
 * grid z = slot entry x table.
 * Compile-time: BLOCKS (default SEMTA_SYNTHESIS_BLOCKS of chain_abi.h, 4).
 */
#include "chain_abi.h"
#include "complex16.h"
#include "fastmath.h"

#ifndef BLOCKS
#define BLOCKS SEMTA_SYNTHESIS_BLOCKS
#endif

/* Work-item (x, p, t) of one slot's CPI (synthesize_echo_slots). */
inline void synthesize_item(__global const uchar* table, uint off_first, uint off_end, uint off_window, uint off_amp,
                            uint off_psi0, uint off_hi, uint off_lo, uint off_wre, uint off_wim,
                            __global const real* chirp, __global real* signal, int n_s_pad, int n_p, int n_scat,
                            int x, int p, int t) {
  __global const int* first = (__global const int*)(table + off_first);
  __global const int* end = (__global const int*)(table + off_end);
  __global const int2* window = (__global const int2*)(table + off_window);
  __global const real* amp = (__global const real*)(table + off_amp);
  __global const real* psi0 = (__global const real*)(table + off_psi0);
  __global const real* dpsi_hi = (__global const real*)(table + off_hi);
  __global const real* dpsi_lo = (__global const real*)(table + off_lo);
  __global const real* w_re = (__global const real*)(table + off_wre);
  __global const real* w_im = (__global const real*)(table + off_wim);

  const int start = x * LANES * BLOCKS;
  if (start >= n_s_pad) return;
  const int stop = min(start + LANES * BLOCKS, n_s_pad);
  const int tp = t * n_p + p;
  const int2 win = window[tp];
  realv acc_re[BLOCKS], acc_im[BLOCKS];
  for (int b = 0; b < BLOCKS; ++b) acc_re[b] = acc_im[b] = (realv)(0);

  if (start < win.y && stop > win.x) {
    const int base = tp * n_scat;
    for (int s = 0; s < n_scat; ++s) {
      const int m = base + s;
      const int f = first[m], e = end[m];
      if (start >= e || stop <= f) continue;
      /* first block of this work-item that the scatterer reaches */
      const int b0 = max(0, (f - start) / LANES);
      const int n0 = start + b0 * LANES;
      const realv k = convert_realv(n0 - f + LANE_INDEX);
      realv whole = dpsi_hi[m] * k; /* exact */
      whole = frac_centered_v(whole); /* exact */
      realv zr, zi;
      cis_cycles_v(psi0[m] + whole + dpsi_lo[m] * k, &zr, &zi);
      const real a = amp[m], wr = w_re[m], wi = w_im[m];
      zr *= a;
      zi *= a;
      for (int b = b0; b < BLOCKS; ++b) {
        const int nb = start + b * LANES;
        if (nb >= e) break;
        if (nb >= f && nb + LANES <= e) {
          acc_re[b] += zr;
          acc_im[b] += zi;
        } else {
          const int16 n = nb + LANE_INDEX;
          const int16 inside = (n >= f) & (n < e);
          acc_re[b] += select((realv)(0), zr, MASK_OF(inside));
          acc_im[b] += select((realv)(0), zi, MASK_OF(inside));
        }
        const realv nr = zr * wr - zi * wi;
        zi = zr * wi + zi * wr;
        zr = nr;
      }
    }
  }
  for (int b = 0; b < BLOCKS; ++b) {
    const int nb = start + b * LANES;
    if (nb >= n_s_pad) break;
    /* times the chirp table, interleaved complex */
    realv cr, ci;
    load_complex16(chirp + 2 * nb, &cr, &ci);
    const realv re = acc_re[b] * cr - acc_im[b] * ci;
    const realv im = acc_re[b] * ci + acc_im[b] * cr;
    const size_t out = ((size_t)tp * (size_t)n_s_pad + (size_t)nb) * 2;
    store_complex16(signal + out, re, im);
  }
}

/* synthesize_echo of every slot in `slots` (chain_abi.h slot_entry): grid z =
 * entry * tables + t; slot s's packed table at table + s table_stride
 * (bytes; the same layout, hence the same offsets, for every slot of one
 * scene shape) and its signal at signal + s signal_stride (reals). */
__kernel void synthesize_echo_slots(__global const uchar* table, ulong table_stride, uint off_first, uint off_end,
                                    uint off_window, uint off_amp, uint off_psi0, uint off_hi, uint off_lo,
                                    uint off_wre, uint off_wim, __global const real* chirp, __global real* signal,
                                    ulong signal_stride, int n_s_pad, int n_p, int n_scat, int tables,
                                    __global const slot_entry* restrict slots) {
  const int z = (int)get_global_id(2);
  const size_t s = (size_t)slots[z / tables].slot;
  synthesize_item(table + s * table_stride, off_first, off_end, off_window, off_amp, off_psi0, off_hi, off_lo, off_wre,
                  off_wim, chirp, signal + s * signal_stride, n_s_pad, n_p, n_scat, (int)get_global_id(0),
                  (int)get_global_id(1), z % tables);
}
