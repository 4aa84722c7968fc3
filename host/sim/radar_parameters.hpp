#pragma once
// The radar of a scene in SI units with the derived sizes of the chain
// (samples per PRI, pulse samples, FFT length, bins). Computed once from the
// Scene (the sampling grid by scenario::radar_grid, which the validation
// shares); every stage reads its numbers from here.
#include <cstddef>

#include "scenario/scene.hpp"

namespace semta::sim {

struct RadarParameters {
  // Waveform (SetupRadarScenario).
  double f_c = 0, lambda = 0, f_s = 0, t_p = 0, bw = 0, chirp_rate = 0, prf = 0, pri = 0;
  int n_p = 0;              // pulses per CPI = Doppler bins
  int samples_per_pri = 0;  // fast-time samples of the receive window, n_s = floor(f_s / prf)
  int samples_padded = 0;   // n_s rounded up to SEMTA_LANES (16, kernels/chain_abi.h): row length of the echo signal
  int pulse_samples = 0;    // samples of the transmitted pulse, ceil(t_p f_s)
  int n_fft = 0;            // range FFT length: smallest multiple of SEMTA_LANES >= n_s + pulse_samples - 1 that is 2,3,5,7-smooth

  // Array.
  int n_ant = 0;
  double element_spacing = 0;  // m
  double beamwidth_rad = 0;
  double mono_coeff = 0;
  int phase_bits = 0;
  int channels = 0;  // beamformed channels: 2 (sum, difference) with n_ant >= 2, else 1 (sum)

  // Power and noise.
  double tx_power_w = 0;  // total: n_ant channels of tx_pow
  double tx_gain = 0, rx_gain = 0, noise_figure = 0;  // linear
  double noise_power_w = 0;  // per element and complex sample: k T0 f_s F

  // Frames.
  double cpi_s = 0;  // n_p / prf
  int cpi_per_frame = 0;
  double frame_s = 0;  // time between frame starts

  // Axes.
  double range_bin_m = 0;      // c / (2 f_s)
  double velocity_bin_mps = 0; // lambda prf / (2 n_p)
  double range_resolution_m = 0;       // c / (2 bw)
  double velocity_resolution_mps = 0;  // lambda / (2 cpi_s)
  double sine_resolution = 0;          // lambda / (n_ant d), 0 for one element
  double unambiguous_velocity_mps = 0;  // lambda prf / 4: the Doppler axis spans +- this
  int range_gate_first = 0;    // first range bin inside rng_limits
  int range_gate_last = 0;     // last range bin inside rng_limits

  double range_of_bin(double bin) const { return bin * range_bin_m; }
  // Doppler bin d of the fftshifted axis (d = n_p/2 is zero Doppler) as a
  // radial velocity (range rate, positive receding): v = -f_D lambda / 2.
  double velocity_of_bin(double d) const { return -(d - n_p / 2) * velocity_bin_mps; }
  // The same bin as a Doppler frequency, f_D = (d - n_p/2) prf / n_p.
  double doppler_of_bin(double d) const { return (d - n_p / 2) * prf / n_p; }
  std::size_t cells() const { return static_cast<std::size_t>(n_p) * static_cast<std::size_t>(samples_per_pri); }
};

RadarParameters derive_radar(const scenario::Scene& scene);

// Smallest multiple of SEMTA_LANES (16) >= min_length whose prime factors
// are all in {2, 3, 5, 7}: every FFT backend does such lengths, and the
// lane-wide blocks of the beamforming kernels tile the rows exactly.
int smooth_fft_length(int min_length);

}  // namespace semta::sim
