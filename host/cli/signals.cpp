#include "cli/signals.hpp"

namespace semta::cli {
namespace {

// The one piece of process-wide mutable state: a signal handler can only
// reach a global, and it only ever sets this flag.
std::atomic<bool> g_interrupted{false};

extern "C" void on_signal(int) { g_interrupted.store(true); }

}  // namespace

SignalGuard::SignalGuard() : scope_(g_interrupted) {
  g_interrupted.store(false);
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &old_int_);
  sigaction(SIGTERM, &sa, &old_term_);
}

SignalGuard::~SignalGuard() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
}

const std::atomic<bool>& SignalGuard::flag() const { return g_interrupted; }

}  // namespace semta::cli
