#pragma once
// One slot of the device chain (dsp/device_chain.hpp): what a trial (a run,
// or one trial of a batched campaign) keeps between the chain's launches.
// Not an orchestrator: the chain runs every stage; a slot is the state those
// stages read and write for one trial.
//
//   frame state     integration of the frame, CPIs done in it
//   buffers         channel cube, power and cross planes (binary frames,
//                   incoherent sums), hit mask, status word; with B > 1 slots
//                   also its regions of the batch detector's buffers
//   per frame       detection compaction, sparse monopulse (its per-CPI
//                   difference and sum beams), device seconds
//
// Alone (a batch of one) the slot allocates its buffers under the names the
// plan lists; in a batch of B > 1 each is its region of one batch buffer
// (dsp/slot_regions.hpp), so that one launch writes every slot's.
#include <optional>

#include "cl/buffer.hpp"
#include "cl/context.hpp"
#include "cl/kernel.hpp"
#include "dsp/chain_config.hpp"
#include "dsp/detection_compactor.hpp"
#include "dsp/slot_regions.hpp"
#include "dsp/sparse_monopulse.hpp"

namespace semta::dsp {

struct ChainSlot {
  // regions: the batch's regions for this slot (taken), or null to allocate its own.
  ChainSlot(cl::ClContext& ctx, const ChainConfig& config, SlotRegions* regions);
  ChainSlot(const ChainSlot&) = delete;
  ChainSlot& operator=(const ChainSlot&) = delete;

  // The buffers a slot of its own allocates (engine::Plan lists them with the stages').
  static BufferList buffers(const ChainConfig& config);

  // This frame's power and cross planes: binary frames write a CPI's, incoherent ones add into their sums.
  cl::DeviceBuffer& power_destination() { return integration == FrameIntegration::binary ? power : inc_power; }
  cl::DeviceBuffer* cross_destination() {
    cl::DeviceBuffer& c = integration == FrameIntegration::binary ? cross : inc_cross;
    return c ? &c : nullptr;  // none without a full difference channel
  }

  FrameIntegration integration = FrameIntegration::binary;
  int cpis_done = 0;
  cl::DeviceBuffer cube, power, cross, inc_power, inc_cross, mask, status;
  // B > 1: the slot's regions of the batch detector's row sums, noise
  // estimate or histogram; empty alone (the detector's own are the slot's).
  cl::DeviceBuffer cfar_prefix, cfar_noise, histogram;
  DetectionCompactor compactor;
  std::optional<SparseMonopulse> sparse;
  cl::DeviceTimer timer;
};

}  // namespace semta::dsp
