#include "core/numeric_text.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace semta {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

std::string number_text(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string integer_text_error(const std::string& text, long long lo, long long hi) {
  const std::string expected = "expected " + std::to_string(lo) + " to " + std::to_string(hi) + " (an integer)";
  bool digits = !text.empty() && text.size() <= 18;
  for (char c : text) digits = digits && is_digit(c);
  if (!digits) return expected;
  const long long v = std::stoll(text);  // at most 18 digits: fits
  if (v < lo || v > hi) return expected;
  return "";
}

std::string real_text_error(const std::string& text, double lo, double hi) {
  const std::string expected = "expected " + number_text(lo) + " to " + number_text(hi) + " (a number)";
  // digits [. digits] [e [+-] digits], at least one digit before the exponent
  std::size_t i = 0, mantissa_digits = 0;
  while (i < text.size() && is_digit(text[i])) ++i, ++mantissa_digits;
  if (i < text.size() && text[i] == '.') {
    ++i;
    while (i < text.size() && is_digit(text[i])) ++i, ++mantissa_digits;
  }
  bool ok = mantissa_digits > 0 && text.size() <= 40;
  if (ok && i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    std::size_t exponent_digits = 0;
    while (i < text.size() && is_digit(text[i])) ++i, ++exponent_digits;
    ok = exponent_digits > 0;
  }
  ok = ok && i == text.size();
  if (!ok) return expected;
  errno = 0;
  const double v = std::strtod(text.c_str(), nullptr);
  if (!std::isfinite(v) || v < lo || v > hi) return expected;
  return "";
}

}  // namespace semta
