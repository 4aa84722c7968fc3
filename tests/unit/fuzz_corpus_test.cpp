// The fuzz corpus and crash reproducers (tests/fuzz/corpus/*) in the default
// suite: each input through the fuzz targets' own bodies ends in a result or a
// semta::Error, never in another exception or a crash (for campaign files:
// nor in a campaign that breaks its bounds or does not survive campaign.toml).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "fuzz/fuzz_inputs.hpp"
#include "fuzz/upload_input.hpp"
#include "support/paths.hpp"

namespace {
namespace fs = std::filesystem;

std::vector<fs::path> inputs(const std::string& target) {
  std::vector<fs::path> v;
  for (const auto& e : fs::directory_iterator(fs::path(semta::test::kSourceDir) / "tests/fuzz/corpus" / target))
    if (e.is_regular_file()) v.push_back(e.path());
  return v;
}

std::vector<std::uint8_t> bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(UnitFuzzCorpus, SceneInputsEndInASceneOrATypedError) {
  const auto files = inputs("scene");
  ASSERT_GE(files.size(), 5u);
  for (const auto& f : files) {
    const auto b = bytes(f);
    EXPECT_NO_THROW(semta::fuzz::scene_input(b.data(), b.size())) << f;
  }
}

TEST(UnitFuzzCorpus, SigmfMetaInputsEndInMetadataOrATypedError) {
  const auto files = inputs("sigmf_meta");
  ASSERT_GE(files.size(), 5u);
  for (const auto& f : files) {
    const auto b = bytes(f);
    EXPECT_NO_THROW(semta::fuzz::sigmf_meta_input(b.data(), b.size())) << f;
  }
}

TEST(UnitFuzzCorpus, CampaignInputsEndInACampaignOrATypedError) {
  const auto files = inputs("campaign");
  ASSERT_GE(files.size(), 5u);
  for (const auto& f : files) {
    const auto b = bytes(f);
    EXPECT_NO_THROW(semta::fuzz::campaign_input(b.data(), b.size())) << f;
  }
}

TEST(UnitFuzzCorpus, UploadInputsEndInAnUploadOrATypedError) {
  const auto files = inputs("upload");
  ASSERT_GE(files.size(), 1u);
  semta::fuzz::UploadHarness harness;
  for (const auto& f : files) {
    const auto b = bytes(f);
    EXPECT_NO_THROW(harness.feed(b.data(), b.size())) << f;
  }
}

// The seed of the metadata corpus is a recording semta wrote: it must parse.
TEST(UnitFuzzCorpus, TheRecordedSeedParses) {
  const auto b = bytes(fs::path(semta::test::kSourceDir) / "tests/fuzz/corpus/sigmf_meta/seed_semta_run.sigmf-meta");
  const auto m = semta::io::parse_sigmf_meta(std::string_view(reinterpret_cast<const char*>(b.data()), b.size()),
                                            "seed", {});
  EXPECT_EQ(m.channels, 2);
  EXPECT_FALSE(m.frames.empty());
}

}  // namespace
