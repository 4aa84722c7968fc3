// DeviceChain's fixed-point path (simulation.fixed_point; one slot): after
// the float beamformer, the integer ADC, range compression, Doppler FFT,
// power and CFAR of FixedPointProcessor; the frame's hit mask and the
// dequantised cubes then go through the same compaction, clustering and
// tracking.
#include "dsp/device_chain.hpp"

namespace semta::dsp {

void DeviceChain::fixed_point_cpi(ChainSlot& s, int cpi, FrameTap* tap) {
  const auto& r = config_.radar;
  const bool incoherent = s.integration == FrameIntegration::incoherent;
  fixed_->quantise(s.cube, s.status, &s.timer);
  if (tap) {
    // run.h5's correlation spectrum: the float chain's, of the same receive cube (the integer chain's
    // spectrum is 4096 points in bit-reversed order); the ADC has read the cube, so it is free.
    range_doppler_.correlate_spectrum(s.cube, &s.timer);
    const auto all = read_complex(ctx_.queue(), s.cube, config_.precision);
    const std::size_t n_fft = static_cast<std::size_t>(r.n_fft), row = static_cast<std::size_t>(r.channels) * n_fft;
    tap->correlation.resize(static_cast<std::size_t>(r.n_p) * n_fft);
    for (std::size_t p = 0; p < static_cast<std::size_t>(r.n_p); ++p)
      for (std::size_t i = 0; i < n_fft; ++i) tap->correlation[p * n_fft + i] = all[p * row + i];
  }
  fixed_->compress_range(&s.timer);
  // run.h5: the range cube from the integer chain; the correlation spectrum (bit-reversed inside
  // the integer FFT) is not kept.
  if (tap) tap->range_cube = fixed_->read_range_output();
  fixed_->doppler(&s.timer);
  fixed_->power(incoherent && s.cpis_done > 0, &s.timer);
  if (tap) {
    fixed_->dequantise(s.power_destination(), s.cross_destination(), &s.timer);
    tap->rd_power = read_reals(ctx_.queue(), s.power_destination(), config_.precision);
  }
  if (!incoherent) detect(s, s.power, cpi, r.cpi_per_frame, false);
  ++s.cpis_done;
}

void DeviceChain::fixed_point_detect(ChainSlot& s, cl::DeviceBuffer& power, int cpi, int cpis, bool integrated) {
  const auto mark = mark_params_for(config_.radar, cpi, cpis, config_.migration_compensation);
  if (config_.cfar) return fixed_->cfar(s.mask, mark, integrated, &s.timer);
  // detect_type = "threshold": the float threshold detector on the dequantised integer power.
  fixed_->dequantise(power, nullptr, &s.timer);
  threshold_->detect(power, s.mask, s.status, mark, integrated ? config_.radar.cpi_per_frame : 1, &s.timer);
}

}  // namespace semta::dsp
