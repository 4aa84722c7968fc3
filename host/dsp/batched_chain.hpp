#pragma once
// B device chains (slots) that share one channel cube with a batch
// dimension, [slot][pulse][channel][n_fft] with each slot's cube padded to
// the device's base address alignment, so that the stages whose cost grows
// with the cube run once for the whole batch (a batched campaign,
// engine/batch_run.hpp):
//
//   per slot    echo synthesis, beamforming (into the slot's region of the cube),
//               power/cross, per-CPI detection, and per frame the integration,
//               compaction and sparse monopulse (each slot's own buffers: its
//               own integration and steering)
//   per batch   range FFT, matched-filter multiply (one launch, a grid
//               dimension per slot), inverse range FFT, Doppler FFT, over the
//               slots 0..k-1 where k is one past the highest slot with a CPI
//
// Every slot's numbers are those its chain gives alone (FftPlan::run_slabs:
// the same plan on every slab; the multiply kernel's slab dimension only
// offsets its pointer), so a trial's result does not depend on its slot.
// Only the float chain that synthesises its echoes batches (supports()).
#include <memory>
#include <span>
#include <vector>

#include "dsp/device_chain.hpp"

namespace semta::dsp {

class BatchedChain {
 public:
  BatchedChain(cl::ClContext& ctx, const ChainConfig& config, int slots);
  BatchedChain(const BatchedChain&) = delete;
  BatchedChain& operator=(const BatchedChain&) = delete;

  // No fixed-point chain, recorded beams or element cube.
  static bool supports(const ChainConfig& config);

  int slots() const { return static_cast<int>(slots_.size()); }
  DeviceChain& slot(int s) { return *slots_.at(static_cast<std::size_t>(s)); }

  // One CPI of each listed slot (each slot at most once, begun with
  // begin_frame): form_beams of each, the batch's range/Doppler processing,
  // finish_cpi of each.
  struct SlotCpi {
    int slot = 0;
    const sim::CpiEcho* echo = nullptr;
    const sim::EchoTable* table = nullptr;
    const BeamSet* beams = nullptr;
    NoiseCounter noise;
    int cpi = 0;
  };
  void process_cpis(std::span<const SlotCpi> cpis);

  // The batch's own stages (the filter multiply); the slots keep theirs.
  cl::DeviceTimer& timer() { return timer_; }

 private:
  cl::ClContext& ctx_;
  std::size_t slab_bytes_;
  cl::DeviceBuffer cube_;
  RangeDopplerProcessor range_doppler_;
  std::vector<std::unique_ptr<DeviceChain>> slots_;
  cl::DeviceTimer timer_;
};

}  // namespace semta::dsp
