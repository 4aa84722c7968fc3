#include "metrics/ospa.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.hpp"
#include "metrics/cutoff_distance.hpp"

namespace semta::metrics {

void check(const OspaParameters& parameters) {
  if (!(parameters.p >= 1))
    throw ConfigError("OSPA: p must be >= 1 (or inf), got " + std::to_string(parameters.p));
  if (!(parameters.cutoff_m > 0) || !std::isfinite(parameters.cutoff_m))
    throw ConfigError("OSPA: the cut-off c must be finite and > 0, got " + std::to_string(parameters.cutoff_m));
}

double ospa(const std::vector<ObjectState>& tracks, const std::vector<ObjectState>& truths,
            const OspaParameters& parameters, track::LinearAssignmentSolver& solver) {
  check(parameters);
  const double p = parameters.p, c = parameters.cutoff_m;
  if (tracks.empty() && truths.empty()) return 0;
  if (std::isinf(p)) {
    if (tracks.size() != truths.size()) return c;
    const std::vector<double> d = cutoff_distances(tracks, truths, c, tracks.size(), truths.size());
    const auto& a = solver.solve(d, tracks.size(), truths.size());
    double worst = 0;
    for (std::size_t i = 0; i < tracks.size(); ++i)
      worst = std::max(worst, d[i * truths.size() + static_cast<std::size_t>(a.column_of_row[i])]);
    return worst;
  }
  const std::size_t n = std::max(tracks.size(), truths.size());
  const std::vector<double> d = cutoff_distances(tracks, truths, c, n, n);
  std::vector<double> powers(d.size());
  std::transform(d.begin(), d.end(), powers.begin(), [p](double x) { return std::pow(x, p); });
  const auto& a = solver.solve(parameters.assignment == OspaAssignment::sum_of_powers ? powers : d, n, n);
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) sum += powers[i * n + static_cast<std::size_t>(a.column_of_row[i])];
  return std::pow(sum / static_cast<double>(n), 1 / p);
}

std::vector<double> ospa_over_time(const std::vector<TimeStepStates>& steps, const OspaParameters& parameters) {
  track::LinearAssignmentSolver solver;
  std::vector<double> out;
  out.reserve(steps.size());
  for (const auto& s : steps) out.push_back(ospa(s.tracks, s.truths, parameters, solver));
  return out;
}

}  // namespace semta::metrics
