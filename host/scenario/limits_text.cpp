#include "scenario/limits_text.hpp"

#include <sstream>

namespace semta::scenario {

std::string format_limit(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

std::string limits_text(const Limits& l) {
  if (l.min && l.max)
    return " in " + std::string(l.min_exclusive ? "(" : "[") + format_limit(*l.min) + ", " + format_limit(*l.max) +
           (l.max_exclusive ? ")" : "]");
  if (l.min) return std::string(l.min_exclusive ? " > " : " >= ") + format_limit(*l.min);
  if (l.max) return std::string(l.max_exclusive ? " < " : " <= ") + format_limit(*l.max);
  return "";
}

}  // namespace semta::scenario
