#pragma once
// What `semta run` prints while it runs: with readout = true one line per
// frame (stdout); on a terminal a progress bar with the simulated time and an
// ETA (stderr), redrawn in place, and before it what the setup waits for
// (compiling kernels, measuring FFTs); nothing when stderr is not a terminal.
#include <cstdio>
#include <string>

#include "core/timing.hpp"
#include "engine/run_types.hpp"

namespace semta::cli {

class ProgressPrinter : public engine::ProgressSink {
 public:
  ProgressPrinter(bool readout, bool terminal) : readout_(readout), terminal_(terminal) {}
  void frame_done(const engine::FrameProgress& p) override;
  // On a terminal: "semta: <what> ..." on stderr, once per distinct step.
  void setup_step(const std::string& what) override;
  void finish();

 private:
  bool readout_, terminal_;
  Stopwatch watch_;
  double last_draw_ = -1;
  bool drawn_ = false;
  std::string last_step_;
};

}  // namespace semta::cli
