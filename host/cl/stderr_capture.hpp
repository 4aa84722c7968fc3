#pragma once
// Holds back what an OpenCL compiler prints on stderr while a program is
// built by a library we cannot pass build options to (clFFT bakes its
// generated kernels itself): PoCL's clang prints "2 warnings generated." for
// clFFT's kernels on every successful run. The text is kept and returned, so
// a failed build shows it in its error; a successful one prints nothing.
#include <string>

namespace semta::cl {

class StderrCapture {
 public:
  StderrCapture();  // from here on, fd 2 goes to a temporary file
  ~StderrCapture();  // restores fd 2 (if release() was not called)
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;

  // Restores fd 2 and returns what was written meanwhile (at most 64 KiB).
  std::string release();

 private:
  int saved_ = -1;
  int file_ = -1;
};

}  // namespace semta::cl
