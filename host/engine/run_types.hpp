#pragma once
// What a run produces (engine) and what writes it out (io) reads: truth,
// measurements, tracks, per-frame records, timings and the saved frame.
#include <algorithm>
#include <atomic>
#include <complex>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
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
#include "track/mode_control.hpp"
#include "track/track.hpp"

namespace semta::engine {

// How a frame was integrated, or that fast_simulation skipped its signal
// level (run.h5 /frames/integration writes these words).
enum class FrameIntegration { binary, incoherent, skipped };

inline std::string_view to_string(FrameIntegration i) {
  switch (i) {
    case FrameIntegration::binary: return "binary";
    case FrameIntegration::incoherent: return "incoherent";
    case FrameIntegration::skipped: return "skipped";
  }
  return "?";
}

inline FrameIntegration recorded(dsp::FrameIntegration i) {
  return i == dsp::FrameIntegration::incoherent ? FrameIntegration::incoherent : FrameIntegration::binary;
}

struct FrameRecord {
  int frame = 0;
  double time_s = 0;
  track::RadarMode mode = track::RadarMode::search;
  FrameIntegration integration = FrameIntegration::binary;
  double steer_angle_rad = 0;
  int detected_cells = 0;
  int measurements = 0;
};

// The cubes of one frame of one unit, read back only when save_mat asks.
struct SavedFrame {
  int unit = 0, frame = 0;
  double steer_angle_rad = 0;
  dsp::FrameIntegration integration = dsp::FrameIntegration::binary;
  dsp::FrameTap tap;
};

struct UnitResult {
  sim::RadarUnit unit;
  std::vector<sim::TruthRow> truth;       // the first target's, one row per frame (row f is frame f)
  std::vector<sim::TruthRow> more_truth;  // the other targets' (several-target scenes): per frame, targets 1.. in order
  std::vector<measure::Measurement> measurements;
  std::vector<track::TrackRecord> tracks;    // forward filter history
  std::vector<track::TrackRecord> smoothed;  // bidirectional pass (bi_single), else empty
  std::vector<FrameRecord> frames;
  int frames_skipped = 0;
  int cpis = 0;
  StageTimes host_seconds;
  std::map<std::string, double> device_seconds;
  dsp::SaturationCounts saturations{};  // overflows per fixed-point stage (simulation.fixed_point)
  double wall_s = 0;
};

// Every target's truth of a unit, ordered by frame and then target.
inline std::vector<sim::TruthRow> truth_rows(const UnitResult& u) {
  if (u.more_truth.empty()) return u.truth;
  const std::size_t per_frame = u.more_truth.size() / std::max<std::size_t>(u.truth.size(), 1);
  std::vector<sim::TruthRow> rows;
  rows.reserve(u.truth.size() + u.more_truth.size());
  for (std::size_t f = 0; f < u.truth.size(); ++f) {
    rows.push_back(u.truth[f]);
    for (std::size_t k = 0; k < per_frame; ++k) rows.push_back(u.more_truth[f * per_frame + k]);
  }
  return rows;
}

struct RunResult {
  scenario::Scene scene;
  Plan plan;
  sim::RadarParameters radar;
  double target_altitude_m = 0;  // the tracker's known target altitude (track::TrackerConfig)
  std::vector<UnitResult> units;
  sim::RcsTables rcs_tables;
  std::vector<double> trajectory_time_s;
  std::vector<std::array<double, 6>> trajectory;  // x, y, z, vx, vy, vz per time
  std::optional<SavedFrame> saved;
  std::string device;
  std::string fft_backend;
  bool fft_measured = false;  // the backend choice was measured this run (not read from the cache)
  std::string fft_choice;     // how it was chosen (cl/fft/backend_choice.hpp: describe)
  std::string launch_tuning = "default work-group sizes";  // or the `semta tune` cache file used (engine/launch_tuner.hpp)
  double wall_s = 0;
  // Before the first frame: device context, program builds or cache loads,
  // the FFT backend choice (any measurement) and FFT plans, buffers.
  double setup_s = 0;  // 0 when a session (campaign) reused them
  double setup_fft_choice_s = 0;  // of which the backend choice
  int programs_built = 0, programs_from_disk = 0;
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
  // What the run is doing before its first frame (compiling kernels,
  // measuring FFT backends), said once per kind of wait.
  virtual void setup_step(const std::string& /*what*/) {}
};

class UnitRecorder;      // engine/recording.hpp
struct RecordingSetup;

struct RunOptions {
  std::string device;                 // --device
  std::optional<std::string> fft;     // --fft: a backend name or "auto" (cl/fft/backend_choice.hpp)
  const std::atomic<bool>* interrupted = nullptr;  // set by SIGINT/SIGTERM
  ProgressSink* progress = nullptr;
  // Called with each unit's result as soon as the unit has finished (semta run --post sends it).
  std::function<void(const UnitResult&)> unit_finished;
  // save_sigmf: makes each unit's recorder (engine/recording.hpp; io/sigmf_writer.hpp).
  std::function<std::unique_ptr<UnitRecorder>(const sim::RadarUnit&, const RecordingSetup&)> recorder;
};

}  // namespace semta::engine
