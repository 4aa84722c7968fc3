#pragma once
// The bodies of the libFuzzer targets (tests/fuzz/*_fuzzer.cpp, preset
// `fuzz`), shared with the corpus regression test of the default suite
// (tests/fuzz/corpus_test.cpp) so that both run the same code. Any input must
// end in a scene or metadata, or in a semta::Error (the typed errors the CLI
// turns into exit 2); anything else, or a sanitizer report, is a bug. The
// campaign target also checks what a parsed campaign promises (its bounds,
// its points, a campaign.toml that parses back to it) and throws
// std::logic_error where a promise is broken.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "campaign/campaign_file.hpp"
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

namespace detail {

inline bool same_campaign(const campaign::Campaign& a, const campaign::Campaign& b) {
  if (a.name != b.name || a.scene != b.scene || a.overrides != b.overrides || a.trials != b.trials ||
      a.seed != b.seed || a.fft != b.fft || a.device != b.device || a.sweep.size() != b.sweep.size() ||
      a.fidelity.size() != b.fidelity.size())
    return false;
  for (std::size_t i = 0; i < a.sweep.size(); ++i)
    if (a.sweep[i].key != b.sweep[i].key || a.sweep[i].values != b.sweep[i].values) return false;
  for (std::size_t i = 0; i < a.fidelity.size(); ++i)
    if (a.fidelity[i].name != b.fidelity[i].name || a.fidelity[i].overrides != b.fidelity[i].overrides) return false;
  return true;
}

}  // namespace detail

// No file outside the input is reached: scene paths resolve under a folder
// that does not exist, so only scene = "default" parses.
inline void campaign_input(const std::uint8_t* data, std::size_t size) {
  campaign::Campaign c;
  try {
    c = campaign::parse_campaign(std::string(reinterpret_cast<const char*>(data), size), "fuzz.toml",
                                 "/nonexistent-semta-fuzz");
  } catch (const Error&) {
    return;
  }
  long long points = static_cast<long long>(c.fidelity.size());
  for (const auto& a : c.sweep) points *= static_cast<long long>(a.values.size());
  if (points < 1 || points > campaign::kMaxCampaignPoints || c.trials < 1 ||
      campaign::task_count(c, static_cast<std::size_t>(points)) > campaign::kMaxCampaignTasks)
    throw std::logic_error("a parsed campaign exceeds the campaign bounds");
  if (c.name.empty() || c.name == "." || c.name == ".." || c.name.find('/') != std::string::npos)
    throw std::logic_error("a parsed campaign's name is not one folder name");
  if (points <= 1000 && static_cast<long long>(campaign::campaign_points(c).size()) != points)
    throw std::logic_error("campaign_points does not give one point per sweep value x fidelity");
  const auto text = campaign::write_campaign_toml(c);
  campaign::Campaign back;
  try {
    back = campaign::parse_campaign(text, "campaign.toml", "/nonexistent-semta-fuzz");
  } catch (const Error& e) {
    throw std::logic_error(std::string("the written campaign.toml does not parse back: ") + e.what());
  }
  if (!detail::same_campaign(c, back)) throw std::logic_error("the written campaign.toml parses to another campaign");
}

}  // namespace semta::fuzz
