#pragma once
// The post-processing of a run from its units' uploads (the seed's post
// server): each unit's tracker runs again over its measurements (the same
// TrackManager as `semta run`), then the bidirectional pass (track/smoother),
// then the errors against truth (metrics/). The result is a set of files,
// the ones a run directory holds for them, plus dashboard.json. With more
// than one unit in the scene, the multistatic fusion and tracking of the
// units that arrived follow (engine::add_multistatic, as `semta run`), and
// their errors (metrics/multistatic_errors).
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/run.hpp"
#include "metrics/error_series.hpp"
#include "metrics/unit_errors.hpp"
#include "server/unit_upload.hpp"
#include "track/track.hpp"

namespace semta::server {

struct UnitPost {
  int unit = 0;
  std::vector<track::TrackRecord> forward;   // the tracker again, over measurements.csv
  std::vector<track::TrackRecord> smoothed;  // the bidirectional pass over `forward`
  metrics::UnitErrors errors;
  std::vector<metrics::FrameError> forward_errors, smoothed_errors;
  bool reproduces_unit_tracks = false;  // forward == the tracks.csv the unit sent, bit for bit
};

struct PostResult {
  std::vector<UnitPost> units;
  engine::RunReport report;  // the units as `semta run` holds them, with the multistatic result
  std::vector<metrics::FrameError> multistatic_errors;
  nlohmann::json metrics;
  // tracks.csv, tracks_smoothed.csv, tracks_multi.csv, errors.csv, metrics.json (dashboard.json: PostServer)
  std::map<std::string, std::string> files;
};

// The single-unit bidirectional pass of one unit.
UnitPost post_process_unit(const UnitData& unit);

// Every unit of a run (at least one; all from the same scenario.toml, else
// InputError naming the unit that differs).
PostResult post_process(const std::vector<UnitData>& units);

// What the dashboard draws, for a run whose units are only partly in:
// units, truth and the tracks each unit sent (post: the processed result).
nlohmann::json dashboard_json(const std::string& run, const std::vector<UnitData>& units, const PostResult* post);

}  // namespace semta::server
