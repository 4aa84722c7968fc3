#pragma once
// The frame loop of one radar unit (the seed's Main.m): for each frame,
// simulate its CPIs, process them on the device, integrate, cluster,
// estimate, track, and steer the next frame.
//
// Two forms of the same loop: run() drives the unit's own device chain
// through every frame; the frame-by-frame methods (start, begin_frame,
// cpi_echo, end_frame, finish) leave the device calls to the caller, so that
// a batched campaign (engine/batch_run.hpp) can advance several units of
// several trials together and submit their CPIs as one batch. Both forms do
// the same host computations in the same order, so a unit's result does not
// depend on which form ran it.
#include <optional>

#include "measure/clustering.hpp"
#include "measure/estimator.hpp"
#include "measure/peak_split.hpp"
#include "dsp/device_chain.hpp"
#include "engine/recording.hpp"
#include "engine/run_setup.hpp"
#include "engine/run_types.hpp"
#include "sim/echo_model.hpp"
#include "sim/echo_table.hpp"
#include "sim/range_offset_curve.hpp"
#include "track/beam_scheduler.hpp"
#include "track/mode_control.hpp"
#include "track/track_manager.hpp"

namespace semta::engine {

// The [radar] range_off curve the estimator applies, if the scene asks for it.
std::optional<sim::RangeOffsetCurve> range_offset_curve(const scenario::Scene& scene);
// The cluster splitter of radar.cluster_split = "peaks"; nullopt for "none".
std::optional<measure::PeakSplitter> peak_splitter(const scenario::Scene& scene);

class UnitRunner {
 public:
  // `chain` is shared by the units of a run, which run one after another;
  // the frame-by-frame form never touches it (nullptr allowed there).
  UnitRunner(const RunSetup& setup, dsp::DeviceChain* chain, const sim::RadarUnit& unit);
  UnitRunner(const RunSetup& setup, dsp::DeviceChain& chain, const sim::RadarUnit& unit)
      : UnitRunner(setup, &chain, unit) {}

  // saved: filled with the cubes of (saved_unit, saved_frame) when this is the saved unit.
  // recorder: receives every CPI's beams (save_sigmf), else nullptr.
  UnitResult run(const RunOptions& options, std::optional<SavedFrame>* saved, UnitRecorder* recorder = nullptr);

  // Frame by frame. start() once, then while !done(): begin_frame(); when it
  // returns true (the frame is simulated) the caller processes cpis() CPIs,
  // CPI c from cpi_echo(c), beams() and noise(c), on a chain begun with
  // integration(), and hands the frame's cells to end_frame(); when it
  // returns false (fast_simulation skipped the frame) end_frame({}) at once.
  // finish() returns the result.
  void start(const RunOptions& options, UnitRecorder* recorder = nullptr);
  bool done() const { return frame_ >= frames_; }
  bool begin_frame();
  dsp::FrameIntegration integration() const { return integration_; }
  int cpis() const { return setup_.radar.cpi_per_frame; }
  void cpi_echo(int c, sim::CpiEcho& echo, sim::EchoTable& table);
  const dsp::BeamSet& beams() const { return beams_; }
  dsp::NoiseCounter noise(int c) const;
  void end_frame(const std::vector<dsp::DetectedCell>& cells);
  UnitResult finish();
  // The host stages' times of this unit (the caller adds its device wait).
  StageTimes& host_seconds() { return result_.host_seconds; }

 private:
  dsp::FrameIntegration integration_for(bool track_mode) const;

  const RunSetup& setup_;
  dsp::DeviceChain* chain_;
  sim::RadarUnit unit_;
  sim::EchoModel echo_model_;
  measure::Clusterer clusterer_;
  measure::CentroidEstimator estimator_;
  std::optional<measure::PeakSplitter> splitter_;  // radar.cluster_split = "peaks"

  // The loop's state between frames.
  const RunOptions* options_ = nullptr;
  UnitRecorder* recorder_ = nullptr;
  UnitResult result_;
  std::optional<track::TrackManager> tracker_;
  track::ModeController modes_;
  std::optional<track::BeamScheduler> scheduler_;
  track::BeamCommand command_{};
  Stopwatch wall_;
  int frames_ = 0, frame_ = 0;
  // The current frame's.
  FrameRecord rec_;
  RecordedFrame recorded_frame_;
  std::size_t first_measurement_ = 0;
  double t_meas_ = 0, steer_ = 0;
  dsp::FrameIntegration integration_ = dsp::FrameIntegration::binary;
  dsp::BeamSet beams_;
};

}  // namespace semta::engine
