#pragma once
// The scatterer table the echo synthesis kernel reads (kernels/echo_synthesis.cl):
// each return's sample window, amplitude and phase, with the large phases
// reduced in double here so the kernel's fp32 arithmetic never sees them
// (docs/ARCHITECTURE.md, "Numerics and determinism").
//
// For a return with delay tau and Doppler f_D, sample n (t_n = n / f_s) has phase (cycles)
//   phi(n) = -f_c tau + f_D t_n + (k/2) (t_n - tau - t_p/2)^2
//          = (k/2) t_n^2                                   -> the common chirp table C[n]
//          + psi0 + dpsi (n - n0)  (mod 1)                  -> this table,
// psi0 = frac(phi(n0) - (k/2) t_n0^2), dpsi = f_D / f_s - k (tau + t_p/2) / f_s wrapped
// to [-1/2, 1/2). frac(f_c tau) is taken in double before anything else: at
// 100 km and 10 GHz f_c tau ~ 7e6 cycles, which fp32 could not resolve.
#include <complex>
#include <cstdint>
#include <vector>

#include "sim/echo_model.hpp"
#include "sim/radar_parameters.hpp"

namespace semta::sim {

// Samples n with tau <= t_n < tau + t_p: [first, end). Not clipped to the
// receive window; the kernel and the reference clip.
struct SampleWindow {
  std::int64_t first = 0;
  std::int64_t end = 0;
};
SampleWindow pulse_sample_window(double delay_s, double t_p, double f_s);

struct EchoTable {
  int tables = 0, pulses = 0, scatterers = 0;
  std::vector<std::int32_t> first, end;   // clipped to [0, n_s]; first >= end means nothing in the window
  std::vector<std::int32_t> window;       // [table][pulse] pairs: union of the scatterers' clipped windows
  std::vector<double> amplitude;          // |A|, sqrt(W)
  std::vector<double> psi0_cycles;        // in [0, 1), includes arg(A)
  std::vector<double> dpsi_cycles;        // in [-1/2, 1/2)
};

EchoTable build_echo_table(const CpiEcho& echo, const RadarParameters& radar);

// C[n] = exp(j pi k (n / f_s)^2), n = 0 .. n_s - 1, evaluated in double.
std::vector<std::complex<double>> chirp_table(const RadarParameters& radar);

}  // namespace semta::sim
