#pragma once
// What one radar unit sends to the post-processing server when it finishes
// (the seed's SaveTrackingSingle + SendToTrackingServer): the files below,
// each a part of one multipart/form-data POST to /api/runs/<run>/units/<k>.
// They are the unit's slice of the run directory, in numbers only, with what
// the bidirectional pass needs that tracks.csv does not keep (the tracker
// re-runs on the measurements; its covariances and associations are not in
// any CSV):
//
//   scenario.toml     the fully resolved scene (as in the run directory)
//   units.csv         unit,x_m,y_m,z_m,boresight_deg (this unit's row)
//   truth.csv         the unit's rows of truth.csv, angle_rad in place of angle_deg
//   frames.csv        unit,frame,time_s,simulated (1, or 0 when fast_simulation skipped the frame)
//   measurements.csv  unit,frame,time_s,range_m,radial_velocity_mps,angle_rad,angle_valid,power_db,
//                     snr_db,cells,range_var_m2,radial_velocity_var,angle_var_rad2,range_glint_var_m2
//                     (detections.csv plus the error variances the tracker uses; the
//                     angle in radians, 0 where angle_valid is 0)
//   tracks.csv        unit,track,frame,time_s,x_m,y_m,vx_mps,vy_mps,var_x,var_y,status_code
//                     (the unit's live forward tracks; status_code 0 tentative, 1 confirmed, 2 deleted)
//
// Angles are in radians as the engine holds them (degrees and back would not
// round trip). Every value is a finite number written to round trip exactly, so the
// server's forward pass over measurements.csv reproduces tracks.csv bit for
// bit (post-processing checks it).
#include <array>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "engine/run_types.hpp"
#include "measure/measurement.hpp"
#include "scenario/scene.hpp"
#include "sim/geometry.hpp"
#include "sim/truth.hpp"
#include "track/track.hpp"

namespace semta::server {

inline constexpr std::array<std::string_view, 6> kUploadFiles = {
    "scenario.toml", "units.csv", "truth.csv", "frames.csv", "measurements.csv", "tracks.csv"};

// A run name: 1 to 100 of [A-Za-z0-9._-], not starting with '.'. It is a key
// in the database, never a path.
bool is_valid_run_name(std::string_view name);

// The parts of one upload, by file name.
using UploadFiles = std::map<std::string, std::string>;

// Client side: the files of a finished unit.
UploadFiles make_upload_files(const scenario::Scene& scene, const engine::UnitResult& unit);

// The identity of an upload: SHA-256 over the sorted "name sha256(content)"
// lines, so the same files give the same digest whatever the multipart
// boundary or the part order.
std::string upload_digest(const UploadFiles& files);

struct FrameTime {
  int frame = 0;
  double time_s = 0;
  bool simulated = true;
};

// Server side: one unit's upload, checked and parsed.
struct UnitData {
  scenario::Scene scene;
  sim::RadarUnit unit;
  std::vector<sim::TruthRow> truth;
  std::vector<FrameTime> frames;
  std::vector<measure::Measurement> measurements;
  std::vector<track::TrackRow> tracks;  // as the unit sent them (status from status_code)
};

// Throws InputError with one line naming the file, row and column and what
// was expected (the server answers 400 with it): a missing or unexpected
// part, text that is not UTF-8, a scene that does not load, a table with the
// wrong columns, rows of another unit, a unit index outside the scene's
// num_receivers; and anything the post-processing could not use, checked
// against the scene: frames other than the scene's frame clock gives (count
// and times), truth other than its trajectory gives, rows on times other than
// their frame's, measurements outside twice the unambiguous range or
// velocity or outside +-90 deg, variances that are not > 0 (>= 0 for the
// radial velocity and the glint part, which may be absent), tracks with a
// covariance diagonal that is not > 0.
UnitData parse_upload(const UploadFiles& files, int unit);

// The first byte offset that is not valid UTF-8, or npos.
std::size_t invalid_utf8_offset(std::string_view text);

}  // namespace semta::server
