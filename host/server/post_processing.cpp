#include "server/post_processing.hpp"

#include <span>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "core/run_columns.hpp"
#include "engine/plan.hpp"
#include "io/csv.hpp"
#include "io/run_writer.hpp"
#include "sim/radar_parameters.hpp"
#include "track/track_manager.hpp"
#include "track/tracker_config.hpp"

namespace semta::server {
namespace {

nlohmann::json unit_errors_json(const metrics::UnitErrors& e) {
  nlohmann::json j;
  j["track"] = io::error_summary_json(e.track);
  j["track_smoothed"] = io::error_summary_json(e.track_smoothed);
  j["measurement"] = io::error_summary_json(e.measurement);
  j["continuity"] = e.continuity;
  j["continuity_after_first"] = e.continuity_after_first;
  j["first_track_on_target_s"] = e.first_track_on_target_s ? nlohmann::json(*e.first_track_on_target_s) : nullptr;
  j["frames_with_track_on_target"] = e.frames_with_track_on_target;
  j["false_per_100_frames"] = e.false_per_100_frames;
  return j;
}

bool same_rows(const std::vector<track::TrackRow>& a, const std::vector<track::TrackRow>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto &x = a[i], &y = b[i];
    if (x.unit != y.unit || x.track != y.track || x.frame != y.frame || x.time_s != y.time_s || x.x_m != y.x_m ||
        x.y_m != y.y_m || x.vx_mps != y.vx_mps || x.vy_mps != y.vy_mps || x.var_x != y.var_x ||
        x.var_y != y.var_y || x.status != y.status)
      return false;
  }
  return true;
}

std::string track_csv(const std::vector<UnitPost>& units, bool smoothed) {
  io::NumericCsv t(run_columns::kTracksCsv);
  for (const auto& u : units) io::add_track_rows(t, smoothed ? u.smoothed : u.forward);
  return t.text();
}

void add_series(io::NumericCsv& t, const std::string& series, int unit, const std::vector<metrics::FrameError>& s) {
  for (const auto& e : s)
    t.row().add(series).add(unit).add(e.frame).add(e.time_s)
        .add(e.position_error_m ? io::format_double(*e.position_error_m) : std::string("nan"));
}

// Confirmed track points, the part of a track history a map shows.
nlohmann::json track_points(const std::vector<track::TrackRecord>& records) {
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& r : records)
    if (r.status == track::TrackStatus::confirmed)
      pts.push_back({{"t", r.time_s}, {"x", r.mean[0]}, {"y", r.mean[1]}, {"track", r.track}});
  return pts;
}

nlohmann::json series_json(const std::vector<metrics::FrameError>& s) {
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& e : s)
    if (e.position_error_m) pts.push_back({{"t", e.time_s}, {"e", *e.position_error_m}});
  return pts;
}

// The units as the engine returns them, for engine::add_multistatic.
engine::RunReport run_report(const std::vector<UnitData>& data, const std::vector<UnitPost>& post) {
  engine::RunReport report;
  auto& r = report.result;
  r.scene = data.front().scene;
  r.plan = engine::make_plan(r.scene);
  r.radar = sim::derive_radar(r.scene);
  for (std::size_t i = 0; i < data.size(); ++i) {
    engine::UnitResult u;
    u.unit = data[i].unit;
    u.truth = data[i].truth;
    u.measurements = data[i].measurements;
    u.tracks = post[i].forward;
    u.smoothed = post[i].smoothed;
    for (const auto& f : data[i].frames) {
      engine::FrameRecord rec;
      rec.frame = f.frame;
      rec.time_s = f.time_s;
      // The upload says only whether the frame ran; which integration it used does not enter post-processing.
      rec.integration = f.simulated ? engine::FrameIntegration::binary : engine::FrameIntegration::skipped;
      u.frames.push_back(rec);
    }
    r.units.push_back(std::move(u));
    report.errors.push_back(post[i].errors);
  }
  return report;
}

}  // namespace

UnitPost post_process_unit(const UnitData& d) {
  UnitPost p;
  p.unit = d.unit.index;
  const auto radar = sim::derive_radar(d.scene);
  const auto config = track::tracker_config(d.scene, radar);
  track::TrackManager tracker(d.unit, config);
  std::span<const measure::Measurement> all(d.measurements);
  std::size_t at = 0;
  for (const auto& f : d.frames) {
    std::size_t end = at;
    while (end < all.size() && all[end].frame == f.frame) ++end;
    tracker.step(f.frame, f.time_s, all.subspan(at, end - at));
    at = end;
  }
  p.forward = tracker.history();
  p.smoothed = tracker.smoothed_history();
  p.reproduces_unit_tracks = same_rows(track::track_rows(p.forward), d.tracks);

  std::vector<char> simulated;
  for (const auto& f : d.frames) simulated.push_back(f.simulated ? 1 : 0);
  p.errors = metrics::unit_errors({d.unit, d.truth, d.measurements, p.forward, p.smoothed, simulated}, radar,
                                  config.target_altitude_m);
  p.forward_errors = metrics::track_error_series(p.forward, d.truth);
  p.smoothed_errors = metrics::track_error_series(p.smoothed, d.truth);
  return p;
}

PostResult post_process(const std::vector<UnitData>& units) {
  if (units.empty()) throw InputError("post-processing: no unit has sent its results");
  const auto& scene = units.front().scene;
  for (const auto& u : units)
    if (u.scene.simulation.seed != scene.simulation.seed || u.scene.multi.num_receivers != scene.multi.num_receivers ||
        u.scene.multi.simulation_time != scene.multi.simulation_time)
      throw InputError("unit " + std::to_string(u.unit.index) + ": its scenario.toml differs from unit " +
                       std::to_string(units.front().unit.index) + "'s (seed, num_receivers or simulation_time)");

  PostResult r;
  for (const auto& u : units) r.units.push_back(post_process_unit(u));
  r.report = run_report(units, r.units);
  if (r.report.result.plan.multistatic) {
    engine::add_multistatic(r.report);
    engine::add_tracking_metrics(r.report);  // the multistatic block's tracking_metrics, as semta run's
    r.multistatic_errors = metrics::multistatic_error_series(r.report.multistatic->track(), scene);
  }

  io::NumericCsv errors({"series", "unit", "frame", "time_s", "position_error_m"});
  nlohmann::json ju = nlohmann::json::array();
  for (const auto& u : r.units) {
    add_series(errors, "forward", u.unit, u.forward_errors);
    add_series(errors, "smoothed", u.unit, u.smoothed_errors);
    ju.push_back({{"unit", u.unit},
                  {"reproduces_unit_tracks", u.reproduces_unit_tracks},
                  {"errors", unit_errors_json(u.errors)}});
  }
  r.metrics["scene"] = scene.source;
  r.metrics["seed"] = scene.simulation.seed;
  r.metrics["expected_units"] = scene.multi.num_receivers;
  r.metrics["units_processed"] = r.units.size();
  r.metrics["units"] = ju;
  // The multistatic block exactly as semta run's metrics.json has it.
  r.metrics["multistatic"] = io::metrics_json(r.report)["multistatic"];
  if (r.report.multistatic) add_series(errors, "multistatic", -1, r.multistatic_errors);

  r.files["tracks.csv"] = track_csv(r.units, false);
  r.files["tracks_smoothed.csv"] = track_csv(r.units, true);
  r.files["errors.csv"] = errors.text();
  if (r.report.multistatic) r.files["tracks_multi.csv"] = io::tracks_multi_table(r.report).text();
  r.files["metrics.json"] = r.metrics.dump(2) + "\n";
  return r;
}

nlohmann::json dashboard_json(const std::string& run, const std::vector<UnitData>& units, const PostResult* post) {
  nlohmann::json j;
  j["run"] = run;
  j["units"] = nlohmann::json::array();
  j["truth"] = nlohmann::json::array();
  for (const auto& u : units) {
    nlohmann::json ju{{"unit", u.unit.index},
                      {"x", u.unit.position.x()},
                      {"y", u.unit.position.y()},
                      {"boresight_deg", rad_to_deg(u.unit.boresight_rad)},
                      {"measurements", u.measurements.size()}};
    nlohmann::json sent = nlohmann::json::array();
    for (const auto& t : u.tracks)
      if (t.status == "confirmed") sent.push_back({{"t", t.time_s}, {"x", t.x_m}, {"y", t.y_m}, {"track", t.track}});
    ju["tracks_sent"] = sent;
    if (post)
      for (const auto& p : post->units)
        if (p.unit == u.unit.index) {
          ju["tracks"] = track_points(p.forward);
          ju["tracks_smoothed"] = track_points(p.smoothed);
          ju["errors"] = series_json(p.forward_errors);
          ju["errors_smoothed"] = series_json(p.smoothed_errors);
        }
    j["units"].push_back(ju);
  }
  // The target's true path (the same for every unit; the first unit's frame times).
  if (!units.empty())
    for (const auto& t : units.front().truth) j["truth"].push_back({{"t", t.time_s}, {"x", t.x_m}, {"y", t.y_m}});
  if (post && post->report.multistatic) {
    j["multi"] = nlohmann::json::array();
    for (const auto& p : post->report.multistatic->track())
      j["multi"].push_back({{"t", p.time_s}, {"x", p.state.mean[0]}, {"y", p.state.mean[1]}, {"units", p.units}});
    j["multi_errors"] = series_json(post->multistatic_errors);
  }
  j["metrics"] = post ? post->metrics : nlohmann::json(nullptr);
  return j;
}

}  // namespace semta::server
