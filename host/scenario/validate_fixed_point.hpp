#pragma once
// Cross-key checks of [fixed_point] (each key already passed its schema
// bounds): every fraction fits its word, and the Doppler FFT length n_p is a
// power of two when simulation.fixed_point is on (the integer FFTs are radix 2).
#include "scenario/locations.hpp"
#include "scenario/scene.hpp"

namespace semta::scenario {

// Throws ConfigError naming the key, where it was set, what was expected and what was found.
void validate_fixed_point(const Scene& scene, const Locations& where);

}  // namespace semta::scenario
