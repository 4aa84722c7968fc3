/* range_doppler.cl: the element-wise stages around the range and Doppler
 * FFTs of the channel cube [pulse][channel][n_fft] (host/core/cube_layout.hpp).
 *
 * spectrum_multiply (range processing, between the forward and inverse range
 * FFTs): X[p][c][f] *= H[f] w_d[p], with H = conj(FFT(w_r h)) / n_fft the
 * matched filter of the r_win-windowed transmit pulse h (correlation by FFT:
 * y[m] = sum_n x[n + m] conj(w_r[n] h[n]) = IFFT(X conj(H')) / n_fft), the
 * inverse FFT's 1/n_fft folded in, and the d_win Doppler window weight of
 * the pulse folded in too (windowing before or after the linear range
 * filter is the same), which saves a pass over the cube.
 *
 * power_cross (after the Doppler FFT along pulses): for Doppler bin d,
 * fftshifted to row dd = (d + floor(n_p/2)) mod n_p so that row n_p/2 is zero
 * Doppler, and range bin r < n_s:
 *   power[dd][r] = |sum|^2,  cross[dd][r] = Re(delta conj(sum))   (monopulse ratio = cross / power).
 * accumulate != 0 adds into the arrays instead (incoherent integration over
 * the frame's CPIs); the first CPI of a frame writes. A non-finite power
 * sets SEMTA_STATUS_NONFINITE_POWER (chain_abi.h; the host raises an error).
 * keep_sum != 0 (sparse monopulse, sparse_monopulse.cl) also stores the sum
 * beam's complex value in sum_spectra[sum_offset + dd * n_s + r].
 * Grids: spectrum_multiply (n_fft / 16, n_p * channels, slabs);
 * power_cross_slots (n_s, n_p, slots in the table): the slots of a slot table
 * in one launch (one slot at stride 0 for a single run).
 * slabs: a batched campaign's cubes back to back, slab_reals reals apart
 * (engine/batch_run.hpp); one cube is slabs = 1.
 */
#include "chain_abi.h"
#include "complex16.h"

__kernel void spectrum_multiply(__global real* cube, __global const real* filter, __global const real* doppler_window,
                                int n_fft, int channels, ulong slab_reals) {
  const int f0 = (int)get_global_id(0) * LANES;
  const int row = (int)get_global_id(1); /* p * channels + c */
  if (f0 >= n_fft) return;
  const real w = doppler_window[row / channels];
  __global real* x = cube + (size_t)get_global_id(2) * (size_t)slab_reals + 2 * ((size_t)row * n_fft + f0);
  realv xr, xi, hr, hi;
  load_complex16(x, &xr, &xi);
  load_complex16(filter + 2 * f0, &hr, &hi);
  hr *= w;
  hi *= w;
  store_complex16(x, xr * hr - xi * hi, xr * hi + xi * hr);
}

/* One cell (r, dd) of one slot's cube (power_cross_slots): every slot gets
 * the very operations of its cube alone. */
inline void power_cross_cell(__global const real2* cube, __global real* power, __global real* cross,
                             __global uint* status, int r, int dd, int n_s, int n_fft, int n_p, int channels,
                             int accumulate, __global real2* sum_spectra, int keep_sum) {
  const int d = (dd + n_p - n_p / 2) % n_p; /* FFT bin shown in row dd */
  const size_t base = (size_t)d * (size_t)channels * (size_t)n_fft + (size_t)r;
  const real2 s = cube[base];
  const real pw = s.x * s.x + s.y * s.y;
  const size_t out = (size_t)dd * (size_t)n_s + (size_t)r;
  if (!isfinite(pw)) atomic_or(status, SEMTA_STATUS_NONFINITE_POWER);
  if (keep_sum) sum_spectra[out] = s;
  if (accumulate) power[out] += pw;
  else power[out] = pw;
  if (channels > 1) {
    const real2 dl = cube[base + (size_t)n_fft];
    const real x = dl.x * s.x + dl.y * s.y; /* Re(delta conj(sum)) */
    if (accumulate) cross[out] += x;
    else cross[out] = x;
  }
}

/* power_cross of every slot in `slots` (chain_abi.h slot_entry; grid z = entry):
 * slot s's cube at cube + s cube_stride, its power/cross planes at
 * s out_stride + (incoherent ? incoherent_plane : binary_plane), its status
 * word at s status_stride, its kept sum beams at s sum_stride + entry.offset;
 * SEMTA_SLOT_ACCUMULATE adds into the incoherent sums. Strides in elements.
 * use_table = 0 (a single run): one slot, slot 0, whose flags and kept-sum
 * offset are one_flags and one_offset; the table is not read, so the
 * work-items see kernel arguments only (a per-item load of the entry made
 * the launch 1.4x slower on PoCL) and nothing is uploaded per CPI. */
__kernel void power_cross_slots(__global const real2* cube, ulong cube_stride, __global real* power,
                                __global real* cross, ulong out_stride, ulong binary_plane, ulong incoherent_plane,
                                __global uint* status, ulong status_stride, int n_s, int n_fft, int n_p,
                                int channels, __global real2* sum_spectra, ulong sum_stride, int keep_sum,
                                __global const slot_entry* restrict slots, int use_table, uint one_flags,
                                uint one_offset) {
  const int r = (int)get_global_id(0);
  const int dd = (int)get_global_id(1);
  if (r >= n_s) return;
  if (!use_table) {
    const size_t plane = (one_flags & SEMTA_SLOT_INCOHERENT) ? incoherent_plane : binary_plane;
    power_cross_cell(cube, power + plane, cross + plane, status, r, dd, n_s, n_fft, n_p, channels,
                     (one_flags & SEMTA_SLOT_ACCUMULATE) ? 1 : 0, sum_spectra + one_offset, keep_sum);
    return;
  }
  const slot_entry e = slots[get_global_id(2)];
  const size_t s = (size_t)e.slot;
  const size_t plane = s * out_stride + ((e.flags & SEMTA_SLOT_INCOHERENT) ? incoherent_plane : binary_plane);
  power_cross_cell(cube + s * cube_stride, power + plane, cross + plane, status + s * status_stride, r, dd, n_s,
                   n_fft, n_p, channels, (e.flags & SEMTA_SLOT_ACCUMULATE) ? 1 : 0,
                   sum_spectra + s * sum_stride + e.offset, keep_sum);
}

/* pulse_canceller (MTI, between range compression and the Doppler FFT; the
 * chain runs it only when radar.mti != "none"): along slow time, for every
 * channel c and fast-time bin f of the range-compressed cube,
 *   y[p] = g w[p] sum_{k=0}^{L} c_k x[p + k],  p < n_p - L;  y[p] = 0 beyond,
 * with the binomial weights c = [1, -1] (two-pulse, L = 1) or [1, -2, 1]
 * (three-pulse, L = 2) (Richards, Fundamentals of Radar Signal Processing,
 * 2nd ed., sec. 5.2), g = 1 / sqrt(sum c_k^2) (1/sqrt(2), 1/sqrt(6)) so that
 * white noise keeps its power, and w the d_win Doppler window of the n_p - L
 * output pulses (spectrum_multiply then weights with ones: the window acts on
 * the canceller's output, not its input). The last L pulses are zero-filled
 * so the Doppler FFT keeps its n_p points. In place: a work-item owns one
 * (channel, bin) column and walks p upwards, reading x[p .. p + L] before
 * writing y[p]. Grid (n_fft, channels, slabs), slabs slab_reals reals apart. */
__kernel void pulse_canceller(__global real2* cube, __global const real* window, int n_fft, int channels, int n_p,
                              int order, ulong slab_reals) {
  const int f = (int)get_global_id(0), c = (int)get_global_id(1);
  if (f >= n_fft) return;
  __global real2* x = cube + (size_t)get_global_id(2) * (size_t)(slab_reals / 2) + (size_t)c * n_fft + f;
  const size_t pulse = (size_t)channels * n_fft;
  const real g = order == 1 ? (real)0.70710678118654752 : (real)0.40824829046386302;
  for (int p = 0; p + order < n_p; ++p) {
    const real2 a = x[p * pulse], b = x[(p + 1) * pulse];
    const real2 y = order == 1 ? a - b : a - (real)2 * b + x[(p + 2) * pulse];
    x[p * pulse] = y * (g * window[p]);
  }
  for (int p = max(0, n_p - order); p < n_p; ++p) x[p * pulse] = (real2)(0);
}
