#pragma once
// Keyed files in the on-disk cache (VkFFT binaries, FFTW wisdom, backend
// choices). Written atomically: to a temporary name in the same directory,
// then renamed, so a concurrent run never reads a partial file. Read back
// only when the stored key equals the expected one and the checksum
// (FNV-1a over key and payload) matches: a stale, foreign or corrupt file is
// ignored and only costs a rebuild. Neither function throws.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace semta::cl::fft {

bool write_cache_file(const std::filesystem::path& path, std::string_view key, std::string_view payload) noexcept;
std::optional<std::string> read_cache_file(const std::filesystem::path& path, std::string_view key) noexcept;

// read_cache_file with the reason a present file is not used, for a cache
// whose reader reports it (the launch tuning, cl/tuning/tuning_cache.hpp):
// payload set, or `problem` empty when there is no file, else what is wrong.
struct CacheFileRead {
  std::optional<std::string> payload;
  std::string problem;
};
CacheFileRead inspect_cache_file(const std::filesystem::path& path, std::string_view key) noexcept;

// An exclusive advisory lock (flock) on "<dir>/.<name>.lock" for a read-modify-write
// of one cache file shared by every process on the machine (FFTW's wisdom:
// one file for all shapes). Best effort, never throws: without a cache
// directory, or where the lock file cannot be opened, it holds nothing.
class CacheFileLock {
 public:
  explicit CacheFileLock(const std::filesystem::path& path) noexcept;
  ~CacheFileLock();
  CacheFileLock(const CacheFileLock&) = delete;
  CacheFileLock& operator=(const CacheFileLock&) = delete;

 private:
  int fd_ = -1;
};

// "<dir>/<prefix>-<hex hash of key><suffix>"; empty when dir is empty (no cache).
std::filesystem::path cache_path(const std::filesystem::path& dir, std::string_view prefix, std::string_view key,
                                 std::string_view suffix);

}  // namespace semta::cl::fft
