#pragma once
// Per-stage device seconds of one run or trial: a chain's timer accumulates
// over its whole life (it is reused across trials and batches), so a run's
// own share is the difference of two readings.
#include <map>
#include <string>

namespace semta::engine {

inline std::map<std::string, double> stage_seconds_since(const std::map<std::string, double>& after,
                                                         const std::map<std::string, double>& before) {
  std::map<std::string, double> d;
  for (const auto& [k, v] : after) {
    auto it = before.find(k);
    d[k] = v - (it == before.end() ? 0.0 : it->second);
  }
  return d;
}

}  // namespace semta::engine
