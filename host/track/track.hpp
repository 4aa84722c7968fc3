#pragma once
// A track of one unit, its per-frame history, and the rows of tracks.csv.
#include <span>
#include <string_view>
#include <vector>

#include "track/state.hpp"

namespace semta::track {

enum class TrackStatus { tentative, confirmed, deleted };

std::string_view to_string(TrackStatus status);

struct Track {
  int id = 0;
  TrackStatus status = TrackStatus::tentative;
  GaussianState state;         // the latest estimate: a posterior, or a prediction after a miss
  int updates = 0;             // measurements used after the initiating one
  int consecutive_misses = 0;  // frames since the last associated measurement
  int initiated_frame = 0;
  bool associated_this_frame = false;  // initiated or updated in the latest frame
};

// One track at one frame. `associated` is true when a measurement was used
// at this frame (the initiating one included); `measurement` then holds it
// as converted (the bidirectional pass filters it again) and
// measurement_index its place in that frame's list.
struct TrackRecord {
  int unit = 0;
  int track = 0;
  int frame = 0;
  double time_s = 0;
  Eigen::Vector4d mean = Eigen::Vector4d::Zero();
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero();
  TrackStatus status = TrackStatus::tentative;
  bool associated = false;
  int measurement_index = -1;
  double distance = 0;  // Mahalanobis distance of the update; 0 when initiated or missed
  PositionMeasurement measurement;
};

// One row of tracks.csv (docs/run-directory.md), its fields in the order of
// run_columns::kTracksCsv (core/run_columns.hpp):
// unit,track,frame,time_s,x_m,y_m,vx_mps,vy_mps,var_x,var_y,status
struct TrackRow {
  int unit = 0;
  int track = 0;
  int frame = 0;
  double time_s = 0;
  double x_m = 0, y_m = 0, vx_mps = 0, vy_mps = 0;
  double var_x = 0, var_y = 0;  // m^2, the position variances
  std::string_view status;      // "tentative", "confirmed", "deleted"
};

TrackRow to_row(const TrackRecord& record);
std::vector<TrackRow> track_rows(std::span<const TrackRecord> records);

}  // namespace semta::track
