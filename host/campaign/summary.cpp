#include "campaign/summary.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "core/errors.hpp"

namespace semta::campaign {
namespace {

std::optional<double> number(const std::string& s) {
  if (s.empty()) return std::nullopt;
  double v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

// Welford's running mean and variance (numerically stable for long campaigns).
struct Moments {
  long long n = 0;
  double mean = 0, m2 = 0;
  void add(double x) {
    ++n;
    const double d = x - mean;
    mean += d / static_cast<double>(n);
    m2 += d * (x - mean);
  }
  double sd() const { return n > 1 ? std::sqrt(m2 / static_cast<double>(n - 1)) : NAN; }
  double ci95() const { return n > 1 ? student_t_975(static_cast<int>(n - 1)) * sd() / std::sqrt(double(n)) : NAN; }
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);  // linear interpolation between order statistics
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

bool is_spread_column(const std::string& c) { return c == "wall_s" || c == "time_setup_s"; }

struct PointStats {
  long long trials = 0;
  std::map<std::string, Moments> moments;
  std::map<std::string, std::vector<double>> spread;  // wall_s, time_setup_s
  std::map<std::string, Moments> paired;              // this point minus its reference, trial by trial
  std::map<std::string, std::vector<double>> by_trial;  // reference points only: value per trial (NaN: none)
};

// The quantities compared trial by trial against the reference point (the
// first fidelity at the same sweep values): with common random numbers the
// paired difference has far less spread than either point.
const char* const kPaired[] = {"track_rmse_position_m", "track_rmse_range_m", "meas_rmse_range_m",
                               "meas_rmse_angle_deg",   "continuity",         "detection_rate_high_snr",
                               "multi_track_rmse_position_m"};

bool is_paired(const std::string& c) {
  for (const char* p : kPaired)
    if (c == p) return true;
  return false;
}

std::string num(double v) { return std::isfinite(v) ? format_number(v) : std::string(); }

void write_text_atomic(const std::filesystem::path& path, const std::function<void(std::ostream&)>& fill) {
  auto tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError(path.string() + ": cannot create the file");
    fill(out);
    out.flush();
    if (!out) throw IoError(path.string() + ": write failed (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw IoError(path.string() + ": cannot move the finished file into place: " + ec.message());
}

}  // namespace

double student_t_975(int df) {
  static const double table[] = {12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646, 2.3060, 2.2622, 2.2281,
                                 2.2010,  2.1788, 2.1604, 2.1448, 2.1314, 2.1199, 2.1098, 2.1009, 2.0930, 2.0860,
                                 2.0796,  2.0739, 2.0687, 2.0639, 2.0595, 2.0555, 2.0518, 2.0484, 2.0452, 2.0423};
  if (df < 1) return NAN;
  if (df <= 30) return table[df - 1];
  // Cornish-Fisher expansion about z = 1.959964 (error < 1e-4 for df > 30).
  const double z = 1.959963985, z3 = z * z * z, z5 = z3 * z * z;
  return z + (z3 + z) / (4.0 * df) + (5 * z5 + 16 * z3 + 3 * z) / (96.0 * df * df);
}

void write_tables(const std::filesystem::path& dir, const Campaign& c, const std::vector<Point>& points,
                  const TrialStore& store, const std::vector<long long>& tasks) {
  const auto ids = id_columns(c);
  std::vector<std::string> columns = ids;
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < ids.size(); ++i) index[ids[i]] = i;
  std::vector<PointStats> stats(points.size());

  // Pass 1: the union of the columns (first seen, in task order) and the statistics.
  for (const long long task : tasks) {
    const auto fields = store.read(task);
    const auto point = static_cast<std::size_t>(task / c.trials);
    if (point >= points.size()) throw IoError(store.path(task).string() + ": task outside the campaign");
    auto& st = stats[point];
    ++st.trials;
    for (const auto& f : fields) {
      if (!index.count(f.name)) {
        index[f.name] = columns.size();
        columns.push_back(f.name);
      }
      if (index[f.name] < ids.size()) continue;
      const auto v = number(f.value);
      if (!v) continue;
      st.moments[f.name].add(*v);
      if (is_spread_column(f.name)) st.spread[f.name].push_back(*v);
      if (!is_paired(f.name)) continue;
      const std::size_t ref = point - point % c.fidelity.size();
      const auto trial = static_cast<std::size_t>(task % c.trials);
      if (ref == point) {
        auto& v_ref = st.by_trial[f.name];
        if (v_ref.size() <= trial) v_ref.resize(trial + 1, NAN);
        v_ref[trial] = *v;
      } else {
        const auto& v_ref = stats[ref].by_trial[f.name];  // tasks ascend: the reference's trials came first
        if (trial < v_ref.size() && std::isfinite(v_ref[trial])) st.paired[f.name].add(*v - v_ref[trial]);
      }
    }
  }

  // Pass 2: trials.csv, one row per task.
  write_text_atomic(dir / "trials.csv", [&](std::ostream& out) {
    out << csv_line(columns) << "\n";
    std::vector<std::string> row(columns.size());
    for (const long long task : tasks) {
      std::fill(row.begin(), row.end(), std::string());
      for (auto& f : store.read(task)) row[index.at(f.name)] = std::move(f.value);
      out << csv_line(row) << "\n";
    }
  });

  // summary.csv: the metric columns in trials.csv order.
  std::vector<std::string> metrics, times, spreads;
  for (std::size_t i = ids.size(); i < columns.size(); ++i) {
    const auto& col = columns[i];
    bool numeric = false;
    for (const auto& st : stats) numeric = numeric || st.moments.count(col);
    if (!numeric) continue;
    if (is_spread_column(col)) spreads.push_back(col);
    else if (is_measured_time(col)) times.push_back(col);
    else metrics.push_back(col);
  }
  std::vector<std::string> header = {"point", "fidelity"};
  for (const auto& a : c.sweep) header.push_back(a.key);
  header.push_back("trials");
  for (const auto& s : spreads)
    for (const char* q : {"_median", "_q25", "_q75"}) header.push_back(s + q);
  for (const auto& t : times) header.push_back(t + "_mean");
  for (const auto& m : metrics)
    for (const char* q : {"_n", "_mean", "_ci95"}) header.push_back(m + q);
  std::vector<std::string> paired;
  for (const auto& m : metrics)
    if (is_paired(m)) paired.push_back(m);
  if (c.fidelity.size() > 1)
    for (const auto& m : paired)
      for (const char* q : {"_paired_diff_n", "_paired_diff_mean", "_paired_diff_ci95"}) header.push_back(m + q);

  nlohmann::ordered_json json;
  json["campaign"] = c.name;
  json["trials_per_point"] = c.trials;
  json["seed"] = c.seed;
  json["confidence"] = "95% CI of the mean: t_{0.975,n-1} s/sqrt(n)";
  json["points"] = nlohmann::ordered_json::array();

  write_text_atomic(dir / "summary.csv", [&](std::ostream& out) {
    out << csv_line(header) << "\n";
    for (std::size_t p = 0; p < points.size(); ++p) {
      const auto& st = stats[p];
      if (st.trials == 0) continue;
      std::vector<std::string> row = {std::to_string(p), points[p].fidelity};
      nlohmann::ordered_json jp;
      jp["point"] = p;
      jp["fidelity"] = points[p].fidelity;
      jp["sweep"] = nlohmann::ordered_json::object();
      for (std::size_t a = 0; a < c.sweep.size(); ++a) {
        auto v = points[p].sweep_values[a];
        if (v.size() >= 2 && v.front() == '"') v = v.substr(1, v.size() - 2);
        row.push_back(v);
        const auto n = number(v);
        if (n) jp["sweep"][c.sweep[a].key] = *n;
        else jp["sweep"][c.sweep[a].key] = v;
      }
      row.push_back(std::to_string(st.trials));
      jp["trials"] = st.trials;
      jp["replay_trial_0"] = replay_command(c, points[p], 0);
      jp["run_time"] = nlohmann::ordered_json::object();
      for (const auto& s : spreads) {
        const auto it = st.spread.find(s);
        const std::vector<double> v = it == st.spread.end() ? std::vector<double>() : it->second;
        const double med = quantile(v, 0.5), q25 = quantile(v, 0.25), q75 = quantile(v, 0.75);
        row.push_back(num(med));
        row.push_back(num(q25));
        row.push_back(num(q75));
        jp["run_time"][s] = {{"median", med}, {"q25", q25}, {"q75", q75}};
      }
      for (const auto& t : times) {
        const auto it = st.moments.find(t);
        row.push_back(it == st.moments.end() ? "" : num(it->second.mean));
        if (it != st.moments.end()) jp["run_time"][t] = {{"mean", it->second.mean}};
      }
      jp["metrics"] = nlohmann::ordered_json::object();
      for (const auto& m : metrics) {
        const auto it = st.moments.find(m);
        if (it == st.moments.end()) {
          row.insert(row.end(), {"0", "", ""});
          continue;
        }
        const auto& mo = it->second;
        row.push_back(std::to_string(mo.n));
        row.push_back(num(mo.mean));
        row.push_back(num(mo.ci95()));
        nlohmann::ordered_json jm = {{"n", mo.n}, {"mean", mo.mean}};
        jm["ci95"] = std::isfinite(mo.ci95()) ? nlohmann::ordered_json(mo.ci95()) : nlohmann::ordered_json();
        jm["sd"] = std::isfinite(mo.sd()) ? nlohmann::ordered_json(mo.sd()) : nlohmann::ordered_json();
        jp["metrics"][m] = jm;
      }
      if (c.fidelity.size() > 1) {
        const std::size_t ref = p - p % c.fidelity.size();
        for (const auto& m : paired) {
          const auto it = st.paired.find(m);
          if (ref == p || it == st.paired.end()) {
            row.insert(row.end(), {ref == p ? "" : "0", "", ""});
            continue;
          }
          const auto& mo = it->second;
          row.push_back(std::to_string(mo.n));
          row.push_back(num(mo.mean));
          row.push_back(num(mo.ci95()));
          if (jp["metrics"].contains(m)) {
            nlohmann::ordered_json jd = {{"reference_point", ref}, {"n", mo.n}, {"mean", mo.mean}};
            jd["ci95"] = std::isfinite(mo.ci95()) ? nlohmann::ordered_json(mo.ci95()) : nlohmann::ordered_json();
            jp["metrics"][m]["paired_diff"] = jd;
          }
        }
      }
      out << csv_line(row) << "\n";
      json["points"].push_back(std::move(jp));
    }
  });
  write_text_atomic(dir / "summary.json", [&](std::ostream& out) { out << json.dump(2) << "\n"; });
}

}  // namespace semta::campaign
