#include "core/small_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "core/errors.hpp"

namespace semta {
namespace {

[[noreturn]] void refuse(const SmallFile& kind, const std::string& message) {
  if (kind.input) throw InputError(message);
  throw IoError(message);
}

std::string size_text(std::size_t bytes) {
  if (bytes >= 1024 && bytes % 1024 == 0) return std::to_string(bytes / 1024) + " KiB";
  return std::to_string(bytes) + " bytes";
}

// Closes the descriptor on every path out.
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string read_small_file(const std::filesystem::path& file, const SmallFile& kind) {
  const std::string name = file.string() + ": ";
  // O_NONBLOCK: opening a FIFO must not wait for a writer; fstat then refuses it.
  Fd f{::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY)};
  if (f.fd < 0) {
    const int err = errno;
    refuse(kind, name + "cannot open the " + kind.what + " (" + std::strerror(err) + ")");
  }
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) refuse(kind, name + "cannot read the " + kind.what + " (" + std::strerror(errno) + ")");
  if (!S_ISREG(st.st_mode)) refuse(kind, name + "not a regular file (expected a " + kind.what + ")");
  if (static_cast<unsigned long long>(st.st_size) > kind.max_bytes)
    refuse(kind, name + "larger than " + size_text(kind.max_bytes) + " (a " + kind.what + " is smaller)");
  // One byte past the size fstat gave (or past the bound): a file that grew
  // since is seen to, without zero-filling the whole bound first.
  std::string text(std::min<std::size_t>(static_cast<std::size_t>(st.st_size), kind.max_bytes) + 1, '\0');
  std::size_t got = 0;
  const auto read_on = [&] {  // until the end of the file or of `text`
    while (got < text.size()) {
      const auto n = ::read(f.fd, text.data() + got, text.size() - got);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) refuse(kind, name + "cannot read the " + kind.what + " (" + std::strerror(errno) + ")");
      if (n == 0) break;
      got += static_cast<std::size_t>(n);
    }
  };
  read_on();
  if (got == text.size() && got <= kind.max_bytes) {
    // It grew while read: read on, within the bound.
    text.resize(kind.max_bytes + 1);
    read_on();
  }
  if (got > kind.max_bytes)
    refuse(kind, name + "larger than " + size_text(kind.max_bytes) + " (a " + kind.what + " is smaller; it grew while read)");
  text.resize(got);
  return text;
}

bool readable_by_others(const std::filesystem::path& file) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) return false;
  return (st.st_mode & (S_IRGRP | S_IROTH)) != 0;
}

}  // namespace semta
