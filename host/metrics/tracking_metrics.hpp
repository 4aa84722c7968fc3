#pragma once
// Every run's multi-target tracking metrics: each unit's confirmed tracks,
// and the multistatic track, against the truth of every target of the
// scene, per frame and over the run (tracking_metrics.csv, metrics.json
// `tracking_metrics`, trials.csv `gospa_*`, `ospa_*`, `siap_*`).
//
//   GOSPA  p = 2, alpha = 2, cut-off c, with its localisation, missed and
//          false parts (gospa.hpp);
//   OSPA   p = 2, cut-off c, Stone Soup's assignment (ospa.hpp);
//   SIAP   over Stone Soup's TrackToTruth associations with threshold c and
//          its default confirm / end counts (siap.hpp, track_to_truth.hpp).
//
// c is the scene's metrics.gospa_cutoff_m. Positions are ground-plane
// Cartesian (x, y) in the scene frame, the ones unit_errors.cpp scores for
// "track RMSE position": a unit track's filter mean [x, y] (tracks.csv x_m,
// y_m) against the truth's x_m, y_m at the same frame (truth.csv); velocities
// (vx, vy) alike. The altitude is left out (the tracker assumes a known
// altitude). A unit's step f holds the truths of every target at frame f
// (time: target 0's truth time) and the unit's confirmed records of frame f
// (id: track number). The multistatic step f holds every target's
// trajectory at the fused point's time of frame f and the multistatic track
// point of frame f when there is one (id 0: tracks_multi.csv has one track).
//
// Run means are plain means over the frames of each per-frame value (the
// GOSPA distance and each part, OSPA); a run without frames has means of 0.
#include <optional>
#include <span>
#include <vector>

#include "metrics/gospa.hpp"
#include "metrics/siap.hpp"
#include "metrics/target_states.hpp"
#include "multi/multistatic.hpp"
#include "scenario/scene.hpp"
#include "sim/truth.hpp"
#include "track/track.hpp"

namespace semta::metrics {

inline constexpr double kTrackingMetricsP = 2;  // GOSPA and OSPA order
inline constexpr int kMultistaticTrackingUnit = -1;  // TrackingMetrics::unit of the multistatic track

struct TrackingFrame {
  int frame = 0;
  double time_s = 0;
  Gospa gospa;
  double ospa = 0;
  int truths = 0, tracks = 0;
};

struct TrackingMetrics {
  int unit = 0;  // or kMultistaticTrackingUnit
  double cutoff_m = 0;
  std::vector<TrackingFrame> frames;
  Gospa mean_gospa;  // per-frame means of distance and parts
  double mean_ospa = 0;
  Siap siap;
};

// A unit's steps, one per truth frame; more_truth: UnitResult::more_truth
// (per frame, the targets after the first).
std::vector<TimeStepStates> unit_time_steps(std::span<const sim::TruthRow> truth,
                                            std::span<const sim::TruthRow> more_truth,
                                            std::span<const track::TrackRecord> tracks);

// The multistatic track's steps, one per fused frame.
std::vector<TimeStepStates> multistatic_time_steps(const multi::MultistaticResult& result, const scenario::Scene& scene);

// Step i is frame i. Throws ConfigError on c <= 0.
TrackingMetrics tracking_metrics(int unit, const std::vector<TimeStepStates>& steps, double cutoff_m);

}  // namespace semta::metrics
