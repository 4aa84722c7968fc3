#pragma once
// Numeric command-line flags checked on the text as typed, before CLI11
// converts it: an integer is digits only (no sign, no spaces, no exponent),
// a real is a plain decimal number (digits, one point, an optional exponent;
// no sign, no nan or inf, no hex) and each lies in its range. A conversion
// alone lets "nan" through every comparison and "-3" wrap in an unsigned.
// A bad value fails the parse with one line naming the flag (exit 2).
#include <CLI/CLI.hpp>
#include <string>

namespace semta::cli {

// An integer from lo to hi (both >= 0).
CLI::Validator integer_flag(long long lo, long long hi);

// A real number from lo to hi (both >= 0).
CLI::Validator real_flag(double lo, double hi);

// The checks of integer_flag / real_flag on one text: "" when it is
// acceptable, else what was expected and what was typed.
std::string integer_flag_error(const std::string& text, long long lo, long long hi);
std::string real_flag_error(const std::string& text, double lo, double hi);

}  // namespace semta::cli
