/* fixed_point_adc.cl: the ADC of the fixed-point chain, one per beamformed
 * channel (sum, difference: the analogue monopulse comparator precedes it).
 *
 *   code = clamp(round(g x), -2^(B-1), 2^(B-1) - 1)     per I/Q component
 *   q    = requantise(code, B - 1 - Fd) into the data format (W, Fd)
 * round is rint (nearest) or floor (truncate); g is the receiver gain that
 * puts the noise at adc_noise_dbfs (host/dsp/fixed_point_tables.hpp). The ADC
 * clips whatever the overflow option; a clip counts as an overflow of stage
 * 0. The product g x is one IEEE multiply in `real` (fp32, or fp64 with
 * -DSEMTA_DOUBLE=1), the model does the same. Non-finite input becomes 0 and
 * sets status bit 0.
 * In: the float channel cube [pulse][channel][src_row]; out: the integer
 * cube [pulse][channel][N] (re, im int32), zero beyond n_s (the range FFT's
 * padding). Grid (N, n_p * channels).
 */
#include "precision.h"
#include "fixed_point.h"

__kernel void fxp_adc(__global const real* x, __global int* out, __global uint* counters, __global uint* status,
                      int src_row, int n_s, int n, int rows, real gain, int adc_bits, int data_word,
                      int data_fraction, int mode) {
  const int i = (int)get_global_id(0), row = (int)get_global_id(1);
  if (i >= n || row >= rows) return;
  __global int* o = out + 2 * ((size_t)row * n + i);
  if (i >= n_s) {
    o[0] = 0;
    o[1] = 0;
    return;
  }
  const real hi = (real)((1L << (adc_bits - 1)) - 1), lo = -(real)(1L << (adc_bits - 1));
  uint ovf = 0;
  for (int part = 0; part < 2; ++part) {
    const real v = x[2 * ((size_t)row * src_row + i) + part] * gain;
    real code = 0;
    if (isfinite(v)) code = (mode & FXP_TRUNCATE) ? floor(v) : rint(v);
    else atomic_or(status, 1u);
    if (code > hi || code < lo) {
      ++ovf;
      code = clamp(code, lo, hi);
    }
    o[part] = (int)fxp_requant((long)code, adc_bits - 1 - data_fraction, data_word, mode, &ovf);
  }
  fxp_count(counters, 0, ovf);
}
