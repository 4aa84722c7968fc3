#pragma once
// The device chain: every stage from a CPI's scatterer table to the frame's
// sparse detection list, on the OpenCL device, for a batch of `slots`
// trials advanced in lockstep. A single run is a batch of one; a batched
// campaign (engine/batch_run.cpp) is B trials whose CPIs share each launch.
//
//   per CPI, for the listed slots (the cube stays on the device):
//     synthesize      echo of every scatterer, per element or factorised      echo_synthesis.cl
//     beamform        sum/difference beams + receiver noise -> channel cube   beamform.cl
//     compress_range  matched filter by FFT (r_win), d_win folded in          range_doppler.cl + FFT
//     doppler         FFT along pulses                                        FFT
//     power_cross     |sum|^2, Re(delta conj(sum)), fftshifted                range_doppler.cl
//                     (sparse_difference: the difference beam skips compress_range,
//                     doppler and the cross cube; end_frame evaluates Re(delta conj(sum))
//                     at the declared cells only                              sparse_monopulse.cl)
//     detect          binary frames: CFAR/threshold per CPI into the hit mask with
//                     range-migration extension (M-of-N)                       cfar.cl / threshold.cl
//   per frame, per slot:
//     incoherent frames: CFAR/threshold once on the sum of the frame's power cubes
//     compact         cells with >= M hits (M = det_m, or 1 incoherent) -> sorted list   compact.cl
//
// One kernel per stage: each is its batched (`_slots`) kernel, reading a
// small table of the slots taking part (kernels/chain_abi.h slot_entry) and
// finding slot s's buffers at s times a stride. A batch of one launches it
// over one entry at stride 0, through the stage's one-cube entry point
// (e.g. CfarDetector::detect); a batch of B > 1 over the B slots' regions of
// one buffer per quantity (strides padded to the device's base address
// alignment), and the FFTs once over the B cubes (FftPlan::run_slabs). The
// kernels' bodies and the FFT plans are the same, so a trial's numbers do
// not depend on its slot or the batch size (KernelBatchStages.*,
// SystemBatchRun.*).
//
// Per slot (dsp/chain_slot.hpp): the frame state and buffers, compaction,
// sparse monopulse, device seconds. Per-element synthesis, the frame-end
// work and the readbacks are one-slot launches on the slot's buffers.
// Only with one slot: the fixed-point stages, recorded beams
// (upload_beams/read_beams) and the element cube (batches(): what B > 1 can run).
//
// Buffers: with one slot, each stage's class reports what it allocates
// (buffers()), the slot adds its own, and engine::Plan lists that same list.
#include <array>
#include <complex>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "cl/buffer.hpp"
#include "cl/context.hpp"
#include "cl/fft/fft_plan.hpp"
#include "cl/kernel.hpp"
#include "dsp/beamformer.hpp"
#include "dsp/cfar_detector.hpp"
#include "dsp/chain_config.hpp"
#include "dsp/chain_slot.hpp"
#include "dsp/detected_cell.hpp"
#include "dsp/echo_synthesizer.hpp"
#include "dsp/fixed_point_processor.hpp"
#include "dsp/range_doppler_processor.hpp"
#include "dsp/slot_regions.hpp"
#include "dsp/slot_table.hpp"
#include "dsp/threshold_detector.hpp"
#include "sim/echo_model.hpp"
#include "sim/radar_parameters.hpp"

namespace semta::dsp {

class DeviceChain {
 public:
  DeviceChain(cl::ClContext& ctx, const ChainConfig& config, int slots = 1);
  ~DeviceChain();  // waits for uploads still reading host memory
  DeviceChain(const DeviceChain&) = delete;
  DeviceChain& operator=(const DeviceChain&) = delete;

  // Whether a chain of more than one slot can run this config: the float
  // chain that synthesises its echoes, without the element cube.
  static bool batches(const ChainConfig& config);

  // Every device buffer a chain of one slot allocates, its stages' and its
  // slot's: engine::Plan lists exactly these.
  static BufferList buffers(const ChainConfig& config);
  // The radar as the channel cube and its FFTs see it: one channel (the sum
  // beam) when the difference beam is sparse. FFT layouts come from this.
  static sim::RadarParameters cube_radar(const ChainConfig& config);
  // The detectors' settings the chain builds them with.
  static CfarConfig cfar_config(const ChainConfig& config);
  static ThresholdConfig threshold_config(const ChainConfig& config);

  int slots() const { return static_cast<int>(slots_.size()); }
  const ChainConfig& config() const { return config_; }

  void begin_frame(FrameIntegration integration, int slot = 0);

  // One CPI of each listed slot (each slot at most once, begun with
  // begin_frame; all at the same CPI of their frames): the echo and beams,
  // the range/Doppler processing, power/cross and per-CPI detection.
  // A tap (one slot only) reads back what a saved frame keeps.
  struct SlotCpi {
    int slot = 0;
    const sim::CpiEcho* echo = nullptr;
    const sim::EchoTable* table = nullptr;
    const BeamSet* beams = nullptr;
    NoiseCounter noise;
    int cpi = 0;
    FrameTap* tap = nullptr;
    const std::vector<std::complex<double>>* noise_basis = nullptr;  // the element cube's (a tap's)
  };
  void process_cpis(std::span<const SlotCpi> cpis);

  // Slot 0's CPI: process_cpis of one entry.
  void process_cpi(const sim::CpiEcho& echo, const sim::EchoTable& table, const BeamSet& beams,
                   const std::vector<std::complex<double>>& noise_basis, const NoiseCounter& noise, int cpi,
                   FrameTap* tap = nullptr);
  // process_cpi in its two halves, split at the stage boundary a recording
  // crosses (io/sigmf_*): the beams of the CPI, then everything after them.
  void form_beams(const sim::CpiEcho& echo, const sim::EchoTable& table, const BeamSet& beams,
                  const std::vector<std::complex<double>>& noise_basis, const NoiseCounter& noise, int cpi,
                  FrameTap* tap = nullptr);
  void process_beams(int cpi, FrameTap* tap = nullptr);
  // The beams form_beams left on the device, [pulse][channel][n_s] complex of
  // the kernels' real type (fp32 or fp64), n_s = samples_per_pri: the receive
  // signal a recorder writes. Read back only when called. Slot 0.
  std::vector<unsigned char> read_beams() const;
  // The reverse: a CPI's beams in that layout into the channel cube (zero
  // padded to n_fft, as the beamformer leaves it); then process_beams.
  void upload_beams(std::span<const unsigned char> beams);
  std::size_t beam_bytes() const;

  // The slot's frame: incoherent detection, compaction, sparse monopulse,
  // readback. Throws NumericalError when a cube of the frame held NaN or inf.
  std::vector<DetectedCell> end_frame(FrameTap* tap = nullptr, int slot = 0);

  FrameIntegration integration(int slot = 0) const { return slot_at(slot).integration; }
  int cpis_done(int slot = 0) const { return slot_at(slot).cpis_done; }
  // The slot's device seconds per kernel: its own launches, and its equal
  // share of each batched launch it took part in (resolved at end_frame).
  cl::DeviceTimer& timer(int slot = 0) { return slot_at(slot).timer; }
  cl::fft::FftBackend fft_backend() const { return range_doppler_.backend(); }
  // Overflows per fixed-point stage since construction (all zero on the float chain).
  const SaturationCounts& saturations() const { return saturations_; }

 private:
  // A batch's buffer holding every slot's region of a per-slot buffer,
  // `stride` bytes apart (a multiple of the sub-buffer alignment). B > 1 only.
  struct SlotArray {
    cl::DeviceBuffer all;
    std::size_t stride = 0;
    SlotStrided strided() const { return {all ? &all : nullptr, stride}; }
  };
  // The batched launches' tables and buffers of B > 1 slots (device_chain_batch.cpp).
  struct Batch;

  ChainSlot& slot_at(int s);
  const ChainSlot& slot_at(int s) const;
  void check_sparse_slot(const ChainSlot& s) const;
  // The stages of process_cpis for the listed slots.
  void form_beams_of(std::span<const SlotCpi> cpis);
  void process_beams_of(std::span<const SlotCpi> cpis);
  void save_beams(const SlotCpi& c, ChainSlot& s);
  // One slot's CPI detection, or its frame's incoherent one, on its buffers.
  void detect(ChainSlot& s, cl::DeviceBuffer& power, int cpi, int cpis, bool integrated);
  void fixed_point_cpi(ChainSlot& s, int cpi, FrameTap* tap);  // device_chain_fixed_point.cpp
  void fixed_point_detect(ChainSlot& s, cl::DeviceBuffer& power, int cpi, int cpis, bool integrated);
  // B > 1 (device_chain_batch.cpp): the batch's buffers and slot regions, and its launches.
  static std::size_t batch_slab_bytes(cl::ClContext& ctx, const ChainConfig& c);
  void make_batch(int slots);
  void make_batch_tables();
  SlotArray slot_array(std::size_t bytes_per_slot, const std::string& label) const;
  SlotRegions regions(int s);
  void synthesize_batch(std::span<const SlotCpi> cpis);
  void beamform_batch(std::span<const SlotCpi> cpis);
  void process_batch(std::span<const SlotCpi> cpis);
  void power_cross_batch(std::span<const SlotCpi> cpis);
  void detect_batch(std::span<const SlotCpi> cpis);
  // The batch's launches each charge every slot that took part an equal
  // share of their device time (DeviceTimer::share_with); resolved here.
  void share_batch_timer(std::span<const SlotCpi> cpis);
  void resolve_batch_timer();

  cl::ClContext& ctx_;
  ChainConfig config_;
  std::unique_ptr<Batch> batch_;  // null with one slot
  std::vector<std::unique_ptr<ChainSlot>> slots_;
  std::optional<EchoSynthesizer> synth_;  // absent on a recorded chain
  std::optional<Beamformer> beams_;
  RangeDopplerProcessor range_doppler_;
  std::optional<CfarDetector> cfar_;
  std::optional<ThresholdDetector> threshold_;
  std::unique_ptr<FixedPointProcessor> fixed_;
  SaturationCounts saturations_{};
  // upload_beams: two padded host copies written without blocking, so that
  // reading the next CPI overlaps the device's work on this one.
  // The sparse path's difference beam travels in the same slot, to its
  // per-CPI place in SparseMonopulse::difference_beam().
  struct BeamStaging {
    std::vector<unsigned char> host, difference;
    cl::EventHandle written, difference_written;
  };
  std::array<BeamStaging, 2> staging_;
  int staging_next_ = 0;
};

}  // namespace semta::dsp
