#pragma once
// The bodies of the libFuzzer targets (tests/fuzz/*_fuzzer.cpp, preset
// `fuzz`), shared with the corpus regression test of the default suite
// (tests/fuzz/corpus_test.cpp) so that both run the same code. Any input must
// end in a scene or metadata, or in a semta::Error (the typed errors the CLI
// turns into exit 2); anything else, or a sanitizer report, is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/errors.hpp"
#include "io/sigmf_reader.hpp"
#include "scenario/loader.hpp"

namespace semta::fuzz {

inline void scene_input(const std::uint8_t* data, std::size_t size) {
  try {
    (void)scenario::parse_scene(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.toml");
  } catch (const Error&) {
  }
}

inline void sigmf_meta_input(const std::uint8_t* data, std::size_t size) {
  try {
    (void)io::parse_sigmf_meta(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.sigmf-meta", {});
  } catch (const Error&) {
  }
}

}  // namespace semta::fuzz
