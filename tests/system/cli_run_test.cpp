// `semta run` as a user runs it: the run directory (docs/run-directory.md), never
// overwriting, and interruption leaving nothing half-written.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "scenario/loader.hpp"
#include "scenario/writer.hpp"
#include "support/cli.hpp"

namespace {
using namespace semta;
namespace fs = std::filesystem;

std::string first_line(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  return line;
}

bool has_temporaries(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) return true;
  return false;
}

TEST(SystemCliRun, WritesTheRunDirectoryContract) {
  const auto out = test::fresh_temp_dir("run");
  const std::string args = "run --out " + out.string() +
                           " --set multi.simulation_time=0.3 --set simulation.timestampfile=false"
                           " --set simulation.filename=contract --seed 7";
  const auto r = test::run_cli(args);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto dir = out / "contract";
  EXPECT_EQ(first_line(dir / "units.csv"), "unit,x_m,y_m,z_m,boresight_deg");
  EXPECT_EQ(first_line(dir / "truth.csv"),
            "unit,frame,time_s,x_m,y_m,z_m,vx_mps,vy_mps,range_m,radial_velocity_mps,angle_deg,snr_db,target");
  EXPECT_EQ(first_line(dir / "detections.csv"),
            "unit,frame,time_s,range_m,radial_velocity_mps,angle_deg,power_db,snr_db,cells");
  EXPECT_EQ(first_line(dir / "tracks.csv"), "unit,track,frame,time_s,x_m,y_m,vx_mps,vy_mps,var_x,var_y,status");
  EXPECT_TRUE(fs::exists(dir / "metrics.json"));
  EXPECT_FALSE(fs::exists(dir / "run.h5"));  // save_mat = false: not written
  EXPECT_FALSE(fs::exists(dir / "figures"));
  EXPECT_FALSE(has_temporaries(dir));
  // scenario.toml is the fully resolved scene, with the --seed in it.
  const auto resolved = scenario::load_scene_file(dir / "scenario.toml");
  EXPECT_EQ(resolved.simulation.seed, 7);
  EXPECT_DOUBLE_EQ(resolved.multi.simulation_time, 0.3);
  // The summary states accuracy next to cost.
  EXPECT_NE(r.out.find("track RMSE"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("real-time"), std::string::npos) << r.out;
  const std::string metrics = test::read_text(dir / "metrics.json");
  for (const char* key : {"\"wall_s\"", "\"stages_s\"", "\"cpis\"", "\"rmse_position_m\"", "\"continuity\"",
                          "\"real_time_factor\"", "\"frames_skipped\""})
    EXPECT_NE(metrics.find(key), std::string::npos) << key;
  // A second run with the same name never overwrites the first.
  const auto again = test::run_cli(args);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_TRUE(fs::exists(out / "contract_2" / "metrics.json"));
  fs::remove_all(out);
}

TEST(SystemCliRun, SameSeedGivesTheSameResults) {
  const auto out = test::fresh_temp_dir("seed");
  const std::string args = "run --out " + out.string() +
                           " --set multi.simulation_time=0.2 --set simulation.timestampfile=false --seed 3"
                           " --set simulation.filename=";
  ASSERT_EQ(test::run_cli(args + "a").status, 0);
  ASSERT_EQ(test::run_cli(args + "b").status, 0);
  EXPECT_EQ(test::read_text(out / "a" / "detections.csv"), test::read_text(out / "b" / "detections.csv"));
  EXPECT_EQ(test::read_text(out / "a" / "tracks.csv"), test::read_text(out / "b" / "tracks.csv"));
  fs::remove_all(out);
}

// SIGINT and SIGTERM: exit 130, one line saying what was kept, no file
// left half-written, no result written as if the run had finished.
TEST(SystemCliRun, InterruptionLeavesNoPartialFile) {
  for (int sig : {SIGINT, SIGTERM}) {
    const auto out = test::fresh_temp_dir("interrupt");
    const auto err = out / "err.txt";
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const std::string e = err.string();
      FILE* f = std::freopen(e.c_str(), "w", stderr);
      (void)f;
      std::freopen("/dev/null", "w", stdout);
      const std::string o = out.string();
      execl(semta::test::kSemtaBinary, semta::test::kSemtaBinary, "run", "--out", o.c_str(), "--set", "simulation.timestampfile=false",
            "--set", "simulation.save_mat=true", static_cast<char*>(nullptr));
      _exit(127);
    }
    // Wait until the run is under way (scenario.toml written), then interrupt.
    const auto dir = out / "semta";
    for (int i = 0; i < 600 && !fs::exists(dir / "scenario.toml"); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    kill(pid, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 130) << "signal " << sig;
    const auto message = test::read_text(err);
    EXPECT_NE(message.find("interrupted"), std::string::npos) << message;
    EXPECT_NE(message.find("scenario.toml"), std::string::npos) << message;  // says what was kept
    EXPECT_FALSE(has_temporaries(dir));
    EXPECT_FALSE(fs::exists(dir / "metrics.json"));
    EXPECT_FALSE(fs::exists(dir / "run.h5"));
    EXPECT_TRUE(fs::exists(dir / "scenario.toml"));
    fs::remove_all(out);
  }
}

}  // namespace

namespace {

// save_figs alone makes every figure of the seed's view methods
// that a single-unit run can have (run.h5 is written for the cube figures).
TEST(SystemCliRun, SaveFigsAloneMakesEveryFigure) {
  const auto out = semta::test::fresh_temp_dir("figs");
  const auto r = semta::test::run_cli("run --out " + out.string() +
                                      " --set multi.simulation_time=0.6 --set multi.num_receivers=1"
                                      " --set simulation.save_figs=true --set simulation.timestampfile=false");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto figures = out / "semta" / "figures";
  for (const char* name : {"viewRCSFreq", "viewRCSAng", "viewTraj", "viewRxSignal", "viewCorrelationFFT",
                           "viewRangeTimeDomain", "viewRangeCube", "viewRDCube", "viewDetections", "viewSNR",
                           "viewTrackingSingle", "viewErrorsSingle"})
    EXPECT_GT(std::filesystem::file_size(figures / (std::string(name) + ".png")), 10000u) << name;
  std::filesystem::remove_all(out);
}

}  // namespace
