#include "run_interruption.hpp"

namespace semta::python {
namespace {

// A signal handler can reach only a global; it only ever sets the flag it points to.
std::atomic<std::atomic<bool>*> g_stop{nullptr};

extern "C" void on_sigint(int) {
  if (auto* stop = g_stop.load()) stop->store(true);
}

}  // namespace

SigintFlag::SigintFlag(std::atomic<bool>& stop, bool install) {
  if (!install) return;
  previous_ = g_stop.exchange(&stop);
  struct sigaction sa {};
  sa.sa_handler = on_sigint;
  sigemptyset(&sa.sa_mask);
  installed_ = sigaction(SIGINT, &sa, &old_) == 0;
}

SigintFlag::~SigintFlag() {
  if (!installed_) return;
  sigaction(SIGINT, &old_, nullptr);
  g_stop.store(previous_);
}

}  // namespace semta::python
