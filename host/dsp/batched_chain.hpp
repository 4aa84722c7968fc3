#pragma once
// B device chains (slots) that share one channel cube with a batch
// dimension, [slot][pulse][channel][n_fft] with each slot's cube padded to
// the device's base address alignment, so that the stages whose cost grows
// with the cube run once for the whole batch (a batched campaign,
// engine/batch_run.hpp):
//
//   per slot    echo synthesis and beamforming on the per-element path, and
//               per frame the incoherent detection,
//               compaction, sparse monopulse and readback (each slot's own
//               buffers and integration; the frame-end work reads little)
//   per batch   factorised path: echo synthesis (the slots' packed scatterer
//               tables in one upload, a slot's at slot x its stride; one
//               launch), beamforming + receiver noise (one launch, each
//               slot's gains, beam norms and Philox counter in a small table,
//               each slot's signal, cube and difference beams regions),
//               range FFT, matched-filter multiply (one launch, a grid
//               dimension per slot), inverse range FFT, Doppler FFT, over the
//               slots 0..k-1 where k is one past the highest slot with a CPI;
//               power/cross (one launch over the slots with a CPI, a table of
//               slot_entry saying each slot's integration: binary frames
//               write the power plane, incoherent ones add into the sums);
//               per-CPI detection (CFAR or threshold into each slot's hit
//               mask) of the slots in binary frames, one launch per kernel
//               over a table of those slots (incoherent frames detect once at
//               the frame's end, per slot)
//
// The batched buffers (cube, power and cross planes, status words, the
// sparse path's kept sum beams, hit masks, CFAR row sums and noise
// estimates, threshold histograms) are each one device buffer with a region per
// slot; the slot's chain uses its regions as its own buffers (SlotRegions).
//
// Every slot's numbers are those its chain gives alone (FftPlan::run_slabs:
// the same plan on every slab; the multiply kernel's slab dimension only
// offsets its pointer), so a trial's result does not depend on its slot.
// Only the float chain that synthesises its echoes batches (supports()).
#include <memory>
#include <span>
#include <vector>

#include "dsp/device_chain.hpp"
#include "dsp/slot_table.hpp"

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

  // The batch's own launches (those for all slots at once); the slots keep
  // theirs. Resolved at the first CPI of each frame step, when the previous
  // step's end_frame readbacks have drained the queue.
  cl::DeviceTimer& timer() { return timer_; }

 private:
  // One batch buffer holding every slot's region of a per-slot buffer,
  // `stride` bytes apart (a multiple of the sub-buffer alignment).
  struct SlotArray {
    cl::DeviceBuffer all;
    std::size_t stride = 0;
    SlotStrided strided() const { return {all ? &all : nullptr, stride}; }
  };
  SlotArray slot_array(std::size_t bytes_per_slot, const std::string& label) const;
  SlotRegions regions(const ChainConfig& c, int s);
  void power_cross(std::span<const SlotCpi> cpis);
  void detect(std::span<const SlotCpi> cpis);
  void synthesize(std::span<const SlotCpi> cpis);
  void form_beams(std::span<const SlotCpi> cpis);

  cl::ClContext& ctx_;
  ChainConfig config_;
  int slot_count_;
  std::size_t align_;
  std::size_t slab_bytes_;
  cl::DeviceBuffer cube_;
  RangeDopplerProcessor range_doppler_;
  // power: per slot a binary plane (when the plan has binary frames) then an
  // incoherent plane (when it has incoherent ones); cross the same, absent
  // without a full difference channel.
  std::size_t plane_bytes_ = 0, binary_plane_ = 0, incoherent_plane_ = 0;
  SlotArray power_, cross_, status_, sum_spectra_;
  // per-CPI detection: each slot's hit mask and its detector's buffers
  SlotArray mask_, cfar_prefix_, cfar_noise_, histogram_;
  SlotTable power_table_, detect_table_;
  // factorised beamforming: each slot's echo signal and (sparse path)
  // difference beams; the per-CPI gains, norms and noise counters
  SlotArray signal_, difference_;
  std::optional<EchoSynthesizer> synth_;
  std::optional<Beamformer> beams_;
  std::size_t table_stride_ = 0;  // bytes between the slots' packed scatterer tables
  std::optional<SlotTable> echo_tables_;
  SlotTable echo_table_, beam_table_, beam_params_;
  std::vector<unsigned char> params_host_;
  // The batch's launcher of the detection kernels; its own buffers are
  // slot 0's regions again (it binds the batch's buffers, never its own).
  std::optional<CfarDetector> cfar_;
  std::optional<ThresholdDetector> threshold_;
  std::vector<std::unique_ptr<DeviceChain>> slots_;
  cl::DeviceTimer timer_;
};

}  // namespace semta::dsp
