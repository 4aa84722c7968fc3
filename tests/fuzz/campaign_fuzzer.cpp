// libFuzzer target: the campaign file parser (TOML, campaign keys, bounds),
// the points it expands to and the resolved campaign.toml it writes, which
// must parse back to the same campaign (a resume reads it).
// cmake --preset fuzz && cmake --build --preset fuzz; build/fuzz/campaign_fuzzer tests/fuzz/corpus/campaign
#include "fuzz/fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  semta::fuzz::campaign_input(data, size);
  return 0;
}
