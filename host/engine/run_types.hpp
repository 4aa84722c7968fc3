#pragma once
// What a run produces (engine) and what writes it out (io) reads: truth,
// measurements, tracks, per-frame records, timings and the saved frame.
#include <atomic>
#include <complex>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/timing.hpp"
#include "measure/measurement.hpp"
#include "dsp/device_chain.hpp"
#include "engine/plan.hpp"
#include "scenario/scene.hpp"
#include "sim/geometry.hpp"
#include "sim/radar_parameters.hpp"
#include "sim/rcs_model.hpp"
#include "sim/truth.hpp"
#include "track/track.hpp"

namespace semta::engine {

struct FrameRecord {
  int frame = 0;
  double time_s = 0;
  std::string mode;         // "search" or "track"
  std::string integration;  // "binary", "incoherent", or "skipped" (fast_simulation)
  double steer_angle_rad = 0;
  int detected_cells = 0;
  int measurements = 0;
};

// The cubes of one frame of one unit, read back only when save_mat asks.
struct SavedFrame {
  int unit = 0, frame = 0;
  double steer_angle_rad = 0;
  std::string integration;
  dsp::FrameTap tap;
};

struct UnitResult {
  sim::RadarUnit unit;
  std::vector<sim::TruthRow> truth;
  std::vector<measure::Measurement> measurements;
  std::vector<track::TrackRecord> tracks;    // forward filter history
  std::vector<track::TrackRecord> smoothed;  // bidirectional pass (bi_single), else empty
  std::vector<FrameRecord> frames;
  int frames_skipped = 0;
  int cpis = 0;
  StageTimes host_seconds;
  std::map<std::string, double> device_seconds;
  double wall_s = 0;
};

struct RunResult {
  scenario::Scene scene;
  Plan plan;
  sim::RadarParameters radar;
  std::vector<UnitResult> units;
  sim::RcsTables rcs_tables;
  std::vector<double> trajectory_time_s;
  std::vector<std::array<double, 6>> trajectory;  // x, y, z, vx, vy, vz per time
  std::optional<SavedFrame> saved;
  std::string device;
  std::string fft_backend;
  bool fft_measured = false;  // the backend choice was measured this run (not read from the cache)
  double wall_s = 0;
};

// Per frame, for readout lines and the progress bar.
struct FrameProgress {
  int unit = 0, units = 0, frame = 0, frames = 0;
  double sim_time_s = 0, simulation_time_s = 0;
  const FrameRecord* record = nullptr;
  const sim::TruthRow* truth = nullptr;
  const measure::Measurement* best_measurement = nullptr;  // nearest to truth, if any
  const track::TrackRecord* track = nullptr;              // primary track after the frame, if any
};

class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  virtual void frame_done(const FrameProgress& progress) = 0;
};

struct RunOptions {
  std::string device;                 // --device
  std::optional<std::string> fft;     // --fft
  const std::atomic<bool>* interrupted = nullptr;  // set by SIGINT/SIGTERM
  ProgressSink* progress = nullptr;
  // Called with each unit's result as soon as the unit has finished (semta run --post sends it).
  std::function<void(const UnitResult&)> unit_finished;
};

}  // namespace semta::engine
