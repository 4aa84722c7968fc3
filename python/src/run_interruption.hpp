#pragma once
// Ctrl-C during a call that has released the GIL: Python's own SIGINT
// handler only sets a flag that the interpreter reads between bytecodes, and
// none run while the library computes. For the call's duration (and only on
// the main thread, where Python receives signals) SIGINT instead sets the
// run's stop flag, which the frame loop polls; the previous handler is back
// in place when the call returns.
#include <atomic>
#include <csignal>

namespace semta::python {

class SigintFlag {
 public:
  SigintFlag(std::atomic<bool>& stop, bool install);
  ~SigintFlag();
  SigintFlag(const SigintFlag&) = delete;
  SigintFlag& operator=(const SigintFlag&) = delete;

 private:
  bool installed_ = false;
  std::atomic<bool>* previous_ = nullptr;
  struct sigaction old_ {};
};

}  // namespace semta::python
