#include "cl/fft/cache_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <functional>
#include <thread>

#include "core/hash.hpp"

namespace semta::cl::fft {
namespace {

constexpr std::string_view kMagic = "semta-fft-cache-v1\n";
constexpr std::uint64_t kMaxPayload = 1ull << 30;

std::uint64_t checksum(std::string_view key, std::string_view payload) { return fnv1a64(payload, fnv1a64(key)); }

}  // namespace

std::filesystem::path cache_path(const std::filesystem::path& dir, std::string_view prefix, std::string_view key,
                                 std::string_view suffix) {
  if (dir.empty()) return {};
  return dir / (std::string(prefix) + "-" + hex64(fnv1a64(key)) + std::string(suffix));
}

CacheFileLock::CacheFileLock(const std::filesystem::path& path) noexcept {
  if (path.empty()) return;
  try {
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    // Hidden beside the file, so that listings of the cache's files by prefix do not see it.
    const auto lock_path = path.parent_path() / ("." + path.filename().string() + ".lock");
    fd_ = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ >= 0 && ::flock(fd_, LOCK_EX) != 0) {
      ::close(fd_);
      fd_ = -1;
    }
  } catch (...) {
    fd_ = -1;
  }
}

CacheFileLock::~CacheFileLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the descriptor releases the flock
}

bool write_cache_file(const std::filesystem::path& path, std::string_view key, std::string_view payload) noexcept {
  try {
    if (path.empty()) return false;
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    auto tmp = path;
    tmp += ".tmp-" + std::to_string(::getpid()) + "-" +
           std::to_string(std::hash<std::thread::id>{}(std::this_thread::get_id()));
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) return false;
      const std::uint64_t key_len = key.size(), payload_len = payload.size(), sum = checksum(key, payload);
      out.write(kMagic.data(), static_cast<std::streamsize>(kMagic.size()));
      out.write(reinterpret_cast<const char*>(&key_len), sizeof key_len);
      out.write(key.data(), static_cast<std::streamsize>(key.size()));
      out.write(reinterpret_cast<const char*>(&payload_len), sizeof payload_len);
      out.write(payload.data(), static_cast<std::streamsize>(payload.size()));
      out.write(reinterpret_cast<const char*>(&sum), sizeof sum);
      out.flush();
      if (!out) {
        std::filesystem::remove(tmp, ec);
        return false;
      }
    }
    std::filesystem::rename(tmp, path, ec);  // atomic within one file system
    if (ec) {
      std::filesystem::remove(tmp, ec);
      return false;
    }
    return true;
  } catch (...) {
    return false;
  }
}

CacheFileRead inspect_cache_file(const std::filesystem::path& path, std::string_view key) noexcept {
  CacheFileRead r;
  try {
    std::error_code ec;
    if (path.empty() || !std::filesystem::exists(path, ec)) return r;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      r.problem = "cannot be opened";
      return r;
    }
    std::string magic(kMagic.size(), '\0');
    if (!in.read(magic.data(), static_cast<std::streamsize>(magic.size())) || magic != kMagic) {
      r.problem = "is not a semta cache file (no \"" + std::string(kMagic.substr(0, kMagic.size() - 1)) + "\" header)";
      return r;
    }
    std::uint64_t key_len = 0, payload_len = 0, sum = 0;
    if (!in.read(reinterpret_cast<char*>(&key_len), sizeof key_len) || key_len > kMaxPayload) {
      r.problem = "is truncated or corrupt (key length)";
      return r;
    }
    std::string stored(key_len, '\0');
    if (!in.read(stored.data(), static_cast<std::streamsize>(key_len))) {
      r.problem = "is truncated (key)";
      return r;
    }
    if (stored != key) {
      r.problem = "was made for another device, driver or shape (its key differs from this run's)";
      return r;
    }
    if (!in.read(reinterpret_cast<char*>(&payload_len), sizeof payload_len) || payload_len > kMaxPayload) {
      r.problem = "is truncated or corrupt (payload length)";
      return r;
    }
    std::string payload(payload_len, '\0');
    if (!in.read(payload.data(), static_cast<std::streamsize>(payload_len))) {
      r.problem = "is truncated (payload)";
      return r;
    }
    if (!in.read(reinterpret_cast<char*>(&sum), sizeof sum) || sum != checksum(key, payload)) {
      r.problem = "is corrupt (checksum mismatch)";
      return r;
    }
    r.payload = std::move(payload);
  } catch (...) {
    r.payload.reset();
    r.problem = "cannot be read";
  }
  return r;
}

std::optional<std::string> read_cache_file(const std::filesystem::path& path, std::string_view key) noexcept {
  return inspect_cache_file(path, key).payload;
}

}  // namespace semta::cl::fft
