#include "cli/figures.hpp"

#include <sys/wait.h>

#include <cstdlib>

#include "cl/program_cache.hpp"
#include "core/embedded_files.hpp"
#include "core/errors.hpp"
#include "core/hash.hpp"
#include "io/atomic_file.hpp"

namespace semta::cli {
namespace {

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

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
  std::string cmd = "python3 " + quoted(plot_script().string()) + " " + quoted(run_dir.string());
  for (const auto& o : only) cmd += " --only " + quoted(o);
  for (const auto& f : formats) cmd += " --format " + quoted(f);
  log.flush();
  const int raw = std::system(cmd.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128;
}

std::vector<std::string> format_words(const std::vector<scenario::FigureFormat>& formats) {
  std::vector<std::string> words;
  for (auto f : formats) words.emplace_back(scenario::to_string(f));
  return words;
}

}  // namespace semta::cli
