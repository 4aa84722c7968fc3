#pragma once
// A key's limits as text, for the error messages of the loader and the
// documented scene of the writer: " in [3000000, 300000000000]", " > 0", or
// nothing when the key has none.
#include <string>

#include "scenario/schema.hpp"

namespace semta::scenario {

std::string limits_text(const Limits& limits);
std::string format_limit(double v);

}  // namespace semta::scenario
