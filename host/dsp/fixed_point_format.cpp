#include "dsp/fixed_point_format.hpp"

namespace semta::dsp {

FixedPointConfig fixed_point_config(const scenario::FixedPointSetup& s) {
  FixedPointConfig c;
  c.adc_bits = s.adc_bits;
  c.adc_noise_dbfs = s.adc_noise_dbfs;
  c.filter = {s.range_filter_word, s.range_filter_fraction};
  c.data = {s.fft_data_word, s.fft_data_fraction};
  c.twiddle = {s.fft_twiddle_word, s.fft_twiddle_fraction};
  c.power = {s.power_word, s.power_fraction};
  c.cfar_sum = {s.cfar_sum_word, s.cfar_sum_fraction};
  c.rounding = s.rounding == scenario::FxpRoundingChoice::truncate ? FxpRounding::truncate : FxpRounding::nearest;
  c.overflow = s.overflow == scenario::FxpOverflowChoice::wrap ? FxpOverflow::wrap : FxpOverflow::saturate;
  c.scaling = s.fft_scaling == scenario::FxpScalingChoice::per_stage ? FftScaling::per_stage : FftScaling::block_floating_point;
  return c;
}

}  // namespace semta::dsp
