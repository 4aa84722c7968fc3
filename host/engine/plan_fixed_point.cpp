#include "engine/plan_fixed_point.hpp"

#include <algorithm>

#include "dsp/buffer_names.hpp"
#include "dsp/fixed_point_processor.hpp"

namespace semta::engine {
namespace {

std::string format(const char* what, int word, int fraction) {
  return std::string(what) + " " + std::to_string(word) + "." + std::to_string(fraction);
}

void replace(Plan& p, const std::string& float_stage, const std::string& by) {
  for (auto& s : p.stages)
    if (s.name == float_stage && s.included) {
      s.included = false;
      s.reason = "replaced by " + by + " (simulation.fixed_point = true); float: " + s.reason;
    }
}

}  // namespace

dsp::FixedPointConfig fixed_point_config(const scenario::FixedPointSetup& s) {
  dsp::FixedPointConfig c;
  c.adc_bits = s.adc_bits;
  c.adc_noise_dbfs = s.adc_noise_dbfs;
  c.filter = {s.range_filter_word, s.range_filter_fraction};
  c.data = {s.fft_data_word, s.fft_data_fraction};
  c.twiddle = {s.fft_twiddle_word, s.fft_twiddle_fraction};
  c.power = {s.power_word, s.power_fraction};
  c.cfar_sum = {s.cfar_sum_word, s.cfar_sum_fraction};
  c.rounding = s.rounding == scenario::FxpRoundingChoice::truncate ? dsp::FxpRounding::truncate : dsp::FxpRounding::nearest;
  c.overflow = s.overflow == scenario::FxpOverflowChoice::wrap ? dsp::FxpOverflow::wrap : dsp::FxpOverflow::saturate;
  c.scaling = s.fft_scaling == scenario::FxpScalingChoice::per_stage ? dsp::FftScaling::per_stage
                                                                     : dsp::FftScaling::block_floating_point;
  return c;
}

void add_fixed_point_stages(Plan& p, const scenario::Scene& scene, const sim::RadarParameters& radar) {
  if (p.chain != ChainVariant::fixed_point) return;
  const auto& f = scene.fixed_point;
  const auto tables = dsp::make_fixed_point_tables(*p.fixed_point, radar, p.processing);
  const std::string options = "rounding = \"" + std::string(scenario::to_string(f.rounding)) + "\", overflow = \"" + std::string(scenario::to_string(f.overflow)) + "\"";
  std::vector<PlanStage> stages = {
      {"fixed-point adc", true,
       std::to_string(f.adc_bits) + " bits per I/Q, noise at " + std::to_string(static_cast<int>(f.adc_noise_dbfs)) +
           " dBFS, into " + format("data", f.fft_data_word, f.fft_data_fraction)},
      {"fixed-point range compression", true,
       "radix-2 FFT " + std::to_string(tables.n_range) + ", " + format("filter", f.range_filter_word, f.range_filter_fraction) +
           ", " + format("twiddles", f.fft_twiddle_word, f.fft_twiddle_fraction) + ", fft_scaling = \"" +
           std::string(scenario::to_string(f.fft_scaling)) + "\", " + options},
      {"fixed-point doppler fft", true, "radix-2 FFT " + std::to_string(radar.n_p) + ", d_win in the twiddle format"},
      {"fixed-point power", true, format("power", f.power_word, f.power_fraction) + " (unsigned; cross term signed)"},
  };
  if (p.cfar)
    stages.push_back({"fixed-point cfar", true,
                      format("sums", f.cfar_sum_word, f.cfar_sum_fraction) + ", alpha/N to 2^-" +
                          std::to_string(dsp::kCfarScaleFraction)});
  else
    stages.push_back({"fixed-point cfar", false, "detect_type = \"threshold\": the float threshold detector reads the dequantised power"});
  replace(p, "range processing", "fixed-point range compression");
  replace(p, "doppler processing", "fixed-point doppler fft and power");
  replace(p, "cfar", "fixed-point cfar");
  auto at = std::find_if(p.stages.begin(), p.stages.end(), [](const PlanStage& s) { return s.name == "monopulse"; });
  p.stages.insert(at, stages.begin(), stages.end());
}

}  // namespace semta::engine
