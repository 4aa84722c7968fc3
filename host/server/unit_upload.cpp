#include "server/unit_upload.hpp"

#include <algorithm>
#include <cmath>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "core/numeric_csv.hpp"
#include "core/run_columns.hpp"
#include "engine/plan.hpp"
#include "io/csv.hpp"
#include "scenario/loader.hpp"
#include "scenario/writer.hpp"
#include "server/content_hash.hpp"
#include "sim/frame_clock.hpp"
#include "sim/radar_parameters.hpp"
#include "sim/trajectory.hpp"

namespace semta::server {
namespace {

// The upload's columns (core/run_columns.hpp, which says why its angles are in radians).
const auto& kUnitsColumns = run_columns::kUploadUnitsCsv;
const auto& kTruthColumns = run_columns::kUploadTruthCsv;
const auto& kFramesColumns = run_columns::kUploadFramesCsv;
const auto& kMeasurementColumns = run_columns::kUploadMeasurementsCsv;
const auto& kTrackColumns = run_columns::kUploadTracksCsv;

int status_code(std::string_view status) {
  if (status == "tentative") return 0;
  if (status == "confirmed") return 1;
  return 2;
}

// A table of the upload: exactly the expected columns, in order.
NumericCsv table(const UploadFiles& files, const std::string& name, const std::vector<std::string>& columns) {
  auto t = NumericCsv::parse(files.at(name), name);
  if (t.columns() != columns) {
    std::string want;
    for (const auto& c : columns) want += (want.empty() ? "" : ",") + c;
    throw InputError(name + ": expected the columns " + want);
  }
  return t;
}

int integer(const NumericCsv& t, std::string_view column, std::size_t row) {
  const double v = t.column(column)[row];
  if (v != std::floor(v) || std::abs(v) > 1e9)
    throw InputError(t.source() + ": row " + std::to_string(row + 1) + ", column " + std::string(column) +
                     ": expected an integer");
  return static_cast<int>(v);
}

// One line naming the part, the row (1-based, as the table's rows), the
// column and what was expected: the 400 an upload of the wrong shape gets.
[[noreturn]] void reject(const NumericCsv& t, std::size_t row, std::string_view column, const std::string& expected) {
  throw InputError(t.source() + ": row " + std::to_string(row + 1) + ", column " + std::string(column) + ": " +
                   expected);
}

double value(const NumericCsv& t, std::string_view column, std::size_t row) { return t.column(column)[row]; }

// Agreement to the 1e-6 (relative, at least absolute) a CSV keeps easily: a
// unit on another machine may round the same maths differently in the last bits.
bool agrees(double sent, double expected) {
  return std::abs(sent - expected) <= 1e-6 * std::max(1.0, std::abs(expected));
}

std::string quoted(double v) { return io::format_double(v); }

// A flag column: 0 or 1.
bool flag(const NumericCsv& t, std::string_view column, std::size_t row) {
  const double v = value(t, column, row);
  if (v != 0 && v != 1) reject(t, row, column, "expected 0 or 1, got " + quoted(v));
  return v == 1;
}

// Bounds a unit of this scene can produce, derived once from the scene. What
// the tracker squares (ranges, velocities, variances) must stay far from
// overflow, and nothing a radar of this scene measures lies outside them.
struct UploadBounds {
  // Twice the unambiguous range c / (2 prf): the receive window ends there,
  // and the range corrections (coupling, range offset) move a measurement by
  // metres, not by windows.
  double max_range_m = 0;
  // Twice the unambiguous velocity lambda prf / 4, for the same reason.
  double max_speed_mps = 0;
};

UploadBounds upload_bounds(const sim::RadarParameters& radar) {
  return {kSpeedOfLight / radar.prf, 2 * radar.unambiguous_velocity_mps};
}

void require_unit(const NumericCsv& t, int unit) {
  for (std::size_t r = 0; r < t.rows(); ++r)
    if (integer(t, "unit", r) != unit)
      throw InputError(t.source() + ": row " + std::to_string(r + 1) + " is for unit " +
                       std::to_string(integer(t, "unit", r)) + ", expected unit " + std::to_string(unit) +
                       " only (the unit in the URL)");
}

}  // namespace

bool is_valid_run_name(std::string_view name) {
  if (name.empty() || name.size() > 100 || name.front() == '.') return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
           c == '-';
  });
}

UploadFiles make_upload_files(const scenario::Scene& scene, const engine::UnitResult& u) {
  UploadFiles files;
  files["scenario.toml"] = scenario::write_scene_toml(
      scene, "semta scene, fully resolved (every default filled in) from " + scene.source);

  io::NumericCsv units(kUnitsColumns);
  units.row().add(u.unit.index).add(u.unit.position.x()).add(u.unit.position.y()).add(u.unit.position.z())
      .add(rad_to_deg(u.unit.boresight_rad));
  files["units.csv"] = units.text();

  io::NumericCsv truth(kTruthColumns);
  for (const auto& v : u.truth)
    truth.row().add(v.unit).add(v.frame).add(v.time_s).add(v.x_m).add(v.y_m).add(v.z_m).add(v.vx_mps).add(v.vy_mps)
        .add(v.range_m).add(v.radial_velocity_mps).add(v.angle_rad).add(v.snr_db);
  files["truth.csv"] = truth.text();

  io::NumericCsv frames(kFramesColumns);
  for (const auto& f : u.frames)
    frames.row().add(u.unit.index).add(f.frame).add(f.time_s).add(f.integration == engine::FrameIntegration::skipped ? 0 : 1);
  files["frames.csv"] = frames.text();

  // The angle in radians as the estimator made it: degrees and back would
  // not round trip, and the tracker must see the same number.
  io::NumericCsv ms(kMeasurementColumns);
  for (const auto& m : u.measurements)
    ms.row().add(m.unit).add(m.frame).add(m.time_s).add(m.range_m).add(m.radial_velocity_mps)
        .add(m.angle_valid ? m.angle_rad : 0.0).add(m.angle_valid ? 1 : 0).add(m.power_db).add(m.snr_db).add(m.cells)
        .add(m.range_var_m2).add(m.radial_velocity_var).add(m.angle_var_rad2).add(m.range_glint_var_m2);
  files["measurements.csv"] = ms.text();

  io::NumericCsv tracks(kTrackColumns);
  for (const auto& row : track::track_rows(u.tracks))
    tracks.row().add(row.unit).add(row.track).add(row.frame).add(row.time_s).add(row.x_m).add(row.y_m)
        .add(row.vx_mps).add(row.vy_mps).add(row.var_x).add(row.var_y).add(status_code(row.status));
  files["tracks.csv"] = tracks.text();
  return files;
}

std::string upload_digest(const UploadFiles& files) {
  std::string lines;
  for (const auto& [name, content] : files) lines += name + " " + sha256_hex(content) + "\n";
  return sha256_hex(lines);
}

std::size_t invalid_utf8_offset(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t n = 0;
    unsigned min = 0, cp = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xe0) == 0xc0) {
      n = 1, min = 0x80, cp = c & 0x1f;
    } else if ((c & 0xf0) == 0xe0) {
      n = 2, min = 0x800, cp = c & 0x0f;
    } else if ((c & 0xf8) == 0xf0) {
      n = 3, min = 0x10000, cp = c & 0x07;
    } else {
      return i;
    }
    for (std::size_t k = 1; k <= n; ++k) {
      if (i + k >= s.size()) return i;
      const auto d = static_cast<unsigned char>(s[i + k]);
      if ((d & 0xc0) != 0x80) return i;
      cp = (cp << 6) | (d & 0x3f);
    }
    // Overlong forms, surrogates and code points past U+10FFFF are not UTF-8 (RFC 3629).
    if (cp < min || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return i;
    i += n + 1;
  }
  return std::string_view::npos;
}

UnitData parse_upload(const UploadFiles& files, int unit) {
  for (const auto& name : kUploadFiles)
    if (!files.count(std::string(name))) throw InputError("upload: part " + std::string(name) + " is missing");
  for (const auto& [name, content] : files) {
    if (std::find(kUploadFiles.begin(), kUploadFiles.end(), name) == kUploadFiles.end())
      throw InputError("upload: unexpected part '" + name.substr(0, 64) +
                       "' (expected scenario.toml, units.csv, truth.csv, frames.csv, measurements.csv, tracks.csv)");
    if (const auto at = invalid_utf8_offset(content); at != std::string_view::npos)
      throw InputError(name + ": byte " + std::to_string(at) + " is not valid UTF-8");
  }

  UnitData d;
  d.scene = scenario::parse_scene(files.at("scenario.toml"), "scenario.toml");
  if (unit < 0 || unit >= d.scene.multi.num_receivers)
    throw InputError("unit " + std::to_string(unit) + ": the scene has units 0 to " +
                     std::to_string(d.scene.multi.num_receivers - 1) + " ([multi] num_receivers)");

  const auto units = table(files, "units.csv", kUnitsColumns);
  if (units.rows() != 1) throw InputError("units.csv: expected one row (the uploading unit)");
  require_unit(units, unit);
  // The geometry is the scene's (sim::make_units, as in `semta run`); the
  // row sent must agree with it, to the 1e-6 m and deg a CSV keeps easily.
  d.unit = sim::make_units(d.scene.multi).at(static_cast<std::size_t>(unit));
  const double sent[] = {units.column("x_m")[0], units.column("y_m")[0], units.column("z_m")[0],
                         units.column("boresight_deg")[0]};
  const double scene_values[] = {d.unit.position.x(), d.unit.position.y(), d.unit.position.z(),
                                 rad_to_deg(d.unit.boresight_rad)};
  for (int k = 0; k < 4; ++k)
    if (std::abs(sent[k] - scene_values[k]) > 1e-6 * std::max(1.0, std::abs(scene_values[k])))
      throw InputError("units.csv: column " + kUnitsColumns[static_cast<std::size_t>(k) + 1] + " is " +
                       io::format_double(sent[k]) + ", but scenario.toml places unit " + std::to_string(unit) +
                       " at " + io::format_double(scene_values[k]));

  // The frames, their times and the truth are the scene's: every one is
  // checked against the frame clock and the trajectory `semta run` used, so
  // an upload the post-processing cannot use is refused here, not failed later.
  const auto radar = sim::derive_radar(d.scene);
  const auto bounds = upload_bounds(radar);
  const sim::FrameClock clock(radar, d.scene.multi.simulation_time, d.scene.multi.timing_jitter,
                              engine::philox_key(d.scene.simulation));
  const auto frames = table(files, "frames.csv", kFramesColumns);
  require_unit(frames, unit);
  if (frames.rows() != static_cast<std::size_t>(clock.frames()))
    throw InputError("frames.csv: " + std::to_string(frames.rows()) + " rows, expected the scene's " +
                     std::to_string(clock.frames()) + " frames ([multi] simulation_time over the frame period)");
  for (std::size_t r = 0; r < frames.rows(); ++r) {
    FrameTime f{integer(frames, "frame", r), frames.column("time_s")[r], flag(frames, "simulated", r)};
    if (f.frame != static_cast<int>(r))
      throw InputError("frames.csv: row " + std::to_string(r + 1) + ": expected frame " + std::to_string(r));
    // A frame's measurement time is that of its last CPI (search) or of its
    // middle (track), whichever integration the frame used.
    const double binary = clock.measurement_time(unit, f.frame, false);
    const double incoherent = clock.measurement_time(unit, f.frame, true);
    if (!agrees(f.time_s, binary) && !agrees(f.time_s, incoherent))
      reject(frames, r, "time_s",
             "expected the scene's measurement time of frame " + std::to_string(f.frame) + ", " + quoted(binary) +
                 " or " + quoted(incoherent) + " s, got " + quoted(f.time_s));
    d.frames.push_back(f);
  }
  if (d.frames.empty()) throw InputError("frames.csv: no frames");

  const auto truth = table(files, "truth.csv", kTruthColumns);
  require_unit(truth, unit);
  const sim::Trajectory trajectory(d.scene.trajectory);
  const double ave_rcs_m2 = db_to_power(d.scene.rcs.ave_rcs_dbsm);
  if (truth.rows() != d.frames.size())
    throw InputError("truth.csv: " + std::to_string(truth.rows()) + " rows, expected one per frame (" +
                     std::to_string(d.frames.size()) + ")");
  for (std::size_t r = 0; r < truth.rows(); ++r) {
    sim::TruthRow t;
    t.unit = unit;
    t.frame = integer(truth, "frame", r);
    if (t.frame != static_cast<int>(r))
      throw InputError("truth.csv: row " + std::to_string(r + 1) + ": expected frame " + std::to_string(r));
    t.time_s = truth.column("time_s")[r];
    if (t.time_s != d.frames[r].time_s)
      reject(truth, r, "time_s", "expected frame " + std::to_string(r) + "'s time_s in frames.csv, " +
                                     quoted(d.frames[r].time_s) + ", got " + quoted(t.time_s));
    t.x_m = truth.column("x_m")[r];
    t.y_m = truth.column("y_m")[r];
    t.z_m = truth.column("z_m")[r];
    t.vx_mps = truth.column("vx_mps")[r];
    t.vy_mps = truth.column("vy_mps")[r];
    t.range_m = truth.column("range_m")[r];
    t.radial_velocity_mps = truth.column("radial_velocity_mps")[r];
    t.angle_rad = truth.column("angle_rad")[r];
    t.snr_db = truth.column("snr_db")[r];
    const auto expected = sim::truth_at(d.unit, t.frame, t.time_s, trajectory, radar, ave_rcs_m2);
    const std::pair<std::string_view, std::pair<double, double>> columns[] = {
        {"x_m", {t.x_m, expected.x_m}},
        {"y_m", {t.y_m, expected.y_m}},
        {"z_m", {t.z_m, expected.z_m}},
        {"vx_mps", {t.vx_mps, expected.vx_mps}},
        {"vy_mps", {t.vy_mps, expected.vy_mps}},
        {"range_m", {t.range_m, expected.range_m}},
        {"radial_velocity_mps", {t.radial_velocity_mps, expected.radial_velocity_mps}},
        {"angle_rad", {t.angle_rad, expected.angle_rad}},
        {"snr_db", {t.snr_db, expected.snr_db}}};
    for (const auto& [column, v] : columns)
      if (!agrees(v.first, v.second))
        reject(truth, r, column, quoted(v.first) + ", but scenario.toml's target and unit " + std::to_string(unit) +
                                     " give " + quoted(v.second) + " at time_s " + quoted(t.time_s));
    t.aspect_rad = expected.aspect_rad;
    d.truth.push_back(t);
  }

  const auto ms = table(files, "measurements.csv", kMeasurementColumns);
  require_unit(ms, unit);
  for (std::size_t r = 0; r < ms.rows(); ++r) {
    measure::Measurement m;
    m.unit = unit;
    m.frame = integer(ms, "frame", r);
    if (m.frame < 0 || m.frame >= static_cast<int>(d.frames.size()) ||
        (!d.measurements.empty() && m.frame < d.measurements.back().frame))
      throw InputError("measurements.csv: row " + std::to_string(r + 1) +
                       ": frame out of order or not in frames.csv");
    m.time_s = ms.column("time_s")[r];
    if (m.time_s != d.frames[static_cast<std::size_t>(m.frame)].time_s)
      reject(ms, r, "time_s", "expected frame " + std::to_string(m.frame) + "'s time_s in frames.csv, " +
                                  quoted(d.frames[static_cast<std::size_t>(m.frame)].time_s) + ", got " +
                                  quoted(m.time_s));
    m.range_m = ms.column("range_m")[r];
    m.radial_velocity_mps = ms.column("radial_velocity_mps")[r];
    m.angle_rad = ms.column("angle_rad")[r];
    m.angle_valid = flag(ms, "angle_valid", r);
    m.power_db = ms.column("power_db")[r];
    m.snr_db = ms.column("snr_db")[r];
    m.cells = integer(ms, "cells", r);
    m.range_var_m2 = ms.column("range_var_m2")[r];
    m.radial_velocity_var = ms.column("radial_velocity_var")[r];
    m.angle_var_rad2 = ms.column("angle_var_rad2")[r];
    // The correlated part of range_var_m2: the server's tracker weighs it as the unit's did.
    m.range_glint_var_m2 = ms.column("range_glint_var_m2")[r];
    const std::string range_bound = quoted(bounds.max_range_m) + " m (twice the scene's unambiguous range)";
    const std::string speed_bound = quoted(bounds.max_speed_mps) + " m/s (twice the scene's unambiguous velocity)";
    if (!(m.range_m > 0 && m.range_m <= bounds.max_range_m))
      reject(ms, r, "range_m", "expected more than 0 and at most " + range_bound + ", got " + quoted(m.range_m));
    if (!(std::abs(m.radial_velocity_mps) <= bounds.max_speed_mps))
      reject(ms, r, "radial_velocity_mps", "expected at most " + speed_bound + " in magnitude, got " +
                                               quoted(m.radial_velocity_mps));
    // The tracker converts (range, angle) on the cone about the array axis: within +-90 deg only.
    if (!(std::abs(m.angle_rad) < 0.5 * kPi))
      reject(ms, r, "angle_rad", "expected within (-pi/2, pi/2), got " + quoted(m.angle_rad));
    if (m.cells < 1) reject(ms, r, "cells", "expected at least 1 detected cell, got " + std::to_string(m.cells));
    // The tracker divides by the range and angle variances; a zero one makes
    // its gate and covariance singular.
    if (!(m.range_var_m2 > 0 && m.range_var_m2 <= bounds.max_range_m * bounds.max_range_m))
      reject(ms, r, "range_var_m2", "expected more than 0 and at most (" + range_bound + ")^2, got " +
                                        quoted(m.range_var_m2));
    if (!(m.range_glint_var_m2 >= 0 && m.range_glint_var_m2 <= m.range_var_m2))
      reject(ms, r, "range_glint_var_m2", "expected 0 to range_var_m2 (" + quoted(m.range_var_m2) + "), got " +
                                              quoted(m.range_glint_var_m2));
    if (!(m.angle_var_rad2 > 0 && m.angle_var_rad2 <= kPi * kPi))
      reject(ms, r, "angle_var_rad2", "expected more than 0 and at most pi^2, got " + quoted(m.angle_var_rad2));
    // 0: no radial-velocity update (the tracker skips it).
    if (!(m.radial_velocity_var >= 0 && m.radial_velocity_var <= bounds.max_speed_mps * bounds.max_speed_mps))
      reject(ms, r, "radial_velocity_var", "expected 0 to (" + speed_bound + ")^2, got " +
                                               quoted(m.radial_velocity_var));
    d.measurements.push_back(m);
  }

  const auto tracks = table(files, "tracks.csv", kTrackColumns);
  require_unit(tracks, unit);
  for (std::size_t r = 0; r < tracks.rows(); ++r) {
    track::TrackRow t;
    t.unit = unit;
    t.track = integer(tracks, "track", r);
    if (t.track < 0) reject(tracks, r, "track", "expected a track number of 0 or more");
    t.frame = integer(tracks, "frame", r);
    if (t.frame < 0 || t.frame >= static_cast<int>(d.frames.size()))
      reject(tracks, r, "frame", "expected a frame of frames.csv, 0 to " + std::to_string(d.frames.size() - 1));
    t.time_s = tracks.column("time_s")[r];
    if (t.time_s != d.frames[static_cast<std::size_t>(t.frame)].time_s)
      reject(tracks, r, "time_s", "expected frame " + std::to_string(t.frame) + "'s time_s in frames.csv, " +
                                      quoted(d.frames[static_cast<std::size_t>(t.frame)].time_s));
    t.x_m = tracks.column("x_m")[r];
    t.y_m = tracks.column("y_m")[r];
    t.vx_mps = tracks.column("vx_mps")[r];
    t.vy_mps = tracks.column("vy_mps")[r];
    t.var_x = tracks.column("var_x")[r];
    t.var_y = tracks.column("var_y")[r];
    // A Kalman covariance is positive definite: its diagonal is > 0.
    if (!(t.var_x > 0)) reject(tracks, r, "var_x", "expected more than 0, got " + quoted(t.var_x));
    if (!(t.var_y > 0)) reject(tracks, r, "var_y", "expected more than 0, got " + quoted(t.var_y));
    const int code = integer(tracks, "status_code", r);
    if (code < 0 || code > 2)
      throw InputError("tracks.csv: row " + std::to_string(r + 1) + ": status_code must be 0, 1 or 2");
    t.status = track::to_string(static_cast<track::TrackStatus>(code));
    d.tracks.push_back(t);
  }
  return d;
}

}  // namespace semta::server
