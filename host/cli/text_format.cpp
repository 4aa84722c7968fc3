#include "cli/text_format.hpp"

#include <iomanip>
#include <sstream>

namespace semta::cli {

std::string fixed_decimals(double v, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

}  // namespace semta::cli
