#pragma once
// Numbers between the oracle and its Python tests: JSON has no literal for
// +-inf or NaN, so they travel as the strings "inf", "-inf", "nan"; finite
// values are written with 17 significant digits (they round-trip exactly).
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace semta::oracle {

inline double number(const nlohmann::json& v) {
  if (v.is_number()) return v.get<double>();
  const std::string s = v.get<std::string>();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  throw std::runtime_error("not a number: " + s);
}

inline std::vector<double> numbers(const nlohmann::json& array) {
  std::vector<double> out;
  out.reserve(array.size());
  for (const auto& v : array) out.push_back(number(v));
  return out;
}

inline nlohmann::json to_json(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return x;
}

}  // namespace semta::oracle
