#pragma once
// FFTW on the cl_mem itself: map the buffer (blocking clEnqueueMapBuffer,
// read + write), run the FftwHostPlan on the mapped pointer in place, unmap.
// On a CPU device (PoCL) the buffer lives in host memory and the map is
// zero-copy, so this is FFTW's speed plus two queue round trips. On a GPU the
// map copies the whole array to the host and the unmap copies it back: it
// works, but is bus-bound and much slower than VkFFT or clFFT there, so
// fastest_backend will not choose it on such a device.
//
// The transform runs on the calling thread (and FFTW's worker threads)
// before forward/inverse return; the blocking map first waits for the work
// already enqueued on the context's queue, and the unmap is enqueued on it,
// so later commands on that queue see the result.
//
// Threads: std::thread::hardware_concurrency() (at least 1) unless given.
#include "cl/fft/fft_plan.hpp"
#include "cl/fft/fftw_host_plan.hpp"

namespace semta::cl::fft {

class FftwMappedPlan final : public FftPlan {
 public:
  // threads 0: hardware concurrency. Wisdom lives in <ctx.programs().dir()>/fft.
  FftwMappedPlan(ClContext& ctx, const FftLayout& layout, int threads = 0);

  int threads() const { return host_.threads(); }
  double plan_seconds() const { return host_.plan_seconds(); }

 private:
  void execute(cl_mem data, FftDirection direction) override;
  // One map of all slabs, the host plan on each (the slab stride keeps FFTW's alignment).
  void execute_slabs(cl_mem data, std::size_t slabs, std::size_t slab_bytes, FftDirection direction) override;

  cl_command_queue queue_;
  FftwHostPlan host_;
};

}  // namespace semta::cl::fft
