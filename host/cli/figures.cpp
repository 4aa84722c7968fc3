#include "cli/figures.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>

#include <cerrno>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "cli/figures_package.hpp"
#include "core/errors.hpp"
#include "io/atomic_file.hpp"

extern char** environ;

namespace semta::cli {
namespace {

// python3's environment: ours, with the package's folder first on PYTHONPATH
// (before an installed semta, so the figures are this binary's).
std::vector<std::string> child_environment(const std::filesystem::path& package_root) {
  constexpr std::string_view kName = "PYTHONPATH=";
  std::vector<std::string> env;
  std::string python_path = std::string(kName) + package_root.string();
  for (char** e = environ; *e; ++e) {
    const std::string_view entry(*e);
    if (entry.starts_with(kName)) {
      if (entry.size() > kName.size()) python_path.append(":").append(entry.substr(kName.size()));
    } else {
      env.emplace_back(entry);
    }
  }
  env.push_back(python_path);
  return env;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> p;
  for (auto& s : strings) p.push_back(s.data());
  p.push_back(nullptr);
  return p;
}

}  // namespace

namespace {

int run_semta_plot(std::vector<std::string> args, std::ostream& log);

}  // namespace

int make_figures(const std::filesystem::path& run_dir, const std::vector<std::string>& only,
                 const std::vector<std::string>& formats, std::ostream& log) {
  std::vector<std::string> args = {run_dir.string()};
  for (const auto& o : only) args.insert(args.end(), {"--only", o});
  for (const auto& f : formats) args.insert(args.end(), {"--format", f});
  return run_semta_plot(std::move(args), log);
}

int make_bench_figures(const std::filesystem::path& report_dir, const std::vector<std::string>& compare,
                       std::ostream& log) {
  std::vector<std::string> args = {report_dir.string()};
  for (const auto& c : compare) args.insert(args.end(), {"--compare", c});
  return run_semta_plot(std::move(args), log);
}

namespace {

int run_semta_plot(std::vector<std::string> plot_args, std::ostream& log) {
  // python3 as a child of ours, not through std::system: system() ignores
  // SIGINT in the caller while the child runs, so a Ctrl-C during plotting
  // was never seen by semta. Here the child inherits stdout/stderr, keeps
  // the default signal dispositions (exec resets caught ones), and the wait
  // polls the interruption flag: on SIGINT/SIGTERM to semta the child
  // gets SIGTERM (semta.plot removes its half-written figure and exits 130).
  // -P: the working directory is not put on sys.path, so a semta/ folder
  // where the user stands cannot stand in for the package.
  std::vector<std::string> args = {"python3", "-P", "-m", "semta.plot"};
  args.insert(args.end(), plot_args.begin(), plot_args.end());
  auto env = child_environment(figures_python_path());
  auto argv = pointers(args);
  auto envp = pointers(env);
  log.flush();
  std::fflush(nullptr);
  io::throw_if_interrupted("before drawing the figures");
  // The child gets a process group of its own: a Ctrl-C at the terminal (or
  // a SIGINT to semta's group) reaches semta alone, which forwards SIGTERM.
  // Sent to the group, SIGINT would also hit python3 while it is still
  // starting, before semta.plot's handlers exist, and the interpreter would
  // print its own fatal-error lines beside semta's one line.
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  pid_t child = 0;
  const int spawned = ::posix_spawnp(&child, "python3", nullptr, &attr, argv.data(), envp.data());
  posix_spawnattr_destroy(&attr);
  if (spawned != 0) return 127;
  int raw = 0;
  bool forwarded = false;
  for (;;) {
    const pid_t done = ::waitpid(child, &raw, WNOHANG);
    if (done == child) break;
    if (done < 0 && errno != EINTR) return 128;
    if (io::interruption_requested() && !forwarded) {
      ::kill(child, SIGTERM);
      forwarded = true;
    }
    const timespec poll{0, 20'000'000};
    ::nanosleep(&poll, nullptr);  // a signal cuts it short
  }
  const bool child_interrupted = (WIFEXITED(raw) && WEXITSTATUS(raw) == 130) ||
                                 (WIFSIGNALED(raw) && (WTERMSIG(raw) == SIGINT || WTERMSIG(raw) == SIGTERM));
  if (io::interruption_requested() || child_interrupted) throw Interrupted("interrupted while drawing the figures");
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128;
}

}  // namespace

std::vector<std::string> format_words(const std::vector<scenario::FigureFormat>& formats) {
  std::vector<std::string> words;
  for (auto f : formats) words.emplace_back(scenario::to_string(f));
  return words;
}

}  // namespace semta::cli
