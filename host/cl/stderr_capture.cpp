#include "cl/stderr_capture.hpp"

#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

namespace semta::cl {

StderrCapture::StderrCapture() {
  std::fflush(stderr);
  char name[] = "/tmp/semta-stderr-XXXXXX";
  file_ = ::mkstemp(name);
  if (file_ < 0) return;  // nothing captured: the compiler's lines reach stderr as before
  ::unlink(name);
  saved_ = ::dup(STDERR_FILENO);
  if (saved_ < 0 || ::dup2(file_, STDERR_FILENO) < 0) {
    if (saved_ >= 0) ::close(saved_);
    ::close(file_);
    saved_ = file_ = -1;
  }
}

std::string StderrCapture::release() {
  if (saved_ < 0) return {};
  std::fflush(stderr);
  ::dup2(saved_, STDERR_FILENO);
  ::close(saved_);
  saved_ = -1;
  std::string text(65536, '\0');
  const ssize_t n = ::pread(file_, text.data(), text.size(), 0);
  text.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
  ::close(file_);
  file_ = -1;
  return text;
}

StderrCapture::~StderrCapture() { (void)release(); }

}  // namespace semta::cl
