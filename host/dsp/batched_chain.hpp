#pragma once
// B device chains (slots) whose per-CPI stages run as one launch for the
// whole batch (a batched campaign, engine/batch_run.cpp): each per-slot
// buffer those launches write is one device buffer with a region per slot
// (cube [slot][pulse][channel][n_fft], echo signal, difference beams, power
// and cross planes, status word, hit mask, CFAR row sums and noise estimate,
// threshold histogram, kept sum beams), strides padded to the device's base
// address alignment; the slot's chain uses its regions as its own buffers
// (SlotRegions). Per CPI, for the slots that have one:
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
//
// Per slot: echo synthesis and beamforming on the per-element path, and the
// frame-end work (incoherent frames' detection, compaction, sparse
// monopulse, readback), which runs once per frame and reads the slot's
// regions.
//
// Every slot's numbers are those its chain gives alone: each batched kernel
// is its one-cube kernel's body (an inline function both call) with the
// slot's pointers offset, and FftPlan::run_slabs runs the same plan on every
// slab, so a trial's result does not depend on its slot (tests:
// KernelBatchStages.*, SystemBatchRun.*). Only the float chain that
// synthesises its echoes batches (supports()).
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

  // slot(s).end_frame(), and the device time of the batch's launches (those
  // for all slots at once) shared out to the slots' timers that took part,
  // so a trial's device seconds per kernel are its share of them plus its
  // slot's own launches.
  std::vector<DetectedCell> end_frame(int s);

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
