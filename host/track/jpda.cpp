#include "track/jpda.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>

#include "core/errors.hpp"

namespace semta::track {
namespace {

void check(const JpdaParameters& p) {
  if (!(p.detection_probability > 0 && p.detection_probability <= 1))
    throw ConfigError("JPDA: the detection probability must be in (0, 1]");
  if (!(p.gate_probability > 0 && p.gate_probability <= 1))
    throw ConfigError("JPDA: the gate probability must be in (0, 1]");
  if (!(p.clutter_density > 0) || !std::isfinite(p.clutter_density))
    throw ConfigError("JPDA: the clutter density must be finite and > 0");
}

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// Depth-first enumeration of one cluster's joint events.
struct ClusterEnumeration {
  const std::vector<std::vector<std::size_t>>* options;  // per cluster track: indices into pairs
  std::span<const JpdaPair> pairs;
  const std::vector<double>* pair_weight;
  const std::vector<double>* missed_weight;  // per cluster track
  std::vector<int> choice;                   // per cluster track: index into options, -1 missed
  std::vector<char> measurement_used;
  std::vector<int> local_measurement;        // per pair: its measurement's index within the cluster
  std::vector<double> pair_sum, missed_sum;  // unnormalised marginals
  double total = 0;
  std::size_t events = 0, max_events = 0;

  void visit(std::size_t t, double weight) {
    const auto& o = *options;
    if (t == o.size()) {
      if (++events > max_events)
        throw NumericalError("JPDA: a cluster of " + std::to_string(o.size()) + " tracks has more than " +
                             std::to_string(max_events) + " joint events");
      total += weight;
      for (std::size_t k = 0; k < o.size(); ++k) {
        if (choice[k] < 0)
          missed_sum[k] += weight;
        else
          pair_sum[o[k][static_cast<std::size_t>(choice[k])]] += weight;
      }
      return;
    }
    choice[t] = -1;
    visit(t + 1, weight * (*missed_weight)[t]);
    for (std::size_t h = 0; h < o[t].size(); ++h) {
      const std::size_t pair = o[t][h];
      const int m = local_measurement[pair];
      if (measurement_used[m]) continue;
      measurement_used[m] = 1;
      choice[t] = static_cast<int>(h);
      visit(t + 1, weight * (*pair_weight)[pair]);
      measurement_used[m] = 0;
    }
    choice[t] = -1;
  }
};

}  // namespace

JpdaMarginals jpda_marginals(std::span<const JpdaPair> pairs, std::size_t track_count,
                             const JpdaParameters& parameters) {
  check(parameters);
  JpdaMarginals out;
  out.pair_probability.assign(pairs.size(), 0.0);
  out.missed_probability.assign(track_count, 1.0);
  for (const auto& p : pairs)
    if (p.track >= track_count) throw InternalError("JPDA: a pair's track is out of range");

  // Each track's weights, normalised over the track (Stone Soup's
  // MultipleHypothesis(normalise=True)): this scales every joint event by
  // the same product, so the marginals do not change, and keeps products of
  // many tracks' likelihood densities in range. Formed from logs, less
  // their largest per track: ln(P_D N / lambda) and ln(1 - P_D P_G).
  const double log_missed =
      std::log1p(-parameters.detection_probability * parameters.gate_probability);
  const double log_detected = std::log(parameters.detection_probability) - std::log(parameters.clutter_density);
  std::vector<double> largest(track_count, log_missed);
  std::vector<char> has_pairs(track_count, 0);
  for (const auto& p : pairs) {
    largest[p.track] = std::max(largest[p.track], log_detected + p.log_likelihood);
    has_pairs[p.track] = 1;
  }
  std::vector<double> pair_weight(pairs.size()), missed_weight(track_count), track_sum(track_count, 0.0);
  for (std::size_t t = 0; t < track_count; ++t) {
    // A track without pairs is missed in every event: weight 1 (even when P_D P_G = 1).
    missed_weight[t] = has_pairs[t] ? std::exp(log_missed - largest[t]) : 1.0;
    track_sum[t] = missed_weight[t];
  }
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    pair_weight[i] = std::exp(log_detected + pairs[i].log_likelihood - largest[pairs[i].track]);
    track_sum[pairs[i].track] += pair_weight[i];
  }
  for (std::size_t i = 0; i < pairs.size(); ++i) pair_weight[i] /= track_sum[pairs[i].track];
  for (std::size_t t = 0; t < track_count; ++t) missed_weight[t] /= track_sum[t];

  // Clusters: tracks joined by a shared measurement (union-find).
  std::vector<int> parent(track_count);
  std::iota(parent.begin(), parent.end(), 0);
  std::map<int, std::size_t> first_track_of_measurement;
  for (const auto& p : pairs) {
    const auto [it, inserted] = first_track_of_measurement.emplace(p.measurement, p.track);
    if (!inserted) parent[find_root(parent, static_cast<int>(p.track))] = find_root(parent, static_cast<int>(it->second));
  }
  std::map<int, std::vector<std::size_t>> clusters;  // root -> tracks, ascending
  for (std::size_t t = 0; t < track_count; ++t) clusters[find_root(parent, static_cast<int>(t))].push_back(t);

  for (const auto& cluster : clusters) {
    const std::vector<std::size_t>& tracks = cluster.second;
    std::vector<std::vector<std::size_t>> options(tracks.size());
    std::vector<double> cluster_missed(tracks.size());
    std::map<std::size_t, std::size_t> local_track;
    for (std::size_t k = 0; k < tracks.size(); ++k) {
      local_track[tracks[k]] = k;
      cluster_missed[k] = missed_weight[tracks[k]];
    }
    std::map<int, int> local_measurement;
    ClusterEnumeration e;
    e.local_measurement.assign(pairs.size(), -1);
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const auto it = local_track.find(pairs[i].track);
      if (it == local_track.end()) continue;
      options[it->second].push_back(i);
      const auto m = local_measurement.emplace(pairs[i].measurement, static_cast<int>(local_measurement.size()));
      e.local_measurement[i] = m.first->second;
    }
    e.options = &options;
    e.pairs = pairs;
    e.pair_weight = &pair_weight;
    e.missed_weight = &cluster_missed;
    e.choice.assign(tracks.size(), -1);
    e.measurement_used.assign(local_measurement.size(), 0);
    e.pair_sum.assign(pairs.size(), 0.0);
    e.missed_sum.assign(tracks.size(), 0.0);
    e.max_events = parameters.max_events_per_cluster;
    e.visit(0, 1.0);
    for (std::size_t k = 0; k < tracks.size(); ++k) {
      out.missed_probability[tracks[k]] = e.missed_sum[k] / e.total;
      for (const std::size_t i : options[k]) out.pair_probability[i] = e.pair_sum[i] / e.total;
    }
  }
  return out;
}

}  // namespace semta::track
