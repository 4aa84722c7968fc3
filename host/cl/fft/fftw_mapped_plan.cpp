#include "cl/fft/fftw_mapped_plan.hpp"

#include <thread>

#include "cl/cl_error.hpp"
#include "cl/context.hpp"

namespace semta::cl::fft {
namespace {

int default_threads(int threads) {
  if (threads > 0) return threads;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

std::filesystem::path wisdom_dir(ClContext& ctx) {
  const auto& dir = ctx.programs().dir();
  return dir.empty() ? std::filesystem::path() : dir / "fft";
}

}  // namespace

FftwMappedPlan::FftwMappedPlan(ClContext& ctx, const FftLayout& layout, int threads)
    : FftPlan(ctx, FftBackend::fftw, layout),
      queue_(ctx.queue()),
      host_(layout, default_threads(threads), wisdom_dir(ctx)) {}

void FftwMappedPlan::execute(cl_mem data, FftDirection direction) {
  cl_int err = CL_SUCCESS;
  void* host = clEnqueueMapBuffer(queue_, data, CL_TRUE, CL_MAP_READ | CL_MAP_WRITE, 0, layout().bytes(), 0, nullptr,
                                  nullptr, &err);
  check(err, "clEnqueueMapBuffer");
  try {
    host_.execute(host, direction);
  } catch (...) {
    (void)clEnqueueUnmapMemObject(queue_, data, host, 0, nullptr, nullptr);
    throw;
  }
  check(clEnqueueUnmapMemObject(queue_, data, host, 0, nullptr, nullptr), "clEnqueueUnmapMemObject");
}

void FftwMappedPlan::execute_slabs(cl_mem data, std::size_t slabs, std::size_t slab_bytes, FftDirection direction) {
  cl_int err = CL_SUCCESS;
  const std::size_t bytes = (slabs - 1) * slab_bytes + layout().bytes();
  void* host = clEnqueueMapBuffer(queue_, data, CL_TRUE, CL_MAP_READ | CL_MAP_WRITE, 0, bytes, 0, nullptr, nullptr, &err);
  check(err, "clEnqueueMapBuffer");
  try {
    for (std::size_t s = 0; s < slabs; ++s) host_.execute(static_cast<unsigned char*>(host) + s * slab_bytes, direction);
  } catch (...) {
    (void)clEnqueueUnmapMemObject(queue_, data, host, 0, nullptr, nullptr);
    throw;
  }
  check(clEnqueueUnmapMemObject(queue_, data, host, 0, nullptr, nullptr), "clEnqueueUnmapMemObject");
}

}  // namespace semta::cl::fft
