#include "sim/radar_parameters.hpp"

#include <cmath>

#include "chain_abi.h"
#include "core/constants.hpp"
#include "scenario/radar_grid.hpp"
#include "sim/monopulse_slope.hpp"

namespace semta::sim {

int smooth_fft_length(int min_length) {
  for (int n = (std::max(min_length, 1) + SEMTA_LANES - 1) / SEMTA_LANES * SEMTA_LANES;; n += SEMTA_LANES) {
    int m = n;
    for (int p : {2, 3, 5, 7})
      while (m % p == 0) m /= p;
    if (m == 1) return n;
  }
}

RadarParameters derive_radar(const scenario::Scene& scene) {
  const auto& r = scene.radar;
  const auto grid = scenario::radar_grid(scene);
  RadarParameters p;
  p.f_c = r.f_c;
  p.lambda = grid.lambda_m;
  p.f_s = r.f_s;
  p.t_p = r.t_p;
  p.bw = r.bw;
  p.chirp_rate = r.bw / r.t_p;
  p.prf = r.prf;
  p.pri = 1.0 / r.prf;
  p.n_p = r.n_p;
  p.samples_per_pri = grid.samples_per_pri;
  p.samples_padded = (p.samples_per_pri + SEMTA_LANES - 1) / SEMTA_LANES * SEMTA_LANES;
  p.pulse_samples = grid.pulse_samples;
  p.n_fft = smooth_fft_length(p.samples_per_pri + p.pulse_samples - 1);

  p.n_ant = r.n_ant;
  p.element_spacing = grid.element_spacing_m;
  p.beamwidth_rad = deg_to_rad(r.beamwidth_deg);
  p.phase_bits = r.phase_bits;
  p.mono_coeff = r.mono_coeff ? *r.mono_coeff
                             : array_mono_coeff(p, deg_to_rad(r.search_sector_deg[0]), deg_to_rad(r.search_sector_deg[1]));
  p.channels = r.n_ant >= 2 ? 2 : 1;

  p.tx_power_w = r.n_ant * r.tx_pow;
  p.tx_gain = db_to_power(r.tx_ant_gain_db);
  p.rx_gain = db_to_power(r.rx_ant_gain_db);
  p.noise_figure = db_to_power(r.rx_nf_db);
  p.noise_power_w = kBoltzmann * kReferenceTemperature * r.f_s * p.noise_figure;

  p.cpi_s = grid.cpi_s;
  p.cpi_per_frame = r.cpi_per_frame;
  p.frame_s = grid.frame_s;

  p.range_bin_m = grid.range_bin_m;
  p.unambiguous_velocity_mps = grid.unambiguous_velocity_mps;
  p.velocity_bin_mps = grid.velocity_bin_mps;
  p.range_resolution_m = grid.range_resolution_m;
  p.velocity_resolution_mps = grid.velocity_resolution_mps;
  p.sine_resolution = grid.sine_resolution;
  p.range_gate_first = static_cast<int>(std::ceil(r.rng_limits[0] / p.range_bin_m));
  p.range_gate_last = std::min(p.samples_per_pri - 1, static_cast<int>(std::floor(r.rng_limits[1] / p.range_bin_m)));
  return p;
}

}  // namespace semta::sim
