// A first run that does not wait, and `semta tune`: on a CPU device with a
// fresh cache the run picks FFTW without measuring and says so in
// metrics.json with its setup time; `semta tune` measures the scene's FFT
// shapes and caches the decision, which the next run of that scene uses.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>

#include "cl/context.hpp"
#include "cl/tuning/tuning_cache.hpp"
#include "engine/launch_tuner.hpp"
#include "engine/run.hpp"
#include "scenario/loader.hpp"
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

// A run with a tuning cache (every tuned kernel off its default size, so the
// cache changes every launch) writes the same files, byte for byte, as a
// run without one; a damaged cache is one warning line naming the file, and
// the run goes on with the defaults and the same results.
TEST(SystemCliTune, TunedRunWritesTheSameResultsAndADamagedCacheIsNamedAndIgnored) {
  const std::vector<std::string> overrides = {"radar.n_p=16", "multi.simulation_time=0.3",
                                              "simulation.timestampfile=false"};
  std::string scene;
  for (const auto& o : overrides) scene += " --set " + o;
  const auto tuned_cache = test::fresh_temp_dir("tuned-cache");
  const auto plain_cache = test::fresh_temp_dir("plain-cache");
  const auto out = test::fresh_temp_dir("tuned-runs");
  // The plain run first; the tuned run then starts from a copy of its cache
  // (programs and FFTW wisdom), so that both run the same FFTW plans: FFTW
  // measures its plans, and two fresh caches may pick plans that round
  // differently, which is not what this test is about.
  auto r = test::run_cli("run --out " + out.string() + scene + " --set simulation.filename=plain",
                         "SEMTA_CACHE_DIR=" + plain_cache.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(metrics_of(out / "plain")["launch_tuning"], "default work-group sizes");
  fs::copy(plain_cache, tuned_cache, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  fs::path file;
  {
    const engine::RunSetup setup(scenario::load_default_scene(overrides));
    const cl::ClContext local(test::device_context().device(), tuned_cache);
    const auto shape = engine::launch_shape(engine::chain_config(setup, cl::fft::FftBackend::fftw));
    cl::TuningRecord record{cl::LaunchTuning(local.device().is_cpu()), {}};
    for (const auto& k : cl::tuned_kernels())  // 4 is no kernel's default (1, 8, 64 or the driver's)
      record.tuning.set_group_size(k.kernel, 4);
    file = cl::tuning_cache_file(local, shape);
    ASSERT_TRUE(cl::write_tuning(file, cl::tuning_key(local.device(), shape), record));
  }
  r = test::run_cli("run --out " + out.string() + scene + " --set simulation.filename=tuned",
                    "SEMTA_CACHE_DIR=" + tuned_cache.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(metrics_of(out / "tuned")["launch_tuning"], "tuned work-group sizes (" + file.string() + ")");
  int compared = 0;
  for (const auto& entry : fs::directory_iterator(out / "plain")) {
    if (entry.path().extension() != ".csv") continue;  // metrics.json holds times; scenario.toml its file name
    EXPECT_EQ(test::read_text(entry.path()), test::read_text(out / "tuned" / entry.path().filename()))
        << entry.path().filename();
    ++compared;
  }
  EXPECT_GE(compared, 5);

  {  // one byte of the record flipped
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(-12, std::ios::end);
    f.put('#');
  }
  r = test::run_cli("run --out " + out.string() + scene + " --set simulation.filename=damaged",
                    "SEMTA_CACHE_DIR=" + tuned_cache.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err_lines(), 1) << r.err;
  EXPECT_NE(r.err.find("launch tuning cache " + file.string() + " is corrupt"), std::string::npos) << r.err;
  EXPECT_EQ(metrics_of(out / "damaged")["launch_tuning"], "default work-group sizes");
  EXPECT_EQ(test::read_text(out / "damaged" / "detections.csv"), test::read_text(out / "plain" / "detections.csv"));
  fs::remove_all(tuned_cache);
  fs::remove_all(plain_cache);
  fs::remove_all(out);
}

}  // namespace
