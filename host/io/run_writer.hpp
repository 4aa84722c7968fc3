#pragma once
// The run directory contract (docs/run-directory.md): scenario.toml, units.csv,
// truth.csv, detections.csv, tracks.csv, errors.csv, metrics.json (and run.h5, figures/
// when asked), each written atomically; the CSV columns are core/run_columns.hpp's.
#include <nlohmann/json.hpp>
#include <span>

#include "engine/run.hpp"
#include "io/csv.hpp"
#include "io/run_directory.hpp"

namespace semta::io {

void write_scenario(const RunDirectory& dir, const scenario::Scene& scene);
void write_units(const RunDirectory& dir, const engine::RunResult& result);
void write_truth(const RunDirectory& dir, const engine::RunResult& result);
void write_detections(const RunDirectory& dir, const engine::RunResult& result);
void write_tracks(const RunDirectory& dir, const engine::RunResult& result);
// The rows of tracks.csv (run_columns::kTracksCsv) of these records, for this
// writer and for the server's tracks of an upload.
void add_track_rows(NumericCsv& table, std::span<const track::TrackRecord> records);
// errors.csv: metrics::ErrorRow per unit and frame (what the RMSEs of
// metrics.json are taken over, and what viewErrorsSingle draws).
void write_errors(const RunDirectory& dir, const engine::RunReport& report);
// tracks_multi.csv: time_s,x_m,y_m,vx_mps,vy_mps,var_x,var_y,cov_xy,units,status
// (status "fused" or "coasted"; frames without a multistatic track have no row).
void write_tracks_multi(const RunDirectory& dir, const engine::RunReport& report);
// Its table, for whoever serves it without a run directory (server/).
NumericCsv tracks_multi_table(const engine::RunReport& report);
// One ErrorSummary as metrics.json writes it: RMSEs null without a sample.
nlohmann::json error_summary_json(const metrics::ErrorSummary& s);
nlohmann::json metrics_json(const engine::RunReport& report);
void write_metrics(const RunDirectory& dir, const engine::RunReport& report);

// The tables the write_* functions above write, in memory (the Python
// package's DataFrames are these, so they hold what the CSV files hold).
NumericCsv units_table(const engine::RunResult& result);
NumericCsv truth_table(const engine::RunResult& result);
NumericCsv detections_table(const engine::RunResult& result);
// tracks.csv (forward filter) or, smoothed, tracks_smoothed.csv (bi_single).
NumericCsv track_table(const std::vector<engine::UnitResult>& units, bool smoothed);
NumericCsv errors_table(const engine::RunReport& report);
// tracking_metrics.csv: each unit's frames, then the multistatic track's.
NumericCsv tracking_metrics_table(const engine::RunReport& report);

// Everything the plan asks for, in that order.
void write_run(const RunDirectory& dir, const engine::RunReport& report);

}  // namespace semta::io
