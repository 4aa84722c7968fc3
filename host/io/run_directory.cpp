#include "io/run_directory.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <chrono>
#include <ctime>

#include "core/errors.hpp"

namespace semta::io {
namespace {

// The temporaries of io/atomic_file ("<name>.tmp-<pid>") and of semta.plot's
// save_atomic (".<name>.<random>.<fmt>.tmp").
bool is_temporary(const std::filesystem::path& p) {
  const auto name = p.filename().string();
  return name.find(".tmp-") != std::string::npos || (name.starts_with(".") && name.ends_with(".tmp"));
}

}  // namespace

std::string utc_timestamp() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%dT%H%M%SZ", &tm);
  return buf;
}

void check_output_folder(const std::filesystem::path& dir, const std::string& named_by) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError(named_by + " " + dir.string() + ": not a directory (expected a folder for the output)");
  // The nearest folder that exists is where the output folder is made.
  fs::path existing = fs::absolute(dir, ec);
  while (!fs::exists(existing, ec) && existing.has_parent_path() && existing != existing.parent_path())
    existing = existing.parent_path();
  if (!fs::is_directory(existing, ec))
    throw InputError(named_by + " " + dir.string() + ": " + existing.string() + " is not a directory");
  if (::access(existing.c_str(), W_OK | X_OK) != 0)
    throw InputError(named_by + " " + dir.string() + ": cannot write into " + existing.string() + " (" +
                     std::strerror(errno) + ")");
}

RunDirectory::RunDirectory(const std::filesystem::path& parent, const std::string& prefix, const std::string& stamp) {
  check_output_folder(parent, "--out");
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec) throw IoError(parent.string() + ": cannot create the output directory: " + ec.message());
  const std::string base = stamp.empty() ? prefix : prefix + "_" + stamp;
  for (int n = 1; n < 10000; ++n) {
    const auto candidate = parent / (n == 1 ? base : base + "_" + std::to_string(n));
    if (std::filesystem::create_directory(candidate, ec)) {
      path_ = candidate;
      return;
    }
    if (ec) throw IoError(candidate.string() + ": cannot create the run directory: " + ec.message());
  }
  throw IoError(parent.string() + ": no free run directory name for " + base);
}

RunDirectory RunDirectory::existing(const std::filesystem::path& path) {
  RunDirectory d;
  d.path_ = path;
  return d;
}

std::vector<std::string> RunDirectory::kept_files() const {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::recursive_directory_iterator(path_, ec)) {
    if (!e.is_regular_file()) continue;
    const auto name = std::filesystem::relative(e.path(), path_).string();
    if (!is_temporary(e.path())) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

void RunDirectory::remove_temporaries() const {
  std::error_code ec;
  std::vector<std::filesystem::path> doomed;
  for (const auto& e : std::filesystem::recursive_directory_iterator(path_, ec))
    if (is_temporary(e.path())) doomed.push_back(e.path());
  for (const auto& p : doomed) std::filesystem::remove(p, ec);
}

}  // namespace semta::io
