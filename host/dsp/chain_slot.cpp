#include "dsp/chain_slot.hpp"

#include "core/errors.hpp"
#include "dsp/buffer_names.hpp"
#include "sim/radar_parameters.hpp"

namespace semta::dsp {
namespace {

// The radar as the channel cube sees it (DeviceChain::cube_radar).
sim::RadarParameters cube_radar_of(const ChainConfig& c) {
  auto r = c.radar;
  if (c.sparse_difference) r.channels = 1;
  return r;
}

}  // namespace

// The channel cube between the stages, the power and cross cubes of the
// integrations the plan asked for, hit mask, status.
BufferList ChainSlot::buffers(const ChainConfig& c) {
  using namespace buffer_names;
  const auto r = cube_radar_of(c);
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

ChainSlot::ChainSlot(cl::ClContext& ctx, const ChainConfig& c, SlotRegions* regions)
    : compactor(ctx, c.radar.samples_per_pri, c.radar.n_p, c.radar.range_gate_first, c.radar.range_gate_last,
                c.precision) {
  using namespace buffer_names;
  const auto& r = c.radar;
  if (c.sparse_difference) {
    if (c.fixed_point || r.channels < 2)
      throw Error("sparse difference beam asked of a chain without a float difference channel");
    sparse.emplace(ctx, r, c.processing, c.precision, regions);
  }
  const auto specs = buffers(c);
  SlotRegions none;
  SlotRegions& given = regions ? *regions : none;
  cube = region_or_allocate(given.cube, ctx, specs, kChannelCube);
  const bool cross_cubes = r.channels > 1 && !c.sparse_difference;
  if (c.binary) {
    power = region_or_allocate(given.power, ctx, specs, kPowerCube);
    if (cross_cubes) cross = region_or_allocate(given.cross, ctx, specs, kCrossCube);
  }
  if (c.incoherent) {
    inc_power = region_or_allocate(given.inc_power, ctx, specs, kIncoherentPower);
    if (cross_cubes) inc_cross = region_or_allocate(given.inc_cross, ctx, specs, kIncoherentCross);
  }
  mask = region_or_allocate(given.mask, ctx, specs, kHitMask);
  mask.fill_zero(ctx.queue());
  status = region_or_allocate(given.status, ctx, specs, kChainStatus);
  status.fill_zero(ctx.queue());
  cfar_prefix = std::move(given.cfar_prefix);
  cfar_noise = std::move(given.cfar_noise);
  histogram = std::move(given.histogram);
  // The histogram kernel counts into bins the floor kernel leaves zeroed for the next use: start zeroed.
  if (histogram) histogram.fill_zero(ctx.queue());
}

}  // namespace semta::dsp
