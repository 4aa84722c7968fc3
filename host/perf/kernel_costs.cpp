#include "perf/kernel_costs.hpp"

#include <array>
#include <functional>
#include <utility>

#include "cl/tuning/launch_tuning.hpp"

namespace semta::perf {

KernelShape kernel_shape(const dsp::ChainConfig& config) {
  const auto& r = config.radar;
  KernelShape s;
  s.n_p = r.n_p;
  s.n_s = r.samples_per_pri;
  s.n_s_pad = r.samples_padded;
  s.n_fft = r.n_fft;
  s.pulse_samples = r.pulse_samples;
  s.channels = r.channels;
  s.cube_channels = config.sparse_difference ? 1 : r.channels;
  s.tables = config.tables;
  s.scatterers = config.scatterers;
  s.cpis_per_frame = r.cpi_per_frame;
  s.sparse_difference = config.sparse_difference;
  s.real_bytes = config.precision == dsp::Precision::fp64 ? 8 : 4;
  return s;
}

namespace {

// Operation counts of the shared device helpers, counted from their source.
// Philox4x32-10 (kernels/philox_v16.h), per draw of 4 words: 10 rounds of
// 2 mulhi (a 64-bit product and a shift: 2 each), 2 mullo, 4 xor.
constexpr double kPhiloxOps = 10 * (2 * 2 + 2 + 4);
// One Box-Muller pair (kernels/noise.h): 2 uniforms (shift, convert, add,
// mul: 4 each), log_v (fastmath.h: 12 bit and arithmetic ops, 5 FMAs), sqrt
// and the -2 product, cis_cycles_v (argument reduction 8, two polynomials of
// 4 and 5 FMAs, the quadrant selects 8), r cos and r sin.
constexpr double kBoxMullerPairOps = 2 * 4 + (12 + 5 * 2) + 2 + (8 + 9 * 2 + 8) + 2;
// cis_cycles (scalar, the same polynomial): argument reduction, polynomials, selects.
constexpr double kCisOps = 8 + 9 * 2 + 8;

using Model = std::function<KernelCost(const KernelShape&)>;

struct Entry {
  std::string_view kernel;
  std::string_view family;
  Model model;  // empty: no cost model
};

double d(int v) { return static_cast<double>(v); }

const std::array<Entry, 16>& entries() {
  static const std::array<Entry, 16> table = {{
      // Grid (n_s_pad / 64, n_p, T). Writes the echo signal; reads each
      // table entry (first, end: int; amp, psi0, dpsi_hi, dpsi_lo, w_re,
      // w_im: real), the pulse windows (int2) and the chirp (complex).
      // Ops: bench/echo_bench.cpp's 26 per in-window scatterer-sample
      // (phase, cis once per work-item, the recurrence, the accumulation),
      // every scatterer's window taken as the whole pulse (L samples), plus
      // the chirp's complex product (6) per sample.
      {"synthesize_echo", "echo_synthesis.cl",
       [](const KernelShape& s) {
         const double rb = s.real_bytes, rows = d(s.tables) * d(s.n_p), entries = rows * d(s.scatterers);
         return KernelCost{rows * d(s.n_s_pad) * 2 * rb + entries * (2 * 4 + 6 * rb) + rows * 8 + d(s.n_s_pad) * 2 * rb,
                           26 * entries * d(s.pulse_samples) + 6 * rows * d(s.n_s_pad),
                           "T n_p n_s_pad 2b (signal) + T n_p M (8 + 6b) (table) + 8 T n_p (windows) + 2b n_s_pad (chirp)",
                           "26 T n_p M L + 6 T n_p n_s_pad"};
       }},
      // Grid (n_fft / 16, n_p). Reads the echo signal's n_s samples per
      // pulse, writes the cube rows (padding included) and, with a sparse
      // difference beam, the unpadded difference beam. Ops per sample: one
      // Philox draw, two Box-Muller pairs (the two beams' noise), and per
      // channel the complex gain times the signal plus the scaled noise (10).
      {"beamform_factorised", "beamform.cl",
       [](const KernelShape& s) {
         const double rb = s.real_bytes, samples = d(s.n_p) * d(s.n_s);
         const double diff = s.sparse_difference ? d(s.n_p) * d(s.n_s_pad) * 2 * rb : 0.0;
         return KernelCost{samples * 2 * rb + d(s.cube_channels) * d(s.n_p) * d(s.n_fft) * 2 * rb + diff,
                           samples * (kPhiloxOps + d(s.channels) * (kBoxMullerPairOps + 10)),
                           "n_p n_s 2b (signal) + C_cube n_p n_fft 2b (cube) + [sparse] n_p n_s_pad 2b (difference beam)",
                           "n_p n_s (100 Philox + C (68 Box-Muller pair + 10))"};
       }},
      {"beamform_elements", "beamform.cl", {}},
      {"element_cube", "beamform.cl", {}},
      // Grid (n_fft / 16, n_p C_cube). Reads and writes the cube; reads the
      // filter once. Ops per bin: the Doppler weight times H (2), the complex product (6).
      {"spectrum_multiply", "range_doppler.cl",
       [](const KernelShape& s) {
         const double rb = s.real_bytes, bins = d(s.n_p) * d(s.cube_channels) * d(s.n_fft);
         return KernelCost{bins * 2 * 2 * rb + d(s.n_fft) * 2 * rb + d(s.n_p) * rb, 8 * bins,
                           "2 n_p C_cube n_fft 2b (cube in, out) + n_fft 2b (filter) + n_p b (window)",
                           "8 n_p C_cube n_fft"};
       }},
      // Grid (n_s, n_p). Reads the n_s bins of each Doppler row of every cube
      // channel; writes power (and cross with two channels), and the sum
      // beam's value with a sparse difference beam. Accumulating launches
      // (an incoherent frame's CPIs after the first) also read the sums: not
      // counted. Ops: |S|^2 (3), Re(D conj S) (3), the finite check (1).
      {"power_cross", "range_doppler.cl",
       [](const KernelShape& s) {
         const double rb = s.real_bytes, cells = d(s.n_p) * d(s.n_s);
         const double outputs = s.cube_channels > 1 ? 2 : 1;
         return KernelCost{cells * (d(s.cube_channels) * 2 * rb + outputs * rb + (s.sparse_difference ? 2 * rb : 0.0)),
                           cells * (4 + 3 * (outputs - 1)),
                           "n_p n_s (C_cube 2b + (1 + [C_cube > 1]) b + [sparse] 2b); accumulation's read of the sums not counted",
                           "n_p n_s (4 + 3 [C_cube > 1])"};
       }},
      // Grid (n_p). Reads the power cube, writes the double prefix sums
      // (n_s + 1 per row). Ops per cell: 4 log-step adds and the carry.
      {"cfar_row_prefix", "cfar.cl",
       [](const KernelShape& s) {
         return KernelCost{d(s.n_p) * d(s.n_s) * s.real_bytes + d(s.n_p) * (d(s.n_s) + 1) * 8, 5 * d(s.n_p) * d(s.n_s),
                           "n_p n_s b (power) + 8 n_p (n_s + 1) (prefix sums)", "5 n_p n_s"};
       }},
      // Grid (n_s / 16). Reads power, prefix sums and alpha; writes the noise
      // estimate and reads and writes the hit mask. Ops per cell: the two
      // windows' running sums (4 each), the mean (2), the test (2).
      {"cfar_detect", "cfar.cl",
       [](const KernelShape& s) {
         const double cells = d(s.n_p) * d(s.n_s);
         return KernelCost{cells * s.real_bytes + d(s.n_p) * (d(s.n_s) + 1) * 8 + d(s.n_s) * 8 + cells * s.real_bytes +
                               cells * 2 * 4,
                           12 * cells,
                           "n_p n_s b (power) + 8 n_p (n_s + 1) (prefix) + 8 n_s (alpha) + n_p n_s b (noise) + 8 n_p n_s (mask in, out)",
                           "12 n_p n_s"};
       }},
      // Grid (cells / 4096). Reads the mask; ops per cell: popcount, 3
      // compares, the range bin's step, the count.
      {"count_hits", "compact.cl",
       [](const KernelShape& s) {
         const double cells = d(s.n_p) * d(s.n_s);
         return KernelCost{cells * 4 + (cells / 4096 + 1) * 4, 6 * cells, "4 n_p n_s (mask) + 4 groups (counts)",
                           "6 n_p n_s"};
       }},
      // One work-item over the chunk counts.
      {"scan_counts", "compact.cl",
       [](const KernelShape& s) {
         const double groups = d(s.n_p) * d(s.n_s) / 4096 + 1;
         return KernelCost{groups * 2 * 4, 2 * groups, "8 groups (counts in, offsets out)", "2 groups"};
       }},
      // Grid (cells / 4096). Reads the mask and the offsets; per declared cell
      // reads power, cross, noise and writes a 4-real record. The clearing
      // writes of set mask words are not counted. Ops: a test per cell, 8 per
      // declared cell (the test, 3 scalings, the record).
      {"emit_hits", "compact.cl",
       [](const KernelShape& s) {
         const double cells = d(s.n_p) * d(s.n_s), declared = s.declared_cells_per_launch;
         return KernelCost{cells * 4 + declared * 7 * s.real_bytes, 2 * cells + 8 * declared,
                           "4 n_p n_s (mask) + D 7b (power, cross, noise in; record out); clearing writes not counted",
                           "2 n_p n_s + 8 D"};
       }},
      // Grid (n_p, D K). Per (declared cell, CPI, pulse): L difference-beam
      // samples in, the L taps once, one partial sum out; 8 ops per tap
      // (complex multiply-add) and the window weight (2).
      {"difference_range_taps", "sparse_monopulse.cl",
       [](const KernelShape& s) {
         const double rb = s.real_bytes, items = s.declared_cells_per_launch * d(s.cpis_per_frame) * d(s.n_p);
         return KernelCost{items * (d(s.pulse_samples) * 2 * rb + 2 * rb) + d(s.pulse_samples) * 2 * rb,
                           items * (8 * d(s.pulse_samples) + 2),
                           "D K n_p (L 2b + 2b) + L 2b (taps)", "D K n_p (8 L + 2)"};
       }},
      // Grid (D). Per (cell, CPI): n_p partial sums in with a twiddle each
      // (cis, 34) and a complex multiply-add (8), the kept sum beam value
      // in, Re(D conj S) (3); one cross value out per cell.
      {"doppler_cross", "sparse_monopulse.cl",
       [](const KernelShape& s) {
         const double rb = s.real_bytes, pairs = s.declared_cells_per_launch * d(s.cpis_per_frame);
         return KernelCost{pairs * (d(s.n_p) * 2 * rb + 2 * rb) + s.declared_cells_per_launch * rb,
                           pairs * (d(s.n_p) * (kCisOps + 8) + 3), "D K (n_p 2b + 2b) + D b",
                           "D K (n_p (34 + 8) + 3)"};
       }},
      // Grid (n_s, n_p). Reads the power plane (every cell counted, the
      // range gate aside: an upper bound by the gated-out share) into the
      // 4096-bin histogram (atomic increments: in cache, counted once).
      // Ops per cell: the finite test, the gate (2), the bin (shift,
      // clamp), the increment.
      {"noise_histogram", "threshold.cl",
       [](const KernelShape& s) {
         const double cells = d(s.n_p) * d(s.n_s);
         return KernelCost{cells * s.real_bytes + 4096 * 4, 6 * cells, "n_p n_s b (power) + 4 4096 (histogram)",
                           "6 n_p n_s"};
       }},
      // One work-item: the median's bin by a running sum over the 4096
      // bins, which it then zeroes. Ops: 2 per bin.
      {"noise_floor", "threshold.cl",
       [](const KernelShape&) { return KernelCost{2 * 4096 * 4, 2 * 4096, "2 4 4096 (bins in, zeroed)", "2 4096"}; }},
      // Grid (n_s, n_p). Reads the power plane; the mask words of detections
      // only (not counted). Ops per cell: the gate (2), the product and the test.
      {"threshold_detect", "threshold.cl",
       [](const KernelShape& s) {
         const double cells = d(s.n_p) * d(s.n_s);
         return KernelCost{cells * s.real_bytes, 4 * cells, "n_p n_s b (power); detections' mask words not counted",
                           "4 n_p n_s"};
       }},
  }};
  return table;
}

const Entry* find(std::string_view kernel) {
  for (const auto& e : entries())
    if (e.kernel == kernel) return &e;
  return nullptr;
}

}  // namespace

std::string_view kernel_family(std::string_view kernel) {
  if (const auto* e = find(kernel)) return e->family;
  if (const auto k = cl::tuned_kernel_named(kernel)) return cl::tuned_kernel_info(*k).family;
  return {};
}

std::optional<KernelCost> kernel_cost(std::string_view kernel, const KernelShape& shape) {
  const auto* e = find(kernel);
  if (!e || !e->model) return std::nullopt;
  return e->model(shape);
}

}  // namespace semta::perf
