#pragma once
// SIGINT and SIGTERM for a command that writes files: from construction on,
// either signal only sets a flag, which the frame loop, every atomic file
// commit (io/atomic_file.hpp) and the figure child's wait poll; the command
// then unwinds with Interrupted and exits 130. Handlers are installed
// without SA_RESTART so blocking waits return early.
#include <atomic>
#include <csignal>

#include "io/atomic_file.hpp"

namespace semta::cli {

class SignalGuard {
 public:
  SignalGuard();
  ~SignalGuard();
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;

  const std::atomic<bool>& flag() const;
  bool interrupted() const { return flag().load(); }

 private:
  struct sigaction old_int_ {}, old_term_ {};
  io::InterruptionScope scope_;
};

}  // namespace semta::cli
