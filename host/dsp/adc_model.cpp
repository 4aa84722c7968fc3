#include "dsp/adc_model.hpp"

namespace semta::dsp {

double adc_gain(const FixedPointConfig& c, const sim::RadarParameters& radar) {
  const double sigma = std::sqrt(radar.n_ant * radar.noise_power_w / 2);
  return std::ldexp(1.0, c.adc_bits - 1) * std::pow(10.0, c.adc_noise_dbfs / 20) / sigma;
}

}  // namespace semta::dsp
