#include "dsp/device_chain.hpp"
#include "dsp/device_chain_batch.hpp"

#include "chain_abi.h"
#include "cl/cl_error.hpp"
#include "core/errors.hpp"
#include "dsp/buffer_names.hpp"

namespace semta::dsp {
namespace {

std::vector<std::complex<double>> crop_rows(const std::vector<std::complex<double>>& data, std::size_t rows,
                                            std::size_t stride, std::size_t offset, std::size_t keep) {
  std::vector<std::complex<double>> out(rows * keep);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t i = 0; i < keep; ++i) out[r * keep + i] = data[r * stride + offset + i];
  return out;
}

bool saves(const DeviceChain::SlotCpi& c) { return c.tap && c.tap->cpi_cubes && c.cpi == 0; }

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
  f.type = c.processing.cfar_type;
  f.os_rank = c.processing.cfar_os_rank;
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

bool DeviceChain::batches(const ChainConfig& c) { return !c.fixed_point && !c.recorded && !c.element_cube; }

BufferList DeviceChain::buffers(const ChainConfig& c) {
  const auto& r = c.radar;
  BufferList b;
  if (!c.recorded) {
    append(b, EchoSynthesizer::buffers(r, c.tables, c.scatterers, c.precision));
    append(b, Beamformer::buffers(r, c.per_element, c.element_cube, c.precision));
  }
  append(b, RangeDopplerProcessor::buffers(r, c.precision, c.processing.mti_order));
  if (!c.cfar) append(b, ThresholdDetector::buffers());
  else if (!c.fixed_point) append(b, CfarDetector::buffers(cfar_config(c), c.precision));
  if (c.fixed_point)  // the integer chain's own buffers replace the float CFAR's
    for (const auto& f : FixedPointProcessor::buffers(*c.fixed_point, c.precision, c.cfar))
      b.push_back({f.name, f.stage, f.shape, f.bytes});
  append(b, DetectionCompactor::buffers(r.samples_per_pri, r.n_p, c.precision));
  if (c.sparse_difference) append(b, SparseMonopulse::buffers(r, c.precision));
  append(b, ChainSlot::buffers(c));
  return b;
}

DeviceChain::DeviceChain(cl::ClContext& ctx, const ChainConfig& c, int slots)
    : ctx_(ctx),
      config_(c),
      range_doppler_(ctx, cube_radar(c), c.processing, c.fft, c.precision, std::max(slots, 1),
                     slots > 1 ? batch_slab_bytes(ctx, c) : 0) {
  if (slots < 1) throw Error("a device chain needs at least one slot");
  if (slots > 1) {
    if (!batches(c)) throw Error("a batch of more than one slot asked for a fixed-point, recorded or element-cube chain");
    make_batch(slots);  // the batch's buffers, and the slots on their regions
  } else {
    slots_.push_back(std::make_unique<ChainSlot>(ctx, c, nullptr));
  }
  // With B > 1 the batch's stages bind the batch's buffers; their own are slot 0's regions, never bound.
  SlotRegions own;
  if (batch_) own = regions(0);
  SlotRegions* shared = batch_ ? &own : nullptr;
  if (!c.recorded) {
    // Per-element synthesis runs slot by slot into one signal buffer of its own.
    synth_.emplace(ctx, c.radar, c.tables, c.scatterers, c.precision, c.per_element ? nullptr : shared);
    beams_.emplace(ctx, c.radar, c.per_element, c.element_cube, c.precision);
  }
  if (c.fixed_point) fixed_ = std::make_unique<FixedPointProcessor>(ctx, *c.fixed_point, c.precision, c.cfar);
  if (c.cfar && !c.fixed_point) cfar_.emplace(ctx, cfar_config(c), c.precision, shared);
  else if (!c.cfar) threshold_.emplace(ctx, threshold_config(c), c.precision, shared);
  if (batch_) make_batch_tables();
}

DeviceChain::~DeviceChain() { (void)clFinish(ctx_.queue()); }

ChainSlot& DeviceChain::slot_at(int s) {
  if (s < 0 || static_cast<std::size_t>(s) >= slots_.size())
    throw Error("device chain: slot " + std::to_string(s) + " of " + std::to_string(slots_.size()));
  return *slots_[static_cast<std::size_t>(s)];
}

const ChainSlot& DeviceChain::slot_at(int s) const { return const_cast<DeviceChain*>(this)->slot_at(s); }

void DeviceChain::begin_frame(FrameIntegration integration, int slot) {
  if (integration == FrameIntegration::binary && !config_.binary)
    throw Error("a binary (M-of-N) frame was asked of a chain the plan built without it");
  if (integration == FrameIntegration::incoherent && !config_.incoherent)
    throw Error("an incoherent frame was asked of a chain the plan built without it");
  auto& s = slot_at(slot);
  s.integration = integration;
  s.cpis_done = 0;
}

void DeviceChain::check_sparse_slot(const ChainSlot& s) const {
  if (s.sparse && s.cpis_done >= config_.radar.cpi_per_frame)
    throw Error("more CPIs in a frame than cpi_per_frame: the sparse monopulse keeps one slot per CPI");
}

void DeviceChain::process_cpi(const sim::CpiEcho& echo, const sim::EchoTable& table, const BeamSet& beams,
                              const std::vector<std::complex<double>>& noise_basis, const NoiseCounter& noise, int cpi,
                              FrameTap* tap) {
  const SlotCpi one{0, &echo, &table, &beams, noise, cpi, tap, &noise_basis};
  process_cpis({&one, 1});
}

void DeviceChain::form_beams(const sim::CpiEcho& echo, const sim::EchoTable& table, const BeamSet& beams,
                             const std::vector<std::complex<double>>& noise_basis, const NoiseCounter& noise, int cpi,
                             FrameTap* tap) {
  const SlotCpi one{0, &echo, &table, &beams, noise, cpi, tap, &noise_basis};
  form_beams_of({&one, 1});
}

void DeviceChain::process_beams(int cpi, FrameTap* tap) {
  SlotCpi one;
  one.cpi = cpi;
  one.tap = tap;
  process_beams_of({&one, 1});
}

void DeviceChain::process_cpis(std::span<const SlotCpi> cpis) {
  if (cpis.empty()) return;
  form_beams_of(cpis);
  process_beams_of(cpis);
}

// Synthesis and beamforming: one batched launch each for the slots of a
// factorised batch; else (one slot, or per-element synthesis) slot by slot,
// each a one-slot launch into the slot's cube.
void DeviceChain::form_beams_of(std::span<const SlotCpi> cpis) {
  if (!synth_) throw Error("echo synthesis asked of a chain built for recorded beams");
  for (const auto& c : cpis) check_sparse_slot(slot_at(c.slot));
  if (batch_ && !config_.per_element) {
    synthesize_batch(cpis);
    beamform_batch(cpis);
    return;
  }
  for (const auto& c : cpis) {
    ChainSlot& s = slot_at(c.slot);
    DifferenceDestination difference;
    if (s.sparse) difference = {&s.sparse->difference_beam(), s.sparse->difference_offset(s.cpis_done)};
    synth_->synthesize(*c.table, &s.timer);
    if (config_.per_element) beams_->form_elements(synth_->signal(), *c.beams, c.noise, s.cube, &s.timer, difference);
    else
      beams_->form_factorised(synth_->signal(), c.echo->channel_gains, *c.beams, c.noise, s.cube, &s.timer,
                              difference);
    if (saves(c)) save_beams(c, s);
  }
}

// What a saved frame keeps of the beams: the element cube and the sum channel.
void DeviceChain::save_beams(const SlotCpi& c, ChainSlot& s) {
  const auto& r = config_.radar;
  auto q = ctx_.queue();
  if (config_.element_cube) {
    static const std::vector<std::complex<double>> no_basis;
    beams_->materialise_elements(synth_->signal(), config_.per_element ? std::span<const std::complex<double>>()
                                                                       : std::span(c.echo->element_gains),
                                 *c.beams, c.noise_basis ? *c.noise_basis : no_basis, c.noise, &s.timer);
    c.tap->element_cube = read_complex(q, beams_->element_cube(), config_.precision);
  }
  const std::size_t n_p = static_cast<std::size_t>(r.n_p), n_fft = static_cast<std::size_t>(r.n_fft);
  const std::size_t row = static_cast<std::size_t>(cube_radar(config_).channels) * n_fft;
  c.tap->rx_sum = crop_rows(read_complex(q, s.cube, config_.precision), n_p, row, 0,
                            static_cast<std::size_t>(r.samples_per_pri));
}

// Range compression, Doppler, power/cross and the CPI's detection: for one
// slot on its cube (with the taps a saved frame reads), for B > 1 once over
// the slots' cubes (device_chain_batch.cpp).
void DeviceChain::process_beams_of(std::span<const SlotCpi> cpis) {
  if (batch_) {
    for (const auto& c : cpis)
      if (saves(c)) throw Error("a saved frame's cubes asked of a batch of more than one slot");
    process_batch(cpis);
    return;
  }
  const SlotCpi& c = cpis.front();
  ChainSlot& s = slot_at(c.slot);
  const auto& r = config_.radar;
  const bool save = saves(c);
  if (fixed_) return fixed_point_cpi(s, c.cpi, save ? c.tap : nullptr);
  auto q = ctx_.queue();
  const std::size_t n_p = static_cast<std::size_t>(r.n_p), n_fft = static_cast<std::size_t>(r.n_fft);
  const std::size_t row = static_cast<std::size_t>(cube_radar(config_).channels) * n_fft;
  if (save) {
    range_doppler_.correlate_spectrum(s.cube, &s.timer);
    c.tap->correlation = crop_rows(read_complex(q, s.cube, config_.precision), n_p, row, 0, n_fft);
    range_doppler_.inverse_range(s.cube);
    c.tap->range_cube = crop_rows(read_complex(q, s.cube, config_.precision), n_p, row, 0,
                                  static_cast<std::size_t>(r.samples_per_pri));
  } else {
    range_doppler_.compress_range(s.cube, &s.timer);
  }
  if (range_doppler_.mti_order() > 0) range_doppler_.cancel_clutter(s.cube, &s.timer);
  range_doppler_.doppler(s.cube);
  const bool incoherent = s.integration == FrameIntegration::incoherent;
  range_doppler_.power_cross(s.cube, s.power_destination(), s.cross_destination(), s.status,
                             incoherent && s.cpis_done > 0, &s.timer, s.sparse ? &s.sparse->sum_spectra() : nullptr,
                             static_cast<cl_uint>(static_cast<std::size_t>(s.cpis_done) * r.cells()));
  if (save) c.tap->rd_power = read_reals(q, s.power_destination(), config_.precision);
  if (!incoherent) detect(s, s.power, c.cpi, r.cpi_per_frame, false);
  ++s.cpis_done;
}

void DeviceChain::detect(ChainSlot& s, cl::DeviceBuffer& power, int cpi, int cpis, bool integrated) {
  if (fixed_) return fixed_point_detect(s, power, cpi, cpis, integrated);
  const auto mark = mark_params_for(config_.radar, cpi, cpis, config_.migration_compensation);
  if (cfar_) {
    const cl::DeviceBuffer& prefix = s.cfar_prefix ? s.cfar_prefix : cfar_->row_sums();
    const cl::DeviceBuffer& noise = s.cfar_noise ? s.cfar_noise : cfar_->noise_estimate();
    cfar_->detect({{&power, 0}, {&prefix, 0}, {&noise, 0}, {&s.mask, 0}, {&s.status, 0}}, mark, integrated, &s.timer);
  } else {
    const cl::DeviceBuffer& hist = s.histogram ? s.histogram : threshold_->histogram();
    threshold_->detect({{&power, 0}, {&hist, 0}, {&s.mask, 0}, {&s.status, 0}}, mark,
                       integrated ? config_.radar.cpi_per_frame : 1, &s.timer);
  }
}

std::vector<DetectedCell> DeviceChain::end_frame(FrameTap* tap, int slot) {
  ChainSlot& s = slot_at(slot);
  const bool incoherent = s.integration == FrameIntegration::incoherent;
  if (incoherent) detect(s, s.inc_power, 0, 1, s.cpis_done > 1);
  if (fixed_) {  // the estimator reads float power and cross: dequantise the frame's integer cubes
    fixed_->dequantise(incoherent ? s.inc_power : s.power, s.cross_destination(), &s.timer);
    const auto sat = fixed_->take_saturations();
    for (int i = 0; i < kFxpStages; ++i) saturations_[i] += sat[i];
  }
  if (tap && tap->cpi_cubes) {
    tap->hit_mask = s.mask.read_all<std::uint32_t>(ctx_.queue());
    if (incoherent) {
      tap->incoherent_power = read_reals(ctx_.queue(), s.inc_power, config_.precision);
      for (auto& v : tap->incoherent_power) v /= std::max(s.cpis_done, 1);
    }
  }
  CompactionInput in;
  in.power = incoherent ? &s.inc_power : &s.power;
  in.cross = s.cross_destination();
  if (fixed_ && config_.cfar) in.noise = &fixed_->noise_estimate();
  else if (cfar_) in.noise = s.cfar_noise ? &s.cfar_noise : &cfar_->noise_estimate();
  else in.scalar_noise = s.histogram ? &s.histogram : &threshold_->histogram();
  in.min_hits = incoherent ? 1 : config_.processing.det_m;
  in.scale = incoherent ? 1.0 / std::max(s.cpis_done, 1) : 1.0;
  auto cells = s.compactor.compact(s.mask, in, &s.timer);
  // Binary frames report the last CPI's power and cross, incoherent frames the sums over the frame.
  if (s.sparse && !cells.empty() && s.cpis_done > 0) {
    if (incoherent) s.sparse->cross_at(cells, 0, s.cpis_done, in.scale, &s.timer);
    else s.sparse->cross_at(cells, s.cpis_done - 1, 1, 1.0, &s.timer);
  }
  std::uint32_t status = 0;
  s.status.read_bytes(ctx_.queue(), &status, sizeof status, 0);
  if (status != 0) {
    s.status.fill_zero(ctx_.queue());
    throw NumericalError(std::string("non-finite value (NaN or inf) in the ") +
                         ((status & SEMTA_STATUS_NONFINITE_POWER) ? "range-Doppler power cube" : "detector's noise estimate") +
                         " of this frame: the cube is corrupt");
  }
  s.timer.resolve();
  // The readback drained the in-order queue: the batch's launches of this
  // frame step are complete, so their shares reach the slots' timers now,
  // before a finished trial reads its slot's timer and the slot takes the next.
  resolve_batch_timer();
  return cells;
}

}  // namespace semta::dsp
