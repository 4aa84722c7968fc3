#include "dsp/cfar_detector.hpp"

#include <string>

#include "core/errors.hpp"
#include "dsp/buffer_names.hpp"
#include "dsp/cfar_variant_threshold.hpp"

namespace semta::dsp {

BufferList CfarDetector::buffers(const CfarConfig& c, Precision precision) {
  using namespace buffer_names;
  const auto n_p = static_cast<std::size_t>(c.n_p), n_s = static_cast<std::size_t>(c.n_s);
  BufferList b;
  b.push_back({kCfarRowSums, "cfar", shape_of({n_p, n_s + 1}, "double"), n_p * (n_s + 1) * sizeof(double)});
  b.push_back({kNoiseEstimate, "cfar", shape_of({n_p, n_s}, "real"), n_p * n_s * real_bytes(precision)});
  if (c.type == CfarType::ca) {
    for (const char* which : {"(one CPI)", "(incoherent sum)"})
      b.push_back({kCfarAlpha, "cfar", shape_of({n_s}, std::string("double ") + which), n_s * sizeof(double),
                   CL_MEM_READ_ONLY});
  } else if (c.type == CfarType::go) {
    b.push_back({kCfarAlpha, "cfar", shape_of({n_s}, "double (greatest-of)"), n_s * sizeof(double), CL_MEM_READ_ONLY});
  } else {
    b.push_back({kCfarAlpha, "cfar", shape_of({2, n_s}, "double (ordered statistic: alpha H, 1 / H)"),
                 2 * n_s * sizeof(double), CL_MEM_READ_ONLY});
    b.push_back({kCfarOsRank, "cfar", shape_of({n_s}, "int"), n_s * sizeof(cl_int), CL_MEM_READ_ONLY});
  }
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
  one_slot_ = make_one_slot_table(ctx, specs);
  const std::string opt = precision_option(precision);
  if (c.type == CfarType::ca) {
    alpha_1_ = cfar_alpha_table(c.window, c.n_s, c.pfa, 1);
    alpha_k_ = cfar_alpha_table(c.window, c.n_s, c.pfa, c.integrated_cpis);
    alpha_1_buf_ = allocate(ctx, specs, kCfarAlpha, 0);
    alpha_k_buf_ = allocate(ctx, specs, kCfarAlpha, 1);
    alpha_1_buf_.write<double>(ctx.queue(), alpha_1_);
    alpha_k_buf_.write<double>(ctx.queue(), alpha_k_);
    prefix_slots_ = ctx.create_kernel("cfar.cl", "cfar_row_prefix_slots", opt);
    detect_slots_ = ctx.create_kernel("cfar.cl", "cfar_detect_slots", opt);
    return;
  }
  alpha_1_buf_ = allocate(ctx, specs, kCfarAlpha);
  if (c.type == CfarType::go) {
    alpha_1_ = cfar_go_alpha_table(c.window, c.n_s, c.pfa);
    prefix_slots_ = ctx.create_kernel("cfar.cl", "cfar_row_prefix_slots", opt);
    detect_slots_ = ctx.create_kernel("cfar.cl", "cfar_go_slots", opt);
  } else {
    alpha_1_ = cfar_os_alpha_table(c.window, c.n_s, c.pfa, c.os_rank);
    std::vector<cl_int> rank(static_cast<std::size_t>(c.n_s));
    for (int r = 0; r < c.n_s; ++r) {
      const int n = cfar_training_cells(c.window, r, c.n_s);
      if (n > kCfarOsMaxCells)
        throw ConfigError("[radar] num_guard, num_train: cfar_type = \"os\" selects among at most " +
                          std::to_string(kCfarOsMaxCells) + " training cells per cell; the window has " +
                          std::to_string(n));
      rank[static_cast<std::size_t>(r)] = cfar_os_rank(n, c.os_rank);
    }
    os_rank_buf_ = allocate(ctx, specs, kCfarOsRank);
    os_rank_buf_.write<cl_int>(ctx.queue(), rank);
    detect_slots_ = ctx.create_kernel("cfar.cl", "cfar_os_slots", opt);
  }
  alpha_1_buf_.write<double>(ctx.queue(), alpha_1_);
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
  if (c.type != CfarType::ca) {
    if (integrated && c.integrated_cpis > 1)
      throw ConfigError("[radar] cfar_type = \"go\" or \"os\" has a one-CPI threshold only; incoherent "
                        "integration of " + std::to_string(c.integrated_cpis) +
                        " CPIs needs cfar_type = \"ca\" (or int_type = \"binary\")");
    detect_variant_slots(b, slots, entries, mark, timer);
    return;
  }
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

void CfarDetector::detect_variant_slots(const CfarSlots& b, const cl::DeviceBuffer& slots, std::size_t entries,
                                        const MarkParams& mark, cl::DeviceTimer* timer) {
  const auto& c = config_;
  auto q = ctx_.queue();
  const std::size_t rb = real_bytes(precision_);
  const cl_ulong power = stride_elements(b.power.stride, rb), prefix = stride_elements(b.prefix.stride, sizeof(double)),
                 noise = stride_elements(b.noise.stride, rb), mask = stride_elements(b.mask.stride, sizeof(cl_uint)),
                 status = stride_elements(b.status.stride, sizeof(cl_uint));
  const auto tested = static_cast<std::size_t>(c.gate_last - c.gate_first + 1);
  const auto& w = c.window;
  if (c.type == CfarType::go) {
    cl::set_args(prefix_slots_.get(), *b.power.buffer, power, *b.prefix.buffer, prefix, *b.status.buffer, status,
                 c.n_s, c.n_p, slots);
    cl::launch(q, prefix_slots_.get(), {static_cast<std::size_t>(c.n_p), entries, 1}, slot_grid_dims(1, entries),
               nullptr, timer);
    cl::set_args(detect_slots_.get(), *b.power.buffer, power, *b.prefix.buffer, prefix, alpha_1_buf_,
                 *b.noise.buffer, noise, *b.mask.buffer, mask, c.n_s, c.n_p, w.guard_range, w.train_range,
                 w.guard_doppler, w.train_doppler, c.gate_first, c.gate_last, mark, slots);
  } else {
    cl::set_args(detect_slots_.get(), *b.power.buffer, power, alpha_1_buf_, os_rank_buf_, *b.noise.buffer, noise,
                 *b.mask.buffer, mask, *b.status.buffer, status, c.n_s, c.n_p, w.guard_range, w.train_range,
                 w.guard_doppler, w.train_doppler, c.gate_first, c.gate_last, mark, slots);
  }
  cl::launch(q, detect_slots_.get(), {tested, entries, 1}, slot_grid_dims(1, entries), nullptr, timer);
}

}  // namespace semta::dsp
