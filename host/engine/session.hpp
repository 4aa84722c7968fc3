#pragma once
// A device session: what a run builds before its first frame (the OpenCL
// context, compiled programs, the FFT backend choice and plans, the device
// chain's buffers), kept so that the next run of a scene of the same shape
// (a campaign trial) starts at once. `run_scene` is one run on a fresh session.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cl/context.hpp"
#include "cl/fft/fft_plan.hpp"
#include "core/timing.hpp"
#include "dsp/device_chain.hpp"
#include "engine/run.hpp"

namespace semta::engine {

class Session {
 public:
  // Parses --fft; the device (InputError when unusable) is selected by the
  // first run that needs one.
  Session(const std::string& device, const std::optional<std::string>& fft);
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  ~Session();

  // One run; result.setup_s says what this run spent building (0 when
  // everything came from an earlier run of the same shape).
  RunReport run(const scenario::Scene& scene, const RunOptions& options);

  // Runs `scenes` (the trials of one campaign point: one shape, differing in
  // seed and trial) `slots` at a time in lockstep, frame by frame, their CPIs
  // submitted to a DeviceChain of `slots` slots (dsp/device_chain.hpp) as one batch; a slot
  // whose unit has finished is refilled with the next (trial, unit). Calls
  // `done(i, report)` as trial i finishes (not in index order when units
  // differ in length). Every report is the one run(scenes[i]) gives, apart
  // from the measured times: a unit's numbers depend only on its own closed
  // loop and Philox counters, never on its slot or its batch. Scenes that
  // cannot batch (no_simulation, a fixed-point chain, run.h5 cubes, a SigMF
  // recording) and slots = 1 run one by one through run(). Throws what run()
  // throws; Error when the scenes are of different shapes.
  using TrialDone = std::function<void(std::size_t index, RunReport&& report)>;
  void run_batch(const std::vector<scenario::Scene>& scenes, int slots, const RunOptions& options,
                 const TrialDone& done);

  std::size_t chains_built() const { return chains_built_; }

  // Chains kept: a campaign has a handful of shapes (its fidelity points);
  // past this the least recently used one is released.
  static constexpr std::size_t kMaxChains = 8;

 private:
  struct ShapeChain {
    std::string shape;  // the key: radar section, stage flags, precision
    cl::fft::FftBackend backend;
    bool fft_measured = false;
    std::string fft_choice;   // how the backend was chosen (cl/fft/backend_choice.hpp)
    double fft_choice_s = 0;  // spent choosing it, charged to the run that built the chain
    // Work-group sizes (engine/launch_tuner.hpp), set on the contexts before each run of this shape.
    cl::LaunchTuning tuning;
    std::string tuning_choice;
    std::unique_ptr<dsp::DeviceChain> chain;
    // Concurrent units: lane k > 0 runs a chain of its own on a context (and
    // so a command queue) of its own; lane 0 is `chain` on the session's.
    struct Lane {
      std::unique_ptr<cl::ClContext> ctx;
      std::unique_ptr<dsp::DeviceChain> chain;
    };
    std::vector<Lane> lanes;
    std::unique_ptr<dsp::DeviceChain> batch;  // run_batch's chain of B > 1 slots, on the session's context
  };
  static std::string shape_key(const RunSetup& setup);
  // The run() header of a report: scene, plan, device, FFT choice, setup time.
  void begin_report(RunResult& result, const RunSetup& setup, ShapeChain& shape, double setup_s);
  // The chains of `lanes` lanes for this shape (lane 0 first), made on first use.
  std::vector<dsp::DeviceChain*> lane_chains(ShapeChain& shape, const RunSetup& setup, int lanes);
  ShapeChain& chain_for(const RunSetup& setup, const RunOptions& options);

  // The OpenCL context, created by the first run that needs a device (a
  // no_simulation run never does): context() makes it.
  cl::ClContext& context();
  std::string device_;
  std::optional<cl::ClContext> ctx_;
  std::string fft_request_;  // --fft: "", "auto" or a backend name
  std::vector<ShapeChain> chains_;  // most recently used last
  std::size_t chains_built_ = 0;
  double pending_setup_s_ = 0;  // context creation, charged to the first run
  std::size_t programs_built_reported_ = 0, programs_from_disk_reported_ = 0;
};

}  // namespace semta::engine
