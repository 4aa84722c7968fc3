/* sparse_monopulse.cl: the difference beam's range-Doppler value at the
 * declared cells of a frame only, and the monopulse cross term there
 * (simulation.difference_beam = "sparse"; host/dsp/sparse_monopulse.hpp).
 *
 * The difference beam x_k[p][n] of CPI k (receiver noise included, the
 * beamformer's Philox numbers) stays on the device; for a declared cell
 * (row dd, range bin r), Doppler FFT bin d = (dd + n_p - n_p/2) mod n_p:
 *
 *   y_k[p] = w_d[p] sum_{n=0}^{min(L, n_s - r) - 1} x_k[p][r + n] g[n],    g[n] = conj(w_r[n] h[n])
 *   D_k    = sum_{p=0}^{n_p-1} y_k[p] exp(-j 2 pi p d / n_p)
 *   cross  = sum_k Re(D_k conj(S_k))
 *
 * S_k is the sum beam's value at the cell after the FFTs (power_cross keeps
 * it). y_k is the full path's range compression (range_doppler.cl) in direct
 * form: FFT correlation with n_fft >= n_s + L - 1 and the padding zero is the
 * linear correlation, and x is zero past n_s (host/dsp/waveform.hpp); D_k is
 * the Doppler FFT's bin d. So cross is the full path's cross cube (summed
 * over the frame's CPIs for incoherent frames) at that cell, to fp32 rounding.
 *
 * Cost: L n_p + n_p complex multiply-adds per cell and CPI against the full
 * path's two FFTs over all n_p x n_fft bins of the difference channel.
 *
 * difference_range_taps grid (n_p, count * slots): one pulse of one (cell, CPI).
 * doppler_cross grid (count): one cell, summing its slots in CPI order.
 */
#include "precision.h"

__kernel void difference_range_taps(__global const real2* difference, __global const real2* taps,
                                    __global const real* doppler_window, __global const uint* cells,
                                    __global real2* partial, int n_s, int n_s_pad, int n_p, int taps_len, int count,
                                    int first_slot, int slots) {
  const int p = (int)get_global_id(0);
  const int j = (int)get_global_id(1); /* cell * slots + slot */
  if (p >= n_p || j >= count * slots) return;
  const int r = (int)(cells[j / slots] % (uint)n_s);
  const int slot = first_slot + j % slots;
  __global const real2* x = difference + ((size_t)slot * (size_t)n_p + (size_t)p) * (size_t)n_s_pad + (size_t)r;
  const int end = min(taps_len, n_s - r);
  real2 acc = (real2)(0, 0);
  for (int n = 0; n < end; ++n) acc += cmul(x[n], taps[n]);
  partial[(size_t)j * (size_t)n_p + (size_t)p] = acc * doppler_window[p];
}

__kernel void doppler_cross(__global const real2* partial, __global const real2* sum_spectra,
                            __global const uint* cells, __global real* cross, int n_s, int n_p, int count,
                            int first_slot, int slots) {
  const int i = (int)get_global_id(0);
  if (i >= count) return;
  const uint cell = cells[i];
  const int dd = (int)(cell / (uint)n_s);
  const int d = (dd + n_p - n_p / 2) % n_p; /* FFT bin shown in row dd */
  const size_t cube = (size_t)n_p * (size_t)n_s;
  real total = 0;
  for (int s = 0; s < slots; ++s) {
    __global const real2* y = partial + ((size_t)i * (size_t)slots + (size_t)s) * (size_t)n_p;
    real2 D = (real2)(0, 0);
    for (int p = 0; p < n_p; ++p) {
      const int k = (p * d) % n_p; /* exact twiddle index */
      D += cmul(y[p], cis_cycles(-(real)k / (real)n_p));
    }
    const real2 S = sum_spectra[(size_t)(first_slot + s) * cube + cell];
    total += D.x * S.x + D.y * S.y; /* Re(D conj(S)) */
  }
  cross[i] = total;
}
