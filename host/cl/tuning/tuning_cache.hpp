#pragma once
// The on-disk tuning database: one file per (platform, device, driver
// version, chain shape), "<cache dir>/tuning/launch-<hash of key>.txt", in
// the FFT cache's container (cl/fft/cache_file.hpp: written atomically,
// read back only when the stored key and checksum match). `semta tune`
// writes it; runs load it when present (engine/launch_tuner.hpp).
//
// A present file that cannot be used (corrupt, truncated, made for another
// key, a record that does not parse) is ignored with a warning naming the
// file and what is wrong, as the FFT cache ignores one: tuning changes only
// how fast the kernels run, never their results, so the run goes on with
// the default sizes rather than stopping.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cl/device.hpp"
#include "cl/tuning/launch_tuning.hpp"

namespace semta::cl {

class ClContext;

// What `semta tune` measured for one kernel: median device time per launch
// (seconds) with the default group size and with the best one.
struct KernelTiming {
  TunedKernel kernel = TunedKernel::synthesize_echo;
  std::size_t default_group = 0, best_group = 0;
  double default_s = 0, best_s = 0;
};

struct TuningRecord {
  LaunchTuning tuning;
  std::vector<KernelTiming> timings;  // the kernels the scene ran
};

std::string tuning_key(const DeviceInfo& device, std::string_view shape);
// Empty when the context has no cache directory.
std::filesystem::path tuning_cache_file(const ClContext& ctx, std::string_view shape);

// Payload, one record per line: "group <function> <size>" for every tuned
// kernel, then "timing <function> <default size> <default s> <best size>
// <best s>" per measured one.
std::string encode_tuning(const TuningRecord& record);
// Empty string when it parses, else what is wrong with it.
std::string decode_tuning(const std::string& payload, const DeviceInfo& device, TuningRecord& record);

// False when the file could not be written (no directory, no space).
bool write_tuning(const std::filesystem::path& file, const std::string& key, const TuningRecord& record);

struct TuningLoad {
  std::filesystem::path file;
  std::optional<TuningRecord> record;  // absent: no file, or an unusable one
  std::string problem;                 // why a present file is unusable
};
TuningLoad load_tuning(const ClContext& ctx, std::string_view shape);

}  // namespace semta::cl
