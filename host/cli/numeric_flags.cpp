#include "cli/numeric_flags.hpp"

#include "core/errors.hpp"
#include "core/numeric_text.hpp"

namespace semta::cli {
namespace {

// What was typed, short and printable, for the error line.
std::string shown(const std::string& text) {
  if (text.empty()) return "''";
  std::string out;
  for (char c : text.substr(0, 40)) out += static_cast<unsigned char>(c) < 0x20 || c == 0x7f ? '?' : c;
  return text.size() > 40 ? out + "..." : out;
}

}  // namespace

// Thrown, not returned: CLI11 would print its own "--flag: message" form.
CLI::Validator integer_flag(const std::string& flag, long long lo, long long hi) {
  return CLI::Validator(
      [flag, lo, hi](std::string& text) -> std::string {
        if (const auto e = integer_text_error(text, lo, hi); !e.empty()) throw InputError(flag + " " + shown(text) + ": " + e);
        return "";
      },
      "INT in [" + std::to_string(lo) + " - " + std::to_string(hi) + "]");
}

CLI::Validator real_flag(const std::string& flag, double lo, double hi) {
  return CLI::Validator(
      [flag, lo, hi](std::string& text) -> std::string {
        if (const auto e = real_text_error(text, lo, hi); !e.empty()) throw InputError(flag + " " + shown(text) + ": " + e);
        return "";
      },
      "NUMBER in [" + number_text(lo) + " - " + number_text(hi) + "]");
}

}  // namespace semta::cli
