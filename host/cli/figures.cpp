#include "cli/figures.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>

#include "cl/program_cache.hpp"
#include "core/embedded_files.hpp"
#include "core/errors.hpp"
#include "core/hash.hpp"
#include "io/atomic_file.hpp"

extern char** environ;

namespace semta::cli {
namespace {

// plot.py as a file: the source tree's copy for development, else the
// embedded one written once into the cache directory.
std::filesystem::path plot_script() {
  if (const char* dir = std::getenv("SEMTA_SCRIPT_DIR"); dir && *dir) return std::filesystem::path(dir) / "plot.py";
  const auto text = embedded::find("scripts/plot.py");
  if (!text) throw Error("scripts/plot.py is not embedded in this binary");
  auto dir = cl::ProgramCache::default_dir();
  if (dir.empty()) dir = std::filesystem::temp_directory_path() / "semta";
  std::filesystem::create_directories(dir);
  const auto path = dir / ("plot-" + hex64(fnv1a64(*text)) + ".py");
  if (!std::filesystem::exists(path)) io::write_file_atomic(path, *text);
  return path;
}

}  // namespace

int make_figures(const std::filesystem::path& run_dir, const std::vector<std::string>& only,
                 const std::vector<std::string>& formats, std::ostream& log) {
  // python3 as a child of ours, not through std::system: system() ignores
  // SIGINT in the caller while the child runs, so a Ctrl-C during plotting
  // was never seen by semta. Here the child inherits stdout/stderr, keeps
  // the default signal dispositions (exec resets caught ones), and the wait
  // polls the interruption flag: on SIGINT/SIGTERM to semta the child
  // gets SIGTERM (plot.py removes its half-written figure and exits 130).
  std::vector<std::string> args = {"python3", plot_script().string(), run_dir.string()};
  for (const auto& o : only) args.insert(args.end(), {"--only", o});
  for (const auto& f : formats) args.insert(args.end(), {"--format", f});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  log.flush();
  std::fflush(nullptr);
  io::throw_if_interrupted("before drawing the figures");
  // The child gets a process group of its own: a Ctrl-C at the terminal (or
  // a SIGINT to semta's group) reaches semta alone, which forwards SIGTERM.
  // Sent to the group, SIGINT would also hit python3 while it is still
  // starting, before plot.py's handlers exist, and the interpreter would
  // print its own fatal-error lines beside semta's one line.
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  pid_t child = 0;
  const int spawned = ::posix_spawnp(&child, "python3", nullptr, &attr, argv.data(), environ);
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

std::vector<std::string> format_words(const std::vector<scenario::FigureFormat>& formats) {
  std::vector<std::string> words;
  for (auto f : formats) words.emplace_back(scenario::to_string(f));
  return words;
}

}  // namespace semta::cli
