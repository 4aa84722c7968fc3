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

// A slot's stride: its cube rounded up to the sub-buffer alignment (and to
// 64 bytes, so FFTW sees every slab as aligned as a cube of its own).
std::size_t slab_bytes(cl::ClContext& ctx, const ChainConfig& c) {
  const std::size_t align = std::max<std::size_t>(cl::DeviceBuffer::region_alignment(ctx), 64);
  return (cube_bytes(c) + align - 1) / align * align;
}

}  // namespace

bool BatchedChain::supports(const ChainConfig& c) { return !c.fixed_point && !c.recorded && !c.element_cube; }

BatchedChain::BatchedChain(cl::ClContext& ctx, const ChainConfig& c, int slots)
    : ctx_(ctx),
      slab_bytes_(slab_bytes(ctx, c)),
      cube_(ctx, slab_bytes_ * static_cast<std::size_t>(std::max(slots, 1)),
            std::string(buffer_names::kChannelCube) + " (batch of " + std::to_string(slots) + ")"),
      range_doppler_(ctx, DeviceChain::cube_radar(c), c.setup, c.fft, c.precision, std::max(slots, 1), slab_bytes_) {
  if (slots < 1) throw Error("a batched chain needs at least one slot");
  if (!supports(c)) throw Error("batched chain asked for a fixed-point, recorded or element-cube chain");
  cube_.fill_zero(ctx.queue());  // slots without a CPI are transformed too: keep them finite
  for (int s = 0; s < slots; ++s)
    slots_.push_back(std::make_unique<DeviceChain>(
        ctx, c,
        cl::DeviceBuffer::region(cube_, static_cast<std::size_t>(s) * slab_bytes_, cube_bytes(c),
                                 std::string(buffer_names::kChannelCube) + " slot " + std::to_string(s))));
}

void BatchedChain::process_cpis(std::span<const SlotCpi> cpis) {
  if (cpis.empty()) return;
  int used = 0;
  for (const auto& c : cpis) {
    used = std::max(used, c.slot + 1);
    slot(c.slot).form_beams(*c.echo, *c.table, *c.beams, {}, c.noise, c.cpi);
  }
  range_doppler_.use_slabs(used);
  range_doppler_.compress_range(cube_, &timer_);
  range_doppler_.doppler(cube_);
  for (const auto& c : cpis) slot(c.slot).finish_cpi(c.cpi);
}

}  // namespace semta::dsp
