#pragma once
// The monopulse coefficient of a uniform linear array (radar.mono_coeff =
// "auto"): the inverse slope of the ratio Re(delta / sum) of the array's own
// sum and difference beams (sim/array.hpp) against sine space at the beam
// axis. The difference beam is the two half arrays in antiphase, whose phase
// centres lie +-N d / 4 from the array centre, so without phase quantisation
//   delta / sum = j tan(pi N d (u - u_s) / (2 lambda))  (times -j of the difference weights),
//   Re(delta / sum) ~ (pi N d / (2 lambda)) (u - u_s),   mono_coeff = 2 lambda / (pi N d)
// (Sherman and Barton, "Monopulse Principles and Techniques", 2nd ed.,
// sec. 4.3: the slope of a phase-comparison monopulse with baseline N d / 2).
// The 8-element lambda/2 array gives 2 / (4 pi) = 0.159, the seed's value.
// With phase_bits the quantised weights move the slope with the steering, so
// the slope is measured numerically on the quantised beams (central
// difference at u_s) and averaged over the search sector in 1 degree steps.
#include "sim/radar_parameters.hpp"

namespace semta::sim {

// NaN for a single element (no difference beam). `radar` needs lambda,
// n_ant, element_spacing and phase_bits.
double array_mono_coeff(const RadarParameters& radar, double sector_min_rad, double sector_max_rad);

}  // namespace semta::sim
