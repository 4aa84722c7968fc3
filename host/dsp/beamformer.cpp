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
  else
    b.push_back({kBeamWeights, "beamforming", shape_of({n_p, channels}, "complex gains"), n_p * channels * cb,
                 CL_MEM_READ_ONLY});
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
    factorised_ = ctx.create_kernel("beamform.cl", "beamform_factorised", opt);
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
  const auto bytes = to_device_complex(channel_gains, precision_);
  gains_.write_bytes(ctx_.queue(), bytes.data(), bytes.size(), 0, true);
  const double sum_norm = norm(beams.sum), diff_norm = channels_ > 1 ? norm(beams.difference) : 0.0;
  if (precision_ == Precision::fp64)
    cl::set_args(factorised_.get(), signal, gains_, cube, n_s_, n_s_pad_, n_fft_, channels_, noise_scale_, sum_norm,
                 diff_norm, noise.epoch, noise.unit, noise.key.seed, noise.key.trial);
  else
    cl::set_args(factorised_.get(), signal, gains_, cube, n_s_, n_s_pad_, n_fft_, channels_,
                 static_cast<float>(noise_scale_),
                 static_cast<float>(sum_norm), static_cast<float>(diff_norm), noise.epoch, noise.unit, noise.key.seed,
                 noise.key.trial);
  set_difference_args(factorised_.get(), 14, cube, difference);
  const auto local = ctx_.launch_tuning().local(cl::TunedKernel::beamform_factorised);
  cl::launch(ctx_.queue(), factorised_.get(),
             {static_cast<std::size_t>(n_fft_ / 16), static_cast<std::size_t>(n_p_), 1}, 2, &local, timer);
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
  cl::launch(ctx_.queue(), elements_.get(), {static_cast<std::size_t>(n_fft_ / 16), static_cast<std::size_t>(n_p_), 1},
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
