// libFuzzer target: a unit's upload to the post-processing server (the
// multipart body through httplib's parser and the server's router, the parts,
// the scene, every table and its checks against the scene).
// cmake --preset fuzz && cmake --build --preset fuzz; build/fuzz/upload_fuzzer tests/fuzz/corpus/upload
#include "fuzz/upload_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static semta::fuzz::UploadHarness harness;  // libFuzzer's entry point takes no state: one router for the run
  harness.feed(data, size);
  return 0;
}
