#include "cli/figures_package.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include "cl/program_cache.hpp"
#include "core/embedded_files.hpp"
#include "core/errors.hpp"
#include "core/hash.hpp"

namespace semta::cli {
namespace {

// Embedded as python/semta/... (cmake/EmbedFiles.cmake names files by their
// path from the source root); the package root is python/.
constexpr std::string_view kPackagePrefix = "python/";

struct PackageFile {
  std::filesystem::path relative;  // semta/plot/cli.py
  std::string_view data;
};

std::vector<PackageFile> embedded_package() {
  std::vector<PackageFile> files;
  for (const auto& f : embedded::files())
    if (f.name.starts_with(kPackagePrefix)) files.push_back({std::string(f.name.substr(kPackagePrefix.size())), f.data});
  if (files.empty()) throw InternalError("the figures' Python package (python/semta) is not embedded in this binary");
  return files;
}

std::string content_key(const std::vector<PackageFile>& files) {
  std::uint64_t h = fnv1a64("semta python package");
  for (const auto& f : files) {
    h = fnv1a64(f.relative.generic_string(), h);
    h = fnv1a64(std::string_view("\0", 1), h);
    h = fnv1a64(f.data, h);
    h = fnv1a64(std::string_view("\0", 1), h);
  }
  return hex64(h);
}

// Every embedded file is there with the embedded bytes (Python's __pycache__
// beside them is not ours to check).
bool holds_package(const std::filesystem::path& dir, const std::vector<PackageFile>& files) {
  for (const auto& f : files) {
    std::ifstream in(dir / f.relative, std::ios::binary);
    if (!in) return false;
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text != f.data) return false;
  }
  return true;
}

// A folder only this user can write: the code in it is run.
bool private_dir(const std::filesystem::path& dir) {
  struct stat st {};
  return ::lstat(dir.c_str(), &st) == 0 && S_ISDIR(st.st_mode) && st.st_uid == ::geteuid() &&
         (st.st_mode & (S_IWGRP | S_IWOTH)) == 0;
}

std::filesystem::path cache_root() {
  std::error_code ec;
  if (auto dir = cl::ProgramCache::default_dir(); !dir.empty()) {
    std::filesystem::create_directories(dir, ec);
    if (!ec && private_dir(dir)) return dir;
  }
  // The temporary directory is shared: a folder of our own in it, 0700.
  const auto dir = std::filesystem::temp_directory_path(ec) / ("semta-" + std::to_string(::geteuid()));
  if (ec) throw IoError("no cache or temporary directory to extract the figures' Python package into: " + ec.message());
  if (::mkdir(dir.c_str(), 0700) != 0 && errno != EEXIST)
    throw IoError(dir.string() + ": cannot create the folder for the figures' Python package");
  if (!private_dir(dir))
    throw IoError(dir.string() + ": not a folder of this user's alone; set SEMTA_CACHE_DIR to one");
  return dir;
}

void write_package(const std::filesystem::path& dir, const std::vector<PackageFile>& files) {
  for (const auto& f : files) {
    std::filesystem::create_directories((dir / f.relative).parent_path());
    std::ofstream out(dir / f.relative, std::ios::binary | std::ios::trunc);
    out.write(f.data.data(), static_cast<std::streamsize>(f.data.size()));
    out.flush();
    if (!out) throw IoError((dir / f.relative).string() + ": cannot write the figures' Python package");
  }
}

std::filesystem::path extracted_package() {
  const auto files = embedded_package();
  const auto root = cache_root();
  const auto key = content_key(files);
  const auto final_dir = root / ("python-" + key);
  const auto own = root / (".python-" + key + ".tmp-" + std::to_string(::getpid()));
  std::error_code ec;
  for (int attempt = 0; attempt < 3; ++attempt) {
    if (holds_package(final_dir, files)) return final_dir;
    if (std::filesystem::exists(final_dir, ec)) {
      // Damaged (files edited or removed by hand): set it aside, then install ours.
      const auto stale = root / (".python-" + key + ".stale-" + std::to_string(::getpid()));
      if (::rename(final_dir.c_str(), stale.c_str()) == 0) std::filesystem::remove_all(stale, ec);
      continue;
    }
    std::filesystem::remove_all(own, ec);
    try {
      write_package(own, files);
    } catch (...) {
      std::filesystem::remove_all(own, ec);
      throw;
    }
    if (::rename(own.c_str(), final_dir.c_str()) == 0) return final_dir;
    // EEXIST/ENOTEMPTY: another process installed it first; check theirs.
    std::filesystem::remove_all(own, ec);
  }
  throw IoError(final_dir.string() + ": cannot install the figures' Python package there");
}

}  // namespace

std::filesystem::path figures_python_path() {
  if (const char* dir = std::getenv("SEMTA_PYTHON_DIR"); dir && *dir) return dir;
  return extracted_package();
}

}  // namespace semta::cli
