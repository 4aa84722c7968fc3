#include "server/unit_upload.hpp"

#include <algorithm>
#include <cmath>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "core/numeric_csv.hpp"
#include "core/run_columns.hpp"
#include "io/csv.hpp"
#include "scenario/loader.hpp"
#include "scenario/writer.hpp"
#include "server/content_hash.hpp"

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

  const auto frames = table(files, "frames.csv", kFramesColumns);
  require_unit(frames, unit);
  for (std::size_t r = 0; r < frames.rows(); ++r) {
    FrameTime f{integer(frames, "frame", r), frames.column("time_s")[r], frames.column("simulated")[r] != 0};
    if (f.frame != static_cast<int>(r))
      throw InputError("frames.csv: row " + std::to_string(r + 1) + ": expected frame " + std::to_string(r));
    if (r > 0 && f.time_s < d.frames.back().time_s)
      throw InputError("frames.csv: row " + std::to_string(r + 1) + ": time_s decreases");
    d.frames.push_back(f);
  }
  if (d.frames.empty()) throw InputError("frames.csv: no frames");

  const auto truth = table(files, "truth.csv", kTruthColumns);
  require_unit(truth, unit);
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
    t.x_m = truth.column("x_m")[r];
    t.y_m = truth.column("y_m")[r];
    t.z_m = truth.column("z_m")[r];
    t.vx_mps = truth.column("vx_mps")[r];
    t.vy_mps = truth.column("vy_mps")[r];
    t.range_m = truth.column("range_m")[r];
    t.radial_velocity_mps = truth.column("radial_velocity_mps")[r];
    t.angle_rad = truth.column("angle_rad")[r];
    t.snr_db = truth.column("snr_db")[r];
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
    m.range_m = ms.column("range_m")[r];
    m.radial_velocity_mps = ms.column("radial_velocity_mps")[r];
    m.angle_rad = ms.column("angle_rad")[r];
    m.angle_valid = ms.column("angle_valid")[r] != 0;
    m.power_db = ms.column("power_db")[r];
    m.snr_db = ms.column("snr_db")[r];
    m.cells = integer(ms, "cells", r);
    m.range_var_m2 = ms.column("range_var_m2")[r];
    m.radial_velocity_var = ms.column("radial_velocity_var")[r];
    m.angle_var_rad2 = ms.column("angle_var_rad2")[r];
    // The correlated part of range_var_m2: the server's tracker weighs it as the unit's did.
    m.range_glint_var_m2 = ms.column("range_glint_var_m2")[r];
    if (m.range_var_m2 < 0 || m.radial_velocity_var < 0 || m.angle_var_rad2 < 0 || m.range_glint_var_m2 < 0)
      throw InputError("measurements.csv: row " + std::to_string(r + 1) + ": a variance is negative");
    d.measurements.push_back(m);
  }

  const auto tracks = table(files, "tracks.csv", kTrackColumns);
  require_unit(tracks, unit);
  for (std::size_t r = 0; r < tracks.rows(); ++r) {
    track::TrackRow t;
    t.unit = unit;
    t.track = integer(tracks, "track", r);
    t.frame = integer(tracks, "frame", r);
    t.time_s = tracks.column("time_s")[r];
    t.x_m = tracks.column("x_m")[r];
    t.y_m = tracks.column("y_m")[r];
    t.vx_mps = tracks.column("vx_mps")[r];
    t.vy_mps = tracks.column("vy_mps")[r];
    t.var_x = tracks.column("var_x")[r];
    t.var_y = tracks.column("var_y")[r];
    const int code = integer(tracks, "status_code", r);
    if (code < 0 || code > 2)
      throw InputError("tracks.csv: row " + std::to_string(r + 1) + ": status_code must be 0, 1 or 2");
    t.status = track::to_string(static_cast<track::TrackStatus>(code));
    d.tracks.push_back(t);
  }
  return d;
}

}  // namespace semta::server
