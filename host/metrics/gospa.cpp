#include "metrics/gospa.hpp"

#include <cmath>
#include <string>

#include "core/errors.hpp"
#include "metrics/cutoff_distance.hpp"

namespace semta::metrics {

void check(const GospaParameters& parameters) {
  if (!(parameters.p >= 1) || !std::isfinite(parameters.p))
    throw ConfigError("GOSPA: p must be finite and >= 1, got " + std::to_string(parameters.p));
  if (!(parameters.cutoff_m > 0) || !std::isfinite(parameters.cutoff_m))
    throw ConfigError("GOSPA: the cut-off c must be finite and > 0, got " + std::to_string(parameters.cutoff_m));
}

Gospa gospa(const std::vector<ObjectState>& tracks, const std::vector<ObjectState>& truths,
            const GospaParameters& parameters, track::LinearAssignmentSolver& solver) {
  check(parameters);
  const double p = parameters.p;
  const double cutoff_power = std::pow(parameters.cutoff_m, p);
  const double unassigned = cutoff_power / 2;  // c^p / alpha, alpha = 2
  Gospa g;
  if (truths.empty() || tracks.empty()) {
    g.false_tracks = unassigned * static_cast<double>(tracks.size());
    g.missed = unassigned * static_cast<double>(truths.size());
  } else {
    std::vector<double> cost = cutoff_distances(truths, tracks, parameters.cutoff_m, truths.size(), tracks.size());
    for (double& c : cost) c = std::pow(c, p);
    const auto& a = solver.solve(cost, truths.size(), tracks.size());
    std::size_t tracks_assigned = 0;
    for (std::size_t i = 0; i < truths.size(); ++i) {
      const int j = a.column_of_row[i];
      if (j < 0) {
        g.missed += unassigned;
        continue;
      }
      ++tracks_assigned;
      const double pair = cost[i * tracks.size() + static_cast<std::size_t>(j)];
      if (pair == cutoff_power) {
        g.missed += unassigned;
        g.false_tracks += unassigned;
      } else {
        g.localisation += pair;
      }
    }
    g.false_tracks += unassigned * static_cast<double>(tracks.size() - tracks_assigned);
  }
  g.distance = std::pow(g.localisation + g.missed + g.false_tracks, 1 / p);
  return g;
}

std::vector<Gospa> gospa_over_time(const std::vector<TimeStepStates>& steps, const GospaParameters& parameters) {
  track::LinearAssignmentSolver solver;
  std::vector<Gospa> out;
  out.reserve(steps.size());
  for (const auto& s : steps) out.push_back(gospa(s.tracks, s.truths, parameters, solver));
  return out;
}

}  // namespace semta::metrics
