#include "cl/context.hpp"

#include "cl/cl_error.hpp"

namespace semta::cl {
namespace {

ContextHandle make_context(const DeviceInfo& device) {
  cl_context_properties props[] = {CL_CONTEXT_PLATFORM, reinterpret_cast<cl_context_properties>(device.platform),
                                   0};
  cl_int err = CL_SUCCESS;
  cl_device_id id = device.id;
  ContextHandle ctx(clCreateContext(props, 1, &id, nullptr, nullptr, &err));
  check(err, "clCreateContext");
  return ctx;
}

QueueHandle make_queue(cl_context ctx, cl_device_id device) {
  cl_int err = CL_SUCCESS;
#ifdef CL_VERSION_2_0
  const cl_queue_properties props[] = {CL_QUEUE_PROPERTIES, CL_QUEUE_PROFILING_ENABLE, 0};
  QueueHandle q(clCreateCommandQueueWithProperties(ctx, device, props, &err));
  if (err == CL_SUCCESS) return q;
#endif
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
  QueueHandle q1(clCreateCommandQueue(ctx, device, CL_QUEUE_PROFILING_ENABLE, &err));
#pragma GCC diagnostic pop
  check(err, "clCreateCommandQueue");
  return q1;
}

}  // namespace

ClContext::ClContext(const DeviceInfo& device, std::filesystem::path cache_dir)
    : device_(device),
      context_(make_context(device)),
      queue_(make_queue(context_.get(), device.id)),
      programs_(context_.get(), device, cache_dir.empty() ? ProgramCache::default_dir() : std::move(cache_dir)),
      tuning_(device.is_cpu()) {}

KernelHandle ClContext::create_kernel(std::string_view file, std::string_view name, const std::string& options) {
  cl_program program = programs_.get(file, options);
  cl_int err = CL_SUCCESS;
  std::string n(name);
  KernelHandle k(clCreateKernel(program, n.c_str(), &err));
  check(err, "clCreateKernel", n);
  return k;
}

void ClContext::finish() const { check(clFinish(queue_.get()), "clFinish"); }

void ClContext::note_alloc(const std::string& label, std::size_t bytes) {
  allocated_ += bytes;
  by_label_[label] += bytes;
  if (allocated_ > peak_) peak_ = allocated_;
}

void ClContext::note_free(const std::string& label, std::size_t bytes) noexcept {
  allocated_ -= bytes;
  auto it = by_label_.find(label);
  if (it != by_label_.end()) {
    it->second -= bytes;
    if (it->second == 0) by_label_.erase(it);
  }
}

}  // namespace semta::cl
