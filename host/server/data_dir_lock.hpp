#pragma once
// The one `semta serve` of a --data directory: the directory is made if
// missing, must be a writable directory, and an exclusive flock on
// DIR/semta.lock is held for the server's life, so a second server on the
// same directory stops at start instead of sharing its database. The kernel
// drops the lock when the process ends, however it ends (no stale lock).
#include <filesystem>

namespace semta::server {

class DataDirLock {
 public:
  // Throws InputError naming --data and the directory: not a directory,
  // cannot be made or written (read-only, /proc), or locked by another server.
  explicit DataDirLock(const std::filesystem::path& dir);
  ~DataDirLock();
  DataDirLock(const DataDirLock&) = delete;
  DataDirLock& operator=(const DataDirLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace semta::server
