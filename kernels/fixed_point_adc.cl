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
 * padding). One row per work-item, 8 samples (16 components: the rule is
 * the same for I and Q) at a time in lanes; the row's last n_s % 8 samples
 * one by one. Grid: n_p * channels.
 */
#include "precision.h"
#include "fixed_point.h"

#if defined(SEMTA_DOUBLE) && SEMTA_DOUBLE
typedef double16 real16;
typedef long16 real16_mask;
#else
typedef float16 real16;
typedef int16 real16_mask;
#endif

/* One sample the plain way; returns its overflows. */
inline uint fxp_adc_sample(__global const real* x, __global int* o, __global uint* status, real gain, real hi,
                           real lo, int adc_bits, int data_word, int data_fraction, int mode) {
  uint ovf = 0;
  for (int part = 0; part < 2; ++part) {
    const real v = x[part] * gain;
    real code = 0;
    if (isfinite(v)) code = (mode & FXP_TRUNCATE) ? floor(v) : rint(v);
    else atomic_or(status, 1u);
    if (code > hi || code < lo) {
      ++ovf;
      code = clamp(code, lo, hi);
    }
    o[part] = (int)fxp_requant((long)code, adc_bits - 1 - data_fraction, data_word, mode, &ovf);
  }
  return ovf;
}

__kernel void fxp_adc(__global const real* x, __global int* out, __global uint* counters, __global uint* status,
                      int src_row, int n_s, int n, int rows, real gain, int adc_bits, int data_word,
                      int data_fraction, int mode) {
  const int row = (int)get_global_id(0);
  if (row >= rows) return;
  __global const real* in = x + 2 * (size_t)row * (size_t)src_row;
  __global int* o = out + 2 * (size_t)row * (size_t)n;
  const real hi = (real)((1L << (adc_bits - 1)) - 1), lo = -(real)(1L << (adc_bits - 1));
  const int shift = adc_bits - 1 - data_fraction;
  long16 ovf = 0;
  real16_mask bad = 0;
  int i = 0;
  for (; i + 8 <= n_s; i += 8) {
    const real16 v = vload16(0, in + 2 * i) * gain;
    const real16_mask finite = isfinite(v);
    bad |= ~finite;
    real16 code = (mode & FXP_TRUNCATE) ? floor(v) : rint(v);
    code = select((real16)0, code, finite);
    ovf -= convert_long16((code > hi) | (code < lo));
    code = clamp(code, lo, hi);
    vstore16(convert_int16(fxp_requant16(convert_long16(code), shift, data_word, mode, &ovf)), 0, o + 2 * i);
  }
  uint tail = 0;
  for (; i < n_s; ++i)
    tail += fxp_adc_sample(in + 2 * i, o + 2 * i, status, gain, hi, lo, adc_bits, data_word, data_fraction, mode);
  for (; i < n; ++i) vstore2((int2)0, i, o);
  if (any(bad)) atomic_or(status, 1u);
  long8 t = ovf.lo + ovf.hi;
  fxp_count(counters, 0, tail + (uint)(t.s0 + t.s1 + t.s2 + t.s3 + t.s4 + t.s5 + t.s6 + t.s7));
}
