#pragma once
// The device chain of one radar unit: every stage from the CPI's scatterer
// table to the frame's sparse detection list, on the OpenCL device.
//
//   per CPI (MatX-style, one method per stage; the cube stays on the device):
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
//   per frame:
//     incoherent frames: CFAR/threshold once on the sum of the frame's power cubes
//     compact         cells with >= M hits (M = det_m, or 1 incoherent) -> sorted list   compact.cl
// Buffers: each stage's class reports what it allocates (buffers()), the
// chain adds its own, and engine::Plan lists that same list.
#include <array>
#include <complex>
#include <memory>
#include <optional>
#include <vector>

#include "cl/buffer.hpp"
#include "cl/context.hpp"
#include "cl/fft/fft_plan.hpp"
#include "cl/kernel.hpp"
#include "dsp/beamformer.hpp"
#include "dsp/cfar_detector.hpp"
#include "dsp/detected_cell.hpp"
#include "dsp/detection_compactor.hpp"
#include "dsp/echo_synthesizer.hpp"
#include "dsp/fixed_point_processor.hpp"
#include "dsp/precision.hpp"
#include "dsp/processing_setup.hpp"
#include "dsp/range_doppler_processor.hpp"
#include "dsp/slot_regions.hpp"
#include "dsp/sparse_monopulse.hpp"
#include "dsp/threshold_detector.hpp"
#include "sim/echo_model.hpp"
#include "sim/radar_parameters.hpp"

namespace semta::dsp {

enum class FrameIntegration { binary, incoherent };

// Built by engine::chain_config from the Plan's decisions and the derived
// radar: the chain is told what to run, it never reads a scene.
struct ChainConfig {
  sim::RadarParameters radar;
  ProcessingSetup processing;  // windows and detector settings
  int tables = 1;  // n_ant on the per-element path
  int scatterers = 0;
  bool per_element = false;
  bool element_cube = false;  // materialise the element cube for saving
  bool cfar = true;
  bool binary = true;      // frames may be binary (search)
  bool incoherent = true;  // frames may be incoherent (track)
  bool migration_compensation = true;
  Precision precision = Precision::single;
  cl::fft::FftBackend fft = cl::fft::FftBackend::vkfft;
  // The fixed-point chain (engine::ChainVariant::fixed_point, or the replay of its
  // recording): the integer ADC, range, Doppler, power and CFAR kernels replace
  // the float range/Doppler processing, power/cross and CFAR (dsp/fixed_point_processor.hpp).
  std::optional<FixedPointTables> fixed_point;
  // simulation.difference_beam = "sparse" (float chain with monopulse): the difference beam's
  // range-Doppler values only at the declared cells (dsp/sparse_monopulse.hpp).
  bool sparse_difference = false;
  // semta process: the beams come from a recording (upload_beams), so the
  // echo synthesis and beamforming stages and their buffers are left out.
  bool recorded = false;
};

// What a saved frame keeps (run.h5): read back from the device only when asked.
struct FrameTap {
  bool cpi_cubes = false;  // the first CPI's cubes
  std::vector<std::complex<double>> element_cube;  // [element][pulse][n_s]
  std::vector<std::complex<double>> rx_sum;        // [pulse][n_s] sum channel before range processing
  std::vector<std::complex<double>> correlation;   // [pulse][n_fft] sum channel spectrum times the filter
  std::vector<std::complex<double>> range_cube;    // [pulse][n_s] sum channel after range processing
  std::vector<double> rd_power;                    // [doppler][range] of the first CPI
  std::vector<double> incoherent_power;            // [doppler][range] mean over the frame (incoherent frames)
  std::vector<std::uint32_t> hit_mask;             // [doppler][range] before compaction
};

class DeviceChain {
 public:
  DeviceChain(cl::ClContext& ctx, const ChainConfig& config);
  // One slot of a BatchedChain (dsp/batched_chain.hpp): its channel cube and
  // the other buffers given in `regions` are regions of the batch's buffers,
  // and it has no FFT plans of its own; per CPI the batch runs the stages of
  // all its slots at once and calls the slot's per-slot parts.
  DeviceChain(cl::ClContext& ctx, const ChainConfig& config, SlotRegions regions);
  ~DeviceChain();  // waits for uploads still reading host memory
  DeviceChain(const DeviceChain&) = delete;
  DeviceChain& operator=(const DeviceChain&) = delete;

  // Every device buffer the chain allocates, its stages' and its own:
  // engine::Plan lists exactly these.
  static BufferList buffers(const ChainConfig& config);
  // The radar as the channel cube and its FFTs see it: one channel (the sum
  // beam) when the difference beam is sparse. FFT layouts come from this.
  static sim::RadarParameters cube_radar(const ChainConfig& config);
  // The detectors' settings the chain builds them with.
  static CfarConfig cfar_config(const ChainConfig& config);
  static ThresholdConfig threshold_config(const ChainConfig& config);

  void begin_frame(FrameIntegration integration);
  void process_cpi(const sim::CpiEcho& echo, const sim::EchoTable& table, const BeamSet& beams,
                   const std::vector<std::complex<double>>& noise_basis, const NoiseCounter& noise, int cpi,
                   FrameTap* tap = nullptr);
  // process_cpi in its two halves, split at the stage boundary a recording
  // crosses (io/sigmf_*): the beams of the CPI, then everything after them.
  void form_beams(const sim::CpiEcho& echo, const sim::EchoTable& table, const BeamSet& beams,
                  const std::vector<std::complex<double>>& noise_basis, const NoiseCounter& noise, int cpi,
                  FrameTap* tap = nullptr);
  void process_beams(int cpi, FrameTap* tap = nullptr);
  // What process_beams does after the Doppler FFT: power/cross, then detect_cpi.
  void finish_cpi(int cpi, FrameTap* tap = nullptr);
  // Binary frames' per-CPI detection of the power cube, then the CPI is counted.
  void detect_cpi(int cpi);
  // A batch slot whose CPI the batch processed (dsp/batched_chain.hpp): only
  // count the CPI, as detect_cpi would after the stages it ran.
  void count_cpi() { ++cpis_done_; }
  FrameIntegration integration() const { return integration_; }
  int cpis_done() const { return cpis_done_; }
  const ChainConfig& config() const { return config_; }
  // The beams form_beams left on the device, [pulse][channel][n_s] complex of
  // the kernels' real type (fp32 or fp64), n_s = samples_per_pri: the receive
  // signal a recorder writes. Read back only when called.
  std::vector<unsigned char> read_beams() const;
  // The reverse: a CPI's beams in that layout into the channel cube (zero
  // padded to n_fft, as the beamformer leaves it); then process_beams.
  void upload_beams(std::span<const unsigned char> beams);
  std::size_t beam_bytes() const;

  // Throws NumericalError when a cube of the frame held NaN or inf.
  std::vector<DetectedCell> end_frame(FrameTap* tap = nullptr);

  cl::DeviceTimer& timer() { return timer_; }
  cl::fft::FftBackend fft_backend() const { return range_doppler_.backend(); }
  // Overflows per fixed-point stage since construction (all zero on the float chain).
  const SaturationCounts& saturations() const { return saturations_; }

 private:
  DeviceChain(cl::ClContext& ctx, const ChainConfig& config, SlotRegions* regions);
  // The sparse monopulse keeps one difference-beam slot per CPI of a frame.
  void check_sparse_slot() const;
  cl::DeviceBuffer& power_destination();
  cl::DeviceBuffer* cross_destination();
  void detect(cl::DeviceBuffer& power, int cpi, int cpis, bool integrated);
  void fixed_point_cpi(int cpi, FrameTap* tap);  // device_chain_fixed_point.cpp
  void fixed_point_detect(cl::DeviceBuffer& power, int cpi, int cpis, bool integrated);

  cl::ClContext& ctx_;
  ChainConfig config_;
  std::optional<EchoSynthesizer> synth_;  // absent on a recorded chain
  std::optional<Beamformer> beams_;
  RangeDopplerProcessor range_doppler_;
  std::optional<CfarDetector> cfar_;
  std::optional<ThresholdDetector> threshold_;
  DetectionCompactor compactor_;
  std::unique_ptr<FixedPointProcessor> fixed_;
  std::optional<SparseMonopulse> sparse_;
  SaturationCounts saturations_{};
  cl::DeviceBuffer channel_cube_, power_, cross_, inc_power_, inc_cross_, mask_, status_;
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
  FrameIntegration integration_ = FrameIntegration::binary;
  int cpis_done_ = 0;
  cl::DeviceTimer timer_;
};

}  // namespace semta::dsp
