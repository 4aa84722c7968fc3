// libFuzzer target: the scene parser (TOML, schema, bounds, cross-key checks).
// cmake --preset fuzz && cmake --build --preset fuzz; build/fuzz/scene_fuzzer tests/fuzz/corpus/scene
#include "fuzz/fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  semta::fuzz::scene_input(data, size);
  return 0;
}
