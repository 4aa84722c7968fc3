#pragma once
// Bytes moved and operations done by one launch of each kernel of the float
// chain, counted from the kernel's own grid and shapes (its header comment
// in kernels/<family>.cl), for a roofline: a benchmark divides them by the
// launch's device time (perf/kernel_bench.hpp).
//
// Bytes are the compulsory traffic: every buffer element a launch reads or
// writes, counted once (a small table every work-item reads, like the
// matched filter, counts once too). Where a launch's traffic depends on the
// data (accumulating launches also read the sums; emit_hits rewrites only
// the set mask words) the count is the lower bound and the formula says so.
// Operations: arithmetic operations per launch, a floating-point or 32-bit
// integer operation counting 1 and an FMA 2, counted from the kernel's
// source; compare with the device's fp32 FMA peak (2 per lane per FMA,
// kernels/fma_peak.cl). Each formula is written out in `bytes_formula` and
// `ops_formula`, in the shape names below, for the report to show.
#include <optional>
#include <string>
#include <string_view>

#include "dsp/device_chain.hpp"

namespace semta::perf {

// The sizes that set the kernels' grids, from the chain's configuration,
// plus the one data-dependent size: how many cells the detectors declared.
struct KernelShape {
  int n_p = 0;             // pulses per CPI = Doppler rows
  int n_s = 0;             // samples per PRI = range bins
  int n_s_pad = 0;         // n_s rounded up to 16 (echo signal rows)
  int n_fft = 0;           // range FFT length
  int pulse_samples = 0;   // L: transmitted pulse, matched-filter taps
  int channels = 0;        // beamformed channels (2: sum and difference)
  int cube_channels = 0;   // channels in the FFT cube (1 when the difference beam is sparse)
  int tables = 0;          // synthesis tables (n_ant per element, else 1)
  int scatterers = 0;      // per table and pulse
  int cpis_per_frame = 0;  // K
  bool sparse_difference = false;
  int real_bytes = 4;      // 4 (fp32) or 8 (precision = "double")
  double declared_cells_per_launch = 0;  // of difference_range_taps / doppler_cross / emit_hits launches
};

KernelShape kernel_shape(const dsp::ChainConfig& config);

struct KernelCost {
  double bytes = 0;  // per launch
  double ops = 0;    // per launch
  std::string bytes_formula;
  std::string ops_formula;
};

// The kernel family (kernels/<family>.cl) of an OpenCL function name of the
// chain; "" when unknown.
std::string_view kernel_family(std::string_view kernel);

// nullopt: no cost model for that kernel (the report gives its time only).
std::optional<KernelCost> kernel_cost(std::string_view kernel, const KernelShape& shape);

}  // namespace semta::perf
