#pragma once
// Which truth each track follows, and when: Stone Soup 1.9.1's TrackToTruth
// associator (stonesoup/dataassociator/tracktotrack.py), transcribed step for
// step so that the SIAP measures (siap.hpp) built on it equal Stone Soup's.
//
// Per track, over the time steps where it has a state, in time order:
//   * the nearest truth present at that step whose position is strictly
//     within association_threshold (Euclidean, positions) is the step's
//     candidate (none if no truth is that close; ties: the truth first in
//     the step's list, where Stone Soup takes the first of an unordered set);
//   * without a current truth, a candidate seen consec_pairs_confirm steps in
//     a row becomes the current truth, the association starting at the first
//     of those steps;
//   * with a current truth, a step whose candidate is another truth (or none)
//     is a miss; consec_misses_end misses in a row end the association at
//     the last step the current truth was the candidate. A different truth
//     that was the candidate on consec_pairs_confirm of the missed steps
//     (counted since it first appeared and not reset by a step of the
//     current truth) takes over at once from its first such step;
//   * an association still open when the track ends closes at its last match.
// Stone Soup carries its counters across an association's end (the miss count
// is not reset when an association ends or a new one starts, the candidate's
// run is not reset by a matching step); so does this transcription.
//
// A track and a truth associated more than once have one association whose
// time is the union of the closed intervals (Stone Soup's AssociationSet
// merges a pair's TimeRanges into one CompoundTimeRange).
#include <vector>

#include "metrics/target_states.hpp"

namespace semta::metrics {

struct TrackToTruthParameters {
  double association_threshold_m = 0;  // > 0
  int consec_pairs_confirm = 3;        // >= 2 (Stone Soup's default; 1 would make an association of no duration)
  int consec_misses_end = 2;           // >= 1 (Stone Soup's default)
};

// A closed interval of time, start_s <= end_s.
struct TimeInterval {
  double start_s = 0, end_s = 0;
  double duration_s() const { return end_s - start_s; }
  bool contains(double t) const { return start_s <= t && t <= end_s; }
};

// One (track, truth) pair and the times they were associated: disjoint,
// non-touching closed intervals in time order.
struct TrackTruthAssociation {
  int track = 0, truth = 0;
  std::vector<TimeInterval> intervals;
  bool active_at(double t) const;
  double duration_s() const;            // sum of the intervals' durations
  double last_time_s() const;           // the end of the last interval
  std::vector<double> key_times() const;  // every start and end, ascending, without repeats
};

// Throws ConfigError on a threshold <= 0, consec_pairs_confirm < 2 or consec_misses_end < 1.
void check(const TrackToTruthParameters& parameters);

// steps: in strictly increasing time; an id at most once per step.
// The associations are ordered by track id, then truth id.
std::vector<TrackTruthAssociation> associate_tracks_to_truths(const std::vector<TimeStepStates>& steps,
                                                              const TrackToTruthParameters& parameters);

}  // namespace semta::metrics
