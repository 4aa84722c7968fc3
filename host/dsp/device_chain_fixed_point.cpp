// DeviceChain's fixed-point path (simulation.fixed_point): after the float
// beamformer, the integer ADC, range compression, Doppler FFT, power and
// CFAR of FixedPointProcessor; the frame's hit mask and the dequantised
// cubes then go through the same compaction, clustering and tracking.
#include "dsp/device_chain.hpp"

namespace semta::dsp {

void DeviceChain::fixed_point_cpi(int cpi, FrameTap* tap) {
  const auto& r = config_.radar;
  const bool incoherent = integration_ == FrameIntegration::incoherent;
  fixed_->quantise(channel_cube_, status_, &timer_);
  if (tap) {
    // run.h5's correlation spectrum: the float chain's, of the same receive cube (the integer chain's
    // spectrum is 4096 points in bit-reversed order); the ADC has read the cube, so it is free.
    range_doppler_.correlate_spectrum(channel_cube_, &timer_);
    const auto all = read_complex(ctx_.queue(), channel_cube_, config_.precision);
    const std::size_t n_fft = static_cast<std::size_t>(r.n_fft), row = static_cast<std::size_t>(r.channels) * n_fft;
    tap->correlation.resize(static_cast<std::size_t>(r.n_p) * n_fft);
    for (std::size_t p = 0; p < static_cast<std::size_t>(r.n_p); ++p)
      for (std::size_t i = 0; i < n_fft; ++i) tap->correlation[p * n_fft + i] = all[p * row + i];
  }
  fixed_->compress_range(&timer_);
  // run.h5: the range cube from the integer chain; the correlation spectrum (bit-reversed inside
  // the integer FFT) is not kept.
  if (tap) tap->range_cube = fixed_->read_range_output();
  fixed_->doppler(&timer_);
  fixed_->power(incoherent && cpis_done_ > 0, &timer_);
  if (tap) {
    fixed_->dequantise(power_destination(), cross_destination(), &timer_);
    tap->rd_power = read_reals(ctx_.queue(), power_destination(), config_.precision);
  }
  if (!incoherent) detect(power_, cpi, r.cpi_per_frame, false);
  ++cpis_done_;
}

void DeviceChain::fixed_point_detect(cl::DeviceBuffer& power, int cpi, int cpis, bool integrated) {
  const auto mark = mark_params_for(config_.radar, cpi, cpis, config_.migration_compensation);
  if (config_.cfar) return fixed_->cfar(mask_, mark, integrated, &timer_);
  // detect_type = "threshold": the float threshold detector on the dequantised integer power.
  fixed_->dequantise(power, nullptr, &timer_);
  threshold_->detect(power, mask_, status_, mark, integrated ? config_.radar.cpi_per_frame : 1, &timer_);
}

}  // namespace semta::dsp
