#include "cl/fft/clfft_plan.hpp"

#include <chrono>

#include "cl/context.hpp"
#include "cl/stderr_capture.hpp"
#include "cl/fft/fft_error.hpp"
#include "cl/fft/fft_factors.hpp"

namespace semta::cl::fft {
namespace {

void check_clfft(clfftStatus st, const char* call, const FftLayout& layout) {
  if (st != CLFFT_SUCCESS) throw FftError("clFFT", call, st, std::string(clfft_status_name(st)), layout.describe());
}

}  // namespace

ClfftPlan::ClfftPlan(ClContext& ctx, const FftLayout& layout)
    : FftPlan(ctx, FftBackend::clfft, layout), library_(ClfftLibrary::acquire()), queue_(ctx.queue()) {
  const std::size_t n = layout.length();
  if (largest_prime_factor(n) > 13)
    throw FftUnsupported("clFFT", "length " + std::to_string(n) + " = " + factorisation(n) +
                                      "; clFFT's kernels need prime factors 2, 3, 5, 7, 11, 13 only (" +
                                      layout.describe() + ")");
  std::size_t lengths[1] = {n};
  check_clfft(clfftCreateDefaultPlan(&plan_, ctx.context(), CLFFT_1D, lengths), "clfftCreateDefaultPlan", layout);
  has_plan_ = true;
  // From here a throw leaves the constructor: the destructor does not run, so
  // destroy the plan on the way out.
  try {
    const bool contiguous = layout.axis == FftAxis::contiguous;
    std::size_t stride[1] = {contiguous ? 1 : layout.cols};
    const std::size_t distance = contiguous ? layout.cols : 1;
    check_clfft(clfftSetPlanPrecision(plan_, layout.double_precision ? CLFFT_DOUBLE : CLFFT_SINGLE),
                "clfftSetPlanPrecision", layout);
    check_clfft(clfftSetLayout(plan_, CLFFT_COMPLEX_INTERLEAVED, CLFFT_COMPLEX_INTERLEAVED), "clfftSetLayout",
                layout);
    check_clfft(clfftSetResultLocation(plan_, CLFFT_INPLACE), "clfftSetResultLocation", layout);
    check_clfft(clfftSetPlanBatchSize(plan_, layout.batch()), "clfftSetPlanBatchSize", layout);
    check_clfft(clfftSetPlanInStride(plan_, CLFFT_1D, stride), "clfftSetPlanInStride", layout);
    check_clfft(clfftSetPlanOutStride(plan_, CLFFT_1D, stride), "clfftSetPlanOutStride", layout);
    check_clfft(clfftSetPlanDistance(plan_, distance, distance), "clfftSetPlanDistance", layout);
    check_clfft(clfftSetPlanScale(plan_, CLFFT_FORWARD, 1.0f), "clfftSetPlanScale(forward)", layout);
    check_clfft(clfftSetPlanScale(plan_, CLFFT_BACKWARD, 1.0f), "clfftSetPlanScale(backward)", layout);
    const auto t0 = std::chrono::steady_clock::now();
    {
      // clFFT builds its generated kernels itself: the compiler's lines go to
      // the error of a failed bake, never to stderr of a run that works.
      StderrCapture compiler_output;
      const clfftStatus baked = clfftBakePlan(plan_, 1, &queue_, nullptr, nullptr);
      const std::string log = compiler_output.release();
      if (baked != CLFFT_SUCCESS)
        throw FftError("clFFT", "clfftBakePlan", baked, std::string(clfft_status_name(baked)),
                       layout.describe() + (log.empty() ? std::string() : "; compiler output:\n" + log));
    }
    bake_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::size_t temp_bytes = 0;
    check_clfft(clfftGetTmpBufSize(plan_, &temp_bytes), "clfftGetTmpBufSize", layout);
    if (temp_bytes > 0) temp_ = DeviceBuffer(ctx, temp_bytes, "clFFT temporary for " + layout.key());
  } catch (...) {
    (void)clfftDestroyPlan(&plan_);
    throw;
  }
}

ClfftPlan::~ClfftPlan() {
  if (has_plan_) (void)clfftDestroyPlan(&plan_);  // destructors never throw
}

void ClfftPlan::execute(cl_mem data, FftDirection direction) {
  const bool fwd = direction == FftDirection::forward;
  cl_mem buffers[1] = {data};
  cl_mem temp = temp_ ? temp_.get() : nullptr;
  check_clfft(clfftEnqueueTransform(plan_, fwd ? CLFFT_FORWARD : CLFFT_BACKWARD, 1, &queue_, 0, nullptr, nullptr,
                                    buffers, nullptr, temp),
              fwd ? "clfftEnqueueTransform(forward)" : "clfftEnqueueTransform(backward)", layout());
}

}  // namespace semta::cl::fft
