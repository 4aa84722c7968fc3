#include "sim/curve_validity.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/errors.hpp"

namespace semta::sim {
namespace {

std::string_view trim_validity_line(std::string_view s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string_view::npos) return {};
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::string validity_number(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

std::string interval_value(const Interval& i) { return "[" + validity_number(i.lo) + ", " + validity_number(i.hi) + "]"; }

Interval parse_interval(std::string_view value, const std::string& where) {
  Interval i;
  const std::string v(value);
  char close = 0;
  if (std::sscanf(v.c_str(), " [ %lf , %lf %c", &i.lo, &i.hi, &close) != 3 || close != ']' || !std::isfinite(i.lo) ||
      !std::isfinite(i.hi) || i.lo > i.hi)
    throw InputError(where + ": expected an interval [LO, HI] with LO <= HI, found " + v);
  return i;
}

}  // namespace

std::string CurveValidity::header() const {
  std::string s = "# validity.snr_db = " + interval_value(snr_db) + "\n";
  s += "# validity.range_m = " + interval_value(range_m) + "\n";
  s += "# validity.steering_offset_beamwidths = " + interval_value(steering_offset_beamwidths) + "\n";
  s += "# validity.integrations = [";
  for (std::size_t k = 0; k < integrations.size(); ++k) s += (k ? ", \"" : "\"") + integrations[k] + "\"";
  return s + "]\n";
}

std::optional<CurveValidity> CurveValidity::parse(std::string_view text, const std::string& source) {
  CurveValidity v;
  bool snr = false, range = false;
  std::size_t n = 0;
  while (!text.empty()) {
    const auto nl = text.find('\n');
    const auto line = trim_validity_line(text.substr(0, nl));
    text.remove_prefix(nl == std::string_view::npos ? text.size() : nl + 1);
    ++n;
    if (line.empty() || line.front() != '#') {
      if (!line.empty()) break;  // the header ends at the column line
      continue;
    }
    const auto body = trim_validity_line(line.substr(1));
    if (body.rfind("validity.", 0) != 0) continue;
    const auto eq = body.find(" = ");
    const std::string where = source + ":" + std::to_string(n);
    if (eq == std::string_view::npos) throw InputError(where + ": expected '# validity.KEY = VALUE'");
    const auto key = body.substr(9, eq - 9);
    const auto value = trim_validity_line(body.substr(eq + 3));
    if (key == "snr_db") v.snr_db = parse_interval(value, where + ": validity.snr_db"), snr = true;
    else if (key == "range_m") v.range_m = parse_interval(value, where + ": validity.range_m"), range = true;
    else if (key == "steering_offset_beamwidths")
      v.steering_offset_beamwidths = parse_interval(value, where + ": validity.steering_offset_beamwidths");
    else if (key == "integrations") {
      std::string_view rest = value;
      while (true) {
        const auto a = rest.find('"');
        if (a == std::string_view::npos) break;
        const auto b = rest.find('"', a + 1);
        if (b == std::string_view::npos) throw InputError(where + ": validity.integrations: unterminated string");
        v.integrations.emplace_back(rest.substr(a + 1, b - a - 1));
        rest.remove_prefix(b + 1);
      }
    }
  }
  if (!snr && !range) return std::nullopt;
  if (!snr || !range)
    throw InputError(source + ": expected both '# validity.snr_db' and '# validity.range_m' lines, found one");
  return v;
}

std::string interval_text(const Interval& i, int decimals) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.*f-%.*f", decimals, i.lo, decimals, i.hi);
  return buf;
}

}  // namespace semta::sim
