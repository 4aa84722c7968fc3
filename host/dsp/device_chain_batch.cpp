// DeviceChain with B > 1 slots (a batched campaign, engine/batch_run.cpp):
// each per-slot buffer the batched launches write is one device buffer with
// a region per slot (cube [slot][pulse][channel][n_fft], echo signal,
// difference beams, power and cross planes, status word, hit mask, CFAR row
// sums and noise estimate, threshold histogram, kept sum beams), strides
// padded to the device's base address alignment; a slot uses its regions as
// its own buffers (SlotRegions). Per CPI, for the slots that have one:
//
//   echo synthesis     one launch, the slots' packed tables in one upload (factorised path)
//   beamforming+noise  one launch, each slot's gains, beam norms and Philox counter
//                      in a small table (factorised path)
//   range FFT, filter multiply, inverse FFT, Doppler FFT
//                      one call each over slots 0..k-1, k one past the highest
//                      slot with a CPI (FftPlan::run_slabs; multiply grid z = slot)
//   power/cross        one launch; a slot_entry table says each slot's integration:
//                      binary frames write their power plane, incoherent ones add
//                      into their sums after the frame's first CPI
//   per-CPI detection  one launch per CFAR/threshold kernel over the slots in
//                      binary frames (the same CPI of the same shape: one
//                      mark_params, one alpha table)
#include <algorithm>
#include <string>

#include "core/errors.hpp"
#include "dsp/buffer_names.hpp"
#include "dsp/device_chain_batch.hpp"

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

std::size_t listed_bytes(const BufferList& list, const char* name) {
  for (const auto& b : list)
    if (b.name == name) return b.bytes;
  throw Error(std::string("batched chain: no \"") + name + "\" in the stage's buffer list");
}

}  // namespace


std::size_t DeviceChain::batch_slab_bytes(cl::ClContext& ctx, const ChainConfig& c) {
  return round_up(cube_bytes(c), region_alignment(ctx));
}

DeviceChain::SlotArray DeviceChain::slot_array(std::size_t bytes_per_slot, const std::string& label) const {
  SlotArray a;
  a.stride = round_up(bytes_per_slot, batch_->align);
  a.all = cl::DeviceBuffer(ctx_, a.stride * static_cast<std::size_t>(batch_->slots),
                           label + " (batch of " + std::to_string(batch_->slots) + ")");
  return a;
}

void DeviceChain::make_batch(int slots) {
  using namespace buffer_names;
  const auto& c = config_;
  batch_ = std::make_unique<Batch>();
  Batch& b = *batch_;
  b.slots = slots;
  b.align = region_alignment(ctx_);
  b.slab_bytes = batch_slab_bytes(ctx_, c);
  b.cube.stride = b.slab_bytes;
  b.cube.all = cl::DeviceBuffer(ctx_, b.slab_bytes * static_cast<std::size_t>(slots),
                                std::string(kChannelCube) + " (batch of " + std::to_string(slots) + ")");
  b.cube.all.fill_zero(ctx_.queue());  // slots without a CPI are transformed too: keep them finite
  b.plane_bytes = c.radar.cells() * real_bytes(c.precision);
  const std::size_t plane = round_up(b.plane_bytes, b.align);
  b.binary_plane = 0;
  b.incoherent_plane = c.binary ? plane : 0;
  const std::size_t planes = (c.binary ? 1 : 0) + (c.incoherent ? 1 : 0);
  b.power = slot_array(planes * plane, kPowerCube);
  if (c.radar.channels > 1 && !c.sparse_difference) b.cross = slot_array(planes * plane, kCrossCube);
  b.status = slot_array(sizeof(cl_uint), kChainStatus);
  if (c.sparse_difference)
    b.sum_spectra = slot_array(static_cast<std::size_t>(c.radar.cpi_per_frame) * c.radar.cells() *
                                   complex_bytes(c.precision),
                               kSumSpectra);
  b.mask = slot_array(c.radar.cells() * sizeof(std::uint32_t), kHitMask);
  if (c.cfar) {
    const auto list = CfarDetector::buffers(cfar_config(c), c.precision);
    b.cfar_prefix = slot_array(listed_bytes(list, kCfarRowSums), kCfarRowSums);
    b.cfar_noise = slot_array(listed_bytes(list, kNoiseEstimate), kNoiseEstimate);
  } else {
    b.histogram = slot_array(listed_bytes(ThresholdDetector::buffers(), kNoiseHistogram), kNoiseHistogram);
  }
  if (!c.per_element) {
    b.signal = slot_array(listed_bytes(EchoSynthesizer::buffers(c.radar, c.tables, c.scatterers, c.precision), kSignal),
                          kSignal);
    if (c.sparse_difference)
      b.difference = slot_array(listed_bytes(SparseMonopulse::buffers(c.radar, c.precision), kDifferenceBeam),
                                kDifferenceBeam);
  }
  for (int s = 0; s < slots; ++s) {
    auto r = regions(s);
    slots_.push_back(std::make_unique<ChainSlot>(ctx_, c, &r));
  }
}

void DeviceChain::make_batch_tables() {
  Batch& b = *batch_;
  const auto n = static_cast<std::size_t>(b.slots);
  const auto& c = config_;
  b.power_table.emplace(ctx_, n * sizeof(slot_entry), "power/cross slot table");
  b.detect_table.emplace(ctx_, n * sizeof(slot_entry), "detection slot table");
  if (c.per_element) return;  // synthesis and beamforming run slot by slot
  b.echo_table.emplace(ctx_, n * sizeof(slot_entry), "echo synthesis slot table");
  b.beam_table.emplace(ctx_, n * sizeof(beam_slot), "beamforming slot table");
  b.beam_params.emplace(ctx_, n * beams_->factorised_params_bytes(), "beamforming gains (batch)");
  b.table_stride = round_up(synth_->packed_bytes(), b.align);
  // Two copies: the tables are the batch's largest upload (B packed tables).
  b.echo_tables.emplace(ctx_, b.table_stride * n, "scatterer tables (batch)", 2);
}

SlotRegions DeviceChain::regions(int s) {
  using namespace buffer_names;
  const auto& c = config_;
  const Batch& b = *batch_;
  const std::size_t slot = static_cast<std::size_t>(s);
  const std::string of = " slot " + std::to_string(s);
  auto region = [&](const SlotArray& a, std::size_t offset, std::size_t bytes, const char* name) {
    return cl::DeviceBuffer::region(a.all, slot * a.stride + offset, bytes, name + of);
  };
  SlotRegions r;
  r.cube = region(b.cube, 0, cube_bytes(c), kChannelCube);
  if (c.binary) r.power = region(b.power, b.binary_plane, b.plane_bytes, kPowerCube);
  if (c.incoherent) r.inc_power = region(b.power, b.incoherent_plane, b.plane_bytes, kIncoherentPower);
  if (b.cross.all) {
    if (c.binary) r.cross = region(b.cross, b.binary_plane, b.plane_bytes, kCrossCube);
    if (c.incoherent) r.inc_cross = region(b.cross, b.incoherent_plane, b.plane_bytes, kIncoherentCross);
  }
  r.status = region(b.status, 0, sizeof(cl_uint), kChainStatus);
  r.mask = region(b.mask, 0, c.radar.cells() * sizeof(std::uint32_t), kHitMask);
  const auto cfar = CfarDetector::buffers(cfar_config(c), c.precision);
  if (b.cfar_prefix.all) r.cfar_prefix = region(b.cfar_prefix, 0, listed_bytes(cfar, kCfarRowSums), kCfarRowSums);
  if (b.cfar_noise.all) r.cfar_noise = region(b.cfar_noise, 0, listed_bytes(cfar, kNoiseEstimate), kNoiseEstimate);
  if (b.signal.all)
    r.signal = region(b.signal, 0,
                      listed_bytes(EchoSynthesizer::buffers(c.radar, c.tables, c.scatterers, c.precision), kSignal),
                      kSignal);
  if (b.difference.all)
    r.difference_beam = region(b.difference, 0,
                               listed_bytes(SparseMonopulse::buffers(c.radar, c.precision), kDifferenceBeam),
                               kDifferenceBeam);
  if (b.histogram.all)
    r.histogram = region(b.histogram, 0, listed_bytes(ThresholdDetector::buffers(), kNoiseHistogram), kNoiseHistogram);
  if (b.sum_spectra.all)
    r.sum_spectra = region(b.sum_spectra, 0,
                           static_cast<std::size_t>(c.radar.cpi_per_frame) * c.radar.cells() *
                               complex_bytes(c.precision),
                           kSumSpectra);
  return r;
}

void DeviceChain::share_batch_timer(std::span<const SlotCpi> cpis) {
  std::vector<cl::DeviceTimer*> owners;
  for (const auto& c : cpis) owners.push_back(&slot_at(c.slot).timer);
  batch_->timer.share_with(std::move(owners));
}

void DeviceChain::resolve_batch_timer() {
  if (batch_) batch_->timer.resolve();
}

// What a one-slot synthesis launches, for all listed slots at once: each
// slot's table packed as the synthesiser packs it, at its slot's place in
// one upload (slots 0 .. highest listed; the places of slots without a CPI
// are not read).
void DeviceChain::synthesize_batch(std::span<const SlotCpi> cpis) {
  Batch& b = *batch_;
  share_batch_timer(cpis);
  std::vector<slot_entry> entries;
  int used = 0;
  unsigned char* host = b.echo_tables->next_host();
  for (const auto& c : cpis) {
    synth_->pack_into(*c.table, host + static_cast<std::size_t>(c.slot) * b.table_stride);
    slot_entry e;
    e.slot = static_cast<cl_uint>(c.slot);
    entries.push_back(e);
    used = std::max(used, c.slot + 1);
  }
  const auto& tables = b.echo_tables->upload_next(static_cast<std::size_t>(used) * b.table_stride);
  synth_->synthesize_slots({&tables, b.table_stride}, b.signal.strided(), b.echo_table->upload(entries),
                           entries.size(), &b.timer);
}

// What a one-slot factorised beamforming launches, for all listed slots at
// once: each slot's gains and norms and Philox counter, in the order of the
// slot table; the sparse path's difference beam goes to the CPI's place (the
// same CPI of the frame in every slot).
void DeviceChain::beamform_batch(std::span<const SlotCpi> cpis) {
  Batch& b = *batch_;
  std::vector<beam_slot> entries;
  b.params_host.clear();
  int cpis_done = -1;
  for (const auto& c : cpis) {
    const int done = slot_at(c.slot).cpis_done;
    if (cpis_done >= 0 && done != cpis_done) throw Error("batched beamforming of slots at different CPIs of their frames");
    cpis_done = done;
    beam_slot e;
    e.slot = static_cast<cl_uint>(c.slot);
    e.epoch = c.noise.epoch;
    e.unit = c.noise.unit;
    e.seed = c.noise.key.seed;
    e.trial = c.noise.key.trial;
    entries.push_back(e);
    beams_->pack_factorised(c.echo->channel_gains, *c.beams, b.params_host);
  }
  BeamformSlots buffers;
  buffers.signal = b.signal.strided();
  buffers.cube = b.cube.strided();
  buffers.difference_beam = b.difference.strided();
  if (b.difference.all)
    buffers.difference_offset = static_cast<cl_uint>(static_cast<std::size_t>(cpis_done) * config_.radar.n_p *
                                                     static_cast<std::size_t>(config_.radar.samples_padded));
  const auto& params = b.beam_params->upload(b.params_host);
  beams_->form_factorised_slots(buffers, params, b.beam_table->upload(entries), entries.size(), &b.timer);
  b.timer.share_with({});
}

void DeviceChain::process_batch(std::span<const SlotCpi> cpis) {
  Batch& b = *batch_;
  int used = 0;
  for (const auto& c : cpis) used = std::max(used, c.slot + 1);
  share_batch_timer(cpis);
  range_doppler_.use_slabs(used);
  range_doppler_.compress_range(b.cube.all, &b.timer);
  if (range_doppler_.mti_order() > 0) range_doppler_.cancel_clutter(b.cube.all, &b.timer);
  range_doppler_.doppler(b.cube.all);
  power_cross_batch(cpis);
  detect_batch(cpis);  // shares among the slots it detects
  b.timer.share_with({});
  for (const auto& c : cpis) ++slot_at(c.slot).cpis_done;
}

// What a one-slot detection launches in a binary frame, for all such slots
// at once: the CPI's power plane into the slot's hit mask with the CPI's bit
// (the same CPI of the same frame shape for every slot, so one mark_params
// and one alpha table serve all).
void DeviceChain::detect_batch(std::span<const SlotCpi> cpis) {
  Batch& b = *batch_;
  std::vector<slot_entry> entries;
  std::vector<cl::DeviceTimer*> owners;
  int cpi = -1;
  for (const auto& c : cpis) {
    if (slot_at(c.slot).integration != FrameIntegration::binary) continue;
    if (cpi >= 0 && c.cpi != cpi)
      throw Error("batched detection of CPIs " + std::to_string(cpi) + " and " + std::to_string(c.cpi) +
                  " in one submission");
    cpi = c.cpi;
    slot_entry e;
    e.slot = static_cast<cl_uint>(c.slot);
    entries.push_back(e);
    owners.push_back(&slot_at(c.slot).timer);
  }
  if (entries.empty()) return;
  b.timer.share_with(std::move(owners));
  const auto mark = mark_params_for(config_.radar, cpi, config_.radar.cpi_per_frame, config_.migration_compensation);
  const auto& table = b.detect_table->upload(entries);
  // binary_plane is 0: the binary power cube is a slot's power region from its start.
  if (cfar_)
    cfar_->detect_slots({b.power.strided(), b.cfar_prefix.strided(), b.cfar_noise.strided(), b.mask.strided(),
                         b.status.strided()},
                        table, entries.size(), mark, false, &b.timer);
  else
    threshold_->detect_slots({b.power.strided(), b.histogram.strided(), b.mask.strided(), b.status.strided()}, table,
                             entries.size(), mark, 1, &b.timer);
}

// What a one-slot power/cross launches, for all at once: the slot's
// integration picks its plane, the frame's first CPI writes and the later
// ones of an incoherent frame add, and the sparse path keeps the CPI's sum
// beam at its place in the frame.
void DeviceChain::power_cross_batch(std::span<const SlotCpi> cpis) {
  Batch& b = *batch_;
  std::vector<slot_entry> entries;
  entries.reserve(cpis.size());
  for (const auto& c : cpis) {
    const ChainSlot& s = slot_at(c.slot);
    const bool incoherent = s.integration == FrameIntegration::incoherent;
    slot_entry e;
    e.slot = static_cast<cl_uint>(c.slot);
    e.flags = (incoherent ? SEMTA_SLOT_INCOHERENT : 0u) | (incoherent && s.cpis_done > 0 ? SEMTA_SLOT_ACCUMULATE : 0u);
    if (b.sum_spectra.all) {
      check_sparse_slot(s);
      e.offset = static_cast<cl_uint>(static_cast<std::size_t>(s.cpis_done) * config_.radar.cells());
    }
    entries.push_back(e);
  }
  PowerCrossSlots buffers;
  buffers.cube = b.cube.strided();
  buffers.power = b.power.strided();
  buffers.cross = b.cross.strided();
  buffers.status = b.status.strided();
  buffers.sum_spectra = b.sum_spectra.strided();
  buffers.binary_plane = b.binary_plane;
  buffers.incoherent_plane = b.incoherent_plane;
  range_doppler_.power_cross_slots(buffers, b.power_table->upload(entries), entries.size(), &b.timer);
}

}  // namespace semta::dsp
