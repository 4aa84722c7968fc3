#include "dsp/fixed_point_processor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace semta::dsp {
namespace {

std::string dims(std::initializer_list<std::size_t> d, const char* what) {
  std::string s;
  for (auto v : d) s += (s.empty() ? "" : " x ") + std::to_string(v);
  return s + " " + what;
}

// The range twiddles by span for fxp_range_compress (kernels/fixed_point_fft.cl): re at
// [span - 1 + j], im at [N - 1 + span - 1 + j] = W^(j N / 2span), j < span, spans 1, 2, .. N/2;
// the same values as tables.range_twiddle, in the order each stage reads them.
std::vector<std::int32_t> twiddles_by_span(const FixedPointTables& t) {
  const int n = t.n_range;
  std::vector<std::int32_t> out(2 * static_cast<std::size_t>(n - 1));
  for (int span = 1; span < n; span *= 2)
    for (int j = 0; j < span; ++j) {
      const std::size_t k = static_cast<std::size_t>(j) * static_cast<std::size_t>(n / (2 * span));
      out[static_cast<std::size_t>(span - 1 + j)] = t.range_twiddle[2 * k];
      out[static_cast<std::size_t>(n - 1 + span - 1 + j)] = t.range_twiddle[2 * k + 1];
    }
  return out;
}

// kernels/fixed_point_vec.h's FXP_NARROW condition: every intermediate of the FFTs, the filter
// multiply and the Doppler window fits 32 bits. A product's component |x_re c_re -+ x_im c_im| <= 2^(W-1) (|c_re| + |c_im|)
// for a W-bit x; a +- b of two W-bit values needs W + 1 <= 32 bits; a shift of 32 would not exist.
bool fits_32_bits(const FixedPointTables& t) {
  const auto& c = t.config;
  if (c.data.word > 31 || c.twiddle.fraction > 31 || c.filter.fraction > 31) return false;
  const std::int64_t x = std::int64_t{1} << (c.data.word - 1);
  auto fits = [x](const std::vector<std::int32_t>& table) {
    std::int64_t m = 0;
    for (std::size_t k = 0; k + 1 < table.size(); k += 2)
      m = std::max(m, std::abs(std::int64_t{table[k]}) + std::abs(std::int64_t{table[k + 1]}));
    return x * m <= std::int64_t{0x7fffffff};
  };
  std::int64_t window = 0;  // the Doppler window is real: z w_d
  for (auto v : t.doppler_window) window = std::max(window, std::abs(std::int64_t{v}));
  return fits(t.range_twiddle) && fits(t.doppler_twiddle) && fits(t.filter) && x * window <= std::int64_t{0x7fffffff};
}

// fixed_point_fft.cl's formats are constants of its program (kernels/fixed_point_vec.h).
std::string fft_options(const FixedPointTables& t) {
  const auto& c = t.config;
  return "-DFXP_WORD=" + std::to_string(c.data.word) + " -DFXP_TWIDDLE_FRACTION=" + std::to_string(c.twiddle.fraction) +
         " -DFXP_FILTER_FRACTION=" + std::to_string(c.filter.fraction) + " -DFXP_MODE=" + std::to_string(c.mode_bits()) +
         " -DFXP_BLOCK_FP=" + (c.scaling == FftScaling::block_floating_point ? "1" : "0") +
         " -DFXP_NARROW=" + (fits_32_bits(t) ? "1" : "0");
}

// [k][re, im] as two planes [re..., im...] (fxp_range_compress reads the filter so).
std::vector<std::int32_t> planar(const std::vector<std::int32_t>& interleaved) {
  const std::size_t n = interleaved.size() / 2;
  std::vector<std::int32_t> out(interleaved.size());
  for (std::size_t k = 0; k < n; ++k) {
    out[k] = interleaved[2 * k];
    out[n + k] = interleaved[2 * k + 1];
  }
  return out;
}

template <typename T>
cl::DeviceBuffer upload(cl::ClContext& ctx, const std::vector<T>& v, const char* name) {
  cl::DeviceBuffer b(ctx, v.size() * sizeof(T), name, CL_MEM_READ_ONLY);
  b.write<T>(ctx.queue(), v);
  return b;
}

}  // namespace

std::vector<FixedPointBufferSpec> FixedPointProcessor::buffers(const FixedPointTables& t, Precision p, bool cfar) {
  using namespace fixed_point_buffers;
  const std::size_t n = static_cast<std::size_t>(t.n_range), n_p = static_cast<std::size_t>(t.n_p);
  const std::size_t n_s = static_cast<std::size_t>(t.n_s), ch = static_cast<std::size_t>(t.channels);
  const std::size_t rows = n_p * ch, cells = n_p * n_s, i32 = sizeof(std::int32_t);
  std::vector<FixedPointBufferSpec> b = {
      {kIntegerCube, "fixed-point range compression", dims({ch, n_p, n}, "int32 complex"), rows * n * 2 * i32},
      {kRangeExponents, "fixed-point range compression", dims({rows}, "int32"), rows * i32},
      {kRangeScratch, "fixed-point range compression", dims({ch, n_p, 2, n}, "int32 (re | im planes)"),
       rows * n * 2 * i32},
      {kDopplerCube, "fixed-point doppler fft", dims({ch, n_p, n_s}, "int32 complex"), rows * n_s * 2 * i32},
      {kDopplerExponents, "fixed-point doppler fft", dims({ch, n_s}, "int32"), ch * n_s * i32},
      {kTables, "fixed-point range compression", dims({n + n_p / 2}, "int32 complex + n_p int32"),
       (n + n_p / 2) * 2 * i32 + n_p * i32},
      {kTables, "fixed-point range compression", dims({2, n - 1}, "int32 (twiddles by span)"), 2 * (n - 1) * i32},
      {kPower, "fixed-point power", dims({n_p, n_s}, "uint32"), cells * i32},
      {kCounters, "fixed-point power", dims({kFxpStages}, "uint32"), kFxpStages * i32},
  };
  if (ch > 1) b.push_back({kCross, "fixed-point power", dims({n_p, n_s}, "int32"), cells * i32});
  if (cfar) {
    b.push_back({kCfarPrefix, "fixed-point cfar", dims({n_p, n_s + 1}, "uint64"), n_p * (n_s + 1) * 8});
    b.push_back({kTables, "fixed-point cfar", dims({3, n_s}, "scale / cells"), 3 * n_s * i32});
    b.push_back({kCfarSums, "fixed-point cfar", dims({n_p, n_s}, "uint32"), cells * i32});
    b.push_back({kNoise, "fixed-point cfar", dims({n_p, n_s}, "real"), cells * real_bytes(p)});
  }
  return b;
}

FixedPointProcessor::FixedPointProcessor(cl::ClContext& ctx, FixedPointTables tables, Precision precision, bool cfar)
    : ctx_(ctx), t_(std::move(tables)), precision_(precision) {
  using namespace fixed_point_buffers;
  if (!ctx.device().fp64)
    throw InputError("simulation.fixed_point needs 64-bit integers and fp64 (cl_khr_fp64) for dequantisation; "
                     "device " + ctx.device().name + " has no fp64");
  const std::size_t n = static_cast<std::size_t>(t_.n_range), n_p = static_cast<std::size_t>(t_.n_p);
  const std::size_t n_s = static_cast<std::size_t>(t_.n_s), ch = static_cast<std::size_t>(t_.channels);
  const std::size_t rows = n_p * ch, cells = n_p * n_s, i32 = sizeof(std::int32_t);
  cube_ = cl::DeviceBuffer(ctx, rows * n * 2 * i32, kIntegerCube);
  range_exp_ = cl::DeviceBuffer(ctx, rows * i32, kRangeExponents);
  scratch_ = cl::DeviceBuffer(ctx, rows * n * 2 * i32, kRangeScratch);
  doppler_ = cl::DeviceBuffer(ctx, rows * n_s * 2 * i32, kDopplerCube);
  doppler_exp_ = cl::DeviceBuffer(ctx, ch * n_s * i32, kDopplerExponents);
  // The four constant tables are one plan entry; separate buffers keep the kernels' arguments plain.
  range_tw_ = upload(ctx, twiddles_by_span(t_), kTables);
  filter_ = upload(ctx, planar(t_.filter), kTables);
  doppler_tw_ = upload(ctx, t_.doppler_twiddle, kTables);
  window_ = upload(ctx, t_.doppler_window, kTables);
  power_ = cl::DeviceBuffer(ctx, cells * i32, kPower);
  power_.fill_zero(ctx.queue());
  counters_ = cl::DeviceBuffer(ctx, kFxpStages * i32, kCounters);
  counters_.fill_zero(ctx.queue());
  if (ch > 1) {
    cross_ = cl::DeviceBuffer(ctx, cells * i32, kCross);
    cross_.fill_zero(ctx.queue());
  }
  const std::string opt = precision_option(precision);
  adc_ = ctx.create_kernel("fixed_point_adc.cl", "fxp_adc", opt);
  range_fft_ = ctx.create_kernel("fixed_point_fft.cl", "fxp_range_compress", fft_options(t_));
  doppler_fft_ = ctx.create_kernel("fixed_point_fft.cl", "fxp_doppler_fft", fft_options(t_));
  power_k_ = ctx.create_kernel("fixed_point_power.cl", "fxp_power", opt);
  dequant_ = ctx.create_kernel("fixed_point_power.cl", "fxp_dequantise", opt);
  if (cfar) {
    prefix_ = cl::DeviceBuffer(ctx, n_p * (n_s + 1) * 8, kCfarPrefix);
    // scale_1, scale_k and cells: the plan's 3 x n_s entry.
    scale_1_ = upload(ctx, t_.cfar_scale_1, kTables);
    scale_k_ = upload(ctx, t_.cfar_scale_k, kTables);
    cells_ = upload(ctx, t_.training_cells, kTables);
    sums_ = cl::DeviceBuffer(ctx, cells * i32, kCfarSums);
    noise_ = cl::DeviceBuffer(ctx, cells * real_bytes(precision), kNoise);
    prefix_k_ = ctx.create_kernel("fixed_point_cfar.cl", "fxp_cfar_prefix", opt);
    detect_ = ctx.create_kernel("fixed_point_cfar.cl", "fxp_cfar_detect", opt);
  }
}

void FixedPointProcessor::quantise(const cl::DeviceBuffer& channel_cube, cl::DeviceBuffer& status,
                                   cl::DeviceTimer* timer) {
  const auto& c = t_.config;
  const int rows = t_.n_p * t_.channels;
  if (precision_ == Precision::fp64)
    cl::set_args(adc_.get(), channel_cube, cube_, counters_, status, t_.source_row, t_.n_s, t_.n_range, rows,
                 t_.adc_gain, c.adc_bits, c.data.word, c.data.fraction, c.mode_bits());
  else
    cl::set_args(adc_.get(), channel_cube, cube_, counters_, status, t_.source_row, t_.n_s, t_.n_range, rows,
                 static_cast<float>(t_.adc_gain), c.adc_bits, c.data.word, c.data.fraction, c.mode_bits());
  cl::launch_1d(ctx_.queue(), adc_.get(), static_cast<std::size_t>(rows), tuning().local(cl::TunedKernel::fxp_adc), timer);
}

void FixedPointProcessor::compress_range(cl::DeviceTimer* timer) {
  const int rows = t_.n_p * t_.channels;
  // One row per work-item (eight lanes inside); one per group lets PoCL's threads share the rows.
  cl::set_args(range_fft_.get(), cube_, scratch_, range_tw_, filter_, window_, doppler_, range_exp_, counters_, rows,
               t_.log2_range, t_.n_s, t_.channels);
  cl::launch_1d(ctx_.queue(), range_fft_.get(), static_cast<std::size_t>(rows),
                tuning().local(cl::TunedKernel::fxp_range_compress), timer);
}

void FixedPointProcessor::doppler(cl::DeviceTimer* timer) {
  const std::size_t items = static_cast<std::size_t>(t_.channels) * static_cast<std::size_t>((t_.n_s + 7) / 8);
  cl::set_args(doppler_fft_.get(), doppler_, doppler_tw_, doppler_exp_, counters_, t_.n_s, t_.channels,
               t_.log2_doppler, static_cast<int>(FxpStage::doppler));
  cl::launch_1d(ctx_.queue(), doppler_fft_.get(), items, tuning().local(cl::TunedKernel::fxp_doppler_fft), timer);
}

void FixedPointProcessor::power(bool accumulate, cl::DeviceTimer* timer) {
  const auto& c = t_.config;
  const cl::DeviceBuffer& cross = t_.channels > 1 ? cross_ : power_;  // unused with one channel
  cl::set_args(power_k_.get(), doppler_, doppler_exp_, power_, cross, counters_, t_.n_s, t_.n_p, t_.log2_doppler,
               t_.channels, c.data.fraction, c.power.word, c.power.fraction, c.mode_bits(), accumulate ? 1 : 0);
  cl::launch_1d(ctx_.queue(), power_k_.get(), static_cast<std::size_t>(t_.n_p), tuning().local(cl::TunedKernel::fxp_power),
                timer);
}

void FixedPointProcessor::cfar(cl::DeviceBuffer& mask, const MarkParams& mark, bool integrated,
                               cl::DeviceTimer* timer) {
  const auto& c = t_.config;
  const auto& w = t_.window;
  cl::set_args(prefix_k_.get(), power_, prefix_, t_.n_s, t_.n_p);
  cl::launch_1d(ctx_.queue(), prefix_k_.get(), static_cast<std::size_t>(t_.n_p),
                tuning().local(cl::TunedKernel::fxp_cfar_prefix), timer);
  // S_q 2^-Fs in power values, times power_scale per 2^-Fp: the float chain's units.
  const double noise_scale = std::ldexp(t_.power_scale, c.power.fraction - c.cfar_sum.fraction);
  cl::set_args(detect_.get(), power_, prefix_, integrated ? scale_k_ : scale_1_, cells_, sums_, noise_, mask,
               counters_, t_.n_s, t_.n_p, w.guard_range, w.train_range, w.guard_doppler, w.train_doppler,
               t_.gate_first, t_.gate_last, c.power.fraction, c.cfar_sum.word, c.cfar_sum.fraction,
               kCfarScaleFraction, c.mode_bits(), noise_scale, mark);
  cl::launch_1d(ctx_.queue(), detect_.get(), static_cast<std::size_t>((t_.n_s + 7) / 8),
                tuning().local(cl::TunedKernel::fxp_cfar_detect), timer);
}

void FixedPointProcessor::dequantise(cl::DeviceBuffer& power_f, cl::DeviceBuffer* cross_f, cl::DeviceTimer* timer) {
  const cl::DeviceBuffer& cross = t_.channels > 1 ? cross_ : power_;
  cl::DeviceBuffer& cf = cross_f ? *cross_f : power_f;
  cl::set_args(dequant_.get(), power_, cross, power_f, cf, t_.n_s, t_.n_p, cross_f ? t_.channels : 1,
               t_.power_scale);
  const auto local = tuning().local(cl::TunedKernel::fxp_dequantise);
  cl::launch(ctx_.queue(), dequant_.get(), {static_cast<std::size_t>(t_.n_s), static_cast<std::size_t>(t_.n_p), 1}, 2,
             &local, timer);
}

std::vector<std::complex<double>> FixedPointProcessor::read_range_output() {
  const auto raw = doppler_.read_all<std::int32_t>(ctx_.queue());
  // d 2^-Fd in full-scale units; times sqrt(power_scale 2^Fp) = 2^(B-1) max|H| max(w_d) / g: float units.
  const double scale = std::ldexp(std::sqrt(std::ldexp(t_.power_scale, t_.config.power.fraction)), -t_.config.data.fraction);
  const std::size_t n_s = static_cast<std::size_t>(t_.n_s), ch = static_cast<std::size_t>(t_.channels);
  std::vector<std::complex<double>> out(static_cast<std::size_t>(t_.n_p) * n_s);
  for (std::size_t p = 0; p < static_cast<std::size_t>(t_.n_p); ++p)
    for (std::size_t m = 0; m < n_s; ++m) {
      const std::size_t at = 2 * (p * ch * n_s + m);
      out[p * n_s + m] = std::complex<double>(raw[at], raw[at + 1]) * scale;
    }
  return out;
}

SaturationCounts FixedPointProcessor::take_saturations() {
  std::array<std::uint32_t, kFxpStages> raw{};
  counters_.read_bytes(ctx_.queue(), raw.data(), sizeof raw, 0);
  counters_.fill_zero(ctx_.queue());
  SaturationCounts s{};
  for (int i = 0; i < kFxpStages; ++i) s[i] = raw[i];
  return s;
}

}  // namespace semta::dsp
