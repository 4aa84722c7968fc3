#pragma once
// Host side of kernels/echo_synthesis.cl: packs a CPI's scatterer table into
// one buffer, uploads it without blocking (two table slots alternate, so the
// host fills the next CPI's table while the device synthesises this one) and
// synthesises the noise-free echo signal [table][pulse][n_s_pad] (rows padded
// to SEMTA_LANES samples, host/core/cube_layout.hpp).
#include <array>

#include "chain_abi.h"
#include "cl/buffer.hpp"
#include "cl/context.hpp"
#include "cl/kernel.hpp"
#include "dsp/buffer_spec.hpp"
#include "dsp/precision.hpp"
#include "dsp/slot_regions.hpp"
#include "dsp/slot_table.hpp"
#include "sim/echo_table.hpp"
#include "sim/radar_parameters.hpp"

namespace semta::dsp {

class EchoSynthesizer {
 public:
  // Blocks of SEMTA_LANES samples per work-item (the BLOCKS option of the kernel).
  static constexpr int kBlocksPerItem = SEMTA_SYNTHESIS_BLOCKS;

  // slot: a batch slot's signal region, used in place of its own (dsp/slot_regions.hpp).
  EchoSynthesizer(cl::ClContext& ctx, const sim::RadarParameters& radar, int tables, int scatterers, Precision precision,
                  SlotRegions* slot = nullptr);

  // Enqueues the table upload and the synthesis kernel (synthesize_slots
  // over one slot at stride 0); returns at once.
  void synthesize(const sim::EchoTable& table, cl::DeviceTimer* timer = nullptr);

  // synthesize for every slot of a batch in one launch (dsp/device_chain.hpp):
  // slot s's table, packed by pack_into, at s tables.stride in tables.buffer,
  // its signal at s signal.stride; `slots` a slot_entry table (chain_abi.h).
  // The same per-sample operations as synthesize on the slot's table alone.
  void synthesize_slots(const SlotStrided& tables, const SlotStrided& signal, const cl::DeviceBuffer& slots,
                        std::size_t entries, cl::DeviceTimer* timer = nullptr);
  // A table packed as synthesize uploads it, into packed_bytes() at `out`.
  void pack_into(const sim::EchoTable& table, unsigned char* out) const;
  std::size_t packed_bytes() const { return layout_.total; }

  const cl::DeviceBuffer& signal() const { return signal_; }
  int tables() const { return tables_; }

  // Bytes of one packed table.
  static std::size_t table_bytes(int tables, int n_p, int scatterers, Precision precision);
  // The device buffers the constructor allocates (engine::Plan lists them).
  static BufferList buffers(const sim::RadarParameters& radar, int tables, int scatterers, Precision precision);

 private:
  struct Layout {
    std::size_t first, end, window, amp, psi0, hi, lo, wre, wim, total;
  };
  static Layout layout(int tables, int n_p, int scatterers, Precision precision);
  void pack(const sim::EchoTable& t, unsigned char* out) const;
  void check_shape(const sim::EchoTable& t) const;

  struct Slot {
    cl::DeviceBuffer buffer;
    std::vector<unsigned char> staging;
    cl::EventHandle written;  // the upload that reads `staging`
  };

  cl::ClContext& ctx_;
  int n_s_, n_s_pad_, n_p_, tables_, scatterers_;
  Precision precision_;
  Layout layout_;
  cl::KernelHandle slots_kernel_;
  std::array<Slot, 2> slots_;
  int next_slot_ = 0;
  cl::DeviceBuffer chirp_, signal_, one_slot_;
};

}  // namespace semta::dsp
