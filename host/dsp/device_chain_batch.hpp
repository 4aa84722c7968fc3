#pragma once
// The part of DeviceChain (dsp/device_chain.hpp) that only a batch of
// B > 1 slots has: one buffer per per-slot quantity with a region per slot,
// and the slot tables of the batched launches (device_chain_batch.cpp).
#include <optional>
#include <vector>

#include "dsp/device_chain.hpp"
#include "dsp/slot_table.hpp"

namespace semta::dsp {

struct DeviceChain::Batch {
  int slots = 0;
  std::size_t align = 0, slab_bytes = 0;
  SlotArray cube;
  // power: per slot a binary plane (when the plan has binary frames) then an
  // incoherent plane (when it has incoherent ones); cross the same, absent
  // without a full difference channel.
  std::size_t plane_bytes = 0, binary_plane = 0, incoherent_plane = 0;
  SlotArray power, cross, status, sum_spectra;
  // per-CPI detection: each slot's hit mask and its detector's buffers
  SlotArray mask, cfar_prefix, cfar_noise, histogram;
  // factorised beamforming: each slot's echo signal and (sparse path)
  // difference beams; the per-CPI gains, norms and noise counters
  SlotArray signal, difference;
  std::optional<SlotTable> power_table, detect_table, echo_table, beam_table, beam_params, echo_tables;
  std::size_t table_stride = 0;  // bytes between the slots' packed scatterer tables
  std::vector<unsigned char> params_host;
  cl::DeviceTimer timer;  // the batched launches, shared out to the slots' timers
};

}  // namespace semta::dsp
