#pragma once
// Joint probabilistic data association (JPDA): the probability that each
// gated measurement, or none, is a track's, when tracks share measurements
// (Y. Bar-Shalom, T. E. Fortmann, Tracking and Data Association, 1988,
// sec. 9.3; the parametric form with a Poisson clutter density lambda).
//
// A joint event theta gives each track at most one of its gated
// measurements, no measurement to two tracks. Its probability is
//
//   P(theta) = (1/c) prod_{t detected in theta} P_D N(z_theta(t); z_hat_t, S_t) / lambda
//                    prod_{t missed in theta}   (1 - P_D P_G)
//
// (c normalises over the events), and a track's marginal association
// probabilities are the sums over the events that give it measurement j,
// beta_tj, or none, beta_t0. This is Stone Soup 1.9.1's JPDA with its
// PDAHypothesiser given a clutter_spatial_density (the weights of
// stonesoup/hypothesiser/probability.py, the enumeration of
// stonesoup/dataassociator/probability.py), which tests/unit/jpda_vs_stonesoup.py
// checks it against.
//
// The events are enumerated exactly, by depth-first search over the tracks
// of one cluster at a time: tracks linked by a shared measurement, directly
// or through others (the joint probability factorises over clusters, so the
// marginals are those of the enumeration over all tracks at once). The
// number of events grows exponentially with a cluster's size;
// max_events_per_cluster bounds it (NumericalError beyond).
#include <cstddef>
#include <span>
#include <vector>

namespace semta::track {

struct JpdaParameters {
  double detection_probability = 0.9;  // P_D, in (0, 1]
  double gate_probability = 0.99;      // P_G, in (0, 1]: the gate holds a detected target's measurement
  double clutter_density = 1e-6;       // lambda > 0, false measurements per unit measurement volume
  std::size_t max_events_per_cluster = 1'000'000;
};

// One gated (track, measurement) pair and the Gaussian likelihood of the
// measurement under the track's measurement prediction, as its log:
// ln N(z; z_hat, S) = -(d^2 + ln det(2 pi S)) / 2.
struct JpdaPair {
  std::size_t track = 0;
  int measurement = 0;
  double log_likelihood = 0;
};

struct JpdaMarginals {
  std::vector<double> pair_probability;  // beta_tj, one per pair in the input order
  std::vector<double> missed_probability;  // beta_t0, one per track
};

// pairs: at most one per (track, measurement); tracks in [0, track_count).
// A track without pairs has beta_t0 = 1. Throws ConfigError on parameters
// out of range.
JpdaMarginals jpda_marginals(std::span<const JpdaPair> pairs, std::size_t track_count,
                             const JpdaParameters& parameters);

}  // namespace semta::track
