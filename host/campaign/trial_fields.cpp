#include "campaign/trial_fields.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <map>
#include <set>

#include "core/constants.hpp"

namespace semta::campaign {
namespace {

std::string column_word(std::string s) {
  if (const auto cut = s.find(" (host)"); cut != std::string::npos) s.erase(cut);
  for (auto& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

class Row {
 public:
  explicit Row(Fields& f) : f_(f) {}
  void num(const std::string& name, double v) { f_.push_back({name, std::isfinite(v) ? format_number(v) : ""}); }
  void count(const std::string& name, long long v) { f_.push_back({name, std::to_string(v)}); }
  void text(const std::string& name, const std::string& v) { f_.push_back({name, v}); }
  void none(const std::string& name) { f_.push_back({name, ""}); }

  void errors(const std::string& prefix, const metrics::ErrorSummary& e) {
    count(prefix + "_samples", e.samples);
    if (e.samples == 0) {
      for (const char* q : {"_rmse_position_m", "_rmse_range_m", "_rmse_velocity_mps", "_rmse_angle_deg"})
        none(prefix + q);
      return;
    }
    num(prefix + "_rmse_position_m", e.rmse_position_m);
    num(prefix + "_rmse_range_m", e.rmse_range_m);
    num(prefix + "_rmse_velocity_mps", e.rmse_radial_velocity_mps);
    num(prefix + "_rmse_angle_deg", e.rmse_angle_deg);
  }

 private:
  Fields& f_;
};

// RMSEs pooled over units: sqrt(sum n_u rmse_u^2 / sum n_u), the RMSE of all samples together.
template <class Errors>
metrics::ErrorSummary pooled(const std::vector<Errors>& errors, metrics::ErrorSummary Errors::*member) {
  metrics::ErrorSummary out;
  double r = 0, v = 0, a = 0, p = 0;
  for (const auto& u : errors) {
    const auto& e = u.*member;
    out.samples += e.samples;
    r += e.samples * e.rmse_range_m * e.rmse_range_m;
    v += e.samples * e.rmse_radial_velocity_mps * e.rmse_radial_velocity_mps;
    a += e.samples * e.rmse_angle_deg * e.rmse_angle_deg;
    p += e.samples * e.rmse_position_m * e.rmse_position_m;
  }
  if (out.samples > 0) {
    out.rmse_range_m = std::sqrt(r / out.samples);
    out.rmse_radial_velocity_mps = std::sqrt(v / out.samples);
    out.rmse_angle_deg = std::sqrt(a / out.samples);
    out.rmse_position_m = std::sqrt(p / out.samples);
  }
  return out;
}

void detection_figures(Row& row, const std::string& prefix, int frames, int with_track, int high_snr,
                       int high_snr_detected, int false_meas, double first_track_s, bool has_first) {
  row.num(prefix + "continuity", frames > 0 ? static_cast<double>(with_track) / frames : NAN);
  row.num(prefix + "detection_rate_high_snr", high_snr > 0 ? static_cast<double>(high_snr_detected) / high_snr : NAN);
  row.num(prefix + "false_per_100_frames", frames > 0 ? 100.0 * false_meas / frames : NAN);
  if (has_first) row.num(prefix + "first_track_sim_s", first_track_s);
  else row.none(prefix + "first_track_sim_s");
}

// The tracking metrics' columns (metrics/tracking_metrics.hpp), after a prefix.
const std::vector<std::string>& tracking_columns() {
  static const std::vector<std::string> names = {
      "gospa_m",          "gospa_localisation_m2", "gospa_missed_m2",          "gospa_false_m2",
      "ospa_m",           "siap_completeness",     "siap_ambiguity",           "siap_spuriousness",
      "siap_position_accuracy_m", "siap_velocity_accuracy_mps", "siap_track_number_change_rate_per_s",
      "siap_longest_track_segment"};
  return names;
}

std::vector<double> tracking_values(const metrics::TrackingMetrics& m) {
  const auto& s = m.siap;
  return {m.mean_gospa.distance, m.mean_gospa.localisation, m.mean_gospa.missed, m.mean_gospa.false_tracks,
          m.mean_ospa,           s.completeness,             s.ambiguity,        s.spuriousness,
          s.position_accuracy_m, s.velocity_accuracy_mps,    s.track_number_change_rate_per_s,
          s.longest_track_segment};
}

void tracking_figures(Row& row, const std::string& prefix, const std::vector<double>& values) {
  const auto& names = tracking_columns();
  for (std::size_t k = 0; k < names.size(); ++k) row.num(prefix + names[k], values[k]);
}

}  // namespace

double albersheim_pd(double snr_db, double pfa) {
  // Albersheim (1981) for one pulse, nonfluctuating target (Richards eq. 6.33):
  //   SNR_dB = 9.98 log10(A + 0.12 A B + 1.7 B), A = ln(0.62 / Pfa), B = ln(Pd / (1 - Pd)),
  // solved for B; accurate to ~0.2 dB for 0.1 <= Pd <= 0.9 and 1e-7 <= Pfa <= 1e-3.
  const double a = std::log(0.62 / pfa);
  const double z = std::pow(10.0, snr_db / (6.2 + 4.54 / std::sqrt(1.44)));
  const double b = (z - a) / (0.12 * a + 1.7);
  return 1.0 / (1.0 + std::exp(-b));
}

double crb_range_std_m(double snr_db, const sim::RadarParameters& radar) {
  // var(tau) = 1 / (8 pi^2 B_rms^2 SNR), B_rms^2 = B^2 / 12 (flat spectrum), with the 0.01
  // resolution floor of scenarios/curves/crb_variance.csv (scripts/make_crb_curves.py).
  const double snr = std::pow(10.0, snr_db / 10.0);
  const double res_m = radar.range_resolution_m;
  return res_m * std::max(std::sqrt(12.0 / (8.0 * kPi * kPi * snr)), 0.01);
}

std::string format_number(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::vector<std::string> id_columns(const Campaign& c) {
  std::vector<std::string> cols = {"point", "fidelity"};
  for (const auto& a : c.sweep) cols.push_back(a.key);
  cols.push_back("trial");
  cols.push_back("seed");
  return cols;
}

Fields id_fields(const Campaign& c, const Point& p, int trial) {
  Fields f;
  Row row(f);
  row.count("point", p.index);
  row.text("fidelity", p.fidelity);
  for (std::size_t a = 0; a < c.sweep.size(); ++a) {
    auto v = p.sweep_values[a];
    if (v.size() >= 2 && v.front() == '"') v = v.substr(1, v.size() - 2);  // CSV carries the bare string
    row.text(c.sweep[a].key, v);
  }
  row.count("trial", trial);
  row.count("seed", c.seed);
  return f;
}

bool is_trial_column(const std::string& name) {
  static const std::set<std::string> fixed = {
      "wall_s", "time_setup_s", "units", "continuity", "detection_rate_high_snr", "false_per_100_frames",
      "first_track_sim_s", "truth_snr_db_mean", "detection_rate", "predicted_detection_rate_cpi",
      "predicted_crb_range_std_m", "multi_continuity", "multi_first_track_sim_s", "multi_frames_without_fused_point"};
  static const std::set<std::string> per_unit = {
      "continuity", "detection_rate_high_snr", "false_per_100_frames", "first_track_sim_s", "measurements",
      "frames_skipped"};
  const auto is_word = [](const std::string& w) {
    return !w.empty() && std::all_of(w.begin(), w.end(), [](char ch) {
      return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_';
    });
  };
  const auto error_family = [](const std::string& n) {  // Row::errors
    for (const char* prefix : {"track_smoothed", "track", "meas"})
      for (const char* q : {"_samples", "_rmse_position_m", "_rmse_range_m", "_rmse_velocity_mps", "_rmse_angle_deg"})
        if (n == std::string(prefix) + q) return true;
    return false;
  };
  const auto tracking_family = [](const std::string& n) {
    const auto& names = tracking_columns();
    return std::find(names.begin(), names.end(), n) != names.end();
  };
  if (fixed.count(name) || error_family(name) || tracking_family(name)) return true;
  if (name.rfind("multi_", 0) == 0 && tracking_family(name.substr(6))) return true;
  for (const char* prefix : {"multi_track", "multi_fused"})
    for (const char* q : {"_samples", "_rmse_position_m", "_rmse_velocity_mps", "_nees_position", "_nees_state"})
      if (name == std::string(prefix) + q) return true;
  for (const char* prefix : {"time_host_", "time_device_"})
    if (name.rfind(prefix, 0) == 0 && name.size() > std::strlen(prefix) + 2 && name.ends_with("_s") &&
        is_word(name.substr(std::strlen(prefix), name.size() - std::strlen(prefix) - 2)))
      return true;
  // t<J>_...: a target's own families (several-target scenes).
  if (name.size() > 2 && name[0] == 't' && std::isdigit(static_cast<unsigned char>(name[1]))) {
    static const std::set<std::string> per_target = {"detection_rate_high_snr", "on_target_measurements",
                                                     "merged_measurements"};
    std::size_t i = 1;
    while (i < name.size() && i < 6 && std::isdigit(static_cast<unsigned char>(name[i]))) ++i;
    if (i < name.size() && name[i] == '_') {
      const auto rest = name.substr(i + 1);
      if (per_target.count(rest) || (error_family(rest) && rest.rfind("track_smoothed", 0) != 0)) return true;
    }
  }
  // u<N>_...: a unit's own families.
  if (name.size() > 2 && name[0] == 'u' && std::isdigit(static_cast<unsigned char>(name[1]))) {
    std::size_t i = 1;
    while (i < name.size() && i < 6 && std::isdigit(static_cast<unsigned char>(name[i]))) ++i;
    if (i < name.size() && name[i] == '_') {
      const auto rest = name.substr(i + 1);
      return per_unit.count(rest) || error_family(rest) || tracking_family(rest);
    }
  }
  return false;
}

Fields trial_fields(const Campaign& c, const Point& p, int trial, const engine::RunReport& report) {
  Fields f = id_fields(c, p, trial);
  Row row(f);
  const auto& res = report.result;

  // Measured times.
  row.num("wall_s", res.wall_s);
  row.num("time_setup_s", res.setup_s);
  std::map<std::string, double> stages;
  for (const auto& u : res.units) {
    for (const auto& [k, v] : u.host_seconds.all()) stages["time_host_" + column_word(k) + "_s"] += v;
    for (const auto& [k, v] : u.device_seconds) stages["time_device_" + column_word(k) + "_s"] += v;
  }
  for (const auto& [k, v] : stages) row.num(k, v);

  // Pooled over units.
  row.count("units", static_cast<long long>(res.units.size()));
  row.errors("track", pooled(report.errors, &metrics::UnitErrors::track));
  row.errors("track_smoothed", pooled(report.errors, &metrics::UnitErrors::track_smoothed));
  row.errors("meas", pooled(report.errors, &metrics::UnitErrors::measurement));
  int frames = 0, with_track = 0, high = 0, high_det = 0, false_meas = 0, simulated = 0, detected = 0;
  double snr_sum = 0;
  int snr_frames = 0;
  for (const auto& u : res.units)
    for (const auto& t : u.truth) snr_sum += t.snr_db, ++snr_frames;
  bool has_first = false;
  double first = 0;
  for (const auto& e : report.errors) {
    frames += e.frames;
    with_track += e.frames_with_track_on_target;
    high += e.frames_high_snr;
    high_det += e.frames_high_snr_detected;
    false_meas += e.false_measurements;
    simulated += e.frames_simulated;
    detected += e.frames_detected;
    if (e.first_track_on_target_s && (!has_first || *e.first_track_on_target_s < first)) {
      first = *e.first_track_on_target_s;
      has_first = true;
    }
  }
  detection_figures(row, "", frames, with_track, high, high_det, false_meas, first, has_first);
  // Detection against SNR (the SNR sweep): truth SNR of one CPI (radar equation, beam on
  // the target), mean over every unit and frame, and the fraction of simulated frames with
  // an on-target measurement.
  row.num("truth_snr_db_mean", snr_frames > 0 ? snr_sum / snr_frames : NAN);
  row.num("detection_rate", simulated > 0 ? static_cast<double>(detected) / simulated : NAN);
  // Predictions at each frame's truth SNR, averaged over the frames.
  double pd_sum = 0, crb_sq_sum = 0;
  for (const auto& u : res.units)
    for (const auto& t : u.truth) {
      pd_sum += albersheim_pd(t.snr_db, res.scene.radar.Pfa);
      const double sd = crb_range_std_m(t.snr_db, res.radar);
      crb_sq_sum += sd * sd;
    }
  row.num("predicted_detection_rate_cpi", snr_frames > 0 ? pd_sum / snr_frames : NAN);
  row.num("predicted_crb_range_std_m", snr_frames > 0 ? std::sqrt(crb_sq_sum / snr_frames) : NAN);
  // GOSPA, OSPA, SIAP: each unit's run means, averaged over the units.
  if (!report.tracking.empty()) {
    std::vector<double> mean(tracking_columns().size(), 0.0);
    for (const auto& m : report.tracking) {
      const auto v = tracking_values(m);
      for (std::size_t k = 0; k < v.size(); ++k) mean[k] += v[k] / static_cast<double>(report.tracking.size());
    }
    tracking_figures(row, "", mean);
  }

  // Multistatic (more than one unit): the multistatic track against truth, the
  // fused points before its filter, and the NEES of each (metrics/multistatic_errors.hpp).
  if (report.multistatic_errors) {
    const auto& m = *report.multistatic_errors;
    const auto accuracy = [&row](const std::string& prefix, const metrics::TrackAccuracy& a) {
      row.count(prefix + "_samples", a.samples);
      if (a.samples == 0) {
        for (const char* q : {"_rmse_position_m", "_rmse_velocity_mps", "_nees_position", "_nees_state"})
          row.none(prefix + q);
        return;
      }
      row.num(prefix + "_rmse_position_m", a.rmse_position_m);
      row.num(prefix + "_rmse_velocity_mps", a.rmse_velocity_mps);
      row.num(prefix + "_nees_position", a.nees.samples > 0 ? a.nees.mean_position : NAN);
      row.num(prefix + "_nees_state", a.nees.samples > 0 ? a.nees.mean_state : NAN);
    };
    accuracy("multi_track", m.track);
    accuracy("multi_fused", m.fused);
    row.num("multi_continuity", m.frames > 0 ? m.continuity : NAN);
    if (m.first_track_on_target_s) row.num("multi_first_track_sim_s", *m.first_track_on_target_s);
    else row.none("multi_first_track_sim_s");
    row.count("multi_frames_without_fused_point", m.frames_without_fused_point);
  }
  if (report.multistatic_tracking) tracking_figures(row, "multi_", tracking_values(*report.multistatic_tracking));

  // Per target, pooled over units (several-target scenes only: a one-target
  // trial's row is the unit figures above): t<J>_ for target J of the scene.
  const std::size_t n_targets = report.errors.empty() ? 0 : report.errors.front().targets.size();
  for (std::size_t j = 0; n_targets > 1 && j < n_targets; ++j) {
    const std::string t = "t" + std::to_string(j) + "_";
    std::vector<metrics::TargetErrors> of_target;
    int t_high = 0, t_high_det = 0, merged = 0, on_target = 0;
    for (const auto& e : report.errors) {
      const auto& te = e.targets.at(j);
      of_target.push_back(te);
      t_high += te.frames_high_snr;
      t_high_det += te.frames_high_snr_detected;
      merged += te.merged_measurements;
      on_target += te.on_target_measurements;
    }
    row.errors(t + "meas", pooled(of_target, &metrics::TargetErrors::measurement));
    row.errors(t + "track", pooled(of_target, &metrics::TargetErrors::track));
    row.num(t + "detection_rate_high_snr", t_high > 0 ? static_cast<double>(t_high_det) / t_high : NAN);
    row.count(t + "on_target_measurements", on_target);
    row.count(t + "merged_measurements", merged);
  }

  // Per unit.
  for (std::size_t i = 0; i < report.errors.size(); ++i) {
    const auto& e = report.errors[i];
    const std::string u = "u" + std::to_string(e.unit) + "_";
    row.errors(u + "track", e.track);
    row.errors(u + "track_smoothed", e.track_smoothed);
    row.errors(u + "meas", e.measurement);
    detection_figures(row, u, e.frames, e.frames_with_track_on_target, e.frames_high_snr, e.frames_high_snr_detected,
                      e.false_measurements, e.first_track_on_target_s.value_or(0), e.first_track_on_target_s.has_value());
    row.count(u + "measurements", static_cast<long long>(res.units[i].measurements.size()));
    row.count(u + "frames_skipped", res.units[i].frames_skipped);
    if (i < report.tracking.size()) tracking_figures(row, u, tracking_values(report.tracking[i]));
  }

  return f;
}

}  // namespace semta::campaign
