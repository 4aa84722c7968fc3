// libFuzzer target: the SigMF metadata reader (JSON, core fields, semta: keys,
// the recorded scene through the scene loader, captures, annotations).
// cmake --preset fuzz && cmake --build --preset fuzz; build/fuzz/sigmf_meta_fuzzer tests/fuzz/corpus/sigmf_meta
#include "fuzz/fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  semta::fuzz::sigmf_meta_input(data, size);
  return 0;
}
