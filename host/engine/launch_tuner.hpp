#pragma once
// `semta tune`'s kernel half and the runs' side of the tuning database
// (cl/tuning/launch_tuning.hpp, cl/tuning/tuning_cache.hpp).
//
// Measurement: the scene's own chain (DeviceChain, its FFT backend) is fed
// the CPIs of one frame of the scene (TuningFrame), built once, and that same
// frame is processed once per candidate work-group size, every tuned kernel
// at that size, in a binary frame and an incoherent one where the scene has
// them. Rounds are interleaved across candidates (round r of every
// candidate, then round r + 1) so load from other processes falls on all
// alike; the first `warmup` rounds are not timed (PoCL compiles a kernel
// for each new local size at its first launch). A kernel's time per frame
// is read from the chain's profiling events (DeviceTimer); its figure is the
// median over the timed rounds. The best candidate replaces the default
// only when its median is more than kMinGain below the default's, so noise
// does not move a kernel off the constant it had. Every candidate's frame
// must give the default's detections bit for bit, or tuning throws.
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

#include "cl/context.hpp"
#include "cl/tuning/tuning_cache.hpp"
#include "dsp/device_chain.hpp"
#include "engine/run_setup.hpp"
#include "sim/echo_model.hpp"

namespace semta::engine {

// Every size of a chain that sets a tuned kernel's grid or its work per
// work-item: the tuning database's shape (not the FFT backend). A recorded
// chain (semta process) has no synthesis or beamforming, so its shape
// leaves their sizes out; `semta tune` writes both shapes.
std::string launch_shape(const dsp::ChainConfig& config);

// The work-group sizes a run of this chain uses on ctx's device: a cached
// `semta tune` result when one is present and usable, else the defaults.
struct LaunchTuningChoice {
  cl::LaunchTuning tuning;
  std::string description;  // "default work-group sizes" or "tuned work-group sizes (<file>)"
  std::string warning;      // a present cache file that is not used: its name and what is wrong
};
LaunchTuningChoice cached_launch_tuning(const cl::ClContext& ctx, const dsp::ChainConfig& config);

// The CPIs of one frame of the scene, built once and processed again as
// often as asked: the same input for every candidate. The frame is the
// first one with a detection (so compaction and the sparse difference beam
// have cells to work on), found by running each unit's closed loop in turn
// on `chain` for at most kSearchFrames frames; failing that, the last
// simulated one.
class TuningFrame {
 public:
  static constexpr int kSearchFrames = 64;
  // Throws Error when no frame is simulated (fast_simulation skips them all).
  TuningFrame(const RunSetup& setup, dsp::DeviceChain& chain);
  // The frame through `chain` once per integration its config allows
  // (binary, then incoherent): the detections of each. `taps`, when given,
  // gets one FrameTap per integration, the first CPI's cubes asked for.
  std::vector<std::vector<dsp::DetectedCell>> process(dsp::DeviceChain& chain, const dsp::ChainConfig& config,
                                                      std::vector<dsp::FrameTap>* taps = nullptr) const;

 private:
  std::vector<sim::CpiEcho> echoes_;
  std::vector<sim::EchoTable> tables_;
  std::vector<dsp::NoiseCounter> noise_;
  dsp::BeamSet beams_;
  std::vector<std::complex<double>> noise_basis_;  // for the element cube of a tap
};

struct LaunchTuneOptions {
  int warmup = 1;
  int repeats = 5;
  std::function<void(std::string_view)> progress;  // one line per round
};

struct LaunchTuneResult {
  cl::TuningRecord record;
  std::filesystem::path cache_file;  // empty: no cache directory
  bool written = false;
};

inline constexpr double kMinGain = 0.03;

// Measures, writes the cache file and returns what it wrote. Leaves the
// context's tuning at the defaults. Candidates are bounded by the device's
// max_work_group_size only, not by each kernel's CL_KERNEL_WORK_GROUP_SIZE:
// on a device where a kernel takes less (a GPU with a register-heavy
// kernel) the launch fails with a ClError naming the kernel and tuning
// stops; PoCL takes every candidate. Throws Error when no frame of the
// scene is simulated (fast_simulation skips them all) or a candidate
// changes the detections.
LaunchTuneResult tune_launches(cl::ClContext& ctx, const RunSetup& setup, cl::fft::FftBackend fft,
                               const LaunchTuneOptions& options = {});

}  // namespace semta::engine
