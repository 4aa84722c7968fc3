#pragma once
// The sampling grid a scene's keys imply: wavelength, element spacing,
// samples per PRI and per pulse, range and velocity bins, CPI and frame
// length, frames per unit and the unambiguous intervals. Computed here once, from the keys
// alone, because two modules need it: the scene validation (this module
// checks the scene against it) and sim::derive_radar / sim::FrameClock
// (which pass it on to every stage). Nothing else computes these.
#include "scenario/scene.hpp"

namespace semta::scenario {

struct RadarGrid {
  double lambda_m = 0;                  // c / f_c
  double element_spacing_m = 0;         // element_spacing, or lambda / 2 when it is 0
  int samples_per_pri = 0;              // n_s = floor(f_s / prf): fast-time samples of the receive window
  int pulse_samples = 0;                // ceil(t_p f_s): samples of the transmitted pulse
  double range_bin_m = 0;               // c / (2 f_s)
  double velocity_bin_mps = 0;          // lambda prf / (2 n_p): one Doppler bin as a radial velocity
  double range_resolution_m = 0;        // c / (2 bw): the compressed pulse's resolution (not the bin)
  double velocity_resolution_mps = 0;   // lambda / (2 cpi_s): the CPI's Doppler resolution as a velocity
  double sine_resolution = 0;           // lambda / (n_ant d): the array's resolution in sin(angle); 0 for one element
  double cpi_s = 0;                     // n_p / prf
  double unambiguous_range_m = 0;       // c / (2 prf)
  double window_end_m = 0;              // range of the last sample of the receive window, (n_s - 1) range_bin
  double unambiguous_velocity_mps = 0;  // lambda prf / 4: the Doppler axis spans +- this
  double frame_s = 0;                   // time between frame starts: frame_time, or cpi_per_frame CPIs when 0
  // Frames per unit, floor(simulation_time / frame_s), at least 1; a double
  // so that a huge count is checked before it is narrowed.
  double frames = 1;
};

RadarGrid radar_grid(const Scene& scene);

// Frames of a run of simulation_time_s at one frame per frame_s:
// floor(simulation_time / frame_s) (1e-9: a whole number of frames up to
// rounding counts as whole), at least 1. RadarGrid::frames and
// sim::FrameClock both take it from here.
double frame_count(double simulation_time_s, double frame_s);

}  // namespace semta::scenario
