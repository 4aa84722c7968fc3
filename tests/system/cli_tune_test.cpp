// A first run that does not wait, and `semta tune`: on a CPU device with a
// fresh cache the run picks FFTW without measuring and says so in
// metrics.json with its setup time; `semta tune` measures the scene's FFT
// shapes and caches the decision, which the next run of that scene uses.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/cli.hpp"

namespace {
using namespace semta;
namespace fs = std::filesystem;

nlohmann::json metrics_of(const fs::path& run_dir) {
  return nlohmann::json::parse(test::read_text(run_dir / "metrics.json"));
}

TEST(SystemCliTune, FirstRunSkipsMeasuringAndTuneIsUsedByTheNextRun) {
  if (!test::device_context().device().is_cpu()) GTEST_SKIP() << "the no-measurement default is for CPU devices";
  const auto cache = test::fresh_temp_dir("tune-cache");
  const auto out = test::fresh_temp_dir("tune-runs");
  const std::string env = "SEMTA_CACHE_DIR=" + cache.string();
  const std::string scene = " --set radar.n_p=16 --set multi.simulation_time=0.2 --set simulation.timestampfile=false";

  auto r = test::run_cli("run --out " + out.string() + scene + " --set simulation.filename=first", env);
  ASSERT_EQ(r.status, 0) << r.err;
  auto m = metrics_of(out / "first");
  EXPECT_EQ(m["fft_backend"], "fftw");
  EXPECT_EQ(m["fft_backend_choice"], "CPU device: FFTW without measuring");
  EXPECT_EQ(m["fft_backend_measured_this_run"], false);
  ASSERT_TRUE(m.contains("setup_s"));
  EXPECT_GT(m["setup_s"].get<double>(), 0.0);
  EXPECT_LT(m["setup_s"].get<double>(), m["wall_s"].get<double>());
  EXPECT_GT(m["setup"]["programs_built"].get<int>(), 0);  // a fresh cache compiles

  r = test::run_cli("tune" + scene, env);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("fastest: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cached in " + cache.string()), std::string::npos) << r.out;
  const auto at = r.out.find("fastest: ") + 9;
  const std::string tuned = r.out.substr(at, r.out.find(' ', at) - at);

  r = test::run_cli("run --out " + out.string() + scene + " --set simulation.filename=second", env);
  ASSERT_EQ(r.status, 0) << r.err;
  m = metrics_of(out / "second");
  EXPECT_EQ(m["fft_backend"], tuned);
  EXPECT_EQ(m["fft_backend_choice"], "cached measurement");
  EXPECT_EQ(m["setup"]["programs_built"].get<int>(), 0);  // every program from the disk cache
  fs::remove_all(cache);
  fs::remove_all(out);
}

}  // namespace
