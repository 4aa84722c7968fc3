// No-simulation mode, through the program: [simulation] no_simulation = true runs
// without any OpenCL device, replays trial by trial, lists the signal-level
// stages it leaves out, and refuses bad or stale curve files (exit 2, one
// line naming the file and line) in the style of hardening_test.cpp.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "support/cli.hpp"

namespace {
namespace fs = std::filesystem;
using semta::test::run_cli;

const std::string kNoSim = " --set simulation.no_simulation=true --set simulation.timestampfile=false";

fs::path curves_copy(const std::string& tag) {
  const auto dir = semta::test::fresh_temp_dir(tag);
  for (const auto& e : fs::directory_iterator(fs::path(semta::test::kSourceDir) / "scenarios" / "curves"))
    fs::copy_file(e.path(), dir / e.path().filename());
  return dir;
}

std::string text_of(const fs::path& p) { return semta::test::read_text(p); }
void write_text(const fs::path& p, const std::string& s) { std::ofstream(p) << s; }

// Line number (1-based) of the first line starting with `prefix`.
int line_of(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.rfind(prefix, 0) == 0) return n;
  return -1;
}

TEST(SystemNoSimulation, RunsWithoutAnyOpenCLPlatformAndReplays) {
  const auto out = semta::test::fresh_temp_dir("nosim_run");
  // No ICD vendor directory and no device 99: a run that made a context would fail.
  const std::string env = "OCL_ICD_VENDORS=/nonexistent OCL_ICD_FILENAMES=";
  const std::string args = "run" + kNoSim + " --set multi.simulation_time=3 --device 99 --out " + out.string();
  const auto a = run_cli(args + " --set simulation.filename=a", env);
  ASSERT_EQ(a.status, 0) << a.err;
  const auto b = run_cli(args + " --set simulation.filename=b", env);
  ASSERT_EQ(b.status, 0) << b.err;
  const auto c = run_cli(args + " --set simulation.filename=c --set simulation.trial=1", env);
  ASSERT_EQ(c.status, 0) << c.err;
  const auto da = text_of(out / "a" / "detections.csv"), db = text_of(out / "b" / "detections.csv"),
             dc = text_of(out / "c" / "detections.csv");
  EXPECT_GT(std::count(da.begin(), da.end(), '\n'), 100) << "3 s of 3 units should detect the 10 dBsm target";
  EXPECT_EQ(da, db) << "the same (seed, trial) must draw the same detections";
  EXPECT_NE(da, dc) << "another trial draws other numbers";
  EXPECT_EQ(text_of(out / "a" / "tracks.csv"), text_of(out / "b" / "tracks.csv"));
  EXPECT_TRUE(fs::exists(out / "a" / "tracks_multi.csv"));
  fs::remove_all(out);
}

TEST(SystemNoSimulation, PlanListsEveryLeftOutStageAndNoBuffer) {
  const auto r = run_cli("plan --set simulation.no_simulation=true");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* stage : {"echo synthesis", "receiver noise", "beamforming", "range processing",
                            "doppler processing", "cfar", "binary m-of-n integration", "incoherent integration",
                            "clustering", "estimation"}) {
    const auto at = r.out.find(std::string("  ") + stage + " ");
    ASSERT_NE(at, std::string::npos) << stage << "\n" << r.out;
    const auto line = r.out.substr(at, r.out.find('\n', at) - at);
    EXPECT_NE(line.find("left out  no_simulation = true:"), std::string::npos) << line;
  }
  EXPECT_NE(r.out.find("detection simulator"), std::string::npos);
  EXPECT_NE(r.out.find("total 0 MiB (0 bytes"), std::string::npos) << r.out;
  const auto waveform = run_cli("plan");
  EXPECT_EQ(waveform.out.find("total 0 MiB (0 bytes"), std::string::npos) << "the waveform plan has buffers";
}

struct CurveCase {
  std::string name;                                   // what is wrong
  std::string file;                                   // which curve file is damaged
  std::function<std::string(const std::string&)> damage;
  std::function<std::vector<std::string>(const std::string&)> expected;  // from the damaged text
};

std::string replace_first(std::string s, const std::string& what, const std::string& by) {
  const auto at = s.find(what);
  if (at != std::string::npos) s.replace(at, what.size(), by);
  return s;
}

TEST(SystemNoSimulation, BadOrStaleCurveFilesExit2NamingFileAndLine) {
  const std::vector<CurveCase> cases = {
      {"missing column", "detection.csv",
       [](const std::string& t) { return replace_first(t, "integration,snr_db,pd,pd_ci95,frames", "integration,snr_db,p_d,pd_ci95,frames"); },
       [](const std::string& t) {
         return std::vector<std::string>{"detection.csv:" + std::to_string(line_of(t, "integration,")), "'pd'"};
       }},
      {"NaN", "measured_snr.csv",
       [](const std::string& t) {
         const auto header = t.find("integration,snr_db,gain_db");
         const auto row = t.find('\n', header) + 1;
         const auto comma = t.find(',', t.find(',', row) + 1);
         return t.substr(0, comma + 1) + "nan" + t.substr(t.find(',', comma + 1));
       },
       [](const std::string& t) {
         return std::vector<std::string>{"measured_snr.csv:" + std::to_string(line_of(t, "integration,") + 1),
                                         "'gain_db'", "finite"};
       }},
      {"non-monotone SNR axis", "detection.csv",
       [](const std::string& t) {
         const auto header = t.find("integration,snr_db,pd");
         const auto r1 = t.find('\n', header) + 1, r2 = t.find('\n', r1) + 1, r3 = t.find('\n', r2) + 1;
         return t.substr(0, r1) + t.substr(r2, r3 - r2) + t.substr(r1, r2 - r1) + t.substr(r3);
       },
       [](const std::string& t) {
         return std::vector<std::string>{"detection.csv:" + std::to_string(line_of(t, "integration,") + 2), "increase"};
       }},
      {"wrong scene hash", "false_measurements.csv",
       [](const std::string& t) { return replace_first(t, "# radar_hash: ", "# radar_hash: 0"); },
       [](const std::string& t) {
         return std::vector<std::string>{"false_measurements.csv:" + std::to_string(line_of(t, "# radar_hash:")),
                                         "another radar"};
       }},
  };
  for (const auto& c : cases) {
    const auto dir = curves_copy("nosim_curves");
    const auto damaged = c.damage(text_of(dir / c.file));
    write_text(dir / c.file, damaged);
    const auto out = semta::test::fresh_temp_dir("nosim_refused");
    const auto r = run_cli("run" + kNoSim + " --set simulation.curves=" + dir.string() + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << c.name << "\n" << r.err;
    EXPECT_EQ(r.err_lines(), 1) << c.name << "\n" << r.err;
    for (const auto& e : c.expected(damaged)) EXPECT_NE(r.err.find(e), std::string::npos) << c.name << ": " << e << " in " << r.err;
    EXPECT_TRUE(fs::is_empty(out)) << c.name << ": wrote into " << out;
    fs::remove_all(dir);
    fs::remove_all(out);
  }
}

TEST(SystemNoSimulation, SceneOfAnotherRadarIsRefusedNamingTheKeys) {
  const auto out = semta::test::fresh_temp_dir("nosim_other_radar");
  const auto r = run_cli("run" + kNoSim + " --set radar.n_p=32 --set radar.det_m=2 --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err_lines(), 1) << r.err;
  EXPECT_NE(r.err.find("radar.n_p = 32 (curves: 64)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("radar.det_m = 2 (curves: 3)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("semta calibrate"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(out));
  fs::remove_all(out);
}

// The curves' validity range (the validity.* lines of their header) is checked
// before the first frame: units 13 km out give a truth SNR near 7.7 dB, below the
// built-in curves' 9-45 dB; refused with one line, run with allow or warn.
TEST(SystemNoSimulation, SceneOutsideTheCurvesValidityIsRefusedUnlessAllowed) {
  const auto out = semta::test::fresh_temp_dir("nosim_outside");
  const std::string far = "run" + kNoSim + " --set multi.simulation_time=0.5 --set multi.dist_from_center=13000.0 --out " +
                          out.string();
  const auto refused = run_cli(far);
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_EQ(refused.err_lines(), 1) << refused.err;
  EXPECT_NE(refused.err.find("semta: no_simulation: unit 0's truth SNR "), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find(" dB is outside the curves' validity 9.0-45.0 dB (scenarios/curves/detection.csv); "
                             "set simulation.outside_curves = \"allow\" to run anyway"),
            std::string::npos)
      << refused.err;
  EXPECT_TRUE(fs::is_empty(out));

  const auto allowed = run_cli(far + " --set simulation.outside_curves=allow --set simulation.filename=allow");
  EXPECT_EQ(allowed.status, 0) << allowed.err;
  EXPECT_TRUE(fs::exists(out / "allow" / "truth.csv"));
  EXPECT_EQ(allowed.err.find("outside the curves' validity"), std::string::npos) << allowed.err;

  const auto warned = run_cli(far + " --set simulation.outside_curves=warn --set simulation.filename=warn");
  EXPECT_EQ(warned.status, 0) << warned.err;
  EXPECT_NE(warned.err.find("semta: warning: no_simulation: unit 0's truth SNR "), std::string::npos) << warned.err;

  // A range outside a curve set's validity names the range.
  const auto dir = curves_copy("nosim_outside_curves");
  auto text = text_of(dir / "detection.csv");
  const auto at = text.find("# validity.range_m = [2000, 11500]");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 34, "# validity.range_m = [5000, 11500]");
  write_text(dir / "detection.csv", text);
  const auto near = run_cli("run" + kNoSim + " --set multi.simulation_time=0.5 --set simulation.curves=" + dir.string() +
                            " --set simulation.filename=near --out " + out.string());
  EXPECT_EQ(near.status, 2) << near.err;
  EXPECT_NE(near.err.find("semta: no_simulation: unit 0's truth range "), std::string::npos) << near.err;
  EXPECT_NE(near.err.find(" m is outside the curves' validity 5000-11500 m (" + (dir / "detection.csv").string() + ")"),
            std::string::npos)
      << near.err;
  fs::remove_all(out);
  fs::remove_all(dir);
}

}  // namespace
