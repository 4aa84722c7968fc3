#include "metrics/siap.hpp"

#include <algorithm>
#include <map>

namespace semta::metrics {
namespace {

const ObjectState* find(const std::vector<ObjectState>& states, int id) {
  const auto it = std::find_if(states.begin(), states.end(), [id](const ObjectState& s) { return s.id == id; });
  return it == states.end() ? nullptr : &*it;
}

double ratio(double numerator, double denominator, double otherwise) {
  return denominator != 0 ? numerator / denominator : otherwise;
}

// TT_j: the measure of the union of the truth's association intervals
// within [first, last] of its times (Stone Soup walks the truth's
// consecutive time pairs and removes what each association covers).
double time_tracked(const std::vector<const TrackTruthAssociation*>& associations, double first, double last) {
  std::vector<TimeInterval> clipped;
  for (const auto* a : associations)
    for (const auto& i : a->intervals) {
      const double s = std::max(i.start_s, first), e = std::min(i.end_s, last);
      if (s < e) clipped.push_back({s, e});
    }
  std::sort(clipped.begin(), clipped.end(),
            [](const TimeInterval& a, const TimeInterval& b) { return a.start_s < b.start_s; });
  double total = 0, reach = first;
  for (const auto& i : clipped) {
    const double s = std::max(i.start_s, reach);
    if (i.end_s > s) {
      total += i.end_s - s;
      reach = i.end_s;
    }
  }
  return total;
}

// NU_j, Stone Soup's min_num_tracks_needed_to_track: walk the truth's
// times; at a time some association covers, take the first such in the
// order (latest last time first; ties: lowest track id), count it and
// jump past the end of its interval holding that time. A walk that lands
// on a time that is only the end of an interval, or whose end is not one of
// the truth's times, stops there (Stone Soup's `index` raises ValueError and
// it breaks), as the transcription does.
int tracks_needed(std::vector<const TrackTruthAssociation*> associations, const std::vector<double>& times) {
  if (associations.empty()) return 0;
  std::stable_sort(associations.begin(), associations.end(),
                   [](const auto* a, const auto* b) { return a->last_time_s() > b->last_time_s(); });
  int needed = 0;
  std::size_t index = 0;
  while (index < times.size()) {
    const double now = times[index];
    const auto it = std::find_if(associations.begin(), associations.end(),
                                 [now](const auto* a) { return a->active_at(now); });
    if (it == associations.end()) {
      ++index;
      continue;
    }
    const std::vector<double> keys = (*it)->key_times();
    const auto key = std::find(keys.begin(), keys.end(), now);
    const bool starts_here = key != keys.end() && (key - keys.begin()) % 2 == 0;
    const auto end = starts_here ? std::upper_bound(keys.begin(), keys.end(), now)
                                 : std::lower_bound(keys.begin(), keys.end(), now);
    ++needed;
    if (end == keys.end()) break;
    const auto next = std::find(times.begin() + static_cast<std::ptrdiff_t>(index) + 1, times.end(), *end);
    if (next == times.end()) break;
    index = static_cast<std::size_t>(next - times.begin()) + 1;
  }
  return needed;
}

}  // namespace

Siap siap(const std::vector<TimeStepStates>& steps, const std::vector<TrackTruthAssociation>& associations) {
  Siap out;
  double j_sum = 0, jt_sum = 0, n_sum = 0, na_sum = 0, pa_sum = 0, va_sum = 0;
  for (const auto& step : steps) {
    double jt = 0, na = 0, pa = 0, va = 0;
    std::vector<int> truths_associated, tracks_associated;
    for (const auto& a : associations) {
      if (!a.active_at(step.time_s)) continue;
      truths_associated.push_back(a.truth);
      tracks_associated.push_back(a.track);
      const ObjectState* track = find(step.tracks, a.track);
      const ObjectState* truth = find(step.truths, a.truth);
      if (track && truth) {
        pa += (track->position_m - truth->position_m).norm();
        va += (track->velocity_mps - truth->velocity_mps).norm();
      }
    }
    for (auto* ids : {&truths_associated, &tracks_associated}) {
      std::sort(ids->begin(), ids->end());
      ids->erase(std::unique(ids->begin(), ids->end()), ids->end());
    }
    jt = static_cast<double>(truths_associated.size());
    na = static_cast<double>(tracks_associated.size());
    const double j = static_cast<double>(step.truths.size()), n = static_cast<double>(step.tracks.size());
    j_sum += j;
    jt_sum += jt;
    n_sum += n;
    na_sum += na;
    pa_sum += pa;
    va_sum += va;
    out.at_times.push_back({step.time_s, ratio(jt, j, 0), ratio(na, jt, 1), ratio(n - na, n, 0), ratio(pa, na, 0),
                            ratio(va, na, 0)});
  }
  out.completeness = ratio(jt_sum, j_sum, 0);
  out.ambiguity = ratio(na_sum, jt_sum, 1);
  out.spuriousness = ratio(n_sum - na_sum, n_sum, 0);
  out.position_accuracy_m = ratio(pa_sum, na_sum, 0);
  out.velocity_accuracy_mps = ratio(va_sum, na_sum, 0);

  // Per truth: its times and its associations (in track id order: the
  // associations come sorted by track, then truth).
  std::map<int, std::vector<double>> truth_times;
  for (const auto& step : steps)
    for (const auto& t : step.truths) truth_times[t.id].push_back(step.time_s);
  double changes = 0, tracked = 0, longest = 0, lifetime = 0;
  for (const auto& [truth, times] : truth_times) {
    std::vector<const TrackTruthAssociation*> mine;
    for (const auto& a : associations)
      if (a.truth == truth) mine.push_back(&a);
    const int needed = tracks_needed(mine, times);
    if (needed > 0) changes += needed - 1;
    if (!mine.empty()) tracked += time_tracked(mine, times.front(), times.back());
    double best = 0;
    for (const auto* a : mine) best = std::max(best, a->duration_s());
    longest += best;
    lifetime += times.back() - times.front();
  }
  out.track_number_change_rate_per_s = ratio(changes, tracked, 0);
  out.longest_track_segment = ratio(longest, lifetime, 0);
  return out;
}

Siap siap(const std::vector<TimeStepStates>& steps, const TrackToTruthParameters& parameters) {
  return siap(steps, associate_tracks_to_truths(steps, parameters));
}

}  // namespace semta::metrics
