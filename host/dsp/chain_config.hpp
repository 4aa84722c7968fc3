#pragma once
// What the device chain (dsp/device_chain.hpp) is told to run, and what a
// saved frame reads back: engine::chain_config derives the config from the
// Plan once; the chain never reads a scene.
#include <complex>
#include <cstdint>
#include <optional>
#include <vector>

#include "cl/fft/fft_plan.hpp"
#include "dsp/fixed_point_processor.hpp"
#include "dsp/precision.hpp"
#include "dsp/processing_setup.hpp"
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

}  // namespace semta::dsp
