#pragma once
// A batch slot's device buffers that are regions of the batch's buffers
// (a DeviceChain of B > 1 slots, dsp/device_chain_batch.cpp): the slot
// (dsp/chain_slot.hpp) and the chain's stages take each region given here
// in place of allocating their own, so one batched launch writes
// every slot's buffer through the parent (at slot * stride) while the slot's
// per-frame work (compaction, sparse monopulse, readback) uses its region
// like a buffer of its own. An empty member: the stage allocates as alone.
#include "cl/buffer.hpp"
#include "dsp/buffer_spec.hpp"

namespace semta::dsp {

struct SlotRegions {
  cl::DeviceBuffer cube;                   // channel cube
  cl::DeviceBuffer power, inc_power;       // binary frames' power cube, incoherent sum
  cl::DeviceBuffer cross, inc_cross;       // the same for the cross cube
  cl::DeviceBuffer status;                 // the chain's status word
  cl::DeviceBuffer mask;                   // hit mask
  cl::DeviceBuffer sum_spectra;            // sparse monopulse: kept sum beam of each CPI
  cl::DeviceBuffer difference_beam;        // sparse monopulse: difference beam of each CPI
  cl::DeviceBuffer signal;                 // echo synthesis output
  cl::DeviceBuffer cfar_prefix, cfar_noise;  // CFAR row sums and noise estimate
  cl::DeviceBuffer histogram;              // threshold detector's histogram and floor
};

// The region when one is given (taking it), else the buffer allocated by `list`.
inline cl::DeviceBuffer region_or_allocate(cl::DeviceBuffer& region, cl::ClContext& ctx, const BufferList& list,
                                           const char* name, int index = 0) {
  if (region) return std::move(region);
  return allocate(ctx, list, name, index);
}

}  // namespace semta::dsp
