#include "server/data_dir_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "core/errors.hpp"

namespace semta::server {

DataDirLock::DataDirLock(const std::filesystem::path& dir) {
  const std::string flag = "--data " + dir.string() + ": ";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (std::filesystem::exists(dir) && !std::filesystem::is_directory(dir))
    throw InputError(flag + "not a directory");
  if (ec) throw InputError(flag + "cannot create the directory (" + ec.message() + ")");
  // A read-only mount fails here even for root.
  if (::access(dir.c_str(), W_OK) != 0)
    throw InputError(flag + "cannot write in the directory (" + std::strerror(errno) + ")");
  const auto file = dir / "semta.lock";
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(flag + "cannot write in the directory (" + std::strerror(errno) + ")");
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int e = errno;
    ::close(fd_);
    fd_ = -1;
    if (e == EWOULDBLOCK)
      throw InputError(flag + "another semta serve uses this directory (it holds the lock " + file.string() + ")");
    throw InputError(flag + "cannot lock " + file.string() + " (" + std::strerror(e) + ")");
  }
}

DataDirLock::~DataDirLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace semta::server
