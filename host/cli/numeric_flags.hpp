#pragma once
// Numeric command-line flags checked on the text as typed, before CLI11
// converts it (core/numeric_text.hpp says what is a number).
// A bad value fails the parse with an InputError naming the flag and the
// value (one line, exit 2): "--batch 0: expected 1 to 256 (an integer)".
#include <CLI/CLI.hpp>
#include <string>

namespace semta::cli {

// An integer from lo to hi (both >= 0).
CLI::Validator integer_flag(const std::string& flag, long long lo, long long hi);

// A real number from lo to hi (both >= 0).
CLI::Validator real_flag(const std::string& flag, double lo, double hi);

}  // namespace semta::cli
