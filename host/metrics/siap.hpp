#pragma once
// SIAP, the Single Integrated Air Picture attribute measures (Votruba et
// al., "Single Integrated Air Picture (SIAP) metrics implementation",
// SIAP SE Task Force, 2001), defined as Stone Soup 1.9.1's
// SIAPMetrics.compute_metric computes them (stonesoup/metricgenerator/
// tracktotruthmetrics.py) over the track-to-truth associations of
// track_to_truth.hpp. At each time t of the steps:
//   J(t)  truths present,            JT(t) truths in an association active at t,
//   N(t)  tracks present,            NA(t) tracks in an association active at t,
//   PA(t), VA(t)  sums over the associations active at t of the position and
//                 velocity distance (Euclidean) between track and truth;
// and per truth j: T_j its lifetime (last - first time), TT_j the time it is
// covered by any association within that lifetime, TL_j the longest total
// time of one track's association with it, NU_j the tracks needed to follow
// it (Stone Soup's min_num_tracks_needed_to_track, transcribed with its
// greedy walk; among associations that end at the same time the one of the
// lowest track id is taken first, where Stone Soup's order is that of a set).
//
//   completeness  C = sum JT / sum J          (0 when sum J = 0)
//   ambiguity     A = sum NA / sum JT         (1 when sum JT = 0)
//   spuriousness  S = sum (N - NA) / sum N    (0 when sum N = 0)
//   position accuracy  PA = sum PA(t) / sum NA, velocity accuracy VA alike (0 when sum NA = 0)
//   rate of track number changes  R = sum_{NU_j > 0} (NU_j - 1) / sum TT_j  (0 when sum TT_j = 0)
//   longest track segment  LS = sum TL_j / sum T_j  (0 when sum T_j = 0)
// and C, A, S, PA, VA at each time with the same fallbacks. Times in
// seconds (R is per second). An association active at a time where its
// track or truth has no state contributes to NA and JT but not to PA, VA
// (Stone Soup raises there).
#include <vector>

#include "metrics/target_states.hpp"
#include "metrics/track_to_truth.hpp"

namespace semta::metrics {

struct SiapAtTime {
  double time_s = 0;
  double completeness = 0, ambiguity = 1, spuriousness = 0, position_accuracy_m = 0, velocity_accuracy_mps = 0;
};

struct Siap {
  double completeness = 0, ambiguity = 1, spuriousness = 0;
  double position_accuracy_m = 0, velocity_accuracy_mps = 0;
  double track_number_change_rate_per_s = 0;
  double longest_track_segment = 0;
  std::vector<SiapAtTime> at_times;  // one per step
};

// steps: strictly increasing time; an id at most once per step.
Siap siap(const std::vector<TimeStepStates>& steps, const std::vector<TrackTruthAssociation>& associations);

// The two together: associate_tracks_to_truths, then siap.
Siap siap(const std::vector<TimeStepStates>& steps, const TrackToTruthParameters& parameters);

}  // namespace semta::metrics
