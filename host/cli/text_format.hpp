#pragma once
// Numbers in the command line's summaries, with a fixed count of decimals.
#include <string>

namespace semta::cli {

// v with `digits` decimals ("12.35" for 12.345, 2), as iostreams' std::fixed.
std::string fixed_decimals(double v, int digits);

}  // namespace semta::cli
