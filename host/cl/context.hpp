#pragma once
// The OpenCL state of one engine: device, context, an in-order profiling
// queue, the program cache and the device-memory ledger. Passed by reference
// to every host class that launches kernels; there is no global instance.
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>

#include "cl/device.hpp"
#include "cl/handles.hpp"
#include "cl/program_cache.hpp"
#include "cl/tuning/launch_tuning.hpp"

namespace semta::cl {

class ClContext {
 public:
  // cache_dir empty: ProgramCache::default_dir().
  explicit ClContext(const DeviceInfo& device, std::filesystem::path cache_dir = {});
  ClContext(const ClContext&) = delete;
  ClContext& operator=(const ClContext&) = delete;

  const DeviceInfo& device() const { return device_; }
  cl_context context() const { return context_.get(); }
  cl_command_queue queue() const { return queue_.get(); }
  ProgramCache& programs() { return programs_; }
  const ProgramCache& programs() const { return programs_; }

  // A kernel object from kernels/<file> built with `options`.
  KernelHandle create_kernel(std::string_view file, std::string_view name, const std::string& options = {});

  void finish() const;

  // The work-group sizes every host class launches with: today's constants
  // for this device type unless a run loaded a `semta tune` result
  // (cl/tuning/tuning_cache.hpp). Read at each launch.
  const LaunchTuning& launch_tuning() const { return tuning_; }
  void set_launch_tuning(const LaunchTuning& tuning) { tuning_ = tuning; }

  // Device-memory ledger: every DeviceBuffer registers here, so tests can
  // compare what a run allocated with what engine::Plan estimated.
  void note_alloc(const std::string& label, std::size_t bytes);
  void note_free(const std::string& label, std::size_t bytes) noexcept;
  std::size_t allocated_bytes() const { return allocated_; }
  std::size_t peak_allocated_bytes() const { return peak_; }
  // Bytes currently allocated per buffer label.
  const std::map<std::string, std::size_t>& allocated_by_label() const { return by_label_; }

 private:
  DeviceInfo device_;
  ContextHandle context_;
  QueueHandle queue_;
  ProgramCache programs_;
  LaunchTuning tuning_;
  std::size_t allocated_ = 0;
  std::size_t peak_ = 0;
  std::map<std::string, std::size_t> by_label_;
};

}  // namespace semta::cl
