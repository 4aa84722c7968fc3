#pragma once
// The sampling grid a scene's [radar] keys imply: wavelength, element
// spacing, samples per PRI and per pulse, range bin, CPI length and the
// unambiguous intervals. Computed here once, from the keys alone, because
// two modules need it: the scene validation (this module checks the scene
// against it) and sim::derive_radar (which passes it on to every stage in
// sim::RadarParameters). Nothing else computes these.
#include "scenario/scene.hpp"

namespace semta::scenario {

struct RadarGrid {
  double lambda_m = 0;                  // c / f_c
  double element_spacing_m = 0;         // element_spacing, or lambda / 2 when it is 0
  int samples_per_pri = 0;              // n_s = floor(f_s / prf): fast-time samples of the receive window
  int pulse_samples = 0;                // ceil(t_p f_s): samples of the transmitted pulse
  double range_bin_m = 0;               // c / (2 f_s)
  double cpi_s = 0;                     // n_p / prf
  double unambiguous_range_m = 0;       // c / (2 prf)
  double window_end_m = 0;              // range of the last sample of the receive window, (n_s - 1) range_bin
  double unambiguous_velocity_mps = 0;  // lambda prf / 4: the Doppler axis spans +- this
};

RadarGrid radar_grid(const RadarSetup& radar);

}  // namespace semta::scenario
