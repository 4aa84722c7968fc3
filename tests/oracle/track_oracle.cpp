// semta_track_oracle: semta's multi-target tracking building blocks as a
// filter from JSON to JSON, so that Python tests can compare them with the
// field's reference implementations (scipy's linear_sum_assignment, Stone
// Soup's metric generators) on the same inputs. Not a user program: no
// flags, no files; it reads one JSON array of problems on stdin and writes
// one JSON array of answers on stdout, in order. Non-finite numbers travel
// as the strings "inf", "-inf", "nan" (JSON has no literal for them).
//
//   {"kind": "assignment", "rows": R, "cols": C, "cost": [R*C, row-major]}
//     -> {"feasible": b, "total_cost": x, "column_of_row": [R]}
//   {"kind": "gated_assignment", ... as above, "non_assignment_cost": [R]}
//     -> the same
//   {"kind": "metrics", "steps": [{"time": t, "truths": [[id, x, y, z, vx, vy, vz], ...],
//                                   "tracks": [...]}, ...],
//    "gospa": {"p": p, "c": c}, "ospa": {"p": p, "c": c, "assignment": "sum_of_distances"},
//    "siap": {"threshold": d, "consec_pairs_confirm": n, "consec_misses_end": m}}
//     -> {"gospa": [per step {"distance", "localisation", "missed", "false"}],
//         "ospa": [per step], "associations": [{"track", "truth", "intervals": [[s, e]]}],
//         "siap": {"completeness", ..., "at_times": [per step {...}]}}
//   {"kind": "jpda", "detection_probability": pd, "gate_probability": pg,
//    "clutter_density": lambda, "gate_threshold": g (on d^2),
//    "tracks": [{"z_hat": [x, y], "S": [[..], [..]]}], "measurements": [[x, y], ...]}
//     -> {"missed": [per track], "pairs": [[track, measurement, probability], ...]}
//
// Exit 0, or 1 with one line on stderr.
#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "oracle/oracle_json.hpp"
#include "metrics/gospa.hpp"
#include "metrics/ospa.hpp"
#include "metrics/siap.hpp"
#include "metrics/track_to_truth.hpp"
#include "track/jpda.hpp"
#include "track/linear_assignment.hpp"

namespace {

using nlohmann::json;
using semta::oracle::number;
using semta::oracle::numbers;
using semta::oracle::to_json;

json solve_assignment(const json& problem, semta::track::LinearAssignmentSolver& solver) {
  const std::size_t rows = problem.at("rows"), cols = problem.at("cols");
  const std::vector<double> cost = numbers(problem.at("cost"));
  const auto& r = problem.at("kind") == "gated_assignment"
                      ? solver.solve_with_non_assignment(cost, rows, cols, numbers(problem.at("non_assignment_cost")))
                      : solver.solve(cost, rows, cols);
  return {{"feasible", r.feasible}, {"total_cost", to_json(r.total_cost)}, {"column_of_row", r.column_of_row}};
}

std::vector<semta::metrics::ObjectState> states(const json& rows) {
  std::vector<semta::metrics::ObjectState> out;
  for (const json& r : rows) {
    const std::vector<double> v = numbers(r);
    if (v.size() != 7) throw std::runtime_error("a state is [id, x, y, z, vx, vy, vz]");
    semta::metrics::ObjectState s;
    s.id = static_cast<int>(v[0]);
    s.position_m = {v[1], v[2], v[3]};
    s.velocity_mps = {v[4], v[5], v[6]};
    out.push_back(s);
  }
  return out;
}

json compute_metrics(const json& problem) {
  using namespace semta::metrics;
  std::vector<TimeStepStates> steps;
  for (const json& s : problem.at("steps"))
    steps.push_back({number(s.at("time")), states(s.at("truths")), states(s.at("tracks"))});
  json out;
  const GospaParameters g{number(problem.at("gospa").at("p")), number(problem.at("gospa").at("c"))};
  out["gospa"] = json::array();
  for (const Gospa& v : gospa_over_time(steps, g))
    out["gospa"].push_back({{"distance", v.distance}, {"localisation", v.localisation}, {"missed", v.missed},
                            {"false", v.false_tracks}});
  const json& o = problem.at("ospa");
  OspaParameters op{number(o.at("p")), number(o.at("c"))};
  if (o.value("assignment", "sum_of_distances") == "sum_of_powers") op.assignment = OspaAssignment::sum_of_powers;
  out["ospa"] = json::array();
  for (const double v : ospa_over_time(steps, op)) out["ospa"].push_back(to_json(v));
  const json& a = problem.at("siap");
  const TrackToTruthParameters tp{number(a.at("threshold")), a.at("consec_pairs_confirm").get<int>(),
                                  a.at("consec_misses_end").get<int>()};
  const auto associations = associate_tracks_to_truths(steps, tp);
  out["associations"] = json::array();
  for (const auto& as : associations) {
    json intervals = json::array();
    for (const auto& i : as.intervals) intervals.push_back({i.start_s, i.end_s});
    out["associations"].push_back({{"track", as.track}, {"truth", as.truth}, {"intervals", intervals}});
  }
  const Siap m = siap(steps, associations);
  json at_times = json::array();
  for (const auto& t : m.at_times)
    at_times.push_back({{"time", t.time_s}, {"completeness", t.completeness}, {"ambiguity", t.ambiguity},
                        {"spuriousness", t.spuriousness}, {"position_accuracy", t.position_accuracy_m},
                        {"velocity_accuracy", t.velocity_accuracy_mps}});
  out["siap"] = {{"completeness", m.completeness},
                 {"ambiguity", m.ambiguity},
                 {"spuriousness", m.spuriousness},
                 {"position_accuracy", m.position_accuracy_m},
                 {"velocity_accuracy", m.velocity_accuracy_mps},
                 {"rate_of_track_number_change", m.track_number_change_rate_per_s},
                 {"longest_track_segment", m.longest_track_segment},
                 {"at_times", at_times}};
  return out;
}

// Gates each measurement with d^2 = nu^T S^-1 nu <= gate_threshold and
// hands the gated pairs, with ln N(z; z_hat, S), to jpda_marginals.
json jpda(const json& problem) {
  using semta::track::JpdaPair;
  std::vector<JpdaPair> pairs;
  const json& tracks = problem.at("tracks");
  const json& measurements = problem.at("measurements");
  const double gate = number(problem.at("gate_threshold"));
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    const std::vector<double> z_hat = numbers(tracks[t].at("z_hat"));
    const json& s = tracks[t].at("S");
    Eigen::Matrix2d S;
    S << number(s[0][0]), number(s[0][1]), number(s[1][0]), number(s[1][1]);
    const Eigen::LLT<Eigen::Matrix2d> llt(S);
    const double log_det = 2 * std::log(llt.matrixL()(0, 0) * llt.matrixL()(1, 1));
    for (std::size_t m = 0; m < measurements.size(); ++m) {
      const std::vector<double> z = numbers(measurements[m]);
      const Eigen::Vector2d nu(z[0] - z_hat[0], z[1] - z_hat[1]);
      const double d2 = nu.dot(llt.solve(nu));
      if (d2 <= gate)
        pairs.push_back({t, static_cast<int>(m), -0.5 * (d2 + log_det + 2 * std::log(2 * std::numbers::pi))});
    }
  }
  semta::track::JpdaParameters p;
  p.detection_probability = number(problem.at("detection_probability"));
  p.gate_probability = number(problem.at("gate_probability"));
  p.clutter_density = number(problem.at("clutter_density"));
  const auto marginals = semta::track::jpda_marginals(pairs, tracks.size(), p);
  json out_pairs = json::array();
  for (std::size_t i = 0; i < pairs.size(); ++i)
    out_pairs.push_back({pairs[i].track, pairs[i].measurement, marginals.pair_probability[i]});
  return {{"missed", marginals.missed_probability}, {"pairs", out_pairs}};
}

}  // namespace

int main() {
  try {
    const json problems = json::parse(std::cin);
    json answers = json::array();
    semta::track::LinearAssignmentSolver solver;
    for (const json& problem : problems) {
      const std::string kind = problem.at("kind");
      if (kind == "assignment" || kind == "gated_assignment")
        answers.push_back(solve_assignment(problem, solver));
      else if (kind == "jpda")
        answers.push_back(jpda(problem));
      else if (kind == "metrics")
        answers.push_back(compute_metrics(problem));
      else
        throw std::runtime_error("unknown kind " + kind);
    }
    std::cout << answers.dump() << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "semta_track_oracle: " << e.what() << "\n";
    return 1;
  }
}
