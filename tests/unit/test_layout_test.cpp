// Each ctest entry runs the gtest suites whose names start with its label
// (Unit*, Kernel*, System*, Stability*: CMakeLists.txt), and a test lives in
// the folder of its label. A suite in another folder, or one whose
// instantiation prefix hides the label (INSTANTIATE_TEST_SUITE_P(Formats, ...)
// is named "Formats/..." and matches no label), would run in the wrong entry
// or in none.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "support/paths.hpp"

namespace {
namespace fs = std::filesystem;

const std::map<std::string, std::string> kLabelOfFolder = {
    {"unit", "Unit"}, {"kernels", "Kernel"}, {"system", "System"}, {"stability", "Stability"}};

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

// The names a file gives to ctest through gtest: the suites of TEST, TEST_F
// and TEST_P, and the prefixes of INSTANTIATE_TEST_SUITE_P.
std::vector<std::string> suite_names(const std::string& text) {
  static const std::regex kSuite(R"((?:^|\n)\s*(?:TEST|TEST_F|TEST_P|INSTANTIATE_TEST_SUITE_P)\(\s*(\w+)\s*,)");
  std::vector<std::string> names;
  for (std::sregex_iterator it(text.begin(), text.end(), kSuite), end; it != end; ++it) names.push_back((*it)[1]);
  return names;
}

TEST(UnitTestLayout, SuiteNamesFindTheirMacros) {
  const auto names = suite_names("TEST(UnitA, X) {}\n  TEST_F(KernelB, Y) {}\nTEST_P(SystemC, Z)\n"
                                 "INSTANTIATE_TEST_SUITE_P(Formats, KernelD, v);\n// TEST is a word here\n");
  EXPECT_EQ(names, (std::vector<std::string>{"UnitA", "KernelB", "SystemC", "Formats"}));
}

TEST(UnitTestLayout, EverySuiteLivesInTheFolderOfItsLabel) {
  const fs::path tests = fs::path(semta::test::kSourceDir) / "tests";
  int files = 0, suites = 0;
  for (const auto& entry : fs::recursive_directory_iterator(tests)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".cpp") continue;
    const auto names = suite_names(read_file(entry.path()));
    if (names.empty()) continue;
    const std::string folder = entry.path().parent_path().filename().string();
    const auto label = kLabelOfFolder.find(folder);
    ASSERT_NE(label, kLabelOfFolder.end()) << entry.path() << " holds tests outside the label folders";
    ++files;
    for (const auto& name : names) {
      ++suites;
      EXPECT_EQ(name.rfind(label->second, 0), 0u)
          << entry.path() << ": suite " << name << " does not start with " << label->second;
    }
  }
  EXPECT_GT(files, 50);
  EXPECT_GT(suites, 300);
}

}  // namespace
