#pragma once
// The ADC of the fixed-point chain on the host, one I/Q component at a time:
// the rule of kernels/fixed_point_adc.cl (and of the bit-true model,
// dsp/reference/fixed_point_reference.cpp), so that save_sigmf can record
// the codes the chain's ADC makes (ci16_le / ci32_le with semta:adc_scale).
//
//   g    = 2^(B-1) 10^(adc_noise_dbfs/20) / sigma, sigma = sqrt(n_ant kT0 f_s F / 2)
//          (the sum channel's noise rms per I/Q component at adc_noise_dbfs)
//   code = clamp(round(g x), -2^(B-1), 2^(B-1) - 1), round = rint or floor,
//          g x one IEEE multiply in the chain's real type; non-finite x gives 0.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "dsp/fixed_point_format.hpp"
#include "sim/radar_parameters.hpp"

namespace semta::dsp {

// Codes per unit of simulated amplitude (FixedPointTables::adc_gain).
double adc_gain(const FixedPointConfig& config, const sim::RadarParameters& radar);

template <class Real>
std::int32_t adc_code(Real x, Real gain, int adc_bits, FxpRounding rounding) {
  const Real hi = static_cast<Real>(std::ldexp(1.0, adc_bits - 1) - 1), lo = -static_cast<Real>(std::ldexp(1.0, adc_bits - 1));
  const Real v = x * gain;
  const Real code = std::isfinite(v) ? (rounding == FxpRounding::truncate ? std::floor(v) : std::nearbyint(v)) : Real(0);
  return static_cast<std::int32_t>(std::clamp(code, lo, hi));
}

}  // namespace semta::dsp
