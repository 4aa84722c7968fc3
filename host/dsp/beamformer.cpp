#include "dsp/beamformer.hpp"

#include <cmath>

#include "dsp/buffer_names.hpp"

namespace semta::dsp {

BufferList Beamformer::buffers(const sim::RadarParameters& radar, bool per_element, bool element_cube,
                               Precision precision) {
  using namespace buffer_names;
  const auto n_p = static_cast<std::size_t>(radar.n_p), n_s = static_cast<std::size_t>(radar.samples_per_pri),
             n_ant = static_cast<std::size_t>(radar.n_ant), channels = static_cast<std::size_t>(radar.channels);
  const std::size_t cb = complex_bytes(precision);
  BufferList b;
  if (per_element)
    b.push_back({kBeamWeights, "beamforming", shape_of({channels, n_ant}, "complex"), channels * n_ant * cb,
                 CL_MEM_READ_ONLY});
  else {  // form_factorised of one cube: the batched kernel's params (gains, then the two norms) and its beam_slot
    b.push_back({kBeamWeights, "beamforming", shape_of({n_p * channels + 1}, "complex gains and beam norms"),
                 (n_p * channels + 1) * cb, CL_MEM_READ_ONLY});
    b.push_back({kSlotTable, "beamforming", "1 beam_slot (slot 0)", sizeof(beam_slot), CL_MEM_READ_ONLY});
  }
  if (element_cube) {
    b.push_back({kElementCube, "run.h5 cubes", shape_of({n_ant, n_p, n_s}, "complex"), n_ant * n_p * n_s * cb});
    b.push_back({kNoiseBasis, "run.h5 cubes", shape_of({n_ant, n_ant}, "complex"), n_ant * n_ant * cb,
                 CL_MEM_READ_ONLY});
    if (!per_element)
      b.push_back({kNoiseBasis, "run.h5 cubes", shape_of({n_p, n_ant}, "complex element gains"), n_p * n_ant * cb,
                   CL_MEM_READ_ONLY});
  }
  return b;
}

Beamformer::Beamformer(cl::ClContext& ctx, const sim::RadarParameters& radar, bool per_element, bool element_cube,
                       Precision precision)
    : ctx_(ctx), n_s_(radar.samples_per_pri), n_s_pad_(radar.samples_padded), n_p_(radar.n_p), n_fft_(radar.n_fft), n_ant_(radar.n_ant),
      channels_(radar.channels), precision_(precision), noise_scale_(std::sqrt(radar.noise_power_w / 2)) {
  using namespace buffer_names;
  const auto specs = buffers(radar, per_element, element_cube, precision);
  const std::string opt = precision_option(precision);
  if (per_element) {
    weights_ = allocate(ctx, specs, kBeamWeights);
    elements_ = ctx.create_kernel("beamform.cl", "beamform_elements", opt);
  } else {
    gains_ = allocate(ctx, specs, kBeamWeights);
    beam_slot_ = allocate(ctx, specs, kSlotTable);
    factorised_slots_ = ctx.create_kernel("beamform.cl", "beamform_factorised_slots", opt);
  }
  if (element_cube) {
    element_cube_ = allocate(ctx, specs, kElementCube);
    basis_ = allocate(ctx, specs, kNoiseBasis, 0);
    if (!per_element) element_gains_ = allocate(ctx, specs, kNoiseBasis, 1);
    materialise_ = ctx.create_kernel("beamform.cl", "element_cube", opt);
  }
}

void Beamformer::set_difference_args(cl_kernel k, cl_uint first, const cl::DeviceBuffer& cube,
                                     DifferenceDestination d) const {
  const cl_mem beam = d.beam ? d.beam->get() : cube.get();  // unused when the cube holds both beams
  const cl_int cube_channels = d.beam ? 1 : channels_;
  cl::check(clSetKernelArg(k, first, sizeof(cl_mem), &beam), "clSetKernelArg", "beamform difference_beam");
  cl::check(clSetKernelArg(k, first + 1, sizeof(cl_uint), &d.offset), "clSetKernelArg", "beamform difference_offset");
  cl::check(clSetKernelArg(k, first + 2, sizeof(cl_int), &cube_channels), "clSetKernelArg", "beamform cube_channels");
}

double Beamformer::norm(const std::vector<std::complex<double>>& w) {
  double s = 0;
  for (const auto& x : w) s += std::norm(x);
  return std::sqrt(s);
}

void Beamformer::form_factorised(const cl::DeviceBuffer& signal, std::span<const std::complex<double>> channel_gains,
                                 const BeamSet& beams, const NoiseCounter& noise, cl::DeviceBuffer& cube,
                                 cl::DeviceTimer* timer, DifferenceDestination difference) {
  params_host_.clear();
  pack_factorised(channel_gains, beams, params_host_);
  // The slot's noise counter without blocking, then the gains blocking as
  // before: when that returns the in-order queue has read both host copies.
  slot_host_ = beam_slot{};
  slot_host_.epoch = noise.epoch;
  slot_host_.unit = noise.unit;
  slot_host_.seed = noise.key.seed;
  slot_host_.trial = noise.key.trial;
  beam_slot_.write_bytes(ctx_.queue(), &slot_host_, sizeof slot_host_, 0, false);
  gains_.write_bytes(ctx_.queue(), params_host_.data(), params_host_.size(), 0, true);
  BeamformSlots one;
  one.signal = {&signal, 0};
  one.cube = {&cube, 0};
  one.difference_beam = {difference.beam, 0};
  one.difference_offset = difference.offset;
  form_factorised_slots(one, gains_, beam_slot_, 1, timer);
}

std::size_t Beamformer::factorised_params_bytes() const {
  return (static_cast<std::size_t>(n_p_) * static_cast<std::size_t>(channels_) + 1) * complex_bytes(precision_);
}

void Beamformer::pack_factorised(std::span<const std::complex<double>> channel_gains, const BeamSet& beams,
                                 std::vector<unsigned char>& out) const {
  if (channel_gains.size() != static_cast<std::size_t>(n_p_) * static_cast<std::size_t>(channels_))
    throw Error("beamformer: " + std::to_string(channel_gains.size()) + " channel gains for " +
                std::to_string(n_p_) + " pulses x " + std::to_string(channels_) + " channels");
  const double sum_norm = norm(beams.sum), diff_norm = channels_ > 1 ? norm(beams.difference) : 0.0;
  const auto gains = to_device_complex(channel_gains, precision_);
  const double norms[2] = {sum_norm, diff_norm};
  const auto n = to_device_reals(norms, precision_);  // the static_cast<float> form_factorised applies
  out.insert(out.end(), gains.begin(), gains.end());
  out.insert(out.end(), n.begin(), n.end());
}

void Beamformer::form_factorised_slots(const BeamformSlots& b, const cl::DeviceBuffer& params,
                                       const cl::DeviceBuffer& slots, std::size_t entries, cl::DeviceTimer* timer) {
  if (!factorised_slots_) throw Error("batched factorised beamforming asked of a per-element beamformer");
  const std::size_t rb = real_bytes(precision_);
  const cl_int params_stride = static_cast<cl_int>(factorised_params_bytes() / complex_bytes(precision_));
  const cl::DeviceBuffer& difference = b.difference_beam.buffer ? *b.difference_beam.buffer : *b.cube.buffer;
  const cl_ulong difference_stride = b.difference_beam.buffer ? stride_elements(b.difference_beam.stride, rb) : 0;
  const cl_int cube_channels = b.difference_beam.buffer ? 1 : channels_;
  const cl_ulong signal_stride = stride_elements(b.signal.stride, rb), cube_stride = stride_elements(b.cube.stride, rb);
  if (precision_ == Precision::fp64)
    cl::set_args(factorised_slots_.get(), *b.signal.buffer, signal_stride, params, params_stride, *b.cube.buffer,
                 cube_stride, n_s_, n_s_pad_, n_fft_, n_p_, channels_, noise_scale_, difference, difference_stride,
                 b.difference_offset, cube_channels, slots);
  else
    cl::set_args(factorised_slots_.get(), *b.signal.buffer, signal_stride, params, params_stride, *b.cube.buffer,
                 cube_stride, n_s_, n_s_pad_, n_fft_, n_p_, channels_, static_cast<float>(noise_scale_), difference,
                 difference_stride, b.difference_offset, cube_channels, slots);
  const auto local = ctx_.launch_tuning().local(cl::TunedKernel::beamform_factorised);
  cl::launch(ctx_.queue(), factorised_slots_.get(),
             {static_cast<std::size_t>(n_fft_ / SEMTA_LANES), static_cast<std::size_t>(n_p_), entries},
             slot_grid_dims(2, entries), &local, timer);
}

void Beamformer::form_elements(const cl::DeviceBuffer& signal, const BeamSet& beams, const NoiseCounter& noise,
                               cl::DeviceBuffer& cube, cl::DeviceTimer* timer, DifferenceDestination difference) {
  std::vector<std::complex<double>> w(beams.sum);
  if (channels_ > 1) w.insert(w.end(), beams.difference.begin(), beams.difference.end());
  const auto bytes = to_device_complex(w, precision_);
  weights_.write_bytes(ctx_.queue(), bytes.data(), bytes.size(), 0, true);
  const double sum_norm = norm(beams.sum), diff_norm = channels_ > 1 ? norm(beams.difference) : 0.0;
  if (precision_ == Precision::fp64)
    cl::set_args(elements_.get(), signal, weights_, cube, n_s_, n_s_pad_, n_fft_, n_p_, n_ant_, channels_, noise_scale_,
                 sum_norm, diff_norm, noise.epoch, noise.unit, noise.key.seed, noise.key.trial);
  else
    cl::set_args(elements_.get(), signal, weights_, cube, n_s_, n_s_pad_, n_fft_, n_p_, n_ant_, channels_,
                 static_cast<float>(noise_scale_), static_cast<float>(sum_norm), static_cast<float>(diff_norm),
                 noise.epoch, noise.unit, noise.key.seed, noise.key.trial);
  set_difference_args(elements_.get(), 16, cube, difference);
  const auto local = ctx_.launch_tuning().local(cl::TunedKernel::beamform_elements);
  cl::launch(ctx_.queue(), elements_.get(), {static_cast<std::size_t>(n_fft_ / SEMTA_LANES), static_cast<std::size_t>(n_p_), 1},
             2, &local, timer);
}

void Beamformer::materialise_elements(const cl::DeviceBuffer& signal,
                                      std::span<const std::complex<double>> element_gains, const BeamSet&,
                                      const std::vector<std::complex<double>>& noise_basis, const NoiseCounter& noise,
                                      cl::DeviceTimer* timer) {
  if (!materialise_) throw Error("element cube requested but the plan left it out");
  const auto basis = to_device_complex(noise_basis, precision_);
  basis_.write_bytes(ctx_.queue(), basis.data(), basis.size(), 0, true);
  const int factorised = element_gains.empty() ? 0 : 1;
  if (factorised) {
    const auto g = to_device_complex(element_gains, precision_);
    element_gains_.write_bytes(ctx_.queue(), g.data(), g.size(), 0, true);
  }
  const cl::DeviceBuffer& gains = factorised ? element_gains_ : basis_;  // unused when per element
  const auto local = ctx_.launch_tuning().local(cl::TunedKernel::element_cube);
  if (precision_ == Precision::fp64)
    cl::set_args(materialise_.get(), signal, gains, basis_, element_cube_, n_s_, n_s_pad_, n_p_, n_ant_, factorised,
                 noise_scale_, noise.epoch, noise.unit, noise.key.seed, noise.key.trial);
  else
    cl::set_args(materialise_.get(), signal, gains, basis_, element_cube_, n_s_, n_s_pad_, n_p_, n_ant_, factorised,
                 static_cast<float>(noise_scale_), noise.epoch, noise.unit, noise.key.seed, noise.key.trial);
  cl::launch(ctx_.queue(), materialise_.get(), {static_cast<std::size_t>(n_s_), static_cast<std::size_t>(n_p_), 1}, 2,
             &local, timer);
}

}  // namespace semta::dsp
