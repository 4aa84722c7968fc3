#include "io/run_h5.hpp"

#include <cmath>
#include <limits>

#include "core/constants.hpp"
#include "io/atomic_file.hpp"
#include "io/h5_file.hpp"
#include "scenario/writer.hpp"

namespace semta::io {
namespace {

using engine::RunReport;

void write_axes(H5Writer& h5, const engine::RunResult& r) {
  const auto& radar = r.radar;
  std::vector<double> range(static_cast<std::size_t>(radar.samples_per_pri)), fast(range.size());
  for (std::size_t i = 0; i < range.size(); ++i) {
    range[i] = radar.range_of_bin(static_cast<double>(i));
    fast[i] = static_cast<double>(i) / radar.f_s;
  }
  std::vector<double> velocity(static_cast<std::size_t>(radar.n_p)), doppler(velocity.size());
  for (std::size_t d = 0; d < velocity.size(); ++d) {
    velocity[d] = radar.velocity_of_bin(static_cast<double>(d));
    doppler[d] = radar.doppler_of_bin(static_cast<double>(d));
  }
  std::vector<double> freq(static_cast<std::size_t>(radar.n_fft));
  for (std::size_t k = 0; k < freq.size(); ++k) {
    const double kk = k < freq.size() / 2 ? static_cast<double>(k) : static_cast<double>(k) - radar.n_fft;
    freq[k] = kk * radar.f_s / radar.n_fft;
  }
  h5.group("/axes");
  h5.doubles("/axes/range_m", range);
  h5.doubles("/axes/fast_time_s", fast);
  h5.doubles("/axes/velocity_mps", velocity);
  h5.doubles("/axes/doppler_hz", doppler);
  h5.doubles("/axes/range_frequency_hz", freq);
  h5.doubles("/axes/time_s", r.trajectory_time_s);
}

template <typename Row, typename Get>
std::vector<double> column(const std::vector<Row>& rows, Get get) {
  std::vector<double> v;
  v.reserve(rows.size());
  for (const auto& x : rows) v.push_back(get(x));
  return v;
}

void write_truth(H5Writer& h5, const engine::RunResult& r) {
  // Every target's rows, per unit by frame and then target; /truth/target
  // indexes /targets/name.
  std::vector<sim::TruthRow> all;
  for (const auto& u : r.units) {
    const auto rows = engine::truth_rows(u);
    all.insert(all.end(), rows.begin(), rows.end());
  }
  std::vector<std::string> names;
  for (const auto& t : scenario::scene_targets(r.scene)) names.push_back(t.name);
  h5.group("/truth");
  h5.doubles("/truth/unit", column(all, [](const auto& t) { return static_cast<double>(t.unit); }));
  h5.doubles("/truth/frame", column(all, [](const auto& t) { return static_cast<double>(t.frame); }));
  h5.doubles("/truth/time_s", column(all, [](const auto& t) { return t.time_s; }));
  h5.doubles("/truth/x_m", column(all, [](const auto& t) { return t.x_m; }));
  h5.doubles("/truth/y_m", column(all, [](const auto& t) { return t.y_m; }));
  h5.doubles("/truth/z_m", column(all, [](const auto& t) { return t.z_m; }));
  h5.doubles("/truth/vx_mps", column(all, [](const auto& t) { return t.vx_mps; }));
  h5.doubles("/truth/vy_mps", column(all, [](const auto& t) { return t.vy_mps; }));
  h5.doubles("/truth/range_m", column(all, [](const auto& t) { return t.range_m; }));
  h5.doubles("/truth/radial_velocity_mps", column(all, [](const auto& t) { return t.radial_velocity_mps; }));
  h5.doubles("/truth/angle_deg", column(all, [](const auto& t) { return rad_to_deg(t.angle_rad); }));
  h5.doubles("/truth/snr_db", column(all, [](const auto& t) { return t.snr_db; }));
  h5.doubles("/truth/aspect_deg", column(all, [](const auto& t) { return rad_to_deg(t.aspect_rad); }));
  std::vector<std::string> target;  // the name, as truth.csv
  for (const auto& t : all) target.push_back(names.at(static_cast<std::size_t>(t.target)));
  h5.strings("/truth/target", target);
}

void write_measurements(H5Writer& h5, const engine::RunResult& r) {
  std::vector<measure::Measurement> all;
  for (const auto& u : r.units) all.insert(all.end(), u.measurements.begin(), u.measurements.end());
  h5.group("/detections");
  h5.doubles("/detections/unit", column(all, [](const auto& m) { return static_cast<double>(m.unit); }));
  h5.doubles("/detections/frame", column(all, [](const auto& m) { return static_cast<double>(m.frame); }));
  h5.doubles("/detections/time_s", column(all, [](const auto& m) { return m.time_s; }));
  h5.doubles("/detections/range_m", column(all, [](const auto& m) { return m.range_m; }));
  h5.doubles("/detections/radial_velocity_mps", column(all, [](const auto& m) { return m.radial_velocity_mps; }));
  h5.doubles("/detections/angle_deg",
             column(all, [](const auto& m) { return m.angle_valid ? rad_to_deg(m.angle_rad) : std::nan(""); }));
  h5.doubles("/detections/power_db", column(all, [](const auto& m) { return m.power_db; }));
  h5.doubles("/detections/snr_db", column(all, [](const auto& m) { return m.snr_db; }));
  h5.doubles("/detections/cells", column(all, [](const auto& m) { return static_cast<double>(m.cells); }));
}

// What each frame of each unit did: mode, integration (binary, incoherent,
// or skipped by fast_simulation), beam, detected cells and measurements.
void write_frames(H5Writer& h5, const engine::RunResult& r) {
  std::vector<double> unit, frame, time, steer, cells, measurements;
  std::vector<std::string> mode, integration;
  for (const auto& u : r.units)
    for (const auto& f : u.frames) {
      unit.push_back(u.unit.index);
      frame.push_back(f.frame);
      time.push_back(f.time_s);
      steer.push_back(rad_to_deg(f.steer_angle_rad));
      cells.push_back(f.detected_cells);
      measurements.push_back(f.measurements);
      mode.emplace_back(track::to_string(f.mode));
      integration.emplace_back(engine::to_string(f.integration));
    }
  h5.group("/frames");
  h5.doubles("/frames/unit", unit);
  h5.doubles("/frames/frame", frame);
  h5.doubles("/frames/time_s", time);
  h5.doubles("/frames/steer_angle_deg", steer);
  h5.doubles("/frames/detected_cells", cells);
  h5.doubles("/frames/measurements", measurements);
  h5.strings("/frames/mode", mode);
  h5.strings("/frames/integration", integration);
}

void write_tracks(H5Writer& h5, const std::string& group, const std::vector<engine::UnitResult>& units, bool smoothed) {
  std::vector<track::TrackRow> all;
  for (const auto& u : units) {
    const auto rows = track::track_rows(smoothed ? u.smoothed : u.tracks);
    all.insert(all.end(), rows.begin(), rows.end());
  }
  h5.group(group);
  h5.doubles(group + "/unit", column(all, [](const auto& t) { return static_cast<double>(t.unit); }));
  h5.doubles(group + "/track", column(all, [](const auto& t) { return static_cast<double>(t.track); }));
  h5.doubles(group + "/frame", column(all, [](const auto& t) { return static_cast<double>(t.frame); }));
  h5.doubles(group + "/time_s", column(all, [](const auto& t) { return t.time_s; }));
  h5.doubles(group + "/x_m", column(all, [](const auto& t) { return t.x_m; }));
  h5.doubles(group + "/y_m", column(all, [](const auto& t) { return t.y_m; }));
  h5.doubles(group + "/vx_mps", column(all, [](const auto& t) { return t.vx_mps; }));
  h5.doubles(group + "/vy_mps", column(all, [](const auto& t) { return t.vy_mps; }));
  h5.doubles(group + "/var_x", column(all, [](const auto& t) { return t.var_x; }));
  h5.doubles(group + "/var_y", column(all, [](const auto& t) { return t.var_y; }));
  std::vector<std::string> status;
  for (const auto& t : all) status.emplace_back(t.status);
  h5.strings(group + "/status", status);
}

void write_frame(H5Writer& h5, const engine::RunResult& r) {
  if (!r.saved) return;
  const auto& s = *r.saved;
  const auto& radar = r.radar;
  const hsize_t n_p = static_cast<hsize_t>(radar.n_p), n_s = static_cast<hsize_t>(radar.samples_per_pri);
  h5.group("/frame");
  h5.attribute("/frame", "unit", static_cast<std::int64_t>(s.unit));
  h5.attribute("/frame", "frame", static_cast<std::int64_t>(s.frame));
  h5.attribute("/frame", "steer_angle_deg", rad_to_deg(s.steer_angle_rad));
  h5.attribute("/frame", "integration", std::string(engine::to_string(engine::recorded(s.integration))));
  h5.attribute("/frame", "cpi", static_cast<std::int64_t>(0));
  const auto& t = s.tap;
  if (!t.cpi_cubes) return;
  if (!t.element_cube.empty())
    h5.complex("/frame/rx_signal", t.element_cube, {static_cast<hsize_t>(radar.n_ant), n_p, n_s});
  h5.complex("/frame/rx_sum", t.rx_sum, {n_p, n_s});
  h5.complex("/frame/correlation_spectrum", t.correlation, {n_p, static_cast<hsize_t>(radar.n_fft)});
  h5.attribute("/frame/correlation_spectrum", "note",
               std::string("sum-beam range spectrum times conj(FFT(r_win pulse))/n_fft, d_win weight of each pulse applied"));
  h5.complex("/frame/range_cube", t.range_cube, {n_p, n_s});
  h5.attribute("/frame/range_cube", "note", std::string("d_win weight of each pulse applied (folded into the range filter)"));
  h5.doubles("/frame/rd_power", t.rd_power, {n_p, n_s});
  if (!t.incoherent_power.empty()) h5.doubles("/frame/incoherent_power", t.incoherent_power, {n_p, n_s});
  h5.uints("/frame/hit_mask", t.hit_mask, {n_p, n_s});
  const int m = s.integration == dsp::FrameIntegration::incoherent ? 1 : r.scene.radar.det_m;
  std::vector<std::uint32_t> declared(t.hit_mask.size());
  for (std::size_t i = 0; i < declared.size(); ++i) {
    const int r_bin = static_cast<int>(i % n_s);
    declared[i] = __builtin_popcount(t.hit_mask[i]) >= m && r_bin >= radar.range_gate_first &&
                  r_bin <= radar.range_gate_last;
  }
  h5.uints("/frame/detection_map", declared, {n_p, n_s});
}

// Per unit, the summaries as attributes of /errors/unit_<k>; the rows they
// are taken over (errors.csv) as the datasets of /errors.
void write_errors(H5Writer& h5, const RunReport& report) {
  h5.group("/errors");
  std::vector<metrics::ErrorRow> rows;
  for (const auto& e : report.errors) rows.insert(rows.end(), e.rows.begin(), e.rows.end());
  h5.doubles("/errors/unit", column(rows, [](const auto& x) { return static_cast<double>(x.unit); }));
  h5.doubles("/errors/frame", column(rows, [](const auto& x) { return static_cast<double>(x.frame); }));
  h5.doubles("/errors/time_s", column(rows, [](const auto& x) { return x.time_s; }));
  std::vector<std::string> source;
  for (const auto& x : rows) source.emplace_back(metrics::to_string(x.source));
  h5.strings("/errors/source", source);
  h5.doubles("/errors/id", column(rows, [](const auto& x) { return static_cast<double>(x.id); }));
  h5.doubles("/errors/on_target", column(rows, [](const auto& x) { return x.on_target ? 1.0 : 0.0; }));
  h5.doubles("/errors/range_error_m", column(rows, [](const auto& x) { return x.range_m; }));
  h5.doubles("/errors/radial_velocity_error_mps", column(rows, [](const auto& x) { return x.radial_velocity_mps; }));
  h5.doubles("/errors/angle_error_deg", column(rows, [](const auto& x) { return rad_to_deg(x.angle_rad); }));
  h5.doubles("/errors/position_error_m", column(rows, [](const auto& x) { return x.position_m; }));
  const auto targets = scenario::scene_targets(report.result.scene);
  std::vector<std::string> target;  // the name, or none, as errors.csv
  for (const auto& x : rows)
    target.push_back(x.target == metrics::kNoTarget ? std::string("none") : targets.at(static_cast<std::size_t>(x.target)).name);
  h5.strings("/errors/target", target);
  for (const auto& e : report.errors) {
    const std::string g = "/errors/unit_" + std::to_string(e.unit);
    h5.group(g);
    auto put = [&](const std::string& prefix, const metrics::ErrorSummary& s) {
      h5.attribute(g, prefix + "_samples", static_cast<std::int64_t>(s.samples));
      // No sample: NaN (HDF5 has no null), not an RMSE of 0.
      const auto rmse = [&](double v) { return s.samples > 0 ? v : std::numeric_limits<double>::quiet_NaN(); };
      h5.attribute(g, prefix + "_rmse_range_m", rmse(s.rmse_range_m));
      h5.attribute(g, prefix + "_rmse_radial_velocity_mps", rmse(s.rmse_radial_velocity_mps));
      h5.attribute(g, prefix + "_rmse_angle_deg", rmse(s.rmse_angle_deg));
      h5.attribute(g, prefix + "_rmse_position_m", rmse(s.rmse_position_m));
    };
    put("track", e.track);
    put("track_smoothed", e.track_smoothed);
    put("measurement", e.measurement);
    h5.attribute(g, "continuity", e.continuity);
    h5.attribute(g, "false_per_100_frames", e.false_per_100_frames);
  }
}

// The rows of tracking_metrics.csv as the datasets of /tracking_metrics
// (unit: -1 for the multistatic track), and each unit's and the multistatic
// track's run means and SIAP as attributes of /tracking_metrics/unit_<k> and
// /tracking_metrics/multistatic.
void write_tracking_metrics(H5Writer& h5, const RunReport& report) {
  if (report.tracking.empty()) return;
  std::vector<const metrics::TrackingMetrics*> all;
  for (const auto& m : report.tracking) all.push_back(&m);
  if (report.multistatic_tracking) all.push_back(&*report.multistatic_tracking);
  h5.group("/tracking_metrics");
  h5.attribute("/tracking_metrics", "cutoff_m", report.result.scene.metrics.gospa_cutoff_m);
  h5.attribute("/tracking_metrics", "p", metrics::kTrackingMetricsP);
  std::vector<double> unit, frame, time, gospa, localisation, missed, false_tracks, ospa, truths, tracks;
  for (const auto* m : all)
    for (const auto& f : m->frames) {
      unit.push_back(m->unit);
      frame.push_back(f.frame);
      time.push_back(f.time_s);
      gospa.push_back(f.gospa.distance);
      localisation.push_back(f.gospa.localisation);
      missed.push_back(f.gospa.missed);
      false_tracks.push_back(f.gospa.false_tracks);
      ospa.push_back(f.ospa);
      truths.push_back(f.truths);
      tracks.push_back(f.tracks);
    }
  h5.doubles("/tracking_metrics/unit", unit);
  h5.doubles("/tracking_metrics/frame", frame);
  h5.doubles("/tracking_metrics/time_s", time);
  h5.doubles("/tracking_metrics/gospa_m", gospa);
  h5.doubles("/tracking_metrics/gospa_localisation_m2", localisation);
  h5.doubles("/tracking_metrics/gospa_missed_m2", missed);
  h5.doubles("/tracking_metrics/gospa_false_m2", false_tracks);
  h5.doubles("/tracking_metrics/ospa_m", ospa);
  h5.doubles("/tracking_metrics/truths", truths);
  h5.doubles("/tracking_metrics/tracks", tracks);
  for (const auto* m : all) {
    const std::string g = m->unit == metrics::kMultistaticTrackingUnit ? std::string("/tracking_metrics/multistatic")
                                                                       : "/tracking_metrics/unit_" + std::to_string(m->unit);
    h5.group(g);
    h5.attribute(g, "gospa_mean_m", m->mean_gospa.distance);
    h5.attribute(g, "gospa_localisation_mean_m2", m->mean_gospa.localisation);
    h5.attribute(g, "gospa_missed_mean_m2", m->mean_gospa.missed);
    h5.attribute(g, "gospa_false_mean_m2", m->mean_gospa.false_tracks);
    h5.attribute(g, "ospa_mean_m", m->mean_ospa);
    h5.attribute(g, "siap_completeness", m->siap.completeness);
    h5.attribute(g, "siap_ambiguity", m->siap.ambiguity);
    h5.attribute(g, "siap_spuriousness", m->siap.spuriousness);
    h5.attribute(g, "siap_position_accuracy_m", m->siap.position_accuracy_m);
    h5.attribute(g, "siap_velocity_accuracy_mps", m->siap.velocity_accuracy_mps);
    h5.attribute(g, "siap_track_number_change_rate_per_s", m->siap.track_number_change_rate_per_s);
    h5.attribute(g, "siap_longest_track_segment", m->siap.longest_track_segment);
  }
}

// The multistatic track (/tracks_multi, the rows of tracks_multi.csv plus
// frame and the full covariance), the fused points before the tracker
// (/fused) and the multistatic errors (/errors/multistatic).
void write_multistatic(H5Writer& h5, const RunReport& report) {
  if (!report.multistatic) return;
  const auto& m = *report.multistatic;
  const auto& track = m.track();
  h5.group("/tracks_multi");
  h5.attribute("/tracks_multi", "fusion", std::string(multi::to_string(m.fusion)));
  h5.attribute("/tracks_multi", "bidirectional", static_cast<std::int64_t>(m.bidirectional));
  h5.doubles("/tracks_multi/frame", column(track, [](const auto& p) { return static_cast<double>(p.frame); }));
  h5.doubles("/tracks_multi/time_s", column(track, [](const auto& p) { return p.time_s; }));
  h5.doubles("/tracks_multi/x_m", column(track, [](const auto& p) { return p.state.mean[0]; }));
  h5.doubles("/tracks_multi/y_m", column(track, [](const auto& p) { return p.state.mean[1]; }));
  h5.doubles("/tracks_multi/vx_mps", column(track, [](const auto& p) { return p.state.mean[2]; }));
  h5.doubles("/tracks_multi/vy_mps", column(track, [](const auto& p) { return p.state.mean[3]; }));
  h5.doubles("/tracks_multi/var_x", column(track, [](const auto& p) { return p.state.covariance(0, 0); }));
  h5.doubles("/tracks_multi/var_y", column(track, [](const auto& p) { return p.state.covariance(1, 1); }));
  h5.doubles("/tracks_multi/cov_xy", column(track, [](const auto& p) { return p.state.covariance(0, 1); }));
  h5.doubles("/tracks_multi/units", column(track, [](const auto& p) { return static_cast<double>(p.units); }));
  std::vector<double> cov;
  for (const auto& p : track)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) cov.push_back(p.state.covariance(i, j));
  h5.doubles("/tracks_multi/covariance", cov, {static_cast<hsize_t>(track.size()), 4, 4});
  std::vector<std::string> status;
  for (const auto& p : track) status.emplace_back(multi::to_string(p.status));
  h5.strings("/tracks_multi/status", status);
  std::vector<double> frame, time, x, y, vx, vy, var_x, var_y, cov_xy, units;
  for (const auto& p : m.fused) {
    if (!p.state) continue;
    frame.push_back(p.frame);
    time.push_back(p.time_s);
    x.push_back(p.state->mean[0]);
    y.push_back(p.state->mean[1]);
    vx.push_back(p.state->mean[2]);
    vy.push_back(p.state->mean[3]);
    var_x.push_back(p.state->covariance(0, 0));
    var_y.push_back(p.state->covariance(1, 1));
    cov_xy.push_back(p.state->covariance(0, 1));
    units.push_back(static_cast<double>(p.units.size()));
  }
  h5.group("/fused");
  h5.doubles("/fused/frame", frame);
  h5.doubles("/fused/time_s", time);
  h5.doubles("/fused/x_m", x);
  h5.doubles("/fused/y_m", y);
  h5.doubles("/fused/vx_mps", vx);
  h5.doubles("/fused/vy_mps", vy);
  h5.doubles("/fused/var_x", var_x);
  h5.doubles("/fused/var_y", var_y);
  h5.doubles("/fused/cov_xy", cov_xy);
  h5.doubles("/fused/units", units);
  if (!report.multistatic_errors) return;
  const auto& e = *report.multistatic_errors;
  const std::string g = "/errors/multistatic";
  h5.group(g);
  auto put = [&](const std::string& prefix, const metrics::TrackAccuracy& a) {
    h5.attribute(g, prefix + "_samples", static_cast<std::int64_t>(a.samples));
    h5.attribute(g, prefix + "_rmse_position_m", a.rmse_position_m);
    h5.attribute(g, prefix + "_rmse_velocity_mps", a.rmse_velocity_mps);
    h5.attribute(g, prefix + "_nees_position", a.nees.mean_position);
    h5.attribute(g, prefix + "_nees_state", a.nees.mean_state);
  };
  put("track", e.track);
  put("fused", e.fused);
  for (const auto& [unit, a] : e.units) put("unit_" + std::to_string(unit), a);
  h5.attribute(g, "continuity", e.continuity);
  h5.attribute(g, "frames_without_fused_point", static_cast<std::int64_t>(e.frames_without_fused_point));
}

}  // namespace

void write_run_h5(const std::filesystem::path& path, const RunReport& report) {
  const auto& r = report.result;
  const auto tmp = temporary_name(path);
  try {
    H5Writer h5(tmp.string());
    h5.attribute("/", "semta_version", std::string("0.1.0"));
    h5.attribute("/", "layout", std::string("semta run.h5 v1: see docs/run-directory.md, run.h5"));
    h5.attribute("/", "scene_source", r.scene.source);
    h5.attribute("/", "scene_toml", scenario::write_scene_toml(r.scene, "resolved scene"));
    h5.attribute("/", "device", r.device);
    h5.attribute("/", "fft_backend", r.fft_backend);
    h5.attribute("/", "seed", static_cast<std::int64_t>(r.scene.simulation.seed));
    h5.attribute("/", "f_c_hz", r.radar.f_c);
    h5.attribute("/", "f_s_hz", r.radar.f_s);
    h5.attribute("/", "bw_hz", r.radar.bw);
    h5.attribute("/", "t_p_s", r.radar.t_p);
    h5.attribute("/", "prf_hz", r.radar.prf);
    h5.attribute("/", "n_p", static_cast<std::int64_t>(r.radar.n_p));
    h5.attribute("/", "n_ant", static_cast<std::int64_t>(r.radar.n_ant));
    h5.attribute("/", "cpi_per_frame", static_cast<std::int64_t>(r.radar.cpi_per_frame));
    h5.attribute("/", "range_bin_m", r.radar.range_bin_m);
    h5.attribute("/", "velocity_bin_mps", r.radar.velocity_bin_mps);
    h5.attribute("/", "wavelength_m", r.radar.lambda);
    h5.attribute("/", "unambiguous_velocity_mps", r.radar.unambiguous_velocity_mps);
    h5.attribute("/", "noise_power_w", r.radar.noise_power_w);
    h5.attribute("/", "target_altitude_m", r.target_altitude_m);
    write_axes(h5, r);
    h5.group("/trajectory");
    h5.doubles("/trajectory/time_s", r.trajectory_time_s);
    std::vector<double> pos, vel;
    for (const auto& s : r.trajectory) {
      pos.insert(pos.end(), {s[0], s[1], s[2]});
      vel.insert(vel.end(), {s[3], s[4], s[5]});
    }
    h5.doubles("/trajectory/position_m", pos, {static_cast<hsize_t>(r.trajectory.size()), 3});
    h5.doubles("/trajectory/velocity_mps", vel, {static_cast<hsize_t>(r.trajectory.size()), 3});
    h5.group("/rcs");
    h5.doubles("/rcs/freq_hz", r.rcs_tables.freq_hz);
    h5.doubles("/rcs/aspect_deg", r.rcs_tables.aspect_deg);
    std::vector<double> dbsm;
    for (double v : r.rcs_tables.rcs_m2) dbsm.push_back(power_to_db(std::max(v, 1e-30)));
    h5.doubles("/rcs/rcs_dbsm", dbsm,
               {static_cast<hsize_t>(r.rcs_tables.aspect_deg.size()), static_cast<hsize_t>(r.rcs_tables.freq_hz.size())});
    h5.group("/units");
    std::vector<double> up, ub;
    for (const auto& u : r.units) {
      up.insert(up.end(), {u.unit.position.x(), u.unit.position.y(), u.unit.position.z()});
      ub.push_back(rad_to_deg(u.unit.boresight_rad));
    }
    h5.doubles("/units/position_m", up, {static_cast<hsize_t>(r.units.size()), 3});
    h5.doubles("/units/boresight_deg", ub);
    write_truth(h5, r);
    write_measurements(h5, r);
    write_frames(h5, r);
    write_tracks(h5, "/tracks", r.units, false);
    if (r.plan.bidirectional_single) write_tracks(h5, "/tracks_smoothed", r.units, true);
    write_errors(h5, report);
    write_multistatic(h5, report);
    write_tracking_metrics(h5, report);
    write_frame(h5, r);
    h5.close();
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
  commit_atomic(tmp, path);
}

}  // namespace semta::io
