#include "dsp/threshold_detector.hpp"

#include <cmath>
#include <cstring>

#include "dsp/buffer_names.hpp"
#include "dsp/cfar_threshold.hpp"

namespace semta::dsp {

BufferList ThresholdDetector::buffers() {
  // The bins, then the floor as a real (fp64: two uints) written after them.
  return {{buffer_names::kNoiseHistogram, "threshold detector", shape_of({kNoiseHistogramBins + 2}, "uint"),
           (kNoiseHistogramBins + 2) * sizeof(std::uint32_t)},
          one_slot_table_spec("threshold detector")};
}

ThresholdDetector::ThresholdDetector(cl::ClContext& ctx, const ThresholdConfig& c, Precision precision,
                                     SlotRegions* slot)
    : ctx_(ctx), config_(c), precision_(precision) {
  SlotRegions none;
  hist_ = region_or_allocate((slot ? *slot : none).histogram, ctx, buffers(), buffer_names::kNoiseHistogram);
  hist_.fill_zero(ctx.queue());
  const std::string opt = precision_option(precision);
  one_slot_ = make_one_slot_table(ctx, buffers());
  hist_slots_ = ctx.create_kernel("threshold.cl", "noise_histogram_slots", opt);
  floor_slots_ = ctx.create_kernel("threshold.cl", "noise_floor_slots", opt);
  detect_slots_ = ctx.create_kernel("threshold.cl", "threshold_detect_slots", opt);
}

void ThresholdDetector::detect_slots(const ThresholdSlots& b, const cl::DeviceBuffer& slots, std::size_t entries,
                                     const MarkParams& mark, int k, cl::DeviceTimer* timer) {
  const auto& c = config_;
  auto q = ctx_.queue();
  const std::size_t rb = real_bytes(precision_);
  const cl_ulong power = stride_elements(b.power.stride, rb),
                 hist = stride_elements(b.histogram.stride, sizeof(std::uint32_t)),
                 mask = stride_elements(b.mask.stride, sizeof(std::uint32_t)),
                 status = stride_elements(b.status.stride, sizeof(std::uint32_t));
  const std::array<std::size_t, 3> grid = {static_cast<std::size_t>(c.n_s), static_cast<std::size_t>(c.n_p), entries};
  cl::set_args(hist_slots_.get(), *b.power.buffer, power, *b.histogram.buffer, hist, *b.status.buffer, status, c.n_s,
               c.n_p, c.gate_first, c.gate_last, slots);
  const auto hist_local = ctx_.launch_tuning().local(cl::TunedKernel::noise_histogram);
  cl::launch(q, hist_slots_.get(), grid, slot_grid_dims(2, entries), &hist_local, timer);
  // The floor is the mean noise of the cube's statistic: the median over the
  // median-to-mean ratio of Gamma(K) (ln 2 for one CPI).
  const double ratio = gamma_median_over_mean(k);
  const double factor = std::pow(10.0, c.thresh_db / 10.0);
  const cl_uint n = static_cast<cl_uint>(entries);
  if (precision_ == Precision::fp64) {
    cl::set_args(floor_slots_.get(), *b.histogram.buffer, hist, ratio, slots, n);
    cl::launch_1d(q, floor_slots_.get(), entries, timer);
    cl::set_args(detect_slots_.get(), *b.power.buffer, power, *b.histogram.buffer, hist, *b.mask.buffer, mask, factor,
                 c.n_s, c.n_p, c.gate_first, c.gate_last, mark, slots);
  } else {
    cl::set_args(floor_slots_.get(), *b.histogram.buffer, hist, static_cast<float>(ratio), slots, n);
    cl::launch_1d(q, floor_slots_.get(), entries, timer);
    cl::set_args(detect_slots_.get(), *b.power.buffer, power, *b.histogram.buffer, hist, *b.mask.buffer, mask,
                 static_cast<float>(factor), c.n_s, c.n_p, c.gate_first, c.gate_last, mark, slots);
  }
  const auto detect_local = ctx_.launch_tuning().local(cl::TunedKernel::threshold_detect);
  cl::launch(q, detect_slots_.get(), grid, slot_grid_dims(2, entries), &detect_local, timer);
}

void ThresholdDetector::detect(const cl::DeviceBuffer& power, cl::DeviceBuffer& mask, cl::DeviceBuffer& status,
                               const MarkParams& mark, int k, cl::DeviceTimer* timer) {
  detect({{&power, 0}, {&hist_, 0}, {&mask, 0}, {&status, 0}}, mark, k, timer);
}

void ThresholdDetector::detect(const ThresholdSlots& one, const MarkParams& mark, int k, cl::DeviceTimer* timer) {
  ThresholdSlots b = one;
  for (SlotStrided* s : {&b.power, &b.histogram, &b.mask, &b.status}) s->stride = 0;
  detect_slots(b, one_slot_, 1, mark, k, timer);
}

double ThresholdDetector::read_floor() const {
  std::uint32_t tail[2] = {0, 0};
  hist_.read_bytes(ctx_.queue(), tail, sizeof tail, kNoiseHistogramBins * sizeof(std::uint32_t));
  if (precision_ == Precision::fp64) {
    double v;
    std::memcpy(&v, tail, 8);
    return v;
  }
  float f;
  std::memcpy(&f, tail, 4);
  return f;
}

}  // namespace semta::dsp
