// Hardening, through the program as a user runs it: each class of bad input
// (file, --set and flag forms) exits 2 with one line and writes nothing;
// results without samples say n/a; `semta plot` names a corrupt file; and a
// run interrupted at any moment of its life exits 130 with nothing
// half-written under a final name.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "support/cli.hpp"

namespace {
namespace fs = std::filesystem;
using semta::test::run_cli;

bool is_empty_dir(const fs::path& d) { return !fs::exists(d) || fs::is_empty(d); }

// One line on stderr, exit 2, and the run's --out directory left empty.
void expect_refused(const std::string& args, const std::vector<std::string>& expected, const std::string& env = "") {
  const auto out = semta::test::fresh_temp_dir("refused");
  const auto r = run_cli(args + " --out " + out.string(), env);
  EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
  EXPECT_EQ(r.err_lines(), 1) << args << "\n" << r.err;
  for (const auto& e : expected) EXPECT_NE(r.err.find(e), std::string::npos) << args << ": " << r.err;
  EXPECT_TRUE(is_empty_dir(out)) << args << ": wrote into " << out;
  fs::remove_all(out);
}

TEST(SystemHardening, SceneThatIsNotARegularFileIsRefused) {
  const auto dir = semta::test::fresh_temp_dir("nonregular");
  const auto fifo = dir / "scene.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto big = dir / "big.toml";
  {
    std::ofstream f(big);
    const std::string comment = "# " + std::string(1000, 'x') + "\n";
    for (int i = 0; i < 1100; ++i) f << comment;  // 1.1 MB of comments: valid TOML, over the cap
  }
  // `timeout`: a FIFO or /dev/zero that is read would block or grow for ever.
  expect_refused("run " + dir.string(), {dir.string(), "not a regular file"}, "timeout 60");
  expect_refused("run /dev/zero", {"/dev/zero", "not a regular file"}, "timeout 60");
  expect_refused("run " + fifo.string(), {fifo.string(), "not a regular file"}, "timeout 60");
  expect_refused("run " + big.string(), {big.string(), "larger than 1024 KiB"}, "timeout 60");
  fs::remove_all(dir);
}

struct InputCase {
  std::string file;                   // scene file text ("" for none)
  std::string args;                   // --set / flag form
  std::vector<std::string> expected;  // substrings of the one line
};

TEST(SystemHardening, EveryInputClassIsRefusedBeforeAnythingIsWritten) {
  std::string big_array = "[";
  for (int i = 0; i < 500; ++i) big_array += (i ? "," : "") + std::to_string(i);
  big_array += "]";
  const std::vector<InputCase> cases = {
      {"[radar]\nn_p = 4294967360\n", "", {"scene.toml:2", "[radar] n_p", "got 4294967360"}},
      {"", "--set radar.n_p=4294967360", {"--set radar.n_p=4294967360", "got 4294967360"}},
      {"", "--seed -5", {"--seed -5", "[0, 4294967295]"}},
      {"", "--seed ''", {"--seed ''", "got nothing"}},
      {"", "--seed 0x10", {"--seed 0x10", "got \"0x10\""}},
      {"", "--seed 4294967296", {"--seed 4294967296", "got 4294967296"}},
      {"", "--set 'radar.prf=5000\nradar.n_p=3'", {"on one line"}},
      {"[multi]\ntiming_jitter = 0.02\n", "", {"scene.toml:2", "[multi] timing_jitter", "time order"}},
      {"", "--set multi.timing_jitter=0.02", {"--set multi.timing_jitter=0.02", "time order"}},
      {"", "--set multi.dist_from_center=0 --set target.trajectory.model=static --set 'target.trajectory.pos_st=[0,0,0]'",
       {"the target comes within 0 m", "closest approach"}},
      {"[radar]\nf_c = 16.0\n", "", {"scene.toml:2", "[radar] f_c", "got 16"}},
      {"", "--set radar.f_c=1e308", {"--set radar.f_c=1e308", "[radar] f_c"}},
      {"", "--set radar.Pfa=0.5", {"[radar] Pfa", "got 0.5"}},
      {"[radar]\nn_ant = 1\n", "", {"scene.toml:2", "[radar] n_ant", "within 25%"}},
      {"", "--set radar.n_ant=1", {"--set radar.n_ant=1", "within 25%"}},
      {"", "--set simulation.save_mat=true --set simulation.saved_frame=100000", {"[simulation] saved_frame", "frames of the run"}},
      {"[simulation]\nfilename = \"" + std::string(300, 'a') + "\"\n", "", {"[simulation] filename", "at most 200 characters"}},
      {"", "--set simulation.filename=" + std::string(300, 'a'), {"[simulation] filename", "at most 200 characters"}},
      {"", "--set 'radar.num_guard=[2, 200]'", {"--set radar.num_guard=[2, 200]", "[radar] num_guard"}},
      {"", "--set radar.EKF=true", {"--set radar.EKF=true", "OBSOLETE"}},
      {"[radar]\nEKF = true\n", "", {"scene.toml:2", "OBSOLETE"}},
      {"", "--set 'radar.num_guard=" + big_array + "'", {"[radar] num_guard", "(500 elements)"}},
      {"[radar]\nnum_guard = " + big_array + "\n", "", {"[radar] num_guard", "(500 elements)"}},
      {"", "--post http://127.0.0.1:99999", {"post URL http://127.0.0.1:99999", "expected 1 to 65535"}},
      {"", "--post 'http://a b:8470'", {"post URL http://a b:8470", "no spaces"}},
      {"", "--post http://:8470", {"post URL http://:8470", "expected a host"}},
      {"[simulation]\nserver_IP = \"127.0.0.1:0\"\n", "", {"scene.toml:2", "[simulation] server_IP", "1 to 65535"}},
  };
  const auto dir = semta::test::fresh_temp_dir("inputs");
  for (const auto& c : cases) {
    std::string args = "run";
    if (!c.file.empty()) {
      std::ofstream(dir / "scene.toml") << c.file;
      args += " " + (dir / "scene.toml").string();
    }
    expect_refused(args + " " + c.args, c.expected);
    EXPECT_EQ(run_cli("plan " + (c.file.empty() ? std::string() : (dir / "scene.toml").string()) + " " +
                      (c.args.rfind("--seed", 0) == 0 ? std::string() : c.args))
                  .status,
              c.args.rfind("--seed", 0) == 0 ? 0 : 2)
        << "plan: " << c.file << c.args;
  }
  fs::remove_all(dir);
}

TEST(SystemHardening, UnknownCommandIsNamed) {
  const auto r = run_cli("frobnicate --set radar.prf=1");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err_lines(), 1) << r.err;
  EXPECT_NE(r.err.find("unknown command 'frobnicate'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("run"), std::string::npos) << r.err;
}

// One frame: no track can be confirmed, so there is no error to report.
TEST(SystemHardening, NoTrackReportsNotAvailableNotZero) {
  const auto out = semta::test::fresh_temp_dir("notrack");
  const auto r = run_cli("run --out " + out.string() +
                         " --set multi.simulation_time=0.03 --set multi.num_receivers=1"
                         " --set simulation.timestampfile=false --set simulation.save_mat=true --set simulation.saved_frame=0");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << "a successful run prints nothing on stderr: " << r.err;
  EXPECT_NE(r.out.find("n/a"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("0.00 m "), std::string::npos) << r.out;
  const auto m = nlohmann::json::parse(semta::test::read_text(out / "semta" / "metrics.json"));
  const auto& track = m["units"][0]["errors"]["track"];
  ASSERT_EQ(track["samples"], 0) << track.dump();
  for (const char* k : {"rmse_range_m", "rmse_radial_velocity_mps", "rmse_angle_deg", "rmse_position_m"})
    EXPECT_TRUE(track[k].is_null()) << k << ": " << track.dump();
  fs::remove_all(out);
}

// semta.plot checks every file before the first figure: a truncated one is
// named, exit 2, one line, no traceback, no "install" hint.
TEST(SystemHardening, PlotNamesATruncatedFileAndStops) {
  const auto out = semta::test::fresh_temp_dir("corrupt");
  ASSERT_EQ(run_cli("run --out " + out.string() +
                    " --set multi.simulation_time=0.1 --set multi.num_receivers=1"
                    " --set simulation.timestampfile=false --set simulation.save_mat=true --set simulation.saved_frame=0")
                .status,
            0);
  const auto good = out / "semta";
  for (const std::string name : {"run.h5", "truth.csv", "metrics.json", "units.csv"}) {
    const auto bad = out / ("bad-" + name);
    fs::copy(good, bad, fs::copy_options::recursive);
    const auto size = fs::file_size(bad / name);
    fs::resize_file(bad / name, name == "units.csv" ? 0 : size / 2);
    const auto r = run_cli("plot " + bad.string());
    EXPECT_EQ(r.status, 2) << name << ": " << r.err;
    EXPECT_EQ(r.err_lines(), 1) << name << ": " << r.err;
    EXPECT_NE(r.err.find((bad / name).string()), std::string::npos) << name << ": " << r.err;
    EXPECT_EQ(r.err.find("Traceback"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("install"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(bad / "figures")) << name << ": drew figures before stopping";
  }
  fs::remove_all(out);
}

// ---------------------------------------------------------------- signals

double now_s() {
  timespec t{};
  clock_gettime(CLOCK_REALTIME, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

double mtime_s(const fs::path& p) {
  struct stat st {};
  if (::stat(p.c_str(), &st) != 0) return -1;
  return st.st_mtim.tv_sec + 1e-9 * st.st_mtim.tv_nsec;
}

const char* const kShortRun[] = {"run", "--set", "multi.simulation_time=0.3", "--set", "multi.num_receivers=1",
                                 "--set", "simulation.save_figs=true", "--set", "simulation.timestampfile=false"};

pid_t start_run(const fs::path& out, const fs::path& err) {
  const pid_t pid = fork();
  if (pid == 0) {
    ::setpgid(0, 0);  // its own group: a Ctrl-C to it reaches semta and python3, not the test
    if (!std::freopen(err.c_str(), "w", stderr) || !std::freopen("/dev/null", "w", stdout)) _exit(126);
    std::vector<const char*> argv = {semta::test::kSemtaBinary};
    for (const char* a : kShortRun) argv.push_back(a);
    const std::string o = out.string();
    argv.push_back("--out");
    argv.push_back(o.c_str());
    argv.push_back(nullptr);
    execv(semta::test::kSemtaBinary, const_cast<char* const*>(argv.data()));
    _exit(127);
  }
  if (pid > 0) ::setpgid(pid, pid);  // also here, so the group exists before we signal it
  return pid;
}

// Waits at most `limit_s`; -1 when the run is still going.
int wait_for(pid_t pid, double limit_s) {
  const double end = now_s() + limit_s;
  int status = 0;
  while (now_s() < end) {
    if (waitpid(pid, &status, WNOHANG) == pid) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return -1;
}

// Waits until a name starting with `prefix` is in `dir` (polling every
// millisecond); the exit status if the run ended first, else -1.
int wait_for_file(pid_t pid, const fs::path& dir, const std::string& prefix, double limit_s) {
  const double end = now_s() + limit_s;
  int status = 0;
  while (now_s() < end) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.path().filename().string().rfind(prefix, 0) == 0) return -1;
    if (waitpid(pid, &status, WNOHANG) == pid) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return -1;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// A file under its final name is whole: the check each kind allows.
std::string incomplete(const fs::path& p) {
  const std::string name = p.filename().string();
  const std::string text = semta::test::read_text(p);
  if (ends_with(name, ".csv")) {
    if (text.empty() || text.back() != '\n') return "no final newline";
    std::istringstream lines(text);
    std::string line;
    std::getline(lines, line);
    const auto fields = std::count(line.begin(), line.end(), ',');
    while (std::getline(lines, line))
      if (std::count(line.begin(), line.end(), ',') != fields) return "a short row";
    return "";
  }
  if (ends_with(name, ".json")) return nlohmann::json::accept(text) ? "" : "not JSON";
  if (ends_with(name, ".toml")) return text.empty() || text.back() != '\n' ? "no final newline" : "";
  if (ends_with(name, ".png")) return ends_with(text, std::string("IEND\xae\x42\x60\x82", 8)) ? "" : "no IEND chunk";
  if (ends_with(name, ".h5")) {
    const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) return "not an HDF5 file";
    H5Fclose(f);
    return "";
  }
  return "unexpected file";
}

// Interrupts the short run at 20 moments spread over its life (measured on
// an uninterrupted run of the same scene): loading and the frame loop (6),
// writing the CSVs and run.h5 (4, at the sight of a file), and drawing the
// figures (10). SIGINT goes to the
// process group (a Ctrl-C: semta and python3 both get it), SIGTERM to semta
// alone, alternately. Every exit is 130 with one line, and every file left
// under a final name is whole.
TEST(SystemHardening, InterruptedAtTwentyMomentsLeavesNothingHalfWritten) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // a bad file is reported by incomplete(), not printed
  const auto base = semta::test::fresh_temp_dir("moments");
  double t_units = 0, t_metrics = 0, t_end = 0;
  {
    const auto out = base / "reference";
    const double t0 = now_s();
    const pid_t pid = start_run(out, base / "reference.err");
    ASSERT_GT(pid, 0);
    const int status = wait_for(pid, 600);
    ASSERT_TRUE(status >= 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0)
        << semta::test::read_text(base / "reference.err");
    t_end = now_s() - t0;
    t_units = mtime_s(out / "semta" / "units.csv") - t0;
    t_metrics = mtime_s(out / "semta" / "metrics.json") - t0;
    ASSERT_TRUE(t_units > 0 && t_metrics >= t_units && t_end > t_metrics);
  }
  // A moment is a time after the start or, for the output files (written in
  // tens of milliseconds), the first sight of a file: the signal then lands
  // while the next one is being written.
  struct Moment {
    double at_s;
    std::string file;  // non-empty: signal as soon as this name (or a prefix of it) shows in the run directory
  };
  std::vector<Moment> moments;
  for (int i = 0; i < 6; ++i) moments.push_back({t_units * (i + 0.5) / 6, ""});  // loading, kernels, frames
  for (const char* f : {"units.csv", "truth.csv", "tracks.csv", "run.h5.tmp-"}) moments.push_back({t_end, f});
  for (int i = 0; i < 10; ++i) moments.push_back({t_metrics + (t_end - t_metrics) * (i + 0.5) / 11.5, ""});  // figures

  std::map<std::string, int> phases;
  for (std::size_t k = 0; k < moments.size(); ++k) {
    const int sig = k % 2 == 0 ? SIGINT : SIGTERM;
    double at = moments[k].at_s;
    const std::string& file = moments[k].file;
    bool interrupted = false;
    for (int attempt = 0; attempt < 4 && !interrupted; ++attempt, at *= 0.7) {
      const auto out = base / ("m" + std::to_string(k) + "-" + std::to_string(attempt));
      const auto err = out.string() + ".err";
      const double t0 = now_s();
      const pid_t pid = start_run(out, err);
      ASSERT_GT(pid, 0);
      if (!file.empty()) {
        if (wait_for_file(pid, out / "semta", file, 600) >= 0) continue;  // the run ended without it
      } else if (wait_for(pid, at - (now_s() - t0)) >= 0) {
        continue;  // finished before the moment (a faster run): try earlier
      }
      if (sig == SIGINT) ::kill(-pid, SIGINT);
      else ::kill(pid, SIGTERM);
      const int status = wait_for(pid, 300);
      if (status < 0) ::kill(-pid, SIGKILL);
      ASSERT_GE(status, 0) << "moment " << k << ": no exit 300 s after the signal";
      // Exit 0: the run ended between our look and the signal (a run a little
      // faster than the reference). Try earlier; a run that ignored signals
      // would end so at every attempt and fail below.
      if (WIFEXITED(status) && WEXITSTATUS(status) == 0) continue;
      interrupted = true;
      const std::string message = semta::test::read_text(err);
      EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 130)
          << "moment " << k << " (" << at << " s, signal " << sig << "): status " << status << "\n" << message;
      EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << "moment " << k << ":\n" << message;
      EXPECT_NE(message.find("interrupted"), std::string::npos) << message;
      const auto dir = out / "semta";
      std::string kept;
      std::error_code ec_ignored;  // interrupted before the --out directory was made: nothing to look at
      for (const auto& e : fs::recursive_directory_iterator(out, fs::directory_options::none, ec_ignored)) {
        if (!e.is_regular_file()) continue;
        const auto rel = fs::relative(e.path(), out).string();
        EXPECT_EQ(rel.find(".tmp"), std::string::npos) << "moment " << k << ": temporary left: " << rel;
        const auto why = incomplete(e.path());
        EXPECT_EQ(why, "") << "moment " << k << ": " << rel << " is under its final name but " << why;
        kept += rel.substr(rel.find('/') + 1) + " ";
      }
      const std::string phase = !fs::exists(dir / "units.csv")     ? "before writing"
                                : !fs::exists(dir / "metrics.json") ? "writing files"
                                                                    : "drawing figures";
      ++phases[phase];
      std::cout << "moment " << k << (file.empty() ? " at " + std::to_string(at) + " s" : " at the sight of " + file)
                << " of a " << t_end << " s run, signal " << sig << ": " << phase
                << "; kept " << kept << "\n";
    }
    EXPECT_TRUE(interrupted) << "moment " << k << ": every attempt finished (exit 0) before or despite its signal";
  }
  for (const auto& [phase, n] : phases) std::cout << n << " moment(s) " << phase << "\n";
  fs::remove_all(base);
}

}  // namespace
