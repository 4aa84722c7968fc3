#include "cli/numeric_flags.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace semta::cli {
namespace {

// What was typed, short and printable, for the error line.
std::string shown(const std::string& text) {
  if (text.empty()) return "nothing";
  std::string out = "'";
  for (char c : text.substr(0, 40)) out += static_cast<unsigned char>(c) < 0x20 || c == 0x7f ? '?' : c;
  return out + (text.size() > 40 ? "...'" : "'");
}

std::string number_text(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

std::string integer_flag_error(const std::string& text, long long lo, long long hi) {
  const std::string expected = "expected an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
  bool digits = !text.empty() && text.size() <= 18;
  for (char c : text) digits = digits && is_digit(c);
  if (!digits) return expected + ", got " + shown(text);
  const long long v = std::stoll(text);  // at most 18 digits: fits
  if (v < lo || v > hi) return expected + ", got " + text;
  return "";
}

std::string real_flag_error(const std::string& text, double lo, double hi) {
  const std::string expected = "expected a number from " + number_text(lo) + " to " + number_text(hi);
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
  if (!ok) return expected + ", got " + shown(text);
  errno = 0;
  const double v = std::strtod(text.c_str(), nullptr);
  if (!std::isfinite(v) || v < lo || v > hi) return expected + ", got " + text;
  return "";
}

CLI::Validator integer_flag(long long lo, long long hi) {
  return CLI::Validator([lo, hi](std::string& text) { return integer_flag_error(text, lo, hi); },
                        "INT in [" + std::to_string(lo) + " - " + std::to_string(hi) + "]");
}

CLI::Validator real_flag(double lo, double hi) {
  return CLI::Validator([lo, hi](std::string& text) { return real_flag_error(text, lo, hi); },
                        "NUMBER in [" + number_text(lo) + " - " + number_text(hi) + "]");
}

}  // namespace semta::cli
