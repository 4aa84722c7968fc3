#include "metrics/track_to_truth.hpp"

#include <algorithm>
#include <map>
#include <limits>
#include <string>
#include <utility>

#include "core/errors.hpp"

namespace semta::metrics {

bool TrackTruthAssociation::active_at(double t) const {
  return std::any_of(intervals.begin(), intervals.end(), [t](const TimeInterval& i) { return i.contains(t); });
}

double TrackTruthAssociation::duration_s() const {
  double d = 0;
  for (const auto& i : intervals) d += i.duration_s();
  return d;
}

double TrackTruthAssociation::last_time_s() const { return intervals.empty() ? 0 : intervals.back().end_s; }

std::vector<double> TrackTruthAssociation::key_times() const {
  std::vector<double> keys;
  for (const auto& i : intervals) {
    keys.push_back(i.start_s);
    keys.push_back(i.end_s);
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return keys;
}

void check(const TrackToTruthParameters& parameters) {
  if (!(parameters.association_threshold_m > 0))
    throw ConfigError("track-to-truth association: the threshold must be > 0, got " +
                      std::to_string(parameters.association_threshold_m));
  // One pair would confirm an association of no duration, which Stone
  // Soup's TimeRange refuses (start < end).
  if (parameters.consec_pairs_confirm < 2 || parameters.consec_misses_end < 1)
    throw ConfigError("track-to-truth association: consec_pairs_confirm must be >= 2 and consec_misses_end >= 1");
}

namespace {

// The union of closed intervals, merged where they overlap or touch
// (Stone Soup's CompoundTimeRange: _remove_overlap, _fuse_components).
std::vector<TimeInterval> merged(std::vector<TimeInterval> intervals) {
  std::sort(intervals.begin(), intervals.end(),
            [](const TimeInterval& a, const TimeInterval& b) { return a.start_s < b.start_s; });
  std::vector<TimeInterval> out;
  for (const auto& i : intervals) {
    if (!out.empty() && i.start_s <= out.back().end_s)
      out.back().end_s = std::max(out.back().end_s, i.end_s);
    else
      out.push_back(i);
  }
  return out;
}

// "No truth" (Stone Soup's None): outside the range of the int ids.
constexpr long kNoTruth = std::numeric_limits<long>::min();

// The step's candidate for a track at `position`: the nearest truth strictly
// within the threshold, the first of equals.
long nearest_truth(const TimeStepStates& step, const Eigen::Vector3d& position, double threshold) {
  double best = threshold;
  long truth = kNoTruth;
  for (const auto& t : step.truths) {
    const double d = (position - t.position_m).norm();
    if (d < best) {
      best = d;
      truth = t.id;
    }
  }
  return truth;
}

}  // namespace

std::vector<TrackTruthAssociation> associate_tracks_to_truths(const std::vector<TimeStepStates>& steps,
                                                              const TrackToTruthParameters& parameters) {
  check(parameters);
  for (std::size_t k = 1; k < steps.size(); ++k)
    if (!(steps[k].time_s > steps[k - 1].time_s))
      throw InternalError("track-to-truth association: time steps not in strictly increasing time");

  // Each track's states in time order: (step index, state index).
  std::map<int, std::vector<std::pair<std::size_t, std::size_t>>> track_states;
  for (std::size_t k = 0; k < steps.size(); ++k)
    for (std::size_t s = 0; s < steps[k].tracks.size(); ++s) track_states[steps[k].tracks[s].id].emplace_back(k, s);

  std::map<std::pair<int, int>, std::vector<TimeInterval>> intervals;  // (track, truth) -> intervals
  for (const auto& [track, states] : track_states) {
    long current = kNoTruth, potential = kNoTruth;
    int potential_successes = 0, failures = 0;
    double potential_start = 0, start = 0, end = 0;
    for (const auto& [k, s] : states) {
      const double t = steps[k].time_s;
      const long nearest =
          nearest_truth(steps[k], steps[k].tracks[s].position_m, parameters.association_threshold_m);
      if (current == kNoTruth) {
        if (nearest == kNoTruth) {
          potential_successes = 0;
          potential = kNoTruth;
        } else if (potential != nearest) {
          potential = nearest;
          potential_successes = 1;
          potential_start = t;
        } else {
          ++potential_successes;
        }
        if (potential_successes >= parameters.consec_pairs_confirm) {
          current = nearest;
          start = potential_start;
          end = t;
          potential = kNoTruth;
          potential_successes = 0;
        }
      } else {
        if (nearest == current) {
          failures = 0;
          end = t;
        } else {
          ++failures;
          if (nearest != kNoTruth && nearest == potential) {
            ++potential_successes;
          } else {
            potential = nearest;
            potential_start = t;
            potential_successes = 1;
          }
        }
        if (failures >= parameters.consec_misses_end) {
          intervals[{track, static_cast<int>(current)}].push_back({start, end});
          if (potential_successes >= parameters.consec_pairs_confirm) {
            current = potential;
            start = potential_start;
            end = t;
          } else {
            current = kNoTruth;
          }
        }
      }
    }
    if (current != kNoTruth) intervals[{track, static_cast<int>(current)}].push_back({start, end});
  }

  std::vector<TrackTruthAssociation> out;
  for (auto& [pair, list] : intervals) out.push_back({pair.first, pair.second, merged(std::move(list))});
  return out;
}

}  // namespace semta::metrics
