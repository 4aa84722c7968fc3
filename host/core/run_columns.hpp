#pragma once
// The columns of the CSV files of a run directory and of a unit's upload to
// `semta serve`, in one place: io/ writes the run directory from these lists,
// server/ writes and checks the upload and writes its own tracks.csv from
// them, and track::TrackRow holds one row of tracks.csv in this order.
//
// One angle rule. Every file for people and figures (the run directory) gives
// angles in degrees, as all outputs do (SI inside, degrees and dB only at the
// output boundary): truth.csv and detections.csv `angle_deg`, units.csv
// `boresight_deg`. The upload is data between two semta processes, not an
// output: it carries the angles the chain computed, unconverted, in radians
// (`angle_rad`), because the server runs the unit's tracker again on them and
// radians -> degrees -> radians does not round trip in binary floating
// point; one changed bit in a measurement's angle and the server's tracks
// would no longer equal the unit's. The upload's truth columns are therefore
// truth.csv's with that one column in radians (kUploadTruthCsv), and its
// units.csv is the run directory's (the boresight is not fed to a filter).
#include <string>
#include <vector>

namespace semta::run_columns {

// Run directory.
inline const std::vector<std::string> kUnitsCsv = {"unit", "x_m", "y_m", "z_m", "boresight_deg"};
// One row per unit, frame and target; `target` is the target's name.
inline const std::vector<std::string> kTruthCsv = {"unit",   "frame",  "time_s",  "x_m",
                                                   "y_m",    "z_m",    "vx_mps",  "vy_mps",
                                                   "range_m", "radial_velocity_mps", "angle_deg", "snr_db", "target"};
inline const std::vector<std::string> kDetectionsCsv = {"unit",      "frame",    "time_s", "range_m", "radial_velocity_mps",
                                                        "angle_deg", "power_db", "snr_db", "cells"};
inline const std::vector<std::string> kTracksCsv = {"unit",   "track",  "frame", "time_s", "x_m",   "y_m",
                                                    "vx_mps", "vy_mps", "var_x", "var_y",  "status"};
inline const std::vector<std::string> kTracksMultiCsv = {"time_s", "x_m",   "y_m",    "vx_mps", "vy_mps",
                                                         "var_x",  "var_y", "cov_xy", "units",  "status"};
inline const std::vector<std::string> kErrorsCsv = {"unit",          "frame",
                                                    "time_s",        "source",
                                                    "id",            "on_target",
                                                    "range_error_m", "radial_velocity_error_mps",
                                                    "angle_error_deg", "position_error_m", "target"};
// One row per unit (its index, or "multistatic") and frame: GOSPA (p = 2,
// alpha = 2) and its parts (m^2), OSPA (p = 2), truths and tracks counted
// (metrics/tracking_metrics.hpp).
inline const std::vector<std::string> kTrackingMetricsCsv = {
    "unit",      "frame",           "time_s",    "gospa_m", "gospa_localisation_m2", "gospa_missed_m2",
    "gospa_false_m2", "ospa_m",     "truths",    "tracks"};

// A run directory's columns with one column renamed (the upload's variants).
inline std::vector<std::string> renamed(std::vector<std::string> columns, const std::string& from,
                                        const std::string& to) {
  for (auto& c : columns)
    if (c == from) c = to;
  return columns;
}

// A unit's upload (README "What a unit uploads"). Each list is initialised
// after the run directory's it derives from (one header, in this order).
inline const std::vector<std::string> kUploadUnitsCsv = kUnitsCsv;
// The unit's first target only (the one its tracker is scored against), so without `target`.
inline const std::vector<std::string> kUploadTruthCsv =
    renamed(std::vector<std::string>(kTruthCsv.begin(), kTruthCsv.end() - 1), "angle_deg", "angle_rad");
inline const std::vector<std::string> kUploadFramesCsv = {"unit", "frame", "time_s", "simulated"};
inline const std::vector<std::string> kUploadMeasurementsCsv = {
    "unit",     "frame",  "time_s", "range_m",      "radial_velocity_mps", "angle_rad",      "angle_valid",
    "power_db", "snr_db", "cells",  "range_var_m2", "radial_velocity_var", "angle_var_rad2", "range_glint_var_m2"};
// tracks.csv's columns with the status as its code (0 tentative, 1 confirmed, 2 deleted).
inline const std::vector<std::string> kUploadTracksCsv = renamed(kTracksCsv, "status", "status_code");

}  // namespace semta::run_columns
