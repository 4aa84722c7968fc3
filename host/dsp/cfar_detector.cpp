#include "dsp/cfar_detector.hpp"

#include "dsp/buffer_names.hpp"

namespace semta::dsp {

BufferList CfarDetector::buffers(const CfarConfig& c, Precision precision) {
  using namespace buffer_names;
  const auto n_p = static_cast<std::size_t>(c.n_p), n_s = static_cast<std::size_t>(c.n_s);
  BufferList b;
  b.push_back({kCfarRowSums, "cfar", shape_of({n_p, n_s + 1}, "double"), n_p * (n_s + 1) * sizeof(double)});
  b.push_back({kNoiseEstimate, "cfar", shape_of({n_p, n_s}, "real"), n_p * n_s * real_bytes(precision)});
  for (const char* which : {"(one CPI)", "(incoherent sum)"})
    b.push_back({kCfarAlpha, "cfar", shape_of({n_s}, std::string("double ") + which), n_s * sizeof(double),
                 CL_MEM_READ_ONLY});
  b.push_back(one_slot_table_spec("cfar"));
  return b;
}

CfarDetector::CfarDetector(cl::ClContext& ctx, const CfarConfig& c, Precision precision, SlotRegions* slot)
    : ctx_(ctx), config_(c), precision_(precision) {
  if (!ctx.device().fp64)
    throw InputError("detect_type = \"CFAR\" needs fp64 (cl_khr_fp64) for its running sums; device " +
                     ctx.device().name + " has none (use detect_type = \"threshold\")");
  using namespace buffer_names;
  const auto specs = buffers(c, precision);
  SlotRegions none;
  SlotRegions& given = slot ? *slot : none;
  prefix_ = region_or_allocate(given.cfar_prefix, ctx, specs, kCfarRowSums);
  noise_ = region_or_allocate(given.cfar_noise, ctx, specs, kNoiseEstimate);
  alpha_1_ = cfar_alpha_table(c.window, c.n_s, c.pfa, 1);
  alpha_k_ = cfar_alpha_table(c.window, c.n_s, c.pfa, c.integrated_cpis);
  alpha_1_buf_ = allocate(ctx, specs, kCfarAlpha, 0);
  alpha_k_buf_ = allocate(ctx, specs, kCfarAlpha, 1);
  alpha_1_buf_.write<double>(ctx.queue(), alpha_1_);
  alpha_k_buf_.write<double>(ctx.queue(), alpha_k_);
  one_slot_ = make_one_slot_table(ctx, specs);
  const std::string opt = precision_option(precision);
  prefix_slots_ = ctx.create_kernel("cfar.cl", "cfar_row_prefix_slots", opt);
  detect_slots_ = ctx.create_kernel("cfar.cl", "cfar_detect_slots", opt);
}

void CfarDetector::detect(const cl::DeviceBuffer& power, cl::DeviceBuffer& mask, cl::DeviceBuffer& status,
                          const MarkParams& mark, bool integrated, cl::DeviceTimer* timer) {
  detect({{&power, 0}, {&prefix_, 0}, {&noise_, 0}, {&mask, 0}, {&status, 0}}, mark, integrated, timer);
}

void CfarDetector::detect(const CfarSlots& one, const MarkParams& mark, bool integrated, cl::DeviceTimer* timer) {
  CfarSlots b = one;
  for (SlotStrided* s : {&b.power, &b.prefix, &b.noise, &b.mask, &b.status}) s->stride = 0;
  detect_slots(b, one_slot_, 1, mark, integrated, timer);
}

void CfarDetector::detect_slots(const CfarSlots& b, const cl::DeviceBuffer& slots, std::size_t entries,
                                const MarkParams& mark, bool integrated, cl::DeviceTimer* timer) {
  const auto& c = config_;
  auto q = ctx_.queue();
  const std::size_t rb = real_bytes(precision_);
  const cl_ulong power = stride_elements(b.power.stride, rb), prefix = stride_elements(b.prefix.stride, sizeof(double)),
                 noise = stride_elements(b.noise.stride, rb), mask = stride_elements(b.mask.stride, sizeof(cl_uint)),
                 status = stride_elements(b.status.stride, sizeof(cl_uint));
  // The one-slot launches' tuned work-group sizes, with the slots as a second dimension.
  const auto& tuning = ctx_.launch_tuning();
  const auto prefix_local = tuning.local(cl::TunedKernel::cfar_row_prefix);
  const auto detect_local = tuning.local(cl::TunedKernel::cfar_detect);
  cl::set_args(prefix_slots_.get(), *b.power.buffer, power, *b.prefix.buffer, prefix, *b.status.buffer, status, c.n_s,
               c.n_p, slots);
  cl::launch(q, prefix_slots_.get(), {static_cast<std::size_t>(c.n_p), entries, 1}, slot_grid_dims(1, entries),
             &prefix_local, timer);
  cl::set_args(detect_slots_.get(), *b.power.buffer, power, *b.prefix.buffer, prefix,
               integrated ? alpha_k_buf_ : alpha_1_buf_, *b.noise.buffer, noise, *b.mask.buffer, mask,
               *b.status.buffer, status, c.n_s, c.n_p, c.window.guard_range, c.window.train_range,
               c.window.guard_doppler, c.window.train_doppler, c.gate_first, c.gate_last, mark, slots);
  cl::launch(q, detect_slots_.get(), {static_cast<std::size_t>((c.n_s + SEMTA_LANES - 1) / SEMTA_LANES), entries, 1},
             slot_grid_dims(1, entries), &detect_local, timer);
}

}  // namespace semta::dsp
