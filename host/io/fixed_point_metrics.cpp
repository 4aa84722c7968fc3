#include "io/fixed_point_metrics.hpp"

namespace semta::io {

nlohmann::json fixed_point_overflows_json(const dsp::SaturationCounts& counts) {
  nlohmann::json j = nlohmann::json::object();
  for (int i = 0; i < dsp::kFxpStages; ++i) j[std::string(dsp::kFxpStageNames[i])] = counts[i];
  return j;
}

namespace {
dsp::SaturationCounts totals(const engine::RunResult& r) {
  dsp::SaturationCounts total{};
  for (const auto& u : r.units)
    for (int i = 0; i < dsp::kFxpStages; ++i) total[i] += u.saturations[i];
  return total;
}
}  // namespace

std::optional<std::string> fixed_point_summary(const engine::RunResult& r) {
  if (!r.plan.fixed_point) return std::nullopt;
  const auto total = totals(r);
  std::string s = "fixed point (" + std::to_string(r.scene.fixed_point.adc_bits) + "-bit ADC, " +
                  std::to_string(r.scene.fixed_point.fft_data_word) + "-bit data, " + std::string(scenario::to_string(r.scene.fixed_point.fft_scaling)) +
                  "): overflows";
  for (int i = 0; i < dsp::kFxpStages; ++i)
    s += (i ? ", " : " ") + std::string(dsp::kFxpStageNames[i]) + " " + std::to_string(total[i]);
  return s;
}

std::optional<std::string> fixed_point_warning(const engine::RunResult& r) {
  if (!r.plan.fixed_point) return std::nullopt;
  const auto total = totals(r);
  std::string list;
  for (int i = 0; i < dsp::kFxpStages; ++i)
    if (total[i] > 0) list += (list.empty() ? "" : ", ") + std::string(dsp::kFxpStageNames[i]) + " " + std::to_string(total[i]);
  if (list.empty()) return std::nullopt;
  return "semta: warning: fixed-point overflow (" + std::string(scenario::to_string(r.scene.fixed_point.overflow)) + "d) in " + list +
         " samples; see fixed_point_overflows in metrics.json";
}

}  // namespace semta::io
