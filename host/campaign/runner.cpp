#include "campaign/runner.hpp"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include "campaign/trial_fields.hpp"
#include "cl/context.hpp"
#include "cl/device.hpp"
#include "cl/fft/backend_choice.hpp"
#include "core/errors.hpp"
#include "core/timing.hpp"
#include "dsp/range_doppler_processor.hpp"
#include "engine/plan.hpp"
#include "engine/session.hpp"
#include "sim/radar_parameters.hpp"

namespace semta::campaign {
namespace {

// The backend a plain run of point 0 would use (cl/fft/backend_choice.hpp:
// a cached measurement, else FFTW on a CPU device, else measured), fixed
// for the whole campaign.
std::string measure_fft(const Campaign& c, const scenario::Scene& scene) {
  cl::ClContext ctx(cl::select_device(c.device));
  const auto plan = engine::make_plan(scene);
  const auto layouts = engine::chain_fft_layouts(plan, sim::derive_radar(scene));
  return std::string(cl::fft::backend_name(cl::fft::select_fastest_backend(ctx, layouts).backend));
}

// Tasks per run_batch call: a point's tasks in chunks of this many batches,
// so that the scenes held at once stay few while a slot is refilled from the
// same chunk (a partial batch only at a chunk's end).
constexpr std::size_t kBatchesPerChunk = 16;

// The trials of `tasks`, batch at a time (batch > 1: point by point, in the
// tasks' order within a point), on one session; `notify` after each record.
long long run_batched(const Campaign& c, const std::vector<Point>& points,
                      const std::function<void(long long, const Point&, int, const engine::RunReport&)>& record,
                      const std::vector<long long>& tasks, const std::atomic<bool>* interrupted,
                      const std::function<void(long long)>& notify, engine::Session& session,
                      const engine::RunOptions& run_options, int batch) {
  std::vector<std::vector<long long>> by_point;  // in the order points first appear in `tasks`
  std::vector<long long> point_slot(points.size(), -1);
  for (const long long task : tasks) {
    const auto p = static_cast<std::size_t>(task / c.trials);
    if (point_slot[p] < 0) {
      point_slot[p] = static_cast<long long>(by_point.size());
      by_point.emplace_back();
    }
    by_point[static_cast<std::size_t>(point_slot[p])].push_back(task);
  }
  long long left = static_cast<long long>(tasks.size());
  const std::size_t chunk = static_cast<std::size_t>(batch) * kBatchesPerChunk;
  for (const auto& group : by_point)
    for (std::size_t from = 0; from < group.size(); from += chunk) {
      if (interrupted && interrupted->load()) return left;
      const std::vector<long long> part(group.begin() + static_cast<std::ptrdiff_t>(from),
                                        group.begin() + static_cast<std::ptrdiff_t>(std::min(group.size(), from + chunk)));
      const auto& point = points[static_cast<std::size_t>(part.front() / c.trials)];
      std::vector<scenario::Scene> scenes;
      for (const long long task : part) scenes.push_back(trial_scene(c, point, static_cast<int>(task % c.trials)));
      session.run_batch(scenes, batch, run_options, [&](std::size_t i, engine::RunReport&& report) {
        const long long task = part[i];
        record(task, point, static_cast<int>(task % c.trials), report);
        --left;
        notify(task);
      });
    }
  return left;
}

// The trials of `tasks` in order, on one session; `notify` after each record.
long long run_serial(const Campaign& c, const std::vector<Point>& points,
                     const std::function<void(long long, const Point&, int, const engine::RunReport&)>& record,
                     const std::vector<long long>& tasks, const std::atomic<bool>* interrupted,
                     const std::function<void(long long)>& notify, int batch = 1) {
  engine::Session session(c.device, c.fft == "auto" ? std::nullopt : std::optional<std::string>(c.fft));
  engine::RunOptions run_options;
  run_options.device = c.device;
  run_options.interrupted = interrupted;
  if (batch > 1) return run_batched(c, points, record, tasks, interrupted, notify, session, run_options, batch);
  long long left = static_cast<long long>(tasks.size());
  for (const long long task : tasks) {
    if (interrupted && interrupted->load()) break;
    const auto& point = points[static_cast<std::size_t>(task / c.trials)];
    const int trial = static_cast<int>(task % c.trials);
    const auto report = session.run(trial_scene(c, point, trial), run_options);
    if (interrupted && interrupted->load()) break;  // the trial stopped early: not a result
    record(task, point, trial, report);
    --left;
    notify(task);
  }
  return left;
}

// The campaign's record of a trial: its trials.csv fields in the store.
std::function<void(long long, const Point&, int, const engine::RunReport&)> store_record(const Campaign& c,
                                                                                          const TrialStore& store) {
  return [&c, &store](long long task, const Point& point, int trial, const engine::RunReport& report) {
    store.write(task, trial_fields(c, point, trial, report));
  };
}

// One finished task on the progress pipe (8 bytes: below PIPE_BUF, so workers' writes never interleave).
void write_task(int fd, long long task) {
  while (::write(fd, &task, sizeof task) < 0 && errno == EINTR) {
  }
}

}  // namespace

Shard parse_shard(const std::string& text) {
  // Digits only on both sides (std::stoi would take " 2", "+2" and "2x").
  const auto number = [](const std::string& t) {
    if (t.empty() || t.size() > 9 || t.find_first_not_of("0123456789") != std::string::npos) return -1;
    return std::stoi(t);
  };
  const auto slash = text.find('/');
  Shard s;
  s.index = slash == std::string::npos ? -1 : number(text.substr(0, slash));
  s.count = slash == std::string::npos ? -1 : number(text.substr(slash + 1));
  if (s.count < 1 || s.index < 1 || s.index > s.count || s.count > kMaxCampaignTasks)
    throw InputError("--shard " + text.substr(0, 40) + ": expected K/N with 1 <= K <= N <= " +
                     std::to_string(kMaxCampaignTasks) + ", e.g. 2/4");
  return s;
}

std::vector<long long> shard_tasks(long long tasks, const Shard& shard) {
  std::vector<long long> out;
  for (long long t = shard.index - 1; t < tasks; t += shard.count) out.push_back(t);
  return out;
}

std::string resolve_fft(const Campaign& c, const scenario::Scene& point0, bool in_process) {
  if (c.fft != "auto") return c.fft;
  if (in_process) return measure_fft(c, point0);
  int fds[2];
  if (::pipe(fds) != 0) throw IoError(std::string("pipe: ") + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) throw IoError(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    ::close(fds[0]);
    int rc = 1;
    try {
      const auto name = measure_fft(c, point0);
      rc = ::write(fds[1], name.data(), name.size()) == static_cast<ssize_t>(name.size()) ? 0 : 1;
    } catch (const std::exception& e) {
      std::cerr << "semta: " << e.what() << "\n";
    }
    ::_exit(rc);
  }
  ::close(fds[1]);
  std::string name;
  char buf[64];
  ssize_t n;
  while ((n = ::read(fds[0], buf, sizeof buf)) > 0 || (n < 0 && errno == EINTR))
    if (n > 0) name.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || name.empty())
    throw DeviceUnavailable("campaign " + c.name + ": choosing the FFT backend failed (set campaign.fft)");
  return name;
}

long long run_campaign_tasks(const Campaign& c, const std::vector<Point>& points, const TrialStore& store,
                             const RunnerOptions& options) {
  const auto owned = shard_tasks(task_count(c, points.size()), options.shard);
  const auto done = store.done();
  std::vector<long long> pending;
  for (const long long t : owned)
    if (!done.count(t)) pending.push_back(t);
  // Run trial-major (trial 0 of every point, then trial 1, ...) so that load
  // from other processes falls on every point alike and a stopped campaign
  // has every point's first trials; point-major when there are more points
  // than a session keeps chains, so that each shape is built once.
  if (points.size() <= engine::Session::kMaxChains)
    std::stable_sort(pending.begin(), pending.end(), [&](long long a, long long b) {
      return std::pair(a % c.trials, a / c.trials) < std::pair(b % c.trials, b / c.trials);
    });
  RunProgress progress;
  progress.total = static_cast<long long>(owned.size());
  progress.done = progress.total - static_cast<long long>(pending.size());
  Stopwatch watch;
  auto tick = [&](long long task) {
    progress.task = task;
    ++progress.done;
    ++progress.ran;
    progress.elapsed_s = watch.seconds();
    if (options.progress) options.progress(progress);
  };
  if (pending.empty()) return 0;

  const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(pending.size())));
  if (jobs == 1) {
    if (options.pocl_threads > 0) ::setenv("POCL_MAX_PTHREAD_COUNT", std::to_string(options.pocl_threads).c_str(), 1);
    return run_serial(c, points, store_record(c, store), pending, options.interrupted, tick, options.batch);
  }

  // J workers, each its own process and device session; each finished trial
  // is one byte on the pipe, for the progress line.
  int fds[2];
  if (::pipe(fds) != 0) throw IoError(std::string("pipe: ") + std::strerror(errno));
  const pid_t parent = ::getpid();
  std::vector<pid_t> workers;
  for (int j = 0; j < jobs; ++j) {
    std::vector<long long> mine;
    for (std::size_t k = static_cast<std::size_t>(j); k < pending.size(); k += static_cast<std::size_t>(jobs))
      mine.push_back(pending[k]);
    std::cout.flush();
    std::cerr.flush();
    const pid_t pid = ::fork();
    if (pid < 0) throw IoError(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
      ::close(fds[0]);
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // a killed campaign takes its workers with it
      if (::getppid() != parent) ::_exit(1);
      if (options.pocl_threads > 0)
        ::setenv("POCL_MAX_PTHREAD_COUNT", std::to_string(options.pocl_threads).c_str(), 1);
      int rc = 0;
      try {
        const auto left = run_serial(c, points, store_record(c, store), mine, options.interrupted,
                                     [&](long long t) { write_task(fds[1], t); }, options.batch);
        rc = left == 0 ? 0 : 130;
      } catch (const Error& e) {
        std::cerr << "semta: " << e.what() << "\n";
        rc = e.exit_code();
      } catch (const std::exception& e) {
        std::cerr << "semta: internal error: " << e.what() << "\n";
        rc = 1;
      }
      std::cout.flush();
      std::cerr.flush();
      ::_exit(rc);
    }
    workers.push_back(pid);
  }
  ::close(fds[1]);
  long long task = 0;
  std::size_t got = 0;
  bool forwarded = false;
  while (true) {
    const auto n = ::read(fds[0], reinterpret_cast<char*>(&task) + got, sizeof task - got);
    if (n < 0 && errno == EINTR) {
      if (options.interrupted && options.interrupted->load() && !forwarded) {
        for (const pid_t pid : workers) ::kill(pid, SIGTERM);  // each stops after its current frame
        forwarded = true;
      }
      continue;
    }
    if (n <= 0) break;  // every worker has closed its end
    got += static_cast<std::size_t>(n);
    if (got == sizeof task) {
      tick(task);
      got = 0;
    }
  }
  ::close(fds[0]);
  int worst = 0;
  for (const pid_t pid : workers) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
    if (rc != 0 && rc != 130) worst = std::max(worst, rc);
  }
  const auto recorded = store.done();
  long long left = 0;
  for (const long long t : owned) left += recorded.count(t) ? 0 : 1;
  if (worst == 2) throw InputError("campaign " + c.name + ": a worker stopped on bad input (see above)");
  if (worst != 0) throw Error("campaign " + c.name + ": a worker failed (see above); --resume runs what is missing");
  return left;
}

void visit_campaign_trials(const Campaign& c, const std::vector<Point>& points, const TrialVisitor& visit,
                           const std::atomic<bool>* interrupted,
                           const std::function<void(const RunProgress&)>& progress) {
  std::vector<long long> tasks;
  for (long long t = 0; t < task_count(c, points.size()); ++t) tasks.push_back(t);
  RunProgress p;
  p.total = static_cast<long long>(tasks.size());
  Stopwatch watch;
  const auto left = run_serial(
      c, points, [&](long long, const Point& point, int trial, const engine::RunReport& r) { visit(point, trial, r); },
      tasks, interrupted, [&](long long task) {
        ++p.done;
        ++p.ran;
        p.task = task;
        p.elapsed_s = watch.seconds();
        if (progress) progress(p);
      });
  if (left > 0) throw Interrupted("campaign " + c.name + ": interrupted after " + std::to_string(p.done) + " of " +
                                  std::to_string(p.total) + " trials");
}

}  // namespace semta::campaign
