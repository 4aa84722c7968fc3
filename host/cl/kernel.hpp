#pragma once
// Argument setting and launching with per-kernel device time from profiling
// events. Every host class that owns a kernel family uses these and nothing
// else talks to its kernels.
#include <CL/cl.h>

#include <array>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include "cl/buffer.hpp"
#include "cl/cl_error.hpp"
#include "cl/handles.hpp"

namespace semta::cl {

struct LocalMemory {
  std::size_t bytes;
};

namespace detail {
inline void set_arg(cl_kernel k, cl_uint i, const DeviceBuffer& b, const char* name) {
  cl_mem m = b.get();
  check(clSetKernelArg(k, i, sizeof(cl_mem), &m), "clSetKernelArg", name);
}
inline void set_arg(cl_kernel k, cl_uint i, const LocalMemory& l, const char* name) {
  check(clSetKernelArg(k, i, l.bytes, nullptr), "clSetKernelArg", name);
}
template <typename T>
  requires std::is_trivially_copyable_v<T>
inline void set_arg(cl_kernel k, cl_uint i, const T& v, const char* name) {
  check(clSetKernelArg(k, i, sizeof(T), &v), "clSetKernelArg", name);
}
}  // namespace detail

std::string kernel_name(cl_kernel k);

template <typename... Args>
void set_args(cl_kernel k, const Args&... args) {
  const std::string name = kernel_name(k);
  cl_uint i = 0;
  (detail::set_arg(k, i++, args, name.c_str()), ...);
}

// Device seconds per kernel name, read from profiling events at sync points
// (resolve() after a clFinish) so recording never stalls the queue.
class DeviceTimer {
 public:
  void record(const std::string& kernel, EventHandle event) { pending_.push_back({kernel, std::move(event), owners_}); }
  void resolve();  // call after the queue is finished
  const std::map<std::string, double>& seconds() const { return seconds_; }
  // Launches resolved per kernel name, counted where seconds() adds their
  // time (a shared launch counts once for each owner, under the one-owner
  // name): a benchmark's launches per frame (perf/kernel_bench.hpp).
  const std::map<std::string, std::size_t>& launches() const { return launches_; }
  double total_seconds() const;
  void clear() {
    seconds_.clear();
    launches_.clear();
  }

  // The launches recorded from now on each did the work of several owners
  // (a batched chain's slots, dsp/batched_chain.hpp): resolve() adds an equal
  // share of each launch's time to every owner's seconds, under the
  // one-owner kernel's name (the name without "_slots", so a trial's time
  // columns are the same batched or not), and nothing to this timer's own.
  // Empty: this timer's own again.
  void share_with(std::vector<DeviceTimer*> owners) { owners_ = std::move(owners); }

 private:
  struct Pending {
    std::string kernel;
    EventHandle event;
    std::vector<DeviceTimer*> owners;
  };
  std::vector<Pending> pending_;
  std::vector<DeviceTimer*> owners_;
  std::map<std::string, double> seconds_;
  std::map<std::string, std::size_t> launches_;
};

// Enqueues an NDRange. `global` is the exact work size; when `local` is given
// the global size is rounded up to a multiple of it and the kernel must guard
// against the excess (each kernel documents its guard). A local size whose
// first entry is 0 is no local size: the driver chooses (a tuned "driver"
// entry, cl/tuning/launch_tuning.hpp).
void launch(cl_command_queue q, cl_kernel k, std::array<std::size_t, 3> global, int dims,
            const std::array<std::size_t, 3>* local = nullptr, DeviceTimer* timer = nullptr);

inline void launch_1d(cl_command_queue q, cl_kernel k, std::size_t n, DeviceTimer* timer = nullptr) {
  launch(q, k, {n, 1, 1}, 1, nullptr, timer);
}

inline void launch_1d(cl_command_queue q, cl_kernel k, std::size_t n, const std::array<std::size_t, 3>& local,
                      DeviceTimer* timer = nullptr) {
  launch(q, k, {n, 1, 1}, 1, &local, timer);
}

// The defaults of the tuning table (cl/tuning/launch_tuning.hpp; a tuned
// run reads the context's table instead).
// Work-group size for kernels whose work-items loop (no barriers, so any
// size is correct): on a CPU device every work-group runs on one thread, so
// small groups let all cores share a short grid (left to itself PoCL may put
// the whole grid in one group); on a GPU a multiple of the warp width.
inline std::size_t looping_group_size(bool cpu_device) { return cpu_device ? 1 : 64; }

// Work-group width for the 16-lane vector kernels (synthesis, beamforming,
// spectrum multiply): each work-item already holds 16 samples, and a few per
// group let PoCL's threads share the grid evenly. Measured on PoCL, 2 cores
// (BM_EchoSynthesisCpiWithNoise, bench/README.md): left to PoCL 0.60 ms for
// the default CPI's beams, 0.41-0.45 ms with 2 to 16 per group, 0.59 with 1.
// GPUs: a multiple of the warp width.
inline std::size_t vector_group_width(bool cpu_device) { return cpu_device ? 8 : 64; }

// An untuned launch of a looping kernel (the chain's host classes launch
// with ctx.launch_tuning() instead).
inline void launch_looping_1d(cl_command_queue q, cl_kernel k, std::size_t n, bool cpu_device,
                              DeviceTimer* timer = nullptr) {
  const std::array<std::size_t, 3> local = {looping_group_size(cpu_device), 1, 1};
  launch(q, k, {n, 1, 1}, 1, &local, timer);
}

}  // namespace semta::cl
