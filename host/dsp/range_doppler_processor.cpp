#include "dsp/range_doppler_processor.hpp"

#include "dsp/buffer_names.hpp"
#include "dsp/waveform.hpp"
#include "dsp/windows.hpp"

namespace semta::dsp {

std::vector<cl::fft::FftLayout> RangeDopplerProcessor::fft_layouts(const sim::RadarParameters& r, Precision p) {
  const bool dp = p == Precision::fp64;
  const auto rows = static_cast<std::size_t>(r.n_p) * r.channels;
  return {{rows, static_cast<std::size_t>(r.n_fft), cl::fft::FftAxis::contiguous, dp},
          {static_cast<std::size_t>(r.n_p), static_cast<std::size_t>(r.channels) * r.n_fft, cl::fft::FftAxis::strided,
           dp}};
}

BufferList RangeDopplerProcessor::buffers(const sim::RadarParameters& radar, Precision precision, int mti_order) {
  using namespace buffer_names;
  const auto n_fft = static_cast<std::size_t>(radar.n_fft), n_p = static_cast<std::size_t>(radar.n_p);
  BufferList b = {{kReferenceSpectrum, "range processing", shape_of({n_fft}, "complex"),
                   n_fft * complex_bytes(precision), CL_MEM_READ_ONLY},
                  {kDopplerWindow, "doppler processing", shape_of({n_p}, "real"), n_p * real_bytes(precision),
                   CL_MEM_READ_ONLY}};
  if (mti_order > 0)
    b.push_back({kMtiWindow, "mti", shape_of({n_p - static_cast<std::size_t>(mti_order)}, "real"),
                 (n_p - static_cast<std::size_t>(mti_order)) * real_bytes(precision), CL_MEM_READ_ONLY});
  return b;
}

RangeDopplerProcessor::RangeDopplerProcessor(cl::ClContext& ctx, const sim::RadarParameters& radar,
                                             const ProcessingSetup& setup, cl::fft::FftBackend backend,
                                             Precision precision, int slabs, std::size_t slab_bytes)
    : ctx_(ctx),
      n_s_(radar.samples_per_pri),
      n_p_(radar.n_p),
      n_fft_(radar.n_fft),
      channels_(radar.channels),
      mti_order_(setup.mti_order),
      backend_(backend),
      slabs_(slabs),
      max_slabs_(slabs),
      slab_bytes_(slab_bytes),
      precision_(precision) {
  const auto layouts = fft_layouts(radar, precision);
  if (slabs_ > 1 && (slab_bytes_ < layouts[0].bytes() || slab_bytes_ % real_bytes(precision) != 0))
    throw Error("range/Doppler processor: slabs of " + std::to_string(slab_bytes_) + " bytes for cubes of " +
                std::to_string(layouts[0].bytes()));
  if (slabs_ == 1) slab_bytes_ = layouts[0].bytes();
  if (slabs_ > 0) {
    range_fft_ = cl::fft::make_fft_plan(ctx, backend, layouts[0]);
    doppler_fft_ = cl::fft::make_fft_plan(ctx, backend, layouts[1]);
  }
  using namespace buffer_names;
  const auto filter = to_device_complex(range_filter_spectrum(radar, setup), precision);
  if (mti_order_ < 0 || mti_order_ > 2 || n_p_ <= mti_order_)
    throw ConfigError("[radar] mti: a " + std::to_string(mti_order_ + 1) + "-pulse canceller needs more than " +
                      std::to_string(mti_order_) + " pulses per CPI; n_p = " + std::to_string(n_p_));
  const auto specs = buffers(radar, precision, mti_order_);
  filter_ = allocate(ctx, specs, kReferenceSpectrum);
  filter_.write_bytes(ctx.queue(), filter.data(), filter.size(), 0, true);
  // With MTI the d_win weights the canceller's n_p - L output pulses (pulse_canceller), so the multiply weights with ones.
  const auto window = to_device_reals(
      mti_order_ > 0 ? std::vector<double>(static_cast<std::size_t>(n_p_), 1.0) : doppler_window(radar, setup), precision);
  window_ = allocate(ctx, specs, kDopplerWindow);
  if (filter.size() != filter_.bytes() || window.size() != window_.bytes())
    throw Error("range/Doppler processor: filter or window size differs from its buffer list");
  window_.write_bytes(ctx.queue(), window.data(), window.size(), 0, true);
  const std::string opt = precision_option(precision);
  multiply_ = ctx.create_kernel("range_doppler.cl", "spectrum_multiply", opt);
  power_slots_ = ctx.create_kernel("range_doppler.cl", "power_cross_slots", opt);
  if (mti_order_ > 0) {
    const auto w = to_device_reals(make_window(setup.doppler_window, static_cast<std::size_t>(n_p_ - mti_order_)),
                                   precision);
    mti_window_ = allocate(ctx, specs, kMtiWindow);
    mti_window_.write_bytes(ctx.queue(), w.data(), w.size(), 0, true);
    canceller_ = ctx.create_kernel("range_doppler.cl", "pulse_canceller", opt);
  }
}

void RangeDopplerProcessor::cancel_clutter(cl::DeviceBuffer& cube, cl::DeviceTimer* timer) {
  if (mti_order_ == 0) throw Error("cancel_clutter asked of a range/Doppler processor without MTI");
  const cl_ulong slab_reals = slabs_ > 1 ? slab_bytes_ / real_bytes(precision_) : 0;
  cl::set_args(canceller_.get(), cube, mti_window_, n_fft_, channels_, n_p_, mti_order_, slab_reals);
  cl::launch(ctx_.queue(), canceller_.get(),
             {static_cast<std::size_t>(n_fft_), static_cast<std::size_t>(channels_), static_cast<std::size_t>(std::max(slabs_, 1))},
             slabs_ > 1 ? 3 : 2, nullptr, timer);
}

void RangeDopplerProcessor::correlate_spectrum(cl::DeviceBuffer& cube, cl::DeviceTimer* timer) {
  if (!range_fft_) throw Error("range processing asked of a batch slot's processor (the batch runs its FFTs)");
  range_fft_->run_slabs(cube.get(), static_cast<std::size_t>(slabs_), slab_bytes_, cl::fft::FftDirection::forward);
  const cl_ulong slab_reals = slabs_ > 1 ? slab_bytes_ / (range_fft_->layout().element_bytes() / 2) : 0;
  cl::set_args(multiply_.get(), cube, filter_, window_, n_fft_, channels_, slab_reals);
  const auto local = ctx_.launch_tuning().local(cl::TunedKernel::spectrum_multiply);
  cl::launch(ctx_.queue(), multiply_.get(),
             {static_cast<std::size_t>(n_fft_ / SEMTA_LANES), static_cast<std::size_t>(n_p_) * channels_,
              static_cast<std::size_t>(slabs_)},
             slabs_ > 1 ? 3 : 2, &local, timer);
}

void RangeDopplerProcessor::use_slabs(int n) {
  if (n < 1 || n > max_slabs_)
    throw Error("range/Doppler processor: " + std::to_string(n) + " slabs of at most " + std::to_string(max_slabs_));
  slabs_ = n;
}

void RangeDopplerProcessor::inverse_range(cl::DeviceBuffer& cube) {
  if (!range_fft_) throw Error("range processing asked of a batch slot's processor (the batch runs its FFTs)");
  range_fft_->run_slabs(cube.get(), static_cast<std::size_t>(slabs_), slab_bytes_, cl::fft::FftDirection::inverse);
}

void RangeDopplerProcessor::compress_range(cl::DeviceBuffer& cube, cl::DeviceTimer* timer) {
  correlate_spectrum(cube, timer);
  inverse_range(cube);
}

void RangeDopplerProcessor::doppler(cl::DeviceBuffer& cube) {
  if (!doppler_fft_) throw Error("Doppler processing asked of a batch slot's processor (the batch runs its FFTs)");
  doppler_fft_->run_slabs(cube.get(), static_cast<std::size_t>(slabs_), slab_bytes_, cl::fft::FftDirection::forward);
}

void RangeDopplerProcessor::power_cross(const cl::DeviceBuffer& cube, cl::DeviceBuffer& power,
                                        cl::DeviceBuffer* cross, cl::DeviceBuffer& status, bool accumulate,
                                        cl::DeviceTimer* timer, cl::DeviceBuffer* keep_sum,
                                        cl_uint keep_sum_offset) {
  PowerCrossSlots b;
  b.cube = {&cube, 0};
  b.power = {&power, 0};
  b.cross = {cross, 0};
  b.status = {&status, 0};
  b.sum_spectra = {keep_sum, 0};
  // The CPI's flags and kept-sum offset as kernel arguments: the kernel reads no table (use_table = 0;
  // the power buffer stands in for it).
  launch_power_cross(b, power, 1, false, accumulate ? SEMTA_SLOT_ACCUMULATE : 0u, keep_sum_offset, timer);
}

void RangeDopplerProcessor::power_cross_slots(const PowerCrossSlots& b, const cl::DeviceBuffer& slots,
                                              std::size_t entries, cl::DeviceTimer* timer) {
  launch_power_cross(b, slots, entries, true, 0, 0, timer);
}

void RangeDopplerProcessor::launch_power_cross(const PowerCrossSlots& b, const cl::DeviceBuffer& slots,
                                               std::size_t entries, bool use_table, cl_uint one_flags,
                                               cl_uint one_offset, cl::DeviceTimer* timer) {
  const std::size_t rb = real_bytes(precision_), cb = complex_bytes(precision_);
  const auto elements = stride_elements;
  const cl::DeviceBuffer& cross = b.cross.buffer ? *b.cross.buffer : *b.power.buffer;  // unused with one channel
  const bool keep_sum = b.sum_spectra.buffer != nullptr;
  const cl::DeviceBuffer& kept = keep_sum ? *b.sum_spectra.buffer : *b.power.buffer;   // unused unless keep_sum
  if (b.cross.buffer && b.cross.stride != b.power.stride)
    throw Error("power_cross_slots: the power and cross regions differ in stride");
  cl::set_args(power_slots_.get(), *b.cube.buffer, elements(b.cube.stride, cb), *b.power.buffer, cross,
               elements(b.power.stride, rb), elements(b.binary_plane, rb), elements(b.incoherent_plane, rb),
               *b.status.buffer, elements(b.status.stride, sizeof(cl_uint)), n_s_, n_fft_, n_p_, channels_, kept,
               keep_sum ? elements(b.sum_spectra.stride, cb) : cl_ulong{0}, keep_sum ? 1 : 0, slots,
               use_table ? 1 : 0, one_flags, one_offset);
  const auto local = ctx_.launch_tuning().local(cl::TunedKernel::power_cross);
  cl::launch(ctx_.queue(), power_slots_.get(),
             {static_cast<std::size_t>(n_s_), static_cast<std::size_t>(n_p_), entries}, slot_grid_dims(2, entries), &local,
             timer);
}

}  // namespace semta::dsp
