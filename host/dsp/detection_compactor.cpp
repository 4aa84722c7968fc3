#include "dsp/detection_compactor.hpp"

#include <cstring>

#include "dsp/buffer_names.hpp"

namespace semta::dsp {

BufferList DetectionCompactor::buffers(int n_s, int n_p, Precision precision) {
  using namespace buffer_names;
  const std::size_t cells = static_cast<std::size_t>(n_s) * static_cast<std::size_t>(n_p);
  const std::size_t groups = compaction_groups(cells);
  // Worst case every cell is declared: the list can never overflow.
  return {{kCompactionCounts, "detection", shape_of({groups + 1}, "uint"), (groups + 1) * sizeof(std::uint32_t)},
          {kDetectionList, "detection", shape_of({cells}, "records"), cells * 4 * real_bytes(precision)}};
}

DetectionCompactor::DetectionCompactor(cl::ClContext& ctx, int n_s, int n_p, int gate_first, int gate_last,
                                       Precision precision)
    : ctx_(ctx), n_s_(n_s), n_p_(n_p), cells_(n_s * n_p),
      groups_(static_cast<int>(compaction_groups(static_cast<std::size_t>(n_s) * n_p))), gate_first_(gate_first),
      gate_last_(gate_last), precision_(precision) {
  using namespace buffer_names;
  const auto specs = buffers(n_s, n_p, precision);
  counts_ = allocate(ctx, specs, kCompactionCounts);
  records_ = allocate(ctx, specs, kDetectionList);
  const std::string opt = precision_option(precision);
  count_ = ctx.create_kernel("compact.cl", "count_hits", opt);
  scan_ = ctx.create_kernel("compact.cl", "scan_counts", opt);
  emit_ = ctx.create_kernel("compact.cl", "emit_hits", opt);
}

std::vector<DetectedCell> DetectionCompactor::compact(cl::DeviceBuffer& mask, const CompactionInput& in,
                                                      cl::DeviceTimer* timer) {
  auto q = ctx_.queue();
  const int m = in.min_hits;
  cl::set_args(count_.get(), mask, counts_, cells_, n_s_, m, gate_first_, gate_last_);
  const auto& tuning = ctx_.launch_tuning();
  cl::launch_1d(q, count_.get(), static_cast<std::size_t>(groups_), tuning.local(cl::TunedKernel::count_hits), timer);
  cl::set_args(scan_.get(), counts_, groups_);
  cl::launch_1d(q, scan_.get(), 1, timer);
  const cl::DeviceBuffer& noise = in.noise ? *in.noise : *in.power;
  const cl::DeviceBuffer& scalar = in.scalar_noise ? *in.scalar_noise : counts_;
  const cl::DeviceBuffer& cross = in.cross ? *in.cross : *in.power;
  const int has_cross = in.cross ? 1 : 0, scalar_noise = in.scalar_noise ? 1 : 0;
  if (precision_ == Precision::fp64)
    cl::set_args(emit_.get(), mask, counts_, *in.power, cross, noise, scalar, records_, cells_, n_s_, m, gate_first_,
                 gate_last_, has_cross, scalar_noise, in.scale);
  else
    cl::set_args(emit_.get(), mask, counts_, *in.power, cross, noise, scalar, records_, cells_, n_s_, m, gate_first_,
                 gate_last_, has_cross, scalar_noise, static_cast<float>(in.scale));
  cl::launch_1d(q, emit_.get(), static_cast<std::size_t>(groups_), tuning.local(cl::TunedKernel::emit_hits), timer);

  std::uint32_t total = 0;
  counts_.read_bytes(q, &total, sizeof total, static_cast<std::size_t>(groups_) * sizeof(std::uint32_t));
  std::vector<DetectedCell> out(total);
  if (total == 0) return out;
  const std::size_t rb = real_bytes(precision_);
  staging_.resize(static_cast<std::size_t>(total) * 4 * rb);
  records_.read_bytes(q, staging_.data(), staging_.size(), 0);
  for (std::uint32_t i = 0; i < total; ++i) {
    const unsigned char* rec = staging_.data() + static_cast<std::size_t>(i) * 4 * rb;
    if (precision_ == Precision::fp64) {
      std::uint64_t index;
      double v[3];
      std::memcpy(&index, rec, 8);
      std::memcpy(v, rec + 8, 24);
      out[i] = {static_cast<std::uint32_t>(index), v[0], v[1], v[2]};
    } else {
      std::uint32_t index;
      float v[3];
      std::memcpy(&index, rec, 4);
      std::memcpy(v, rec + 4, 12);
      out[i] = {index, v[0], v[1], v[2]};
    }
  }
  return out;
}

}  // namespace semta::dsp
