// Bad scenes and flags through the program (the scene catalogue,
// tests/unit/scene_catalogue_test.cpp, checks the loader itself): exit status
// 2, exactly one line naming where, the key and what was expected, and
// nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/cli.hpp"

namespace {

TEST(SystemCliInput, NegativePrfExitsTwoWithOneLine) {
  auto r = semta::test::run_cli("plan --set radar.prf=-5");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err_lines(), 1) << r.err;
  EXPECT_NE(r.err.find("[radar] prf"), std::string::npos) << r.err;
}

TEST(SystemCliInput, MisspeltKeyFileExitsTwoWithOneLine) {
  const auto dir = semta::test::fresh_temp_dir("misspelt");
  const auto file = dir / "scene.toml";
  std::ofstream(file) << "[radar]\nprf = 10000.0\nnum_trian = [8, 4]\n";
  auto r = semta::test::run_cli("plan " + file.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err_lines(), 1) << r.err;
  EXPECT_NE(r.err.find(file.string() + ":3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("num_trian"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean num_train?"), std::string::npos) << r.err;
  std::filesystem::remove_all(dir);
}

TEST(SystemCliInput, MissingSceneFileExitsTwo) {
  auto r = semta::test::run_cli("plan /nonexistent/scene.toml");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err_lines(), 1) << r.err;
}

TEST(SystemCliInput, BadDeviceExitsTwoAndWritesNothing) {
  const auto out = semta::test::fresh_temp_dir("baddevice");
  auto r = semta::test::run_cli("run --device 99 --set multi.simulation_time=0.03 --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err_lines(), 1) << r.err;
  EXPECT_NE(r.err.find("--device 99"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::is_empty(out));
  std::filesystem::remove_all(out);
}

TEST(SystemCliInput, UnknownFlagExitsTwo) {
  auto r = semta::test::run_cli("run --frobnicate");
  EXPECT_EQ(r.status, 2);
}

}  // namespace
