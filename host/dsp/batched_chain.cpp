#include "dsp/batched_chain.hpp"

#include <algorithm>
#include <string>

#include "core/errors.hpp"
#include "dsp/buffer_names.hpp"

namespace semta::dsp {
namespace {

std::size_t cube_bytes(const ChainConfig& c) {
  const auto r = DeviceChain::cube_radar(c);
  return static_cast<std::size_t>(r.n_p) * static_cast<std::size_t>(r.channels) * static_cast<std::size_t>(r.n_fft) *
         complex_bytes(c.precision);
}

// Sub-buffer offsets must be multiples of the device's base address
// alignment; 64 bytes at least, so FFTW sees every slab as aligned as a cube
// of its own.
std::size_t region_alignment(cl::ClContext& ctx) {
  return std::max<std::size_t>(cl::DeviceBuffer::region_alignment(ctx), 64);
}

std::size_t round_up(std::size_t n, std::size_t align) { return (n + align - 1) / align * align; }

bool cross_cubes(const ChainConfig& c) { return c.radar.channels > 1 && !c.sparse_difference; }

std::size_t listed_bytes(const BufferList& list, const char* name) {
  for (const auto& b : list)
    if (b.name == name) return b.bytes;
  throw Error(std::string("batched chain: no \"") + name + "\" in the stage's buffer list");
}

}  // namespace

bool BatchedChain::supports(const ChainConfig& c) { return !c.fixed_point && !c.recorded && !c.element_cube; }

BatchedChain::SlotArray BatchedChain::slot_array(std::size_t bytes_per_slot, const std::string& label) const {
  SlotArray a;
  a.stride = round_up(bytes_per_slot, align_);
  a.all = cl::DeviceBuffer(ctx_, a.stride * static_cast<std::size_t>(slot_count_),
                           label + " (batch of " + std::to_string(slot_count_) + ")");
  return a;
}

BatchedChain::BatchedChain(cl::ClContext& ctx, const ChainConfig& c, int slots)
    : ctx_(ctx),
      config_(c),
      slot_count_(std::max(slots, 1)),
      align_(region_alignment(ctx)),
      slab_bytes_(round_up(cube_bytes(c), align_)),
      cube_(ctx, slab_bytes_ * static_cast<std::size_t>(slot_count_),
            std::string(buffer_names::kChannelCube) + " (batch of " + std::to_string(slots) + ")"),
      range_doppler_(ctx, DeviceChain::cube_radar(c), c.processing, c.fft, c.precision, slot_count_, slab_bytes_),
      power_table_(ctx, static_cast<std::size_t>(slot_count_) * sizeof(slot_entry), "power/cross slot table"),
      detect_table_(ctx, static_cast<std::size_t>(slot_count_) * sizeof(slot_entry), "detection slot table"),
      echo_table_(ctx, static_cast<std::size_t>(slot_count_) * sizeof(slot_entry), "echo synthesis slot table"),
      beam_table_(ctx, static_cast<std::size_t>(slot_count_) * sizeof(beam_slot), "beamforming slot table"),
      beam_params_(ctx,
                   static_cast<std::size_t>(slot_count_) *
                       (static_cast<std::size_t>(c.radar.n_p) * c.radar.channels + 1) * complex_bytes(c.precision),
                   "beamforming gains (batch)") {
  if (slots < 1) throw Error("a batched chain needs at least one slot");
  if (!supports(c)) throw Error("batched chain asked for a fixed-point, recorded or element-cube chain");
  using namespace buffer_names;
  cube_.fill_zero(ctx.queue());  // slots without a CPI are transformed too: keep them finite
  plane_bytes_ = c.radar.cells() * real_bytes(c.precision);
  const std::size_t plane = round_up(plane_bytes_, align_);
  binary_plane_ = 0;
  incoherent_plane_ = c.binary ? plane : 0;
  const std::size_t planes = (c.binary ? 1 : 0) + (c.incoherent ? 1 : 0);
  power_ = slot_array(planes * plane, kPowerCube);
  if (cross_cubes(c)) cross_ = slot_array(planes * plane, kCrossCube);
  status_ = slot_array(sizeof(cl_uint), kChainStatus);
  if (c.sparse_difference) {
    const auto& r = c.radar;
    sum_spectra_ = slot_array(static_cast<std::size_t>(r.cpi_per_frame) * r.cells() * complex_bytes(c.precision),
                              kSumSpectra);
  }
  const std::size_t cells = c.radar.cells();
  mask_ = slot_array(cells * sizeof(std::uint32_t), kHitMask);
  if (c.cfar) {
    for (const auto& b : CfarDetector::buffers(DeviceChain::cfar_config(c), c.precision)) {
      if (b.name == kCfarRowSums) cfar_prefix_ = slot_array(b.bytes, kCfarRowSums);
      if (b.name == kNoiseEstimate) cfar_noise_ = slot_array(b.bytes, kNoiseEstimate);
    }
  } else {
    histogram_ = slot_array(ThresholdDetector::buffers().front().bytes, kNoiseHistogram);
  }
  if (!c.per_element) {
    signal_ = slot_array(listed_bytes(EchoSynthesizer::buffers(c.radar, c.tables, c.scatterers, c.precision), kSignal),
                         kSignal);
    if (c.sparse_difference)
      difference_ = slot_array(listed_bytes(SparseMonopulse::buffers(c.radar, c.precision), kDifferenceBeam),
                               kDifferenceBeam);
    beams_.emplace(ctx, c.radar, false, false, c.precision);
  }
  for (int s = 0; s < slots; ++s) slots_.push_back(std::make_unique<DeviceChain>(ctx, c, regions(c, s)));
  auto own = regions(c, 0);
  if (beams_) {
    // The batch's synthesiser binds the batch's signal; its own is slot 0's region again, never bound.
    synth_.emplace(ctx, c.radar, c.tables, c.scatterers, c.precision, &own);
    table_stride_ = round_up(synth_->packed_bytes(), align_);
    // Two copies: the tables are the batch's largest upload (B packed tables).
    echo_tables_.emplace(ctx, table_stride_ * static_cast<std::size_t>(slot_count_), "scatterer tables (batch)", 2);
  }
  if (c.cfar) cfar_.emplace(ctx, DeviceChain::cfar_config(c), c.precision, &own);
  else threshold_.emplace(ctx, DeviceChain::threshold_config(c), c.precision, &own);
}

SlotRegions BatchedChain::regions(const ChainConfig& c, int s) {
  using namespace buffer_names;
  const std::size_t slot = static_cast<std::size_t>(s);
  const std::string of = " slot " + std::to_string(s);
  auto region = [&](const SlotArray& a, std::size_t offset, std::size_t bytes, const char* name) {
    return cl::DeviceBuffer::region(a.all, slot * a.stride + offset, bytes, name + of);
  };
  SlotRegions r;
  r.cube = cl::DeviceBuffer::region(cube_, slot * slab_bytes_, cube_bytes(c), kChannelCube + of);
  if (c.binary) r.power = region(power_, binary_plane_, plane_bytes_, kPowerCube);
  if (c.incoherent) r.inc_power = region(power_, incoherent_plane_, plane_bytes_, kIncoherentPower);
  if (cross_.all) {
    if (c.binary) r.cross = region(cross_, binary_plane_, plane_bytes_, kCrossCube);
    if (c.incoherent) r.inc_cross = region(cross_, incoherent_plane_, plane_bytes_, kIncoherentCross);
  }
  r.status = region(status_, 0, sizeof(cl_uint), kChainStatus);
  r.mask = region(mask_, 0, c.radar.cells() * sizeof(std::uint32_t), kHitMask);
  for (const auto& b : CfarDetector::buffers(DeviceChain::cfar_config(c), c.precision)) {
    if (cfar_prefix_.all && b.name == kCfarRowSums) r.cfar_prefix = region(cfar_prefix_, 0, b.bytes, kCfarRowSums);
    if (cfar_noise_.all && b.name == kNoiseEstimate) r.cfar_noise = region(cfar_noise_, 0, b.bytes, kNoiseEstimate);
  }
  if (signal_.all)
    r.signal = region(signal_, 0, listed_bytes(EchoSynthesizer::buffers(c.radar, c.tables, c.scatterers, c.precision), kSignal),
                      kSignal);
  if (difference_.all)
    r.difference_beam =
        region(difference_, 0, listed_bytes(SparseMonopulse::buffers(c.radar, c.precision), kDifferenceBeam),
               kDifferenceBeam);
  if (histogram_.all)
    r.histogram = region(histogram_, 0, ThresholdDetector::buffers().front().bytes, kNoiseHistogram);
  if (sum_spectra_.all)
    r.sum_spectra = region(sum_spectra_, 0,
                           static_cast<std::size_t>(c.radar.cpi_per_frame) * c.radar.cells() * complex_bytes(c.precision),
                           kSumSpectra);
  return r;
}

void BatchedChain::process_cpis(std::span<const SlotCpi> cpis) {
  if (cpis.empty()) return;
  int used = 0;
  for (const auto& c : cpis) {
    used = std::max(used, c.slot + 1);
    if (!beams_) slot(c.slot).form_beams(*c.echo, *c.table, *c.beams, {}, c.noise, c.cpi);
  }
  // The launches below work for every listed slot: each slot's trial is
  // charged an equal share of their device time (DeviceTimer::share_with).
  std::vector<cl::DeviceTimer*> owners;
  for (const auto& c : cpis) owners.push_back(&slot(c.slot).timer());
  timer_.share_with(owners);
  if (beams_) {
    synthesize(cpis);
    form_beams(cpis);
  }
  range_doppler_.use_slabs(used);
  range_doppler_.compress_range(cube_, &timer_);
  range_doppler_.doppler(cube_);
  power_cross(cpis);
  detect(cpis);  // shares among the slots it detects
  timer_.share_with({});
  for (const auto& c : cpis) slot(c.slot).count_cpi();
}

std::vector<DetectedCell> BatchedChain::end_frame(int s) {
  auto cells = slot(s).end_frame();
  // Its readback drained the in-order queue: the batch's launches of this
  // frame step are complete, so their shares reach the slots' timers now,
  // before a finished trial reads its slot's timer and the slot takes the next.
  timer_.resolve();
  return cells;
}

// What DeviceChain::form_beams's echo synthesis launches per slot, for all
// at once: each slot's table packed as the slot's synthesiser packs it, at
// its slot's place in one upload (slots 0 .. highest listed; the places of
// slots without a CPI are not read).
void BatchedChain::synthesize(std::span<const SlotCpi> cpis) {
  std::vector<slot_entry> entries;
  int used = 0;
  unsigned char* host = echo_tables_->next_host();
  for (const auto& c : cpis) {
    if (slot(c.slot).cpis_done() >= config_.radar.cpi_per_frame && config_.sparse_difference)
      throw Error("more CPIs in a frame than cpi_per_frame: the sparse monopulse keeps one slot per CPI");
    synth_->pack_into(*c.table, host + static_cast<std::size_t>(c.slot) * table_stride_);
    slot_entry e;
    e.slot = static_cast<cl_uint>(c.slot);
    entries.push_back(e);
    used = std::max(used, c.slot + 1);
  }
  const auto& tables = echo_tables_->upload_next(static_cast<std::size_t>(used) * table_stride_);
  synth_->synthesize_slots({&tables, table_stride_}, signal_.strided(), echo_table_.upload(entries), entries.size(),
                           &timer_);
}

// What DeviceChain::form_beams launches after the synthesis on the
// factorised path, for all slots at once: each slot's gains and norms (the
// values form_factorised would pass it) and Philox counter, in the order of
// the slot table; the sparse path's difference beam goes to the CPI's place
// (the same CPI of the frame in every slot).
void BatchedChain::form_beams(std::span<const SlotCpi> cpis) {
  std::vector<beam_slot> entries;
  params_host_.clear();
  int cpis_done = -1;
  for (const auto& c : cpis) {
    const int done = slot(c.slot).cpis_done();
    if (cpis_done >= 0 && done != cpis_done) throw Error("batched beamforming of slots at different CPIs of their frames");
    cpis_done = done;
    beam_slot b;
    b.slot = static_cast<cl_uint>(c.slot);
    b.epoch = c.noise.epoch;
    b.unit = c.noise.unit;
    b.seed = c.noise.key.seed;
    b.trial = c.noise.key.trial;
    entries.push_back(b);
    beams_->pack_factorised(c.echo->channel_gains, *c.beams, params_host_);
  }
  BeamformSlots b;
  b.signal = signal_.strided();
  b.cube = {&cube_, slab_bytes_};
  b.difference_beam = difference_.strided();
  if (difference_.all)
    b.difference_offset = static_cast<cl_uint>(static_cast<std::size_t>(cpis_done) * config_.radar.n_p *
                                               static_cast<std::size_t>(config_.radar.samples_padded));
  const auto& params = beam_params_.upload(params_host_);
  beams_->form_factorised_slots(b, params, beam_table_.upload(entries), entries.size(), &timer_);
}

// What DeviceChain::detect_cpi launches per slot in a binary frame, for all
// such slots at once: the CPI's power plane into the slot's hit mask with
// the CPI's bit (the same CPI of the same frame shape for every slot, so one
// mark_params and one alpha table serve all).
void BatchedChain::detect(std::span<const SlotCpi> cpis) {
  std::vector<slot_entry> entries;
  int cpi = -1;
  for (const auto& c : cpis) {
    if (slot(c.slot).integration() != FrameIntegration::binary) continue;
    if (cpi >= 0 && c.cpi != cpi) throw Error("batched detection of CPIs " + std::to_string(cpi) + " and " +
                                              std::to_string(c.cpi) + " in one submission");
    cpi = c.cpi;
    slot_entry e;
    e.slot = static_cast<cl_uint>(c.slot);
    entries.push_back(e);
  }
  if (entries.empty()) return;
  std::vector<cl::DeviceTimer*> owners;
  for (const auto& e : entries) owners.push_back(&slot(static_cast<int>(e.slot)).timer());
  timer_.share_with(std::move(owners));
  const auto mark = mark_params_for(config_.radar, cpi, config_.radar.cpi_per_frame, config_.migration_compensation);
  const auto& table = detect_table_.upload(entries);
  // binary_plane_ is 0: the binary power cube is a slot's power region from its start.
  if (cfar_)
    cfar_->detect_slots({power_.strided(), cfar_prefix_.strided(), cfar_noise_.strided(), mask_.strided(),
                         status_.strided()},
                        table, entries.size(), mark, false, &timer_);
  else
    threshold_->detect_slots({power_.strided(), histogram_.strided(), mask_.strided(), status_.strided()}, table,
                             entries.size(), mark, 1, &timer_);
}

// What DeviceChain::finish_cpi launches for one slot, for all at once: the
// slot's integration picks its plane, the frame's first CPI writes and the
// later ones of an incoherent frame add, and the sparse path keeps the CPI's
// sum beam at its place in the frame.
void BatchedChain::power_cross(std::span<const SlotCpi> cpis) {
  std::vector<slot_entry> entries;
  entries.reserve(cpis.size());
  for (const auto& c : cpis) {
    const DeviceChain& chain = slot(c.slot);
    const bool incoherent = chain.integration() == FrameIntegration::incoherent;
    slot_entry e;
    e.slot = static_cast<cl_uint>(c.slot);
    e.flags = (incoherent ? SEMTA_SLOT_INCOHERENT : 0u) |
              (incoherent && chain.cpis_done() > 0 ? SEMTA_SLOT_ACCUMULATE : 0u);
    if (sum_spectra_.all) {
      if (chain.cpis_done() >= chain.config().radar.cpi_per_frame)
        throw Error("more CPIs in a frame than cpi_per_frame: the sparse monopulse keeps one slot per CPI");
      e.offset = static_cast<cl_uint>(static_cast<std::size_t>(chain.cpis_done()) * chain.config().radar.cells());
    }
    entries.push_back(e);
  }
  PowerCrossSlots b;
  b.cube = {&cube_, slab_bytes_};
  b.power = power_.strided();
  b.cross = cross_.strided();
  b.status = status_.strided();
  b.sum_spectra = sum_spectra_.strided();
  b.binary_plane = binary_plane_;
  b.incoherent_plane = incoherent_plane_;
  range_doppler_.power_cross_slots(b, power_table_.upload(entries), entries.size(), &timer_);
}

}  // namespace semta::dsp
