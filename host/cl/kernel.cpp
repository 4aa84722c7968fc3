#include "cl/kernel.hpp"

#include <string_view>

namespace semta::cl {

std::string kernel_name(cl_kernel k) {
  std::size_t n = 0;
  if (clGetKernelInfo(k, CL_KERNEL_FUNCTION_NAME, 0, nullptr, &n) != CL_SUCCESS) return "?";
  std::string s(n, '\0');
  if (clGetKernelInfo(k, CL_KERNEL_FUNCTION_NAME, n, s.data(), nullptr) != CL_SUCCESS) return "?";
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}

void DeviceTimer::resolve() {
  constexpr std::string_view kSlots = "_slots";
  for (auto& p : pending_) {
    cl_ulong start = 0, end = 0;
    if (clGetEventProfilingInfo(p.event.get(), CL_PROFILING_COMMAND_START, sizeof start, &start, nullptr) !=
            CL_SUCCESS ||
        clGetEventProfilingInfo(p.event.get(), CL_PROFILING_COMMAND_END, sizeof end, &end, nullptr) != CL_SUCCESS ||
        end < start)
      continue;
    const double seconds = static_cast<double>(end - start) * 1e-9;
    if (p.owners.empty()) {
      seconds_[p.kernel] += seconds;
      ++launches_[p.kernel];
      continue;
    }
    const std::string_view name(p.kernel);
    const std::string one_owner(name.ends_with(kSlots) ? name.substr(0, name.size() - kSlots.size()) : name);
    for (DeviceTimer* owner : p.owners) {
      owner->seconds_[one_owner] += seconds / static_cast<double>(p.owners.size());
      ++owner->launches_[one_owner];
    }
  }
  pending_.clear();
}

double DeviceTimer::total_seconds() const {
  double s = 0;
  for (const auto& [k, v] : seconds_) s += v;
  return s;
}

void launch(cl_command_queue q, cl_kernel k, std::array<std::size_t, 3> global, int dims,
            const std::array<std::size_t, 3>* local, DeviceTimer* timer) {
  for (int d = 0; d < dims; ++d)
    if (global[static_cast<std::size_t>(d)] == 0) return;  // nothing to do; OpenCL rejects empty ranges
  if (local && (*local)[0] == 0) local = nullptr;  // the driver chooses
  std::array<std::size_t, 3> g = global;
  if (local)
    for (int d = 0; d < dims; ++d) {
      const auto i = static_cast<std::size_t>(d);
      g[i] = (g[i] + (*local)[i] - 1) / (*local)[i] * (*local)[i];
    }
  cl_event ev = nullptr;
  cl_int err = clEnqueueNDRangeKernel(q, k, static_cast<cl_uint>(dims), nullptr, g.data(),
                                      local ? local->data() : nullptr, 0, nullptr, timer ? &ev : nullptr);
  if (err != CL_SUCCESS) throw ClError("clEnqueueNDRangeKernel", err, kernel_name(k));
  if (timer) timer->record(kernel_name(k), EventHandle(ev));
}

}  // namespace semta::cl
