#include "support/paths.hpp"

namespace semta::test {
const char* const kSourceDir = SEMTA_SOURCE_DIR;
const char* const kSemtaBinary = SEMTA_BINARY;
}  // namespace semta::test
