// Campaign runner: per-trial overhead against a bare run of the
// same scene, trials per second against --jobs / --pocl-threads, and peak
// RSS against the number of trials. Commands and results: bench/README.md.
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "campaign/campaign_file.hpp"
#include "campaign/trial_fields.hpp"
#include "campaign/trial_store.hpp"
#include "core/timing.hpp"
#include "engine/session.hpp"

namespace {
using namespace semta;
namespace fs = std::filesystem;

fs::path semta_binary() { return fs::read_symlink("/proc/self/exe").parent_path() / "semta"; }

fs::path scratch(const std::string& tag) {
  const auto d = fs::temp_directory_path() / ("semta-bench-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Runs `semta args...`; returns the wall seconds and (through rss_kib) its peak RSS.
double run_semta(const std::vector<std::string>& args, long* rss_kib = nullptr) {
  const auto bin = semta_binary().string();
  Stopwatch w;
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv{const_cast<char*>(bin.c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    std::freopen("/dev/null", "w", stdout);
    ::execv(bin.c_str(), argv.data());
    ::_exit(127);
  }
  int status = 0;
  rusage u{};
  ::wait4(pid, &status, 0, &u);
  if (rss_kib) *rss_kib = u.ru_maxrss;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("semta " + args.front() + " failed");
  return w.seconds();
}

// A ~1 s trial on this machine: the default scene, one unit, 1 s.
const std::vector<std::string> kOneSecond = {"multi.num_receivers=1", "multi.simulation_time=1.0"};

// Arg 0: a bare run (a fresh session: context, programs, FFT choice, buffers, as `semta run`);
// Arg 1: a campaign trial (the session reused, the row assembled and recorded with fsync);
// Arg 2: the reused session's run alone (no record): the runner's own cost is Arg 1 - Arg 2.
void BM_CampaignTrialOverhead(benchmark::State& state) {
  const int mode = static_cast<int>(state.range(0));
  campaign::Campaign c;
  c.name = "bench";
  c.fft = "fftw";
  c.overrides = kOneSecond;
  const auto points = campaign::campaign_points(c);
  const auto scene = campaign::trial_scene(c, points[0], 0);
  const auto dir = scratch("overhead");
  const campaign::TrialStore store(dir);
  store.create();
  engine::Session session("", std::string("fftw"));
  (void)session.run(scene, {});  // warm: the shape is built once
  long long task = 0;
  double setup = 0;
  for (auto _ : state) {
    if (mode == 0) {
      engine::RunOptions o;
      o.fft = "fftw";
      const auto r = engine::run_scene(scene, o);
      setup += r.result.setup_s;
    } else {
      const auto r = session.run(scene, {});
      setup += r.result.setup_s;
      if (mode == 1) store.write(task++, campaign::trial_fields(c, points[0], 0, r));
    }
  }
  state.counters["setup_s_per_trial"] = setup / static_cast<double>(state.iterations());
  state.SetLabel(mode == 0 ? "bare run (fresh session)" : mode == 1 ? "campaign trial (session reused, recorded)"
                                                                     : "reused session, no record");
  fs::remove_all(dir);
}
BENCHMARK(BM_CampaignTrialOverhead)->Arg(0)->Arg(1)->Arg(2)->Iterations(4)->Unit(benchmark::kSecond)->UseRealTime();

// The runner's own per-trial work, alone: the row assembled from a report
// and recorded durably (temporary file, fsync, rename, fsync of the folder).
void BM_CampaignTrialRecord(benchmark::State& state) {
  campaign::Campaign c;
  c.name = "bench";
  c.overrides = {"multi.num_receivers=1", "multi.simulation_time=0.2"};
  const auto points = campaign::campaign_points(c);
  engine::Session session("", std::string("fftw"));
  const auto report = session.run(campaign::trial_scene(c, points[0], 0), {});
  const auto dir = scratch("record");
  const campaign::TrialStore store(dir);
  store.create();
  long long task = 0;
  for (auto _ : state) store.write(task++, campaign::trial_fields(c, points[0], 0, report));
  fs::remove_all(dir);
}
BENCHMARK(BM_CampaignTrialRecord)->Unit(benchmark::kMillisecond)->UseRealTime();

// Trials per second of a 16-trial campaign (0.2 s one-unit trials), for
// --jobs J (range 0) and --pocl-threads T (range 1; 0: PoCL's default, one per core).
void BM_CampaignJobs(benchmark::State& state) {
  const auto jobs = std::to_string(state.range(0)), threads = std::to_string(state.range(1));
  const auto dir = scratch("jobs");
  std::ofstream(dir / "c.toml") << "[campaign]\nname = \"jobs\"\ntrials = 16\nseed = 5\nfft = \"fftw\"\n"
                                   "set = [\"multi.num_receivers=1\", \"multi.simulation_time=0.4\"]\n";
  double wall = 0;
  int n = 0;
  for (auto _ : state) {
    fs::remove_all(dir / "out");
    wall += run_semta({"campaign", (dir / "c.toml").string(), "--out", (dir / "out").string(), "--jobs", jobs,
                       "--pocl-threads", threads});
    ++n;
  }
  state.counters["trials_per_s"] = 16.0 * n / wall;
  state.SetLabel("--jobs " + jobs + " --pocl-threads " + threads);
  fs::remove_all(dir);
}
BENCHMARK(BM_CampaignJobs)
    ->Args({1, 0})->Args({2, 0})->Args({2, 1})->Args({1, 1})->Args({3, 1})
    ->Iterations(2)->Unit(benchmark::kSecond)->UseRealTime();

// Peak RSS of a campaign of N near-free trials (every frame below min_SNR:
// fast_simulation skips the signal level): memory must not grow with N.
void BM_CampaignPeakRss(benchmark::State& state) {
  const auto trials = std::to_string(state.range(0));
  const auto dir = scratch("rss");
  std::ofstream(dir / "c.toml") << "[campaign]\nname = \"rss\"\ntrials = " << trials
                                << "\nseed = 1\nfft = \"fftw\"\nset = [\"multi.num_receivers=1\", "
                                   "\"multi.simulation_time=0.1\", \"simulation.fast_simulation=true\", "
                                   "\"radar.min_SNR=100\"]\n";
  long rss = 0;
  double wall = 0;
  for (auto _ : state) {
    fs::remove_all(dir / "out");
    wall += run_semta({"campaign", (dir / "c.toml").string(), "--out", (dir / "out").string()}, &rss);
  }
  state.counters["peak_rss_mib"] = static_cast<double>(rss) / 1024.0;
  state.counters["trials_per_s"] = static_cast<double>(state.range(0)) * state.iterations() / wall;
  fs::remove_all(dir);
}
BENCHMARK(BM_CampaignPeakRss)->Arg(100)->Arg(10000)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
