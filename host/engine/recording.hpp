#pragma once
// The receive signal crossing the engine's boundary at the beamformer's
// output, both ways: a run hands each CPI's beams to a UnitRecorder
// (save_sigmf), and `semta process` reads them from a RecordedUnit. io/sigmf_*
// implements both; the engine knows neither file format nor file.
//
// Beams are DeviceChain::read_beams's layout: [pulse][channel][n_s] complex in
// the kernels' real type (fp32, or fp64 under precision = "double"), channel
// 0 the sum beam and 1 the difference beam (n_ant >= 2).
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/plan.hpp"
#include "engine/run_types.hpp"
#include "sim/geometry.hpp"
#include "sim/truth.hpp"

namespace semta::engine {

// One frame as the chain saw it: what a recording keeps besides the samples.
struct RecordedFrame {
  int frame = 0;
  double time_s = 0;  // measurement time (the tracker's)
  track::RadarMode mode = track::RadarMode::search;
  FrameIntegration integration = FrameIntegration::binary;  // skipped: no samples (fast_simulation)
  double steer_angle_rad = 0;
  std::vector<double> cpi_start_s;  // start of each CPI's first pulse; empty when skipped
  std::optional<sim::TruthRow> truth;      // the first target's
  std::vector<sim::TruthRow> more_truth;   // the other targets' (several-target scenes)
};

// save_sigmf: one unit's receive signal, frame by frame as it is produced.
class UnitRecorder {
 public:
  virtual ~UnitRecorder() = default;
  // The c-th CPI of `frame` (frame.cpi_start_s holds the CPIs so far).
  virtual void cpi(const RecordedFrame& frame, int cpi, std::span<const unsigned char> beams) = 0;
  // After the frame's last CPI, or for a skipped frame instead of its CPIs.
  virtual void frame_done(const RecordedFrame& frame) = 0;
};

struct RecordingSetup {
  const scenario::Scene& scene;
  const sim::RadarParameters& radar;
  const Plan& plan;
  std::string fft_backend;
};

// Called once per unit before its first frame (RunOptions::recorder).
using RecorderFactory =
    std::function<std::unique_ptr<UnitRecorder>(const sim::RadarUnit& unit, const RecordingSetup& setup)>;

// `semta process`: one unit's recording.
class RecordedUnit {
 public:
  virtual ~RecordedUnit() = default;
  virtual const sim::RadarUnit& unit() const = 0;
  virtual const std::vector<RecordedFrame>& frames() const = 0;
  // The beams of CPI `cpi` of frames()[index] into `beams` (upload_beams's
  // layout and size); InputError naming the file and sample when they are
  // missing or not finite.
  virtual void read_cpi(std::size_t index, int cpi, std::vector<unsigned char>& beams) = 0;
};

}  // namespace semta::engine
