#pragma once
// Numbers as a user types them on the command line, checked on the text
// before anything converts it: an integer is digits only (no sign, no
// spaces, no exponent), a real a plain decimal number (digits, one point, an
// optional exponent; no sign, no nan or inf, no hex), each within its range.
// A conversion alone lets "nan" through every comparison and "-3" wrap in an
// unsigned.
#include <string>

namespace semta {

// "" when `text` is an integer from lo to hi (both >= 0), else what was
// expected: "expected 1 to 256 (an integer)".
std::string integer_text_error(const std::string& text, long long lo, long long hi);

// "" when `text` is a real number from lo to hi (both >= 0), else what was
// expected: "expected 0.001 to 4096 (a number)".
std::string real_text_error(const std::string& text, double lo, double hi);

// A number as the messages above print it ("0.001", "1e+06").
std::string number_text(double v);

}  // namespace semta
