#include "cl/fft/backend_choice.hpp"

#include "cl/context.hpp"
#include "core/errors.hpp"

namespace semta::cl::fft {

std::string_view describe(BackendChoiceReason reason) {
  switch (reason) {
    case BackendChoiceReason::requested: return "requested";
    case BackendChoiceReason::measured: return "measured";
    case BackendChoiceReason::cached: return "cached measurement";
    case BackendChoiceReason::cpu_default: return "CPU device: FFTW without measuring";
  }
  return "?";
}

bool is_backend_request(std::string_view request) {
  if (request.empty() || request == "auto") return true;
  for (auto b : kAllBackends)
    if (request == backend_name(b)) return true;
  return false;
}

BackendChoice choose_backend(ClContext& ctx, std::span<const FftLayout> layouts, std::string_view request,
                             const BackendSelectionOptions& options) {
  BackendChoice c;
  if (!request.empty() && request != "auto") {
    c.backend = parse_backend(request);
    c.reason = BackendChoiceReason::requested;
    return c;
  }
  if (request.empty() && !options.remeasure) {
    if (auto cached = cached_backend_selection(ctx, layouts, options)) {
      c.backend = cached->backend;
      c.reason = BackendChoiceReason::cached;
      c.selection = std::move(*cached);
      return c;
    }
    if (ctx.device().is_cpu()) {
      c.backend = FftBackend::fftw;
      c.reason = BackendChoiceReason::cpu_default;
      return c;
    }
  }
  c.selection = select_fastest_backend(ctx, layouts, options);
  c.backend = c.selection.backend;
  c.reason = c.selection.measured ? BackendChoiceReason::measured : BackendChoiceReason::cached;
  return c;
}

}  // namespace semta::cl::fft
