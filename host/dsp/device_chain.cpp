#include "dsp/device_chain.hpp"

#include "chain_abi.h"
#include "cl/cl_error.hpp"
#include "core/errors.hpp"
#include "dsp/buffer_names.hpp"

#include <cstring>

namespace semta::dsp {
namespace {

std::vector<std::complex<double>> crop_rows(const std::vector<std::complex<double>>& data, std::size_t rows,
                                            std::size_t stride, std::size_t offset, std::size_t keep) {
  std::vector<std::complex<double>> out(rows * keep);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t i = 0; i < keep; ++i) out[r * keep + i] = data[r * stride + offset + i];
  return out;
}

// The chain's own buffers: the channel cube between the stages, the power
// and cross cubes of the integrations the plan asked for, hit mask, status.
BufferList own_buffers(const ChainConfig& c) {
  using namespace buffer_names;
  const auto r = DeviceChain::cube_radar(c);
  const auto n_p = static_cast<std::size_t>(r.n_p), n_s = static_cast<std::size_t>(r.samples_per_pri),
             channels = static_cast<std::size_t>(r.channels), n_fft = static_cast<std::size_t>(r.n_fft);
  const std::size_t cells = r.cells(), rb = real_bytes(c.precision);
  BufferList b;
  b.push_back({kChannelCube, "range processing", shape_of({channels, n_p, n_fft}, "complex"),
               n_p * channels * n_fft * complex_bytes(c.precision)});
  if (c.binary) {  // incoherent frames write straight into the incoherent sums
    b.push_back({kPowerCube, "doppler processing", shape_of({n_p, n_s}, "real"), cells * rb});
    if (r.channels > 1) b.push_back({kCrossCube, "monopulse", shape_of({n_p, n_s}, "real"), cells * rb});
  }
  if (c.incoherent) {
    b.push_back({kIncoherentPower, "incoherent integration", shape_of({n_p, n_s}, "real"), cells * rb});
    if (r.channels > 1)
      b.push_back({kIncoherentCross, "incoherent integration", shape_of({n_p, n_s}, "real"), cells * rb});
  }
  b.push_back({kHitMask, "detection", shape_of({n_p, n_s}, "uint"), cells * sizeof(std::uint32_t)});
  b.push_back({kChainStatus, "detection", "1 uint", sizeof(std::uint32_t)});
  return b;
}

}  // namespace

CfarConfig DeviceChain::cfar_config(const ChainConfig& c) {
  CfarConfig f;
  f.window = c.processing.cfar_window;
  f.pfa = c.processing.pfa;
  f.n_s = c.radar.samples_per_pri;
  f.n_p = c.radar.n_p;
  f.gate_first = c.radar.range_gate_first;
  f.gate_last = c.radar.range_gate_last;
  f.integrated_cpis = c.radar.cpi_per_frame;
  return f;
}

ThresholdConfig DeviceChain::threshold_config(const ChainConfig& c) {
  const auto& r = c.radar;
  return {c.processing.threshold_db, r.samples_per_pri, r.n_p, r.range_gate_first, r.range_gate_last};
}

sim::RadarParameters DeviceChain::cube_radar(const ChainConfig& c) {
  auto r = c.radar;
  if (c.sparse_difference) r.channels = 1;
  return r;
}

BufferList DeviceChain::buffers(const ChainConfig& c) {
  const auto& r = c.radar;
  BufferList b;
  if (!c.recorded) {
    append(b, EchoSynthesizer::buffers(r, c.tables, c.scatterers, c.precision));
    append(b, Beamformer::buffers(r, c.per_element, c.element_cube, c.precision));
  }
  append(b, RangeDopplerProcessor::buffers(r, c.precision));
  if (!c.cfar) append(b, ThresholdDetector::buffers());
  else if (!c.fixed_point) append(b, CfarDetector::buffers(cfar_config(c), c.precision));
  if (c.fixed_point)  // the integer chain's own buffers replace the float CFAR's
    for (const auto& f : FixedPointProcessor::buffers(*c.fixed_point, c.precision, c.cfar))
      b.push_back({f.name, f.stage, f.shape, f.bytes});
  append(b, DetectionCompactor::buffers(r.samples_per_pri, r.n_p, c.precision));
  if (c.sparse_difference) append(b, SparseMonopulse::buffers(r, c.precision));
  append(b, own_buffers(c));
  return b;
}

DeviceChain::DeviceChain(cl::ClContext& ctx, const ChainConfig& c) : DeviceChain(ctx, c, nullptr) {}

DeviceChain::DeviceChain(cl::ClContext& ctx, const ChainConfig& c, SlotRegions regions)
    : DeviceChain(ctx, c, &regions) {}

DeviceChain::DeviceChain(cl::ClContext& ctx, const ChainConfig& c, SlotRegions* slot)
    : ctx_(ctx),
      config_(c),
      range_doppler_(ctx, cube_radar(c), c.processing, c.fft, c.precision, slot ? 0 : 1),
      compactor_(ctx, c.radar.samples_per_pri, c.radar.n_p, c.radar.range_gate_first, c.radar.range_gate_last,
                 c.precision) {
  using namespace buffer_names;
  const auto& r = c.radar;
  if (!c.recorded) {
    synth_.emplace(ctx, c.radar, c.tables, c.scatterers, c.precision, slot);
    beams_.emplace(ctx, c.radar, c.per_element, c.element_cube, c.precision);
  }
  if (c.fixed_point) fixed_ = std::make_unique<FixedPointProcessor>(ctx, *c.fixed_point, c.precision, c.cfar);
  if (c.sparse_difference) {
    if (c.fixed_point || r.channels < 2) throw Error("sparse difference beam asked of a chain without a float difference channel");
    sparse_.emplace(ctx, r, c.processing, c.precision, slot);
  }
  if (c.cfar && !c.fixed_point) cfar_.emplace(ctx, cfar_config(c), c.precision, slot);
  else if (!c.cfar) threshold_.emplace(ctx, threshold_config(c), c.precision, slot);
  const auto specs = own_buffers(c);
  SlotRegions none;
  SlotRegions& given = slot ? *slot : none;
  if (slot && (c.fixed_point || c.recorded)) throw Error("a batch slot is a float chain that synthesises its echoes");
  if (slot && !given.cube) throw Error("a batch slot's channel cube is the batch's: none was given");
  channel_cube_ = region_or_allocate(given.cube, ctx, specs, kChannelCube);
  const bool cross_cubes = r.channels > 1 && !c.sparse_difference;
  if (c.binary) {
    power_ = region_or_allocate(given.power, ctx, specs, kPowerCube);
    if (cross_cubes) cross_ = region_or_allocate(given.cross, ctx, specs, kCrossCube);
  }
  if (c.incoherent) {
    inc_power_ = region_or_allocate(given.inc_power, ctx, specs, kIncoherentPower);
    if (cross_cubes) inc_cross_ = region_or_allocate(given.inc_cross, ctx, specs, kIncoherentCross);
  }
  mask_ = region_or_allocate(given.mask, ctx, specs, kHitMask);
  mask_.fill_zero(ctx.queue());
  status_ = region_or_allocate(given.status, ctx, specs, kChainStatus);
  status_.fill_zero(ctx.queue());
}

DeviceChain::~DeviceChain() { (void)clFinish(ctx_.queue()); }

void DeviceChain::begin_frame(FrameIntegration integration) {
  if (integration == FrameIntegration::binary && !config_.binary)
    throw Error("a binary (M-of-N) frame was asked of a chain the plan built without it");
  if (integration == FrameIntegration::incoherent && !config_.incoherent)
    throw Error("an incoherent frame was asked of a chain the plan built without it");
  integration_ = integration;
  cpis_done_ = 0;
}

cl::DeviceBuffer& DeviceChain::power_destination() {
  return integration_ == FrameIntegration::binary ? power_ : inc_power_;
}

cl::DeviceBuffer* DeviceChain::cross_destination() {
  if (config_.radar.channels < 2 || sparse_) return nullptr;
  return integration_ == FrameIntegration::binary ? &cross_ : &inc_cross_;
}

void DeviceChain::detect(cl::DeviceBuffer& power, int cpi, int cpis, bool integrated) {
  if (fixed_) return fixed_point_detect(power, cpi, cpis, integrated);
  const auto mark = mark_params_for(config_.radar, cpi, cpis, config_.migration_compensation);
  if (cfar_) cfar_->detect(power, mask_, status_, mark, integrated, &timer_);
  else threshold_->detect(power, mask_, status_, mark, integrated ? config_.radar.cpi_per_frame : 1, &timer_);
}

void DeviceChain::process_cpi(const sim::CpiEcho& echo, const sim::EchoTable& table, const BeamSet& beams,
                              const std::vector<std::complex<double>>& noise_basis, const NoiseCounter& noise, int cpi,
                              FrameTap* tap) {
  form_beams(echo, table, beams, noise_basis, noise, cpi, tap);
  process_beams(cpi, tap);
}

void DeviceChain::form_beams(const sim::CpiEcho& echo, const sim::EchoTable& table, const BeamSet& beams,
                             const std::vector<std::complex<double>>& noise_basis, const NoiseCounter& noise, int cpi,
                             FrameTap* tap) {
  if (!synth_) throw Error("echo synthesis asked of a chain built for recorded beams");
  const auto& r = config_.radar;
  const bool save = tap && tap->cpi_cubes && cpi == 0;
  auto q = ctx_.queue();
  check_sparse_slot();
  DifferenceDestination difference;
  if (sparse_) difference = {&sparse_->difference_beam(), sparse_->difference_offset(cpis_done_)};
  synth_->synthesize(table, &timer_);
  if (config_.per_element) beams_->form_elements(synth_->signal(), beams, noise, channel_cube_, &timer_, difference);
  else beams_->form_factorised(synth_->signal(), echo.channel_gains, beams, noise, channel_cube_, &timer_, difference);
  const std::size_t n_p = static_cast<std::size_t>(r.n_p), n_fft = static_cast<std::size_t>(r.n_fft);
  const std::size_t row = static_cast<std::size_t>(cube_radar(config_).channels) * n_fft;
  if (save) {
    if (config_.element_cube) {
      beams_->materialise_elements(synth_->signal(), config_.per_element ? std::span<const std::complex<double>>()
                                                                         : std::span(echo.element_gains),
                                   beams, noise_basis, noise, &timer_);
      tap->element_cube = read_complex(q, beams_->element_cube(), config_.precision);
    }
    tap->rx_sum = crop_rows(read_complex(q, channel_cube_, config_.precision), n_p, row, 0,
                            static_cast<std::size_t>(r.samples_per_pri));
  }
}

std::size_t DeviceChain::beam_bytes() const {
  const auto& r = config_.radar;
  return static_cast<std::size_t>(r.n_p) * static_cast<std::size_t>(r.channels) *
         static_cast<std::size_t>(r.samples_per_pri) * complex_bytes(config_.precision);
}

void DeviceChain::check_sparse_slot() const {
  if (sparse_ && cpis_done_ >= config_.radar.cpi_per_frame)
    throw Error("more CPIs in a frame than cpi_per_frame: the sparse monopulse keeps one slot per CPI");
}

// The beams of the current CPI, [pulse][channel][n_s]. The sum beam (and the
// difference beam of the full path) sit in channel_cube_ with rows padded to
// n_fft; the sparse path keeps the difference beam in the sparse monopulse's
// per-CPI slot, rows padded to samples_padded (dsp/sparse_monopulse.hpp).
std::vector<unsigned char> DeviceChain::read_beams() const {
  const auto& r = config_.radar;
  const std::size_t cb = complex_bytes(config_.precision), n_s = static_cast<std::size_t>(r.samples_per_pri) * cb,
                    n_fft = static_cast<std::size_t>(r.n_fft) * cb, n_p = static_cast<std::size_t>(r.n_p),
                    channels = static_cast<std::size_t>(r.channels);
  const std::size_t cube_channels = static_cast<std::size_t>(cube_radar(config_).channels);
  std::vector<unsigned char> padded(n_p * cube_channels * n_fft), out(n_p * channels * n_s);
  channel_cube_.read_bytes(ctx_.queue(), padded.data(), padded.size(), 0);
  for (std::size_t p = 0; p < n_p; ++p)
    for (std::size_t ch = 0; ch < cube_channels; ++ch)
      std::memcpy(out.data() + (p * channels + ch) * n_s, padded.data() + (p * cube_channels + ch) * n_fft, n_s);
  if (sparse_) {
    const std::size_t pad = static_cast<std::size_t>(r.samples_padded) * cb;
    std::vector<unsigned char> diff(n_p * pad);
    sparse_->difference_beam().read_bytes(ctx_.queue(), diff.data(), diff.size(),
                                          static_cast<std::size_t>(sparse_->difference_offset(cpis_done_)) * cb);
    for (std::size_t p = 0; p < n_p; ++p) std::memcpy(out.data() + (p * channels + 1) * n_s, diff.data() + p * pad, n_s);
  }
  return out;
}

void DeviceChain::upload_beams(std::span<const unsigned char> beams) {
  const auto& r = config_.radar;
  if (beams.size() != beam_bytes())
    throw Error("upload_beams: " + std::to_string(beams.size()) + " bytes for a CPI of " + std::to_string(beam_bytes()));
  check_sparse_slot();
  const std::size_t cb = complex_bytes(config_.precision), n_s = static_cast<std::size_t>(r.samples_per_pri) * cb,
                    n_fft = static_cast<std::size_t>(r.n_fft) * cb, n_p = static_cast<std::size_t>(r.n_p),
                    channels = static_cast<std::size_t>(r.channels);
  const std::size_t cube_channels = static_cast<std::size_t>(cube_radar(config_).channels);
  auto& slot = staging_[static_cast<std::size_t>(staging_next_)];
  staging_next_ ^= 1;
  // The writes from this copy two CPIs ago must be done before it is refilled.
  for (const auto* done : {&slot.written, &slot.difference_written})
    if (*done) {
      const cl_event e = done->get();
      cl::check(clWaitForEvents(1, &e), "clWaitForEvents");
    }
  if (slot.host.empty()) slot.host.assign(n_p * cube_channels * n_fft, 0);  // the padding stays +0.0, as beamform.cl leaves it
  for (std::size_t p = 0; p < n_p; ++p)
    for (std::size_t ch = 0; ch < cube_channels; ++ch)
      std::memcpy(slot.host.data() + (p * cube_channels + ch) * n_fft, beams.data() + (p * channels + ch) * n_s, n_s);
  cl_event written = nullptr;
  cl::check(clEnqueueWriteBuffer(ctx_.queue(), channel_cube_.get(), CL_FALSE, 0, slot.host.size(), slot.host.data(), 0,
                                 nullptr, &written),
            "clEnqueueWriteBuffer");
  slot.written = cl::EventHandle(written);
  if (sparse_) {  // the sparse path's difference beam: its per-CPI slot, rows padded to samples_padded
    const std::size_t pad = static_cast<std::size_t>(r.samples_padded) * cb;
    if (slot.difference.empty()) slot.difference.assign(n_p * pad, 0);
    for (std::size_t p = 0; p < n_p; ++p)
      std::memcpy(slot.difference.data() + p * pad, beams.data() + (p * channels + 1) * n_s, n_s);
    cl_event diff_written = nullptr;
    cl::check(clEnqueueWriteBuffer(ctx_.queue(), sparse_->difference_beam().get(), CL_FALSE,
                                   static_cast<std::size_t>(sparse_->difference_offset(cpis_done_)) * cb,
                                   slot.difference.size(), slot.difference.data(), 0, nullptr, &diff_written),
              "clEnqueueWriteBuffer");
    slot.difference_written = cl::EventHandle(diff_written);
  }
  cl::check(clFlush(ctx_.queue()), "clFlush");
}

void DeviceChain::process_beams(int cpi, FrameTap* tap) {
  const auto& r = config_.radar;
  const bool save = tap && tap->cpi_cubes && cpi == 0;
  auto q = ctx_.queue();
  const std::size_t n_p = static_cast<std::size_t>(r.n_p), n_fft = static_cast<std::size_t>(r.n_fft);
  const std::size_t row = static_cast<std::size_t>(cube_radar(config_).channels) * n_fft;
  if (fixed_) return fixed_point_cpi(cpi, save ? tap : nullptr);
  if (save) {
    range_doppler_.correlate_spectrum(channel_cube_, &timer_);
    tap->correlation = crop_rows(read_complex(q, channel_cube_, config_.precision), n_p, row, 0, n_fft);
    range_doppler_.inverse_range(channel_cube_);
    tap->range_cube = crop_rows(read_complex(q, channel_cube_, config_.precision), n_p, row, 0,
                                static_cast<std::size_t>(r.samples_per_pri));
  } else {
    range_doppler_.compress_range(channel_cube_, &timer_);
  }
  range_doppler_.doppler(channel_cube_);
  finish_cpi(cpi, tap);
}

void DeviceChain::finish_cpi(int cpi, FrameTap* tap) {
  const auto& r = config_.radar;
  const bool save = tap && tap->cpi_cubes && cpi == 0;
  auto q = ctx_.queue();
  const bool incoherent = integration_ == FrameIntegration::incoherent;
  range_doppler_.power_cross(channel_cube_, power_destination(), cross_destination(), status_,
                             incoherent && cpis_done_ > 0, &timer_, sparse_ ? &sparse_->sum_spectra() : nullptr,
                             static_cast<cl_uint>(static_cast<std::size_t>(cpis_done_) * r.cells()));
  if (save) tap->rd_power = read_reals(q, power_destination(), config_.precision);
  detect_cpi(cpi);
}

void DeviceChain::detect_cpi(int cpi) {
  if (integration_ == FrameIntegration::binary) detect(power_, cpi, config_.radar.cpi_per_frame, false);
  ++cpis_done_;
}

std::vector<DetectedCell> DeviceChain::end_frame(FrameTap* tap) {
  const bool incoherent = integration_ == FrameIntegration::incoherent;
  if (incoherent) detect(inc_power_, 0, 1, cpis_done_ > 1);
  if (fixed_) {  // the estimator reads float power and cross: dequantise the frame's integer cubes
    fixed_->dequantise(incoherent ? inc_power_ : power_, cross_destination(), &timer_);
    const auto s = fixed_->take_saturations();
    for (int i = 0; i < kFxpStages; ++i) saturations_[i] += s[i];
  }
  if (tap && tap->cpi_cubes) {
    tap->hit_mask = mask_.read_all<std::uint32_t>(ctx_.queue());
    if (incoherent) {
      tap->incoherent_power = read_reals(ctx_.queue(), inc_power_, config_.precision);
      for (auto& v : tap->incoherent_power) v /= std::max(cpis_done_, 1);
    }
  }
  CompactionInput in;
  in.power = incoherent ? &inc_power_ : &power_;
  in.cross = cross_destination();
  if (fixed_ && config_.cfar) in.noise = &fixed_->noise_estimate();
  else if (cfar_) in.noise = &cfar_->noise_estimate();
  else in.scalar_noise = &threshold_->histogram();
  in.min_hits = incoherent ? 1 : config_.processing.det_m;
  in.scale = incoherent ? 1.0 / std::max(cpis_done_, 1) : 1.0;
  auto cells = compactor_.compact(mask_, in, &timer_);
  // Binary frames report the last CPI's power and cross, incoherent frames the sums over the frame.
  if (sparse_ && !cells.empty() && cpis_done_ > 0) {
    if (incoherent) sparse_->cross_at(cells, 0, cpis_done_, in.scale, &timer_);
    else sparse_->cross_at(cells, cpis_done_ - 1, 1, 1.0, &timer_);
  }
  std::uint32_t status = 0;
  status_.read_bytes(ctx_.queue(), &status, sizeof status, 0);
  if (status != 0) {
    status_.fill_zero(ctx_.queue());
    throw NumericalError(std::string("non-finite value (NaN or inf) in the ") +
                         ((status & SEMTA_STATUS_NONFINITE_POWER) ? "range-Doppler power cube" : "detector's noise estimate") +
                         " of this frame: the cube is corrupt");
  }
  timer_.resolve();
  return cells;
}

}  // namespace semta::dsp
