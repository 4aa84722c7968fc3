#pragma once
// semta bench's measurement: the scene's own chain (its DeviceChain, FFT
// backend and work-group sizes, the tuned ones when `semta tune` cached them
// for this device and shape) fed one frame of the scene (engine::TuningFrame,
// the frame `semta tune` and BM_KernelFamiliesPerFrame time), processed
// `rounds` times after `warmup` untimed rounds. Per kernel: device seconds
// per frame from the chain's profiling events (cl::DeviceTimer), launches per
// frame, and from perf/kernel_costs.hpp the bytes and operations per launch;
// hence achieved bandwidth and operation rate, each as a fraction of the
// device's measured copy bandwidth and FMA peak (perf/device_ceilings.hpp).
//
// "Frame" here is one round: the scene's frame processed once per
// integration its chain allows (binary, then incoherent), as the tuner and
// BM_KernelFamiliesPerFrame count it. The FFTs are device kernels only on the
// VkFFT and clFFT backends and are not timed by the chain's timer; on the
// FFTW backend they run on the host. Neither is in the per-kernel table.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cl/context.hpp"
#include "perf/device_ceilings.hpp"
#include "perf/kernel_costs.hpp"
#include "scenario/scene.hpp"

namespace semta::perf {

struct KernelBenchOptions {
  int warmup = 1;
  int rounds = 7;
  std::string fft;  // --fft: "" (the cached or default choice), a backend name or "auto"
};

struct KernelTiming {
  std::string kernel;
  std::string family;
  double seconds_per_frame = 0;       // median over the rounds
  double seconds_per_frame_mean = 0;  // mean over the rounds
  double launches_per_frame = 0;
  double declared_cells_per_launch = 0;  // the data-dependent size its cost used
  std::optional<KernelCost> cost;     // per launch
};

struct KernelBenchReport {
  std::string scene;
  std::string device, platform, driver, device_type;
  std::string fft_backend;
  std::string launch_tuning;  // "default work-group sizes" or "tuned work-group sizes (<file>)"
  bool tuned = false;
  int warmup = 0, rounds = 0;
  std::vector<std::string> integrations;  // "binary", "incoherent": the passes of one frame
  double frame_radar_s = 0;               // radar time of one frame (radar.frame_s)
  double declared_cells_per_frame = 0;
  KernelShape shape;
  DeviceCeilings ceilings;
  std::vector<KernelTiming> kernels;  // in the chain's order of families, then by name
};

// Throws InputError for a chain other than the float one (fixed point, no
// simulation), an unusable device or precision, Error when the scene has no
// simulated frame.
KernelBenchReport run_kernel_bench(cl::ClContext& ctx, const scenario::Scene& scene, const KernelBenchOptions& options);

// The report's JSON (docs/bench-report.md).
nlohmann::json report_json(const KernelBenchReport& report);

}  // namespace semta::perf
