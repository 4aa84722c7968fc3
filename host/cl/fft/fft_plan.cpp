#include "cl/fft/fft_plan.hpp"

#include <cmath>

#include "cl/cl_error.hpp"
#include "cl/context.hpp"
#include "cl/handles.hpp"
#include "cl/fft/clfft_plan.hpp"
#include "cl/fft/fft_error.hpp"
#include "cl/fft/fftw_mapped_plan.hpp"
#include "cl/fft/vkfft_plan.hpp"
#include "core/errors.hpp"

namespace semta::cl::fft {

double FftLayout::flops() const {
  const double n = static_cast<double>(length());
  return n < 2 ? 0.0 : 5.0 * n * std::log2(n) * static_cast<double>(batch());
}

std::string FftLayout::describe() const {
  return std::to_string(rows) + " x " + std::to_string(cols) +
         (axis == FftAxis::contiguous ? " contiguous " : " strided ") + (double_precision ? "double" : "float") +
         " (" + std::to_string(batch()) + " transforms of length " + std::to_string(length()) + ")";
}

std::string FftLayout::key() const {
  return std::to_string(rows) + "x" + std::to_string(cols) + (axis == FftAxis::contiguous ? ":c:" : ":s:") +
         (double_precision ? "f64" : "f32");
}

std::string_view backend_name(FftBackend b) {
  switch (b) {
    case FftBackend::vkfft:
      return "vkfft";
    case FftBackend::clfft:
      return "clfft";
    case FftBackend::fftw:
      return "fftw";
  }
  return "unknown";
}

std::string_view backend_title(FftBackend b) {
  switch (b) {
    case FftBackend::vkfft:
      return "VkFFT";
    case FftBackend::clfft:
      return "clFFT";
    case FftBackend::fftw:
      return "FFTW";
  }
  return "unknown";
}

FftBackend parse_backend(std::string_view name) {
  for (FftBackend b : kAllBackends)
    if (name == backend_name(b)) return b;
  throw InputError("unknown FFT backend '" + std::string(name) + "' (expected vkfft, clfft or fftw)");
}

FftPlan::FftPlan(const ClContext& ctx, FftBackend backend, const FftLayout& layout)
    : backend_(backend), layout_(layout) {
  const std::string title(backend_title(backend));
  if (layout.rows == 0 || layout.cols == 0)
    throw FftUnsupported(title, "empty layout " + layout.describe());
  if (layout.double_precision && !ctx.device().fp64)
    throw FftUnsupported(title, "double precision on " + ctx.device().name + ", which has no fp64, for " +
                                    layout.describe());
}

FftPlan::~FftPlan() = default;

void FftPlan::run(cl_mem data, FftDirection direction) {
  if (data == nullptr)
    throw FftError(std::string(backend_title(backend())), "FftPlan::run", CL_INVALID_MEM_OBJECT,
                   std::string(error_name(CL_INVALID_MEM_OBJECT)), "null buffer for " + layout_.describe());
  std::size_t size = 0;
  check(clGetMemObjectInfo(data, CL_MEM_SIZE, sizeof size, &size, nullptr), "clGetMemObjectInfo(CL_MEM_SIZE)");
  if (size < layout_.bytes())
    throw FftError(std::string(backend_title(backend())), "FftPlan::run", CL_INVALID_BUFFER_SIZE,
                   std::string(error_name(CL_INVALID_BUFFER_SIZE)),
                   "buffer of " + std::to_string(size) + " bytes is smaller than the " +
                       std::to_string(layout_.bytes()) + " bytes of " + layout_.describe());
  execute(data, direction);
}

void FftPlan::run_slabs(cl_mem data, std::size_t slabs, std::size_t slab_bytes, FftDirection direction) {
  if (slabs == 1 && slab_bytes >= layout_.bytes()) return run(data, direction);
  std::size_t size = 0;
  if (data) check(clGetMemObjectInfo(data, CL_MEM_SIZE, sizeof size, &size, nullptr), "clGetMemObjectInfo(CL_MEM_SIZE)");
  if (!data || slab_bytes < layout_.bytes() || size < slabs * slab_bytes)
    throw FftError(std::string(backend_title(backend())), "FftPlan::run_slabs", CL_INVALID_BUFFER_SIZE,
                   std::string(error_name(CL_INVALID_BUFFER_SIZE)),
                   std::to_string(slabs) + " slabs of " + std::to_string(slab_bytes) + " bytes in a buffer of " +
                       std::to_string(size) + " for " + layout_.describe());
  execute_slabs(data, slabs, slab_bytes, direction);
}

void FftPlan::execute_slabs(cl_mem data, std::size_t slabs, std::size_t slab_bytes, FftDirection direction) {
  for (std::size_t s = 0; s < slabs; ++s) {
    cl_buffer_region region{s * slab_bytes, layout_.bytes()};
    cl_int err = CL_SUCCESS;
    const MemHandle slab(clCreateSubBuffer(data, 0, CL_BUFFER_CREATE_TYPE_REGION, &region, &err));
    check(err, "clCreateSubBuffer");
    execute(slab.get(), direction);
  }
}

std::unique_ptr<FftPlan> make_fft_plan(ClContext& ctx, FftBackend backend, const FftLayout& layout) {
  switch (backend) {
    case FftBackend::vkfft:
      return std::make_unique<VkfftPlan>(ctx, layout);
    case FftBackend::clfft:
      return std::make_unique<ClfftPlan>(ctx, layout);
    case FftBackend::fftw:
      return std::make_unique<FftwMappedPlan>(ctx, layout);
  }
  throw InputError("unknown FFT backend");
}

}  // namespace semta::cl::fft
