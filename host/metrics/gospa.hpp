#pragma once
// GOSPA, the generalised optimal sub-pattern assignment metric between the
// tracks and the truths of one time step (A. S. Rahmathullah,
// A. F. Garcia-Fernandez, L. Svensson, "Generalized optimal sub-pattern
// assignment metric", FUSION 2017, arXiv:1601.05585), with alpha = 2, where
// it splits into localisation, missed and false parts (eq. 2 of the paper):
//
//   d(X, Y)^p = min over assignments gamma of
//               sum_{(i,j) in gamma} d(x_i, y_j)^p       localisation
//             + c^p / 2 (|X| - |gamma|)                  missed truths
//             + c^p / 2 (|Y| - |gamma|)                  false tracks
//
// with d the Euclidean distance between positions, pairs restricted to
// d < c. Computed as Stone Soup 1.9.1's GOSPAMetric.compute_gospa_metric
// computes it: a rectangular assignment of min(|X|, |Y|) pairs over
// min(d, c)^p (the LAPJV solver, track/linear_assignment.hpp, on the truths x
// tracks matrix as Stone Soup orients it); an assigned pair at the cut-off
// counts as one missed truth and one false track. The parts are in units of
// distance^p, as Stone Soup reports them; distance = (sum of parts)^(1/p).
// Stone Soup's optional switching term (penalty 0 by default) is not part
// of it. Both sets empty: every value 0.
#include <vector>

#include "metrics/target_states.hpp"
#include "track/linear_assignment.hpp"

namespace semta::metrics {

struct GospaParameters {
  double p = 2;         // 1 <= p < inf
  double cutoff_m = 0;  // c > 0
};

struct Gospa {
  double distance = 0;      // (localisation + missed + false_tracks)^(1/p), metres
  double localisation = 0;  // sum of d^p over assigned pairs with d < c, m^p
  double missed = 0;        // c^p / 2 per truth without a track, m^p
  double false_tracks = 0;  // c^p / 2 per track without a truth, m^p
};

// Throws ConfigError when p < 1, p is not finite or c <= 0.
void check(const GospaParameters& parameters);

Gospa gospa(const std::vector<ObjectState>& tracks, const std::vector<ObjectState>& truths,
            const GospaParameters& parameters, track::LinearAssignmentSolver& solver);

// One value per time step, in the steps' order.
std::vector<Gospa> gospa_over_time(const std::vector<TimeStepStates>& steps, const GospaParameters& parameters);

}  // namespace semta::metrics
