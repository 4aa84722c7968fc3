#include "io/run_writer.hpp"
#include "io/fixed_point_metrics.hpp"

#include "core/constants.hpp"
#include "core/run_columns.hpp"
#include "io/atomic_file.hpp"
#include "io/csv.hpp"
#include "io/run_h5.hpp"
#include "scenario/writer.hpp"

namespace semta::io {

// No sample: null, not an RMSE of 0.
nlohmann::json error_summary_json(const metrics::ErrorSummary& s) {
  auto rmse = [&](double v) { return s.samples > 0 ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return {{"samples", s.samples},
          {"rmse_range_m", rmse(s.rmse_range_m)},
          {"rmse_radial_velocity_mps", rmse(s.rmse_radial_velocity_mps)},
          {"rmse_angle_deg", rmse(s.rmse_angle_deg)},
          {"rmse_position_m", rmse(s.rmse_position_m)}};
}

namespace {

nlohmann::json accuracy_json(const metrics::TrackAccuracy& a) {
  return {{"samples", a.samples},
          {"rmse_position_m", a.rmse_position_m},
          {"rmse_velocity_mps", a.rmse_velocity_mps},
          {"nees", {{"samples", a.nees.samples}, {"mean_position", a.nees.mean_position},
                    {"mean_state", a.nees.mean_state}}}};
}

nlohmann::json multistatic_json(const engine::RunReport& report) {
  if (!report.multistatic || !report.multistatic_errors) return nullptr;
  const auto& m = *report.multistatic;
  const auto& e = *report.multistatic_errors;
  nlohmann::json j;
  j["fusion"] = std::string(multi::to_string(m.fusion));
  j["bidirectional"] = m.bidirectional;
  j["frames"] = e.frames;
  j["track"] = accuracy_json(e.track);
  j["fused_points"] = accuracy_json(e.fused);
  j["continuity"] = e.continuity;
  j["frames_with_track_on_target"] = e.frames_with_track_on_target;
  j["first_track_on_target_s"] = e.first_track_on_target_s ? nlohmann::json(*e.first_track_on_target_s) : nullptr;
  j["frames_without_fused_point"] = e.frames_without_fused_point;
  nlohmann::json units = nlohmann::json::array();
  for (const auto& [unit, a] : e.units) {
    auto ju = accuracy_json(a);
    ju["unit"] = unit;
    units.push_back(ju);
  }
  j["units"] = units;
  j["definitions"] = {
      {"track", "the multistatic track of tracks_multi.csv, on target (within " +
                    format_double(metrics::kOnTargetDistanceM) + " m of the truth)"},
      {"fused_points", "the fusion of the units' primary tracks at each frame, before the multistatic tracker"},
      {"units", "each unit's primary confirmed track (forward filter), the fusion's input"},
      {"nees", "mean of e^T P^-1 e over the samples: expected 2 (position) and 4 (state) when consistent"}};
  return j;
}

}  // namespace

void write_scenario(const RunDirectory& dir, const scenario::Scene& scene) {
  write_file_atomic(dir.file("scenario.toml"),
                    scenario::write_scene_toml(scene, "semta scene, fully resolved (every default filled in) from " +
                                                          scene.source));
}

NumericCsv units_table(const engine::RunResult& r) {
  NumericCsv t(run_columns::kUnitsCsv);
  for (const auto& u : r.units)
    t.row().add(u.unit.index).add(u.unit.position.x()).add(u.unit.position.y()).add(u.unit.position.z())
        .add(rad_to_deg(u.unit.boresight_rad));
  return t;
}

void write_units(const RunDirectory& dir, const engine::RunResult& r) { units_table(r).write(dir.file("units.csv")); }

NumericCsv truth_table(const engine::RunResult& r) {
  NumericCsv t(run_columns::kTruthCsv);
  const auto targets = scenario::scene_targets(r.scene);
  for (const auto& u : r.units)
    for (const auto& v : engine::truth_rows(u))
      t.row().add(v.unit).add(v.frame).add(v.time_s).add(v.x_m).add(v.y_m).add(v.z_m).add(v.vx_mps).add(v.vy_mps)
          .add(v.range_m).add(v.radial_velocity_mps).add(rad_to_deg(v.angle_rad)).add(v.snr_db)
          .add(targets.at(static_cast<std::size_t>(v.target)).name);
  return t;
}

void write_truth(const RunDirectory& dir, const engine::RunResult& r) { truth_table(r).write(dir.file("truth.csv")); }

NumericCsv detections_table(const engine::RunResult& r) {
  NumericCsv t(run_columns::kDetectionsCsv);
  for (const auto& u : r.units)
    for (const auto& m : u.measurements)
      t.row().add(m.unit).add(m.frame).add(m.time_s).add(m.range_m).add(m.radial_velocity_mps)
          .add(m.angle_valid ? format_double(rad_to_deg(m.angle_rad)) : std::string("nan"))
          .add(m.power_db).add(m.snr_db).add(m.cells);
  return t;
}

void write_detections(const RunDirectory& dir, const engine::RunResult& r) {
  detections_table(r).write(dir.file("detections.csv"));
}

void add_track_rows(NumericCsv& t, std::span<const track::TrackRecord> records) {
  for (const auto& row : track::track_rows(records))
    t.row().add(row.unit).add(row.track).add(row.frame).add(row.time_s).add(row.x_m).add(row.y_m).add(row.vx_mps)
        .add(row.vy_mps).add(row.var_x).add(row.var_y).add(std::string(row.status));
}

NumericCsv track_table(const std::vector<engine::UnitResult>& units, bool smoothed) {
  NumericCsv t(run_columns::kTracksCsv);
  for (const auto& u : units) add_track_rows(t, smoothed ? u.smoothed : u.tracks);
  return t;
}

NumericCsv tracks_multi_table(const engine::RunReport& report) {
  NumericCsv t(run_columns::kTracksMultiCsv);
  if (report.multistatic)
    for (const auto& p : report.multistatic->track()) {
      const auto& x = p.state.mean;
      const auto& c = p.state.covariance;
      t.row().add(p.time_s).add(x[0]).add(x[1]).add(x[2]).add(x[3]).add(c(0, 0)).add(c(1, 1)).add(c(0, 1))
          .add(p.units).add(std::string(multi::to_string(p.status)));
    }
  return t;
}

std::string tracking_unit_name(int unit) {
  return unit == metrics::kMultistaticTrackingUnit ? std::string("multistatic") : std::to_string(unit);
}

nlohmann::json gospa_json(const metrics::Gospa& g) {
  return {{"distance_m", g.distance},
          {"localisation_m2", g.localisation},
          {"missed_m2", g.missed},
          {"false_m2", g.false_tracks}};
}

void write_tracking_metrics(const RunDirectory& dir, const engine::RunReport& report) {
  tracking_metrics_table(report).write(dir.file("tracking_metrics.csv"));
}

void write_tracks_multi(const RunDirectory& dir, const engine::RunReport& report) {
  tracks_multi_table(report).write(dir.file("tracks_multi.csv"));
}

void write_tracks(const RunDirectory& dir, const engine::RunResult& r) {
  track_table(r.units, false).write(dir.file("tracks.csv"));
  if (r.plan.bidirectional_single) track_table(r.units, true).write(dir.file("tracks_smoothed.csv"));
}

NumericCsv errors_table(const engine::RunReport& report) {
  NumericCsv t(run_columns::kErrorsCsv);
  const auto targets = scenario::scene_targets(report.result.scene);
  for (const auto& e : report.errors)
    for (const auto& row : e.rows)
      t.row().add(row.unit).add(row.frame).add(row.time_s).add(std::string(metrics::to_string(row.source)))
          .add(row.id).add(row.on_target ? 1 : 0).add(row.range_m).add(row.radial_velocity_mps)
          .add(rad_to_deg(row.angle_rad)).add(row.position_m)
          .add(row.target == metrics::kNoTarget ? std::string("none")
                                                : targets.at(static_cast<std::size_t>(row.target)).name);
  return t;
}

NumericCsv tracking_metrics_table(const engine::RunReport& report) {
  NumericCsv t(run_columns::kTrackingMetricsCsv);
  auto rows = [&](const metrics::TrackingMetrics& m) {
    for (const auto& f : m.frames)
      t.row().add(tracking_unit_name(m.unit)).add(f.frame).add(f.time_s).add(f.gospa.distance)
          .add(f.gospa.localisation).add(f.gospa.missed).add(f.gospa.false_tracks).add(f.ospa).add(f.truths)
          .add(f.tracks);
  };
  for (const auto& m : report.tracking) rows(m);
  if (report.multistatic_tracking) rows(*report.multistatic_tracking);
  return t;
}

namespace {

nlohmann::json tracking_metrics_json(const metrics::TrackingMetrics& m) {
  const auto& s = m.siap;
  return {{"frames", m.frames.size()},
          {"gospa_mean", gospa_json(m.mean_gospa)},
          {"ospa_mean_m", m.mean_ospa},
          {"siap",
           {{"completeness", s.completeness},
            {"ambiguity", s.ambiguity},
            {"spuriousness", s.spuriousness},
            {"position_accuracy_m", s.position_accuracy_m},
            {"velocity_accuracy_mps", s.velocity_accuracy_mps},
            {"track_number_change_rate_per_s", s.track_number_change_rate_per_s},
            {"longest_track_segment", s.longest_track_segment}}}};
}

nlohmann::json tracking_metrics_definitions(double cutoff_m) {
  return {{"cutoff_m", cutoff_m},
          {"p", metrics::kTrackingMetricsP},
          {"alpha", 2},
          {"positions", "ground plane (x, y) of tracks.csv / tracks_multi.csv against truth.csv's x_m, y_m"},
          {"gospa_mean", "mean over the frames of the GOSPA distance and of each part (m^2, Stone Soup's GOSPAMetric)"},
          {"ospa_mean_m", "mean over the frames of OSPA (Stone Soup's OSPAMetric)"},
          {"siap", "Stone Soup's SIAPMetrics over TrackToTruth associations (threshold c, 3 pairs to confirm, 2 misses to end)"}};
}

}  // namespace

void write_errors(const RunDirectory& dir, const engine::RunReport& report) {
  errors_table(report).write(dir.file("errors.csv"));
}

nlohmann::json metrics_json(const engine::RunReport& report) {
  const auto& r = report.result;
  nlohmann::json j;
  j["semta_version"] = "0.1.0";
  j["scene"] = r.scene.source;
  j["device"] = r.device;
  j["fft_backend"] = r.fft_backend;
  j["fft_backend_measured_this_run"] = r.fft_measured;
  j["fft_backend_choice"] = r.fft_choice;
  j["launch_tuning"] = r.launch_tuning;
  // Before the first frame, apart from the run's stages (stages_s).
  j["setup_s"] = r.setup_s;
  j["setup"] = {{"fft_choice_s", r.setup_fft_choice_s},
                {"programs_built", r.programs_built},
                {"programs_from_disk_cache", r.programs_from_disk}};
  j["precision"] = std::string(scenario::to_string(r.scene.simulation.precision));
  j["seed"] = r.scene.simulation.seed;
  j["wall_s"] = r.wall_s;
  j["simulation_time_s"] = r.scene.multi.simulation_time;
  // The derived radar (sim::derive_radar) the figures read instead of
  // deriving it again from scenario.toml.
  j["radar"] = {{"wavelength_m", r.radar.lambda},
                {"samples_per_pri", r.radar.samples_per_pri},
                {"pulse_samples", r.radar.pulse_samples},
                {"n_fft", r.radar.n_fft},
                {"range_bin_m", r.radar.range_bin_m},
                {"velocity_bin_mps", r.radar.velocity_bin_mps},
                {"unambiguous_velocity_mps", r.radar.unambiguous_velocity_mps},
                {"noise_power_w", r.radar.noise_power_w},
                {"frame_s", r.radar.frame_s},
                {"target_altitude_m", r.target_altitude_m}};
  int cpis = 0, skipped = 0, cells = 0, measurements = 0;
  std::map<std::string, double> host, device;
  nlohmann::json units = nlohmann::json::array();
  for (std::size_t i = 0; i < r.units.size(); ++i) {
    const auto& u = r.units[i];
    const auto& e = report.errors[i];
    cpis += u.cpis;
    skipped += u.frames_skipped;
    measurements += static_cast<int>(u.measurements.size());
    for (const auto& f : u.frames) cells += f.detected_cells;
    for (const auto& [k, v] : u.host_seconds.all()) host[k] += v;
    for (const auto& [k, v] : u.device_seconds) device[k] += v;
    nlohmann::json ju;
    ju["unit"] = u.unit.index;
    ju["wall_s"] = u.wall_s;
    ju["real_time_factor"] = u.wall_s > 0 ? r.scene.multi.simulation_time / u.wall_s : 0;
    ju["frames"] = u.frames.size();
    ju["frames_skipped"] = u.frames_skipped;
    ju["cpis"] = u.cpis;
    ju["measurements"] = u.measurements.size();
    nlohmann::json je;
    je["track"] = error_summary_json(e.track);
    if (r.plan.bidirectional_single) je["track_smoothed"] = error_summary_json(e.track_smoothed);
    je["measurement"] = error_summary_json(e.measurement);
    je["continuity"] = e.continuity;
    je["continuity_after_first"] = e.continuity_after_first;
    je["first_track_on_target_s"] = e.first_track_on_target_s ? nlohmann::json(*e.first_track_on_target_s) : nullptr;
    je["frames_with_track_on_target"] = e.frames_with_track_on_target;
    je["detection"] = {{"frames_high_snr", e.frames_high_snr},
                       {"frames_high_snr_detected", e.frames_high_snr_detected},
                       {"fraction_high_snr_detected",
                        e.frames_high_snr > 0 ? static_cast<double>(e.frames_high_snr_detected) / e.frames_high_snr : 0.0},
                       {"on_target_measurements", e.on_target_measurements},
                       {"false_measurements", e.false_measurements},
                       {"false_per_100_frames", e.false_per_100_frames}};
    je["definitions"] = {{"track_on_target", "nearest confirmed track within " +
                                                 format_double(metrics::kOnTargetDistanceM) + " m of the truth"},
                         {"measurement_on_target", "within " + format_double(metrics::kMeasurementRangeBins) +
                                                       " range bins and " +
                                                       format_double(metrics::kMeasurementDopplerBins) +
                                                       " Doppler bins of the truth"},
                         {"high_snr", "truth snr_db above " + format_double(metrics::kHighSnrDb) + " dB"},
                         {"on_target_distance_m", metrics::kOnTargetDistanceM},
                         {"measurement_range_bins", metrics::kMeasurementRangeBins},
                         {"measurement_doppler_bins", metrics::kMeasurementDopplerBins},
                         {"high_snr_db", metrics::kHighSnrDb}};
    // Per target: the rows scored against it (one entry in a one-target scene).
    const auto targets = scenario::scene_targets(r.scene);
    nlohmann::json jt = nlohmann::json::array();
    for (const auto& te : e.targets)
      jt.push_back({{"target", targets.at(static_cast<std::size_t>(te.target)).name},
                    {"measurement", error_summary_json(te.measurement)},
                    {"track", error_summary_json(te.track)},
                    {"frames_with_track_on_target", te.frames_with_track_on_target},
                    {"detection",
                     {{"frames_high_snr", te.frames_high_snr},
                      {"frames_high_snr_detected", te.frames_high_snr_detected},
                      {"fraction_high_snr_detected",
                       te.frames_high_snr > 0 ? static_cast<double>(te.frames_high_snr_detected) / te.frames_high_snr : 0.0},
                      {"frames_detected", te.frames_detected},
                      {"on_target_measurements", te.on_target_measurements},
                      {"merged_measurements", te.merged_measurements}}}});
    je["targets"] = jt;
    ju["errors"] = je;
    if (i < report.tracking.size()) ju["tracking_metrics"] = tracking_metrics_json(report.tracking[i]);
    nlohmann::json stages;
    stages["host"] = u.host_seconds.all();
    stages["device"] = u.device_seconds;
    ju["stages_s"] = stages;
    if (r.plan.fixed_point) ju["fixed_point_overflows"] = fixed_point_overflows_json(u.saturations);
    units.push_back(ju);
  }
  j["frames_per_unit"] = r.units.empty() ? 0 : r.units.front().frames.size();
  j["cpis"] = cpis;
  j["frames_skipped"] = skipped;
  j["detections"] = {{"cells", cells}, {"measurements", measurements}};
  j["stages_s"] = {{"host", host}, {"device", device}};
  j["units"] = units;
  if (r.plan.fixed_point) {
    dsp::SaturationCounts total{};
    for (const auto& u : r.units)
      for (int i = 0; i < dsp::kFxpStages; ++i) total[i] += u.saturations[i];
    j["fixed_point_overflows"] = fixed_point_overflows_json(total);
  }
  j["multistatic"] = multistatic_json(report);  // null with one unit (engine::Plan leaves fusion out)
  if (j["multistatic"].is_object() && report.multistatic_tracking)
    j["multistatic"]["tracking_metrics"] = tracking_metrics_json(*report.multistatic_tracking);
  if (!report.tracking.empty())
    j["tracking_metrics_definitions"] = tracking_metrics_definitions(r.scene.metrics.gospa_cutoff_m);
  return j;
}

void write_metrics(const RunDirectory& dir, const engine::RunReport& report) {
  write_file_atomic(dir.file("metrics.json"), metrics_json(report).dump(2) + "\n");
}

void write_run(const RunDirectory& dir, const engine::RunReport& report) {
  const auto& r = report.result;
  write_scenario(dir, r.scene);
  write_units(dir, r);
  write_truth(dir, r);
  write_detections(dir, r);
  if (r.plan.tracks_csv) write_tracks(dir, r);
  write_errors(dir, report);
  if (!report.tracking.empty()) write_tracking_metrics(dir, report);
  if (r.plan.tracks_multi_csv) write_tracks_multi(dir, report);
  if (r.plan.write_h5) write_run_h5(dir.file("run.h5"), report);
  write_metrics(dir, report);
}

}  // namespace semta::io
